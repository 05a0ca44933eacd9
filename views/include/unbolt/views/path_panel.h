// The Path panel: draws a cascaded removal path for the selected unit. Click a direction
// handle in the viewport (the world axes or the unit's principal axes, at the path's current
// end) to add a segment, type the lengths in the table, let the last segment go to infinity;
// the unit follows the path in the viewport (the slider moves it along), and the segments that
// run into parts turn red with those parts highlighted. "Designate Path" makes it the unit's
// removal action (an undo command).
#pragma once

#include "unbolt/views/removal_panel.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QTableWidget;

namespace unbolt::views {

class AssemblyView;
class MotionArrows;
class PartSelection;
class PathPreview;

class PathPanel : public QWidget {
    Q_OBJECT
public:
    PathPanel(model::Project* project, PartSelection* selection, AssemblyView* view, InspectorSource inspector,
              QWidget* parent = nullptr);

    QTableWidget* segmentTable() const { return m_table; }
    MotionArrows* handles() const { return m_handles; }
    PathPreview* preview() const { return m_preview; }
    QSlider* followSlider() const { return m_follow; }

    // The path as drawn (the last segment infinite when "to infinity" is on).
    std::vector<gpu::PathSegment> path() const;
    // Per segment, the parts it runs into (empty vectors: free).
    const std::vector<std::vector<std::uint32_t>>& collisions() const { return m_collisions; }
    const std::vector<std::uint32_t>& unit() const { return m_unit; }

    void addSegment(const Eigen::Vector3d& direction, double length);
    void setSegmentLength(int segment, double length);
    void removeLastSegment();
    void clearPath();
    void setEndsAtInfinity(bool on);
    bool designatePath();
    // As RemovalPanel::setActive: the path, its handles and the moved unit are in the viewport.
    void setActive(bool active);
    bool isActive() const { return m_active; }

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void selectionChanged();
    void fillTable();
    void update3d();  // collisions, preview, handles, the unit's offset
    Eigen::Vector3d pointAlong(double fraction) const;
    std::vector<Eigen::Vector3d> drawnPoints() const;

    model::Project* m_project;
    PartSelection* m_selection;
    AssemblyView* m_view;
    InspectorSource m_inspector;
    bool m_active = false;
    MotionArrows* m_handles;
    PathPreview* m_preview;
    std::vector<std::uint32_t> m_unit;
    std::vector<char> m_present;
    Eigen::Vector3d m_centre = Eigen::Vector3d::Zero();
    double m_radius = 1;
    gpu::MotionAxes m_axes;
    std::vector<gpu::PathSegment> m_segments;  // finite lengths as typed
    std::vector<std::vector<std::uint32_t>> m_collisions;

    QLabel* m_unitLabel;
    QComboBox* m_handleKind;
    QTableWidget* m_table;
    QCheckBox* m_infinite;
    QSlider* m_follow;
    QLabel* m_followLabel;
    QLabel* m_result;
    QPushButton* m_removeLast;
    QPushButton* m_clear;
    QPushButton* m_designate;
};

}  // namespace unbolt::views
