// The steps of the sequence (see sequence_step_model.h).
#include "unbolt/model/sequence_step_model.h"

#include "unbolt/model/document_commands.h"
#include "unbolt/model/step_tools.h"

#include <QDataStream>
#include <QIODevice>
#include <QMimeData>

#include <algorithm>
#include <cmath>

namespace unbolt::model {

SequenceStepModel::SequenceStepModel(Project* project, QObject* parent)
    : QAbstractTableModel(parent), m_project(project)
{
    connect(project, &Project::changed, this, &SequenceStepModel::projectChanged);
}

namespace {

const QString kStepRowsMime = QStringLiteral("application/x-unbolt-step-rows");

}  // namespace

void SequenceStepModel::projectChanged(const ProjectChange& change)
{
    if (change.what & (ModelChanged | SequenceChanged | StepEditsChanged | BlockingChanged)) {
        beginResetModel();
        endResetModel();
        return;
    }
    const int rows = rowCount();
    if (change.what & AnnotationsChanged) {
        for (int r = 0; r < rows; ++r)
            if (step(r).key == change.step)
                emit dataChanged(index(r, TitleColumn), index(r, NotesColumn));
    }
    if ((change.what & StepToolsChanged) && rows > 0)
        emit dataChanged(index(0, ToolsColumn), index(rows - 1, ToolsColumn));
    if ((change.what & PartNamesChanged) && rows > 0)
        emit dataChanged(index(0, PartsColumn), index(rows - 1, PartsColumn));
}

int SequenceStepModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : int(sequence().steps.size());
}

int SequenceStepModel::columnCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant SequenceStepModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= rowCount())
        return {};
    const AuthoredStep& authored = step(index.row());
    const PlanStep& s = sequence().plan.steps[authored.presented];
    if (role == PartsRole) {
        QVariantList list;
        for (std::uint32_t p : authored.key)
            list.append(p);
        return list;
    }
    if (role == ToolsRole) {
        QVariantList list;
        for (const ToolUse& use : toolUses(std::size_t(index.row())))
            list.append(QStringList{stepToolId(use.tool), use.size});
        return list;
    }
    if (role == Qt::ToolTipRole && index.column() == ToolsColumn)
        return toolUsesText(toolUses(std::size_t(index.row())));
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};
    const auto& annotations = m_project->data().annotations;
    const auto annotation = annotations.find(authored.key);
    switch (index.column()) {
    case StepColumn:
        return QStringLiteral("%1%2").arg(QString(2 * s.depth, QLatin1Char(' '))).arg(index.row() + 1);
    case PartsColumn:
        return stepPartsLabel(m_project->assembly(), authored.key, authored.planSteps.size());
    case MotionColumn: {
        if (authored.presentedCount > 1)
            return tr("%n motion(s)", nullptr, int(authored.presentedCount));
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
    case ToolsColumn:
        return toolUsesText(toolUses(std::size_t(index.row())));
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
    m_project->undoStack()->push(new EditStepAnnotationCommand(m_project, step(index.row()).key, field, text));
    return true;
}

Qt::ItemFlags SequenceStepModel::flags(const QModelIndex& index) const
{
    if (!index.isValid())
        return Qt::ItemIsDropEnabled;  // between rows
    Qt::ItemFlags f = Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsDragEnabled;
    if (index.column() == TitleColumn || index.column() == NotesColumn)
        f |= Qt::ItemIsEditable;
    return f;
}

QStringList SequenceStepModel::mimeTypes() const
{
    return {kStepRowsMime};
}

QMimeData* SequenceStepModel::mimeData(const QModelIndexList& indexes) const
{
    std::vector<std::size_t> rows;
    for (const QModelIndex& i : indexes)
        if (i.isValid())
            rows.push_back(std::size_t(i.row()));
    std::sort(rows.begin(), rows.end());
    rows.erase(std::unique(rows.begin(), rows.end()), rows.end());
    QByteArray bytes;
    QDataStream out(&bytes, QIODevice::WriteOnly);
    for (std::size_t r : rows)
        out << quint32(r);
    auto* mime = new QMimeData;
    mime->setData(kStepRowsMime, bytes);
    return mime;
}

bool SequenceStepModel::canDropMimeData(const QMimeData* data, Qt::DropAction action, int, int,
                                        const QModelIndex&) const
{
    return data && data->hasFormat(kStepRowsMime) && action == Qt::MoveAction;
}

bool SequenceStepModel::dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                                     const QModelIndex& parent)
{
    if (!canDropMimeData(data, action, row, column, parent))
        return false;
    QDataStream in(data->data(kStepRowsMime));
    std::vector<std::size_t> rows;
    while (!in.atEnd()) {
        quint32 r = 0;
        in >> r;
        rows.push_back(r);
    }
    // Dropped on a row: before it; between rows: at `row`; below the last: at the end.
    const std::size_t before = parent.isValid() ? std::size_t(parent.row()) : row < 0 ? rowCount() : std::size_t(row);
    moveSteps(rows, before);
    // The move is a command of its own: the view must not remove or clear the dragged rows.
    return false;
}

