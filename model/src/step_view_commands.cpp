// Edits of the steps' pictures (see step_view_commands.h).
#include "unbolt/model/step_view_commands.h"

#include <algorithm>

namespace unbolt::model {
namespace {

StepDisplay clamped(StepDisplay display)
{
    display.fadedOpacity = std::clamp(display.fadedOpacity, kMinFadedOpacity, kMaxFadedOpacity);
    return display;
}

void pushView(Project* project, const StepKey& step, StepView view, const QString& text)
{
    if (view == stepViewOf(project->data(), step))
        return;  // no undo step that changes nothing
    project->undoStack()->push(new SetStepViewCommand(project, step, std::move(view), text));
}

}  // namespace

StepView stepViewOf(const ProjectData& data, const StepKey& step)
{
    const auto it = data.stepViews.find(step);
    return it == data.stepViews.end() ? StepView() : it->second;
}

StepDisplay stepDisplayOf(const ProjectData& data, const StepKey& step)
{
    const auto it = data.stepViews.find(step);
    return it != data.stepViews.end() && it->second.display ? *it->second.display : data.stepDisplay;
}

SetStepViewCommand::SetStepViewCommand(Project* project, StepKey step, StepView view, const QString& text,
                                       QUndoCommand* parent)
    : ChangeValueCommand(project, text, std::move(view), CommandId::NoMerge, parent), m_step(std::move(step))
{
}

void SetStepViewCommand::set(ProjectData& data, StepView value) const
{
    if (value.empty())
        data.stepViews.erase(m_step);  // no empty entries: undo gives back exactly what was
    else
        data.stepViews[m_step] = std::move(value);
}

bool SetStepViewCommand::sameTarget(const ChangeValueCommand& other) const
{
    return static_cast<const SetStepViewCommand&>(other).m_step == m_step;
}

void saveStepCamera(Project* project, const StepKey& step, const StepCamera& camera)
{
    StepView view = stepViewOf(project->data(), step);
    view.camera = camera;
    pushView(project, step, std::move(view), undoText("Save View for Step"));
}

void resetStepCamera(Project* project, const StepKey& step)
{
    StepView view = stepViewOf(project->data(), step);
    view.camera.reset();
    pushView(project, step, std::move(view), undoText("Reset Step View"));
}

void addCallout(Project* project, const StepKey& step, const Callout& callout)
{
    StepView view = stepViewOf(project->data(), step);
    view.callouts.push_back(callout);
    pushView(project, step, std::move(view), undoText("Add Callout"));
}

void editCallout(Project* project, const StepKey& step, std::size_t index, const QString& text)
{
    StepView view = stepViewOf(project->data(), step);
    if (index >= view.callouts.size())
        return;
    view.callouts[index].text = text;
    pushView(project, step, std::move(view), undoText("Edit Callout"));
}

void removeCallout(Project* project, const StepKey& step, std::size_t index)
{
    StepView view = stepViewOf(project->data(), step);
    if (index >= view.callouts.size())
        return;
    view.callouts.erase(view.callouts.begin() + std::ptrdiff_t(index));
    pushView(project, step, std::move(view), undoText("Delete Callout"));
}

void setStepDisplay(Project* project, const StepKey& step, const std::optional<StepDisplay>& display)
{
    StepView view = stepViewOf(project->data(), step);
    view.display = display ? std::optional<StepDisplay>(clamped(*display)) : std::nullopt;
    pushView(project, step, std::move(view), undoText("Change Step Display"));
}

SetDefaultStepDisplayCommand::SetDefaultStepDisplayCommand(Project* project, const StepDisplay& display,
                                                           QUndoCommand* parent)
    : ChangeValueCommand(project, undoText("Change Default Step Display"), clamped(display), CommandId::NoMerge, parent)
{
}

}  // namespace unbolt::model
