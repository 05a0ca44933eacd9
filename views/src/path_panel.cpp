// The Path panel: the cascaded-path tool (see path_panel.h).
#include "unbolt/views/path_panel.h"

#include "panel_placeholder.h"
#include "part_names.h"

#include "unbolt/model/constraint_commands.h"
#include "unbolt/views/assembly_view.h"
#include "unbolt/views/motion_arrows.h"
#include "unbolt/views/part_selection.h"
#include "unbolt/views/path_preview.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTableWidget>
#include <QVBoxLayout>

#include <cmath>
#include <limits>

namespace unbolt::views {
namespace {

constexpr int kFollowSteps = 1000;
// How long the infinite last segment is drawn, and the handles, in unit radii.
constexpr double kTailReach = 1.5;
constexpr double kHandleReach = 1.0;

}  // namespace

PathPanel::PathPanel(model::Project* project, PartSelection* selection, AssemblyView* view, InspectorSource inspector,
                     QWidget* parent)
    : QWidget(parent), m_project(project), m_selection(selection), m_view(view), m_inspector(std::move(inspector))
{
    m_handles = new MotionArrows(nullptr, this);
    m_preview = new PathPreview(this);
    connect(m_handles, &MotionArrows::arrowClicked, this, [this](std::size_t arrow) {
        const std::vector<Eigen::Vector3d>& points = m_handles->arrows()[arrow].points;
        addSegment((points.back() - points.front()).normalized(), 2.0 * m_radius);
    });

    m_unitLabel = newPanelPlaceholder(this);
    m_handleKind = new QComboBox(this);
    m_handleKind->addItems({QString(), QString()});
    connect(m_handleKind, &QComboBox::currentIndexChanged, this, &PathPanel::update3d);
    m_table = new QTableWidget(0, 2, this);
    m_table->setObjectName(QStringLiteral("pathSegmentTable"));
    m_table->verticalHeader()->setVisible(true);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->horizontalHeader()->setSectionResizeMode(0, QHeaderView::Stretch);
    connect(m_table, &QTableWidget::cellChanged, this, [this](int row, int column) {
        if (column != 1 || row < 0 || std::size_t(row) >= m_segments.size())
            return;
        bool ok = false;
        const double length = m_table->item(row, column)->text().toDouble(&ok);
        if (ok && length > 0)
            setSegmentLength(row, length);
        else
            fillTable();  // back to the length it had
    });
    m_infinite = new QCheckBox(this);
    m_infinite->setChecked(true);
    connect(m_infinite, &QCheckBox::toggled, this, &PathPanel::update3d);
    m_follow = new QSlider(Qt::Horizontal, this);
    m_follow->setRange(0, kFollowSteps);
    m_follow->setValue(kFollowSteps);
    connect(m_follow, &QSlider::valueChanged, this, &PathPanel::update3d);
    m_followLabel = new QLabel(this);
    m_result = new QLabel(this);
    m_result->setWordWrap(true);
    m_removeLast = new QPushButton(this);
    connect(m_removeLast, &QPushButton::clicked, this, &PathPanel::removeLastSegment);
    m_clear = new QPushButton(this);
    connect(m_clear, &QPushButton::clicked, this, &PathPanel::clearPath);
    m_designate = new QPushButton(this);
    m_designate->setObjectName(QStringLiteral("designatePathButton"));
    connect(m_designate, &QPushButton::clicked, this, &PathPanel::designatePath);

    auto* follow = new QHBoxLayout;
    follow->addWidget(m_followLabel);
    follow->addWidget(m_follow, 1);
    auto* buttons = new QHBoxLayout;
    buttons->addWidget(m_removeLast);
    buttons->addWidget(m_clear);
    buttons->addStretch(1);
    buttons->addWidget(m_designate);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(4, 4, 4, 4);
    layout->setSpacing(4);
    layout->addWidget(m_unitLabel);
    layout->addWidget(m_handleKind);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_infinite);
    layout->addLayout(follow);
    layout->addWidget(m_result);
    layout->addLayout(buttons);

    connect(m_selection, &PartSelection::selectionChanged, this, &PathPanel::selectionChanged);
    connect(m_project, &model::Project::changed, this, [this](const model::ProjectChange& change) {
        if (change.what & (model::ModelChanged | model::BlockingChanged | model::PartitionsChanged))
            selectionChanged();
    });
    retranslateUi();
    selectionChanged();
}

void PathPanel::changeEvent(QEvent* event)
{
    if (event->type() == QEvent::LanguageChange)
        retranslateUi();
    QWidget::changeEvent(event);
}

