// The main window's import, preprocessing and planning (see main_window.h): a model is
// imported off the GUI thread and then preprocessed in the preprocessing dialog; the
// background planner (auto_planner.h) keeps the sequence current and the status bar says
// how it stands.
#include "main_window.h"

#include "auto_planner.h"
#include "preferences_dialog.h"
#include "preprocess_dialog.h"
#include "unbolt/model/assembly_import.h"
#include "unbolt/model/assembly_info.h"
#include "unbolt/model/document_commands.h"
#include "unbolt/model/reimport.h"
#include "unbolt/views/diagnostics_panel.h"
#include "unbolt/views/part_selection.h"
#include "unbolt/views/statistics_panel.h"

#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QFutureWatcher>
#include <QLabel>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QSpinBox>
#include <QStatusBar>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include <atomic>
#include <cmath>

namespace unbolt::app {

QString MainWindow::modelFileFilter() const
{
    QStringList patterns;
    for (const QString& suffix : model::importableSuffixes())
        patterns << QStringLiteral("*.") + suffix;
    return tr("3D models (%1);;All files (*)").arg(patterns.join(QLatin1Char(' ')));
}

void MainWindow::chooseModelToImport()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Import Model"), QString(), modelFileFilter());
    if (!path.isEmpty())
        importModel(path);
}

void MainWindow::chooseModelToReimport()
{
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Re-import Model"), m_project->assembly().sourcePath, modelFileFilter());
    if (!path.isEmpty())
        reimportModel(path);
}

std::unique_ptr<model::Assembly> MainWindow::loadAssembly(const QString& path)
{
    QProgressDialog progress(tr("Importing %1…").arg(QFileInfo(path).fileName()), tr("Cancel"), 0, 1000, this);
    progress.setWindowTitle(tr("Import"));
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(300);
    std::atomic<bool> cancelled{false};
    std::atomic<int> permille{0};

    struct Outcome {
        std::unique_ptr<model::Assembly> assembly;
        QString error;
    };
    model::ImportOptions options;
    options.ldrawLibrary = storedLDrawLibrary();
    options.progress = [&](double fraction) {
        permille = int(fraction * 1000);
        return !cancelled.load();
    };
    QFutureWatcher<std::shared_ptr<Outcome>> watcher;
    QEventLoop loop;
    connect(&watcher, &QFutureWatcherBase::finished, &loop, &QEventLoop::quit);
    connect(&progress, &QProgressDialog::canceled, this, [&] { cancelled = true; });
    QTimer ticker;
    connect(&ticker, &QTimer::timeout, this, [&] { progress.setValue(permille.load()); });
    ticker.start(50);
    watcher.setFuture(QtConcurrent::run([path, options] {
        auto outcome = std::make_shared<Outcome>();
        try {
            outcome->assembly = std::make_unique<model::Assembly>(model::importAssembly(path, options));
        } catch (const std::exception& error) {
            outcome->error = QString::fromUtf8(error.what());
        }
        return outcome;
    }));
    loop.exec();
    ticker.stop();
    progress.reset();

    const std::shared_ptr<Outcome> outcome = watcher.result();
    if (!outcome->assembly) {
        if (!cancelled)
            QMessageBox::warning(this, tr("Import Failed"), outcome->error);
        statusBar()->showMessage(cancelled ? tr("Import cancelled") : tr("Import failed"), 5000);
    }
    return std::move(outcome->assembly);
}

bool MainWindow::importModel(const QString& path)
{
    std::unique_ptr<model::Assembly> assembly = loadAssembly(path);
    if (!assembly)
        return false;
    m_project->undoStack()->push(new model::ReplaceModelCommand(m_project, std::move(*assembly)));
    addRecentFile(path);
    const model::AssemblyInfo info = model::describeAssembly(m_project->assembly());
    statusBar()->showMessage(
        tr("Imported %n part(s)", nullptr, info.parts) +
            (info.dropped.empty() ? QString() : tr(", %n dropped", nullptr, int(info.dropped.size()))),
        5000);
    preprocess();
    return true;
}

bool MainWindow::reimportModel(const QString& path)
{
    if (m_project->assembly().parts.empty())
        return importModel(path);
    std::unique_ptr<model::Assembly> assembly = loadAssembly(path);
    if (!assembly)
        return false;
    model::ReimportReport report;
    model::ProjectData revised = model::reimported(m_project->data(), std::move(*assembly), &report);
    m_project->undoStack()->push(new model::ReimportModelCommand(m_project, std::move(revised)));
    addRecentFile(path);
    preprocess();
    // The report stays open beside the editor (not modal): what changed, what was not kept.
    auto* box =
        new QMessageBox(report.notKept.isEmpty() ? QMessageBox::Information : QMessageBox::Warning, tr("Re-import"),
                        tr("Re-imported %1.").arg(QFileInfo(path).fileName()), QMessageBox::Ok, this);
    box->setObjectName(QStringLiteral("reimportReport"));
    box->setInformativeText(report.summary());
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->open();
    return true;
}

