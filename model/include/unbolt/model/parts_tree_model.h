// The parts and partitions of a project as a tree: top-level partitions and free parts, each
// partition holding its inner partitions and its own parts. Names are editable, the check box
// is visibility, the decoration is the colour; setData pushes commands, never edits directly.
#pragma once

#include "unbolt/model/item_roles.h"
#include "unbolt/model/project.h"

#include <QAbstractItemModel>

namespace unbolt::model {

class PartsTreeModel : public QAbstractItemModel {
    Q_OBJECT
public:
    explicit PartsTreeModel(Project* project, QObject* parent = nullptr);

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

    QModelIndex indexOfPart(std::uint32_t part) const;
    QModelIndex indexOfPartition(std::size_t partition) const;
    std::vector<std::uint32_t> partsOf(const QModelIndex& index) const;

private:
    struct Node {
        bool partition = false;
        std::size_t item = 0;  // partition or part index
        int parent = -1;       // node id; −1: top level
        int row = 0;
        std::vector<int> children;
    };
    void rebuild();
    void projectChanged(const ProjectChange& change);
    QModelIndex indexOfNode(int node) const;

    Project* m_project;
    std::vector<Node> m_nodes;
    std::vector<int> m_roots;
    std::vector<int> m_partNode, m_partitionNode;
};

}  // namespace unbolt::model
