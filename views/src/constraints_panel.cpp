// The Constraints panel (see constraints_panel.h).
#include "unbolt/views/constraints_panel.h"

#include "unbolt/model/constraint_list_model.h"
#include "unbolt/views/part_selection.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QListView>
#include <QStackedWidget>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace unbolt::views {

ConstraintsPanel::ConstraintsPanel(model::Project* project, PartSelection* selection, QWidget* parent)
    : QWidget(parent), m_selection(selection)
{
    m_model = new model::ConstraintListModel(project, this);
    m_list = new QListView(this);
    m_list->setObjectName(QStringLiteral("constraintsList"));
    m_list->setModel(m_model);
    m_list->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_list->setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::DoubleClicked);
    m_list->setUniformItemSizes(true);
    m_list->setAlternatingRowColors(true);
    connect(m_list->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &ConstraintsPanel::selectionChanged);

    auto* placeholder = new QLabel(tr("No constraints yet.\nFuse parts in the Parts panel; designated motions, "
                                      "excluded directions, targets and the base part appear here too."),
                                   this);
    placeholder->setAlignment(Qt::AlignCenter);
    placeholder->setWordWrap(true);
    placeholder->setEnabled(false);
    m_stack = new QStackedWidget(this);
    m_stack->addWidget(placeholder);
    m_stack->addWidget(m_list);

    m_delete = new QToolButton(this);
    m_delete->setObjectName(QStringLiteral("deleteConstraintButton"));
    m_delete->setText(tr("Delete"));
    m_delete->setToolTip(tr("Remove the selected constraints"));
    m_delete->setEnabled(false);
    connect(m_delete, &QToolButton::clicked, this, &ConstraintsPanel::deleteSelected);
    auto* hint = new QLabel(tr("Tick to apply, untick to switch off."), this);
    hint->setEnabled(false);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(hint, 1);
    buttons->addWidget(m_delete);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->setSpacing(4);
    layout->addWidget(m_stack);
    layout->addLayout(buttons);
    connect(m_model, &QAbstractItemModel::modelReset, this, &ConstraintsPanel::updatePlaceholder);
    updatePlaceholder();
}

void ConstraintsPanel::updatePlaceholder()
{
    m_stack->setCurrentIndex(m_model->rowCount() > 0 ? 1 : 0);
    selectionChanged();
}

void ConstraintsPanel::selectionChanged()
{
    std::vector<std::uint32_t> parts;
    const QModelIndexList rows = m_list->selectionModel()->selectedRows();
    for (const QModelIndex& row : rows)
        for (std::uint32_t p : m_model->partsOf(row.row()))
            parts.push_back(p);
    m_delete->setEnabled(!rows.isEmpty());
    m_selection->highlight(std::move(parts));
}

bool ConstraintsPanel::deleteSelected()
{
    std::vector<int> rows;
    for (const QModelIndex& row : m_list->selectionModel()->selectedRows())
        rows.push_back(row.row());
    if (rows.empty())
        return false;
    // Contiguous runs from the bottom up, so the rows above keep their numbers.
    std::sort(rows.rbegin(), rows.rend());
    for (std::size_t i = 0; i < rows.size();) {
        std::size_t j = i;
        while (j + 1 < rows.size() && rows[j + 1] == rows[j] - 1)
            ++j;
        m_model->removeRows(rows[j], int(j - i + 1));
        i = j + 1;
    }
    return true;
}

}  // namespace unbolt::views
