// Comparing the engine's broad blocking store with the oracle, sample by sample, and turning
// example assemblies into engine scenes.
#pragma once

#include "oracle.h"

#include "unbolt/examples/assembly.h"
#include "unbolt/gpu/blocking_engine.h"

#include <string>
#include <vector>

namespace unbolt::oracle {

// The oracle's solids for every part: the engine's eroded geometries, placed in the world.
std::vector<OracleSolid> placedSolids(const gpu::Scene& scene, const gpu::BlockingModel& model);

struct Agreement {
    std::size_t pairs = 0;          // ordered pairs compared
    std::size_t samples = 0;        // (pair, sample) comparisons
    std::size_t oracleBlocked = 0;  // of those, blocked according to the oracle
    std::size_t edgeOnly = 0;       // … seen by the edge sweeps alone (no vertex ray hits)
    std::size_t engineBlocked = 0;
    std::size_t mismatches = 0;
    std::string report;  // the first mismatches: pair, sample, direction, the oracle's cases

    std::string summary() const;
};

// model.store.broadMask(a, b).test(s) against the oracle for every ordered pair and sample.
Agreement compareStoreWithOracle(const gpu::Scene& scene, const gpu::BlockingModel& model,
                                 std::size_t reportedMismatches = 12);

// geometries[i] = prepareMesh(meshes[i]).mesh; parts keep their meshes and placements.
gpu::Scene sceneFromAssembly(const examples::Assembly& assembly);

}  // namespace unbolt::oracle
