// The removal-action arrows over the 3D view (see motion_arrows.h).
#include "unbolt/views/motion_arrows.h"

#include "unbolt/views/part_selection.h"

#include <QFontMetrics>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace unbolt::views {
namespace {

constexpr double kPickPixels = 7.0;
// A small part's arrows would hide in its outline: the last leg is drawn at least this long.
constexpr double kShortestLegPixels = 56.0;

QPointF pixelOf(const Camera& camera, const Eigen::Vector3d& world)
{
    const Eigen::Vector3d p = camera.project(world);
    return {p.x(), p.y()};
}

// The arrow on the screen, its last leg lengthened to kShortestLegPixels where it is shorter.
std::vector<QPointF> screenPoints(const MotionArrow& arrow, const Camera& camera)
{
    std::vector<QPointF> points;
    for (const Eigen::Vector3d& p : arrow.points)
        points.push_back(pixelOf(camera, p));
    if (points.size() >= 2) {
        const QPointF leg = points.back() - points[points.size() - 2];
        const double length = std::hypot(leg.x(), leg.y());
        if (length > 1e-3 && length < kShortestLegPixels)
            points.back() = points[points.size() - 2] + leg * (kShortestLegPixels / length);
    }
    return points;
}

}  // namespace

double distanceToSegment(QPointF p, QPointF a, QPointF b)
{
    const QPointF ab = b - a;
    const double length2 = QPointF::dotProduct(ab, ab);
    const double t = length2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / length2, 0.0, 1.0) : 0.0;
    const QPointF d = p - (a + t * ab);
    return std::hypot(d.x(), d.y());
}

void drawArrow(QPainter& painter, QPointF from, QPointF to, double width)
{
    const QPointF d = to - from;
    const double length = std::hypot(d.x(), d.y());
    if (length < 1.0)
        return;
    const QPointF u = d / length;
    const QPointF n(-u.y(), u.x());
    const double head = std::min(length * 0.6, 6.0 + 3.0 * width);
    const QPointF base = to - u * head;
    QPen pen = painter.pen();
    pen.setWidthF(width);
    pen.setCapStyle(Qt::RoundCap);
    painter.setPen(pen);
    painter.drawLine(from, base);
    QPainterPath tip;
    tip.moveTo(to);
    tip.lineTo(base + n * head * 0.45);
    tip.lineTo(base - n * head * 0.45);
    tip.closeSubpath();
    painter.fillPath(tip, pen.color());
}

QColor motionArrowColour(MotionArrow::State state)
{
    switch (state) {
    case MotionArrow::State::Free:
        return QColor(40, 170, 60);
    case MotionArrow::State::Blocked:
        return QColor(215, 45, 40);
    case MotionArrow::State::Excluded:
        return QColor(140, 140, 140);
    case MotionArrow::State::Handle:
        break;
    }
    return QColor(40, 110, 220);
}

MotionArrows::MotionArrows(PartSelection* selection, QObject* parent) : ViewportOverlay(parent), m_selection(selection)
{
}

void MotionArrows::setArrows(std::vector<MotionArrow> arrows)
{
    setHovered(std::nullopt);
    m_arrows = std::move(arrows);
    m_current.reset();
    emit changed();
}

void MotionArrows::setCurrent(std::optional<std::size_t> arrow)
{
    if (arrow && *arrow >= m_arrows.size())
        arrow.reset();
    if (arrow == m_current)
        return;
    m_current = arrow;
    emit changed();
}

QPointF MotionArrows::tipPixel(std::size_t arrow, const Camera& camera) const
{
    return screenPoints(m_arrows.at(arrow), camera).back();
}

std::optional<std::size_t> MotionArrows::arrowAt(QPointF pixel, const Camera& camera) const
{
    std::optional<std::size_t> best;
    double bestDistance = kPickPixels;
    for (std::size_t i = 0; i < m_arrows.size(); ++i) {
        if (m_arrows[i].onlyWhenCurrent && i != m_current)
            continue;
        const std::vector<QPointF> points = screenPoints(m_arrows[i], camera);
        for (std::size_t j = 1; j < points.size(); ++j) {
            const double d = distanceToSegment(pixel, points[j - 1], points[j]);
            if (d <= bestDistance) {
                bestDistance = d;
                best = i;
            }
        }
    }
    return best;
}

void MotionArrows::paint(QPainter& painter, const Camera& camera) const
{
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    // The hovered and the current arrow last, so they are on top.
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < m_arrows.size(); ++i)
        if (i != m_hovered && i != m_current && !m_arrows[i].onlyWhenCurrent)
            order.push_back(i);
    for (std::optional<std::size_t> last : {m_current, m_hovered})
        if (last && (order.empty() || order.back() != *last))
            order.push_back(*last);
    for (std::size_t i : order) {
        const MotionArrow& arrow = m_arrows[i];
        if (arrow.points.size() < 2)
            continue;
        const std::vector<QPointF> points = screenPoints(arrow, camera);
        const bool emphasised = i == m_hovered || i == m_current;
        const double width = emphasised ? 4.0 : 2.5;
        QColor colour = motionArrowColour(arrow.state);
        // A dark outline keeps the arrows readable on light and dark parts.
        for (int pass = 0; pass < 2; ++pass) {
            QPen pen(pass == 0 ? QColor(20, 20, 20, 160) : colour);
            if (arrow.state == MotionArrow::State::Excluded && pass == 1)
                pen.setStyle(Qt::DashLine);
            painter.setPen(pen);
            const double w = pass == 0 ? width + 2.0 : width;
            for (std::size_t j = 1; j + 1 < points.size(); ++j) {
                QPen segmentPen = pen;
                segmentPen.setWidthF(w);
                segmentPen.setCapStyle(Qt::RoundCap);
                painter.setPen(segmentPen);
                painter.drawLine(points[j - 1], points[j]);
            }
            painter.setPen(pen);
            drawArrow(painter, points[points.size() - 2], points.back(), w);
        }
        if (i == m_hovered && !arrow.label.isEmpty()) {
            const QPointF tip = points.back();
            const QRectF text = QRectF(painter.fontMetrics().boundingRect(arrow.label)).adjusted(-4, -2, 4, 2);
            const QRectF box = text.translated(tip + QPointF(10, -10) - text.bottomLeft());
            painter.setPen(Qt::NoPen);
            painter.setBrush(QColor(255, 255, 255, 225));
            painter.drawRoundedRect(box, 3, 3);
            painter.setPen(QColor(20, 20, 20));
            painter.drawText(box, Qt::AlignCenter, arrow.label);
        }
    }
    painter.restore();
}

void MotionArrows::setHovered(std::optional<std::size_t> arrow)
{
    if (arrow == m_hovered)
        return;
    const bool highlighted = m_hovered && !m_arrows[*m_hovered].blockers.empty();
    m_hovered = arrow;
    if (m_selection) {
        if (arrow && !m_arrows[*arrow].blockers.empty())
            m_selection->highlight(m_arrows[*arrow].blockers);
        else if (highlighted)
            m_selection->highlight({});
    }
    emit hoveredChanged(arrow);
    emit changed();
}

bool MotionArrows::hover(QPointF pixel, const Camera& camera)
{
    setHovered(arrowAt(pixel, camera));
    return m_hovered.has_value();
}

bool MotionArrows::click(QPointF pixel, const Camera& camera)
{
    const std::optional<std::size_t> arrow = arrowAt(pixel, camera);
    if (!arrow)
        return false;
    emit arrowClicked(*arrow);
    return true;
}

void MotionArrows::leave()
{
    setHovered(std::nullopt);
}

}  // namespace unbolt::views
