// The parts/partitions tree (see parts_tree_model.h).
#include "unbolt/model/parts_tree_model.h"

#include "unbolt/model/part_commands.h"

#include <QColor>

#include <algorithm>

namespace unbolt::model {

PartsTreeModel::PartsTreeModel(Project* project, QObject* parent) : QAbstractItemModel(parent), m_project(project)
{
    rebuild();
    connect(project, &Project::changed, this, &PartsTreeModel::projectChanged);
}

void PartsTreeModel::rebuild()
{
    const ProjectData& d = m_project->data();
    const std::size_t partCount = d.assembly.parts.size();
    m_nodes.clear();
    m_roots.clear();
    m_partNode.assign(partCount, -1);
    m_partitionNode.assign(d.partitions.size(), -1);
    // Partitions are nested or disjoint: the parent of each is the smallest bigger one sharing
    // a part with it, and a part's parent is the smallest partition holding it.
    std::vector<std::vector<std::size_t>> holding(partCount);
    for (std::size_t i = 0; i < d.partitions.size(); ++i)
        for (std::uint32_t p : d.partitions[i].parts)
            holding[p].push_back(i);
    auto smallest = [&](std::uint32_t part, std::size_t biggerThan) -> int {
        int best = -1;
        for (std::size_t i : holding[part]) {
            const std::size_t size = d.partitions[i].parts.size();
            if (size > biggerThan && (best < 0 || size < d.partitions[std::size_t(best)].parts.size()))
                best = int(i);
        }
        return best;
    };
    for (std::size_t i = 0; i < d.partitions.size(); ++i) {
        m_partitionNode[i] = int(m_nodes.size());
        m_nodes.push_back({true, i, -1, 0, {}});
    }
    for (std::size_t i = 0; i < d.partitions.size(); ++i) {
        const int parent = smallest(d.partitions[i].parts.front(), d.partitions[i].parts.size());
        m_nodes[std::size_t(m_partitionNode[i])].parent = parent < 0 ? -1 : m_partitionNode[std::size_t(parent)];
    }
    for (std::uint32_t p = 0; p < partCount; ++p) {
        const int parent = smallest(p, 0);
        m_partNode[p] = int(m_nodes.size());
        m_nodes.push_back({false, p, parent < 0 ? -1 : m_partitionNode[std::size_t(parent)], 0, {}});
    }
    // Children in node order: partitions (by index) before parts (by index).
    for (std::size_t n = 0; n < m_nodes.size(); ++n) {
        std::vector<int>& siblings = m_nodes[n].parent < 0 ? m_roots : m_nodes[std::size_t(m_nodes[n].parent)].children;
        m_nodes[n].row = int(siblings.size());
        siblings.push_back(int(n));
    }
}

void PartsTreeModel::projectChanged(const ProjectChange& change)
{
    if (change.what & (ModelChanged | PartitionsChanged)) {
        beginResetModel();
        rebuild();
        endResetModel();
        return;
    }
    const ProjectChanges partData = PartNamesChanged | PartColoursChanged | PartVisibilityChanged;
    if (!(change.what & partData))
        return;
    for (std::uint32_t p : change.parts) {
        // A partition's check state follows its members, so refresh the ancestors too.
        for (int n = m_partNode[p]; n >= 0; n = m_nodes[std::size_t(n)].parent) {
            const QModelIndex i = indexOfNode(n);
            emit dataChanged(i, i);
            if (!(change.what & PartVisibilityChanged))
                break;
        }
    }
}

QModelIndex PartsTreeModel::indexOfNode(int node) const
{
    if (node < 0)
        return {};
    return createIndex(m_nodes[std::size_t(node)].row, 0, quintptr(node));
}

QModelIndex PartsTreeModel::indexOfPart(std::uint32_t part) const
{
    return part < m_partNode.size() ? indexOfNode(m_partNode[part]) : QModelIndex();
}

QModelIndex PartsTreeModel::indexOfPartition(std::size_t partition) const
{
    return partition < m_partitionNode.size() ? indexOfNode(m_partitionNode[partition]) : QModelIndex();
}

QModelIndex PartsTreeModel::index(int row, int column, const QModelIndex& parent) const
{
    const std::vector<int>& siblings = parent.isValid() ? m_nodes[std::size_t(parent.internalId())].children : m_roots;
    if (column != 0 || row < 0 || row >= int(siblings.size()))
        return {};
    return createIndex(row, 0, quintptr(siblings[std::size_t(row)]));
}

QModelIndex PartsTreeModel::parent(const QModelIndex& child) const
{
    if (!child.isValid())
        return {};
    return indexOfNode(m_nodes[std::size_t(child.internalId())].parent);
}

int PartsTreeModel::rowCount(const QModelIndex& parent) const
{
    if (parent.column() > 0)
        return 0;
    return int(parent.isValid() ? m_nodes[std::size_t(parent.internalId())].children.size() : m_roots.size());
}

int PartsTreeModel::columnCount(const QModelIndex&) const
{
    return 1;
}

std::vector<std::uint32_t> PartsTreeModel::partsOf(const QModelIndex& index) const
{
    if (!index.isValid())
        return {};
    const Node& node = m_nodes[std::size_t(index.internalId())];
    if (node.partition)
        return m_project->data().partitions[node.item].parts;
    return {std::uint32_t(node.item)};
}

QVariant PartsTreeModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid())
        return {};
    const ProjectData& d = m_project->data();
    const Node& node = m_nodes[std::size_t(index.internalId())];
    switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole:
        return node.partition ? d.partitions[node.item].name : d.assembly.parts[node.item].name;
    case Qt::DecorationRole:
        if (!node.partition) {
            const auto& c = d.assembly.parts[node.item].colour;
            return QColor::fromRgbF(c[0], c[1], c[2], c[3]);
        }
        return {};
    case Qt::CheckStateRole: {
        std::size_t visible = 0;
        const std::vector<std::uint32_t> parts = partsOf(index);
        for (std::uint32_t p : parts)
            visible += d.assembly.parts[p].visible ? 1 : 0;
        return visible == parts.size() ? Qt::Checked : visible == 0 ? Qt::Unchecked : Qt::PartiallyChecked;
    }
    case PartsRole: {
        QVariantList list;
        for (std::uint32_t p : partsOf(index))
            list.append(p);
        return list;
    }
    default:
        return {};
    }
}

