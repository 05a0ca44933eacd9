// Dense, depth and dual sampling of one ordered pair (see pair_sampling.h).
#include "pair_sampling.h"

#include <algorithm>
#include <cmath>

namespace unbolt::gpu {
namespace {

// The sphere grows by a hair so that rounding never culls a sample that hits.
double paddedRadius(const Sphere& sphere, double distance)
{
    return sphere.radius * (1 + 1e-9) + 1e-12 * distance;
}

}  // namespace

PairFrame pairFrame(const Scene& scene, std::uint32_t entryMoving, std::uint32_t entryFixed, bool asFixed)
{
    const ScenePart& m = scene.parts[entryMoving];
    const ScenePart& f = scene.parts[entryFixed];
    const Eigen::Matrix3d toEntry = m.rotation.transpose();
    return {toEntry * (m.translation - f.translation), asFixed ? Eigen::Matrix3d(-toEntry) : toEntry};
}

Sphere obstacleSphere(const PreparedGeometry& a, const PreparedGeometry& b, const Eigen::Matrix3d& k)
{
    return {k * b.boundingCentre - a.boundingCentre, a.boundingRadius + b.boundingRadius};
}

bool coneMeetsSphere(const Sphere& sphere, const Eigen::Vector3d& origin, const Eigen::Vector3d& axis, double halfAngle)
{
    const Eigen::Vector3d offset = sphere.centre - origin;
    const double distance = offset.norm();
    const double radius = paddedRadius(sphere, distance);
    if (distance <= radius)
        return true;
    const double angle = std::acos(std::clamp(axis.dot(offset) / distance, -1.0, 1.0));
    return angle <= halfAngle + std::asin(radius / distance) + 1e-9;
}

bool rayMeetsSphere(const Sphere& sphere, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double maxT)
{
    const Eigen::Vector3d offset = sphere.centre - origin;
    const double radius = paddedRadius(sphere, offset.norm());
    const double t = std::clamp(offset.dot(direction), 0.0, maxT);
    return (offset - t * direction).squaredNorm() <= radius * radius;
}

bool stripMeetsSphere(const Sphere& sphere, const Eigen::Vector3d& origin, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b, double s0, double s1)
{
    const Eigen::Vector3d offset = sphere.centre - origin;
    const double radius = paddedRadius(sphere, offset.norm());
    const double sa = offset.dot(a), tb = offset.dot(b);
    const double s = std::clamp(sa, s0, s1), t = std::max(tb, 0.0);
    return (offset - s * a - t * b).squaredNorm() <= radius * radius;
}

MotionMasks::MotionMasks(const MotionLayout& layout) : dual(layout.dualSampleCount())
{
    for (SampleMask& m : dense)
        m = SampleMask(layout.cone.sampleCount());
    depth.fill(DirectedBlocking::infinity());
}

void MotionMasks::merge(const MotionMasks& other)
{
    for (std::size_t k = 0; k < 6; ++k) {
        dense[k] |= other.dense[k];
        depth[k] = std::min(depth[k], other.depth[k]);
    }
    dual |= other.dual;
}

DirectedBlocking MotionMasks::compact(std::uint32_t blocker) const
{
    DirectedBlocking r;
    r.blocker = blocker;
    for (std::size_t k = 0; k < 6; ++k)
        r.dense[k] = CompactMask(dense[k]);
    r.depth = depth;
    r.dual = CompactMask(dual);
    return r;
}

bool motionCandidates(const Sphere& sphere, const PairFrame& frame, const MotionLayout& layout, const MotionAxes& axes)
{
    for (int k = 0; k < 6; ++k)
        if (coneMeetsSphere(sphere, frame.origin, frame.toEntry * axes.direction(k), layout.cone.halfAngle()))
            return true;
    const int n = layout.dualMidpoints;
    for (int j = 0; j < kDualPairs && n > 0; ++j) {
        const auto [ka, kb] = dualPairAxes(j);
        if (stripMeetsSphere(sphere, frame.origin, frame.toEntry * axes.direction(ka),
                             frame.toEntry * axes.direction(kb), layout.midpoint(axes, ka, 0),
                             layout.midpoint(axes, ka, n - 1)))
            return true;
    }
    return false;
}

void sampleMotions(const PrimitiveBvh& bvh, const Sphere* sphere, const PairFrame& frame, const MotionLayout& layout,
                   const MotionAxes& axes, MotionMasks& masks)
{
    const ConeSampler& cone = layout.cone;
    for (int k = 0; k < 6; ++k) {
        const Eigen::Vector3d axis = frame.toEntry * axes.direction(k);
        if (sphere && !coneMeetsSphere(*sphere, frame.origin, axis, cone.halfAngle()))
            continue;
        SampleMask& dense = masks.dense[std::size_t(k)];
        for (std::uint32_t s = 0; s < cone.sampleCount(); ++s) {
            const Eigen::Vector3d d = frame.toEntry * cone.direction(axes, k, s);
            if ((!sphere || rayMeetsSphere(*sphere, frame.origin, d)) && bvh.anyHit(frame.origin, d, Culling::Coverage))
                dense.set(s);
        }
        if (sphere && !rayMeetsSphere(*sphere, frame.origin, axis))
            continue;
        // A ray from outside M enters it first through a primitive facing the origin.
        double depth = bvh.firstHit(frame.origin, axis, Culling::Entering);
        if (!(depth < DirectedBlocking::infinity()) && bvh.anyHit(frame.origin, axis, Culling::Coverage))
            depth = 0;
        double& stored = masks.depth[std::size_t(k)];
        stored = std::min(stored, depth);
    }
    const int n = layout.dualMidpoints;
    for (int j = 0; j < kDualPairs && n > 0; ++j) {
        const auto [ka, kb] = dualPairAxes(j);
        const Eigen::Vector3d a = frame.toEntry * axes.direction(ka), b = frame.toEntry * axes.direction(kb);
        if (sphere && !stripMeetsSphere(*sphere, frame.origin, a, b, layout.midpoint(axes, ka, 0),
                                        layout.midpoint(axes, ka, n - 1)))
            continue;
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector3d origin = frame.origin + layout.midpoint(axes, ka, i) * a;
            if ((!sphere || rayMeetsSphere(*sphere, origin, b)) && bvh.anyHit(origin, b, Culling::Coverage))
                masks.dual.set(std::uint32_t(j * n + i));
        }
    }
}

}  // namespace unbolt::gpu
