// What planning a preprocessed project needs (see planning_context.h).
#include "unbolt/model/planning_context.h"

#include "unbolt/model/blocking_scene.h"

namespace unbolt::model {

namespace {

PreprocessedBlocking preprocessedBlocking(const BlockingData& blocking)
{
    return {&blocking.store,  &blocking.contacts, &blocking.geometryReports,
            blocking.epsilon, blocking.catalog,   blocking.filter};
}

}  // namespace

PlanningContext::PlanningContext(const Assembly& assembly, const BlockingData& blocking, bool shareObstacles)
    : PlanningCore(blockingScene(assembly), assembly.up, preprocessedBlocking(blocking), shareObstacles)
{
}

}  // namespace unbolt::model
