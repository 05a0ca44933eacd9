// The list of user-added constraints (see constraint_list_model.h).
#include "unbolt/model/constraint_list_model.h"

#include "unbolt/model/constraint_commands.h"
#include "unbolt/model/document_commands.h"
#include "unbolt/model/part_commands.h"
#include "unbolt/model/parts_tree_model.h"

#include <QColor>

#include <cmath>

namespace unbolt::model {

ConstraintListModel::ConstraintListModel(Project* project, QObject* parent)
    : QAbstractListModel(parent), m_project(project)
{
    rebuild();
    connect(project, &Project::changed, this, [this](const ProjectChange& change) {
        if (change.what & (ModelChanged | PartitionsChanged | ConstraintsChanged | TargetsChanged |
                           PlanningSettingsChanged | PartNamesChanged)) {
            beginResetModel();
            rebuild();
            endResetModel();
        }
    });
}

void ConstraintListModel::rebuild()
{
    const ProjectData& d = m_project->data();
    m_rows.clear();
    for (std::size_t i = 0; i < d.partitions.size(); ++i)
        m_rows.push_back({Kind::Partition, i});
    for (std::size_t i = 0; i < d.constraints.designated.size(); ++i)
        m_rows.push_back({Kind::Designated, i});
    for (std::size_t i = 0; i < d.constraints.excluded.size(); ++i)
        m_rows.push_back({Kind::Excluded, i});
    if (!d.constraints.targets.empty())
        m_rows.push_back({Kind::Targets, 0});
    if (d.planning.base)
        m_rows.push_back({Kind::Base, 0});
}

int ConstraintListModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : int(m_rows.size());
}

std::vector<std::uint32_t> ConstraintListModel::partsOf(int row) const
{
    const ProjectData& d = m_project->data();
    const Row& r = m_rows[std::size_t(row)];
    switch (r.kind) {
    case Kind::Partition:
        return d.partitions[r.item].parts;
    case Kind::Designated:
        return d.constraints.designated[r.item].parts;
    case Kind::Excluded:
        return {};  // excluded directions hold for every unit
    case Kind::Targets:
        return d.constraints.targets;
    case Kind::Base:
        return {*d.planning.base};
    }
    return {};
}

bool ConstraintListModel::isEnabled(int row) const
{
    const Row& r = m_rows[std::size_t(row)];
    return SetConstraintEnabledCommand::isEnabled(m_project->data(), r.kind, r.item);
}

QString ConstraintListModel::partList(const std::vector<std::uint32_t>& parts) const
{
    QStringList names;
    for (std::size_t i = 0; i < parts.size() && i < 3; ++i)
        names << m_project->assembly().parts[parts[i]].name;
    if (parts.size() > 3)
        names << tr("… (%n parts)", nullptr, int(parts.size()));
    return names.join(QStringLiteral(", "));
}

namespace {

QString vectorText(const Eigen::Vector3d& v)
{
    return QStringLiteral("(%1, %2, %3)").arg(v.x(), 0, 'f', 3).arg(v.y(), 0, 'f', 3).arg(v.z(), 0, 'f', 3);
}

}  // namespace

QVariant ConstraintListModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= int(m_rows.size()))
        return {};
    const ProjectData& d = m_project->data();
    const Row& r = m_rows[std::size_t(index.row())];
    if (role == PartsRole) {
        QVariantList list;
        for (std::uint32_t p : partsOf(index.row()))
            list.append(p);
        return list;
    }
    if (role == Qt::EditRole && r.kind == Kind::Partition)
        return d.partitions[r.item].name;
    if (role == Qt::CheckStateRole)
        return isEnabled(index.row()) ? Qt::Checked : Qt::Unchecked;
    if (role == Qt::ForegroundRole && !isEnabled(index.row()))
        return QColor(Qt::gray);  // switched off: kept, but not planned with
    if (role == Qt::ToolTipRole) {
        QStringList names;
        for (std::uint32_t p : partsOf(index.row()))
            names << m_project->assembly().parts[p].name;
        return names.isEmpty() ? tr("Applies to every part")
                               : tr("Applies to: %1").arg(names.join(QStringLiteral(", ")));
    }
    if (role != Qt::DisplayRole)
        return {};
    switch (r.kind) {
    case Kind::Partition:
        return tr("Fused \"%1\": %2").arg(d.partitions[r.item].name, partList(d.partitions[r.item].parts));
    case Kind::Designated: {
        const DesignatedMotion& m = d.constraints.designated[r.item];
        const QString what = m.motion.segments.size() > 1 || !m.motion.isTranslation()
                                 ? tr("path of %n segment(s)", nullptr, int(m.motion.segments.size()))
                                 : tr("translation along %1").arg(vectorText(m.motion.segments.front().direction));
        return tr("Remove %1 by %2").arg(partList(m.parts), what);
    }
    case Kind::Excluded: {
        const ExcludedDirection& e = d.constraints.excluded[r.item];
        return tr("Never along %1 (± %2°)").arg(vectorText(e.direction)).arg(e.tolerance * 180 / M_PI, 0, 'g', 3);
    }
    case Kind::Targets:
        return tr("Targets: %1").arg(partList(d.constraints.targets));
    case Kind::Base:
        return tr("Base part: %1").arg(partList({*d.planning.base}));
    }
    return {};
}

