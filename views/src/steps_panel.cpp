// The Steps panel (see steps_panel.h).
#include "unbolt/views/steps_panel.h"

#include "panel_placeholder.h"

#include "unbolt/model/sequence_step_model.h"
#include "unbolt/model/step_tools.h"
#include "unbolt/model/step_view_commands.h"
#include "unbolt/views/current_step.h"
#include "unbolt/views/part_selection.h"
#include "unbolt/views/tool_icons.h"

#include <QApplication>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QInputDialog>
#include <QLabel>
#include <QMenu>
#include <QPainter>
#include <QStackedWidget>
#include <QStyledItemDelegate>
#include <QTableView>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace unbolt::views {

using model::SequenceStepModel;

namespace {

// The Tools column: the icons of the step's tools and actions, a size after those that have one.
class ToolsDelegate : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;
    void paint(QPainter* painter, const QStyleOptionViewItem& option, const QModelIndex& index) const override
    {
        QStyleOptionViewItem background = option;
        initStyleOption(&background, index);
        background.text.clear();
        QStyle* style = option.widget ? option.widget->style() : QApplication::style();
        style->drawControl(QStyle::CE_ItemViewItem, &background, painter, option.widget);
        std::vector<model::ToolUse> uses;
        for (const QVariant& v : index.data(model::ToolsRole).toList()) {
            const QStringList use = v.toStringList();
            if (const std::optional<model::StepTool> tool = model::stepToolFromId(use.value(0)))
                uses.push_back({*tool, use.value(1)});
        }
        painter->save();
        painter->setPen(
            option.palette.color(option.state & QStyle::State_Selected ? QPalette::HighlightedText : QPalette::Text));
        paintToolUses(*painter, option.rect.adjusted(3, 2, -3, -2), uses);
        painter->restore();
    }
    QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override
    {
        const int count = int(index.data(model::ToolsRole).toList().size());
        const int icon = option.fontMetrics.height() + 4;
        return {std::max(count, 1) * (icon + 4) + 6 +
                    (count > 0 ? option.fontMetrics.horizontalAdvance(QStringLiteral("10 mm")) : 0),
                icon};
    }
};

}  // namespace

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
    header->setSectionResizeMode(SequenceStepModel::ToolsColumn, QHeaderView::ResizeToContents);
    // The author's words share what the numbers leave.
    header->setSectionResizeMode(SequenceStepModel::TitleColumn, QHeaderView::Stretch);
    header->setSectionResizeMode(SequenceStepModel::NotesColumn, QHeaderView::Stretch);
    header->resizeSection(SequenceStepModel::PartsColumn, 120);
    header->setDefaultAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    connect(m_table->selectionModel(), &QItemSelectionModel::selectionChanged, this, &StepsPanel::stepsSelected);
    // Rows move by drag and drop; the model makes the move an undo command of its own.
    m_table->setDragEnabled(true);
    m_table->setAcceptDrops(true);
    m_table->setDragDropMode(QAbstractItemView::DragDrop);  // the model accepts only its own rows
    m_table->setDragDropOverwriteMode(false);
    m_table->setDropIndicatorShown(true);
    m_table->setDefaultDropAction(Qt::MoveAction);
    m_table->setItemDelegateForColumn(SequenceStepModel::ToolsColumn, new ToolsDelegate(m_table));
    m_table->setContextMenuPolicy(Qt::CustomContextMenu);
    connect(m_table, &QWidget::customContextMenuRequested, this, &StepsPanel::showContextMenu);

    auto button = [this](const char* name, auto slot) {
        auto* b = new QToolButton(this);
        b->setObjectName(QString::fromLatin1(name));
        b->setToolButtonStyle(Qt::ToolButtonTextOnly);
        connect(b, &QToolButton::clicked, this, slot);
        return b;
    };
    m_group = button("groupStepsButton", [this] { m_model->groupIdenticalSteps(); });
    m_merge = button("mergeStepsButton", [this] { m_model->mergeSteps(selectedRows()); });
    m_split = button("splitStepButton", [this] {
        const std::vector<std::size_t> rows = selectedRows();
        if (rows.size() == 1)
            m_model->splitStep(rows.front());
    });
    m_reset = button("resetStepsButton", [this] { m_model->resetArrangement(); });
    m_tools = new QToolButton(this);
    m_tools->setObjectName(QStringLiteral("availableToolsButton"));
    m_tools->setPopupMode(QToolButton::InstantPopup);
    m_tools->setMenu(new QMenu(m_tools));
    connect(m_tools->menu(), &QMenu::aboutToShow, this, &StepsPanel::fillAvailableTools);
    m_refusal = new QLabel(this);
    m_refusal->setObjectName(QStringLiteral("stepsRefusal"));
    m_refusal->setWordWrap(true);
    m_refusal->setStyleSheet(QStringLiteral("color: #b3261e"));
    m_refusal->hide();
    connect(m_model, &SequenceStepModel::editRefused, this, &StepsPanel::editRefused);
    connect(m_table->selectionModel(), &QItemSelectionModel::selectionChanged, this, &StepsPanel::updateButtons);

    m_placeholder = newPanelPlaceholder(this);
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("stepsSummary"));
    auto* page = new QWidget(this);
    auto* pageLayout = new QVBoxLayout(page);
    pageLayout->setContentsMargins(0, 0, 0, 0);
    pageLayout->setSpacing(4);
    auto* buttons = new QHBoxLayout;
    buttons->setSpacing(4);
    buttons->addWidget(m_group);
    buttons->addWidget(m_merge);
    buttons->addWidget(m_split);
    buttons->addWidget(m_reset);
    buttons->addStretch();
    buttons->addWidget(m_tools);
    pageLayout->addWidget(m_summary);
    pageLayout->addLayout(buttons);
    pageLayout->addWidget(m_table);
    pageLayout->addWidget(m_refusal);
    m_stack = new QStackedWidget(this);
    m_stack->addWidget(m_placeholder);
    m_stack->addWidget(page);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_stack);

    connect(m_model, &QAbstractItemModel::modelReset, this, &StepsPanel::sequenceChanged);
    connect(m_model, &QAbstractItemModel::modelReset, this, [this] {
        m_refusal->hide();  // an edit went through (or the sequence changed): the last refusal is old news
        m_selection->highlight({});
    });
    connect(project, &model::Project::changed, this, [this](const model::ProjectChange& change) {
        if (change.what & (model::ModelChanged | model::BlockingChanged))
            sequenceChanged();  // the placeholder says what is missing
    });
    retranslateUi();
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
    const model::AuthoredSequence& authored = m_model->sequence();
    QString summary = tr("%n step(s)", nullptr, int(authored.steps.size()));
    if (authored.steps.size() != plan.steps.size())
        summary += tr(" (%n planned)", nullptr, int(plan.steps.size()));
    if (!plan.remaining.empty())
        summary += tr(", %n part(s) stay", nullptr, int(plan.remaining.size()));
    if (!plan.stuck.empty())
        summary +=
            tr(", <span style='color:#b3261e'>%n stuck</span> (see Diagnostics)", nullptr, int(plan.stuck.size()));
    if (!authored.problems.empty())
        summary += QStringLiteral("<br><span style='color:#b3261e'>%1</span>")
                       .arg(tr("The arrangement no longer fits the plan: %1")
                                .arg(model::describeProblem(d.assembly, authored.problems.front()).toHtmlEscaped()));
    m_summary->setText(summary);
    m_stack->setCurrentIndex(1);
    updateButtons();
}

