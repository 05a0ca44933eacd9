// What planning a preprocessed project needs, built once from its assembly and blocking data:
// the blocking scene, the prepared geometries for on-demand queries (a fused group's own dense
// and dual samples, custom paths; pair BVHs shared between congruent groups as the catalog
// shares entries), the global motions, and a Planner over them. The CLI, the benchmarks and
// the editor's background planning all plan through one of these, so they give one answer.
#pragma once

#include "unbolt/model/planner.h"
#include "unbolt/model/planner_motions.h"
#include "unbolt/model/project_data.h"

#include <memory>
#include <vector>

namespace unbolt::model {

class PlanningContext {
public:
    // Keeps a reference to `blocking` (its store and contacts), which must outlive the context;
    // the assembly is needed only while constructing. Erodes every geometry again (as
    // preprocessing did) for the on-demand queries. `shareObstacles` false: every pair of an
    // on-demand query builds its own BVH (for measuring what sharing saves).
    PlanningContext(const Assembly& assembly, const BlockingData& blocking, bool shareObstacles = true);
    PlanningContext(const PlanningContext&) = delete;
    PlanningContext& operator=(const PlanningContext&) = delete;

    const gpu::Scene& scene() const { return m_scene; }
    const std::vector<gpu::PreparedGeometry>& geometries() const { return m_geometries; }
    const StoreUnitMotions& motions() const { return *m_motions; }
    const Planner& planner() const { return *m_planner; }

private:
    gpu::Scene m_scene;
    std::vector<gpu::PreparedGeometry> m_geometries;
    std::unique_ptr<StoreUnitMotions> m_motions;
    std::unique_ptr<Planner> m_planner;
};

}  // namespace unbolt::model
