// Planner test fixtures (see planned_example.h).
#include "planned_example.h"

#include "agreement.h"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace unbolt::planner_tests {

gpu::BlockingSettings coarseSettings(int dualMidpoints)
{
    gpu::BlockingSettings settings;
    settings.broadResolution = 15;
    settings.denseResolution = 3;
    settings.dualMidpoints = dualMidpoints;
    return settings;
}

int PlannedExample::partNamed(const std::string& name) const
{
    for (std::size_t i = 0; i < example.parts.size(); ++i)
        if (example.parts[i].name == name)
            return int(i);
    return -1;
}

namespace {

// Builds the motion queries, planners and validator over planned->scene and planned->model.
std::unique_ptr<PlannedExample> buildPlanners(std::unique_ptr<PlannedExample> planned, const Eigen::Vector3d& up)
{
    const gpu::BlockingSettings& settings = planned->model.settings;
    planned->global = std::make_unique<model::StoreUnitMotions>(
        planned->model.store, up,
        model::OnDemandGeometry{&planned->scene, &planned->model.geometries, settings.primitives});
    std::vector<gpu::MotionAxes> axes;
    for (std::uint32_t p = 0; p < planned->scene.parts.size(); ++p)
        axes.push_back(gpu::partAxes(planned->scene, planned->model.geometries, p));
    planned->local = std::make_unique<model::LocalUnitMotions>(planned->model.contacts, up, settings.broadResolution,
                                                               std::move(axes));
    const std::vector<model::PartMass> masses = model::partMasses(planned->scene);
    planned->planner = std::make_unique<model::Planner>(*planned->global, planned->model.contacts, masses);
    planned->localPlanner = std::make_unique<model::Planner>(*planned->local, planned->model.contacts, masses);
    planned->validator = std::make_unique<SequenceValidator>(planned->scene, planned->model);
    return planned;
}

// Preprocesses planned->scene and builds the motion queries, planners and validator over it.
std::unique_ptr<PlannedExample> preprocessAndPlan(std::unique_ptr<PlannedExample> planned, const Eigen::Vector3d& up,
                                                  const gpu::BlockingSettings& settings)
{
    const auto t0 = std::chrono::steady_clock::now();
    planned->model = gpu::preprocess(planned->scene, settings);
    const auto t1 = std::chrono::steady_clock::now();
    planned = buildPlanners(std::move(planned), up);
    const auto t2 = std::chrono::steady_clock::now();
    if (std::getenv("UNBOLT_PLANNER_TIMING"))
        std::fprintf(stderr, "preprocess %.2f s (sampling %.2f), validator setup %.2f s\n",
                     std::chrono::duration<double>(t1 - t0).count(), planned->model.statistics.secondsSampling,
                     std::chrono::duration<double>(t2 - t1).count());
    return planned;
}

}  // namespace

std::unique_ptr<PlannedExample> planExample(examples::Assembly example, const gpu::BlockingSettings& settings)
{
    auto planned = std::make_unique<PlannedExample>();
    planned->example = std::move(example);
    planned->scene = oracle::sceneFromAssembly(planned->example);
    const Eigen::Vector3d up = planned->example.up;
    return preprocessAndPlan(std::move(planned), up, settings);
}

std::unique_ptr<PlannedExample> planScene(gpu::Scene scene, const Eigen::Vector3d& up,
                                          const gpu::BlockingSettings& settings)
{
    auto planned = std::make_unique<PlannedExample>();
    planned->scene = std::move(scene);
    return preprocessAndPlan(std::move(planned), up, settings);
}

std::unique_ptr<PlannedExample> planPreprocessed(gpu::Scene scene, gpu::BlockingModel model, const Eigen::Vector3d& up)
{
    auto planned = std::make_unique<PlannedExample>();
    planned->scene = std::move(scene);
    planned->model = std::move(model);
    return buildPlanners(std::move(planned), up);
}

std::string partList(const std::vector<std::uint32_t>& parts)
{
    std::string text;
    for (std::uint32_t p : parts)
        text += ' ' + std::to_string(p);
    return text;
}

std::string describe(const model::PlanResult& result)
{
    std::ostringstream out;
    for (std::size_t i = 0; i < result.steps.size(); ++i) {
        const model::PlanStep& s = result.steps[i];
        out << "  " << i << ": {";
        for (std::size_t k = 0; k < s.parts.size(); ++k)
            out << (k ? "," : "") << s.parts[k];
        out << "} " << model::motionSourceName(s.motion.source);
        for (const gpu::PathSegment& seg : s.motion.segments)
            out << " (" << seg.direction.x() << ", " << seg.direction.y() << ", " << seg.direction.z() << ")x"
                << seg.length;
        if (s.parent >= 0)
            out << " [in step " << s.parent << "]";
        out << " blocked by" << partList(s.blockers) << '\n';
    }
    out << "  remaining:" << partList(result.remaining);
    for (const model::StuckUnit& u : result.stuck) {
        out << "\n  stuck {";
        for (std::size_t k = 0; k < u.parts.size(); ++k)
            out << (k ? "," : "") << u.parts[k];
        out << "} by";
        for (std::uint32_t b : u.blockedBy)
            out << ' ' << b;
    }
    if (result.interlocking) {
        out << "\n  interlocking:";
        for (std::uint32_t p : result.interlocking->parts)
            out << ' ' << p;
        out << (result.interlocking->verified ? " (verified)" : " (cycle only)");
    }
    return out.str();
}

}  // namespace unbolt::planner_tests