std::vector<std::size_t> StepsPanel::selectedRows() const
{
    std::vector<std::size_t> rows;
    for (const QModelIndex& row : m_table->selectionModel()->selectedRows())
        rows.push_back(std::size_t(row.row()));
    std::sort(rows.begin(), rows.end());
    return rows;
}

void StepsPanel::updateButtons()
{
    const std::vector<std::size_t> rows = selectedRows();
    const model::AuthoredSequence& authored = m_model->sequence();
    m_merge->setEnabled(rows.size() >= 2);
    m_split->setEnabled(rows.size() == 1 && rows.front() < authored.steps.size() &&
                        authored.steps[rows.front()].grouped());
    m_reset->setEnabled(!m_project->data().stepEdits.empty());
    m_group->setEnabled(!authored.steps.empty());
}

void StepsPanel::showContextMenu(const QPoint& position)
{
    const QModelIndex index = m_table->indexAt(position);
    if (!index.isValid())
        return;
    if (!m_table->selectionModel()->isRowSelected(index.row(), {}))
        m_table->selectRow(index.row());
    const auto row = std::size_t(index.row());
    QMenu menu(this);
    menu.addAction(m_merge->text(), this, [this] { m_model->mergeSteps(selectedRows()); })
        ->setEnabled(m_merge->isEnabled());
    menu.addAction(m_split->text(), this, [this, row] { m_model->splitStep(row); })->setEnabled(m_split->isEnabled());
    menu.addSeparator();
    QMenu* tools = menu.addMenu(tr("Tools and Actions"));
    const std::vector<model::ToolUse> uses = m_model->toolUses(row);
    for (model::StepTool tool : model::kStepTools) {
        const auto use =
            std::find_if(uses.begin(), uses.end(), [&](const model::ToolUse& u) { return u.tool == tool; });
        QAction* action = tools->addAction(QIcon(toolIcon(tool, 32)), model::stepToolName(tool));
        action->setCheckable(true);
        action->setChecked(use != uses.end());
        connect(action, &QAction::toggled, this, [this, row, tool](bool on) {
            QString size;
            if (on && model::takesSize(tool)) {
                bool ok = false;
                size = QInputDialog::getText(this, model::stepToolName(tool), tr("Size (e.g. 4 mm):"),
                                             QLineEdit::Normal, QString(), &ok);
                if (!ok)
                    return;
            }
            m_model->setTool(row, tool, on, size.trimmed());
        });
    }
    addCalloutMenu(menu, row);
    addDisplayMenu(menu, row);
    if (!m_contextActions.isEmpty()) {
        menu.addSeparator();
        menu.addActions(m_contextActions);
    }
    menu.exec(m_table->viewport()->mapToGlobal(position));
}

