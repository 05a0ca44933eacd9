// A step's camera (issue 15): the saved one (model::StepCamera, plain numbers in the project)
// turned into the views' Camera and back, and the default when none is saved: the step's
// moving parts, where they start and where they end, framed with some of the assembly around
// them, from the default viewing direction (isometric).
#pragma once

#include "unbolt/model/project_data.h"
#include "unbolt/model/step_presentation.h"
#include "unbolt/views/camera.h"

#include <optional>

namespace unbolt::views {

model::StepCamera stepCamera(const Camera& camera);
// Looks as `saved` does; the world up, viewport and scene bounds stay the camera's own.
void applyStepCamera(Camera& camera, const model::StepCamera& saved);

// What the default camera of step `index` frames: the region its parts change, grown about its
// centre to take in some context (at least a fifth of the assembly's size around it), within
// `drawn` (the bounds of what the picture draws) joined with that region.
gpu::BoundingBox defaultStepFraming(const model::StepPresentation& presentation, std::size_t index,
                                    const gpu::BoundingBox& drawn);

// The step's camera: `saved`, else the default direction fitted to `framing`.
void showStep(Camera& camera, const std::optional<model::StepCamera>& saved, const gpu::BoundingBox& framing);

}  // namespace unbolt::views
