// What planning a preprocessed project needs (see planning_context.h).
#include "unbolt/model/planning_context.h"

#include "unbolt/model/blocking_scene.h"

namespace unbolt::model {

PlanningContext::PlanningContext(const Assembly& assembly, const BlockingData& blocking, bool shareObstacles)
    : m_scene(blockingScene(assembly)), m_geometries(preparedGeometries(m_scene, blocking.geometryReports))
{
    OnDemandGeometry onDemand{&m_scene, &m_geometries, {}, 0.0};
    onDemand.primitives.filter = blocking.filter;
    if (blocking.catalog && shareObstacles)
        onDemand.sharingTolerance = gpu::catalogTolerance(m_scene, blocking.epsilon);
    m_motions = std::make_unique<StoreUnitMotions>(blocking.store, assembly.up, onDemand);
    m_planner = std::make_unique<Planner>(*m_motions, blocking.contacts, partMasses(m_scene));
}

}  // namespace unbolt::model
