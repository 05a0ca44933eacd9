// The main window's panels (see main_window.h): each in a dock that can be closed, moved,
// floated and tabbed; the layout is saved on close and restored on start (main_window.cpp).
#include "main_window.h"

#include "unbolt/views/action_diagram_panel.h"
#include "unbolt/views/constraints_panel.h"
#include "unbolt/views/current_step.h"
#include "unbolt/views/diagnostics_panel.h"
#include "unbolt/views/exploded_view_panel.h"
#include "unbolt/views/fast_forward_panel.h"
#include "unbolt/views/parts_panel.h"
#include "unbolt/views/progressive_animation_panel.h"
#include "unbolt/views/statistics_panel.h"
#include "unbolt/views/steps_panel.h"
#include "unbolt/views/timeline_panel.h"

#include <QDockWidget>
#include <QMenu>
#include <QUndoView>

namespace unbolt::app {

QDockWidget* MainWindow::addPanel(const QString& name, QWidget* panel, Qt::DockWidgetArea area)
{
    auto* dock = new QDockWidget(this);
    dock->setObjectName(name);
    dock->setWidget(panel);
    dock->setFeatures(QDockWidget::DockWidgetClosable | QDockWidget::DockWidgetMovable |
                      QDockWidget::DockWidgetFloatable);
    addDockWidget(area, dock);
    m_panelsMenu->addAction(dock->toggleViewAction());
    return dock;
}

void MainWindow::createDocks()
{
    m_panelsMenu = new QMenu(this);
    m_partsPanel = new views::PartsPanel(m_project, m_selection, this);
    m_constraintsPanel = new views::ConstraintsPanel(m_project, m_selection, this);
    m_stepsPanel = new views::StepsPanel(m_project, m_selection, this);
    m_diagnosticsPanel = new views::DiagnosticsPanel(m_project, m_selection, this);
    m_statisticsPanel = new views::StatisticsPanel(m_project, this);
    auto* history = new QUndoView(m_project->undoStack(), this);
    history->setObjectName(QStringLiteral("undoHistory"));

    QDockWidget* parts = addPanel(QStringLiteral("partsDock"), m_partsPanel, Qt::LeftDockWidgetArea);
    QDockWidget* constraints = addPanel(QStringLiteral("constraintsDock"), m_constraintsPanel, Qt::LeftDockWidgetArea);
    QDockWidget* steps = addPanel(QStringLiteral("stepsDock"), m_stepsPanel, Qt::RightDockWidgetArea);
    QDockWidget* diagnostics = addPanel(QStringLiteral("diagnosticsDock"), m_diagnosticsPanel, Qt::RightDockWidgetArea);
    QDockWidget* statistics = addPanel(QStringLiteral("statisticsDock"), m_statisticsPanel, Qt::RightDockWidgetArea);
    QDockWidget* undo = addPanel(QStringLiteral("undoHistoryDock"), history, Qt::LeftDockWidgetArea);
    translated([=, this] {
        m_panelsMenu->setTitle(tr("&Panels"));
        history->setEmptyLabel(tr("<original>"));
        parts->setWindowTitle(tr("Parts"));
        constraints->setWindowTitle(tr("Constraints"));
        steps->setWindowTitle(tr("Steps"));
        diagnostics->setWindowTitle(tr("Diagnostics"));
        statistics->setWindowTitle(tr("Statistics"));
        undo->setWindowTitle(tr("Undo History"));
    });
    // The default layout: the tree and its constraints on the left, the sequence on the right
    // with its diagnostics and figures as tabs beneath, the history tabbed with constraints.
    splitDockWidget(parts, constraints, Qt::Vertical);
    tabifyDockWidget(constraints, undo);
    constraints->raise();
    splitDockWidget(steps, diagnostics, Qt::Vertical);
    tabifyDockWidget(diagnostics, statistics);
    diagnostics->raise();
    resizeDocks({parts, steps}, {300, 560}, Qt::Horizontal);
    resizeDocks({parts, constraints}, {460, 240}, Qt::Vertical);
    resizeDocks({steps, diagnostics}, {460, 280}, Qt::Vertical);
    createSequenceDocks(statistics, diagnostics);
}

void MainWindow::createSequenceDocks(QDockWidget* tabbedWith, QDockWidget* inFront)
{
    m_currentStep = new views::CurrentStep(m_project, this);
    m_stepsPanel->setCurrentStep(m_currentStep);
    auto* exploded = new views::ExplodedViewPanel(m_currentStep, this);
    auto* fastForward = new views::FastForwardPanel(m_currentStep, this);
    auto* diagram = new views::ActionDiagramPanel(m_currentStep, this);
    auto* progressive = new views::ProgressiveAnimationPanel(m_currentStep, this);
    auto* timeline = new views::TimelinePanel(m_currentStep, this);
    exploded->setObjectName(QStringLiteral("explodedView"));
    fastForward->setObjectName(QStringLiteral("fastForward"));
    diagram->setObjectName(QStringLiteral("actionDiagram"));
    progressive->setObjectName(QStringLiteral("progressiveAnimation"));
    timeline->setObjectName(QStringLiteral("timeline"));
    QDockWidget* explodedDock = addPanel(QStringLiteral("explodedViewDock"), exploded, Qt::RightDockWidgetArea);
    QDockWidget* fastForwardDock = addPanel(QStringLiteral("fastForwardDock"), fastForward, Qt::RightDockWidgetArea);
    QDockWidget* diagramDock = addPanel(QStringLiteral("actionDiagramDock"), diagram, Qt::RightDockWidgetArea);
    QDockWidget* progressiveDock =
        addPanel(QStringLiteral("progressiveAnimationDock"), progressive, Qt::RightDockWidgetArea);
    QDockWidget* timelineDock = addPanel(QStringLiteral("timelineDock"), timeline, Qt::BottomDockWidgetArea);
    translated([=] {
        explodedDock->setWindowTitle(tr("Exploded View"));
        fastForwardDock->setWindowTitle(tr("Fast-Forward"));
        diagramDock->setWindowTitle(tr("Action Diagram"));
        progressiveDock->setWindowTitle(tr("Step Animation"));
        timelineDock->setWindowTitle(tr("Timeline"));
    });
    // The views tabbed beneath the steps, the diagnostics still in front; the timeline along
    // the bottom. A view asked for by another comes to the front.
    for (QDockWidget* dock : {explodedDock, fastForwardDock, diagramDock, progressiveDock})
        tabifyDockWidget(tabbedWith, dock);
    inFront->raise();
    const auto bringUp = [](QDockWidget* dock) {
        dock->show();
        dock->raise();
    };
    connect(exploded, &views::ExplodedViewPanel::fastForwardRequested, this, [=] { bringUp(fastForwardDock); });
    connect(exploded, &views::ExplodedViewPanel::actionDiagramRequested, this, [=] { bringUp(diagramDock); });
    connect(fastForward, &views::FastForwardPanel::actionDiagramRequested, this, [=] { bringUp(diagramDock); });
    connect(diagram, &views::ActionDiagramPanel::progressiveAnimationRequested, this,
            [=] { bringUp(progressiveDock); });
}

}  // namespace unbolt::app
