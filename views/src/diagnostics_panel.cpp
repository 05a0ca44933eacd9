// The Diagnostics panel (see diagnostics_panel.h).
#include "unbolt/views/diagnostics_panel.h"

#include "panel_placeholder.h"
#include "part_names.h"

#include "unbolt/model/constraint_commands.h"
#include "unbolt/model/planner_note_text.h"
#include "unbolt/views/part_selection.h"

#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QMessageBox>
#include <QStackedWidget>
#include <QStyledItemDelegate>
#include <QToolButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <map>

namespace unbolt::views {
namespace {

constexpr int kWrapRole = Qt::UserRole + 1;  // true on a spanned row whose text wraps (a planner note)

// Wraps the text of the rows marked with kWrapRole at the columns' width, so that a long note
// reads in full, and lays the rows out again when that width changes (the tree's own word
// wrap would not know a spanned row's width).
class WrappingDelegate : public QStyledItemDelegate {
public:
    explicit WrappingDelegate(QTreeWidget* tree) : QStyledItemDelegate(tree), m_tree(tree)
    {
        // Queued: a scroll bar that comes or goes with the new heights resizes the sections again.
        connect(tree->header(), &QHeaderView::sectionResized, tree, &QTreeWidget::doItemsLayout, Qt::QueuedConnection);
    }

    QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override
    {
        if (!index.data(kWrapRole).toBool())
            return QStyledItemDelegate::sizeHint(option, index);
        QStyleOptionViewItem wrapped = option;
        wrapped.rect = QRect(0, 0, std::max(1, textWidth(index)), 1);
        return QStyledItemDelegate::sizeHint(wrapped, index);
    }

protected:
    void initStyleOption(QStyleOptionViewItem* option, const QModelIndex& index) const override
    {
        QStyledItemDelegate::initStyleOption(option, index);
        if (index.data(kWrapRole).toBool())
            option->features |= QStyleOptionViewItem::WrapText;
    }

private:
    // A spanned row is as wide as the header (wider than the viewport when the panel is
    // narrower than its columns); its text, less the indentation of its depth (the root is
    // decorated).
    int textWidth(const QModelIndex& index) const
    {
        int depth = 1;
        for (QModelIndex up = index.parent(); up.isValid(); up = up.parent())
            ++depth;
        return m_tree->header()->length() - depth * m_tree->indentation();
    }

