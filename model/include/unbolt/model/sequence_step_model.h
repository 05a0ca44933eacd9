// The steps of the sequence as the author arranged them (step_authoring.h) as a table: number
// (indented by sub-assembly depth), the parts moved ("6 × Bolt" for a group), the motion, and
// the tools and actions of the step (ToolsRole gives their ids for the icons), and the
// author's title and notes, which are editable (setData pushes EditStepAnnotationCommand).
// Rows move by drag and drop; moving, merging, splitting and grouping push SetStepEditsCommand
// when the blocking allows it, and announce the reason and the offending parts when not.
#pragma once

#include "unbolt/model/item_roles.h"
#include "unbolt/model/project.h"
#include "unbolt/model/step_authoring.h"

#include <QAbstractTableModel>

namespace unbolt::model {

class SequenceStepModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { StepColumn, PartsColumn, MotionColumn, ToolsColumn, TitleColumn, NotesColumn, ColumnCount };
    explicit SequenceStepModel(Project* project, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    // Drag and drop of whole rows within the table.
    Qt::DropActions supportedDropActions() const override { return Qt::MoveAction; }
    QStringList mimeTypes() const override;
    QMimeData* mimeData(const QModelIndexList& indexes) const override;
    bool canDropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                         const QModelIndex& parent) const override;
    bool dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                      const QModelIndex& parent) override;

    // The edits of step_authoring.h on rows of this table; true when the edit was made.
    bool moveSteps(const std::vector<std::size_t>& rows, std::size_t before);
    bool mergeSteps(const std::vector<std::size_t>& rows);
    bool splitStep(std::size_t row);
    bool groupIdenticalSteps();
    bool resetArrangement();
    // The tools of a step (step_tools.h), and which hand tools the project has.
    std::vector<ToolUse> toolUses(std::size_t row) const;
    void setTool(std::size_t row, StepTool tool, bool on, const QString& size = {});
    void setToolAvailable(StepTool tool, bool available);

    const AuthoredSequence& sequence() const { return m_project->authoredSequence(); }

signals:
    // An edit was refused: why, and the parts to show.
    void editRefused(const QString& reason, const std::vector<std::uint32_t>& parts);

private:
    void projectChanged(const ProjectChange& change);
    bool apply(const StepEditOutcome& outcome, const QString& text);
    const AuthoredStep& step(int row) const { return sequence().steps[std::size_t(row)]; }

    Project* m_project;
};

}  // namespace unbolt::model
