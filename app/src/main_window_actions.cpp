// The main window's menus, toolbar and shortcuts (see main_window.h): File (with Open
// Recent), Edit (with Preferences), View, Plan, Help; the standard key sequences; the recent files in QSettings.
#include "main_window.h"

#include "auto_planner.h"
#include "preferences_dialog.h"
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
    m_fileMenu = menuBar()->addMenu(QString());
    m_importAction = m_fileMenu->addAction(icon("document-import", QStyle::SP_FileDialogNewFolder), QString(), this,
                                           &MainWindow::chooseModelToImport);
    m_reimportAction = m_fileMenu->addAction(QString(), this, &MainWindow::chooseModelToReimport);
    m_reimportAction->setObjectName(QStringLiteral("reimportAction"));
    m_openAction = m_fileMenu->addAction(icon("document-open", QStyle::SP_DialogOpenButton), QString(), this,
                                         &MainWindow::chooseProjectToOpen);
    m_openAction->setShortcut(QKeySequence::Open);
    m_recentMenu = m_fileMenu->addMenu(QString());
    m_recentMenu->setObjectName(QStringLiteral("recentFilesMenu"));
    connect(m_recentMenu, &QMenu::aboutToShow, this, &MainWindow::showRecentFiles);
    showRecentFiles();
    m_fileMenu->addSeparator();
    m_saveAction = m_fileMenu->addAction(icon("document-save", QStyle::SP_DialogSaveButton), QString(), this,
                                         [this] { saveProject(); });
    m_saveAction->setShortcut(QKeySequence::Save);
    m_saveAsAction = m_fileMenu->addAction(QString(), this, &MainWindow::chooseProjectToSaveAs);
    m_saveAsAction->setShortcut(QKeySequence::SaveAs);
    m_closeAction = m_fileMenu->addAction(QString(), this, [this] { closeProject(); });
    m_closeAction->setShortcut(QKeySequence::Close);
    m_fileMenu->addSeparator();
    createPublishingActions();
    m_fileMenu->addSeparator();
    QAction* quit = m_fileMenu->addAction(QString(), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);
    quit->setMenuRole(QAction::QuitRole);
    translated([this, quit] {
        m_fileMenu->setTitle(tr("&File"));
        m_importAction->setText(tr("&Import Model…"));
        m_importAction->setShortcut(QKeySequence(tr("Ctrl+I")));
        m_importAction->setStatusTip(tr("Import a CAD model (glTF, STEP, OBJ, STL, LDraw, …)"));
        m_reimportAction->setText(tr("&Re-import Model…"));
        m_reimportAction->setStatusTip(
            tr("Import a revised version of the model, keeping constraints and notes of the parts that remain"));
        m_openAction->setText(tr("&Open Project…"));
        m_recentMenu->setTitle(tr("Open &Recent"));
        m_saveAction->setText(tr("&Save"));
        m_saveAsAction->setText(tr("Save &As…"));
        m_closeAction->setText(tr("&Close Project"));
        quit->setText(tr("&Quit"));
    });
}

void MainWindow::createEditMenu()
{
    QMenu* edit = menuBar()->addMenu(QString());
    // Own undo and redo actions rather than QUndoStack's: their "Undo" prefix must follow the
    // language.
    QUndoStack* stack = m_project->undoStack();
    m_undoAction = new QAction(icon("edit-undo", QStyle::SP_ArrowBack), QString(), this);
    m_undoAction->setShortcut(QKeySequence::Undo);
    connect(m_undoAction, &QAction::triggered, stack, &QUndoStack::undo);
    connect(stack, &QUndoStack::canUndoChanged, m_undoAction, &QAction::setEnabled);
    m_redoAction = new QAction(icon("edit-redo", QStyle::SP_ArrowForward), QString(), this);
    m_redoAction->setShortcut(QKeySequence::Redo);
    connect(m_redoAction, &QAction::triggered, stack, &QUndoStack::redo);
    connect(stack, &QUndoStack::canRedoChanged, m_redoAction, &QAction::setEnabled);
    connect(stack, &QUndoStack::undoTextChanged, this, &MainWindow::updateUndoTexts);
    connect(stack, &QUndoStack::redoTextChanged, this, &MainWindow::updateUndoTexts);
    updateUndoTexts();
    edit->addAction(m_undoAction);
    edit->addAction(m_redoAction);
    edit->addSeparator();
    m_deleteAction = edit->addAction(QString(), this, &MainWindow::deleteSelection);
    m_deleteAction->setShortcut(QKeySequence::Delete);
    m_selectAllAction = edit->addAction(QString(), this, [this] {
        std::vector<std::uint32_t> all(m_project->assembly().parts.size());
        std::iota(all.begin(), all.end(), 0u);
        m_selection->select(std::move(all));
    });
    m_selectAllAction->setShortcut(QKeySequence::SelectAll);
    QAction* selectNone = edit->addAction(QString(), this, [this] { m_selection->clear(); });
    edit->addSeparator();
    m_findAction = edit->addAction(QString(), this, &MainWindow::findPart);
    m_findAction->setShortcut(QKeySequence::Find);
    edit->addSeparator();
    m_preferencesAction = edit->addAction(QString(), this, &MainWindow::showPreferences);
    m_preferencesAction->setObjectName(QStringLiteral("preferencesAction"));
    m_preferencesAction->setShortcut(QKeySequence::Preferences);
    m_preferencesAction->setMenuRole(QAction::PreferencesRole);
    translated([this, edit, selectNone] {
        edit->setTitle(tr("&Edit"));
        m_deleteAction->setText(tr("&Delete"));
        m_deleteAction->setStatusTip(tr("Delete the selected constraints, or collapse the selected partitions"));
        m_selectAllAction->setText(tr("Select &All Parts"));
        selectNone->setText(tr("Select &None"));
        m_findAction->setText(tr("&Find Part…"));
        m_preferencesAction->setText(tr("Pre&ferences…"));
        m_preferencesAction->setStatusTip(tr("Choose the editor's language"));
    });
}

