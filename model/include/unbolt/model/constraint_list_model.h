// Every constraint the user added, as one list: partitions, designated removal actions and
// paths, excluded directions, the targets and the base part. Each row knows its parts
// (PartsRole), and ConstraintSelectionLink selects them in the parts tree when a row is
// selected. The check box switches a constraint on or off (SetConstraintEnabledCommand);
// removing rows pushes the commands that remove the constraints.
#pragma once

#include "unbolt/model/constraint_commands.h"
#include "unbolt/model/item_roles.h"
#include "unbolt/model/project.h"

#include <QAbstractListModel>
#include <QItemSelectionModel>

namespace unbolt::model {

class PartsTreeModel;

class ConstraintListModel : public QAbstractListModel {
    Q_OBJECT
public:
    using Kind = ConstraintKind;
    explicit ConstraintListModel(Project* project, QObject* parent = nullptr);

    int rowCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;
    bool removeRows(int row, int count, const QModelIndex& parent = {}) override;

    Kind kind(int row) const { return m_rows[std::size_t(row)].kind; }
    bool isEnabled(int row) const;
    std::vector<std::uint32_t> partsOf(int row) const;

private:
    struct Row {
        Kind kind;
        std::size_t item;  // index into partitions, designated or excluded
    };
    void rebuild();
    QString partList(const std::vector<std::uint32_t>& parts) const;

    Project* m_project;
    std::vector<Row> m_rows;
};

// Selecting constraints selects their parts in the parts tree.
class ConstraintSelectionLink : public QObject {
    Q_OBJECT
public:
    ConstraintSelectionLink(QItemSelectionModel* constraints, QItemSelectionModel* parts, QObject* parent = nullptr);

private:
    void constraintsSelected();
    QItemSelectionModel* m_constraints;
    QItemSelectionModel* m_parts;
};

}  // namespace unbolt::model
