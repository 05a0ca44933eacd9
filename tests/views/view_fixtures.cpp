// Example projects for the views tests (see view_fixtures.h).
#include "view_fixtures.h"

#include "unbolt/examples/generators.h"
#include "unbolt/model/example_assembly.h"

namespace unbolt::views::test {

std::unique_ptr<model::Project> exampleProject(std::string_view kind)
{
    auto project = std::make_unique<model::Project>();
    model::ProjectData data;
    data.assembly = model::assemblyFromExample(examples::generate(kind));
    project->reset(std::move(data));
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
