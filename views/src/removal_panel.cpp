// The Removal panel: candidate motions with their blockers, arrows in the viewport, designate
// and exclude (see removal_panel.h).
#include "unbolt/views/removal_panel.h"

#include "panel_placeholder.h"
#include "part_names.h"

#include "unbolt/model/constraint_commands.h"
#include "unbolt/views/assembly_view.h"
#include "unbolt/views/motion_arrows.h"
#include "unbolt/views/part_selection.h"

#include <QDoubleSpinBox>
#include <QEvent>
#include <QGridLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QTreeWidget>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace unbolt::views {
namespace {

// How far an arrow reaches beyond the unit's centre, in unit radii.
constexpr double kArrowReach = 1.7;

}  // namespace

QString directionName(const Eigen::Vector3d& direction)
{
    static const char* const axes[] = {"X", "Y", "Z"};
    const Eigen::Vector3d d = direction.normalized();
    Eigen::Index k = 0;
    d.cwiseAbs().maxCoeff(&k);
    if (std::abs(d[k]) > 1.0 - 1e-6)
        return (d[k] > 0 ? QStringLiteral("+") : QStringLiteral("−")) + QLatin1String(axes[k]);
    return QStringLiteral("(%1, %2, %3)").arg(d.x(), 0, 'f', 2).arg(d.y(), 0, 'f', 2).arg(d.z(), 0, 'f', 2);
}

QString RemovalPanel::motionName(const model::Motion& motion, const gpu::MotionAxes& axes)
{
    using model::MotionSource;
    if (motion.segments.empty())
        return {};
    const Eigen::Vector3d first = motion.segments.front().direction;
    switch (motion.source) {
    case MotionSource::Principal: {
        int best = 0;
        for (int k = 1; k < 6; ++k)
            if (axes.direction(k).dot(first) > axes.direction(best).dot(first))
                best = k;
        return tr("Principal axis %1")
            .arg((best % 2 == 0 ? QStringLiteral("+") : QStringLiteral("−")) + QString::number(best / 2 + 1));
    }
    case MotionSource::WorldAxis:
        return tr("World %1").arg(directionName(first));
    case MotionSource::Dual:
        return tr("Dual: %1 then %2").arg(directionName(first), directionName(motion.segments.back().direction));
    case MotionSource::Broad:
        return tr("Direction %1").arg(directionName(first));
    case MotionSource::Designated:
    case MotionSource::Path:
        break;
    }
    return motion.segments.size() == 1 ? tr("Vector %1").arg(directionName(first))
                                       : tr("Path of %1 segments").arg(motion.segments.size());
}

