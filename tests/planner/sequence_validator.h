// An independent check of planned sequences (issue 9): every step is replayed against the
// meshes with the exact oracle of tests/oracle (no C-space primitives, no blocking store), and
// contacts are recomputed from the meshes to catch parts left floating.
#pragma once

#include "oracle.h"

#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/model/planner.h"

#include <map>
#include <string>
#include <vector>

namespace unbolt::planner_tests {

struct ValidationReport {
    std::vector<std::string> collisions;  // a moving part meets a present one along the motion
    std::vector<std::string> floating;    // a step splits a connected component of what remains
    std::vector<std::string> malformed;   // a part moved twice, outside its sub-assembly, …
    std::size_t checkedPairs = 0;         // (moving part, present part, segment) oracle calls

    bool ok() const { return collisions.empty() && floating.empty() && malformed.empty(); }
    std::string summary() const;
};

class SequenceValidator {
public:
    // The oracle works on the engine's eroded geometries of `model` placed as in `scene` (so
    // touching parts may slide); contacts come from the original meshes with δ of `model`.
    SequenceValidator(const gpu::Scene& scene, const gpu::BlockingModel& model);

    ValidationReport validate(const model::PlanResult& result) const;

private:
    // The eroded solid of `part` displaced by `offset` (built once per offset).
    const oracle::OracleSolid& solid(std::uint32_t part, const Eigen::Vector3d& offset) const;

    const gpu::Scene* m_scene;
    const gpu::BlockingModel* m_model;
    std::vector<oracle::OracleSolid> m_solids;
    gpu::ContactGraph m_contacts;
    mutable std::map<std::pair<std::uint32_t, std::array<double, 3>>, oracle::OracleSolid> m_displaced;
};

}  // namespace unbolt::planner_tests
