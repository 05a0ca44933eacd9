// Planning a preprocessed scene without the project document (see planning_core.h).
#include "unbolt/model/planning_core.h"

namespace unbolt::model {

PreprocessedBlocking PreprocessedBlocking::of(const gpu::BlockingModel& model)
{
    return {&model.store,  &model.contacts,        &model.geometryReports,
            model.epsilon, model.settings.catalog, model.settings.primitives.filter};
}

PlanningCore::PlanningCore(gpu::Scene scene, const Eigen::Vector3d& up, const PreprocessedBlocking& blocking,
                           bool shareObstacles)
    : m_scene(std::move(scene)), m_geometries(preparedGeometries(m_scene, *blocking.geometryReports))
{
    OnDemandGeometry onDemand{&m_scene, &m_geometries, {}, 0.0};
    onDemand.primitives.filter = blocking.filter;
    if (blocking.catalog && shareObstacles)
        onDemand.sharingTolerance = gpu::catalogTolerance(m_scene, blocking.epsilon);
    m_motions = std::make_unique<StoreUnitMotions>(*blocking.store, up, onDemand);
    m_planner = std::make_unique<Planner>(*m_motions, *blocking.contacts, partMasses(m_scene));
}

}  // namespace unbolt::model
