// The Steps panel (see steps_panel.h).
#include "unbolt/views/steps_panel.h"

#include "panel_placeholder.h"

#include "unbolt/model/sequence_step_model.h"
#include "unbolt/views/current_step.h"
#include "unbolt/views/part_selection.h"

#include <QEvent>
#include <QHeaderView>
#include <QLabel>
#include <QStackedWidget>
#include <QTableView>
#include <QVBoxLayout>

namespace unbolt::views {

using model::SequenceStepModel;

StepsPanel::StepsPanel(model::Project* project, PartSelection* selection, QWidget* parent)
    : QWidget(parent), m_project(project), m_selection(selection)
{
    m_model = new SequenceStepModel(project, this);
    m_table = new QTableView(this);
    m_table->setObjectName(QStringLiteral("stepsTable"));
    m_table->setModel(m_model);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_table->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed |
                             QAbstractItemView::AnyKeyPressed);
    m_table->setAlternatingRowColors(true);
    m_table->setWordWrap(false);
    m_table->verticalHeader()->hide();
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 8);
    QHeaderView* header = m_table->horizontalHeader();
    header->setHighlightSections(false);
    header->setSectionResizeMode(QHeaderView::Interactive);
    header->setSectionResizeMode(SequenceStepModel::StepColumn, QHeaderView::ResizeToContents);
    header->setSectionResizeMode(SequenceStepModel::MotionColumn, QHeaderView::ResizeToContents);
    // The author's words share what the numbers leave.
    header->setSectionResizeMode(SequenceStepModel::TitleColumn, QHeaderView::Stretch);
    header->setSectionResizeMode(SequenceStepModel::NotesColumn, QHeaderView::Stretch);
    header->resizeSection(SequenceStepModel::PartsColumn, 120);
    header->setDefaultAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    connect(m_table->selectionModel(), &QItemSelectionModel::selectionChanged, this, &StepsPanel::stepsSelected);

    m_placeholder = newPanelPlaceholder(this);
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("stepsSummary"));
    auto* page = new QWidget(this);
    auto* pageLayout = new QVBoxLayout(page);
    pageLayout->setContentsMargins(0, 0, 0, 0);
    pageLayout->setSpacing(4);
    pageLayout->addWidget(m_summary);
    pageLayout->addWidget(m_table);
    m_stack = new QStackedWidget(this);
    m_stack->addWidget(m_placeholder);
    m_stack->addWidget(page);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_stack);

    connect(m_model, &QAbstractItemModel::modelReset, this, &StepsPanel::sequenceChanged);
    connect(project, &model::Project::changed, this, [this](const model::ProjectChange& change) {
        if (change.what & (model::ModelChanged | model::BlockingChanged))
            sequenceChanged();  // the placeholder says what is missing
    });
    sequenceChanged();
}

void StepsPanel::sequenceChanged()
{
    const model::ProjectData& d = m_project->data();
    if (!d.sequence) {
        m_placeholder->setText(d.assembly.parts.empty() ? tr("No model yet. Import one with File ▸ Import…")
                               : !d.blocking ? tr("No sequence yet: preprocess the model (Plan ▸ Preprocess…) to plan.")
                                             : tr("Planning…"));
        m_stack->setCurrentIndex(0);
        return;
    }
    const model::PlanResult& plan = *d.sequence;
    QString summary = tr("%n step(s)", nullptr, int(plan.steps.size()));
    if (!plan.remaining.empty())
        summary += tr(", %n part(s) stay", nullptr, int(plan.remaining.size()));
    if (!plan.stuck.empty())
        summary +=
            tr(", <span style='color:#b3261e'>%n stuck</span> (see Diagnostics)", nullptr, int(plan.stuck.size()));
    m_summary->setText(summary);
    m_stack->setCurrentIndex(1);
}

void StepsPanel::setCurrentStep(CurrentStep* current)
{
    m_current = current;
    connect(current, &CurrentStep::indexChanged, this, &StepsPanel::currentStepChanged);
}

void StepsPanel::currentStepChanged()
{
    const std::optional<std::size_t> index = m_current->index();
    const std::optional<std::size_t> row =
        index ? std::optional(m_current->presentation().step(*index).planStep) : std::nullopt;
    const QModelIndexList selected = m_table->selectionModel()->selectedRows();
    if (!row || int(*row) >= m_model->rowCount() || (selected.size() == 1 && selected.front().row() == int(*row)))
        return;
    m_followingStep = true;
    m_table->selectRow(int(*row));
    m_table->scrollTo(m_model->index(int(*row), 0));
    m_followingStep = false;
}

void StepsPanel::stepsSelected()
{
    const QModelIndexList rows = m_table->selectionModel()->selectedRows();
    if (m_current && !m_followingStep && rows.size() == 1)
        m_current->setIndex(m_current->presentation().stepOfPlanStep(std::size_t(rows.front().row())));
    std::vector<std::uint32_t> parts;
    for (const QModelIndex& row : rows)
        for (const QVariant& p : row.data(model::PartsRole).toList())
            parts.push_back(p.toUInt());
    if (!parts.empty())
        m_selection->select(std::move(parts));
}

void StepsPanel::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void StepsPanel::retranslateUi()
{
    // The headers and cells come from the model's tr(): have the view fetch them anew.
    emit m_model->headerDataChanged(Qt::Horizontal, 0, m_model->columnCount() - 1);
    m_table->viewport()->update();
    sequenceChanged();  // the placeholder and the summary
}

}  // namespace unbolt::views
