// The editor's main window end to end: it opens with its panels, imports a model off the GUI
// thread and preprocesses it in a dialog while the event loop keeps turning, plans in the
// background, fuses parts from the parts tree, undoes and redoes exactly, saves and reopens
// the same project, keeps recent files, restores its layout and offers to restore the edits
// a crash left. Screenshots go to $UNBOLT_SCREENSHOT_DIR.
#include "auto_planner.h"
#include "gui_test_support.h"
#include "language.h"
#include "test_files.h"
#include "test_meshes.h"

#include "unbolt/model/part_commands.h"
#include "unbolt/model/parts_tree_model.h"
#include "unbolt/model/web_manual.h"
#include "unbolt/views/part_selection.h"
#include "unbolt/views/parts_panel.h"
#include "unbolt/views/statistics_panel.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QLineEdit>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QPrintPreviewDialog>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>
#include <QTimer>
#include <QTreeView>

using unbolt::app::MainWindow;
using unbolt::test::saveScreenshot;

namespace {

// Four blocks in a "frame" group, written as blocks.gltf in `dir`.
QString blocksModel(const QTemporaryDir& dir)
{
    unbolt::model::test::GltfBuilder gltf;
    const int cube = gltf.addMesh(unbolt::gpu::test::box({0, 0, 0}, {1, 1, 1}), QStringLiteral("cube"),
                                  gltf.addMaterial(0.8f, 0.3f, 0.1f));
    const int group = gltf.addNode(QStringLiteral("frame"), -1);
    for (int i = 0; i < 4; ++i)
        gltf.addNode(QStringLiteral("block.%1").arg(i), cube, group,
                     {{QStringLiteral("translation"), QJsonArray{1.5 * i, 0, 0}}});
    const QString path = dir.filePath(QStringLiteral("blocks.gltf"));
    gltf.write(path);
    return path;
}

class MainWindowTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("UnboltTests"));
        QCoreApplication::setApplicationName(QStringLiteral("UnboltGuiTests"));
        QSettings().clear();
        unbolt::app::applyStoredLanguage();  // as the app starts: English plurals ("1 part", "16 steps")
    }

    void opensWithItsPanels()
    {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const QStringList expected{QStringLiteral("partsDock"),      QStringLiteral("constraintsDock"),
                                   QStringLiteral("stepsDock"),      QStringLiteral("diagnosticsDock"),
                                   QStringLiteral("statisticsDock"), QStringLiteral("undoHistoryDock")};
        for (const QString& name : expected) {
            auto* dock = window.findChild<QDockWidget*>(name);
            QVERIFY2(dock, qPrintable(name));
            QVERIFY2(dock->toggleViewAction()->isChecked(), qPrintable(name));  // open (maybe a tab behind)
        }
        QStringList menus;
        for (QAction* menu : window.menuBar()->actions())
            menus << menu->text().remove(QLatin1Char('&'));
        QCOMPARE(menus, (QStringList{QStringLiteral("File"), QStringLiteral("Edit"), QStringLiteral("View"),
                                     QStringLiteral("Plan"), QStringLiteral("Constraints"), QStringLiteral("Help")}));
        saveScreenshot(window, QStringLiteral("main-window-empty"));
    }

    void importsAModelAndListsItsParts()
    {
        QTemporaryDir dir;
        const QString path = blocksModel(dir);
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.importModel(path));
        QVERIFY(window.assembly());
        QCOMPARE(window.assembly()->parts.size(), std::size_t(4));
        auto* panel = window.findChild<unbolt::views::PartsPanel*>();
        QVERIFY(panel);
        QAbstractItemModel* tree = panel->treeView()->model();
        QCOMPARE(tree->rowCount(), 4);
        QCOMPARE(tree->index(2, 0).data().toString(), QStringLiteral("block.2"));
        QVERIFY(window.windowTitle().contains(QStringLiteral("blocks.gltf")));
        // The known bug: the statistics said "No model loaded." after an import.
        auto* statistics = window.findChild<unbolt::views::StatisticsPanel*>();
        QCOMPARE(statistics->value(QStringLiteral("Parts")), QStringLiteral("4"));
        QVERIFY(window.project()->data().blocking);  // preprocessed right after the import
        saveScreenshot(window, QStringLiteral("main-window-imported"));
    }

    void aFailedImportKeepsTheWindowUsable()
    {
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        unbolt::test::answerNextMessageBox(QMessageBox::Ok);
        QVERIFY(!window.importModel(QStringLiteral("/no/such/model.glb")));
        QVERIFY(!window.assembly());
    }

    void importPreprocessPlanFuseUndoRedoSaveReopen()
    {
        QTemporaryDir dir;
        const QString model = unbolt::test::writeExample(dir, "press");
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        unbolt::test::useCoarsePreprocessing(window);
        QVERIFY(window.importModel(model));
        QVERIFY(window.project()->data().blocking);
        QVERIFY(unbolt::test::waitForPlan(window));
        QVERIFY(window.project()->data().sequence);
        QVERIFY(!window.project()->data().sequence->steps.empty());
        const unbolt::model::PlanResult planned = *window.project()->data().sequence;
        QUndoStack* stack = window.project()->undoStack();
        QCOMPARE(stack->count(), 3);  // settings, import, preprocess: the plan is no step of its own

        // Fuse the first two parts from the parts tree's context menu action.
        auto* panel = window.findChild<unbolt::views::PartsPanel*>();
        QTreeView* tree = panel->treeView();
        tree->selectionModel()->select(tree->model()->index(0, 0), QItemSelectionModel::Select);
        tree->selectionModel()->select(tree->model()->index(1, 0), QItemSelectionModel::Select);
        QCOMPARE(window.partSelection()->selected(), (std::vector<std::uint32_t>{0, 1}));
        auto* fuse = panel->findChild<QAction*>(QStringLiteral("fuseSelectedAction"));
        QVERIFY(fuse);
        fuse->trigger();
        QCOMPARE(window.project()->data().partitions.size(), std::size_t(1));
        QCOMPARE(window.project()->data().partitions[0].parts, (std::vector<std::uint32_t>{0, 1}));
        QCOMPARE(tree->model()->rowCount(), int(window.assembly()->parts.size()) - 1);  // a group node
        QVERIFY(unbolt::test::waitForPlan(window));
        const unbolt::model::ProjectData fused = window.project()->data();

        stack->undo();
        QVERIFY(window.project()->data().partitions.empty());
        QVERIFY(unbolt::test::waitForPlan(window));
        QVERIFY(unbolt::model::samePlan(*window.project()->data().sequence, planned));
        stack->redo();
        QVERIFY(unbolt::test::waitForPlan(window));
        QVERIFY(unbolt::model::sameProject(window.project()->data(), fused));

        const QString path = dir.filePath(QStringLiteral("press.unbolt"));
        QVERIFY(window.saveProjectAs(path));
        QVERIFY(!window.isWindowModified());
        MainWindow reopened;
        QVERIFY(reopened.openProject(path));
        QVERIFY(unbolt::test::waitForPlan(reopened));
        QVERIFY(unbolt::model::sameProject(reopened.project()->data(), window.project()->data()));
        QVERIFY(!reopened.isWindowModified());
        QCOMPARE(reopened.recentFiles().front(), QFileInfo(path).absoluteFilePath());
    }

    void exportsTheManualPicturesAndAnimationFromTheFileMenu()
    {
        QTemporaryDir dir;
        auto window = unbolt::test::plannedWindow(dir, "press");
        QVERIFY(window);
        auto* exportMenu = window->findChild<QMenu*>(QStringLiteral("exportMenu"));
        QVERIFY(exportMenu);
        QStringList entries;
        for (QAction* action : exportMenu->actions())
            if (!action->isSeparator())
                entries << action->text().remove(QLatin1Char('&'));
        QCOMPARE(entries, (QStringList{QStringLiteral("Manual as PDF…"), QStringLiteral("Steps as SVG…"),
                                       QStringLiteral("Steps as PNG…"), QStringLiteral("Animated glTF…"),
                                       QStringLiteral("Sequence JSON…"), QStringLiteral("Web Manual…")}));
        QStringList file;
        for (QAction* action : window->findChild<QMenu*>(QStringLiteral("exportMenu"))->parentWidget()->actions())
            file << action->text().remove(QLatin1Char('&'));
        QVERIFY(file.contains(QStringLiteral("Print…")));
        QVERIFY(file.contains(QStringLiteral("Print Preview…")));

        using Publication = MainWindow::Publication;
        const QString pdf = dir.filePath(QStringLiteral("press.pdf"));
        QVERIFY(window->exportPublication(Publication::Pdf, pdf));
        QVERIFY(QFileInfo(pdf).size() > 10000);
        const QString png = dir.filePath(QStringLiteral("png"));
        QVERIFY(window->exportPublication(Publication::Png, png));
        const std::size_t steps = window->project()->data().sequence->steps.size();
        QCOMPARE(std::size_t(QDir(png).entryList({QStringLiteral("step-*.png")}).size()), steps);
        const QString glb = dir.filePath(QStringLiteral("press.glb"));
        QVERIFY(window->exportPublication(Publication::AnimatedGltf, glb));
        QVERIFY(QFileInfo::exists(glb));
        const QString json = dir.filePath(QStringLiteral("press.json"));
        QVERIFY(window->exportPublication(Publication::SequenceJson, json));
        QVERIFY(QFileInfo::exists(json));
        if (unbolt::model::webManualAvailable()) {
            const QString web = dir.filePath(QStringLiteral("web"));
            QVERIFY(window->exportPublication(Publication::WebManual, web));
            QVERIFY(QFileInfo::exists(web + QStringLiteral("/index.html")));
        }
        // Print Preview shows the manual's pages; looked at through its screenshot.
        bool previewed = false;
        QTimer::singleShot(0, [&] {
            for (QWidget* top : QApplication::topLevelWidgets())
                if (auto* preview = qobject_cast<QPrintPreviewDialog*>(top); preview && preview->isVisible()) {
                    QTest::qWait(500);
                    preview->resize(900, 1000);
                    QTest::qWait(200);
                    unbolt::test::saveScreenshot(*preview, QStringLiteral("print-preview"));
                    previewed = true;
                    preview->reject();
                }
        });
        QAction* previewAction = nullptr;
        for (QAction* action : exportMenu->parentWidget()->actions())
            if (action->text().remove(QLatin1Char('&')) == QStringLiteral("Print Preview…"))
                previewAction = action;
        QVERIFY(previewAction);
        previewAction->trigger();
        QVERIFY(previewed);

        // A folder that cannot be made fails with a message, not a crash.
        unbolt::test::answerNextMessageBox(QMessageBox::Ok);
        QVERIFY(!window->exportPublication(Publication::Svg, QStringLiteral("/proc/unbolt-no-such/svg")));
    }

    void theEventLoopTurnsDuringPreprocessing()
    {
        QTemporaryDir dir;
        const QString model = unbolt::test::writeExample(dir, "press");
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        // Preprocessing at the default settings, so the dialog stays up a while.
        int ticksWhileUp = 0;
        bool screenshotTaken = false;
        QTimer ticker;
        ticker.setInterval(10);
        connect(&ticker, &QTimer::timeout, this, [&] {
            QWidget* modal = QApplication::activeModalWidget();
            if (!modal || modal->objectName() != QLatin1String("preprocessDialog"))
                return;
            ++ticksWhileUp;
            if (ticksWhileUp == 30 && !screenshotTaken) {
                screenshotTaken = true;
                saveScreenshot(*modal, QStringLiteral("preprocess-dialog"));
            }
        });
        ticker.start();
        QVERIFY(window.importModel(model));
        ticker.stop();
        QVERIFY(window.project()->data().blocking);
        QVERIFY2(ticksWhileUp >= 20, qPrintable(QStringLiteral("%1 ticks").arg(ticksWhileUp)));
    }

    void theStandardShortcutsWork()
    {
        QTemporaryDir dir;
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.importModel(blocksModel(dir)));
        window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        auto* panel = window.findChild<unbolt::views::PartsPanel*>();
        panel->treeView()->setFocus();
        QTest::keySequence(&window, QKeySequence::SelectAll);
        QCOMPARE(window.partSelection()->selected().size(), std::size_t(4));
        QTest::keySequence(&window, QKeySequence::Find);
        QCOMPARE(QApplication::focusWidget(), panel->searchField());
        QTest::keyClicks(panel->searchField(), QStringLiteral("block.3"));
        QCOMPARE(panel->treeView()->model()->rowCount(), 1);
        window.project()->undoStack()->push(
            new unbolt::model::RenamePartCommand(window.project(), 0, QStringLiteral("renamed")));
        panel->treeView()->setFocus();
        QTest::keySequence(&window, QKeySequence::Undo);
        QCOMPARE(window.assembly()->parts[0].name, QStringLiteral("block.0"));
        QTest::keySequence(&window, QKeySequence::Redo);
        QCOMPARE(window.assembly()->parts[0].name, QStringLiteral("renamed"));
    }

    void keepsRecentFilesAndDropsMissingOnes()
    {
        QSettings().remove(QStringLiteral("recentFiles"));
        QTemporaryDir dir;
        MainWindow window;
        QVERIFY(window.importModel(blocksModel(dir)));
        for (int i = 0; i < 12; ++i)
            QVERIFY(window.saveProjectAs(dir.filePath(QStringLiteral("p%1.unbolt").arg(i))));
        QCOMPARE(window.recentFiles().size(), MainWindow::kMaxRecentFiles);
        QCOMPARE(QFileInfo(window.recentFiles().front()).fileName(), QStringLiteral("p11.unbolt"));
        const QString missing = window.recentFiles().at(1);
        QVERIFY(QFile::remove(missing));
        auto* menu = window.findChild<QMenu*>(QStringLiteral("recentFilesMenu"));
        QVERIFY(menu);
        emit menu->aboutToShow();
        QAction* entry = nullptr;
        for (QAction* a : menu->actions())
            if (a->toolTip() == missing)
                entry = a;
        QVERIFY(entry);
        unbolt::test::answerNextMessageBox(QMessageBox::Ok);
        entry->trigger();
        QVERIFY(!window.recentFiles().contains(missing));
        QCOMPARE(window.recentFiles().size(), MainWindow::kMaxRecentFiles - 1);
    }

    void offersToRestoreUnsavedEdits()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("blocks.unbolt"));
        {
            MainWindow window;
            QVERIFY(window.importModel(blocksModel(dir)));
            QVERIFY(window.saveProjectAs(path));
            QVERIFY(!window.isWindowModified());
            // An edit, autosaved, then the window goes away without saving (a crash).
            window.project()->undoStack()->push(
                new unbolt::model::RenamePartCommand(window.project(), 1, QStringLiteral("renamed, not saved")));
            QVERIFY(window.isWindowModified());
            window.project()->autosave();
        }
        MainWindow again;
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        QTimer::singleShot(300, [] {
            if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
                saveScreenshot(*box, QStringLiteral("restore-offer"));
                box->button(QMessageBox::Yes)->click();
            }
        });
        again.offerCrashRecovery();  // on start: the recent project has a recovery file
        QCOMPARE(again.assembly()->parts[1].name, QStringLiteral("renamed, not saved"));
        QVERIFY(again.isWindowModified());
        QVERIFY(again.saveProject());
        QVERIFY(unbolt::model::Project::pendingRecovery(path).isEmpty());
        again.project()->undoStack()->undo();  // nothing to undo: the restored edits are the start
        QCOMPARE(again.assembly()->parts[1].name, QStringLiteral("renamed, not saved"));
    }

    void restoresItsDockLayout()
    {
        {
            MainWindow window;
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            window.findChild<QDockWidget*>(QStringLiteral("statisticsDock"))->close();
            window.close();
        }
        MainWindow again;
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        QVERIFY(!again.findChild<QDockWidget*>(QStringLiteral("statisticsDock"))->toggleViewAction()->isChecked());
        QVERIFY(again.findChild<QDockWidget*>(QStringLiteral("partsDock"))->isVisible());
    }
};

}  // namespace

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
