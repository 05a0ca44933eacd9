// Undo/redo property test: random sequences of every command on generated assemblies. Undoing
// all restores the initial project exactly, redoing all the final one, and save → reopen
// gives an equal project at any point. Also: merging of repeated edits, the clean state, and
// that the Project announces typed changes.
#include "project_fixtures.h"

#include "unbolt/model/constraint_commands.h"
#include "unbolt/model/document_commands.h"
#include "unbolt/model/part_commands.h"
#include "unbolt/model/project.h"
#include "unbolt/model/project_file.h"

#include <QSignalSpy>
#include <QTemporaryDir>
#include <gtest/gtest.h>

#include <random>

namespace unbolt::model {
namespace {

class RandomEditor {
public:
    RandomEditor(Project& project, std::uint32_t seed) : m_project(project), m_random(seed) {}

    // Pushes one random command (or a macro of them); returns its kind for the report.
    void pushOne()
    {
        QUndoStack* stack = m_project.undoStack();
        const ProjectData& d = m_project.data();
        const auto n = std::uint32_t(d.assembly.parts.size());
        switch (pick(17)) {
        case 0:
            stack->push(new RenamePartCommand(&m_project, part(), QStringLiteral("part %1").arg(pick(5))));
            break;
        case 1:
            stack->push(new SetPartColourCommand(&m_project, someParts(3),
                                                 {float(pick(4)) / 4, 0.5f, float(pick(3)) / 3, 1.0f}));
            break;
        case 2:
            stack->push(new SetPartVisibilityCommand(&m_project, someParts(4), pick(2) == 0));
            break;
        case 3: {
            std::vector<std::uint32_t> parts = someParts(4);
            if (pick(2) == 0 && !d.partitions.empty()) {  // a bigger partition around an existing one
                parts = d.partitions[pick(d.partitions.size())].parts;
                parts.push_back(part());
                std::sort(parts.begin(), parts.end());
                parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
            }
            if (m_project.partitionProblem(parts).isEmpty())
                stack->push(new FusePartsCommand(&m_project, {QStringLiteral("group %1").arg(pick(9)), parts}));
            break;
        }
        case 4:
            if (!d.partitions.empty())
                stack->push(new CollapsePartitionCommand(&m_project, pick(d.partitions.size())));
            break;
        case 5:
            stack->push(new DesignateMotionCommand(&m_project, {unit(), motion()}));
            break;
        case 6:
            stack->push(new ExcludeDirectionCommand(&m_project, {direction(), 0.05 * double(pick(4))}));
            break;
        case 7:
            if (!d.constraints.designated.empty() && pick(2) == 0)
                stack->push(new RemoveConstraintCommand(&m_project, RemoveConstraintCommand::Kind::Designated,
                                                        pick(d.constraints.designated.size())));
            else if (!d.constraints.excluded.empty())
                stack->push(new RemoveConstraintCommand(&m_project, RemoveConstraintCommand::Kind::Excluded,
                                                        pick(d.constraints.excluded.size())));
            break;
        case 8:
            stack->push(new SetTargetsCommand(&m_project, pick(3) == 0 ? std::vector<std::uint32_t>{} : someParts(3)));
            break;
        case 9: {  // propagate a fuse or a removal action to "recurrences" (disjoint free parts)
            const std::vector<std::uint32_t> free = freeParts();
            if (pick(2) == 0 && free.size() >= 4) {
                std::vector<Partition> recurrences;
                for (std::size_t i = 0; i + 1 < free.size() && recurrences.size() < 3; i += 2)
                    recurrences.push_back({QStringLiteral("recurrence"), {free[i], free[i + 1]}});
                stack->push(new PropagateConstraintCommand(&m_project, recurrences));
            } else {
                std::vector<DesignatedMotion> recurrences;
                for (int i = 0; i < 3; ++i)
                    recurrences.push_back({{part()}, motion()});
                stack->push(new PropagateConstraintCommand(&m_project, recurrences));
            }
            break;
        }
        case 10: {  // split the free parts into stacked groups
            const std::vector<std::uint32_t> free = freeParts();
            std::vector<Partition> groups;
            for (std::size_t i = 0; i + 2 < free.size() && groups.size() < 3; i += 3)
                groups.push_back({QStringLiteral("stack %1").arg(groups.size()), {free[i], free[i + 1], free[i + 2]}});
            if (!groups.empty())
                stack->push(new SplitStackCommand(&m_project, groups));
            break;
        }
        case 11: {
            PlanResult plan;
            for (int s = 0; s < 3; ++s)
                plan.steps.push_back({{part()}, motion(), {}, -1, 0});
            plan.remaining = {0};
            plan.peelRounds = int(pick(5));
            stack->push(new SetSequenceCommand(&m_project, pick(4) == 0 ? std::nullopt : std::optional(plan)));
            break;
        }
        case 12:
        case 13: {  // typing: several edits of one field merge
            if (!d.sequence || d.sequence->steps.empty())
                break;
            const StepKey key = d.sequence->steps[pick(d.sequence->steps.size())].parts;
            const auto field =
                pick(2) == 0 ? EditStepAnnotationCommand::Field::Title : EditStepAnnotationCommand::Field::Notes;
            QString text;
            for (std::size_t k = 0, count = 1 + pick(3); k < count; ++k) {
                text += QChar(u'a' + char16_t(pick(3)));
                stack->push(new EditStepAnnotationCommand(&m_project, key, field, pick(5) == 0 ? QString() : text));
            }
            break;
        }
        case 14: {
            PreprocessingSettings s = d.preprocessing;
            s.broadResolution = int(pick(3)) * 15;
            s.epsilon = pick(2) == 0 ? std::nullopt : std::optional(1e-3 * double(pick(3)));
            stack->push(new SetPreprocessingSettingsCommand(&m_project, s));
            break;
        }
        case 15: {
            PlanningSettings s = d.planning;
            s.base = pick(2) == 0 ? std::nullopt : std::optional(part());
            s.dualMotions = pick(2) == 0;
            stack->push(new SetPlanningSettingsCommand(&m_project, s));
            break;
        }
        case 16:
            if (pick(3) == 0) {
                static const char* const kinds[] = {"container", "press", "valve"};
                stack->push(new ReplaceModelCommand(&m_project, test::exampleProject(kinds[pick(3)]).assembly));
            } else if (n == test::preprocessedContainer().assembly.parts.size()) {
                stack->push(new SetBlockingDataCommand(
                    &m_project, pick(3) == 0 ? std::nullopt : test::preprocessedContainer().blocking));
            }
            break;
        }
    }

private:
    std::size_t pick(std::size_t count) { return std::size_t(m_random() % count); }
    std::uint32_t part() { return std::uint32_t(pick(m_project.data().assembly.parts.size())); }
    std::vector<std::uint32_t> someParts(std::size_t most)
    {
        std::vector<std::uint32_t> parts;
        for (std::size_t i = 0, count = 1 + pick(most); i < count; ++i)
            parts.push_back(part());
        std::sort(parts.begin(), parts.end());
        parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
        return parts;
    }
    std::vector<std::uint32_t> unit()
    {
        const ProjectData& d = m_project.data();
        if (!d.partitions.empty() && pick(2) == 0)
            return d.partitions[pick(d.partitions.size())].parts;
        return {part()};
    }
    std::vector<std::uint32_t> freeParts() const
    {
        std::vector<char> fused(m_project.data().assembly.parts.size(), 0);
        for (const Partition& p : m_project.data().partitions)
            for (std::uint32_t q : p.parts)
                fused[q] = 1;
        std::vector<std::uint32_t> free;
        for (std::uint32_t p = 0; p < fused.size(); ++p)
            if (!fused[p])
                free.push_back(p);
        return free;
    }
    Eigen::Vector3d direction() { return Eigen::Vector3d(double(pick(5)) - 2, double(pick(5)) - 2, 1).normalized(); }
    Motion motion()
    {
        if (pick(3) != 0)
            return translationMotion(MotionSource::Principal, std::int64_t(pick(100)), direction());
        Motion path;
        path.source = MotionSource::Path;
        path.segments = {{direction(), 0.01 * double(1 + pick(9))},
                         {direction(), std::numeric_limits<double>::infinity()}};
        return path;
    }

