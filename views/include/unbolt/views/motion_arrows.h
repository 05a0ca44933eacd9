// The arrows of the removal-action and path tools, drawn over the 3D view: one per candidate
// motion from the unit's centre (a dual motion is a bent arrow), green when free, red when
// blocked, grey when an excluded direction forbids it, blue for the path tool's direction
// handles. Hovering a blocked arrow highlights its blockers (PartSelection::highlight);
// clicking an arrow says which (arrowClicked).
#pragma once

#include "unbolt/views/viewport_overlay.h"

#include <Eigen/Core>
#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace unbolt::views {

class PartSelection;

struct MotionArrow {
    enum class State { Free, Blocked, Excluded, Handle };
    std::vector<Eigen::Vector3d> points;  // world points, the first the tail, the last the tip
    State state = State::Free;
    std::vector<std::uint32_t> blockers;
    QString label;                 // shown by the hovered arrow's tip
    bool onlyWhenCurrent = false;  // drawn (and hovered) only while it is the current arrow
};

class MotionArrows : public ViewportOverlay {
    Q_OBJECT
public:
    explicit MotionArrows(PartSelection* selection, QObject* parent = nullptr);

    void setArrows(std::vector<MotionArrow> arrows);
    const std::vector<MotionArrow>& arrows() const { return m_arrows; }
    std::optional<std::size_t> hovered() const { return m_hovered; }
    // Marks one arrow as the chosen one (drawn wider), e.g. the motion selected in a list.
    void setCurrent(std::optional<std::size_t> arrow);
    std::optional<std::size_t> current() const { return m_current; }
    // The arrow under `pixel` (within a few pixels of its shaft), nearest first.
    std::optional<std::size_t> arrowAt(QPointF pixel, const Camera& camera) const;
    // Where the arrow's tip is on the screen (for tests that click it).
    QPointF tipPixel(std::size_t arrow, const Camera& camera) const;

    void paint(QPainter& painter, const Camera& camera) const override;
    bool hover(QPointF pixel, const Camera& camera) override;
    bool click(QPointF pixel, const Camera& camera) override;
    void leave() override;

signals:
    void arrowClicked(std::size_t arrow);
    void hoveredChanged(std::optional<std::size_t> arrow);

private:
    void setHovered(std::optional<std::size_t> arrow);

    PartSelection* m_selection;
    std::vector<MotionArrow> m_arrows;
    std::optional<std::size_t> m_hovered;
    std::optional<std::size_t> m_current;
};

// Screen colours of the arrows' states (also used by the panels' lists).
QColor motionArrowColour(MotionArrow::State state);

}  // namespace unbolt::views
