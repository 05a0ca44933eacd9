// The main window's menus, toolbar and shortcuts (see main_window.h): File (with Open
// Recent), Edit, View, Plan, Help; the standard key sequences; the recent files in QSettings.
#include "main_window.h"

#include "auto_planner.h"
#include "unbolt/model/document_commands.h"
#include "unbolt/views/constraints_panel.h"
#include "unbolt/views/part_selection.h"
#include "unbolt/views/parts_panel.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDockWidget>
#include <QFileInfo>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSettings>
#include <QStyle>
#include <QToolBar>
#include <QToolButton>
#include <QUndoStack>

#include <numeric>

namespace unbolt::app {
namespace {

const QString kRecentFilesKey = QStringLiteral("recentFiles");

// A theme icon where the desktop has one, else the style's own.
QIcon icon(const char* themeName, QStyle::StandardPixmap fallback)
{
    return QIcon::fromTheme(QLatin1String(themeName), QApplication::style()->standardIcon(fallback));
}

}  // namespace

void MainWindow::createActions()
{
    createFileMenu();
    createEditMenu();
    createViewMenu();
    createPlanMenu();
    createHelpMenu();
    createToolBar();
}

void MainWindow::createFileMenu()
{
    m_fileMenu = menuBar()->addMenu(tr("&File"));
    m_importAction = m_fileMenu->addAction(icon("document-import", QStyle::SP_FileDialogNewFolder),
                                           tr("&Import Model…"), this, &MainWindow::chooseModelToImport);
    m_importAction->setShortcut(QKeySequence(tr("Ctrl+I")));
    m_importAction->setStatusTip(tr("Import a CAD model (glTF, STEP, OBJ, STL, LDraw, …)"));
    m_openAction = m_fileMenu->addAction(icon("document-open", QStyle::SP_DialogOpenButton), tr("&Open Project…"), this,
                                         &MainWindow::chooseProjectToOpen);
    m_openAction->setShortcut(QKeySequence::Open);
    m_recentMenu = m_fileMenu->addMenu(tr("Open &Recent"));
    m_recentMenu->setObjectName(QStringLiteral("recentFilesMenu"));
    connect(m_recentMenu, &QMenu::aboutToShow, this, &MainWindow::showRecentFiles);
    showRecentFiles();
    m_fileMenu->addSeparator();
    m_saveAction = m_fileMenu->addAction(icon("document-save", QStyle::SP_DialogSaveButton), tr("&Save"), this,
                                         [this] { saveProject(); });
    m_saveAction->setShortcut(QKeySequence::Save);
    m_saveAsAction = m_fileMenu->addAction(tr("Save &As…"), this, &MainWindow::chooseProjectToSaveAs);
    m_saveAsAction->setShortcut(QKeySequence::SaveAs);
    m_closeAction = m_fileMenu->addAction(tr("&Close Project"), this, [this] { closeProject(); });
    m_closeAction->setShortcut(QKeySequence::Close);
    m_fileMenu->addSeparator();
    QAction* quit = m_fileMenu->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    quit->setMenuRole(QAction::QuitRole);
}

void MainWindow::createEditMenu()
{
    QMenu* edit = menuBar()->addMenu(tr("&Edit"));
    m_undoAction = m_project->undoStack()->createUndoAction(this, tr("&Undo"));
    m_undoAction->setShortcut(QKeySequence::Undo);
    m_undoAction->setIcon(icon("edit-undo", QStyle::SP_ArrowBack));
    m_redoAction = m_project->undoStack()->createRedoAction(this, tr("&Redo"));
    m_redoAction->setShortcut(QKeySequence::Redo);
    m_redoAction->setIcon(icon("edit-redo", QStyle::SP_ArrowForward));
    edit->addAction(m_undoAction);
    edit->addAction(m_redoAction);
    edit->addSeparator();
    m_deleteAction = edit->addAction(tr("&Delete"), this, &MainWindow::deleteSelection);
    m_deleteAction->setShortcut(QKeySequence::Delete);
    m_deleteAction->setStatusTip(tr("Delete the selected constraints, or collapse the selected partitions"));
    m_selectAllAction = edit->addAction(tr("Select &All Parts"), this, [this] {
        std::vector<std::uint32_t> all(m_project->assembly().parts.size());
        std::iota(all.begin(), all.end(), 0u);
        m_selection->select(std::move(all));
    });
    m_selectAllAction->setShortcut(QKeySequence::SelectAll);
    edit->addAction(tr("Select &None"), this, [this] { m_selection->clear(); });
    edit->addSeparator();
    m_findAction = edit->addAction(tr("&Find Part…"), this, &MainWindow::findPart);
    m_findAction->setShortcut(QKeySequence::Find);
}

void MainWindow::createViewMenu()
{
    m_viewMenu = menuBar()->addMenu(tr("&View"));
    m_zoomInAction = m_viewMenu->addAction(tr("Zoom &In"));
    m_zoomInAction->setShortcut(QKeySequence::ZoomIn);
    m_zoomOutAction = m_viewMenu->addAction(tr("Zoom &Out"));
    m_zoomOutAction->setShortcut(QKeySequence::ZoomOut);
    // The placeholder central view cannot zoom; the viewport enables and connects these.
    m_zoomInAction->setEnabled(false);
    m_zoomOutAction->setEnabled(false);
    m_viewMenu->addSeparator();
    m_viewMenu->addMenu(m_panelsMenu);
}

void MainWindow::createPlanMenu()
{
    QMenu* plan = menuBar()->addMenu(tr("&Plan"));
    m_preprocessAction = plan->addAction(icon("system-run", QStyle::SP_BrowserReload), tr("&Preprocess…"), this,
                                         &MainWindow::choosePreprocessingSettings);
    m_preprocessAction->setStatusTip(tr("Compute the blocking data the planner needs"));
    m_preprocessAction->setEnabled(false);
    m_dualAction = plan->addAction(tr("Allow &Dual Motions"));
    m_dualAction->setCheckable(true);
    m_dualAction->setChecked(m_project->data().planning.dualMotions);
    m_dualAction->setStatusTip(tr("Let parts leave by two-segment paths when no straight motion is free"));
    connect(m_dualAction, &QAction::triggered, this, [this](bool on) {
        model::PlanningSettings settings = m_project->data().planning;
        if (settings.dualMotions == on)
            return;
        settings.dualMotions = on;
        m_project->undoStack()->push(new model::SetPlanningSettingsCommand(m_project, settings));
    });
}

void MainWindow::createHelpMenu()
{
    QMenu* help = menuBar()->addMenu(tr("&Help"));
    QAction* about = help->addAction(tr("&About Unbolt"), this, &MainWindow::showAbout);
    about->setMenuRole(QAction::AboutRole);
    help->addAction(tr("About &Qt"), qApp, &QApplication::aboutQt);
}

void MainWindow::createToolBar()
{
    QToolBar* toolbar = addToolBar(tr("Main"));
    toolbar->setObjectName(QStringLiteral("mainToolBar"));
    toolbar->setToolButtonStyle(Qt::ToolButtonTextBesideIcon);
    toolbar->setMovable(true);
    toolbar->addAction(m_importAction);
    toolbar->addAction(m_openAction);
    toolbar->addAction(m_saveAction);
    toolbar->addSeparator();
    toolbar->addAction(m_undoAction);
    toolbar->addAction(m_redoAction);
    toolbar->addSeparator();
    toolbar->addAction(m_preprocessAction);
    // Undo and redo name their command in the menu; on the toolbar the icon says enough.
    for (QAction* action : {m_undoAction, m_redoAction})
        if (auto* button = qobject_cast<QToolButton*>(toolbar->widgetForAction(action)))
            button->setToolButtonStyle(Qt::ToolButtonIconOnly);
    m_panelsMenu->addSeparator();
    m_panelsMenu->addAction(toolbar->toggleViewAction());
}

QStringList MainWindow::recentFiles() const
{
    return QSettings().value(kRecentFilesKey).toStringList();
}

void MainWindow::addRecentFile(const QString& path)
{
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QStringList files = recentFiles();
    files.removeAll(absolute);
    files.prepend(absolute);
    while (files.size() > kMaxRecentFiles)
        files.removeLast();
    QSettings().setValue(kRecentFilesKey, files);
    showRecentFiles();
}

void MainWindow::showRecentFiles()
{
    m_recentMenu->clear();
    const QStringList files = recentFiles();
    for (int i = 0; i < files.size(); ++i) {
        // "&1 name" gives each of the first nine a mnemonic; the tip has the whole path.
        const QString label = i < 9 ? QStringLiteral("&%1  %2").arg(i + 1).arg(QFileInfo(files[i]).fileName())
                                    : QFileInfo(files[i]).fileName();
        QAction* action = m_recentMenu->addAction(label, this, [this, path = files[i]] { openRecentFile(path); });
        action->setToolTip(files[i]);
        action->setStatusTip(files[i]);
    }
    if (files.isEmpty()) {
        m_recentMenu->addAction(tr("No recent files"))->setEnabled(false);
        return;
    }
    m_recentMenu->addSeparator();
    m_recentMenu->addAction(tr("&Clear Menu"), this, [this] {
        QSettings().remove(kRecentFilesKey);
        showRecentFiles();
    });
}

void MainWindow::openRecentFile(const QString& path)
{
    if (!QFileInfo::exists(path)) {
        QStringList files = recentFiles();
        files.removeAll(path);
        QSettings().setValue(kRecentFilesKey, files);
        showRecentFiles();
        QMessageBox::information(
            this, tr("File Not Found"),
            tr("%1 no longer exists. It has been removed from the recent files.").arg(QDir::toNativeSeparators(path)));
        return;
    }
    if (QFileInfo(path).suffix().compare(QLatin1String("unbolt"), Qt::CaseInsensitive) == 0)
        openProject(path);
    else
        importModel(path);
}

void MainWindow::deleteSelection()
{
    // Delete acts on the panel the user is working in.
    QWidget* focus = QApplication::focusWidget();
    if (focus && m_constraintsPanel->isAncestorOf(focus)) {
        m_constraintsPanel->deleteSelected();
        return;
    }
    if (focus && m_partsPanel->isAncestorOf(focus))
        m_partsPanel->collapseSelectedPartitions();
}

void MainWindow::findPart()
{
    if (auto* dock = qobject_cast<QDockWidget*>(m_partsPanel->parentWidget())) {
        dock->show();
        dock->raise();
    }
    m_partsPanel->focusSearch();
}

void MainWindow::showAbout()
{
    QMessageBox::about(this, tr("About Unbolt"),
                       tr("<h3>Unbolt %1</h3><p>Interactive disassembly planning for CAD assemblies.</p>")
                           .arg(QCoreApplication::applicationVersion()));
}

}  // namespace unbolt::app
