// The editor's main window (see main_window.h): construction, the saved layout, closing.
#include "main_window.h"

#include "auto_planner.h"
#include "unbolt/model/motion_inspection.h"
#include "unbolt/views/part_selection.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QEvent>
#include <QLabel>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>

namespace unbolt::app {

MainWindow::MainWindow(QWidget* parent) : QMainWindow(parent)
{
    setObjectName(QStringLiteral("MainWindow"));
    setDockOptions(QMainWindow::AnimatedDocks | QMainWindow::AllowNestedDocks | QMainWindow::AllowTabbedDocks);
    m_project = new model::Project(this);
    m_selection = new views::PartSelection(this);
    m_planner = new AutoPlanner(m_project, this);
    connect(m_project, &model::Project::changed, this, &MainWindow::projectChanged);
    connect(m_project, &model::Project::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_project, &model::Project::filePathChanged, this, &MainWindow::updateTitle);

    setCentralWidget(createCentralView());
    createDocks();
    createActions();
    addViewportActions();
    createConstraintTools();
    createStepViewTools();
    connect(m_planner, &AutoPlanner::planningStarted, this, &MainWindow::showPlanStatus);
    connect(m_planner, &AutoPlanner::planned, this, &MainWindow::showPlanStatus);
    connect(m_planner, &AutoPlanner::planFailed, this, &MainWindow::showPlanStatus);
    connect(m_planner, &AutoPlanner::interferenceChanged, this, &MainWindow::showPlanStatus);
    connect(m_selection, &views::PartSelection::selectionChanged, this, &MainWindow::showSelectionStatus);

    m_planStatus = new QLabel(this);
    m_planStatus->setObjectName(QStringLiteral("planStatus"));
    m_selectionStatus = new QLabel(this);
    statusBar()->addPermanentWidget(m_selectionStatus);
    statusBar()->addPermanentWidget(m_planStatus);
    statusBar()->showMessage(tr("Ready"));
    showPlanStatus();
    updateTitle();

    // Autosave writes only while there are unsaved edits (Project::autosave).
    m_autosaveTimer = new QTimer(this);
    m_autosaveTimer->setInterval(60 * 1000);
    connect(m_autosaveTimer, &QTimer::timeout, this, &MainWindow::autosave);
    m_autosaveTimer->start();

    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("mainWindow/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("mainWindow/state")).toByteArray());
    if (!settings.contains(QStringLiteral("mainWindow/geometry")))
        resize(1440, 900);
}

MainWindow::~MainWindow()
{
    // Closing hides the docks: their tools must not ask this half-destroyed window for motions.
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        disconnect(dock, &QDockWidget::visibilityChanged, nullptr, nullptr);
}

const model::Assembly* MainWindow::assembly() const
{
    return m_project->assembly().parts.empty() ? nullptr : &m_project->assembly();
}

void MainWindow::translated(std::function<void()> setTexts)
{
    setTexts();
    m_retranslations.push_back(std::move(setTexts));
}

void MainWindow::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QMainWindow::changeEvent(event);
}

void MainWindow::retranslateUi()
{
    for (const auto& setTexts : m_retranslations)
        setTexts();
    // The texts made from the project's state: the title, the status bar, Open Recent.
    updateTitle();
    updateUndoTexts();
    showRecentFiles();
    showPlanStatus();
    showSelectionStatus();
    statusBar()->clearMessage();
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!confirmDiscardingEdits()) {
        event->ignore();
        return;
    }
    QSettings settings;
    settings.setValue(QStringLiteral("mainWindow/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("mainWindow/state"), saveState());
    m_project->discardRecovery();
    event->accept();
}

}  // namespace unbolt::app
