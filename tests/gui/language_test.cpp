// Languages at run time: the press example imported and planned, German picked in the
// Preferences dialog, the menus, docks, panel headers and plan status checked in German (and a
// screenshot kept), then English again; and every shipped German text is finished.
#include "gui_test_support.h"
#include "language.h"
#include "preferences_dialog.h"
#include "unbolt/model/project_command.h"

#include <QComboBox>
#include <QDockWidget>
#include <QFile>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QSettings>
#include <QStandardPaths>
#include <QTableView>
#include <QTest>
#include <QTreeWidget>

#include <memory>

using unbolt::app::MainWindow;

namespace {

// A shown window with the press example imported, preprocessed coarsely and planned.
std::unique_ptr<MainWindow> plannedPressWindow(const QTemporaryDir& dir)
{
    auto window = std::make_unique<MainWindow>();
    window->resize(1440, 900);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get()))
        return nullptr;
    unbolt::test::useCoarsePreprocessing(*window);
    if (!window->importModel(unbolt::test::writeExample(dir, "press")) || !unbolt::test::waitForPlan(*window))
        return nullptr;
    return window;
}

QStringList menuTitles(MainWindow& window)
{
    QStringList titles;
    for (QAction* action : window.menuBar()->actions())
        titles << action->text();
    return titles;
}

QString dockTitle(MainWindow& window, const char* name)
{
    return window.findChild<QDockWidget*>(QLatin1String(name))->windowTitle();
}

QString stepsHeader(MainWindow& window, int section)
{
    return window.findChild<QTableView*>(QStringLiteral("stepsTable"))
        ->horizontalHeader()
        ->model()
        ->headerData(section, Qt::Horizontal)
        .toString();
}

QString statisticsHeader(MainWindow& window)
{
    return window.findChild<QTreeWidget*>(QStringLiteral("statisticsTree"))->headerItem()->text(0);
}

QString planStatus(MainWindow& window)
{
    return window.findChild<QLabel*>(QStringLiteral("planStatus"))->text();
}

// Picks `name` in the Preferences dialog's language list, as the user would.
void pickLanguage(MainWindow& window, const QString& name)
{
    unbolt::app::PreferencesDialog dialog(&window);
    dialog.show();
    auto* choice = dialog.findChild<QComboBox*>(QStringLiteral("languageChoice"));
    QVERIFY(choice);
    const int index = choice->findText(name);
    QVERIFY(index >= 0);
    choice->setCurrentIndex(index);
    QCoreApplication::processEvents();
    dialog.close();
}

