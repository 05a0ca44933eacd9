// The main window's project file, undo and autosave (see main_window.h): Open, Save, Save As,
// Undo/Redo from the project's stack, a recovery file written every minute while there are
// unsaved edits, and the offer to restore them when a project is opened after a crash.
#include "main_window.h"

#include "unbolt/model/project_file.h"

#include <QAction>
#include <QFileDialog>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QTimer>
#include <QUndoStack>

namespace unbolt::app {

void MainWindow::createProjectActions(QMenu* file)
{
    QAction* open = file->addAction(tr("&Open Project…"), this, &MainWindow::chooseProjectToOpen);
    open->setShortcut(QKeySequence::Open);
    QAction* save = file->addAction(tr("&Save"), this, [this] { saveProject(); });
    save->setShortcut(QKeySequence::Save);
    QAction* saveAs = file->addAction(tr("Save &As…"), this, &MainWindow::chooseProjectToSaveAs);
    saveAs->setShortcut(QKeySequence::SaveAs);

    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    QAction* undo = m_project->undoStack()->createUndoAction(this, tr("&Undo"));
    undo->setShortcut(QKeySequence::Undo);
    QAction* redo = m_project->undoStack()->createRedoAction(this, tr("&Redo"));
    redo->setShortcut(QKeySequence::Redo);
    edit->addAction(undo);
    edit->addAction(redo);

    m_autosaveTimer = new QTimer(this);
    m_autosaveTimer->setInterval(60 * 1000);
    connect(m_autosaveTimer, &QTimer::timeout, this, &MainWindow::autosave);
    m_autosaveTimer->start();
}

void MainWindow::projectChanged(const model::ProjectChange& change)
{
    if (change.what & (model::ModelChanged | model::PartNamesChanged))
        showAssembly();
}

void MainWindow::updateTitle()
{
    const QString file = m_project->filePath();
    const QString name = !file.isEmpty() ? QFileInfo(file).fileName()
                         : assembly()    ? QFileInfo(assembly()->sourcePath).fileName()
                                         : QString();
    setWindowTitle(name.isEmpty() ? tr("Unbolt") : tr("%1[*] – Unbolt").arg(name));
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

bool MainWindow::openProject(const QString& path)
{
    try {
        const QString recovery = model::Project::pendingRecovery(path);
        if (!recovery.isEmpty() &&
            QMessageBox::question(
                this, tr("Restore unsaved edits?"),
                tr("Unbolt closed without saving your last edits to %1. Restore them?").arg(QFileInfo(path).fileName()),
                QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes) == QMessageBox::Yes) {
            m_project->recover(recovery);
            statusBar()->showMessage(tr("Restored the unsaved edits of %1").arg(QFileInfo(path).fileName()), 5000);
        } else {
            m_project->open(path);
            QFile::remove(recovery);
            statusBar()->showMessage(tr("Opened %1").arg(QFileInfo(path).fileName()), 5000);
        }
    } catch (const model::ProjectFileError& error) {
        QMessageBox::warning(this, tr("Cannot open the project"), QString::fromUtf8(error.what()));
        return false;
    }
    return true;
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
    try {
        m_project->saveAs(path);
    } catch (const model::ProjectFileError& error) {
        QMessageBox::warning(this, tr("Cannot save the project"), QString::fromUtf8(error.what()));
        return false;
    }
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
