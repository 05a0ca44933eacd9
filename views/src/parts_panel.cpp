// The Parts panel (see parts_panel.h).
#include "unbolt/views/parts_panel.h"

#include "unbolt/model/constraint_commands.h"
#include "unbolt/model/part_commands.h"
#include "unbolt/model/parts_tree_model.h"
#include "unbolt/views/part_selection.h"

#include <QAction>
#include <QDataStream>
#include <QEvent>
#include <QFont>
#include <QHeaderView>
#include <QIODevice>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QMimeData>
#include <QSortFilterProxyModel>
#include <QTreeView>
#include <QVBoxLayout>

#include <algorithm>

namespace unbolt::views {
namespace {

const QString kPartsMimeType = QStringLiteral("application/x-unbolt-parts");

std::vector<std::uint32_t> sortedUnique(std::vector<std::uint32_t> parts)
{
    std::sort(parts.begin(), parts.end());
    parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
    return parts;
}

// Filters by name (a partition stays while one of its members matches), shows highlighted
// parts in bold, and turns a drop of parts onto a part or partition into a fuse.
class PartsFilterModel : public QSortFilterProxyModel {
public:
    PartsFilterModel(PartsPanel* panel, PartSelection* selection)
        : QSortFilterProxyModel(panel), m_panel(panel), m_selection(selection)
    {
        setRecursiveFilteringEnabled(true);
        setFilterCaseSensitivity(Qt::CaseInsensitive);
    }

    QVariant data(const QModelIndex& index, int role) const override
    {
        if (role == Qt::FontRole) {
            const QVariantList parts = index.data(model::PartsRole).toList();
            const auto& highlighted = m_selection->highlighted();
            const bool lit = !parts.isEmpty() && std::all_of(parts.begin(), parts.end(), [&](const QVariant& p) {
                return std::binary_search(highlighted.begin(), highlighted.end(), p.toUInt());
            });
            if (lit) {
                QFont font;
                font.setBold(true);
                return font;
            }
        }
        return QSortFilterProxyModel::data(index, role);
    }

    Qt::ItemFlags flags(const QModelIndex& index) const override
    {
        return QSortFilterProxyModel::flags(index) | Qt::ItemIsDragEnabled | Qt::ItemIsDropEnabled;
    }
    Qt::DropActions supportedDropActions() const override { return Qt::CopyAction; }
    Qt::DropActions supportedDragActions() const override { return Qt::CopyAction; }
    QStringList mimeTypes() const override { return {kPartsMimeType}; }

    QMimeData* mimeData(const QModelIndexList& indexes) const override
    {
        QByteArray bytes;
        QDataStream out(&bytes, QIODevice::WriteOnly);
        for (const QModelIndex& i : indexes)
            for (const QVariant& p : i.data(model::PartsRole).toList())
                out << p.toUInt();
        auto* mime = new QMimeData;
        mime->setData(kPartsMimeType, bytes);
        return mime;
    }

    bool canDropMimeData(const QMimeData* data, Qt::DropAction, int, int, const QModelIndex& parent) const override
    {
        return parent.isValid() && data->hasFormat(kPartsMimeType);
    }