class LanguageTest : public QObject {
    Q_OBJECT
private Q_SLOTS:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("UnboltTests"));
        QCoreApplication::setApplicationName(QStringLiteral("UnboltGuiLanguageTests"));
        QSettings().clear();
    }

    void switchesToGermanAndBackAtRunTime()
    {
        QTemporaryDir dir;
        auto window = plannedPressWindow(dir);
        QVERIFY(window);
        QCOMPARE(menuTitles(*window).first(), QStringLiteral("&File"));

        pickLanguage(*window, QStringLiteral("Deutsch"));
        QCOMPARE(unbolt::app::storedLanguage(), QStringLiteral("de"));
        QCOMPARE(menuTitles(*window), (QStringList{QStringLiteral("&Datei"), QStringLiteral("&Bearbeiten"),
                                                   QStringLiteral("&Ansicht"), QStringLiteral("&Planung"),
                                                   QStringLiteral("&Randbedingungen"), QStringLiteral("&Hilfe")}));
        QCOMPARE(dockTitle(*window, "partsDock"), QStringLiteral("Bauteile"));
        QCOMPARE(dockTitle(*window, "constraintsDock"), QStringLiteral("Randbedingungen"));
        QCOMPARE(dockTitle(*window, "stepsDock"), QStringLiteral("Schritte"));
        QCOMPARE(dockTitle(*window, "diagnosticsDock"), QStringLiteral("Diagnose"));
        QCOMPARE(dockTitle(*window, "timelineDock"), QStringLiteral("Zeitleiste"));
        QCOMPARE(dockTitle(*window, "explodedViewDock"), QStringLiteral("Explosionsansicht"));
        QCOMPARE(window->findChild<QComboBox*>(QStringLiteral("presentationOrder"))->itemText(1),
                 QStringLiteral("Montage"));
        QCOMPARE(stepsHeader(*window, 0), QStringLiteral("Schritt"));
        QCOMPARE(stepsHeader(*window, 2), QStringLiteral("Bewegung"));
        QCOMPARE(statisticsHeader(*window), QStringLiteral("Größe"));
        // The undo history names its commands in the language too, with plural forms.
        QCOMPARE(unbolt::model::undoText("Fuse %n Part(s)", 3), QStringLiteral("3 Bauteile verbinden"));
        QCOMPARE(unbolt::model::undoText("Save View for Step"), QStringLiteral("Ansicht für Schritt speichern"));
        QVERIFY2(planStatus(*window).startsWith(QStringLiteral("Plan: 16 Schritte in ")),
                 qPrintable(planStatus(*window)));
        QVERIFY(window->findChild<QLabel*>(QStringLiteral("stepsSummary"))
                    ->text()
                    .startsWith(QStringLiteral("16 Schritte, 6 Bauteile bleiben")));
        unbolt::test::saveScreenshot(*window, QStringLiteral("main-window-german"));

        pickLanguage(*window, QStringLiteral("English"));
        QCOMPARE(unbolt::model::undoText("Fuse %n Part(s)", 1), QStringLiteral("Fuse 1 Part"));
        QCOMPARE(menuTitles(*window),
                 (QStringList{QStringLiteral("&File"), QStringLiteral("&Edit"), QStringLiteral("&View"),
                              QStringLiteral("&Plan"), QStringLiteral("&Constraints"), QStringLiteral("&Help")}));
        QCOMPARE(dockTitle(*window, "partsDock"), QStringLiteral("Parts"));
        QCOMPARE(dockTitle(*window, "stepsDock"), QStringLiteral("Steps"));
        QCOMPARE(stepsHeader(*window, 0), QStringLiteral("Step"));
        QCOMPARE(statisticsHeader(*window), QStringLiteral("Quantity"));
        // The English file gives the plurals their proper forms.
        QVERIFY2(planStatus(*window).startsWith(QStringLiteral("Plan: 16 steps in ")), qPrintable(planStatus(*window)));
        QVERIFY(window->findChild<QLabel*>(QStringLiteral("stepsSummary"))
                    ->text()
                    .startsWith(QStringLiteral("16 steps, 6 parts stay")));
    }

    void theLDrawLibraryFolderIsKeptInThePreferences()
    {
        QSettings().remove(QStringLiteral("import/ldrawLibrary"));
        {
            unbolt::app::PreferencesDialog dialog;
            dialog.show();
            auto* folder = dialog.findChild<QLineEdit*>(QStringLiteral("ldrawLibrary"));
            QVERIFY(folder);
            QVERIFY(folder->text().isEmpty());
            folder->setText(QStringLiteral("/opt/ldraw"));
            QCoreApplication::processEvents();
            unbolt::test::saveScreenshot(dialog, QStringLiteral("preferences-ldraw-library"));
        }
        QCOMPARE(unbolt::app::storedLDrawLibrary(), QStringLiteral("/opt/ldraw"));
        unbolt::app::PreferencesDialog again;
        QCOMPARE(again.findChild<QLineEdit*>(QStringLiteral("ldrawLibrary"))->text(), QStringLiteral("/opt/ldraw"));
        QSettings().remove(QStringLiteral("import/ldrawLibrary"));
    }

    void everyGermanTextIsFinished()
    {
        QFile ts(QStringLiteral(UNBOLT_TRANSLATIONS_DIR "/unbolt_de.ts"));
        QVERIFY(ts.open(QIODevice::ReadOnly));
        const QByteArray text = ts.readAll();
        QVERIFY(text.contains("<translation>"));
        QVERIFY2(!text.contains("type=\"unfinished\""), "unbolt_de.ts has unfinished entries");
        QVERIFY(QFile::exists(QStringLiteral(":/i18n/unbolt_de.qm")));
        QVERIFY(QFile::exists(QStringLiteral(":/i18n/unbolt_en.qm")));
    }
};

}  // namespace

QTEST_MAIN(LanguageTest)
#include "language_test.moc"
