// Planning a preprocessed scene without the project document: the blocking scene, the
// prepared geometries for on-demand queries (a fused group's own dense and dual samples,
// custom paths; pair BVHs shared between congruent groups as the catalog shares entries), the
// global motions, and a Planner over them. No Qt: the GPU machine builds it with the blocking
// engine, so `unbolt-bench plan` runs there too. PlanningContext builds one from a project.
#pragma once

#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/model/planner.h"
#include "unbolt/model/planner_motions.h"

#include <Eigen/Core>

#include <memory>
#include <vector>

namespace unbolt::model {

// What planning reads of preprocessing's results; the store and contacts are referenced, not
// copied, and must outlive the PlanningCore.
struct PreprocessedBlocking {
    const gpu::BlockingStore* store = nullptr;
    const gpu::ContactGraph* contacts = nullptr;
    const std::vector<gpu::GeometryReport>* geometryReports = nullptr;
    double epsilon = 0;
    bool catalog = true;
    bool filter = true;

    static PreprocessedBlocking of(const gpu::BlockingModel& model);
};

class PlanningCore {
public:
    // Erodes every geometry again (as preprocessing did) for the on-demand queries.
    // `shareObstacles` false: every pair of an on-demand query builds its own BVH (for
    // measuring what sharing saves).
    PlanningCore(gpu::Scene scene, const Eigen::Vector3d& up, const PreprocessedBlocking& blocking,
                 bool shareObstacles = true);
    PlanningCore(const PlanningCore&) = delete;
    PlanningCore& operator=(const PlanningCore&) = delete;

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