bool PartsTreeModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    if (!index.isValid())
        return false;
    const Node& node = m_nodes[std::size_t(index.internalId())];
    QUndoStack* stack = m_project->undoStack();
    if (role == Qt::EditRole) {
        const QString name = value.toString().trimmed();
        if (name.isEmpty() || name == data(index, Qt::EditRole).toString())
            return false;
        if (node.partition)
            stack->push(new RenamePartitionCommand(m_project, node.item, name));
        else
            stack->push(new RenamePartCommand(m_project, std::uint32_t(node.item), name));
        return true;
    }
    if (role == Qt::CheckStateRole) {
        stack->push(new SetPartVisibilityCommand(m_project, partsOf(index), value.toInt() == int(Qt::Checked)));
        return true;
    }
    if (role == Qt::DecorationRole && value.canConvert<QColor>()) {
        const QColor c = value.value<QColor>();
        stack->push(new SetPartColourCommand(
            m_project, partsOf(index), {float(c.redF()), float(c.greenF()), float(c.blueF()), float(c.alphaF())}));
        return true;
    }
    return false;
}

Qt::ItemFlags PartsTreeModel::flags(const QModelIndex& index) const
{
    if (!index.isValid())
        return Qt::NoItemFlags;
    return Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsEditable | Qt::ItemIsUserCheckable;
}

QVariant PartsTreeModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (section == 0 && orientation == Qt::Horizontal && role == Qt::DisplayRole)
        return tr("Part");
    return {};
}

}  // namespace unbolt::model
