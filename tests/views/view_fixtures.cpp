// Example projects for the views tests (see view_fixtures.h).
#include "view_fixtures.h"

#include "unbolt/examples/generators.h"
#include "unbolt/model/blocking_scene.h"
#include "unbolt/model/example_assembly.h"
#include "unbolt/model/planning_context.h"

#include <map>
#include <string>

namespace unbolt::views::test {

std::unique_ptr<model::Project> exampleProject(std::string_view kind)
{
    auto project = std::make_unique<model::Project>();
    model::ProjectData data;
    data.assembly = model::assemblyFromExample(examples::generate(kind));
    project->reset(std::move(data));
    return project;
}

std::unique_ptr<model::Project> plannedExampleProject(std::string_view kind)
{
    static std::map<std::string, model::ProjectData, std::less<>> planned;
    auto found = planned.find(kind);
    if (found == planned.end()) {
        model::ProjectData data;
        data.assembly = model::assemblyFromExample(examples::generate(kind));
        data.preprocessing.broadResolution = 11;
        data.preprocessing.denseResolution = 5;
        data.preprocessing.dualMidpoints = 8;
        gpu::BlockingSettings settings = data.preprocessing.blockingSettings();
        settings.backend = gpu::BackendRequest::Cpu;
        data.blocking = model::blockingData(gpu::preprocess(model::blockingScene(data.assembly), settings));
        const model::PlanningContext context(data.assembly, *data.blocking);
        data.sequence = context.planner().plan(data.planConstraints());
        found = planned.emplace(std::string(kind), std::move(data)).first;
    }
    auto project = std::make_unique<model::Project>();
    project->reset(found->second);
    return project;
}

OffscreenExample::OffscreenExample(std::string_view kind)
    : project(exampleProject(kind)), offscreen(project.get(), &selection)
{
}

bool matchesReference(const QImage& actual, const QString& name, QString* message)
{
    return matchesReference(actual, QStringLiteral(UNBOLT_VIEWS_REFERENCE_DIR), name, message);
}

}  // namespace unbolt::views::test