RemovalPanel::RemovalPanel(model::Project* project, PartSelection* selection, AssemblyView* view,
                           InspectorSource inspector, QWidget* parent)
    : QWidget(parent), m_project(project), m_selection(selection), m_view(view), m_inspector(std::move(inspector))
{
    m_arrows = new MotionArrows(selection, this);
    connect(m_arrows, &MotionArrows::arrowClicked, this, [this](std::size_t arrow) {
        // Arrows follow the list's rows one to one.
        chooseRow(int(arrow));
    });

    m_unitLabel = newPanelPlaceholder(this);
    m_list = new QTreeWidget(this);
    m_list->setObjectName(QStringLiteral("removalMotionList"));
    m_list->setColumnCount(2);
    m_list->setRootIsDecorated(false);
    m_list->setUniformRowHeights(true);
    m_list->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
    m_list->header()->setStretchLastSection(true);
    connect(m_list, &QTreeWidget::currentItemChanged, this, &RemovalPanel::rowChosen);
    connect(m_list, &QTreeWidget::itemActivated, this, [this] { designateChosen(); });

    m_designate = new QPushButton(this);
    m_designate->setObjectName(QStringLiteral("designateMotionButton"));
    connect(m_designate, &QPushButton::clicked, this, &RemovalPanel::designateChosen);
    m_exclude = new QPushButton(this);
    m_exclude->setObjectName(QStringLiteral("excludeDirectionButton"));
    connect(m_exclude, &QPushButton::clicked, this, &RemovalPanel::excludeChosen);
    m_tolerance = new QDoubleSpinBox(this);
    m_tolerance->setRange(0.0, 45.0);
    m_tolerance->setValue(5.0);
    m_tolerance->setSuffix(QStringLiteral("°"));
    m_toleranceLabel = new QLabel(this);

    m_typedLabel = new QLabel(this);
    auto* typedRow = new QHBoxLayout;
    typedRow->addWidget(m_typedLabel);
    for (int k = 0; k < 3; ++k) {
        m_typed[k] = new QDoubleSpinBox(this);
        m_typed[k]->setRange(-1000.0, 1000.0);
        m_typed[k]->setDecimals(3);
        m_typed[k]->setPrefix(QLatin1String(k == 0 ? "x " : k == 1 ? "y " : "z "));
        connect(m_typed[k], &QDoubleSpinBox::valueChanged, this, &RemovalPanel::testTyped);
        typedRow->addWidget(m_typed[k], 1);
    }
    m_typedResult = new QLabel(this);
    m_typedResult->setWordWrap(true);
    m_designateTyped = new QPushButton(this);
    m_designateTyped->setObjectName(QStringLiteral("designateTypedButton"));
    connect(m_designateTyped, &QPushButton::clicked, this, &RemovalPanel::designateTyped);
    m_excludeTyped = new QPushButton(this);
    connect(m_excludeTyped, &QPushButton::clicked, this, &RemovalPanel::excludeTyped);
    m_typed[1]->setValue(1.0);  // up, along y, until the user types another

    auto* buttons = new QGridLayout;
    buttons->addWidget(m_designate, 0, 0);
    buttons->addWidget(m_exclude, 0, 1);
    buttons->addWidget(m_toleranceLabel, 0, 2, Qt::AlignRight);
    buttons->addWidget(m_tolerance, 0, 3);
    auto* typedButtons = new QHBoxLayout;
    typedButtons->addWidget(m_typedResult, 1);
    typedButtons->addWidget(m_designateTyped);
    typedButtons->addWidget(m_excludeTyped);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->setSpacing(4);
    layout->addWidget(m_unitLabel);
    layout->addWidget(m_list, 1);
    layout->addLayout(buttons);
    layout->addLayout(typedRow);
    layout->addLayout(typedButtons);

    connect(m_selection, &PartSelection::selectionChanged, this, &RemovalPanel::refresh);
    connect(m_project, &model::Project::changed, this, [this](const model::ProjectChange& change) {
        using namespace model;
        if (change.what & (ModelChanged | BlockingChanged | SequenceChanged | ConstraintsChanged | PartitionsChanged |
                           PlanningSettingsChanged | PartNamesChanged))
            refresh();
    });
    retranslateUi();
    refresh();
}

void RemovalPanel::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void RemovalPanel::setActive(bool active)
{
    if (active == m_active)
        return;
    m_active = active;
    if (m_view && active)
        m_view->addOverlay(m_arrows);
    else if (m_view)
        m_view->removeOverlay(m_arrows);
    refresh();
}

void RemovalPanel::retranslateUi()
{
    m_list->setHeaderLabels({tr("Motion"), tr("Blocked by")});
    m_designate->setText(tr("&Designate"));
    m_designate->setToolTip(tr("Make the chosen motion the unit's removal action"));
    m_exclude->setText(tr("E&xclude Direction"));
    m_exclude->setToolTip(tr("Never use the chosen motion's direction, for any part (e.g. no tool from below)"));
    m_toleranceLabel->setText(tr("within"));
    m_typedLabel->setText(tr("Vector:"));
    m_designateTyped->setText(tr("Designate &Vector"));
    m_excludeTyped->setText(tr("Exclude V&ector"));
    refresh();
}

