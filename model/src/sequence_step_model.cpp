// The steps of the sequence (see sequence_step_model.h).
#include "unbolt/model/sequence_step_model.h"

#include "unbolt/model/document_commands.h"

#include <cmath>

namespace unbolt::model {

SequenceStepModel::SequenceStepModel(Project* project, QObject* parent)
    : QAbstractTableModel(parent), m_project(project)
{
    connect(project, &Project::changed, this, &SequenceStepModel::projectChanged);
}

void SequenceStepModel::projectChanged(const ProjectChange& change)
{
    if (change.what & (ModelChanged | SequenceChanged)) {
        beginResetModel();
        endResetModel();
        return;
    }
    const int rows = rowCount();
    if (change.what & AnnotationsChanged) {
        for (int r = 0; r < rows; ++r)
            if (step(r).parts == change.step)
                emit dataChanged(index(r, TitleColumn), index(r, NotesColumn));
    }
    if ((change.what & PartNamesChanged) && rows > 0)
        emit dataChanged(index(0, PartsColumn), index(rows - 1, PartsColumn));
}

int SequenceStepModel::rowCount(const QModelIndex& parent) const
{
    const auto& sequence = m_project->data().sequence;
    return parent.isValid() || !sequence ? 0 : int(sequence->steps.size());
}

int SequenceStepModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant SequenceStepModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const PlanStep& s = step(index.row());
    if (role == PartsRole) {
        QVariantList list;
        for (std::uint32_t p : s.parts)
            list.append(p);
        return list;
    }
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};
    const auto& annotations = m_project->data().annotations;
    const auto annotation = annotations.find(s.parts);
    switch (index.column()) {
    case StepColumn:
        return QStringLiteral("%1%2").arg(QString(2 * s.depth, QLatin1Char(' '))).arg(index.row() + 1);
    case PartsColumn: {
        QStringList names;
        for (std::uint32_t p : s.parts)
            names << m_project->assembly().parts[p].name;
        return names.join(QStringLiteral(", "));
    }
    case MotionColumn: {
        QStringList segments;
        for (const gpu::PathSegment& g : s.motion.segments) {
            // Components that round to zero print as 0.000, never as -0.000.
            auto component = [](double v) { return std::abs(v) < 5e-4 ? 0.0 : v; };
            const QString d = QStringLiteral("(%1, %2, %3)")
                                  .arg(component(g.direction.x()), 0, 'f', 3)
                                  .arg(component(g.direction.y()), 0, 'f', 3)
                                  .arg(component(g.direction.z()), 0, 'f', 3);
            segments << (std::isinf(g.length) ? d : tr("%1 × %2").arg(d).arg(g.length, 0, 'g', 4));
        }
        return segments.join(tr(", then "));
    }
    case TitleColumn:
        return annotation == annotations.end() ? QString() : annotation->second.title;
    case NotesColumn:
        return annotation == annotations.end() ? QString() : annotation->second.notes;
    }
    return {};
}

bool SequenceStepModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (!index.isValid() || role != Qt::EditRole || (index.column() != TitleColumn && index.column() != NotesColumn))
        return false;
    const QString text = value.toString();
    if (text == data(index, Qt::EditRole).toString())
        return false;
    const auto field = index.column() == TitleColumn ? EditStepAnnotationCommand::Field::Title
                                                     : EditStepAnnotationCommand::Field::Notes;
    m_project->undoStack()->push(new EditStepAnnotationCommand(m_project, step(index.row()).parts, field, text));
    return true;
}

Qt::ItemFlags SequenceStepModel::flags(const QModelIndex& index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsSelectable | Qt::ItemIsEnabled;
    if (index.column() == TitleColumn || index.column() == NotesColumn)
        f |= Qt::ItemIsEditable;
    return f;
}

QVariant SequenceStepModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case StepColumn:
        return tr("Step");
    case PartsColumn:
        return tr("Parts");
    case MotionColumn:
        return tr("Motion");
    case TitleColumn:
        return tr("Title");
    case NotesColumn:
        return tr("Notes");
    }
    return {};
}

}  // namespace unbolt::model
