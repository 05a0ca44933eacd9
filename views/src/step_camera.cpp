// A step's camera (see step_camera.h).
#include "unbolt/views/step_camera.h"

#include "unbolt/views/sequence_picture.h"

#include <algorithm>

namespace unbolt::views {
namespace {

constexpr double kContextGrowth = 2.0;   // the framed box is this many times the region of change
constexpr double kMinimumContext = 0.2;  // of the drawn bounds' diagonal, on every side of the centre

}  // namespace

model::StepCamera stepCamera(const Camera& camera)
{
    model::StepCamera saved;
    saved.pivot = camera.pivot();
    saved.back = -camera.viewDirection();
    saved.up = camera.upVector();
    saved.distance = camera.distance();
    saved.fieldOfView = camera.verticalFieldOfView();
    saved.orthographic = camera.projection() == Projection::Orthographic;
    return saved;
}

void applyStepCamera(Camera& camera, const model::StepCamera& saved)
{
    camera.setOrientation(saved.back, saved.up);
    camera.setPivot(saved.pivot);
    camera.setDistance(saved.distance);
    camera.setVerticalFieldOfView(saved.fieldOfView);
    camera.setProjection(saved.orthographic ? Projection::Orthographic : Projection::Perspective);
}

gpu::BoundingBox defaultStepFraming(const model::StepPresentation& presentation, std::size_t index,
                                    const gpu::BoundingBox& drawn)
{
    const gpu::BoundingBox region = regionOfChange(presentation, index, 1);
    if (region.isEmpty())
        return drawn;
    const Eigen::Vector3d centre = 0.5 * (region.min + region.max);
    const double context = drawn.isEmpty() ? 0.0 : kMinimumContext * (drawn.max - drawn.min).norm();
    const Eigen::Vector3d half =
        (0.5 * kContextGrowth * (region.max - region.min)).cwiseMax(Eigen::Vector3d::Constant(context));
    gpu::BoundingBox framing{centre - half, centre + half};
    if (!drawn.isEmpty()) {
        gpu::BoundingBox within = drawn;
        within.extend(region);
        framing = {framing.min.cwiseMax(within.min), framing.max.cwiseMin(within.max)};
    }
    return framing;
}

void showStep(Camera& camera, const std::optional<model::StepCamera>& saved, const gpu::BoundingBox& framing)
{
    if (saved) {
        applyStepCamera(camera, *saved);
        return;
    }
    camera.setStandardView(StandardView::Isometric);
    if (!framing.isEmpty())
        camera.fit(framing);
}

}  // namespace unbolt::views
