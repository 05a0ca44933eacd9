// Shared by the views tests: example assemblies in a project, and comparing rendered images
// with the checked-in references of tests/views/references (reference_images.h).
#pragma once

#include "unbolt/model/project.h"
#include "unbolt/views/offscreen_view.h"
#include "unbolt/views/part_selection.h"

#include "reference_images.h"

#include <QImage>
#include <QString>

#include <memory>
#include <string_view>

namespace unbolt::views::test {

// A project holding the generated example `kind` (press, container, wall, …).
std::unique_ptr<model::Project> exampleProject(std::string_view kind);

// The example `kind` preprocessed at coarse settings and planned (computed once per kind), as a
// project with its sequence: for the sequence views.
std::unique_ptr<model::Project> plannedExampleProject(std::string_view kind);

// An example project with a selection and an offscreen view of it.
struct OffscreenExample {
    explicit OffscreenExample(std::string_view kind);
    AssemblyView& view() { return offscreen.view(); }
    const model::Assembly& assembly() const { return project->assembly(); }

    std::unique_ptr<model::Project> project;
    PartSelection selection;
    OffscreenView offscreen;
};

// Compares `actual` with tests/views/references/<name>.png (see reference_images.h).
bool matchesReference(const QImage& actual, const QString& name, QString* message);

}  // namespace unbolt::views::test