QString RemovalPanel::names(const std::vector<std::uint32_t>& parts) const
{
    return partNames(m_project->assembly(), parts);
}

std::vector<std::size_t> RemovalPanel::shownCandidates() const
{
    std::vector<std::size_t> rows;
    for (std::size_t i = 0; i < m_inspection.candidates.size(); ++i) {
        const model::CandidateMotion& c = m_inspection.candidates[i];
        // Dual motions are offered where they are feasible; the blocked ones are many and alike.
        if (c.motion.source != model::MotionSource::Dual || c.feasible())
            rows.push_back(i);
    }
    return rows;
}

void RemovalPanel::refresh()
{
    m_inspection = {};
    const model::ProjectData& projectData = m_project->data();
    const std::vector<std::uint32_t> unit = model::selectedUnit(projectData, m_selection->selected());
    const model::MotionInspector* inspector =
        m_active && !unit.empty() && projectData.blocking ? m_inspector() : nullptr;
    if (!projectData.blocking)
        m_unitLabel->setText(tr("Preprocess the model to see how its parts come out."));
    else if (unit.empty())
        m_unitLabel->setText(tr("Select one part or one fused partition to see its removal motions."));
    else {
        const std::vector<char> present = model::presentWhenRemoved(projectData, unit);
        const auto removed = std::count(present.begin(), present.end(), 0);
        m_unitLabel->setText(tr("%1: blockers among the parts present when the plan removes it (%n removed before).",
                                nullptr, int(removed))
                                 .arg(names(unit)));
    }
    if (inspector) {
        try {
            m_inspection = inspector->inspect(projectData, unit);
        } catch (const std::exception& error) {
            m_unitLabel->setText(tr("The motions could not be computed: %1").arg(QString::fromUtf8(error.what())));
            m_inspection = {};
        }
    }
    fillList();
    testTyped();
}

void RemovalPanel::fillList()
{
    const QSignalBlocker blocker(m_list);
    m_list->clear();
    m_rows = shownCandidates();
    std::vector<MotionArrow> arrows;
    const model::ProjectData& projectData = m_project->data();
    const double reach = std::max(m_inspection.radius, 1e-6) * kArrowReach;
    for (std::size_t row : m_rows) {
        const model::CandidateMotion& c = m_inspection.candidates[row];
        bool excluded = false;
        for (const model::ExcludedDirection& e : projectData.constraints.excluded)
            for (const gpu::PathSegment& s : c.motion.segments)
                excluded = excluded || (e.enabled && e.excludes(s.direction));
        MotionArrow arrow;
        arrow.state = excluded       ? MotionArrow::State::Excluded
                      : c.feasible() ? MotionArrow::State::Free
                                     : MotionArrow::State::Blocked;
        arrow.blockers = c.blockers;
        arrow.label = motionName(c.motion, m_inspection.axes);
        arrow.onlyWhenCurrent = c.motion.source == model::MotionSource::Dual;  // many, and bent: on demand
        arrow.points.push_back(m_inspection.centre);
        for (std::size_t s = 0; s < c.motion.segments.size(); ++s) {
            const gpu::PathSegment& segment = c.motion.segments[s];
            const double length = std::isinf(segment.length) ? reach : std::min(segment.length, reach);
            arrow.points.push_back(arrow.points.back() + segment.direction * length);
        }
        const QString blockedBy = excluded ? tr("excluded direction") : c.feasible() ? tr("free") : names(c.blockers);
        auto* item = new QTreeWidgetItem(m_list, {arrow.label, blockedBy});
        item->setForeground(0, motionArrowColour(arrow.state));
        item->setToolTip(1, blockedBy);
        arrows.push_back(std::move(arrow));
    }
    m_arrows->setArrows(std::move(arrows));
    m_designate->setEnabled(false);
    m_exclude->setEnabled(false);
}

