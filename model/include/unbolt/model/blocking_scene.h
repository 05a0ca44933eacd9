// The blocking engine's view of an assembly: geometries and rigid placements.
#pragma once

#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/gpu/contact_graph.h"
#include "unbolt/gpu/scene.h"
#include "unbolt/model/assembly.h"

#include <optional>

namespace unbolt::model {

// The geometries' blocking meshes (their closed copies where they have them), each with the
// erosion it already has (gpu::Scene::alreadyEroded), and the parts.
gpu::Scene blockingScene(const Assembly& assembly);

// The erosion `geometry`'s blocking mesh already has: its closing's where it has a closed copy.
double blockingMeshErosion(const Geometry& geometry);

// The erosion of projects saved before the closed copies, whose shown LDraw meshes are the
// eroded ones and only Assembly::importErosion says by how much: that, where no blocking mesh
// records its own erosion; else 0 (the contact graph then allows each pair for its own two,
// gpu::pairDelta()).
double legacyImportErosion(const Assembly& assembly);

// The contact tolerance δ preprocessing uses for `assembly`: the engine's default for the ε
// (given or its default), widened by twice legacyImportErosion(), so that such closed parts
// which touch still read as in contact.
double contactDelta(const Assembly& assembly, std::optional<double> epsilon = std::nullopt,
                    const gpu::ErosionDefaults& erosion = {});

// `settings` for preprocessing `assembly`: with contactDelta() where they leave δ to the engine
// and the assembly is such an older project.
gpu::BlockingSettings blockingSettings(const Assembly& assembly, gpu::BlockingSettings settings);

// The contact graph alone, with the ε and δ preprocessing would use (DESIGN.md §4): what the
// recurrence search and split stack need before a project has blocking data. Much cheaper
// than preprocessing: no erosion, catalog or sampling.
gpu::ContactGraph contactGraph(const Assembly& assembly, std::optional<double> epsilon = std::nullopt,
                               std::optional<double> contactDelta = std::nullopt);

}  // namespace unbolt::model
