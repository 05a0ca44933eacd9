// The author's steps (step_authoring.h): identical steps grouped on the generated valve and
// press, an order the blocking forbids refused with its reason, merge, split and move as undo
// commands that come back exactly, the arrangement saved and kept over a re-plan.
#include "project_fixtures.h"

#include "unbolt/model/document_commands.h"
#include "unbolt/model/planning_context.h"
#include "unbolt/model/project_file.h"
#include "unbolt/model/sequence_step_model.h"
#include "unbolt/model/step_authoring.h"
#include "unbolt/model/step_tools.h"

#include <gtest/gtest.h>

#include <QMimeData>
#include <QTemporaryDir>

#include <algorithm>
#include <map>
#include <memory>

namespace unbolt::model {
namespace {

// A generated example preprocessed at coarse settings and planned (computed once per kind).
const ProjectData& planned(const std::string& kind)
{
    static std::map<std::string, ProjectData> cache;
    const auto it = cache.find(kind);
    if (it != cache.end())
        return it->second;
    ProjectData d = test::preprocessed(test::exampleProject(kind.c_str()), 15);
    const PlanningContext context(d.assembly, *d.blocking);
    d.sequence = context.planner().plan(d.planConstraints());
    return cache.emplace(kind, std::move(d)).first->second;
}

TEST(StepAuthoring, NoEditsShowTheComputedSequence)
{
    const ProjectData& d = planned("valve");
    const AuthoredSequence s = authoredSequence(d);
    ASSERT_EQ(s.steps.size(), d.sequence->steps.size());
    EXPECT_TRUE(samePlan(s.plan, *d.sequence));
    for (std::size_t r = 0; r < s.steps.size(); ++r) {
        EXPECT_EQ(s.steps[r].planSteps, std::vector<std::size_t>{r});
        EXPECT_EQ(s.steps[r].key, d.sequence->steps[r].parts);
    }
    EXPECT_TRUE(s.problems.empty());
    // The planner's own order passes the blocking check.
    std::vector<std::size_t> order(s.steps.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    for (const OrderProblem& p : orderProblems(*d.sequence, order, &d.blocking->contacts)) {
        EXPECT_NE(p.kind, OrderProblem::Kind::Blocked) << describeProblem(d.assembly, p).toStdString();
        EXPECT_NE(p.kind, OrderProblem::Kind::BeforeSubAssembly) << describeProblem(d.assembly, p).toStdString();
    }
}

class Grouping : public testing::TestWithParam<const char*> {};

TEST_P(Grouping, IdenticalStepsBecomeOneStep)
{
    ProjectData d = planned(GetParam());
    const AuthoredSequence computed = authoredSequence(d);
    int groups = 0;
    const StepEditOutcome outcome = groupIdenticalSteps(d, &groups);
    ASSERT_TRUE(outcome.edits) << outcome.refusal.toStdString();
    EXPECT_GE(groups, 1);
    d.stepEdits = *outcome.edits;
    const AuthoredSequence grouped = authoredSequence(d);
    EXPECT_LT(grouped.steps.size(), computed.steps.size());
    for (const OrderProblem& p : grouped.problems)
        ADD_FAILURE() << describeProblem(d.assembly, p).toStdString();
    std::size_t planSteps = 0, largest = 0;
    for (const AuthoredStep& s : grouped.steps) {
        planSteps += s.planSteps.size();
        if (!s.grouped())
            continue;
        largest = std::max(largest, s.planSteps.size());
        // Instances of one constellation: the same geometries, the same level, the same motion
        // (in the world or in the parts' frames).
        const PlanStep& first = d.sequence->steps[s.planSteps.front()];
        for (std::size_t i : s.planSteps) {
            const PlanStep& other = d.sequence->steps[i];
            ASSERT_EQ(other.parts.size(), first.parts.size());
            for (std::size_t k = 0; k < first.parts.size(); ++k)
                EXPECT_EQ(d.assembly.parts[other.parts[k]].geometry, d.assembly.parts[first.parts[k]].geometry);
            EXPECT_EQ(other.parent, first.parent);
            EXPECT_EQ(other.motion.segments.size(), first.motion.segments.size());
        }
        if (s.presentedCount == 1) {
            EXPECT_EQ(grouped.plan.steps[s.presented].parts, s.key);  // drawn moving together
        }
        if (first.parts.size() == 1) {
            const QString label = stepPartsLabel(d.assembly, s.key, s.planSteps.size());
            EXPECT_TRUE(label.contains(QStringLiteral("×"))) << label.toStdString();
        }
    }
    EXPECT_EQ(planSteps, d.sequence->steps.size());  // every plan step shown once
    // The valve's bonnet and flanges have four bolts or screws each; the press two cap screws
    // and two cover screws.
    EXPECT_GE(largest, std::string(GetParam()) == "valve" ? 4u : 2u);
    // Grouping again finds nothing new.
    EXPECT_FALSE(groupIdenticalSteps(d).edits);
}

INSTANTIATE_TEST_SUITE_P(Examples, Grouping, testing::Values("valve", "press"));

// A step and a step that removes one of its blockers, in the computed order.
struct BlockedPair {
    std::size_t step = 0, blocker = 0;
    std::uint32_t part = 0;
};

std::optional<BlockedPair> blockedPair(const PlanResult& plan)
{
    for (std::size_t s = 0; s < plan.steps.size(); ++s)
        for (std::uint32_t b : plan.steps[s].blockers)
            for (std::size_t t = 0; t < s; ++t)
                if (plan.steps[t].parent == plan.steps[s].parent &&
                    std::binary_search(plan.steps[t].parts.begin(), plan.steps[t].parts.end(), b))
                    return BlockedPair{s, t, b};
    return std::nullopt;
}

TEST(StepAuthoring, AnOrderTheBlockingForbidsIsRefusedWithItsReason)
{
    for (const char* kind : {"valve", "press"}) {
        SCOPED_TRACE(kind);
        const ProjectData& d = planned(kind);
        const std::optional<BlockedPair> pair = blockedPair(*d.sequence);
        ASSERT_TRUE(pair);
        // Taking the step out before the one that removes its blocker.
        const StepEditOutcome early = moveSteps(d, {pair->step}, pair->blocker);
        EXPECT_FALSE(early.edits);
        EXPECT_TRUE(early.refusal.contains(d.assembly.parts[pair->part].name)) << early.refusal.toStdString();
        EXPECT_TRUE(std::binary_search(early.offending.begin(), early.offending.end(), pair->part));
        // Or the blocker after it.
        EXPECT_FALSE(moveSteps(d, {pair->blocker}, pair->step + 1).edits);
        // Merging them runs the blocker first: allowed.
        const StepEditOutcome merged = mergeSteps(d, {pair->blocker, pair->step});
        if (pair->step == pair->blocker + 1) {
            EXPECT_TRUE(merged.edits) << merged.refusal.toStdString();
        }
        // The problem itself, as orderProblems reports it.
        std::vector<std::size_t> order(d.sequence->steps.size());
        for (std::size_t i = 0; i < order.size(); ++i)
            order[i] = i;
        std::swap(order[pair->step], order[pair->blocker]);
        const std::vector<OrderProblem> problems = orderProblems(*d.sequence, order, &d.blocking->contacts);
        EXPECT_TRUE(std::any_of(problems.begin(), problems.end(), [&](const OrderProblem& p) {
            return p.kind == OrderProblem::Kind::Blocked && p.step == d.sequence->steps[pair->step].parts &&
                   std::binary_search(p.parts.begin(), p.parts.end(), pair->part);
        }));
    }
}

TEST(StepAuthoring, TakingOutWhatHoldsTheRestTogetherLeavesItFloating)
{
    // A chain 0 – 1 – 2: taking 1 out before 2 leaves 2 touching nothing.
    PlanResult plan;
    plan.steps.push_back({{2}, translationMotion(MotionSource::Broad, 0, Eigen::Vector3d::UnitY()), {}, -1, 0});
    plan.steps.push_back({{1}, translationMotion(MotionSource::Broad, 0, Eigen::Vector3d::UnitY()), {}, -1, 0});
    plan.remaining = {0};
    gpu::ContactGraph contacts;
    contacts.partCount = 3;
    contacts.neighbours = {{1}, {0, 2}, {1}};
    EXPECT_TRUE(orderProblems(plan, {0, 1}, &contacts).empty());
    const std::vector<OrderProblem> problems = orderProblems(plan, {1, 0}, &contacts);
    ASSERT_EQ(problems.size(), 1u);
    EXPECT_EQ(problems[0].kind, OrderProblem::Kind::LeavesFloating);
    EXPECT_EQ(problems[0].step, StepKey{1});
    EXPECT_EQ(problems[0].parts, std::vector<std::uint32_t>{2});
}

TEST(StepAuthoring, EditsAreUndoCommandsThatComeBackExactly)
{
    Project project;
    project.reset(planned("valve"));
    SequenceStepModel steps(&project);
    const ProjectData original = project.data();
    const int computedRows = steps.rowCount();
    ASSERT_TRUE(steps.groupIdenticalSteps());
    const ProjectData grouped = project.data();
    EXPECT_LT(steps.rowCount(), computedRows);
    // Split the first group, then merge it back.
    std::size_t groupRow = 0;
    while (!steps.sequence().steps[groupRow].grouped())
        ++groupRow;
    const std::size_t members = steps.sequence().steps[groupRow].planSteps.size();
    ASSERT_TRUE(steps.splitStep(groupRow));
    EXPECT_EQ(steps.rowCount(), int(grouped.stepEdits.steps.size() + members - 1));
    const ProjectData split = project.data();
    std::vector<std::size_t> rows(members);
    for (std::size_t k = 0; k < members; ++k)
        rows[k] = groupRow + k;
    ASSERT_TRUE(steps.mergeSteps(rows));
    EXPECT_TRUE(sameProject(project.data(), grouped));
    // A legal move: some step can trade places with its neighbour.
    bool moved = false;
    for (std::size_t r = 0; r + 1 < std::size_t(steps.rowCount()) && !moved; ++r)
        moved = steps.moveSteps({r + 1}, r);
    EXPECT_TRUE(moved);
    const ProjectData afterMove = project.data();
    QUndoStack* stack = project.undoStack();
    stack->undo();
    EXPECT_TRUE(sameProject(project.data(), grouped));
    stack->undo();
    EXPECT_TRUE(sameProject(project.data(), split));
    stack->undo();
    stack->undo();
    EXPECT_TRUE(sameProject(project.data(), original));
    EXPECT_EQ(steps.rowCount(), computedRows);
    while (stack->canRedo())
        stack->redo();
    EXPECT_TRUE(sameProject(project.data(), afterMove));
    // Reset goes back to the computed steps, as one more command.
    ASSERT_TRUE(steps.resetArrangement());
    EXPECT_TRUE(project.data().stepEdits.empty());
    stack->undo();
    EXPECT_TRUE(sameProject(project.data(), afterMove));
}

TEST(StepAuthoring, RefusedEditsPushNothingAndSayWhy)
{
    Project project;
    project.reset(planned("press"));
    SequenceStepModel steps(&project);
    const std::optional<BlockedPair> pair = blockedPair(*project.data().sequence);
    ASSERT_TRUE(pair);
    QString reason;
    std::vector<std::uint32_t> parts;
    QObject::connect(&steps, &SequenceStepModel::editRefused,
                     [&](const QString& r, const std::vector<std::uint32_t>& p) {
                         reason = r;
                         parts = p;
                     });
    EXPECT_FALSE(steps.moveSteps({pair->step}, pair->blocker));
    EXPECT_EQ(project.undoStack()->count(), 0);
    EXPECT_FALSE(reason.isEmpty());
    EXPECT_TRUE(std::binary_search(parts.begin(), parts.end(), pair->part));
    // A drag and drop is the same move.
    std::unique_ptr<QMimeData> mime(steps.mimeData({steps.index(int(pair->step), 0)}));
    reason.clear();
    steps.dropMimeData(mime.get(), Qt::MoveAction, int(pair->blocker), 0, {});
    EXPECT_FALSE(reason.isEmpty());
    EXPECT_EQ(project.undoStack()->count(), 0);
    // A legal drop moves the row.
    bool moved = false;
    for (int r = 0; r + 1 < steps.rowCount() && !moved; ++r) {
        std::unique_ptr<QMimeData> m(steps.mimeData({steps.index(r + 1, 0)}));
        steps.dropMimeData(m.get(), Qt::MoveAction, r, 0, {});
        moved = project.undoStack()->count() == 1;
    }
    EXPECT_TRUE(moved);
}

TEST(StepAuthoring, TheArrangementIsSavedAndReopened)
{
    ProjectData d = planned("valve");
    const StepEditOutcome outcome = groupIdenticalSteps(d);
    ASSERT_TRUE(outcome.edits);
    d.stepEdits = *outcome.edits;
    const AuthoredSequence s = authoredSequence(d);
    const auto group = std::find_if(s.steps.begin(), s.steps.end(), [](const AuthoredStep& a) { return a.grouped(); });
    ASSERT_NE(group, s.steps.end());
    d.annotations[group->key] = {QStringLiteral("Undo the bolts"), QStringLiteral("All four, crosswise.")};
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("authored.unbolt"));
    saveProjectFile(path, d);
    const ProjectData reopened = readProjectFile(path);
    EXPECT_TRUE(sameProject(d, reopened));
    EXPECT_EQ(reopened.stepEdits, d.stepEdits);
    const std::vector<StepSheet> sheets = stepSheets(reopened, authoredSequence(reopened));
    ASSERT_EQ(sheets.size(), s.steps.size());
    const StepSheet& sheet = sheets[std::size_t(group - s.steps.begin())];
    EXPECT_EQ(sheet.title, QStringLiteral("Undo the bolts"));
    EXPECT_EQ(sheet.notes, QStringLiteral("All four, crosswise."));
    EXPECT_EQ(sheet.parts, group->key);
}

TEST(StepAuthoring, TheArrangementSurvivesARePlanByParts)
{
    ProjectData d = planned("valve");
    const StepEditOutcome outcome = groupIdenticalSteps(d);
    ASSERT_TRUE(outcome.edits);
    d.stepEdits = *outcome.edits;
    const AuthoredSequence before = authoredSequence(d);
    // The same steps computed again: the same arrangement.
    ProjectData again = d;
    again.sequence = planned("valve").sequence;
    EXPECT_EQ(authoredSequence(again).steps.size(), before.steps.size());
    // A re-plan without the last top-level step that has no sub-assembly steps: the others keep
    // their places and groups, and nothing is shown twice.
    PlanResult plan = *d.sequence;
    std::size_t dropped = plan.steps.size();
    for (std::size_t i = plan.steps.size(); i-- > 0 && dropped == plan.steps.size();)
        if (plan.steps[i].parent < 0 &&
            std::none_of(plan.steps.begin(), plan.steps.end(), [&](const PlanStep& s) { return s.parent == int(i); }))
            dropped = i;
    ASSERT_LT(dropped, plan.steps.size());
    const StepKey droppedKey = plan.steps[dropped].parts;
    plan.steps.erase(plan.steps.begin() + std::ptrdiff_t(dropped));
    for (PlanStep& s : plan.steps)
        if (s.parent > int(dropped))
            --s.parent;
    const AuthoredSequence after = authoredSequence(plan, d.stepEdits, &d.blocking->contacts);
    std::size_t shown = 0;
    for (const AuthoredStep& a : after.steps)
        shown += a.planSteps.size();
    EXPECT_EQ(shown, plan.steps.size());
    std::size_t groupsBefore = 0, groupsAfter = 0;
    for (const AuthoredStep& a : before.steps)
        groupsBefore += a.grouped() && !std::includes(a.key.begin(), a.key.end(), droppedKey.begin(), droppedKey.end());
    for (const AuthoredStep& a : after.steps)
        groupsAfter += a.grouped();
    EXPECT_GE(groupsAfter, groupsBefore);
}

TEST(StepTools, ToolsOfAStepAreUndoableAndSaved)
{
    Project project;
    project.reset(planned("valve"));
    SequenceStepModel steps(&project);
    const ProjectData original = project.data();
    steps.setTool(0, StepTool::HexKey, true, QStringLiteral("4 mm"));
    steps.setTool(0, StepTool::Unscrew, true);
    const StepKey key = steps.sequence().steps[0].key;
    ASSERT_EQ(project.data().stepTools.count(key), 1u);
    const StepTools& tools = project.data().stepTools.at(key);
    // In the order of the icon set, the size kept, the step's motion remembered.
    ASSERT_EQ(tools.uses.size(), 2u);
    EXPECT_EQ(tools.uses[0], (ToolUse{StepTool::Unscrew, QString()}));
    EXPECT_EQ(tools.uses[1], (ToolUse{StepTool::HexKey, QStringLiteral("4 mm")}));
    ASSERT_FALSE(tools.directions.empty());
    EXPECT_TRUE(tools.directions.front().isApprox(project.data().sequence->steps[0].motion.segments.front().direction));
    EXPECT_EQ(steps.index(0, SequenceStepModel::ToolsColumn).data().toString(),
              QStringLiteral("Unscrew, Hex key 4 mm"));
    EXPECT_EQ(steps.index(0, SequenceStepModel::ToolsColumn).data(ToolsRole).toList().size(), 2);
    steps.setToolAvailable(StepTool::Screwdriver, false);
    steps.setToolAvailable(StepTool::Lift, false);  // an action: never unavailable
    EXPECT_EQ(project.data().unavailableTools, std::vector<StepTool>{StepTool::Screwdriver});
    const ProjectData edited = project.data();
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("tools.unbolt"));
    saveProjectFile(path, edited);
    EXPECT_TRUE(sameProject(readProjectFile(path), edited));
    project.undoStack()->undo();
    project.undoStack()->undo();
    project.undoStack()->undo();
    EXPECT_TRUE(sameProject(project.data(), original));
    EXPECT_TRUE(project.data().stepTools.empty());
    while (project.undoStack()->canRedo())
        project.undoStack()->redo();
    EXPECT_TRUE(sameProject(project.data(), edited));
}

TEST(StepTools, AnUnavailableToolExcludesTheMotionOfTheStepsThatNeedIt)
{
    ProjectData d = planned("valve");
    const AuthoredSequence sequence = authoredSequence(d);
    // The first step of a single part that moves straight: say it needs a screwdriver.
    const auto step = std::find_if(sequence.steps.begin(), sequence.steps.end(), [&](const AuthoredStep& s) {
        return s.key.size() == 1 && d.sequence->steps[s.planSteps.front()].motion.isTranslation();
    });
    ASSERT_NE(step, sequence.steps.end());
    const std::uint32_t part = step->key.front();
    const Eigen::Vector3d direction = d.sequence->steps[step->planSteps.front()].motion.segments.front().direction;
    d.stepTools[step->key] = stepTools(*d.sequence, *step, {{StepTool::Screwdriver, QString()}});
    EXPECT_TRUE(d.planConstraints().partExcluded.empty());  // the screwdriver is at hand
    d.unavailableTools = {StepTool::Wrench};
    EXPECT_TRUE(d.planConstraints().partExcluded.empty());  // another tool is missing
    d.unavailableTools = {StepTool::Screwdriver};
    const PlanConstraints constraints = d.planConstraints();
    ASSERT_EQ(constraints.partExcluded.size(), 1u);
    EXPECT_EQ(constraints.partExcluded[0].parts, step->key);
    EXPECT_TRUE(constraints.partExcluded[0].direction.direction.isApprox(direction));
    EXPECT_TRUE(constraints.excluded.empty());  // nothing excluded for the other parts
    // Planned again: the part never moves along its old motion (it comes out another way or
    // is stuck), and the parts that need no screwdriver may still use that direction.
    const PlanningContext context(d.assembly, *d.blocking);
    const PlanResult replanned = context.planner().plan(constraints);
    for (const PlanStep& s : replanned.steps) {
        if (!std::binary_search(s.parts.begin(), s.parts.end(), part))
            continue;
        for (const gpu::PathSegment& segment : s.motion.segments) {
            EXPECT_FALSE(constraints.partExcluded[0].direction.excludes(segment.direction));
        }
    }
    bool othersUseIt = false;
    for (const PlanStep& s : replanned.steps)
        if (!std::binary_search(s.parts.begin(), s.parts.end(), part))
            for (const gpu::PathSegment& segment : s.motion.segments)
                othersUseIt |= constraints.partExcluded[0].direction.excludes(segment.direction);
    EXPECT_TRUE(othersUseIt);
    EXPECT_FALSE(samePlan(replanned, *d.sequence));
}

}  // namespace
}  // namespace unbolt::model
