// The main window's constraint tools (see main_window.h): targets and the base part, fuse and
// collapse, the Removal and Path panels with their arrows in the viewport, recurrences of the
// selection and propagating the last constraint to them, Split Stack. They sit in a
// Constraints menu and toolbar and in the context menus of the viewport and the parts tree.
// Every edit is an undo command; the AutoPlanner re-plans after each.
#include "main_window.h"

#include "split_stack_dialog.h"
#include "unbolt/model/constraint_commands.h"
#include "unbolt/model/constraint_propagation.h"
#include "unbolt/model/document_commands.h"
#include "unbolt/model/motion_inspection.h"
#include "unbolt/views/part_selection.h"
#include "unbolt/views/parts_panel.h"
#include "unbolt/views/path_panel.h"
#include "unbolt/views/removal_panel.h"
#include "unbolt/views/viewport_widget.h"

#include <QAction>
#include <QApplication>
#include <QDockWidget>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>
#include <QToolBar>

#include <algorithm>

namespace unbolt::app {
namespace {

constexpr int kMessageMilliseconds = 8000;

// The unit's partition: the one whose parts are `parts`, or the innermost holding one part.
std::optional<std::size_t> partitionToCollapse(const model::ProjectData& projectData,
                                               const std::vector<std::uint32_t>& parts)
{
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < projectData.partitions.size(); ++i) {
        const std::vector<std::uint32_t>& members = projectData.partitions[i].parts;
        if (members == parts)
            return i;
        if (parts.size() == 1 && std::binary_search(members.begin(), members.end(), parts.front()) &&
            (!best || members.size() < projectData.partitions[*best].parts.size()))
            best = i;
    }
    return best;
}

}  // namespace

const model::MotionInspector* MainWindow::motionInspector()
{
    const model::ProjectData& projectData = m_project->data();
    if (!projectData.blocking) {
        m_inspector.reset();
        return nullptr;
    }
    if (!m_inspector || m_inspector->blockingRevision() != projectData.blockingRevision) {
        QApplication::setOverrideCursor(Qt::WaitCursor);
        m_inspector = std::make_unique<model::MotionInspector>(projectData);
        QApplication::restoreOverrideCursor();
    }
    return m_inspector.get();
}