    bool dropMimeData(const QMimeData* data, Qt::DropAction action, int row, int column,
                      const QModelIndex& parent) override
    {
        if (!canDropMimeData(data, action, row, column, parent))
            return false;
        std::vector<std::uint32_t> parts;
        QDataStream in(data->data(kPartsMimeType));
        while (!in.atEnd()) {
            std::uint32_t p = 0;
            in >> p;
            parts.push_back(p);
        }
        for (const QVariant& p : parent.data(model::PartsRole).toList())
            parts.push_back(p.toUInt());
        m_panel->fuse(std::move(parts));
        return false;  // nothing for the view to move: the command rebuilds the tree
    }

private:
    PartsPanel* m_panel;
    PartSelection* m_selection;
};

}  // namespace

PartsPanel::PartsPanel(model::Project* project, PartSelection* selection, QWidget* parent)
    : QWidget(parent), m_project(project), m_selection(selection)
{
    m_model = new model::PartsTreeModel(project, this);
    m_filter = new PartsFilterModel(this, selection);
    m_filter->setSourceModel(m_model);

    m_search = new QLineEdit(this);
    m_search->setObjectName(QStringLiteral("partsSearch"));
    m_search->setClearButtonEnabled(true);
    connect(m_search, &QLineEdit::textChanged, this, [this](const QString& text) {
        m_filter->setFilterFixedString(text);
        if (!text.isEmpty())
            m_tree->expandAll();
    });

    m_tree = new QTreeView(this);
    m_tree->setObjectName(QStringLiteral("partsTree"));
    m_tree->setModel(m_filter);
    m_tree->setHeaderHidden(true);
    m_tree->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_tree->setDragEnabled(true);
    m_tree->setAcceptDrops(true);
    m_tree->setDropIndicatorShown(true);
    m_tree->setDragDropMode(QAbstractItemView::DragDrop);
    m_tree->setDefaultDropAction(Qt::CopyAction);
    m_tree->setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::SelectedClicked);
    m_tree->setUniformRowHeights(true);
    m_tree->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(m_tree, &QWidget::customContextMenuRequested, this, &PartsPanel::showContextMenu);
    connect(m_tree->selectionModel(), &QItemSelectionModel::selectionChanged, this, &PartsPanel::treeSelectionChanged);
    connect(selection, &PartSelection::selectionChanged, this, &PartsPanel::showSelection);
    // Highlighted parts are drawn bold (the proxy's font), so a repaint shows a new highlight.
    connect(selection, &PartSelection::highlightChanged, m_tree->viewport(), qOverload<>(&QWidget::update));
    // A fuse or collapse rebuilds the tree: keep the partitions open and the selection shown.
    connect(m_model, &QAbstractItemModel::modelReset, this, [this] {
        m_tree->expandAll();
        showSelection();
    });

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->setSpacing(4);
    layout->addWidget(m_search);
    layout->addWidget(m_tree);

    m_fuseAction = new QAction(this);
    m_fuseAction->setObjectName(QStringLiteral("fuseSelectedAction"));
    connect(m_fuseAction, &QAction::triggered, this, &PartsPanel::fuseSelected);
    m_collapseAction = new QAction(this);
    m_collapseAction->setObjectName(QStringLiteral("collapsePartitionAction"));
    connect(m_collapseAction, &QAction::triggered, this, &PartsPanel::collapseSelectedPartitions);
    m_renameAction = new QAction(this);
    m_renameAction->setShortcut(QKeySequence(Qt::Key_F2));
    m_renameAction->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    connect(m_renameAction, &QAction::triggered, this, &PartsPanel::renameCurrent);
    m_hideAction = new QAction(this);
    connect(m_hideAction, &QAction::triggered, this, [this] { setSelectionVisible(false); });
    m_showAction = new QAction(this);
    connect(m_showAction, &QAction::triggered, this, [this] { setSelectionVisible(true); });
    addAction(m_renameAction);
    retranslateUi();
}

void PartsPanel::focusSearch()
{
    m_search->setFocus(Qt::ShortcutFocusReason);
    m_search->selectAll();
}

std::vector<std::uint32_t> PartsPanel::selectedParts() const
{
    std::vector<std::uint32_t> parts;
    for (const QModelIndex& i : m_tree->selectionModel()->selectedRows())
        for (const QVariant& p : i.data(model::PartsRole).toList())
            parts.push_back(p.toUInt());
    return sortedUnique(std::move(parts));
}

std::vector<std::size_t> PartsPanel::selectedPartitions() const
{
    std::vector<std::size_t> partitions;
    const auto& all = m_project->data().partitions;
    for (const QModelIndex& i : m_tree->selectionModel()->selectedRows()) {
        const QModelIndex source = m_filter->mapToSource(i);
        for (std::size_t p = 0; p < all.size(); ++p)
            if (m_model->indexOfPartition(p) == source)
                partitions.push_back(p);
    }
    return partitions;
}

void PartsPanel::treeSelectionChanged()
{
    if (m_syncing)
        return;
    m_syncing = true;
    m_selection->select(selectedParts());
    m_syncing = false;
}

