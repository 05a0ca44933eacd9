// A STEP assembly imported into the editor (built only with Open CASCADE): the parts tree
// lists its products, the import file dialog offers STEP, and the model preprocesses and
// plans like any other. The screenshot goes to $UNBOLT_SCREENSHOT_DIR.
#include "cad_test_files.h"
#include "gui_test_support.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/views/parts_panel.h"

#include <QTest>
#include <QTreeView>

using unbolt::app::MainWindow;

class CadImportGuiTest : public QObject {
    Q_OBJECT

private slots:
    void importsAStepAssembly()
    {
        QVERIFY(unbolt::model::importableSuffixes().contains(QStringLiteral("step")));
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("bench.step"));
        unbolt::model::test::writeBench(path);
        MainWindow window;
        window.resize(1280, 800);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        unbolt::test::useCoarsePreprocessing(window);
        QVERIFY(window.importModel(path));
        QVERIFY(window.assembly());
        QCOMPARE(window.assembly()->parts.size(), std::size_t(7));
        QCOMPARE(window.assembly()->geometries.size(), std::size_t(3));
        auto* panel = window.findChild<unbolt::views::PartsPanel*>();
        QVERIFY(panel);
        QAbstractItemModel* tree = panel->treeView()->model();
        QCOMPARE(tree->rowCount(), 7);
        QCOMPARE(tree->index(0, 0).data().toString(), QStringLiteral("plate"));
        QVERIFY(window.windowTitle().contains(QStringLiteral("bench.step")));
        QVERIFY(window.project()->data().blocking);
        QVERIFY(unbolt::test::waitForPlan(window));
        QVERIFY(window.project()->data().sequence);
        unbolt::test::saveScreenshot(window, QStringLiteral("main-window-step-import"));
    }
};

QTEST_MAIN(CadImportGuiTest)
#include "cad_import_gui_test.moc"
