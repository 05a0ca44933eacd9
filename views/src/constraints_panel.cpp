// The Constraints panel (see constraints_panel.h).
#include "unbolt/views/constraints_panel.h"

#include "panel_placeholder.h"

#include "unbolt/model/constraint_list_model.h"
#include "unbolt/views/part_selection.h"

#include <QEvent>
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

    m_placeholder = newPanelPlaceholder(this);
    m_stack = new QStackedWidget(this);
    m_stack->addWidget(m_placeholder);
    m_stack->addWidget(m_list);

    m_delete = new QToolButton(this);
    m_delete->setObjectName(QStringLiteral("deleteConstraintButton"));
    m_delete->setEnabled(false);
    connect(m_delete, &QToolButton::clicked, this, &ConstraintsPanel::deleteSelected);
    m_hint = new QLabel(this);
    m_hint->setEnabled(false);
    m_hint->setWordWrap(true);  // longer languages wrap rather than squeeze the Delete button
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_hint, 1);
    buttons->addWidget(m_delete);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->setSpacing(4);
    layout->addWidget(m_stack);
    layout->addLayout(buttons);
    connect(m_model, &QAbstractItemModel::modelReset, this, &ConstraintsPanel::updatePlaceholder);
    updatePlaceholder();
    retranslateUi();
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

void ConstraintsPanel::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void ConstraintsPanel::retranslateUi()
{
    m_placeholder->setText(tr("No constraints yet.\nFuse parts in the Parts panel; designated motions, "
                              "excluded directions, targets and the base part appear here too."));
    m_delete->setText(tr("Delete"));
    m_delete->setToolTip(tr("Remove the selected constraints"));
    m_hint->setText(tr("Tick to apply, untick to switch off."));
    m_list->viewport()->update();  // the constraints' descriptions come from the model's tr()
}

}  // namespace unbolt::views