void StepsPanel::addCalloutMenu(QMenu& menu, std::size_t row)
{
    const model::StepKey key = m_model->sequence().steps[row].key;
    const std::vector<model::Callout> callouts = model::stepViewOf(m_project->data(), key).callouts;
    QMenu* sub = menu.addMenu(tr("Callouts"));
    sub->setEnabled(!callouts.empty());
    const model::Assembly& assembly = m_project->assembly();
    for (std::size_t i = 0; i < callouts.size(); ++i) {
        const model::Callout& callout = callouts[i];
        const QString part = callout.part < assembly.parts.size() ? assembly.parts[callout.part].name : QString();
        QMenu* one = sub->addMenu(tr("“%1” on %2").arg(callout.text, part));
        one->addAction(tr("Edit Text…"), this, [this, key, i, text = callout.text] {
            bool ok = false;
            const QString edited =
                QInputDialog::getText(this, tr("Edit Callout"), tr("Label:"), QLineEdit::Normal, text, &ok);
            if (ok && !edited.trimmed().isEmpty())
                model::editCallout(m_project, key, i, edited.trimmed());
        });
        one->addAction(tr("Delete"), this, [this, key, i] { model::removeCallout(m_project, key, i); });
    }
}

void StepsPanel::addDisplayMenu(QMenu& menu, std::size_t row)
{
    const model::StepKey key = m_model->sequence().steps[row].key;
    const model::ProjectData& projectData = m_project->data();
    const model::StepDisplay display = model::stepDisplayOf(projectData, key);
    const bool own = model::stepViewOf(projectData, key).display.has_value();
    QMenu* sub = menu.addMenu(tr("Step Display"));
    auto set = [this, key, display](auto change) {
        model::StepDisplay changed = display;
        change(changed);
        model::setStepDisplay(m_project, key, changed);
    };
    QAction* highlight = sub->addAction(tr("Highlight Moving Parts"));
    highlight->setCheckable(true);
    highlight->setChecked(display.highlightMoving);
    connect(highlight, &QAction::toggled, this,
            [set](bool on) { set([on](model::StepDisplay& d) { d.highlightMoving = on; }); });
    sub->addSection(tr("Parts that stay"));
    const std::pair<model::ContextDisplay, QString> contexts[] = {{model::ContextDisplay::Normal, tr("Normal")},
                                                                  {model::ContextDisplay::Faded, tr("Faded")},
                                                                  {model::ContextDisplay::Hidden, tr("Hidden")}};
    for (const auto& [context, text] : contexts) {
        QAction* action = sub->addAction(
            text, this, [set, context] { set([context](model::StepDisplay& d) { d.context = context; }); });
        action->setCheckable(true);
        action->setChecked(display.context == context);
    }
    sub->addAction(tr("Fade Amount…"), this, [this, set, display] {
        bool ok = false;
        const int percent = QInputDialog::getInt(
            this, tr("Fade Amount"), tr("Opacity of faded parts (%):"), int(std::lround(100 * display.fadedOpacity)),
            int(100 * model::kMinFadedOpacity), int(100 * model::kMaxFadedOpacity), 1, &ok);
        if (ok)
            set([percent](model::StepDisplay& d) { d.fadedOpacity = percent / 100.0; });
    });
    sub->addSection(tr("Parts already removed"));
    const std::pair<model::RemovedDisplay, QString> removed[] = {{model::RemovedDisplay::Hidden, tr("Hidden")},
                                                                 {model::RemovedDisplay::Ghosted, tr("Ghosted")}};
    for (const auto& [how, text] : removed) {
        QAction* action =
            sub->addAction(text, this, [set, how] { set([how](model::StepDisplay& d) { d.removed = how; }); });
        action->setCheckable(true);
        action->setChecked(display.removed == how);
    }
    sub->addSeparator();
    sub->addAction(tr("Use for Every Step"), this, [this, key, display] {
        m_project->undoStack()->beginMacro(model::undoText("Use Step Display for Every Step"));
        m_project->undoStack()->push(new model::SetDefaultStepDisplayCommand(m_project, display));
        model::setStepDisplay(m_project, key, std::nullopt);
        m_project->undoStack()->endMacro();
    });
    sub->addAction(tr("Use the Default"), this, [this, key] { model::setStepDisplay(m_project, key, std::nullopt); })
        ->setEnabled(own);
}

