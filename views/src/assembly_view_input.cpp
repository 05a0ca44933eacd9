// The mouse tools of the 3D view: orbit, pan, zoom toward the pointer, hover, click and box
// selection (see assembly_view.h for the bindings).
#include "unbolt/views/assembly_view.h"

#include "unbolt/views/part_selection.h"
#include "unbolt/views/viewport_overlay.h"

#include <QMouseEvent>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>

namespace unbolt::views {
namespace {

// Below this many pixels of movement a press and release is a click, not a drag.
constexpr int kClickSlop = 4;
constexpr double kOrbitRadiansPerPixel = 0.008;
// One wheel notch (120 units) zooms by this factor.
constexpr double kZoomPerNotch = 0.85;

std::vector<std::uint32_t> unionOf(std::vector<std::uint32_t> a, const std::vector<std::uint32_t>& b)
{
    a.insert(a.end(), b.begin(), b.end());
    return a;  // PartSelection::select sorts and removes duplicates
}

}  // namespace

void AssemblyView::mousePress(QMouseEvent* event)
{
    if (m_drag != Drag::None)
        return;
    m_pressPosition = m_lastPosition = event->position().toPoint();
    m_pressModifiers = event->modifiers();
    m_dragButton = event->button();
    if (m_dragButton == Qt::LeftButton || m_dragButton == Qt::RightButton || m_dragButton == Qt::MiddleButton)
        m_drag = Drag::Pending;
    event->accept();
}

void AssemblyView::mouseMove(QMouseEvent* event)
{
    const QPoint position = event->position().toPoint();
    const QPoint delta = position - m_lastPosition;
    m_lastPosition = position;
    if (m_drag == Drag::Pending && (position - m_pressPosition).manhattanLength() >= kClickSlop) {
        if (m_dragButton != Qt::LeftButton)
            m_drag = Drag::Pan;
        else if (m_tool == Tool::BoxSelect || (m_pressModifiers & Qt::ShiftModifier))
            m_drag = Drag::Box;
        else
            m_drag = Drag::Orbit;
        if (m_selection && m_drag != Drag::Box)
            m_selection->setHovered(std::nullopt);
    }
    switch (m_drag) {
    case Drag::Orbit:
        m_camera.orbit(-delta.x() * kOrbitRadiansPerPixel, -delta.y() * kOrbitRadiansPerPixel);
        emit repaintNeeded();
        break;
    case Drag::Pan:
        m_camera.pan(QPointF(delta));
        emit repaintNeeded();
        break;
    case Drag::Box:
        emit repaintNeeded();
        break;
    case Drag::None: {
        // The overlay under the pointer takes it from the parts, the last added first.
        ViewportOverlay* taken = nullptr;
        for (auto it = m_overlays.rbegin(); it != m_overlays.rend() && !taken; ++it)
            if ((*it)->hover(QPointF(position), m_camera))
                taken = *it;
        if (m_hoveredOverlay && m_hoveredOverlay != taken)
            m_hoveredOverlay->leave();
        m_hoveredOverlay = taken;
        if (m_selection)
            m_selection->setHovered(taken ? std::nullopt : partAt(position));
        break;
    }
    case Drag::Pending:
        break;
    }
    event->accept();
}

void AssemblyView::mouseRelease(QMouseEvent* event)
{
    if (event->button() != m_dragButton)
        return;
    if (m_drag == Drag::Pending && m_dragButton == Qt::LeftButton)
        finishClick(event);
    else if (m_drag == Drag::Pending && m_dragButton == Qt::RightButton) {
        const QPoint pixel = event->position().toPoint();
        const std::optional<std::uint32_t> part = partAt(pixel);
        emit contextMenuRequested(pixel, part ? int(*part) : -1);
    } else if (m_drag == Drag::Box)
        finishBox(event);
    m_drag = Drag::None;
    m_dragButton = Qt::NoButton;
    emit repaintNeeded();
    event->accept();
}

void AssemblyView::finishClick(QMouseEvent* event)
{
    for (auto it = m_overlays.rbegin(); it != m_overlays.rend(); ++it)
        if ((*it)->click(event->position(), m_camera))
            return;
    if (!m_selection)
        return;
    const std::optional<std::uint32_t> part = partAt(event->position().toPoint());
    const bool toggle = event->modifiers() & Qt::ControlModifier;
    if (part && toggle)
        m_selection->toggle(*part);
    else if (part)
        m_selection->select({*part});
    else if (!toggle)
        m_selection->clear();
}

void AssemblyView::finishBox(QMouseEvent* event)
{
    if (!m_selection)
        return;
    const QRect box = QRect(m_pressPosition, event->position().toPoint()).normalized();
    const std::vector<std::uint32_t> parts = partsIn(box);
    if (event->modifiers() & Qt::ControlModifier)
        m_selection->select(unionOf(m_selection->selected(), parts));
    else
        m_selection->select(parts);
}

void AssemblyView::wheel(QWheelEvent* event)
{
    const double notches = event->angleDelta().y() / 120.0;
    if (notches != 0) {
        m_camera.zoomAt(std::pow(kZoomPerNotch, notches), event->position());
        emit repaintNeeded();
    }
    event->accept();
}

void AssemblyView::zoomSteps(double notches)
{
    m_camera.zoomAt(std::pow(kZoomPerNotch, notches), QPointF(m_size.width() / 2.0, m_size.height() / 2.0));
    emit repaintNeeded();
}

void AssemblyView::pointerLeft()
{
    if (m_hoveredOverlay) {
        m_hoveredOverlay->leave();
        m_hoveredOverlay = nullptr;
    }
    if (m_selection && m_drag == Drag::None)
        m_selection->setHovered(std::nullopt);
}

std::optional<QRect> AssemblyView::rubberBand() const
{
    if (m_drag != Drag::Box)
        return std::nullopt;
    return QRect(m_pressPosition, m_lastPosition).normalized();
}

}  // namespace unbolt::views
