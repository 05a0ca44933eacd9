// The main window's project file, undo and autosave (see main_window.h): Open, Save, Save As,
// Close, a recovery file written every minute while there are unsaved edits, and the offer
// to restore them when a project is opened (or the editor starts) after a crash.
#include "main_window.h"

#include "auto_planner.h"
#include "unbolt/model/project_file.h"
#include "unbolt/views/part_selection.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

namespace unbolt::app {

void MainWindow::projectChanged(const model::ProjectChange& change)
{
    if (change.what & (model::ModelChanged | model::PartNamesChanged))
        updateTitle();
    if (change.what & model::ModelChanged) {
        m_selection->clear();
        m_selection->highlight({});
    }
    if (change.what & (model::ModelChanged | model::BlockingChanged))
        m_preprocessAction->setEnabled(!m_project->assembly().parts.empty());
    if (change.what & model::PlanningSettingsChanged)
        m_dualAction->setChecked(m_project->data().planning.dualMotions);
}

void MainWindow::updateTitle()
{
    const QString file = m_project->filePath();
    const QString name = !file.isEmpty() ? QFileInfo(file).fileName()
                         : assembly()    ? QFileInfo(assembly()->sourcePath).fileName()
                                         : QString();
    setWindowTitle(name.isEmpty() ? tr("Unbolt[*]") : tr("%1[*] – Unbolt").arg(name));
    setWindowModified(m_project->isModified());
}

void MainWindow::chooseProjectToOpen()
{
    const QString path =
        QFileDialog::getOpenFileName(this, tr("Open Project"), QString(), tr("Unbolt projects (*.unbolt)"));
    if (!path.isEmpty())
        openProject(path);
}

void MainWindow::chooseProjectToSaveAs()
{
    QString path = QFileDialog::getSaveFileName(this, tr("Save Project As"), m_project->filePath(),
                                                tr("Unbolt projects (*.unbolt)"));
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".unbolt");
    saveProjectAs(path);
}

bool MainWindow::confirmDiscardingEdits()
{
    if (!m_project->isModified())
        return true;
    QMessageBox box(
        QMessageBox::Warning, tr("Unsaved Edits"),
        tr("Save the edits to %1 before closing it?").arg(windowTitle().section(QStringLiteral("[*]"), 0, 0)),
        QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    box.setInformativeText(tr("Your edits are lost if you don't save them."));
    box.setDefaultButton(QMessageBox::Save);
    switch (box.exec()) {
    case QMessageBox::Save:
        return saveProject();
    case QMessageBox::Discard:
        m_project->discardRecovery();
        return true;
    default:
        return false;
    }
}

bool MainWindow::closeProject()
{
    if (!confirmDiscardingEdits())
        return false;
    m_project->discardRecovery();
    m_project->reset({});
    statusBar()->showMessage(tr("Project closed"), 5000);
    return true;
}

// Asks whether to restore the edits a crash left of `projectPath`.
bool MainWindow::askToRestore(const QString& projectPath)
{
    QMessageBox box(QMessageBox::Question, tr("Restore Unsaved Edits"),
                    tr("<b>Unbolt closed before your last edits to %1 were saved.</b>")
                        .arg(QFileInfo(projectPath).fileName().toHtmlEscaped()),
                    QMessageBox::Yes | QMessageBox::No, this);
    box.setInformativeText(
        tr("Restore them to continue where you left off, or discard them and open the file as last saved."));
    box.button(QMessageBox::Yes)->setText(tr("&Restore Edits"));
    box.button(QMessageBox::No)->setText(tr("&Discard Edits"));
    box.setDefaultButton(QMessageBox::Yes);
    return box.exec() == QMessageBox::Yes;
}

bool MainWindow::openProject(const QString& path)
{
    if (!confirmDiscardingEdits())
        return false;
    try {
        const QString recovery = model::Project::pendingRecovery(path);
        if (!recovery.isEmpty() && askToRestore(path)) {
            m_project->recover(recovery);
            statusBar()->showMessage(tr("Restored the unsaved edits of %1").arg(QFileInfo(path).fileName()), 5000);
        } else {
            m_project->open(path);
            QFile::remove(recovery);
            statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()), 5000);
        }
    } catch (const model::ProjectFileError& error) {
        QMessageBox::warning(this, tr("Cannot Open the Project"), QString::fromUtf8(error.what()));
        return false;
    }
    addRecentFile(path);
    return true;
}

void MainWindow::offerCrashRecovery()
{
    for (const QString& path : recentFiles())
        if (!model::Project::pendingRecovery(path).isEmpty() && QFileInfo::exists(path)) {
            openProject(path);  // asks whether to restore
            return;
        }
}

bool MainWindow::saveProject()
{
    if (m_project->filePath().isEmpty()) {
        chooseProjectToSaveAs();
        return !m_project->isModified();
    }
    return saveProjectAs(m_project->filePath());
}

bool MainWindow::saveProjectAs(const QString& path)
{
    // The file holds the sequence of what it saves: finish a plan still under way first.
    m_planner->settle();
    try {
        m_project->saveAs(path);
    } catch (const model::ProjectFileError& error) {
        QMessageBox::warning(this, tr("Cannot Save the Project"), QString::fromUtf8(error.what()));
        return false;
    }
    addRecentFile(path);
    statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 5000);
    return true;
}

void MainWindow::autosave()
{
    try {
        m_project->autosave();
    } catch (const model::ProjectFileError& error) {
        statusBar()->showMessage(tr("Autosave failed: %1").arg(QString::fromUtf8(error.what())), 10000);
    }
}

}  // namespace unbolt::app