void MainWindow::updateUndoTexts()
{
    const QString undo = m_project->undoStack()->undoText();
    const QString redo = m_project->undoStack()->redoText();
    m_undoAction->setText(undo.isEmpty() ? tr("&Undo") : tr("&Undo %1").arg(undo));
    m_redoAction->setText(redo.isEmpty() ? tr("&Redo") : tr("&Redo %1").arg(redo));
    m_undoAction->setEnabled(m_project->undoStack()->canUndo());
    m_redoAction->setEnabled(m_project->undoStack()->canRedo());
}

void MainWindow::createViewMenu()
{
    m_viewMenu = menuBar()->addMenu(QString());
    m_zoomInAction = m_viewMenu->addAction(QString());
    m_zoomInAction->setShortcut(QKeySequence::ZoomIn);
    m_zoomOutAction = m_viewMenu->addAction(QString());
    m_zoomOutAction->setShortcut(QKeySequence::ZoomOut);
    // The placeholder central view cannot zoom; the viewport enables and connects these.
    m_zoomInAction->setEnabled(false);
    m_zoomOutAction->setEnabled(false);
    m_viewMenu->addSeparator();
    m_viewMenu->addMenu(m_panelsMenu);
    translated([this] {
        m_viewMenu->setTitle(tr("&View"));
        m_zoomInAction->setText(tr("Zoom &In"));
        m_zoomOutAction->setText(tr("Zoom &Out"));
    });
}

void MainWindow::createPlanMenu()
{
    QMenu* plan = menuBar()->addMenu(QString());
    m_preprocessAction = plan->addAction(icon("system-run", QStyle::SP_BrowserReload), QString(), this,
                                         &MainWindow::choosePreprocessingSettings);
    m_preprocessAction->setEnabled(false);
    m_dualAction = plan->addAction(QString());
    m_dualAction->setCheckable(true);
    m_dualAction->setChecked(m_project->data().planning.dualMotions);
    connect(m_dualAction, &QAction::triggered, this, [this](bool on) {
        model::PlanningSettings settings = m_project->data().planning;
        if (settings.dualMotions == on)
            return;
        settings.dualMotions = on;
        m_project->undoStack()->push(new model::SetPlanningSettingsCommand(m_project, settings));
    });
    translated([this, plan] {
        plan->setTitle(tr("&Plan"));
        m_preprocessAction->setText(tr("&Preprocess…"));
        m_preprocessAction->setStatusTip(tr("Compute the blocking data the planner needs"));
        m_dualAction->setText(tr("Allow &Dual Motions"));
        m_dualAction->setStatusTip(tr("Let parts leave by two-segment paths when no straight motion is free"));
    });
}

void MainWindow::createHelpMenu()
{
    QMenu* help = menuBar()->addMenu(QString());
    QAction* about = help->addAction(QString(), this, &MainWindow::showAbout);
    about->setMenuRole(QAction::AboutRole);
    QAction* aboutQt = help->addAction(QString(), qApp, &QApplication::aboutQt);
    translated([help, about, aboutQt] {
        help->setTitle(tr("&Help"));
        about->setText(tr("&About Unbolt"));
        aboutQt->setText(tr("About &Qt"));
    });
}

void MainWindow::createToolBar()
{
    QToolBar* toolbar = addToolBar(QString());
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
    translated([toolbar] { toolbar->setWindowTitle(tr("Main")); });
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

void MainWindow::showPreferences()
{
    PreferencesDialog dialog(this);
    dialog.exec();
}

void MainWindow::showAbout()
{
    QMessageBox::about(this, tr("About Unbolt"),
                       tr("<h3>Unbolt %1</h3><p>Interactive disassembly planning for CAD assemblies.</p>")
                           .arg(QCoreApplication::applicationVersion()));
}

}  // namespace unbolt::app