void PathPanel::setActive(bool active)
{
    if (active == m_active)
        return;
    m_active = active;
    if (m_view && active) {
        m_view->addOverlay(m_preview);
        m_view->addOverlay(m_handles);
    } else if (m_view) {
        m_view->removeOverlay(m_handles);
        m_view->removeOverlay(m_preview);
        m_view->setPreviewOffset({}, Eigen::Vector3d::Zero());
    }
    selectionChanged();
}

void PathPanel::retranslateUi()
{
    m_handleKind->setItemText(0, tr("Directions: world axes"));
    m_handleKind->setItemText(1, tr("Directions: the part's principal axes"));
    m_table->setHorizontalHeaderLabels({tr("Direction"), tr("Length")});
    m_infinite->setText(tr("Last segment continues to &infinity"));
    m_followLabel->setText(tr("Follow:"));
    m_removeLast->setText(tr("Remove &Last"));
    m_clear->setText(tr("C&lear"));
    m_designate->setText(tr("&Designate Path"));
    selectionChanged();
}

void PathPanel::selectionChanged()
{
    const model::ProjectData& projectData = m_project->data();
    std::vector<std::uint32_t> unit = model::selectedUnit(projectData, m_selection->selected());
    if (unit != m_unit) {
        m_unit = std::move(unit);
        m_segments.clear();
    }
    m_present = model::presentWhenRemoved(projectData, m_unit);
    gpu::BoundingBox box;
    for (std::uint32_t p : m_unit)
        box.extend(model::worldBoundingBox(projectData.assembly, projectData.assembly.parts[p]));
    m_centre = box.isEmpty() ? Eigen::Vector3d(Eigen::Vector3d::Zero()) : Eigen::Vector3d(0.5 * (box.min + box.max));
    m_radius = box.isEmpty() ? 1.0 : std::max(0.5 * (box.max - box.min).norm(), 1e-6);
    const model::MotionInspector* inspector =
        m_active && !m_unit.empty() && projectData.blocking ? m_inspector() : nullptr;
    m_axes = inspector ? inspector->axes(m_unit) : gpu::MotionAxes{};
    if (!projectData.blocking)
        m_unitLabel->setText(tr("Preprocess the model to draw removal paths."));
    else if (m_unit.empty())
        m_unitLabel->setText(tr("Select one part or one fused partition, then click directions in the view."));
    else {
        m_unitLabel->setText(tr("Path of %1: click a blue direction in the view to add a segment.")
                                 .arg(partNames(projectData.assembly, m_unit)));
    }
    fillTable();
}

void PathPanel::fillTable()
{
    {
        const QSignalBlocker blocker(m_table);
        m_table->setRowCount(int(m_segments.size()));
        for (std::size_t i = 0; i < m_segments.size(); ++i) {
            auto* direction = new QTableWidgetItem(directionName(m_segments[i].direction));
            direction->setFlags(direction->flags() & ~Qt::ItemIsEditable);
            m_table->setItem(int(i), 0, direction);
            m_table->setItem(int(i), 1, new QTableWidgetItem(QString::number(m_segments[i].length, 'g', 4)));
        }
    }
    update3d();
}

std::vector<gpu::PathSegment> PathPanel::path() const
{
    std::vector<gpu::PathSegment> path = m_segments;
    if (!path.empty() && m_infinite->isChecked())
        path.back().length = std::numeric_limits<double>::infinity();
    return path;
}

std::vector<Eigen::Vector3d> PathPanel::drawnPoints() const
{
    std::vector<Eigen::Vector3d> points{m_centre};
    for (const gpu::PathSegment& s : path())
        points.push_back(points.back() + s.direction * (std::isinf(s.length) ? kTailReach * m_radius : s.length));
    return points;
}

Eigen::Vector3d PathPanel::pointAlong(double fraction) const
{
    // Along the path as drawn (the infinite tail its drawn length).
    const std::vector<Eigen::Vector3d> points = drawnPoints();
    double total = 0;
    for (std::size_t i = 1; i < points.size(); ++i)
        total += (points[i] - points[i - 1]).norm();
    double left = fraction * total;
    for (std::size_t i = 1; i < points.size(); ++i) {
        const double length = (points[i] - points[i - 1]).norm();
        if (left <= length && length > 0)
            return points[i - 1] + (points[i] - points[i - 1]) * (left / length);
        left -= length;
    }
    return points.back();
}