    Project& m_project;
    std::mt19937 m_random;
};

void expectSavedAndReopenedEqual(const Project& project, const QString& path)
{
    saveProjectFile(path, project.data());
    EXPECT_TRUE(sameProject(project.data(), readProjectFile(path)));
}

TEST(ProjectUndo, RandomEditsUndoAndRedoExactly)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("property.unbolt"));
    int pushed = 0;
    for (const char* kind : {"container", "press", "valve"})
        for (std::uint32_t seed = 1; seed <= 3; ++seed) {
            SCOPED_TRACE(std::string(kind) + " seed " + std::to_string(seed));
            Project project;
            ProjectData start =
                std::string(kind) == "container" ? test::preprocessedContainer() : test::exampleProject(kind);
            project.reset(start);
            RandomEditor editor(project, seed * 7919u);
            std::mt19937 random(seed);
            for (int i = 0; i < 60; ++i) {
                editor.pushOne();
                if (random() % 8 == 0)  // undo a little, then edit on (drops the redo branch)
                    for (int k = int(random() % 3); k > 0; --k)
                        project.undoStack()->undo();
                if (random() % 12 == 0)
                    expectSavedAndReopenedEqual(project, path);
            }
            pushed += project.undoStack()->count();
            const ProjectData final = project.data();
            expectSavedAndReopenedEqual(project, path);
            project.undoStack()->setIndex(0);
            EXPECT_TRUE(sameProject(start, project.data()));
            expectSavedAndReopenedEqual(project, path);
            project.undoStack()->setIndex(project.undoStack()->count());
            EXPECT_TRUE(sameProject(final, project.data()));
            // And at every step in between, undo then redo changes nothing.
            for (int i = project.undoStack()->count(); i > 0; i -= 5) {
                project.undoStack()->setIndex(i);
                const ProjectData here = project.data();
                project.undoStack()->undo();
                project.undoStack()->redo();
                EXPECT_TRUE(sameProject(here, project.data())) << "at command " << i;
            }
        }
    EXPECT_GT(pushed, 200);
}