void PartsPanel::showSelection()
{
    if (m_syncing)
        return;
    m_syncing = true;
    QItemSelection selection;
    for (std::uint32_t p : m_selection->selected()) {
        const QModelIndex i = m_filter->mapFromSource(m_model->indexOfPart(p));
        if (i.isValid())
            selection.select(i, i);
    }
    m_tree->selectionModel()->select(selection, QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
    if (!selection.isEmpty())
        m_tree->scrollTo(selection.indexes().front());
    m_syncing = false;
}

bool PartsPanel::fuse(std::vector<std::uint32_t> parts)
{
    parts = sortedUnique(std::move(parts));
    const QString problem = m_project->partitionProblem(parts);
    if (!problem.isEmpty()) {
        QMessageBox::information(this, tr("Cannot Fuse"), problem);
        return false;
    }
    // A fresh name: "Group N" with the smallest N not taken.
    QString name;
    for (int n = 1; name.isEmpty(); ++n) {
        const QString candidate = tr("Group %1").arg(n);
        const auto& all = m_project->data().partitions;
        if (std::none_of(all.begin(), all.end(), [&](const model::Partition& p) { return p.name == candidate; }))
            name = candidate;
    }
    m_project->undoStack()->push(new model::FusePartsCommand(m_project, {name, parts}));
    return true;
}

void PartsPanel::fuseSelected()
{
    fuse(selectedParts());
}

void PartsPanel::collapseSelectedPartitions()
{
    std::vector<std::size_t> partitions = selectedPartitions();
    if (partitions.empty())
        return;
    // Highest index first: each collapse shifts only the partitions after it.
    std::sort(partitions.rbegin(), partitions.rend());
    QUndoStack* stack = m_project->undoStack();
    stack->beginMacro(model::undoText("Collapse %n Partition(s)", int(partitions.size())));
    for (std::size_t p : partitions)
        stack->push(new model::CollapsePartitionCommand(m_project, p));
    stack->endMacro();
}

void PartsPanel::renameCurrent()
{
    if (m_tree->currentIndex().isValid())
        m_tree->edit(m_tree->currentIndex());
}

void PartsPanel::setSelectionVisible(bool visible)
{
    const std::vector<std::uint32_t> parts = selectedParts();
    if (!parts.empty())
        m_project->undoStack()->push(new model::SetPartVisibilityCommand(m_project, parts, visible));
}

void PartsPanel::showContextMenu(const QPoint& position)
{
    const std::vector<std::uint32_t> parts = selectedParts();
    if (parts.empty())
        return;
    m_fuseAction->setEnabled(m_project->partitionProblem(parts).isEmpty());
    m_collapseAction->setEnabled(!selectedPartitions().empty());
    bool anyVisible = false, anyHidden = false;
    for (std::uint32_t p : parts)
        (m_project->assembly().parts[p].visible ? anyVisible : anyHidden) = true;
    m_hideAction->setEnabled(anyVisible);
    m_showAction->setEnabled(anyHidden);
    QMenu menu(this);
    menu.addAction(m_fuseAction);
    menu.addAction(m_collapseAction);
    menu.addSeparator();
    menu.addAction(m_renameAction);
    menu.addAction(m_hideAction);
    menu.addAction(m_showAction);
    if (!m_contextActions.isEmpty()) {
        menu.addSeparator();
        menu.addActions(m_contextActions);
    }
    menu.exec(m_tree->viewport()->mapToGlobal(position));
}

void PartsPanel::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void PartsPanel::retranslateUi()
{
    m_search->setPlaceholderText(tr("Search parts by name"));
    m_fuseAction->setText(tr("&Fuse Selected"));
    m_collapseAction->setText(tr("&Collapse Partition"));
    m_renameAction->setText(tr("&Rename"));
    m_hideAction->setText(tr("&Hide"));
    m_showAction->setText(tr("&Show"));
    // The tree's texts come from the model (its tr()): have the view fetch them anew.
    emit m_model->headerDataChanged(Qt::Horizontal, 0, m_model->columnCount() - 1);
    m_tree->viewport()->update();
}

}  // namespace unbolt::views
