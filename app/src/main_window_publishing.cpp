// Publishing from the editor (see main_window.h): File ▸ Export ▸ the manual as PDF, the steps
// as SVG or PNG pictures, the sequence as an animated glTF or its JSON, the interactive web
// manual (a folder a browser opens); File ▸ Print… and Print
// Preview…. Pages and pictures are drawn on the GUI thread (they come from the offscreen view),
// with a progress dialog whose Cancel stops the export between pages.
#include "main_window.h"

#include "language.h"

#include "unbolt/model/gltf_writer.h"
#include "unbolt/model/project_file.h"
#include "unbolt/model/sequence_json.h"
#include "unbolt/model/web_manual.h"
#include "unbolt/views/current_step.h"
#include "unbolt/views/manual_printer.h"

#include <QAction>
#include <QCoreApplication>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QLocale>
#include <QMenu>
#include <QMessageBox>
#include <QPrintDialog>
#include <QPrintPreviewDialog>
#include <QPrinter>
#include <QProgressDialog>
#include <QStatusBar>

namespace unbolt::app {
namespace {

// A progress dialog that runs the event loop on each report and turns Cancel into a request.
class ExportProgress {
public:
    ExportProgress(QWidget* parent, const QString& label)
        : m_dialog(label, QCoreApplication::translate("unbolt::app::MainWindow", "Cancel"), 0, 1000, parent)
    {
        m_dialog.setWindowModality(Qt::WindowModal);
        m_dialog.setMinimumDuration(0);
        m_dialog.setValue(0);
        m_control.setProgressCallback([this](double fraction, std::string_view) {
            m_dialog.setValue(int(fraction * 1000));
            QCoreApplication::processEvents();
            if (m_dialog.wasCanceled())
                m_control.requestCancel();
        });
    }
    gpu::TaskControl* control() { return &m_control; }

private:
    QProgressDialog m_dialog;
    gpu::TaskControl m_control;
};

}  // namespace

void MainWindow::createPublishingActions()
{
    m_exportMenu = m_fileMenu->addMenu(QString());
    m_exportMenu->setObjectName(QStringLiteral("exportMenu"));
    QAction* pdf = m_exportMenu->addAction(QString(), this, [this] { choosePublicationFile(Publication::Pdf); });
    QAction* svg = m_exportMenu->addAction(QString(), this, [this] { choosePublicationFile(Publication::Svg); });
    QAction* png = m_exportMenu->addAction(QString(), this, [this] { choosePublicationFile(Publication::Png); });
    m_exportMenu->addSeparator();
    QAction* gltf =
        m_exportMenu->addAction(QString(), this, [this] { choosePublicationFile(Publication::AnimatedGltf); });
    QAction* json =
        m_exportMenu->addAction(QString(), this, [this] { choosePublicationFile(Publication::SequenceJson); });
    QAction* web = m_exportMenu->addAction(QString(), this, [this] { choosePublicationFile(Publication::WebManual); });
    QAction* print = m_fileMenu->addAction(QString(), this, &MainWindow::printManual);
    print->setShortcut(QKeySequence::Print);
    QAction* preview = m_fileMenu->addAction(QString(), this, &MainWindow::previewManual);
    translated([=, this] {
        m_exportMenu->setTitle(tr("&Export"));
        pdf->setText(tr("Manual as &PDF…"));
        svg->setText(tr("Steps as &SVG…"));
        png->setText(tr("Steps as P&NG…"));
        gltf->setText(tr("Animated &glTF…"));
        json->setText(tr("Sequence &JSON…"));
        web->setText(tr("&Web Manual…"));
        print->setText(tr("&Print…"));
        preview->setText(tr("Print Pre&view…"));
    });
}

namespace {

views::ManualSettings manualSettings(const model::Project& project, const views::CurrentStep* current)
{
    views::ManualSettings settings;
    settings.title = QFileInfo(project.filePath()).completeBaseName();
    if (current)
        settings.order = current->order();
    return settings;
}

// The manual on the paper the user picked in the print or preview dialog.
views::ManualSettings printSettings(const model::Project& project, const views::CurrentStep* current,
                                    const QPrinter& printer)
{
    views::ManualSettings settings = manualSettings(project, current);
    settings.pageSize = printer.pageLayout().pageSize();
    settings.orientation = printer.pageLayout().orientation();
    return settings;
}

// The language the editor shows (the web manual's strings come through tr()), for the page's
// lang attribute: the stored choice, else the system's where the editor has it, else English.
QString editorLanguage()
{
    const QString stored = storedLanguage();
    const QString code = stored.isEmpty() ? QLocale::system().name().section(QLatin1Char('_'), 0, 0) : stored;
    for (const LanguageChoice& choice : languageChoices())
        if (!choice.code.isEmpty() && choice.code == code)
            return code;
    return QStringLiteral("en");
}

// A printer that starts on the manual's default paper.
void startOnManualPaper(QPrinter& printer)
{
    const views::ManualSettings defaults;
    printer.setPageSize(defaults.pageSize);
    printer.setPageOrientation(defaults.orientation);
}

}  // namespace

void MainWindow::choosePublicationFile(Publication kind)
{
    if (!m_project->data().sequence) {
        QMessageBox::information(this, tr("Export"), tr("There is no sequence to export yet: plan one first."));
        return;
    }
    const QString base = QFileInfo(m_project->filePath()).completeBaseName();
    QString path;
    switch (kind) {
    case Publication::Pdf:
        path = QFileDialog::getSaveFileName(this, tr("Export Manual as PDF"), base + QStringLiteral(".pdf"),
                                            tr("PDF files (*.pdf)"));
        break;
    case Publication::Svg:
    case Publication::Png:
        path = QFileDialog::getExistingDirectory(this, tr("Folder for the Step Pictures"));
        break;
    case Publication::WebManual:
        path = QFileDialog::getExistingDirectory(this, tr("Folder for the Web Manual"));
        break;
    case Publication::AnimatedGltf:
        path = QFileDialog::getSaveFileName(this, tr("Export Animated glTF"), base + QStringLiteral(".glb"),
                                            tr("glTF files (*.glb *.gltf)"));
        break;
    case Publication::SequenceJson:
        path = QFileDialog::getSaveFileName(this, tr("Export Sequence JSON"), base + QStringLiteral(".json"),
                                            tr("JSON files (*.json)"));
        break;
    }
    if (!path.isEmpty())
        exportPublication(kind, path);
}

bool MainWindow::exportPublication(Publication kind, const QString& path)
{
    const model::ProjectData& contents = m_project->data();
    if (!contents.sequence) {
        statusBar()->showMessage(tr("There is no sequence to export yet: plan one first."), 5000);
        return false;
    }
    try {
        switch (kind) {
        case Publication::AnimatedGltf:
            model::writeAnimatedGltf(
                contents.assembly,
                model::StepPresentation(contents.assembly, *contents.sequence, m_currentStep->order()), path);
            break;
        case Publication::SequenceJson:
            model::writeSequenceJson(path, contents.assembly, *contents.sequence);
            break;
        case Publication::WebManual: {
            model::WebManualSettings settings;
            settings.title = manualSettings(*m_project, m_currentStep).title;
            settings.initialOrder = m_currentStep->order();
            settings.language = editorLanguage();
            ExportProgress progress(this, tr("Writing the web manual…"));
            model::writeWebManual(contents, path, settings, progress.control());
            break;
        }
        case Publication::Pdf:
        case Publication::Svg:
        case Publication::Png: {
            views::ManualPrinter printer(m_project, manualSettings(*m_project, m_currentStep));
            ExportProgress progress(this, kind == Publication::Pdf ? tr("Writing the manual…")
                                                                   : tr("Writing the step pictures…"));
            if (kind == Publication::Pdf)
                printer.writePdf(path, progress.control());
            else
                printer.writeStepImages(path,
                                        kind == Publication::Svg ? views::ManualPrinter::ImageFormat::Svg
                                                                 : views::ManualPrinter::ImageFormat::Png,
                                        150, progress.control());
            break;
        }
        }
    } catch (const gpu::Cancelled&) {
        statusBar()->showMessage(tr("Export cancelled"), 5000);
        return false;
    } catch (const std::exception& error) {
        QMessageBox::warning(this, tr("Export"), QString::fromUtf8(error.what()));
        return false;
    }
    statusBar()->showMessage(tr("Exported %1").arg(QDir::toNativeSeparators(path)), 5000);
    return true;
}

void MainWindow::printManual()
{
    QPrinter printer(QPrinter::HighResolution);
    startOnManualPaper(printer);
    QPrintDialog dialog(&printer, this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    views::ManualPrinter manual(m_project, printSettings(*m_project, m_currentStep, printer));
    ExportProgress progress(this, tr("Printing the manual…"));
    try {
        manual.print(printer, progress.control());
    } catch (const gpu::Cancelled&) {
        printer.abort();
        statusBar()->showMessage(tr("Printing cancelled"), 5000);
    }
}

void MainWindow::previewManual()
{
    QPrinter printer(QPrinter::HighResolution);
    startOnManualPaper(printer);
    QPrintPreviewDialog preview(&printer, this);
    preview.setWindowTitle(tr("Print Preview"));
    // Laid out again whenever the preview's page setup changes.
    connect(&preview, &QPrintPreviewDialog::paintRequested, this, [this](QPrinter* target) {
        views::ManualPrinter manual(m_project, printSettings(*m_project, m_currentStep, *target));
        manual.print(*target);
    });
    preview.exec();
}

}  // namespace unbolt::app
