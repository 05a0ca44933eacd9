// The project's item models: the parts/partitions tree, the constraint list linked to the
// parts, the sequence steps. setData pushes commands (undo takes it back), and the models
// follow every change the project announces (checked with QAbstractItemModelTester).
#include "project_fixtures.h"

#include "unbolt/model/constraint_commands.h"
#include "unbolt/model/constraint_list_model.h"
#include "unbolt/model/document_commands.h"
#include "unbolt/model/parts_tree_model.h"
#include "unbolt/model/sequence_step_model.h"

#include <QAbstractItemModelTester>
#include <QColor>
#include <gtest/gtest.h>

namespace unbolt::model {
namespace {

std::vector<std::uint32_t> partsOf(const QModelIndex& index)
{
    std::vector<std::uint32_t> parts;
    for (const QVariant& v : index.data(PartsRole).toList())
        parts.push_back(v.toUInt());
    return parts;
}

TEST(ItemModels, PartsTreeNestsPartitionsAndPushesCommands)
{
    Project project;
    project.reset(test::exampleProject("press"));
    PartsTreeModel tree(&project);
    QAbstractItemModelTester tester(&tree, QAbstractItemModelTester::FailureReportingMode::Warning);
    const int parts = int(project.assembly().parts.size());
    ASSERT_GE(parts, 5);
    EXPECT_EQ(tree.rowCount(), parts);
    QUndoStack* stack = project.undoStack();
    stack->push(new FusePartsCommand(&project, {QStringLiteral("outer"), {0, 1, 2, 3}}));
    stack->push(new FusePartsCommand(&project, {QStringLiteral("inner"), {1, 2}}));
    // Top level: the outer partition, then the parts outside it.
    EXPECT_EQ(tree.rowCount(), 1 + parts - 4);
    const QModelIndex outer = tree.index(0, 0);
    EXPECT_EQ(outer.data().toString(), QStringLiteral("outer"));
    ASSERT_EQ(tree.rowCount(outer), 3);  // inner, part 0, part 3
    const QModelIndex inner = tree.index(0, 0, outer);
    EXPECT_EQ(inner.data().toString(), QStringLiteral("inner"));
    EXPECT_EQ(partsOf(inner), (std::vector<std::uint32_t>{1, 2}));
    EXPECT_EQ(tree.parent(tree.indexOfPart(2)), inner);

    // Renaming, hiding and colouring through setData are undoable commands.
    const int before = stack->count();
    EXPECT_TRUE(tree.setData(tree.indexOfPart(3), QStringLiteral("plate")));
    EXPECT_EQ(project.assembly().parts[3].name, QStringLiteral("plate"));
    EXPECT_TRUE(tree.setData(inner, Qt::Unchecked, Qt::CheckStateRole));
    EXPECT_FALSE(project.assembly().parts[1].visible);
    EXPECT_EQ(outer.data(Qt::CheckStateRole).toInt(), int(Qt::PartiallyChecked));
    EXPECT_TRUE(tree.setData(tree.indexOfPart(0), QColor(255, 0, 0), Qt::DecorationRole));
    EXPECT_EQ(project.assembly().parts[0].colour[0], 1.0f);
    EXPECT_TRUE(tree.setData(inner, QStringLiteral("pair")));
    EXPECT_EQ(project.data().partitions[1].name, QStringLiteral("pair"));
    EXPECT_EQ(stack->count(), before + 4);
    stack->setIndex(before);
    EXPECT_NE(project.assembly().parts[3].name, QStringLiteral("plate"));
    EXPECT_TRUE(project.assembly().parts[1].visible);
    stack->setIndex(0);
    EXPECT_EQ(tree.rowCount(), parts);
}

TEST(ItemModels, SelectingAConstraintSelectsItsParts)
{
    Project project;
    project.reset(test::richContainer());
    PartsTreeModel tree(&project);
    ConstraintListModel constraints(&project);
    QAbstractItemModelTester tester(&constraints, QAbstractItemModelTester::FailureReportingMode::Warning);
    // One partition, two designated motions, one excluded direction, targets, base.
    ASSERT_EQ(constraints.rowCount(), 6);
    EXPECT_EQ(constraints.kind(0), ConstraintListModel::Kind::Partition);
    EXPECT_EQ(constraints.kind(3), ConstraintListModel::Kind::Excluded);
    QItemSelectionModel constraintSelection(&constraints), partSelection(&tree);
    ConstraintSelectionLink link(&constraintSelection, &partSelection);
    constraintSelection.select(constraints.index(0), QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    std::vector<std::uint32_t> selected;
    for (const QModelIndex& i : partSelection.selectedIndexes())
        selected.push_back(partsOf(i).front());
    std::sort(selected.begin(), selected.end());
    EXPECT_EQ(selected, (std::vector<std::uint32_t>{1, 2}));

    // Removing rows removes the constraints in one undo step.
    QUndoStack* stack = project.undoStack();
    EXPECT_TRUE(constraints.removeRows(0, 4));
    EXPECT_EQ(constraints.rowCount(), 2);
    EXPECT_TRUE(project.data().partitions.empty());
    EXPECT_TRUE(project.data().constraints.designated.empty());
    EXPECT_EQ(stack->count(), 1);
    stack->undo();
    EXPECT_TRUE(sameProject(project.data(), test::richContainer()));
    EXPECT_EQ(constraints.rowCount(), 6);
}

TEST(ItemModels, SequenceStepsCarryTheAuthorsNotes)
{
    Project project;
    project.reset(test::richContainer());
    SequenceStepModel steps(&project);
    QAbstractItemModelTester tester(&steps, QAbstractItemModelTester::FailureReportingMode::Warning);
    ASSERT_EQ(steps.rowCount(), 3);
    const QModelIndex title = steps.index(0, SequenceStepModel::TitleColumn);
    EXPECT_EQ(title.data().toString(), QStringLiteral("Lift the lid"));
    EXPECT_TRUE(steps.setData(title, QStringLiteral("Lift it")));
    EXPECT_TRUE(steps.setData(steps.index(2, SequenceStepModel::NotesColumn), QStringLiteral("inner step")));
    EXPECT_EQ(project.data().annotations.at({2}).notes, QStringLiteral("inner step"));
    EXPECT_EQ(steps.index(2, SequenceStepModel::StepColumn).data().toString(), QStringLiteral("  3"));
    project.undoStack()->undo();
    project.undoStack()->undo();
    EXPECT_EQ(title.data().toString(), QStringLiteral("Lift the lid"));
    // A re-plan that keeps a step keeps its notes.
    PlanResult plan = *project.data().sequence;
    std::swap(plan.steps[0], plan.steps[1]);
    plan.steps[1].parent = -1;
    project.undoStack()->push(new SetSequenceCommand(&project, plan));
    EXPECT_EQ(steps.index(1, SequenceStepModel::TitleColumn).data().toString(), QStringLiteral("Lift the lid"));
    project.undoStack()->push(new SetSequenceCommand(&project, std::nullopt));
    EXPECT_EQ(steps.rowCount(), 0);
}

}  // namespace
}  // namespace unbolt::model
