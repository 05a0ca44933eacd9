// The editor's main window: opens with its panels, imports a model off the GUI thread, shows
// the parts, restores its layout. Screenshots go to $UNBOLT_SCREENSHOT_DIR.
#include "main_window.h"
#include "test_files.h"
#include "test_meshes.h"

#include "unbolt/model/part_commands.h"
#include "unbolt/views/assembly_tree.h"

#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTest>
#include <QTimer>

namespace {

void saveScreenshot(QWidget& widget, const QString& name)
{
    const QString dir = qEnvironmentVariable("UNBOLT_SCREENSHOT_DIR");
    if (dir.isEmpty())
        return;
    QDir().mkpath(dir);
    widget.grab().save(dir + QLatin1Char('/') + name + QStringLiteral(".png"));
}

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
    }

    void opensWithItsPanels()
    {
        unbolt::app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const QStringList expected{QStringLiteral("partsDock"), QStringLiteral("constraintsDock"),
                                   QStringLiteral("stepsDock"), QStringLiteral("diagnosticsDock"),
                                   QStringLiteral("statisticsDock")};
        for (const QString& name : expected) {
            auto* dock = window.findChild<QDockWidget*>(name);
            QVERIFY2(dock, qPrintable(name));
            QVERIFY(dock->isVisible());
        }
        saveScreenshot(window, QStringLiteral("main-window-empty"));
    }

    void importsAModelAndListsItsParts()
    {
        QTemporaryDir dir;
        const QString path = blocksModel(dir);
        unbolt::app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.importModel(path));
        QVERIFY(window.assembly());
        QCOMPARE(window.assembly()->parts.size(), std::size_t(4));
        auto* tree = window.findChild<unbolt::views::AssemblyTree*>();
        QVERIFY(tree);
        QCOMPARE(tree->topLevelItemCount(), 1);  // the "frame" group
        QCOMPARE(tree->topLevelItem(0)->childCount(), 4);
        QCOMPARE(tree->topLevelItem(0)->child(2)->text(0), QStringLiteral("block.2"));
        QVERIFY(window.windowTitle().contains(QStringLiteral("blocks.gltf")));
        saveScreenshot(window, QStringLiteral("main-window-imported"));
    }

    void aFailedImportKeepsTheWindowUsable()
    {
        unbolt::app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        // The failure message box is modal: close it as soon as it shows.
        QTimer::singleShot(200, [] {
            if (QWidget* box = QApplication::activeModalWidget())
                box->close();
        });
        QVERIFY(!window.importModel(QStringLiteral("/no/such/model.glb")));
        QVERIFY(!window.assembly());
    }

    void offersToRestoreUnsavedEdits()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("blocks.unbolt"));
        {
            unbolt::app::MainWindow window;
            QVERIFY(window.importModel(blocksModel(dir)));
            QVERIFY(window.saveProjectAs(path));
            QVERIFY(!window.isWindowModified());
            // An edit, autosaved, then the window goes away without saving (a crash).
            window.project()->undoStack()->push(
                new unbolt::model::RenamePartCommand(window.project(), 1, QStringLiteral("renamed, not saved")));
            QVERIFY(window.isWindowModified());
            window.project()->autosave();
        }
        unbolt::app::MainWindow again;
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        QTimer::singleShot(200, [] {
            if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget()))
                box->button(QMessageBox::Yes)->click();
        });
        QVERIFY(again.openProject(path));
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
            unbolt::app::MainWindow window;
            window.show();
            QVERIFY(QTest::qWaitForWindowExposed(&window));
            window.findChild<QDockWidget*>(QStringLiteral("statisticsDock"))->hide();
            window.close();
        }
        unbolt::app::MainWindow again;
        again.show();
        QVERIFY(QTest::qWaitForWindowExposed(&again));
        QVERIFY(!again.findChild<QDockWidget*>(QStringLiteral("statisticsDock"))->isVisible());
        QVERIFY(again.findChild<QDockWidget*>(QStringLiteral("partsDock"))->isVisible());
    }
};

}  // namespace

QTEST_MAIN(MainWindowTest)
#include "main_window_test.moc"