void PathPanel::update3d()
{
    m_collisions.clear();
    const std::vector<gpu::PathSegment> segments = path();
    const model::MotionInspector* inspector =
        m_active && !m_unit.empty() && !segments.empty() && m_project->data().blocking ? m_inspector() : nullptr;
    if (inspector) {
        try {
            m_collisions = inspector->pathCollisions(m_unit, segments, m_present);
        } catch (const std::exception& error) {
            m_result->setText(QString::fromUtf8(error.what()));
        }
    }
    m_collisions.resize(segments.size());
    std::vector<char> blocked;
    std::vector<std::uint32_t> hit;
    int first = -1;
    for (std::size_t i = 0; i < m_collisions.size(); ++i) {
        if (!m_collisions[i].empty() && first < 0)
            first = int(i);
        // Once the path collides the unit does not get further: the rest counts as blocked.
        blocked.push_back(first >= 0);
        hit.insert(hit.end(), m_collisions[i].begin(), m_collisions[i].end());
    }
    std::sort(hit.begin(), hit.end());
    hit.erase(std::unique(hit.begin(), hit.end()), hit.end());

    m_preview->setPath(segments.empty() ? std::vector<Eigen::Vector3d>{} : drawnPoints(), blocked,
                       !segments.empty() && m_infinite->isChecked());
    for (int row = 0; row < m_table->rowCount() && row < int(blocked.size()); ++row)
        if (QTableWidgetItem* item = m_table->item(row, 0))
            item->setForeground(
                motionArrowColour(blocked[std::size_t(row)] ? MotionArrow::State::Blocked : MotionArrow::State::Free));

    // Direction handles where the typed segments end: the next segment starts there (the
    // last one, "to infinity" or not, then ends at its typed length).
    std::vector<MotionArrow> handles;
    if (!m_unit.empty() && m_project->data().blocking) {
        Eigen::Vector3d end = m_centre;
        for (const gpu::PathSegment& s : m_segments)
            end += s.direction * s.length;
        for (int k = 0; k < 6; ++k) {
            const Eigen::Vector3d d = m_handleKind->currentIndex() == 1
                                          ? m_axes.direction(k)
                                          : Eigen::Vector3d((k % 2 ? -1.0 : 1.0) * Eigen::Vector3d::Unit(k / 2));
            MotionArrow arrow;
            arrow.state = MotionArrow::State::Handle;
            arrow.points = {end, end + d * kHandleReach * m_radius};
            arrow.label = directionName(d);
            handles.push_back(std::move(arrow));
        }
    }
    m_handles->setArrows(std::move(handles));

    if (m_view && m_active)
        m_view->setPreviewOffset(m_unit, pointAlong(m_follow->value() / double(kFollowSteps)) - m_centre);
    if (!m_unit.empty() && !segments.empty()) {
        m_result->setText(
            first < 0 ? tr("The path is free.")
                      : tr("Segment %1 collides with %2.").arg(first + 1).arg(partNames(m_project->assembly(), hit)));
        m_selection->highlight(hit);
    } else if (inspector || m_unit.empty()) {
        m_result->clear();
    }
    m_removeLast->setEnabled(!m_segments.empty());
    m_clear->setEnabled(!m_segments.empty());
    m_designate->setEnabled(!m_unit.empty() && !m_segments.empty());
}

void PathPanel::addSegment(const Eigen::Vector3d& direction, double length)
{
    if (m_unit.empty() || direction.norm() < 1e-9 || !(length > 0))
        return;
    m_segments.push_back({direction.normalized(), length});
    m_follow->setValue(kFollowSteps);
    fillTable();
}

void PathPanel::setSegmentLength(int segment, double length)
{
    if (segment < 0 || std::size_t(segment) >= m_segments.size() || !(length > 0))
        return;
    m_segments[std::size_t(segment)].length = length;
    fillTable();
}

void PathPanel::removeLastSegment()
{
    if (!m_segments.empty())
        m_segments.pop_back();
    fillTable();
}

void PathPanel::clearPath()
{
    m_segments.clear();
    fillTable();
}

void PathPanel::setEndsAtInfinity(bool on)
{
    m_infinite->setChecked(on);
}

bool PathPanel::designatePath()
{
    if (m_unit.empty() || m_segments.empty())
        return false;
    model::DesignatedMotion designated;
    designated.parts = m_unit;
    designated.motion = model::customPath(path());
    m_project->undoStack()->push(new model::DesignateMotionCommand(m_project, std::move(designated)));
    return true;
}

}  // namespace unbolt::views
