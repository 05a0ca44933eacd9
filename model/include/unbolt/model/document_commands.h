// Edits of the document as a whole: import or replace the model, install preprocessing and
// planning results, the author's step titles and notes, and the settings.
#pragma once

#include "unbolt/model/project_command.h"

namespace unbolt::model {

// Imports a model into the project, replacing the one it had; partitions, constraints, the
// blocking data, the sequence and the notes belong to the old model and go with it (undo
// brings them back).
class ReplaceModelCommand : public ProjectCommand {
public:
    ReplaceModelCommand(Project* project, Assembly assembly, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    void swap();
    ProjectData m_other;  // the model-dependent part of the other state
};

// Re-imports a revised model: the document becomes what reimported() (reimport.h) made of it,
// undo brings back the old one exactly.
class ReimportModelCommand : public ProjectCommand {
public:
    ReimportModelCommand(Project* project, ProjectData revised, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    ProjectData m_other;
};

// Installs what preprocessing computed (or removes it, with nullopt).
class SetBlockingDataCommand : public ProjectCommand {
public:
    SetBlockingDataCommand(Project* project, std::optional<BlockingData> blocking, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    void swap();
    std::optional<BlockingData> m_blocking;
    QString m_revision;
};

// Installs a computed sequence; the step notes stay with the steps that keep their parts.
class SetSequenceCommand : public ProjectCommand {
public:
    SetSequenceCommand(Project* project, std::optional<PlanResult> sequence, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    std::optional<PlanResult> m_sequence;
};

// The title or the notes of one step; typing merges into one step per field and step.
class EditStepAnnotationCommand : public ChangeValueCommand<QString> {
public:
    enum class Field { Title, Notes };
    EditStepAnnotationCommand(Project* project, StepKey step, Field field, const QString& text,
                              QUndoCommand* parent = nullptr);

protected:
    QString get(const ProjectData& data) const override;
    void set(ProjectData& data, QString value) const override;
    ProjectChange change() const override;
    bool sameTarget(const ChangeValueCommand& other) const override;

private:
    StepKey m_step;
    Field m_field;
};

// The author's grouping and order of the steps, as step_authoring.h's edits return it (they
// refuse what blocking forbids, so only checked edits get here). `text`: the undo text.
class SetStepEditsCommand : public ProjectCommand {
public:
    SetStepEditsCommand(Project* project, StepEdits edits, const QString& text, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    StepEdits m_edits;
};

// The tools and actions of one step (step_tools.h); no uses removes the entry.
class SetStepToolsCommand : public ChangeValueCommand<StepTools> {
public:
    SetStepToolsCommand(Project* project, StepKey step, StepTools tools, QUndoCommand* parent = nullptr);

protected:
    StepTools get(const ProjectData& data) const override;
    void set(ProjectData& data, StepTools value) const override;
    ProjectChange change() const override;
    bool sameTarget(const ChangeValueCommand& other) const override;

private:
    StepKey m_step;
};

// Which hand tools are at hand: the steps that need one that is not plan without its motion.
class SetUnavailableToolsCommand : public ChangeValueCommand<std::vector<StepTool>> {
public:
    SetUnavailableToolsCommand(Project* project, std::vector<StepTool> tools, QUndoCommand* parent = nullptr);

protected:
    std::vector<StepTool> get(const ProjectData& data) const override { return data.unavailableTools; }
    void set(ProjectData& data, std::vector<StepTool> value) const override { data.unavailableTools = value; }
    ProjectChange change() const override { return {StepToolsChanged | ConstraintsChanged, {}, {}}; }
    bool sameTarget(const ChangeValueCommand&) const override { return true; }
};

// Repeated edits (a spin box stepping) merge into one step.
class SetPreprocessingSettingsCommand : public ChangeValueCommand<PreprocessingSettings> {
public:
    SetPreprocessingSettingsCommand(Project* project, const PreprocessingSettings& settings,
                                    QUndoCommand* parent = nullptr);

protected:
    PreprocessingSettings get(const ProjectData& data) const override { return data.preprocessing; }
    void set(ProjectData& data, PreprocessingSettings value) const override { data.preprocessing = value; }
    ProjectChange change() const override { return {PreprocessingSettingsChanged, {}, {}}; }
    bool sameTarget(const ChangeValueCommand&) const override { return true; }
};

class SetPlanningSettingsCommand : public ChangeValueCommand<PlanningSettings> {
public:
    SetPlanningSettingsCommand(Project* project, const PlanningSettings& settings, QUndoCommand* parent = nullptr);

protected:
    PlanningSettings get(const ProjectData& data) const override { return data.planning; }
    void set(ProjectData& data, PlanningSettings value) const override { data.planning = value; }
    ProjectChange change() const override { return {PlanningSettingsChanged, {}, {}}; }
    bool sameTarget(const ChangeValueCommand&) const override { return true; }
};

}  // namespace unbolt::model