void MainWindow::createConstraintTools()
{
    const views::InspectorSource inspector = [this] { return motionInspector(); };
    m_removalPanel = new views::RemovalPanel(m_project, m_selection, &m_viewport->view(), inspector, this);
    m_pathPanel = new views::PathPanel(m_project, m_selection, &m_viewport->view(), inspector, this);
    QDockWidget* removal = addPanel(QStringLiteral("removalDock"), m_removalPanel, Qt::RightDockWidgetArea);
    QDockWidget* path = addPanel(QStringLiteral("pathDock"), m_pathPanel, Qt::RightDockWidgetArea);
    // Tabs beside the diagnostics, hidden until a tool asks for them: the default layout stays.
    if (auto* diagnostics = findChild<QDockWidget*>(QStringLiteral("diagnosticsDock"))) {
        tabifyDockWidget(diagnostics, removal);
        tabifyDockWidget(diagnostics, path);
        diagnostics->raise();
    }
    removal->hide();
    path->hide();
    // A tool works while its dock is seen (shown, and the current tab where tabbed).
    connect(removal, &QDockWidget::visibilityChanged, m_removalPanel, &views::RemovalPanel::setActive);
    connect(path, &QDockWidget::visibilityChanged, m_pathPanel, &views::PathPanel::setActive);
    auto showDock = [](QDockWidget* dock) {
        dock->show();
        dock->raise();
    };

    auto* menu = new QMenu(this);
    auto add = [&](const char* objectName, auto slot) {
        QAction* action = menu->addAction(QString(), this, slot);
        action->setObjectName(QLatin1String(objectName));
        m_constraintActions.push_back(action);
        return action;
    };
    QAction* setTargets = add("setTargetsAction", [this] { editTargets(m_selection->selected()); });
    QAction* addTargets = add("addTargetsAction", [this] {
        std::vector<std::uint32_t> targets = m_project->data().constraints.targets;
        targets.insert(targets.end(), m_selection->selected().begin(), m_selection->selected().end());
        editTargets(std::move(targets));
    });
    QAction* clearTargets = add("clearTargetsAction", [this] { editTargets({}); });
    menu->addSeparator();
    QAction* setBase = add("setBaseAction", [this] {
        if (m_selection->selected().size() == 1)
            editBasePart(m_selection->selected().front());
    });
    QAction* clearBase = add("clearBaseAction", [this] { editBasePart(std::nullopt); });
    menu->addSeparator();
    QAction* fuse = add("fuseAction", [this] { m_partsPanel->fuse(m_selection->selected()); });
    fuse->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_G));
    QAction* collapse = add("collapseAction", [this] {
        if (const std::optional<std::size_t> partition =
                partitionToCollapse(m_project->data(), m_selection->selected()))
            m_project->undoStack()->push(new model::CollapsePartitionCommand(m_project, *partition));
    });
    collapse->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_G));
    menu->addSeparator();
    QAction* why = add("removalToolAction", [=] { showDock(removal); });
    why->setShortcut(QKeySequence(Qt::Key_R));
    QAction* drawPath = add("pathToolAction", [=] { showDock(path); });
    drawPath->setShortcut(QKeySequence(Qt::Key_P));
    menu->addSeparator();
    QAction* recurrences = add("findRecurrencesAction", [this] { findRecurrences(); });
    recurrences->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));
    QAction* propagate = add("propagateAction", [this] { propagateLastConstraint(); });
    propagate->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_P));
    QAction* split = add("splitStackAction", [this] {
        auto* dialog = new SplitStackDialog(m_project, m_selection, this);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        dialog->show();  // beside the view, so separators can be picked while it is open
    });
    // Before Help, the last menu.
    const QList<QAction*> menus = menuBar()->actions();
    menuBar()->insertMenu(menus.isEmpty() ? nullptr : menus.back(), menu);

    QToolBar* toolbar = addToolBar(QString());
    toolbar->setObjectName(QStringLiteral("constraintsToolBar"));
    for (QAction* action : {setTargets, setBase, fuse, why, drawPath, recurrences, propagate})
        toolbar->addAction(action);
    m_panelsMenu->addAction(toolbar->toggleViewAction());
    m_partsPanel->addContextActions({setTargets, addTargets, setBase, why, drawPath, recurrences});

    connect(m_viewport, &views::ViewportWidget::contextMenuRequested, this, [this](QPoint pixel, int part) {
        // A right click on an unselected part selects it, as in the parts tree.
        if (part >= 0 && !m_selection->isSelected(std::uint32_t(part)))
            m_selection->select({std::uint32_t(part)});
        QMenu context(this);
        for (QAction* action : m_constraintActions) {
            context.addAction(action);
            if (action->objectName() == QLatin1String("clearTargetsAction") ||
                action->objectName() == QLatin1String("clearBaseAction") ||
                action->objectName() == QLatin1String("collapseAction") ||
                action->objectName() == QLatin1String("pathToolAction"))
                context.addSeparator();
        }
        context.addSeparator();
        context.addAction(m_addCalloutAction);
        context.exec(m_viewport->mapToGlobal(pixel));
    });
    connect(m_selection, &views::PartSelection::selectionChanged, this, &MainWindow::updateConstraintActions);
    connect(m_project, &model::Project::changed, this, &MainWindow::updateConstraintActions);
    translated([=, this] {
        menu->setTitle(tr("&Constraints"));
        toolbar->setWindowTitle(tr("Constraints"));
        removal->setWindowTitle(tr("Removal"));
        path->setWindowTitle(tr("Path"));
        setTargets->setText(tr("Set as &Targets"));
        setTargets->setStatusTip(tr("Plan only what it takes to remove the selected parts"));
        addTargets->setText(tr("&Add to Targets"));
        clearTargets->setText(tr("C&lear Targets"));
        clearTargets->setStatusTip(tr("Plan a full disassembly"));
        setBase->setText(tr("Set as &Base Part"));
        setBase->setStatusTip(tr("The selected part never moves"));
        clearBase->setText(tr("Clear Base Part"));
        fuse->setText(tr("&Fuse Selected"));
        collapse->setText(tr("&Collapse Partition"));
        why->setText(tr("&Why Can't It Come Out?"));
        why->setStatusTip(tr("The selected part's removal motions with their blockers; designate or exclude one"));
        drawPath->setText(tr("Draw &Path…"));
        drawPath->setStatusTip(tr("Draw a cascaded removal path for the selected part"));
        recurrences->setText(tr("Find &Recurrences"));
        recurrences->setStatusTip(tr("Highlight every other group of parts that repeats the selection"));
        propagate->setText(tr("Pro&pagate Last Constraint"));
        propagate->setStatusTip(tr("Set the last fuse or removal action on every recurrence of the selection"));
        split->setText(tr("&Split Stack…"));
    });
    updateConstraintActions();
}

void MainWindow::updateConstraintActions()
{
    const std::vector<std::uint32_t>& selected = m_selection->selected();
    const model::ProjectData& projectData = m_project->data();
    const bool blocking = projectData.blocking.has_value();
    for (QAction* action : m_constraintActions) {
        const QString name = action->objectName();
        bool enabled = !projectData.assembly.parts.empty();
        if (name == QLatin1String("setTargetsAction") || name == QLatin1String("addTargetsAction"))
            enabled = !selected.empty();
        else if (name == QLatin1String("clearTargetsAction"))
            enabled = !projectData.constraints.targets.empty();
        else if (name == QLatin1String("setBaseAction"))
            enabled = selected.size() == 1;
        else if (name == QLatin1String("clearBaseAction"))
            enabled = projectData.planning.base.has_value();
        else if (name == QLatin1String("fuseAction"))
            enabled = m_project->partitionProblem(selected).isEmpty();
        else if (name == QLatin1String("collapseAction"))
            enabled = partitionToCollapse(projectData, selected).has_value();
        else if (name == QLatin1String("findRecurrencesAction") || name == QLatin1String("propagateAction"))
            enabled = blocking && !projectData.assembly.parts.empty();
        action->setEnabled(enabled);
    }
}