TEST(ProjectUndo, RepeatedEditsMergeAndComeBackToNothing)
{
    Project project;
    project.reset(test::exampleProject("container"));
    QUndoStack* stack = project.undoStack();
    const Colour original = project.assembly().parts[1].colour;
    for (float r : {0.1f, 0.2f, 0.3f})
        stack->push(new SetPartColourCommand(&project, {1}, {r, 0, 0, 1}));
    EXPECT_EQ(stack->count(), 1);  // a colour picker drag is one step
    stack->undo();
    EXPECT_EQ(project.assembly().parts[1].colour, original);
    stack->redo();
    // Typing and then deleting a step title leaves no step at all.
    stack->push(
        new EditStepAnnotationCommand(&project, {2}, EditStepAnnotationCommand::Field::Title, QStringLiteral("L")));
    stack->push(
        new EditStepAnnotationCommand(&project, {2}, EditStepAnnotationCommand::Field::Title, QStringLiteral("Li")));
    EXPECT_EQ(stack->count(), 2);
    stack->push(new EditStepAnnotationCommand(&project, {2}, EditStepAnnotationCommand::Field::Title, QString()));
    EXPECT_EQ(stack->count(), 1);
    EXPECT_TRUE(project.data().annotations.empty());
    // Other parts or fields do not merge.
    stack->push(new RenamePartCommand(&project, 0, QStringLiteral("a")));
    stack->push(new RenamePartCommand(&project, 1, QStringLiteral("b")));
    EXPECT_EQ(stack->count(), 3);
}

