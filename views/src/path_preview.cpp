// The cascaded path over the 3D view (see path_preview.h).
#include "unbolt/views/path_preview.h"

#include "unbolt/views/motion_arrows.h"

#include <QPainter>

namespace unbolt::views {

void PathPreview::setPath(std::vector<Eigen::Vector3d> points, std::vector<char> blocked, bool endsAtInfinity)
{
    m_points = std::move(points);
    m_blocked = std::move(blocked);
    m_blocked.resize(m_points.empty() ? 0 : m_points.size() - 1, 0);
    m_endsAtInfinity = endsAtInfinity;
    emit changed();
}

void PathPreview::paint(QPainter& painter, const Camera& camera) const
{
    if (m_points.size() < 2)
        return;
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    auto pixel = [&](const Eigen::Vector3d& world) {
        const Eigen::Vector3d p = camera.project(world);
        return QPointF(p.x(), p.y());
    };
    for (std::size_t i = 0; i + 1 < m_points.size(); ++i) {
        const QColor colour = motionArrowColour(m_blocked[i] ? MotionArrow::State::Blocked : MotionArrow::State::Free);
        const bool last = i + 2 == m_points.size();
        for (int pass = 0; pass < 2; ++pass) {
            QPen pen(pass == 0 ? QColor(20, 20, 20, 160) : colour);
            pen.setWidthF(pass == 0 ? 5.0 : 3.0);
            pen.setCapStyle(Qt::RoundCap);
            if (last && m_endsAtInfinity && pass == 1)
                pen.setStyle(Qt::DashLine);
            painter.setPen(pen);
            if (last && m_endsAtInfinity)
                drawArrow(painter, pixel(m_points[i]), pixel(m_points[i + 1]), pen.widthF());
            else
                painter.drawLine(pixel(m_points[i]), pixel(m_points[i + 1]));
        }
    }
    // Corners, and a ring where the first collision starts.
    painter.setPen(QPen(QColor(20, 20, 20), 1.5));
    for (std::size_t i = 0; i + 1 < m_points.size(); ++i) {
        const bool collides = m_blocked[i] && (i == 0 || !m_blocked[i - 1]);
        painter.setBrush(collides ? motionArrowColour(MotionArrow::State::Blocked) : QColor(250, 250, 250));
        const double r = collides ? 7.0 : 4.0;
        painter.drawEllipse(pixel(m_points[i]), r, r);
    }
    painter.restore();
}

}  // namespace unbolt::views
