// The project document (DESIGN.md §6): owns the ProjectData, the QUndoStack every edit goes
// through, and the file it was opened from; it is the one place that announces changes, with
// typed change events. "Modified" is the undo stack's clean state and nothing else.
#pragma once

#include "unbolt/model/project_data.h"

#include <QFlags>
#include <QObject>
#include <QUndoStack>

#include <memory>

namespace unbolt::model {

struct AuthoredSequence;

// What a change touched, so that a view refreshes only that.
enum ProjectChangeFlag : unsigned {
    ModelChanged = 1u << 0,  // the assembly was imported or replaced: everything else may differ
    PartNamesChanged = 1u << 1,
    PartColoursChanged = 1u << 2,
    PartVisibilityChanged = 1u << 3,
    PartitionsChanged = 1u << 4,
    ConstraintsChanged = 1u << 5,  // designated motions, excluded directions
    TargetsChanged = 1u << 6,
    PreprocessingSettingsChanged = 1u << 7,
    PlanningSettingsChanged = 1u << 8,
    BlockingChanged = 1u << 9,
    SequenceChanged = 1u << 10,
    AnnotationsChanged = 1u << 11,
    StepEditsChanged = 1u << 12,  // the author's grouping and order of the steps
    StepToolsChanged = 1u << 13,  // the tools of the steps, or which are unavailable
    StepViewsChanged = 1u << 14,  // the steps' cameras, callouts or display, or the default display
    EverythingChanged = (1u << 15) - 1,
};
Q_DECLARE_FLAGS(ProjectChanges, ProjectChangeFlag)

struct ProjectChange {
    ProjectChanges what;
    std::vector<std::uint32_t> parts;  // the parts whose names, colours or visibility changed
    StepKey step;                      // the step whose annotation changed
};

class Project : public QObject {
    Q_OBJECT
public:
    explicit Project(QObject* parent = nullptr);
    ~Project() override;

    const ProjectData& data() const { return m_data; }
    const Assembly& assembly() const { return m_data.assembly; }
    QUndoStack* undoStack() { return &m_undoStack; }
    bool isModified() const { return !m_undoStack.isClean(); }
    QString filePath() const { return m_filePath; }

    // Replaces the whole document (a new project, or what a file held); the undo stack starts
    // empty and clean.
    void reset(ProjectData data, const QString& filePath = {});

    // File operations throw ProjectFileError with one sentence for the user; on failure the
    // document and the file on disk stay as they were.
    void open(const QString& path);
    void save();  // to filePath(), which must be set
    void saveAs(const QString& path);
    // The recovery database of this project ("<dir>/.<name>.recovery"; for a project never
    // saved, one in the given folder). Written by autosave() when there are unsaved edits,
    // removed when the project is saved or closed cleanly.
    QString recoveryPath() const;
    void setUnsavedRecoveryFolder(const QString& folder) { m_unsavedRecoveryFolder = folder; }
    void autosave();
    void discardRecovery();
    // A recovery file left by a crash for `projectPath`, or empty.
    static QString pendingRecovery(const QString& projectPath);
    // Opens what the recovery file holds; the result is modified (not yet saved).
    void recover(const QString& recoveryPath);

    // The sequence is derived data: the editor plans again after every edit, undo and redo
    // and installs the result here, outside the undo stack. So an automatic plan is no undo
    // step of its own, and undo returns exactly the earlier document (whose sequence the
    // deterministic planner computes again). Announces SequenceChanged; "modified" stays as
    // it was. SetSequenceCommand remains for an install the user wants to undo.
    void installComputedSequence(std::optional<PlanResult> sequence);

    // The computed sequence with the author's step edits applied (step_authoring.h): what the
    // Steps panel and the sequence views show. Computed when first asked after a change.
    const AuthoredSequence& authoredSequence() const;

    // Why `parts` cannot become a partition (out of range, fewer than two, crossing an
    // existing partition, already one), or empty when they can.
    QString partitionProblem(const std::vector<std::uint32_t>& parts) const;

signals:
    void changed(const unbolt::model::ProjectChange& change);
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& path);

private:
    friend class ProjectCommand;
    void announce(const ProjectChange& change);
    void setFilePath(const QString& path);

    ProjectData m_data;
    QUndoStack m_undoStack;
    QString m_filePath;
    QString m_unsavedRecoveryFolder;
    mutable std::shared_ptr<const AuthoredSequence> m_authored;
};

}  // namespace unbolt::model

Q_DECLARE_OPERATORS_FOR_FLAGS(unbolt::model::ProjectChanges)