void MainWindow::editTargets(std::vector<std::uint32_t> targets)
{
    std::sort(targets.begin(), targets.end());
    targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
    if (targets != m_project->data().constraints.targets)
        m_project->undoStack()->push(new model::SetTargetsCommand(m_project, std::move(targets)));
}

void MainWindow::editBasePart(std::optional<std::uint32_t> part)
{
    model::PlanningSettings settings = m_project->data().planning;
    if (settings.base == part)
        return;
    settings.base = part;
    m_project->undoStack()->push(new model::SetPlanningSettingsCommand(m_project, settings));
}

void MainWindow::findRecurrences()
{
    const model::ProjectData& projectData = m_project->data();
    if (!projectData.blocking || m_selection->selected().empty()) {
        statusBar()->showMessage(tr("Select the parts of a constellation first."), kMessageMilliseconds);
        return;
    }
    try {
        const model::Recurrences found =
            model::findRecurrences(projectData.assembly, projectData.blocking->contacts, m_selection->selected());
        std::vector<std::uint32_t> all;
        for (const model::Recurrence& instance : found.instances)
            all.insert(all.end(), instance.parts.begin(), instance.parts.end());
        std::sort(all.begin(), all.end());
        m_selection->highlight(all);
        m_lastRecurrenceCount = int(found.instances.size());
        statusBar()->showMessage(
            tr("%n instance(s) of the selection's constellation, highlighted.", nullptr, m_lastRecurrenceCount),
            kMessageMilliseconds);
    } catch (const model::RecurrenceError& error) {
        m_lastRecurrenceCount = 0;
        statusBar()->showMessage(tr("No recurrences: %1").arg(QString::fromUtf8(error.what())), kMessageMilliseconds);
    }
}

bool MainWindow::propagateLastConstraint()
{
    // The most recent fuse or removal action on the undo stack (what undo would take back).
    std::optional<model::Partition> fuse;
    std::optional<model::DesignatedMotion> designated;
    const QUndoStack* stack = m_project->undoStack();
    for (int i = stack->index() - 1; i >= 0 && !fuse && !designated; --i) {
        const QUndoCommand* command = stack->command(i);
        if (const auto* f = dynamic_cast<const model::FusePartsCommand*>(command))
            fuse = f->partition();
        else if (const auto* d = dynamic_cast<const model::DesignateMotionCommand*>(command))
            designated = d->designated();
    }
    const model::ProjectData& projectData = m_project->data();
    if ((!fuse && !designated) || !projectData.blocking) {
        statusBar()->showMessage(tr("Fuse parts or designate a removal action first, then propagate it."),
                                 kMessageMilliseconds);
        return false;
    }
    const std::vector<std::uint32_t>& unit = fuse ? fuse->parts : designated->parts;
    // The constellation: the selection when it holds the constraint's unit, else the unit.
    std::vector<std::uint32_t> constellation = m_selection->selected();
    if (!std::includes(constellation.begin(), constellation.end(), unit.begin(), unit.end()))
        constellation = unit;
    QUndoCommand* command = nullptr;
    int count = 0;
    try {
        const model::Recurrences found =
            model::findRecurrences(projectData.assembly, projectData.blocking->contacts, constellation);
        if (fuse) {
            const std::vector<model::Partition> list = model::propagatedFuse(*m_project, found, *fuse);
            count = int(list.size());
            if (count > 0)
                command = new model::PropagateConstraintCommand(m_project, list);
        } else {
            std::vector<model::DesignatedMotion> list = model::propagatedMotion(*m_project, found, *designated);
            std::erase_if(list, [&](const model::DesignatedMotion& m) { return m.parts == designated->parts; });
            count = int(list.size());
            if (count > 0)
                command = new model::PropagateConstraintCommand(m_project, list);
        }
    } catch (const model::RecurrenceError& error) {
        statusBar()->showMessage(tr("Cannot propagate: %1").arg(QString::fromUtf8(error.what())), kMessageMilliseconds);
        return false;
    }
    if (!command) {
        statusBar()->showMessage(tr("No other recurrence to propagate to."), kMessageMilliseconds);
        return false;
    }
    m_project->undoStack()->push(command);
    statusBar()->showMessage(tr("Propagated to %n recurrence(s).", nullptr, count), kMessageMilliseconds);
    return true;
}

}  // namespace unbolt::app
