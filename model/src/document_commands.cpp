// Whole-document edits (see document_commands.h).
#include "unbolt/model/document_commands.h"

#include <algorithm>

namespace unbolt::model {
namespace {

std::vector<StepTool> sortedTools(std::vector<StepTool> tools)
{
    std::sort(tools.begin(), tools.end());
    tools.erase(std::unique(tools.begin(), tools.end()), tools.end());
    return tools;
}

}  // namespace

ReplaceModelCommand::ReplaceModelCommand(Project* project, Assembly assembly, QUndoCommand* parent)
    : ProjectCommand(project, project->assembly().parts.empty() ? undoText("Import Model") : undoText("Replace Model"),
                     parent)
{
    m_other.assembly = std::move(assembly);
    m_other.modelRevision = newRevision();
}

void ReplaceModelCommand::swap()
{
    ProjectData& current = data();
    std::swap(current.assembly, m_other.assembly);
    std::swap(current.modelRevision, m_other.modelRevision);
    std::swap(current.partitions, m_other.partitions);
    std::swap(current.constraints, m_other.constraints);
    std::swap(current.planning, m_other.planning);
    std::swap(current.blocking, m_other.blocking);
    std::swap(current.blockingRevision, m_other.blockingRevision);
    std::swap(current.sequence, m_other.sequence);
    std::swap(current.annotations, m_other.annotations);
    std::swap(current.stepEdits, m_other.stepEdits);
    std::swap(current.stepTools, m_other.stepTools);
    std::swap(current.stepViews, m_other.stepViews);
    announce({EverythingChanged, {}, {}});
}

void ReplaceModelCommand::redo()
{
    swap();
}

void ReplaceModelCommand::undo()
{
    swap();
}

ReimportModelCommand::ReimportModelCommand(Project* project, ProjectData revised, QUndoCommand* parent)
    : ProjectCommand(project, undoText("Re-import Model"), parent), m_other(std::move(revised))
{
}

void ReimportModelCommand::redo()
{
    std::swap(data(), m_other);
    announce({EverythingChanged, {}, {}});
}

void ReimportModelCommand::undo()
{
    redo();
}

SetBlockingDataCommand::SetBlockingDataCommand(Project* project, std::optional<BlockingData> blocking,
                                               QUndoCommand* parent)
    : ProjectCommand(project, blocking ? undoText("Preprocess") : undoText("Discard Blocking Data"), parent),
      m_blocking(std::move(blocking)), m_revision(m_blocking ? newRevision() : QString())
{
}

void SetBlockingDataCommand::swap()
{
    std::swap(data().blocking, m_blocking);
    std::swap(data().blockingRevision, m_revision);
    announce({BlockingChanged, {}, {}});
}

void SetBlockingDataCommand::redo()
{
    swap();
}

void SetBlockingDataCommand::undo()
{
    swap();
}

SetSequenceCommand::SetSequenceCommand(Project* project, std::optional<PlanResult> sequence, QUndoCommand* parent)
    : ProjectCommand(project, undoText("Plan Sequence"), parent), m_sequence(std::move(sequence))
{
}

void SetSequenceCommand::redo()
{
    std::swap(data().sequence, m_sequence);
    announce({SequenceChanged, {}, {}});
}

void SetSequenceCommand::undo()
{
    redo();
}

EditStepAnnotationCommand::EditStepAnnotationCommand(Project* project, StepKey step, Field field, const QString& text,
                                                     QUndoCommand* parent)
    : ChangeValueCommand(project, field == Field::Title ? undoText("Edit Step Title") : undoText("Edit Step Notes"),
                         text, field == Field::Title ? CommandId::StepTitle : CommandId::StepNotes, parent),
      m_step(std::move(step)), m_field(field)
{
}

QString EditStepAnnotationCommand::get(const ProjectData& data) const
{
    const auto it = data.annotations.find(m_step);
    if (it == data.annotations.end())
        return {};
    return m_field == Field::Title ? it->second.title : it->second.notes;
}

void EditStepAnnotationCommand::set(ProjectData& data, QString value) const
{
    StepAnnotation& a = data.annotations[m_step];
    (m_field == Field::Title ? a.title : a.notes) = std::move(value);
    if (a.empty())
        data.annotations.erase(m_step);  // no empty entries: undo gives back exactly what was
}

ProjectChange EditStepAnnotationCommand::change() const
{
    return {AnnotationsChanged, {}, m_step};
}

bool EditStepAnnotationCommand::sameTarget(const ChangeValueCommand& other) const
{
    return static_cast<const EditStepAnnotationCommand&>(other).m_step == m_step;
}

SetStepEditsCommand::SetStepEditsCommand(Project* project, StepEdits edits, const QString& text, QUndoCommand* parent)
    : ProjectCommand(project, text, parent), m_edits(std::move(edits))
{
}

void SetStepEditsCommand::redo()
{
    std::swap(data().stepEdits, m_edits);
    announce({StepEditsChanged, {}, {}});
}

void SetStepEditsCommand::undo()
{
    redo();
}

SetStepToolsCommand::SetStepToolsCommand(Project* project, StepKey step, StepTools tools, QUndoCommand* parent)
    : ChangeValueCommand(project, undoText("Set Step Tools"), std::move(tools), CommandId::NoMerge, parent),
      m_step(std::move(step))
{
}

StepTools SetStepToolsCommand::get(const ProjectData& data) const
{
    const auto it = data.stepTools.find(m_step);
    return it == data.stepTools.end() ? StepTools() : it->second;
}

void SetStepToolsCommand::set(ProjectData& data, StepTools value) const
{
    if (value.uses.empty())
        data.stepTools.erase(m_step);  // no empty entries: undo gives back exactly what was
    else
        data.stepTools[m_step] = std::move(value);
}

ProjectChange SetStepToolsCommand::change() const
{
    // The planner hears of it only when a tool is unavailable: then the exclusions may change.
    const ProjectChanges what =
        data().unavailableTools.empty() ? ProjectChanges(StepToolsChanged) : (StepToolsChanged | ConstraintsChanged);
    return {what, {}, m_step};
}

bool SetStepToolsCommand::sameTarget(const ChangeValueCommand& other) const
{
    return static_cast<const SetStepToolsCommand&>(other).m_step == m_step;
}

SetUnavailableToolsCommand::SetUnavailableToolsCommand(Project* project, std::vector<StepTool> tools,
                                                       QUndoCommand* parent)
    : ChangeValueCommand(project, undoText("Change Available Tools"), sortedTools(std::move(tools)), CommandId::NoMerge,
                         parent)
{
}

SetPreprocessingSettingsCommand::SetPreprocessingSettingsCommand(Project* project,
                                                                 const PreprocessingSettings& settings,
                                                                 QUndoCommand* parent)
    : ChangeValueCommand(project, undoText("Change Preprocessing Settings"), settings, CommandId::PreprocessingSettings,
                         parent)
{
}

SetPlanningSettingsCommand::SetPlanningSettingsCommand(Project* project, const PlanningSettings& settings,
                                                       QUndoCommand* parent)
    : ChangeValueCommand(project, undoText("Change Planning Settings"), settings, CommandId::PlanningSettings, parent)
{
}

}  // namespace unbolt::model