bool MainWindow::preprocess()
{
    if (m_project->assembly().parts.empty())
        return false;
    PreprocessDialog dialog(m_project->assembly(), m_project->data().preprocessing, this);
    std::optional<model::BlockingData> blocking = dialog.run();
    if (!blocking) {
        if (!dialog.error().isEmpty())
            QMessageBox::warning(this, tr("Preprocessing Failed"), dialog.error());
        statusBar()->showMessage(dialog.error().isEmpty() ? tr("Preprocessing cancelled") : tr("Preprocessing failed"),
                                 5000);
        return false;
    }
    const double seconds = blocking->statistics.secondsTotal;
    m_project->undoStack()->push(new model::SetBlockingDataCommand(m_project, std::move(blocking)));
    statusBar()->showMessage(tr("Preprocessed in %1 s").arg(seconds, 0, 'f', 2), 5000);
    return true;
}

void MainWindow::choosePreprocessingSettings()
{
    const model::PreprocessingSettings current = m_project->data().preprocessing;
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Preprocess"));
    auto* form = new QFormLayout(&dialog);
    auto* intro =
        new QLabel(tr("The blocking data is computed once per model; planning then takes milliseconds."), &dialog);
    intro->setWordWrap(true);
    form->addRow(intro);
    auto* broad = new QSpinBox(&dialog);
    broad->setRange(0, 1024);
    broad->setSpecialValueText(tr("off"));
    broad->setValue(current.broadResolution);
    form->addRow(tr("Broad resolution (6 × r × r):"), broad);
    auto* dense = new QSpinBox(&dialog);
    dense->setRange(1, 4095);
    dense->setSingleStep(2);
    dense->setValue(current.denseResolution);
    form->addRow(tr("Dense cone resolution (odd):"), dense);
    auto* cone = new QDoubleSpinBox(&dialog);
    cone->setRange(0.1, 45);
    cone->setSuffix(tr("°"));
    cone->setValue(current.coneAngle * 180 / M_PI);
    form->addRow(tr("Cone half-angle α:"), cone);
    auto* dual = new QSpinBox(&dialog);
    dual->setRange(0, 65536);
    dual->setSpecialValueText(tr("off"));
    dual->setValue(current.dualMidpoints);
    form->addRow(tr("Dual midpoints N:"), dual);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Preprocess"));
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form->addRow(buttons);
    if (dialog.exec() != QDialog::Accepted)
        return;
    model::PreprocessingSettings settings = current;
    settings.broadResolution = broad->value();
    settings.denseResolution = dense->value() | 1;  // odd: the centre sample is the axis itself
    settings.coneAngle = cone->value() * M_PI / 180;
    settings.dualMidpoints = dual->value();
    if (!(settings == current))
        m_project->undoStack()->push(new model::SetPreprocessingSettingsCommand(m_project, settings));
    preprocess();
}

void MainWindow::showPlanStatus()
{
    const model::ProjectData& d = m_project->data();
    std::optional<double> milliseconds;
    if (d.sequence)
        milliseconds = m_planner->lastPlanMilliseconds();
    m_statisticsPanel->setPlanFigures(milliseconds, m_planner->interference());
    m_diagnosticsPanel->setPlanError(m_planner->lastError());
    if (m_planner->isPlanning()) {
        m_planStatus->setText(tr("Planning…"));
    } else if (!m_planner->lastError().isEmpty()) {
        m_planStatus->setText(tr("Plan failed: %1").arg(m_planner->lastError()));
    } else if (d.sequence) {
        QString text = tr("Plan: %n step(s) in %1 ms", nullptr, int(d.sequence->steps.size()))
                           .arg(m_planner->lastPlanMilliseconds(), 0, 'f', 1);
        if (!d.sequence->stuck.empty())
            text += tr(", %n stuck", nullptr, int(d.sequence->stuck.size()));
        m_planStatus->setText(text);
    } else {
        m_planStatus->setText(d.assembly.parts.empty() ? QString() : tr("Not preprocessed"));
    }
}

void MainWindow::showSelectionStatus()
{
    const std::size_t n = m_selection->selected().size();
    m_selectionStatus->setText(n == 0 ? QString() : tr("%n part(s) selected", nullptr, int(n)));
}

}  // namespace unbolt::app
