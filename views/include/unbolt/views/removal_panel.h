// The Removal panel: "why can't this part come out?" and the removal-action tool in one. For
// the selected unit (a part or a fused partition) it lists every candidate motion — the
// principal axes, the world axes, the dual motions that are free, the least-blocked other
// direction — with the parts that block it when the plan comes to the unit; the same motions
// are arrows in the viewport (green free, red blocked, grey excluded; hovering a red one
// highlights its blockers). Choosing a motion (a row, or a click on its arrow) and "Designate"
// makes it the unit's removal action; a typed vector is tested and designated alike; "Exclude"
// forbids a direction for every unit. Every edit is an undo command.
#pragma once

#include "unbolt/model/motion_inspection.h"
#include "unbolt/model/project.h"

#include <QWidget>

#include <functional>
#include <optional>

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QTreeWidget;

namespace unbolt::views {

class AssemblyView;
class MotionArrows;
class PartSelection;

// Where the tools get their MotionInspector: built on first use for the project's blocking
// data, null while there is none.
using InspectorSource = std::function<const model::MotionInspector*()>;

// "+X", "−Z" for a world axis, else the vector's coordinates.
QString directionName(const Eigen::Vector3d& direction);

class RemovalPanel : public QWidget {
    Q_OBJECT
public:
    RemovalPanel(model::Project* project, PartSelection* selection, AssemblyView* view, InspectorSource inspector,
                 QWidget* parent = nullptr);

    // A short name for a candidate motion ("Principal axis +2", "World −Y", "Dual: +X then +Z").
    static QString motionName(const model::Motion& motion, const gpu::MotionAxes& axes);

    QTreeWidget* motionList() const { return m_list; }
    MotionArrows* arrows() const { return m_arrows; }
    const model::UnitInspection& inspection() const { return m_inspection; }
    // The motion of row `row` of the list (its candidates in order).
    std::optional<model::Motion> motionOfRow(int row) const;

    // The edits, for the buttons and the tests: designate the chosen row's motion, designate
    // or exclude the typed vector, exclude the chosen row's direction.
    bool designateChosen();
    bool designateTyped();
    bool excludeChosen();
    bool excludeTyped();
    void setTypedVector(const Eigen::Vector3d& direction);
    // Selects a row (and its arrow) as a click on it does.
    void chooseRow(int row);
    // The tool is in use (its dock shown and current): its arrows are in the viewport and it
    // follows the selection; inactive, it computes nothing.
    void setActive(bool active);
    bool isActive() const { return m_active; }

protected:
    void changeEvent(QEvent* event) override;

private:
    void retranslateUi();
    void refresh();
    void fillList();
    void testTyped();
    void rowChosen();
    bool exclude(const Eigen::Vector3d& direction);
    bool designate(const model::Motion& motion);
    Eigen::Vector3d typedVector() const;
    QString names(const std::vector<std::uint32_t>& parts) const;
    std::vector<std::size_t> shownCandidates() const;  // candidates listed (duals only when free)

    model::Project* m_project;
    PartSelection* m_selection;
    AssemblyView* m_view;
    InspectorSource m_inspector;
    bool m_active = false;
    MotionArrows* m_arrows;
    model::UnitInspection m_inspection;
    std::vector<std::size_t> m_rows;  // candidate index per list row
    QLabel* m_unitLabel;
    QTreeWidget* m_list;
    QPushButton* m_designate;
    QPushButton* m_exclude;
    QDoubleSpinBox* m_tolerance;
    QDoubleSpinBox* m_typed[3];
    QLabel* m_typedResult;
    QPushButton* m_designateTyped;
    QPushButton* m_excludeTyped;
    QLabel* m_toleranceLabel;
    QLabel* m_typedLabel;
};

}  // namespace unbolt::views
