// Edits of the steps' pictures (issue 15): a step's saved camera, callouts and display, and
// the display of the steps that set none. One command swaps a step's whole StepView, so that
// undo gives back exactly what was, whichever of its fields the edit touched.
#pragma once

#include "unbolt/model/project_command.h"

namespace unbolt::model {

// The step's view, or an empty one.
StepView stepViewOf(const ProjectData& data, const StepKey& step);
// How the step is displayed: its own setting, else the project's.
StepDisplay stepDisplayOf(const ProjectData& data, const StepKey& step);

// Replaces the view of one step; an empty view removes the entry. `text`: the undo text.
class SetStepViewCommand : public ChangeValueCommand<StepView> {
public:
    SetStepViewCommand(Project* project, StepKey step, StepView view, const QString& text,
                       QUndoCommand* parent = nullptr);

protected:
    StepView get(const ProjectData& data) const override { return stepViewOf(data, m_step); }
    void set(ProjectData& data, StepView value) const override;
    ProjectChange change() const override { return {StepViewsChanged, {}, m_step}; }
    bool sameTarget(const ChangeValueCommand& other) const override;

private:
    StepKey m_step;
};

// The pushes of the editor's step actions, each one undo step.
void saveStepCamera(Project* project, const StepKey& step, const StepCamera& camera);
void resetStepCamera(Project* project, const StepKey& step);
void addCallout(Project* project, const StepKey& step, const Callout& callout);
void editCallout(Project* project, const StepKey& step, std::size_t index, const QString& text);
void removeCallout(Project* project, const StepKey& step, std::size_t index);
// Sets (or with none, clears) the step's own display.
void setStepDisplay(Project* project, const StepKey& step, const std::optional<StepDisplay>& display);

// The display of every step that sets none of its own.
class SetDefaultStepDisplayCommand : public ChangeValueCommand<StepDisplay> {
public:
    SetDefaultStepDisplayCommand(Project* project, const StepDisplay& display, QUndoCommand* parent = nullptr);

protected:
    StepDisplay get(const ProjectData& data) const override { return data.stepDisplay; }
    void set(ProjectData& data, StepDisplay value) const override { data.stepDisplay = value; }
    ProjectChange change() const override { return {StepViewsChanged, {}, {}}; }
    bool sameTarget(const ChangeValueCommand&) const override { return true; }
};

}  // namespace unbolt::model
