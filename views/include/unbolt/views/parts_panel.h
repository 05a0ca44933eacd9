// The Parts panel: the project's parts with its partitions as group nodes (PartsTreeModel),
// a search field filtering by name, and the edits of the tree: drag parts onto a part or a
// partition to fuse them, and a context menu to fuse the selection, collapse a partition,
// rename, hide and show. Its selection is the editor's PartSelection, both ways.
#pragma once

#include "unbolt/model/project.h"

#include <QWidget>

class QLineEdit;
class QTreeView;
class QSortFilterProxyModel;
class QAction;

namespace unbolt::model {
class PartsTreeModel;
}

namespace unbolt::views {

class PartSelection;

class PartsPanel : public QWidget {
    Q_OBJECT
public:
    PartsPanel(model::Project* project, PartSelection* selection, QWidget* parent = nullptr);

    QTreeView* treeView() const { return m_tree; }
    QLineEdit* searchField() const { return m_search; }
    model::PartsTreeModel* partsModel() const { return m_model; }
    void focusSearch();

    // Fuses `parts` into a new partition (FusePartsCommand), or says why it cannot; false then.
    bool fuse(std::vector<std::uint32_t> parts);
    void fuseSelected();
    void collapseSelectedPartitions();
    void renameCurrent();
    void setSelectionVisible(bool visible);
    // Actions of the window's tools, added to the tree's context menu after its own.
    void addContextActions(const QList<QAction*>& actions) { m_contextActions += actions; }

protected:
    // QEvent::LanguageChange: headers, placeholders and buttons anew.
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void treeSelectionChanged();
    void showSelection();
    void showContextMenu(const QPoint& position);
    std::vector<std::uint32_t> selectedParts() const;
    std::vector<std::size_t> selectedPartitions() const;

    model::Project* m_project;
    PartSelection* m_selection;
    model::PartsTreeModel* m_model;
    QSortFilterProxyModel* m_filter;
    QLineEdit* m_search;
    QTreeView* m_tree;
    QAction* m_fuseAction;
    QAction* m_collapseAction;
    QAction* m_renameAction;
    QAction* m_hideAction;
    QAction* m_showAction;
    QList<QAction*> m_contextActions;
    bool m_syncing = false;  // a selection change that this panel itself makes
};

}  // namespace unbolt::views
