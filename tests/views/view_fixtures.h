// Shared by the views tests: example assemblies in a project, and comparing rendered images
// with the checked-in references (tests/views/references). UNBOLT_UPDATE_REFERENCES=1 rewrites
// the references; UNBOLT_SCREENSHOT_DIR receives every rendered image (and a difference image
// where a comparison fails) for looking at.
#pragma once

#include "unbolt/model/project.h"
#include "unbolt/views/offscreen_view.h"
#include "unbolt/views/part_selection.h"

#include <QImage>
#include <QString>

#include <memory>
#include <string_view>

namespace unbolt::views::test {

// A project holding the generated example `kind` (press, container, wall, …).
std::unique_ptr<model::Project> exampleProject(std::string_view kind);

// An example project with a selection and an offscreen view of it.
struct OffscreenExample {
    explicit OffscreenExample(std::string_view kind);
    AssemblyView& view() { return offscreen.view(); }
    const model::Assembly& assembly() const { return project->assembly(); }

    std::unique_ptr<model::Project> project;
    PartSelection selection;
    OffscreenView offscreen;
};

// How two images of one size differ: the largest channel difference and the fraction of
// pixels whose difference exceeds the tolerance.
struct ImageDifference {
    int largestChannelDifference = 0;
    double fractionOverTolerance = 0;
};
ImageDifference compareImages(const QImage& actual, const QImage& expected, int tolerance);

// The comparison the reference tests use: a channel may differ by up to 24 on at most 1% of
// the pixels (antialiasing differences between drivers), nothing more.
constexpr int kChannelTolerance = 24;
constexpr double kAllowedFraction = 0.01;
bool closeEnough(const ImageDifference& difference);

// Saves `image` as <name>.png to the screenshot directory, if one is set.
void saveScreenshot(const QImage& image, const QString& name);

// Compares `actual` with references/<name>.png (or rewrites it); false with `message` on a
// mismatch or a missing reference.
bool matchesReference(const QImage& actual, const QString& name, QString* message);

}  // namespace unbolt::views::test
