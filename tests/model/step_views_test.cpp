// The steps' views (issue 15): cameras, callouts and display settings of steps and the
// project's default display, saved and reopened exactly, edited as undo commands that come
// back exactly, and kept over a re-import where their parts still exist (a callout of a removed
// part is reported as not kept).
#include "project_fixtures.h"

#include "unbolt/model/project.h"
#include "unbolt/model/project_file.h"
#include "unbolt/model/reimport.h"
#include "unbolt/model/step_view_commands.h"

#include <gtest/gtest.h>

#include <QTemporaryDir>

namespace unbolt::model {
namespace {

StepCamera oddCamera()
{
    StepCamera c;
    c.pivot = Eigen::Vector3d(0.1, -2.0 / 3.0, 1e-7);
    c.back = Eigen::Vector3d(1, 2, 3).normalized();
    c.up = Eigen::Vector3d(0, 1, -2.0 / 3.0).normalized();
    c.distance = 12.345678901234567;
    c.fieldOfView = 0.4363323129985824;
    c.orthographic = true;
    return c;
}

// The container with views on its first two steps and a default display of its own.
ProjectData containerWithViews()
{
    ProjectData d = test::richContainer();
    EXPECT_TRUE(d.sequence && d.sequence->steps.size() >= 2);
    const StepKey first = d.sequence->steps[0].parts;
    const StepKey second = d.sequence->steps[1].parts;
    StepView& a = d.stepViews[first];
    a.camera = oddCamera();
    a.callouts = {{first.front(), QStringLiteral("Lift here — gently"), 0.25, -0.1},
                  {second.front(), QStringLiteral("Stays"), -1.0 / 3.0, 0.2}};
    StepView& b = d.stepViews[second];
    b.display = StepDisplay{true, ContextDisplay::Hidden, 0.35, RemovedDisplay::Ghosted};
    d.stepDisplay = StepDisplay{false, ContextDisplay::Normal, 0.5, RemovedDisplay::Ghosted};
    return d;
}

TEST(StepViews, SaveAndReopenGiveTheSameProject)
{
    const ProjectData d = containerWithViews();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("views.unbolt"));
    saveProjectFile(path, d);
    const ProjectData reopened = readProjectFile(path);
    EXPECT_TRUE(sameProject(d, reopened));
    EXPECT_EQ(reopened.stepViews, d.stepViews);
    EXPECT_EQ(reopened.stepDisplay, d.stepDisplay);
    // A project without views (as files written before there were any) opens with none.
    ProjectData plain = d;
    plain.stepViews.clear();
    plain.stepDisplay = StepDisplay();
    saveProjectFile(path, plain);
    const ProjectData reopenedPlain = readProjectFile(path);
    EXPECT_TRUE(reopenedPlain.stepViews.empty());
    EXPECT_EQ(reopenedPlain.stepDisplay, StepDisplay());
    EXPECT_TRUE(sameProject(plain, reopenedPlain));
}

TEST(StepViews, EditsAreUndoCommandsThatComeBackExactly)
{
    Project project;
    project.reset(test::richContainer());
    const ProjectData original = project.data();
    const StepKey step = original.sequence->steps[0].parts;
    QUndoStack* stack = project.undoStack();

    saveStepCamera(&project, step, oddCamera());
    addCallout(&project, step, {step.front(), QStringLiteral("Here"), 0.1, 0.1});
    addCallout(&project, step, {step.front(), QStringLiteral("And here"), -0.1, 0.1});
    editCallout(&project, step, 0, QStringLiteral("Just here"));
    removeCallout(&project, step, 1);
    setStepDisplay(&project, step, StepDisplay{true, ContextDisplay::Hidden, 2.0, RemovedDisplay::Ghosted});
    stack->push(
        new SetDefaultStepDisplayCommand(&project, {true, ContextDisplay::Normal, 0.3, RemovedDisplay::Hidden}));
    resetStepCamera(&project, step);
    EXPECT_EQ(stack->count(), 8);
    EXPECT_EQ(stack->text(0), QStringLiteral("Save View for Step"));
    const StepView& view = project.data().stepViews.at(step);
    EXPECT_FALSE(view.camera);
    ASSERT_EQ(view.callouts.size(), 1u);
    EXPECT_EQ(view.callouts.front().text, QStringLiteral("Just here"));
    ASSERT_TRUE(view.display);
    EXPECT_EQ(view.display->fadedOpacity, kMaxFadedOpacity);  // clamped
    EXPECT_EQ(stepDisplayOf(project.data(), step).context, ContextDisplay::Hidden);
    EXPECT_EQ(stepDisplayOf(project.data(), original.sequence->steps[1].parts).context, ContextDisplay::Normal);
    const ProjectData edited = project.data();

    // Undo everything, redo everything, undo again: exact each time.
    while (stack->canUndo())
        stack->undo();
    EXPECT_TRUE(sameProject(project.data(), original));
    EXPECT_TRUE(project.data().stepViews.empty());  // no empty entries left behind
    while (stack->canRedo())
        stack->redo();
    EXPECT_TRUE(sameProject(project.data(), edited));
    stack->setIndex(1);
    EXPECT_EQ(stepViewOf(project.data(), step).camera, oddCamera());
    // An edit that changes nothing is no undo step.
    saveStepCamera(&project, step, oddCamera());
    EXPECT_EQ(stack->count(), 8);
}

TEST(StepViews, ReimportKeepsTheViewsOfStepsWhosePartsRemain)
{
    ProjectData d = test::exampleProject("valve");
    const auto n = std::uint32_t(d.assembly.parts.size());
    d.stepViews[{1, 2}] = {
        oddCamera(), {{1, QStringLiteral("kept"), 0.1, 0.1}, {n - 1, QStringLiteral("gone"), 0, 0}}, std::nullopt};
    d.stepViews[{n - 1}] = {std::nullopt, {{n - 1, QStringLiteral("also gone"), 0, 0}}, std::nullopt};
    d.stepDisplay.context = ContextDisplay::Hidden;
    Assembly revised = d.assembly;
    revised.parts.pop_back();
    ReimportReport report;
    const ProjectData r = reimported(d, revised, &report);
    ASSERT_EQ(r.stepViews.size(), 1u);
    const StepView& kept = r.stepViews.at({1, 2});
    EXPECT_EQ(kept.camera, oddCamera());
    ASSERT_EQ(kept.callouts.size(), 1u);
    EXPECT_EQ(kept.callouts.front().text, QStringLiteral("kept"));
    EXPECT_EQ(r.stepDisplay.context, ContextDisplay::Hidden);
    const QString notKept = report.notKept.join(QLatin1Char('\n'));
    EXPECT_TRUE(notKept.contains(QStringLiteral("Callout \"gone\""))) << notKept.toStdString();
    EXPECT_TRUE(notKept.contains(QStringLiteral("View of a step"))) << notKept.toStdString();
}

}  // namespace
}  // namespace unbolt::model
