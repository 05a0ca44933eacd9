// The blocking engine's view of an assembly: geometries and rigid placements.
#pragma once

#include "unbolt/gpu/contact_graph.h"
#include "unbolt/gpu/scene.h"
#include "unbolt/model/assembly.h"

#include <optional>

namespace unbolt::model {

gpu::Scene blockingScene(const Assembly& assembly);

// The contact graph alone, with the ε and δ preprocessing would use (DESIGN.md §4): what the
// recurrence search and split stack need before a project has blocking data. Much cheaper
// than preprocessing: no erosion, catalog or sampling.
gpu::ContactGraph contactGraph(const Assembly& assembly, std::optional<double> epsilon = std::nullopt,
                               std::optional<double> contactDelta = std::nullopt);

}  // namespace unbolt::model