bool ConstraintListModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (index.isValid() && role == Qt::CheckStateRole) {
        const Row& r = m_rows[std::size_t(index.row())];
        const bool enabled = value.toInt() == int(Qt::Checked);
        if (enabled == isEnabled(index.row()))
            return false;
        m_project->undoStack()->push(new SetConstraintEnabledCommand(m_project, r.kind, r.item, enabled));
        return true;
    }
    if (!index.isValid() || role != Qt::EditRole || m_rows[std::size_t(index.row())].kind != Kind::Partition)
        return false;
    const std::size_t partition = m_rows[std::size_t(index.row())].item;
    const QString name = value.toString().trimmed();
    if (name.isEmpty() || name == m_project->data().partitions[partition].name)
        return false;
    m_project->undoStack()->push(new RenamePartitionCommand(m_project, partition, name));
    return true;
}

Qt::ItemFlags ConstraintListModel::flags(const QModelIndex& index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    Qt::ItemFlags f = Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsUserCheckable;
    if (m_rows[std::size_t(index.row())].kind == Kind::Partition)
        f |= Qt::ItemIsEditable;
    return f;
}

bool ConstraintListModel::removeRows(int row, int count, const QModelIndex& parent)
{
    if (parent.isValid() || row < 0 || count <= 0 || row + count > int(m_rows.size()))
        return false;
    // Highest rows first: each removal shifts only the items after it. The commands announce
    // the change and the list rebuilds from the project.
    const std::vector<Row> rows(m_rows.begin() + row, m_rows.begin() + row + count);
    QUndoStack* stack = m_project->undoStack();
    stack->beginMacro(undoText("Remove %n Constraint(s)", count));
    for (auto it = rows.rbegin(); it != rows.rend(); ++it) {
        switch (it->kind) {
        case Kind::Partition:
            stack->push(new CollapsePartitionCommand(m_project, it->item));
            break;
        case Kind::Designated:
            stack->push(new RemoveConstraintCommand(m_project, RemoveConstraintCommand::Kind::Designated, it->item));
            break;
        case Kind::Excluded:
            stack->push(new RemoveConstraintCommand(m_project, RemoveConstraintCommand::Kind::Excluded, it->item));
            break;
        case Kind::Targets:
            stack->push(new SetTargetsCommand(m_project, {}));
            break;
        case Kind::Base: {
            PlanningSettings settings = m_project->data().planning;
            settings.base.reset();
            stack->push(new SetPlanningSettingsCommand(m_project, settings));
            break;
        }
        }
    }
    stack->endMacro();
    return true;
}

ConstraintSelectionLink::ConstraintSelectionLink(QItemSelectionModel* constraints, QItemSelectionModel* parts,
                                                 QObject* parent)
    : QObject(parent), m_constraints(constraints), m_parts(parts)
{
    connect(constraints, &QItemSelectionModel::selectionChanged, this, &ConstraintSelectionLink::constraintsSelected);
}

void ConstraintSelectionLink::constraintsSelected()
{
    const auto* tree = qobject_cast<const PartsTreeModel*>(m_parts->model());
    if (!tree)
        return;
    QItemSelection selection;
    for (const QModelIndex& row : m_constraints->selectedRows())
        for (const QVariant& part : row.data(PartsRole).toList()) {
            const QModelIndex i = tree->indexOfPart(part.toUInt());
            selection.select(i, i);
        }
    m_parts->select(selection, QItemSelectionModel::ClearAndSelect);
}

}  // namespace unbolt::model