TEST(ProjectUndo, ModifiedIsTheCleanStateAndChangesAreTyped)
{
    QTemporaryDir dir;
    Project project;
    project.reset(test::exampleProject("container"));
    QSignalSpy changes(&project, &Project::changed);
    QSignalSpy modified(&project, &Project::modifiedChanged);
    EXPECT_FALSE(project.isModified());
    project.undoStack()->push(new SetPartVisibilityCommand(&project, {0, 2}, false));
    EXPECT_TRUE(project.isModified());
    ASSERT_EQ(changes.count(), 1);
    const auto change = changes.takeFirst().at(0).value<ProjectChange>();
    EXPECT_EQ(change.what, ProjectChanges(PartVisibilityChanged));
    EXPECT_EQ(change.parts, (std::vector<std::uint32_t>{0, 2}));
    const QString path = dir.filePath(QStringLiteral("c.unbolt"));
    project.saveAs(path);
    EXPECT_FALSE(project.isModified());
    EXPECT_EQ(project.filePath(), path);
    project.undoStack()->undo();
    EXPECT_TRUE(project.isModified());
    project.undoStack()->redo();
    EXPECT_FALSE(project.isModified());
    EXPECT_GE(modified.count(), 3);

    // Autosave after a crash: the next session is offered the edits.
    project.undoStack()->push(new RenamePartCommand(&project, 1, QStringLiteral("not saved")));
    project.autosave();
    ASSERT_FALSE(Project::pendingRecovery(path).isEmpty());
    Project next;
    next.recover(Project::pendingRecovery(path));
    EXPECT_TRUE(next.isModified());
    EXPECT_EQ(next.filePath(), path);
    EXPECT_TRUE(sameProject(project.data(), next.data()));
    next.save();
    EXPECT_TRUE(Project::pendingRecovery(path).isEmpty());
    EXPECT_FALSE(next.isModified());
    Project reopened;
    reopened.open(path);
    EXPECT_TRUE(sameProject(project.data(), reopened.data()));
}

TEST(ProjectUndo, SwitchedOffConstraintsStayButAreNotPlannedWith)
{
    QTemporaryDir dir;
    Project project;
    project.reset(test::richContainer());
    const PlanConstraints before = project.data().planConstraints();
    ASSERT_EQ(before.partitions.size(), 1u);
    ASSERT_EQ(before.designated.size(), 1u);  // the fixture's path is switched off
    ASSERT_TRUE(before.base.has_value());
    QUndoStack* stack = project.undoStack();
    stack->push(new SetConstraintEnabledCommand(&project, ConstraintKind::Partition, 0, false));
    stack->push(new SetConstraintEnabledCommand(&project, ConstraintKind::Base, 0, false));
    stack->push(new SetConstraintEnabledCommand(&project, ConstraintKind::Targets, 0, false));
    stack->push(new SetConstraintEnabledCommand(&project, ConstraintKind::Designated, 1, true));
    EXPECT_EQ(stack->count(), 4);
    const PlanConstraints after = project.data().planConstraints();
    EXPECT_TRUE(after.partitions.empty());
    EXPECT_FALSE(after.base.has_value());
    EXPECT_TRUE(after.targets.empty());
    EXPECT_EQ(after.designated.size(), 2u);
    EXPECT_EQ(project.data().partitions.size(), 1u);  // kept, only switched off

    const QString path = dir.filePath(QStringLiteral("switched.unbolt"));
    project.saveAs(path);
    Project reopened;
    reopened.open(path);
    EXPECT_TRUE(sameProject(project.data(), reopened.data()));
    EXPECT_FALSE(reopened.data().partitions[0].enabled);

    while (stack->canUndo())
        stack->undo();
    EXPECT_TRUE(sameProject(project.data(), test::richContainer()));
}

}  // namespace
}  // namespace unbolt::model
