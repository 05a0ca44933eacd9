// The editor's panels with real content (the press and interlock examples): constraints
// switched off and on and deleted, a step's title edited and undone, the interlocking pair
// fused from the Diagnostics panel, the Table 1 figures after an import, search and the
// selection shared with the parts tree; the sequence views following the timeline and the steps
// panel. Each test saves a screenshot of its panel.
#include "auto_planner.h"
#include "gui_test_support.h"
#include "language.h"
#include "reference_images.h"

#include "unbolt/model/constraint_commands.h"
#include "unbolt/model/constraint_list_model.h"
#include "unbolt/model/document_commands.h"
#include "unbolt/model/planner_note_text.h"
#include "unbolt/model/sequence_step_model.h"
#include "unbolt/model/step_authoring.h"
#include "unbolt/views/action_diagram_panel.h"
#include "unbolt/views/constraints_panel.h"
#include "unbolt/views/current_step.h"
#include "unbolt/views/diagnostics_panel.h"
#include "unbolt/views/exploded_view_panel.h"
#include "unbolt/views/fast_forward_panel.h"
#include "unbolt/views/part_selection.h"
#include "unbolt/views/parts_panel.h"
#include "unbolt/views/statistics_panel.h"
#include "unbolt/views/steps_panel.h"
#include "unbolt/views/timeline_panel.h"
#include "unbolt/views/viewport_step_display.h"
#include "unbolt/views/viewport_widget.h"

#include <QApplication>
#include <QDockWidget>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QListView>
#include <QListWidget>
#include <QMessageBox>
#include <QMimeData>
#include <QPainter>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QStyle>
#include <QTableView>
#include <QTest>
#include <QToolButton>
#include <QTreeView>
#include <QTreeWidget>

#include <algorithm>
#include <memory>

using unbolt::app::MainWindow;
using unbolt::test::saveScreenshot;

namespace {

// A shown window with `kind` imported, preprocessed coarsely and planned.
std::unique_ptr<MainWindow> plannedWindow(const QTemporaryDir& dir, const char* kind)
{
    auto window = std::make_unique<MainWindow>();
    window->resize(1440, 900);  // the size of the reference screenshot
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get()))
        return nullptr;
    unbolt::test::useCoarsePreprocessing(*window);
    if (!window->importModel(unbolt::test::writeExample(dir, kind)) || !unbolt::test::waitForPlan(*window))
        return nullptr;
    return window;
}

void showDock(MainWindow& window, const char* name)
{
    auto* dock = window.findChild<QDockWidget*>(QLatin1String(name));
    dock->show();
    dock->raise();
    QCoreApplication::processEvents();
}

// The Diagnostics panel's tree, its dock shown.
QTreeWidget* showDiagnostics(MainWindow& window)
{
    showDock(window, "diagnosticsDock");
    return window.findChild<unbolt::views::DiagnosticsPanel*>()->treeWidget();
}

// The row of the note on inseparable pairs, if there is one (and only one).
QTreeWidgetItem* inseparablePairsRow(QTreeWidget& tree)
{
    const QList<QTreeWidgetItem*> rows =
        tree.findItems(QStringLiteral("Inseparable pairs"), Qt::MatchExactly | Qt::MatchRecursive);
    return rows.size() == 1 ? rows[0] : nullptr;
}

class PanelsTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("UnboltTests"));
        QCoreApplication::setApplicationName(QStringLiteral("UnboltGuiPanelTests"));
        QSettings().clear();
        unbolt::app::applyStoredLanguage();  // as the app starts: English plurals ("1 part", "16 steps")
    }

    void partsTreeSearchesAndSharesTheSelection()
    {
        QTemporaryDir dir;
        auto window = plannedWindow(dir, "press");
        QVERIFY(window);
        auto* panel = window->findChild<unbolt::views::PartsPanel*>();
        QVERIFY(panel->fuse({2, 3}));
        QTreeView* tree = panel->treeView();
        QCOMPARE(tree->model()->rowCount(), int(window->assembly()->parts.size()) - 1);
        // The viewport's side of the selection: selecting parts selects their rows.
        window->partSelection()->select({5, 6});
        QCOMPARE(tree->selectionModel()->selectedRows().size(), 2);
        window->partSelection()->select({2});  // a part inside the partition
        QCOMPARE(tree->selectionModel()->selectedRows().size(), 1);
        QCOMPARE(tree->selectionModel()->selectedRows().front().parent().isValid(), true);
        // And the tree's side.
        tree->selectionModel()->select(tree->model()->index(1, 0),
                                       QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
        QCOMPARE(window->partSelection()->selected().size(), std::size_t(1));
        const QString name = window->assembly()->parts[window->partSelection()->selected().front()].name;
        panel->searchField()->setText(name);
        QVERIFY(tree->model()->rowCount() >= 1);
        QVERIFY(tree->model()->rowCount() < 5);
        panel->searchField()->clear();
        window->partSelection()->select({2, 3, 7});
        window->partSelection()->highlight({2, 3});
        saveScreenshot(*window->findChild<QDockWidget*>(QStringLiteral("partsDock")), QStringLiteral("panel-parts"));
        // The timeline's thumbnails are drawn in the background: all of them, for the reference.
        window->findChild<unbolt::views::TimelinePanel*>()->renderAll();
        QCoreApplication::processEvents();
        saveScreenshot(*window, QStringLiteral("main-window-press"));

        // The whole window against its reference, the status bar (timings) left out.
        QCOMPARE(window->size(), QSize(1440, 900));
        QImage image = window->grab().toImage().convertToFormat(QImage::Format_RGB32);
        QPainter(&image).fillRect(window->statusBar()->geometry(), Qt::black);
        QString message;
        QVERIFY2(unbolt::views::test::matchesReference(image, QStringLiteral(UNBOLT_GUI_REFERENCE_DIR),
                                                       QStringLiteral("main-window-press"), &message),
                 qPrintable(message));
    }

    // Dragging rows onto another row fuses them: the drop goes through the tree view's own
    // drop handling (a QDropEvent on its viewport), which is what a mouse drag ends in.
    void droppingPartsOntoAPartFusesThem()
    {
        QTemporaryDir dir;
        auto window = plannedWindow(dir, "press");
        QVERIFY(window);
        auto* panel = window->findChild<unbolt::views::PartsPanel*>();
        QTreeView* tree = panel->treeView();
        QAbstractItemModel* rows = tree->model();
        const QModelIndexList dragged{rows->index(4, 0), rows->index(5, 0)};
        std::unique_ptr<QMimeData> mime(rows->mimeData(dragged));
        QVERIFY(mime);
        const QModelIndex target = rows->index(6, 0);
        tree->scrollTo(target);
        const QPoint at = tree->visualRect(target).center();
        QDragEnterEvent enter(at, Qt::CopyAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(tree->viewport(), &enter);
        QDragMoveEvent move(at, Qt::CopyAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(tree->viewport(), &move);
        QVERIFY(move.isAccepted());
        QDropEvent drop(QPointF(at), Qt::CopyAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(tree->viewport(), &drop);
        const auto& partitions = window->project()->data().partitions;
        QCOMPARE(partitions.size(), std::size_t(1));
        QCOMPARE(partitions[0].parts, (std::vector<std::uint32_t>{4, 5, 6}));
        window->project()->undoStack()->undo();
        QVERIFY(window->project()->data().partitions.empty());
    }

    void constraintsSwitchOffAndOnAndDelete()
    {
        QTemporaryDir dir;
        auto window = plannedWindow(dir, "press");
        QVERIFY(window);
        unbolt::model::Project* project = window->project();
        auto* parts = window->findChild<unbolt::views::PartsPanel*>();
        QVERIFY(parts->fuse({2, 3}));
        QVERIFY(parts->fuse({8, 9, 10}));
        QUndoStack* stack = project->undoStack();
        stack->push(new unbolt::model::ExcludeDirectionCommand(project, {Eigen::Vector3d(0, -1, 0), 0.05}));
        stack->push(new unbolt::model::SetTargetsCommand(project, {12}));
        QVERIFY(unbolt::test::waitForPlan(*window));
        auto* panel = window->findChild<unbolt::views::ConstraintsPanel*>();
        QListView* list = panel->listView();
        QAbstractItemModel* constraints = list->model();
        QCOMPARE(constraints->rowCount(), 4);

        // Switch the first partition off: kept, but the planner no longer gets it.
        QVERIFY(constraints->setData(constraints->index(0, 0), Qt::Unchecked, Qt::CheckStateRole));
        QVERIFY(!project->data().partitions[0].enabled);
        QCOMPARE(project->data().planConstraints().partitions.size(), std::size_t(1));
        QVERIFY(window->autoPlanner()->isPlanning());
        QVERIFY(unbolt::test::waitForPlan(*window));
        stack->undo();
        QVERIFY(project->data().partitions[0].enabled);
        stack->redo();

        // Selecting a constraint highlights its parts.
        list->selectionModel()->select(constraints->index(1, 0), QItemSelectionModel::ClearAndSelect);
        QCOMPARE(window->partSelection()->highlighted(), (std::vector<std::uint32_t>{8, 9, 10}));
        showDock(*window, "constraintsDock");
        saveScreenshot(*window->findChild<QDockWidget*>(QStringLiteral("constraintsDock")),
                       QStringLiteral("panel-constraints"));

        // Delete it with the panel's button; undo brings it back.
        auto* remove = panel->findChild<QToolButton*>(QStringLiteral("deleteConstraintButton"));
        QVERIFY(remove->isEnabled());
        remove->click();
        QCOMPARE(project->data().partitions.size(), std::size_t(1));
        QCOMPARE(constraints->rowCount(), 3);
        stack->undo();
        QCOMPARE(project->data().partitions.size(), std::size_t(2));
        QCOMPARE(project->data().partitions[1].parts, (std::vector<std::uint32_t>{8, 9, 10}));
    }

    void stepTitlesAreEditedInPlaceAndUndone()
    {
        QTemporaryDir dir;
        auto window = plannedWindow(dir, "press");
        QVERIFY(window);
        auto* panel = window->findChild<unbolt::views::StepsPanel*>();
        QTableView* table = panel->tableView();
        QVERIFY(table->model()->rowCount() > 3);
        const QModelIndex title = table->model()->index(0, unbolt::model::SequenceStepModel::TitleColumn);
        table->setCurrentIndex(title);
        table->edit(title);
        QApplication::processEvents();
        auto* editor = table->viewport()->findChild<QLineEdit*>();
        QVERIFY(editor);
        QTest::keyClicks(editor, QStringLiteral("Lift off the handle"));
        QTest::keyClick(editor, Qt::Key_Return);  // the delegate commits in a queued call
        QTRY_COMPARE(title.data().toString(), QStringLiteral("Lift off the handle"));
        const QModelIndex notes = table->model()->index(1, unbolt::model::SequenceStepModel::NotesColumn);
        QVERIFY(table->model()->setData(notes, QStringLiteral("Support the ram while pulling the pinion.")));
        QVERIFY(table->model()->setData(table->model()->index(1, unbolt::model::SequenceStepModel::TitleColumn),
                                        QStringLiteral("Pull the pinion shaft")));
        // Selecting a step selects its parts.
        table->selectRow(2);
        QCOMPARE(QVariant::fromValue(window->partSelection()->selected().size()),
                 QVariant::fromValue(
                     std::size_t(table->model()->index(2, 0).data(unbolt::model::PartsRole).toList().size())));
        showDock(*window, "stepsDock");
        saveScreenshot(*window->findChild<QDockWidget*>(QStringLiteral("stepsDock")), QStringLiteral("panel-steps"));

        QUndoStack* stack = window->project()->undoStack();
        stack->undo();
        stack->undo();
        stack->undo();
        QCOMPARE(title.data().toString(), QString());
        QVERIFY(window->project()->data().annotations.empty());
        stack->redo();
        QCOMPARE(title.data().toString(), QStringLiteral("Lift off the handle"));
    }

    // The author's steps: identical steps grouped, tools set, a row dragged to a legal place,
    // and one dragged where the blocking forbids it: refused, with the reason shown and the
    // offending parts highlighted.
    void stepsAreGroupedGivenToolsAndReorderedByDrag()
    {
        QTemporaryDir dir;
        auto window = plannedWindow(dir, "valve");
        QVERIFY(window);
        auto* panel = window->findChild<unbolt::views::StepsPanel*>();
        QTableView* table = panel->tableView();
        auto* steps = panel->stepsModel();
        const int planned = steps->rowCount();
        QUndoStack* stack = window->project()->undoStack();
        const int start = stack->index();
        auto* group = panel->findChild<QToolButton*>(QStringLiteral("groupStepsButton"));
        QVERIFY(group->isEnabled());
        group->click();
        QVERIFY(steps->rowCount() < planned);
        int groupRow = -1;
        for (int r = 0; r < steps->rowCount() && groupRow < 0; ++r)
            if (steps->sequence().steps[std::size_t(r)].planSteps.size() >= 4)
                groupRow = r;
        QVERIFY(groupRow >= 0);
        const QString label = steps->index(groupRow, unbolt::model::SequenceStepModel::PartsColumn).data().toString();
        QVERIFY2(label.contains(QStringLiteral(" × ")), qPrintable(label));
        steps->setTool(std::size_t(groupRow), unbolt::model::StepTool::Unscrew, true);
        steps->setTool(std::size_t(groupRow), unbolt::model::StepTool::HexKey, true, QStringLiteral("5 mm"));
        steps->setTool(0, unbolt::model::StepTool::Lift, true);
        QVERIFY(steps->setData(steps->index(groupRow, unbolt::model::SequenceStepModel::TitleColumn),
                               QStringLiteral("Undo the bonnet bolts")));

        // A row that the blocking keeps after an earlier one: dropping it there is refused.
        const unbolt::model::AuthoredSequence& authored = steps->sequence();
        const unbolt::model::PlanResult& plan = *window->project()->data().sequence;
        int blocked = -1, blocker = -1;
        std::uint32_t blockingPart = 0;
        for (int r = 0; r < steps->rowCount() && blocked < 0; ++r)
            for (std::size_t i : authored.steps[std::size_t(r)].planSteps)
                for (std::uint32_t b : plan.steps[i].blockers)
                    for (int q = 0; q < r && blocked < 0; ++q)
                        if (plan.steps[authored.steps[std::size_t(q)].planSteps.front()].parent ==
                                plan.steps[i].parent &&
                            std::binary_search(authored.steps[std::size_t(q)].key.begin(),
                                               authored.steps[std::size_t(q)].key.end(), b)) {
                            blocked = r;
                            blocker = q;
                            blockingPart = b;
                        }
        QVERIFY(blocked >= 0);
        showDock(*window, "stepsDock");
        auto drag = [&](int row, int onto) {
            std::unique_ptr<QMimeData> mime(steps->mimeData({steps->index(row, 0)}));
            const QModelIndex target = steps->index(onto, unbolt::model::SequenceStepModel::MotionColumn);
            table->scrollTo(target);
            const QRect rect = table->visualRect(target);
            const QPoint at(rect.center().x(), rect.top() + 2);  // the upper edge: before the row
            QDragEnterEvent enter(at, Qt::MoveAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(table->viewport(), &enter);
            QDragMoveEvent move(at, Qt::MoveAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(table->viewport(), &move);
            QDropEvent drop(QPointF(at), Qt::MoveAction, mime.get(), Qt::LeftButton, Qt::NoModifier);
            QApplication::sendEvent(table->viewport(), &drop);
        };
        const int pushed = stack->count();
        drag(blocked, blocker);
        QCOMPARE(stack->count(), pushed);
        auto* refusal = panel->findChild<QLabel*>(QStringLiteral("stepsRefusal"));
        QVERIFY(refusal->isVisible());
        QVERIFY2(refusal->text().contains(window->assembly()->parts[blockingPart].name), qPrintable(refusal->text()));
        const std::vector<std::uint32_t>& highlighted = window->partSelection()->highlighted();
        QVERIFY(std::binary_search(highlighted.begin(), highlighted.end(), blockingPart));
        table->selectRow(groupRow);
        saveScreenshot(*window->findChild<QDockWidget*>(QStringLiteral("stepsDock")),
                       QStringLiteral("panel-steps-authored"));
        saveScreenshot(*window, QStringLiteral("main-window-valve-authored"));

        // A legal drag moves the row, one undo step.
        bool moved = false;
        for (int r = 0; r + 1 < steps->rowCount() && !moved; ++r) {
            drag(r + 1, r);
            moved = stack->count() == pushed + 1;
        }
        QVERIFY(moved);
        QVERIFY(!refusal->isVisible());
        stack->undo();
        QCOMPARE(stack->index(), pushed);
        while (stack->index() > start)
            stack->undo();
        QCOMPARE(steps->rowCount(), planned);
        QVERIFY(window->project()->data().stepTools.empty());
    }

    // File ▸ Re-import of the same file: the author's notes stay, the report says nothing changed.
    void reimportKeepsTheAuthorsWork()
    {
        QTemporaryDir dir;
        auto window = plannedWindow(dir, "press");
        QVERIFY(window);
        unbolt::model::Project* project = window->project();
        const unbolt::model::StepKey key = project->data().sequence->steps[0].parts;
        project->undoStack()->push(new unbolt::model::EditStepAnnotationCommand(
            project, key, unbolt::model::EditStepAnnotationCommand::Field::Title, QStringLiteral("Take off")));
        const std::size_t parts = project->assembly().parts.size();
        QVERIFY(window->reimportModel(unbolt::test::writeExample(dir, "press")));
        QVERIFY(unbolt::test::waitForPlan(*window));
        QCOMPARE(project->assembly().parts.size(), parts);
        QCOMPARE(project->data().annotations.at(key).title, QStringLiteral("Take off"));
        auto* box = window->findChild<QMessageBox*>(QStringLiteral("reimportReport"));
        QVERIFY(box);
        QVERIFY2(box->informativeText().contains(QStringLiteral("same parts")), qPrintable(box->informativeText()));
        saveScreenshot(*box, QStringLiteral("reimport-report"));
        box->close();
    }

    void diagnosticsFuseTheInterlockingGroup()
    {
        QTemporaryDir dir;
        auto window = plannedWindow(dir, "interlock");
        QVERIFY(window);
        const auto& sequence = window->project()->data().sequence;
        QVERIFY(sequence);
        QVERIFY(sequence->interlocking);
        const std::vector<std::uint32_t> group = sequence->interlocking->parts;
        auto* panel = window->findChild<unbolt::views::DiagnosticsPanel*>();
        showDock(*window, "diagnosticsDock");
        saveScreenshot(*window->findChild<QDockWidget*>(QStringLiteral("diagnosticsDock")),
                       QStringLiteral("panel-diagnostics"));
        auto* fuse = panel->findChild<QToolButton*>(QStringLiteral("fuseInterlockingButton"));
        QVERIFY(fuse);
        fuse->click();
        QCOMPARE(window->project()->data().partitions.size(), std::size_t(1));
        QCOMPARE(window->project()->data().partitions[0].parts, group);
        QVERIFY(unbolt::test::waitForPlan(*window));
        QVERIFY(!window->project()->data().sequence->interlocking ||
                window->project()->data().sequence->interlocking->parts != group);
    }

    // The planner's note on the interlocked links reads in full, wrapped at the panel's width
    // (a wider panel makes it shorter), names the links by name, and its "Select" selects the
    // parts it names; the pair has a row of its own.
    void diagnosticsWrapTheNotesAndSelectTheirParts()
    {
        QTemporaryDir dir;
        auto window = plannedWindow(dir, "interlock");
        QVERIFY(window);
        const auto& notes = window->project()->data().sequence->notes;
        const auto note = std::find_if(notes.begin(), notes.end(), [](const unbolt::model::PlannerNote& n) {
            return n.kind == unbolt::model::NoteKind::InseparablePairs;
        });
        QVERIFY(note != notes.end());
        const QString text = unbolt::model::plannerNoteText(*note, *window->assembly());
        QVERIFY2(text.endsWith(QStringLiteral("link.001 – link.002")), qPrintable(text));
        QTreeWidget* tree = showDiagnostics(*window);
        QTreeWidgetItem* item = inseparablePairsRow(*tree);
        QVERIFY(item);
        QCOMPARE(item->text(1), QStringLiteral("link.001, link.002"));
        QCOMPARE(item->childCount(), 1 + int(note->pairs.size()));
        QTreeWidgetItem* sentence = item->child(0);
        QCOMPARE(sentence->text(0), text);
        QVERIFY(sentence->isFirstColumnSpanned());
        QCOMPARE(item->child(1)->text(0), QStringLiteral("link.001 – link.002"));
        tree->scrollToItem(sentence);

        // Wrapped: the row holds every line the text needs across the panel.
        auto rowHoldsTheText = [&] {
            QCoreApplication::processEvents();  // the queued re-layout after a resize
            const int margin = tree->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, tree) + 1;
            const int width = tree->header()->length() - 3 * tree->indentation() - 2 * margin;
            const int needed =
                tree->fontMetrics().boundingRect(QRect(0, 0, width, 100000), Qt::TextWordWrap, text).height();
            return needed > 2 * tree->fontMetrics().height() && tree->visualItemRect(sentence).height() >= needed;
        };
        auto* dock = window->findChild<QDockWidget*>(QStringLiteral("diagnosticsDock"));
        QVERIFY(rowHoldsTheText());
        saveScreenshot(*dock, QStringLiteral("panel-diagnostics-notes"));
        const int tall = tree->visualItemRect(sentence).height();
        window->resizeDocks({dock}, {dock->width() * 3 / 2}, Qt::Horizontal);
        QTRY_VERIFY(tree->visualItemRect(sentence).height() < tall);
        QVERIFY(rowHoldsTheText());
        saveScreenshot(*dock, QStringLiteral("panel-diagnostics-notes-wide"));

        window->partSelection()->clear();
        auto* select = tree->itemWidget(item, 2)->findChild<QToolButton*>();
        QVERIFY(select);
        select->click();
        QCOMPARE(window->partSelection()->selected(), note->parts);
    }

    // A note on many pairs names the first twelve by name and counts the rest; each pair has a
    // row with "Select" for its two parts.
    void diagnosticsListEveryInseparablePair()
    {
        QTemporaryDir dir;
        auto window = plannedWindow(dir, "press");
        QVERIFY(window);
        unbolt::model::Project* project = window->project();
        unbolt::model::PlanResult plan = *project->data().sequence;
        unbolt::model::PlannerNote note{unbolt::model::NoteKind::InseparablePairs, "14 pairs", {}, {}};
        const auto parts = std::uint32_t(project->assembly().parts.size());
        for (std::uint32_t a = 0; a < parts && note.pairs.size() < 14; ++a)
            for (std::uint32_t b = a + 1; b < parts && note.pairs.size() < 14; ++b)
                note.pairs.push_back({{a}, {b}});
        QCOMPARE(note.pairs.size(), std::size_t(14));
        for (const unbolt::model::InseparablePair& pair : note.pairs)
            for (std::uint32_t p : {pair.first[0], pair.second[0]})
                if (std::find(note.parts.begin(), note.parts.end(), p) == note.parts.end())
                    note.parts.push_back(p);
        std::sort(note.parts.begin(), note.parts.end());
        plan.notes = {note};
        project->undoStack()->push(new unbolt::model::SetSequenceCommand(project, plan));

        QTreeWidget* tree = showDiagnostics(*window);
        QTreeWidgetItem* item = inseparablePairsRow(*tree);
        QVERIFY(item);
        QCOMPARE(item->childCount(), 1 + 14);
        QVERIFY2(item->child(0)->text(0).endsWith(QStringLiteral(" and 2 more")), qPrintable(item->child(0)->text(0)));
        tree->scrollToItem(item);
        auto* dock = window->findChild<QDockWidget*>(QStringLiteral("diagnosticsDock"));
        window->resizeDocks({dock}, {500}, Qt::Vertical);
        saveScreenshot(*dock, QStringLiteral("panel-diagnostics-many-pairs"));

        QTreeWidgetItem* last = item->child(14);
        tree->itemWidget(last, 2)->findChild<QToolButton*>()->click();
        QCOMPARE(window->partSelection()->selected(),
                 (std::vector<std::uint32_t>{note.pairs.back().first[0], note.pairs.back().second[0]}));
    }

    void statisticsShowTheTableOneColumns()
    {
        QTemporaryDir dir;
        auto window = plannedWindow(dir, "press");
        QVERIFY(window);
        auto* panel = window->findChild<unbolt::views::StatisticsPanel*>();
        QCOMPARE(panel->value(QStringLiteral("Parts")), QString::number(window->assembly()->parts.size()));
        QVERIFY(panel->value(QStringLiteral("Triangles")).remove(QLatin1Char(',')).toInt() > 100);
        QVERIFY(panel->value(QStringLiteral("Catalog entries")).contains(QStringLiteral("of")));
        QVERIFY(panel->value(QStringLiteral("C-space exhaustion")).endsWith(QStringLiteral("%")));
        QVERIFY(panel->value(QStringLiteral("T_prep")).contains(QStringLiteral("s")));
        QVERIFY(panel->value(QStringLiteral("T_plan")).endsWith(QStringLiteral("ms")));
        QTRY_VERIFY(window->autoPlanner()->interference().has_value());
        QVERIFY(panel->value(QStringLiteral("Global")) != QStringLiteral("—"));
        QVERIFY(panel->value(QStringLiteral("Dual")) != QStringLiteral("—"));
        QCOMPARE(panel->value(QStringLiteral("Interaction")), QStringLiteral("0"));
        showDock(*window, "statisticsDock");
        saveScreenshot(*window->findChild<QDockWidget*>(QStringLiteral("statisticsDock")),
                       QStringLiteral("panel-statistics"));
        showDock(*window, "undoHistoryDock");
        saveScreenshot(*window->findChild<QDockWidget*>(QStringLiteral("undoHistoryDock")),
                       QStringLiteral("panel-undo-history"));
    }

    // "Save View for Step" keeps the viewport's camera for the current step: another step goes
    // to its own (default) view, coming back restores the saved one; "Add Callout" labels a
    // part in the step's display; both are undo steps.
    void aSavedStepViewComesBackWithItsStep()
    {
        QTemporaryDir dir;
        auto window = plannedWindow(dir, "press");
        QVERIFY(window);
        auto* steps = window->findChild<unbolt::views::StepsPanel*>();
        auto* viewport = window->findChild<unbolt::views::ViewportWidget*>();
        QVERIFY(steps && viewport);
        QTableView* table = steps->tableView();
        QVERIFY(table->model()->rowCount() >= 3);
        QUndoStack* stack = window->project()->undoStack();
        const int before = stack->count();

        table->selectRow(1);
        QVERIFY(window->currentStep()->index());
        QVERIFY(window->stepDisplay()->isShowing());
        unbolt::views::Camera& camera = viewport->view().camera();
        camera.orbit(0.7, -0.3);
        camera.setDistance(camera.distance() * 1.7);
        const Eigen::Vector3d eye = camera.eye();
        const Eigen::Vector3d up = camera.upVector();
        const double distance = camera.distance();
        QVERIFY(window->saveStepView());
        QCOMPARE(stack->count(), before + 1);
        QCOMPARE(stack->text(stack->count() - 1), QStringLiteral("Save View for Step"));

        table->selectRow(2);
        QVERIFY((camera.eye() - eye).norm() > 1e-3 * distance);  // the other step's own view
        table->selectRow(1);
        QVERIFY((camera.eye() - eye).norm() < 1e-9 * distance);
        QVERIFY((camera.upVector() - up).norm() < 1e-9);
        QCOMPARE(camera.distance(), distance);
        saveScreenshot(*window, QStringLiteral("main-window-step-view"));

        // A callout on the step's first part shows in the viewport's step display.
        const std::uint32_t part = window->currentStep()->presentation().step(1).parts.front();
        QVERIFY(window->addCallout(part, QStringLiteral("Hold this")));
        QCOMPARE(window->stepDisplay()->picture().callouts.size(), std::size_t(1));
        QCOMPARE(window->stepDisplay()->picture().callouts.front().text, QStringLiteral("Hold this"));
        QCoreApplication::processEvents();
        saveScreenshot(*viewport, QStringLiteral("viewport-step-callout"));
        stack->undo();
        QVERIFY(window->stepDisplay()->picture().callouts.empty());

        // Reset goes back to the default view; undoing it brings the saved one back.
        QVERIFY(window->resetStepView());
        QVERIFY((camera.eye() - eye).norm() > 1e-3 * distance);
        stack->undo();
        QVERIFY((camera.eye() - eye).norm() < 1e-9 * distance);
        // No step chosen: the viewport shows the model again.
        table->clearSelection();
        QVERIFY(!window->currentStep()->index());
        QVERIFY(!window->stepDisplay()->isShowing());
    }

    // The sequence views are docks that follow one current step with the timeline and the
    // steps panel; pausing fast-forward brings the action diagram to the front.
    void sequenceViewsFollowTheTimelineAndTheStepsPanel()
    {
        QTemporaryDir dir;
        auto window = plannedWindow(dir, "press");
        QVERIFY(window);
        auto* timeline = window->findChild<unbolt::views::TimelinePanel*>();
        auto* steps = window->findChild<unbolt::views::StepsPanel*>();
        QVERIFY(timeline);
        const unbolt::model::StepPresentation& presentation = window->currentStep()->presentation();
        QVERIFY(presentation.size() >= 3);
        timeline->listWidget()->setCurrentRow(2);
        QCOMPARE(window->currentStep()->index(), std::optional<std::size_t>(2));
        QCOMPARE(steps->tableView()->selectionModel()->selectedRows().front().row(), 2);
        QCOMPARE(window->partSelection()->selected(), presentation.step(2).parts);

        auto* fastForwardDock = window->findChild<QDockWidget*>(QStringLiteral("fastForwardDock"));
        auto* diagramDock = window->findChild<QDockWidget*>(QStringLiteral("actionDiagramDock"));
        QVERIFY(fastForwardDock && diagramDock);
        showDock(*window, "fastForwardDock");
        auto* fastForward = window->findChild<unbolt::views::FastForwardPanel*>();
        fastForward->setTime(1.5);
        fastForward->play();
        fastForward->pause();
        QCoreApplication::processEvents();
        QCOMPARE(window->currentStep()->index(), std::optional<std::size_t>(1));
        QVERIFY(!diagramDock->visibleRegion().isEmpty());
        QVERIFY(fastForwardDock->visibleRegion().isEmpty());  // tabbed behind the diagram now

        timeline->renderAll();
        for (const char* dock :
             {"explodedViewDock", "fastForwardDock", "actionDiagramDock", "progressiveAnimationDock"}) {
            showDock(*window, dock);
            QTest::qWait(50);
            saveScreenshot(*window->findChild<QDockWidget*>(QLatin1String(dock)), QLatin1String(dock));
        }
        saveScreenshot(*window->findChild<QDockWidget*>(QStringLiteral("timelineDock")),
                       QStringLiteral("timelineDock"));
        saveScreenshot(*window, QStringLiteral("main-window-sequence-views"));
    }
};

}  // namespace

QTEST_MAIN(PanelsTest)
#include "panels_test.moc"
