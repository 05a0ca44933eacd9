// The steps of the computed sequence as a table: number (indented by sub-assembly depth), the
// parts moved, the motion, and the author's title and notes, which are editable (setData
// pushes EditStepAnnotationCommand).
#pragma once

#include "unbolt/model/item_roles.h"
#include "unbolt/model/project.h"

#include <QAbstractTableModel>

namespace unbolt::model {

class SequenceStepModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column { StepColumn, PartsColumn, MotionColumn, TitleColumn, NotesColumn, ColumnCount };
    explicit SequenceStepModel(Project* project, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    void projectChanged(const ProjectChange& change);
    const PlanStep& step(int row) const { return m_project->data().sequence->steps[std::size_t(row)]; }

    Project* m_project;
};

}  // namespace unbolt::model
