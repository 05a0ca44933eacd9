// The cascaded path the path tool is drawing, over the 3D view: its segments from the unit's
// centre, free ones green and the first that runs into a part (and those after it) red, with
// a marker where the collision starts; the last segment "to infinity" ends in an arrow. The
// unit itself is shown moved along the path by AssemblyView::setPreviewOffset.
#pragma once

#include "unbolt/views/viewport_overlay.h"

#include <Eigen/Core>

#include <vector>

namespace unbolt::views {

class PathPreview : public ViewportOverlay {
    Q_OBJECT
public:
    using ViewportOverlay::ViewportOverlay;

    // `points`: the start and the end of every segment (an infinite one drawn `tail` long);
    // `blocked[i]`: segment i runs into a part.
    void setPath(std::vector<Eigen::Vector3d> points, std::vector<char> blocked, bool endsAtInfinity);
    void clear() { setPath({}, {}, false); }
    const std::vector<Eigen::Vector3d>& points() const { return m_points; }

    void paint(QPainter& painter, const Camera& camera) const override;

private:
    std::vector<Eigen::Vector3d> m_points;
    std::vector<char> m_blocked;
    bool m_endsAtInfinity = false;
};

}  // namespace unbolt::views
