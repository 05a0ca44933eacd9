// The step views of the editor (issue 15): the viewport shows the current step as its page
// will, "Save View for Step" keeps the viewport's camera for it and "Reset Step View" goes back
// to framing its moving parts (View menu and the Steps panel's context menu); "Add Callout…"
// labels the selected part in the current step (the viewport's and the parts tree's context
// menus).
#include "main_window.h"
#include "unbolt/model/step_view_commands.h"
#include "unbolt/views/current_step.h"
#include "unbolt/views/part_selection.h"
#include "unbolt/views/parts_panel.h"
#include "unbolt/views/step_camera.h"
#include "unbolt/views/steps_panel.h"
#include "unbolt/views/viewport_step_display.h"
#include "unbolt/views/viewport_widget.h"

#include <QAction>
#include <QInputDialog>
#include <QMenu>
#include <QStatusBar>

namespace unbolt::app {

void MainWindow::createStepViewTools()
{
    m_stepDisplay = new views::ViewportStepDisplay(m_currentStep, &m_viewport->view(), m_selection, this);
    auto add = [this](const char* name, auto slot) {
        auto* action = new QAction(this);
        action->setObjectName(QString::fromLatin1(name));
        connect(action, &QAction::triggered, this, slot);
        return action;
    };
    m_saveStepViewAction = add("saveStepViewAction", [this] { saveStepView(); });
    m_resetStepViewAction = add("resetStepViewAction", [this] { resetStepView(); });
    m_addCalloutAction = add("addCalloutAction", [this] { chooseCalloutText(); });
    m_viewMenu->addSeparator();
    m_viewMenu->addActions({m_saveStepViewAction, m_resetStepViewAction, m_addCalloutAction});
    m_stepsPanel->addContextActions({m_saveStepViewAction, m_resetStepViewAction});
    m_partsPanel->addContextActions({m_addCalloutAction});

    auto update = [this] { updateStepViewActions(); };
    connect(m_currentStep, &views::CurrentStep::indexChanged, this, update);
    connect(m_currentStep, &views::CurrentStep::presentationChanged, this, update);
    connect(m_selection, &views::PartSelection::selectionChanged, this, update);
    connect(m_project, &model::Project::changed, this, update);
    translated([this] {
        m_saveStepViewAction->setText(tr("Save &View for Step"));
        m_saveStepViewAction->setStatusTip(tr("The current step's pictures show it as the viewport does now"));
        m_resetStepViewAction->setText(tr("Reset Step Vie&w"));
        m_resetStepViewAction->setStatusTip(tr("The current step's pictures frame its moving parts again"));
        m_addCalloutAction->setText(tr("Add &Callout…"));
        m_addCalloutAction->setStatusTip(tr("Label the selected part in the current step's pictures"));
    });
    updateStepViewActions();
}

void MainWindow::updateStepViewActions()
{
    const std::optional<model::StepKey> key = m_currentStep->authoredKey();
    m_saveStepViewAction->setEnabled(key.has_value());
    m_resetStepViewAction->setEnabled(key && model::stepViewOf(m_project->data(), *key).camera);
    m_addCalloutAction->setEnabled(key && m_selection->selected().size() == 1);
}

bool MainWindow::saveStepView()
{
    const std::optional<model::StepKey> key = m_currentStep->authoredKey();
    if (!key)
        return false;
    model::saveStepCamera(m_project, *key, views::stepCamera(m_viewport->view().camera()));
    statusBar()->showMessage(tr("View saved for the step"), 3000);
    return true;
}

bool MainWindow::resetStepView()
{
    const std::optional<model::StepKey> key = m_currentStep->authoredKey();
    if (!key)
        return false;
    model::resetStepCamera(m_project, *key);
    m_stepDisplay->showStepCamera();  // also when nothing was saved: back to the default framing
    return true;
}

bool MainWindow::addCallout(std::uint32_t part, const QString& text)
{
    const std::optional<model::StepKey> key = m_currentStep->authoredKey();
    if (!key || part >= m_project->assembly().parts.size() || text.trimmed().isEmpty())
        return false;
    model::Callout callout;
    callout.part = part;
    callout.text = text.trimmed();
    model::addCallout(m_project, *key, callout);
    return true;
}

void MainWindow::chooseCalloutText()
{
    const std::vector<std::uint32_t>& selected = m_selection->selected();
    if (selected.size() != 1)
        return;
    const std::uint32_t part = selected.front();
    bool ok = false;
    const QString text = QInputDialog::getText(this, tr("Add Callout"), tr("Label:"), QLineEdit::Normal,
                                               m_project->assembly().parts[part].name, &ok);
    if (ok)
        addCallout(part, text);
}

}  // namespace unbolt::app