    QTreeWidget* m_tree;
};

}  // namespace

DiagnosticsPanel::DiagnosticsPanel(model::Project* project, PartSelection* selection, QWidget* parent)
    : QWidget(parent), m_project(project), m_selection(selection)
{
    m_tree = new QTreeWidget(this);
    m_tree->setObjectName(QStringLiteral("diagnosticsTree"));
    m_tree->setColumnCount(3);
    m_tree->setHeaderLabels({tr("Problem"), tr("Details"), QString()});  // see retranslateUi()
    m_tree->setRootIsDecorated(true);
    m_tree->setUniformRowHeights(false);
    m_tree->setSelectionMode(QAbstractItemView::SingleSelection);
    m_tree->setWordWrap(false);
    QHeaderView* header = m_tree->header();
    header->setStretchLastSection(false);
    header->setSectionResizeMode(0, QHeaderView::Interactive);
    header->setSectionResizeMode(1, QHeaderView::Stretch);
    header->setSectionResizeMode(2, QHeaderView::ResizeToContents);
    header->resizeSection(0, 220);
    m_tree->setItemDelegate(new WrappingDelegate(m_tree));
    m_tree->setVerticalScrollMode(QAbstractItemView::ScrollPerPixel);  // a wrapped note may be taller than the view
    // Double-click is the keyboard-free "Select".
    connect(m_tree, &QTreeWidget::itemDoubleClicked, this, [this](QTreeWidgetItem* item) {
        std::vector<std::uint32_t> parts;
        for (const QVariant& p : item->data(0, Qt::UserRole).toList())
            parts.push_back(p.toUInt());
        if (!parts.empty())
            m_selection->select(std::move(parts));
    });

    m_placeholder = newPanelPlaceholder(this);
    m_stack = new QStackedWidget(this);
    m_stack->addWidget(m_placeholder);
    m_stack->addWidget(m_tree);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->addWidget(m_stack);

    connect(project, &model::Project::changed, this, [this](const model::ProjectChange& change) {
        if (change.what &
            (model::ModelChanged | model::BlockingChanged | model::SequenceChanged | model::PartNamesChanged))
            rebuild();
    });
    rebuild();
}

void DiagnosticsPanel::setPlanError(const QString& error)
{
    m_planError = error;
    rebuild();
}

QString DiagnosticsPanel::names(const std::vector<std::uint32_t>& parts) const
{
    return partNames(m_project->assembly(), parts);
}

QTreeWidgetItem* DiagnosticsPanel::addSection(const QString& title, int count)
{
    auto* item = new QTreeWidgetItem(m_tree, {QStringLiteral("%1 (%2)").arg(title).arg(count)});
    QFont font = item->font(0);
    font.setBold(true);
    item->setFont(0, font);
    item->setFirstColumnSpanned(true);  // a heading: no details, no buttons
    item->setExpanded(true);
    return item;
}

QTreeWidgetItem* DiagnosticsPanel::addEntry(QTreeWidgetItem* section, const QString& what, const QString& details,
                                            const std::vector<std::uint32_t>& parts, bool fuseButton)
{
    auto* item = new QTreeWidgetItem(section, {what, details});
    item->setToolTip(0, what);
    item->setToolTip(1, details);
    QVariantList list;
    for (std::uint32_t p : parts)
        list.append(p);
    item->setData(0, Qt::UserRole, list);
    // A message without details or parts (import warnings, planner notes) reads across the row.
    if (details.isEmpty() && parts.empty())
        item->setFirstColumnSpanned(true);
    if (parts.empty())
        return item;
    auto* buttons = new QWidget;
    auto* row = new QHBoxLayout(buttons);
    row->setContentsMargins(0, 0, 4, 0);
    row->setSpacing(2);
    auto* select = new QToolButton(buttons);
    select->setText(tr("Select"));
    connect(select, &QToolButton::clicked, this, [this, parts] { m_selection->select(parts); });
    row->addWidget(select);
    if (fuseButton) {
        auto* fuse = new QToolButton(buttons);
        fuse->setObjectName(QStringLiteral("fuseInterlockingButton"));
        fuse->setText(tr("Fuse These"));
        fuse->setToolTip(tr("Fuse the group into one partition: it then moves as one"));
        connect(fuse, &QToolButton::clicked, this, [this, parts] {
            const QString problem = m_project->partitionProblem(parts);
            if (!problem.isEmpty()) {
                QMessageBox::information(this, tr("Cannot Fuse"), problem);
                return;
            }
            m_project->undoStack()->push(new model::FusePartsCommand(
                m_project, {tr("Interlocking %1").arg(m_project->data().partitions.size() + 1), parts}));
        });
        row->addWidget(fuse);
    }
    m_tree->setItemWidget(item, 2, buttons);
    return item;
}

QString DiagnosticsPanel::noteTitle(model::NoteKind kind)
{
    switch (kind) {
    case model::NoteKind::FusedOnlyBroad:
        return tr("Fused group without samples");
    case model::NoteKind::FusedCannotMove:
        return tr("Fused group cannot move");
    case model::NoteKind::TargetIsBase:
        return tr("Target is the base part");
    case model::NoteKind::InseparablePairs:
        return tr("Inseparable pairs");
    case model::NoteKind::Other:
        break;
    }
    return QString();
}

// A note that names parts: a row with its kind, the parts and "Select", the whole sentence
// beneath it across the panel (wrapped), and a row with "Select" for each inseparable pair.
void DiagnosticsPanel::addNote(QTreeWidgetItem* section, const model::PlannerNote& note)
{
    const model::Assembly& assembly = m_project->assembly();
    auto addSentence = [&](QTreeWidgetItem* parent) {
        addEntry(parent, model::plannerNoteText(note, assembly), QString(), {})->setData(0, kWrapRole, true);
    };
    if (note.parts.empty()) {
        addSentence(section);
        return;
    }
    QTreeWidgetItem* item = addEntry(section, noteTitle(note.kind), names(note.parts), note.parts);
    addSentence(item);
    for (const model::InseparablePair& pair : note.pairs) {
        std::vector<std::uint32_t> both = pair.first;
        both.insert(both.end(), pair.second.begin(), pair.second.end());
        addEntry(item, model::pairNames(pair, assembly), tr("no sampled motion separates them, even alone"), both);
    }
    item->setExpanded(true);
}

void DiagnosticsPanel::rebuild()
{
    m_tree->clear();
    const model::ProjectData& d = m_project->data();
    if (d.assembly.parts.empty()) {
        m_placeholder->setText(tr("No model yet."));
        m_stack->setCurrentIndex(0);
        return;
    }
    if (!m_planError.isEmpty()) {
        QTreeWidgetItem* s = addSection(tr("Planning failed"), 1);
        addEntry(s, tr("The constraints do not fit"), m_planError, {});
    }
    if (d.sequence && !d.sequence->stuck.empty()) {
        QTreeWidgetItem* s = addSection(tr("Stuck targets"), int(d.sequence->stuck.size()));
        for (const model::StuckUnit& u : d.sequence->stuck) {
            const QString why =
                u.reason == model::StuckReason::WouldLeaveFloating
                    ? tr("free, but would leave parts floating")
                    : tr("blocked by %1").arg(u.blockedBy.empty() ? tr("nothing stored") : names(u.blockedBy));
            std::vector<std::uint32_t> both = u.parts;
            both.insert(both.end(), u.blockedBy.begin(), u.blockedBy.end());
            addEntry(s, names(u.parts), why, both);
        }
    }
    if (d.sequence && d.sequence->interlocking) {
        const model::InterlockingGroup& g = *d.sequence->interlocking;
        QTreeWidgetItem* s = addSection(tr("Smallest interlocking group"), 1);
        addEntry(s, names(g.parts),
                 g.verified ? tr("no sampled motion separates them") : tr("they block each other in a cycle"), g.parts,
                 true);
    }
    if (d.blocking && !d.blocking->overlaps.empty()) {
        QTreeWidgetItem* s = addSection(tr("Overlapping pairs"), int(d.blocking->overlaps.size()));
        for (const gpu::OverlapReport& o : d.blocking->overlaps)
            addEntry(
                s, names({o.a, o.b}),
                tr("overlap by %1 %2: every direction reads blocked").arg(o.depth, 0, 'g', 3).arg(d.assembly.units),
                {o.a, o.b});
    }
    if (d.blocking) {
        // Reports are per geometry: name the parts that use each.
        std::map<std::uint32_t, std::vector<std::uint32_t>> partsOf;
        for (std::uint32_t p = 0; p < d.assembly.parts.size(); ++p)
            partsOf[std::uint32_t(d.assembly.parts[p].geometry)].push_back(p);
        std::vector<const gpu::GeometryReport*> problems;
        for (const gpu::GeometryReport& r : d.blocking->geometryReports)
            if (r.thin || r.status != gpu::ErosionStatus::Eroded)
                problems.push_back(&r);
        if (!problems.empty()) {
            QTreeWidgetItem* s = addSection(tr("Thin or un-eroded parts"), int(problems.size()));
            for (const gpu::GeometryReport* r : problems) {
                const QString why =
                    r->thin
                        ? tr("thinner than 2ε = %1 %2").arg(2 * d.blocking->epsilon, 0, 'g', 3).arg(d.assembly.units)
                        : QString::fromStdString(r->problem.empty() ? std::string("not eroded") : r->problem);
                addEntry(s, names(partsOf[r->geometry]), why, partsOf[r->geometry]);
            }
        }
    }
    if (!d.assembly.dropped.empty()) {
        QTreeWidgetItem* s = addSection(tr("Dropped at import"), int(d.assembly.dropped.size()));
        for (const model::DroppedPart& p : d.assembly.dropped)
            addEntry(s, p.nodePath, p.reason, {});
    }
    if (!d.assembly.warnings.isEmpty()) {
        QTreeWidgetItem* s = addSection(tr("Import warnings"), int(d.assembly.warnings.size()));
        for (const QString& w : d.assembly.warnings)
            addEntry(s, w, QString(), {});
    }
    if (d.sequence && !d.sequence->notes.empty()) {
        QTreeWidgetItem* s = addSection(tr("Planner notes"), int(d.sequence->notes.size()));
        for (const model::PlannerNote& n : d.sequence->notes)
            addNote(s, n);
    }
    if (m_tree->topLevelItemCount() == 0) {
        m_placeholder->setText(!d.blocking   ? tr("Nothing found at import.\nPreprocess the model to check for "
                                                    "overlaps and stuck parts.")
                               : !d.sequence ? tr("No problems found so far; planning…")
                                             : tr("No problems: every target can be reached, no parts overlap."));
        m_stack->setCurrentIndex(0);
        return;
    }
    m_stack->setCurrentIndex(1);
}

void DiagnosticsPanel::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void DiagnosticsPanel::retranslateUi()
{
    m_tree->setHeaderLabels({tr("Problem"), tr("Details"), QString()});
    rebuild();  // every entry's text
}

}  // namespace unbolt::views
