// Shared GUI test support (see gui_test_support.h).
#include "gui_test_support.h"

#include "auto_planner.h"
#include "unbolt/examples/generators.h"
#include "unbolt/model/document_commands.h"
#include "unbolt/model/example_assembly.h"
#include "unbolt/model/gltf_writer.h"

#include <QAbstractButton>
#include <QApplication>
#include <QDir>
#include <QMessageBox>
#include <QTest>
#include <QTimer>

namespace unbolt::test {

QString writeExample(const QTemporaryDir& dir, const char* kind)
{
    return writeExample(dir, kind, {});
}

QString writeExample(const QTemporaryDir& dir, const char* kind, const examples::Parameters& parameters)
{
    const QString path = dir.filePath(QString::fromLatin1(kind) + QStringLiteral(".glb"));
    model::writeGltf(model::assemblyFromExample(examples::generate(kind, parameters)), path);
    return path;
}

void useCoarsePreprocessing(app::MainWindow& window)
{
    model::PreprocessingSettings settings = window.project()->data().preprocessing;
    settings.broadResolution = 11;
    settings.denseResolution = 5;
    settings.dualMidpoints = 8;
    window.project()->undoStack()->push(new model::SetPreprocessingSettingsCommand(window.project(), settings));
}

std::unique_ptr<app::MainWindow> plannedWindow(const QTemporaryDir& dir, const char* kind,
                                               const examples::Parameters& parameters)
{
    auto window = std::make_unique<app::MainWindow>();
    window->resize(1440, 900);
    window->show();
    if (!QTest::qWaitForWindowExposed(window.get()))
        return nullptr;
    useCoarsePreprocessing(*window);
    if (!window->importModel(writeExample(dir, kind, parameters)) || !waitForPlan(*window))
        return nullptr;
    return window;
}

bool waitForPlan(app::MainWindow& window)
{
    window.autoPlanner()->settle();
    QCoreApplication::processEvents();
    return window.autoPlanner()->lastError().isEmpty();
}

void saveScreenshot(QWidget& widget, const QString& name)
{
    const QString dir = qEnvironmentVariable("UNBOLT_SCREENSHOT_DIR");
    if (dir.isEmpty())
        return;
    QDir().mkpath(dir);
    QCoreApplication::processEvents();
    widget.grab().save(dir + QLatin1Char('/') + name + QStringLiteral(".png"));
}

void answerNextMessageBox(int button)
{
    auto* poll = new QTimer;
    poll->setInterval(20);
    QObject::connect(poll, &QTimer::timeout, [poll, button] {
        if (auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget())) {
            poll->stop();
            poll->deleteLater();
            box->button(QMessageBox::StandardButton(button))->click();
        }
    });
    poll->start();
}

}  // namespace unbolt::test