void StepsPanel::fillAvailableTools()
{
    QMenu* menu = m_tools->menu();
    menu->clear();
    const std::vector<model::StepTool>& unavailable = m_project->data().unavailableTools;
    for (model::StepTool tool : model::kStepTools) {
        if (!model::isHandTool(tool))
            continue;
        QAction* action = menu->addAction(QIcon(toolIcon(tool, 32)), model::stepToolName(tool));
        action->setCheckable(true);
        action->setChecked(!std::binary_search(unavailable.begin(), unavailable.end(), tool));
        connect(action, &QAction::toggled, this, [this, tool](bool on) { m_model->setToolAvailable(tool, on); });
    }
}

void StepsPanel::editRefused(const QString& reason, const std::vector<std::uint32_t>& parts)
{
    m_refusal->setText(reason);
    m_refusal->show();
    m_selection->highlight(parts);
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
        index ? m_model->sequence().stepOfPresented(m_current->presentation().step(*index).planStep) : std::nullopt;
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
    if (m_current && !m_followingStep && rows.empty())
        m_current->setIndex(std::nullopt);  // no step chosen: the viewport shows the model again
    if (m_current && !m_followingStep && rows.size() == 1)
        m_current->setIndex(m_current->presentation().stepOfPlanStep(
            m_model->sequence().steps[std::size_t(rows.front().row())].presented));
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
    m_group->setText(tr("Group Identical"));
    m_group->setToolTip(tr("Show steps that repeat one constellation with the same motion as one step"));
    m_merge->setText(tr("Merge"));
    m_merge->setToolTip(tr("Show the selected steps as one step"));
    m_split->setText(tr("Split"));
    m_split->setToolTip(tr("Show each motion of the selected step as a step of its own"));
    m_reset->setText(tr("Reset"));
    m_reset->setToolTip(tr("Back to the computed steps and order"));
    m_tools->setText(tr("Tools at Hand"));
    m_tools->setToolTip(
        tr("Uncheck a hand tool that is not at hand: the steps that need it are planned without their motion"));
    m_table->viewport()->update();
    sequenceChanged();  // the placeholder and the summary
}

}  // namespace unbolt::views
