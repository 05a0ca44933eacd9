// Table 1 columns of a project (see project_statistics.h).
#include "unbolt/model/project_statistics.h"

#include "unbolt/model/planning_context.h"

#include <chrono>

namespace unbolt::model {

GeometryProblemCounts geometryProblems(const BlockingData& blocking)
{
    GeometryProblemCounts counts;
    for (const gpu::GeometryReport& r : blocking.geometryReports) {
        counts.thin += r.thin ? 1 : 0;
        counts.unEroded += r.status != gpu::ErosionStatus::Eroded ? 1 : 0;
    }
    return counts;
}

double primitiveReduction(const gpu::PreprocessStatistics& s)
{
    return s.primitivesKept.total() ? double(s.primitivesCandidates.total()) / double(s.primitivesKept.total()) : 0.0;
}

int interactionCount(const PlanConstraints& c)
{
    return int(c.partitions.size() + c.designated.size() + c.excluded.size() + c.targets.size() + (c.base ? 1 : 0));
}

std::unique_ptr<LocalUnitMotions> localUnitMotions(const BlockingData& blocking, const Eigen::Vector3d& up)
{
    std::vector<gpu::MotionAxes> axes;
    if (blocking.store.hasMotionSamples())
        for (std::uint32_t p = 0; p < blocking.store.partCount(); ++p)
            axes.push_back(blocking.store.axes(p));
    return std::make_unique<LocalUnitMotions>(
        blocking.contacts, up, blocking.broadResolution > 0 ? blocking.broadResolution : 15, std::move(axes));
}

PlanOptions tableStatisticsOptions(const UnitMotions& local)
{
    PlanOptions options;
    options.localComparison = &local;
    options.tableStatistics = true;
    return options;
}

InterferenceStatistics interferenceStatistics(const ProjectData& data, gpu::TaskControl* control)
{
    const BlockingData& b = *data.blocking;
    const PlanConstraints constraints = data.planConstraints();
    const PlanningContext global(data.assembly, b);
    const std::unique_ptr<LocalUnitMotions> local = localUnitMotions(b, data.assembly.up);
    const Planner& planner = global.planner();
    const PlanResult compared = planner.plan(constraints, control, tableStatisticsOptions(*local));
    const auto start = std::chrono::steady_clock::now();
    const PlanResult plan = planner.plan(constraints, control);
    InterferenceStatistics s;
    s.planSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    s.global = compared.statistics.locallyFreeGloballyBlocked.size();
    s.dual = compared.statistics.neededDual.size();
    s.steps = plan.steps.size();
    s.stuck = plan.stuck.size();
    s.officialOrder = compareWithOfficialOrder(data.assembly, plan);
    return s;
}

}  // namespace unbolt::model