bool SequenceStepModel::apply(const StepEditOutcome& outcome, const QString& text)
{
    if (!outcome.edits) {
        emit editRefused(outcome.refusal, outcome.offending);
        return false;
    }
    if (*outcome.edits == m_project->data().stepEdits)
        return false;
    m_project->undoStack()->push(new SetStepEditsCommand(m_project, *outcome.edits, text));
    return true;
}

bool SequenceStepModel::moveSteps(const std::vector<std::size_t>& rows, std::size_t before)
{
    return apply(model::moveSteps(m_project->data(), rows, before), undoText("Move Steps"));
}

bool SequenceStepModel::mergeSteps(const std::vector<std::size_t>& rows)
{
    return apply(model::mergeSteps(m_project->data(), rows), undoText("Merge Steps"));
}

bool SequenceStepModel::splitStep(std::size_t row)
{
    return apply(model::splitStep(m_project->data(), row), undoText("Split Step"));
}

bool SequenceStepModel::groupIdenticalSteps()
{
    return apply(model::groupIdenticalSteps(m_project->data()), undoText("Group Identical Steps"));
}

std::vector<ToolUse> SequenceStepModel::toolUses(std::size_t row) const
{
    if (row >= sequence().steps.size())
        return {};
    const auto& tools = m_project->data().stepTools;
    const auto it = tools.find(sequence().steps[row].key);
    return it == tools.end() ? std::vector<ToolUse>() : it->second.uses;
}

void SequenceStepModel::setTool(std::size_t row, StepTool tool, bool on, const QString& size)
{
    if (row >= sequence().steps.size() || !m_project->data().sequence)
        return;
    const std::vector<ToolUse> uses = toggledTool(toolUses(row), tool, on, size);
    if (uses == toolUses(row))
        return;
    const AuthoredStep& step = sequence().steps[row];
    m_project->undoStack()->push(
        new SetStepToolsCommand(m_project, step.key, stepTools(*m_project->data().sequence, step, uses)));
}

void SequenceStepModel::setToolAvailable(StepTool tool, bool available)
{
    std::vector<StepTool> unavailable = m_project->data().unavailableTools;
    const bool was = !std::binary_search(unavailable.begin(), unavailable.end(), tool);
    if (was == available || !isHandTool(tool))
        return;
    if (available)
        unavailable.erase(std::find(unavailable.begin(), unavailable.end(), tool));
    else
        unavailable.push_back(tool);
    m_project->undoStack()->push(new SetUnavailableToolsCommand(m_project, unavailable));
}

bool SequenceStepModel::resetArrangement()
{
    if (m_project->data().stepEdits.empty())
        return false;
    m_project->undoStack()->push(new SetStepEditsCommand(m_project, {}, undoText("Reset Step Arrangement")));
    return true;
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
    case ToolsColumn:
        return tr("Tools");
    case TitleColumn:
        return tr("Title");
    case NotesColumn:
        return tr("Notes");
    }
    return {};
}

}  // namespace unbolt::model