std::optional<model::Motion> RemovalPanel::motionOfRow(int row) const
{
    if (row < 0 || std::size_t(row) >= m_rows.size())
        return std::nullopt;
    return m_inspection.candidates[m_rows[std::size_t(row)]].motion;
}

void RemovalPanel::chooseRow(int row)
{
    if (row >= 0 && row < m_list->topLevelItemCount())
        m_list->setCurrentItem(m_list->topLevelItem(row));
}

void RemovalPanel::rowChosen()
{
    const int row = m_list->currentItem() ? m_list->indexOfTopLevelItem(m_list->currentItem()) : -1;
    m_arrows->setCurrent(row < 0 ? std::nullopt : std::optional<std::size_t>(std::size_t(row)));
    m_designate->setEnabled(row >= 0);
    m_exclude->setEnabled(row >= 0);
    if (row >= 0)
        m_selection->highlight(m_inspection.candidates[m_rows[std::size_t(row)]].blockers);
}

bool RemovalPanel::designate(const model::Motion& motion)
{
    if (m_inspection.unit.empty())
        return false;
    model::DesignatedMotion designated;
    designated.parts = m_inspection.unit;
    designated.motion = motion;
    m_project->undoStack()->push(new model::DesignateMotionCommand(m_project, std::move(designated)));
    return true;
}

bool RemovalPanel::exclude(const Eigen::Vector3d& direction)
{
    if (direction.norm() < 1e-9)
        return false;
    model::ExcludedDirection excluded;
    excluded.direction = direction.normalized();
    excluded.tolerance = m_tolerance->value() * M_PI / 180.0;
    m_project->undoStack()->push(new model::ExcludeDirectionCommand(m_project, excluded));
    return true;
}

bool RemovalPanel::designateChosen()
{
    const int row = m_list->currentItem() ? m_list->indexOfTopLevelItem(m_list->currentItem()) : -1;
    const std::optional<model::Motion> motion = motionOfRow(row);
    return motion && designate(*motion);
}

bool RemovalPanel::excludeChosen()
{
    const int row = m_list->currentItem() ? m_list->indexOfTopLevelItem(m_list->currentItem()) : -1;
    const std::optional<model::Motion> motion = motionOfRow(row);
    return motion && exclude(motion->segments.front().direction);
}

Eigen::Vector3d RemovalPanel::typedVector() const
{
    return {m_typed[0]->value(), m_typed[1]->value(), m_typed[2]->value()};
}

void RemovalPanel::setTypedVector(const Eigen::Vector3d& direction)
{
    for (int k = 0; k < 3; ++k) {
        const QSignalBlocker blocker(m_typed[k]);
        m_typed[k]->setValue(direction[k]);
    }
    testTyped();
}

void RemovalPanel::testTyped()
{
    const Eigen::Vector3d v = typedVector();
    const bool usable = !m_inspection.unit.empty() && v.norm() > 1e-9;
    m_designateTyped->setEnabled(usable);
    m_excludeTyped->setEnabled(v.norm() > 1e-9);
    if (!usable) {
        m_typedResult->clear();
        return;
    }
    const model::MotionInspector* inspector = m_active ? m_inspector() : nullptr;
    if (!inspector)
        return;
    try {
        const std::vector<std::uint32_t> blockers =
            inspector->blockers(m_inspection.unit, model::customTranslation(v), m_inspection.present);
        m_typedResult->setText(blockers.empty() ? tr("%1 is free.").arg(directionName(v))
                                                : tr("%1 is blocked by %2.").arg(directionName(v), names(blockers)));
    } catch (const std::exception& error) {
        m_typedResult->setText(QString::fromUtf8(error.what()));
    }
}

bool RemovalPanel::designateTyped()
{
    const Eigen::Vector3d v = typedVector();
    return v.norm() > 1e-9 && designate(model::customTranslation(v));
}

bool RemovalPanel::excludeTyped()
{
    return exclude(typedVector());
}

}  // namespace unbolt::views
