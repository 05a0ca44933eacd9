// What a tool draws over the 3D view and how it takes the pointer: arrows of the removal-action
// tool, the preview of a cascaded path. The view paints its overlays after the parts, with a
// QPainter in logical pixels (on screen and offscreen alike), and offers them the pointer
// before its own tools: an overlay that takes a hover or a click keeps it from the parts.
#pragma once

#include "unbolt/views/camera.h"

#include <QObject>
#include <QPointF>

class QPainter;

namespace unbolt::views {

class ViewportOverlay : public QObject {
    Q_OBJECT
public:
    using QObject::QObject;

    virtual void paint(QPainter& painter, const Camera& camera) const = 0;
    // The pointer moved over the view with no button down; true when the overlay is under it.
    virtual bool hover(QPointF pixel, const Camera& camera)
    {
        (void)pixel, (void)camera;
        return false;
    }
    // A click (press and release in place); true when the overlay took it.
    virtual bool click(QPointF pixel, const Camera& camera)
    {
        (void)pixel, (void)camera;
        return false;
    }
    // The pointer left the view, or went where the overlay is not.
    virtual void leave() {}

signals:
    // What the overlay shows changed: the view repaints.
    void changed();
};

// Distance in pixels from `p` to the segment [a, b].
double distanceToSegment(QPointF p, QPointF a, QPointF b);
// Draws an arrow from `from` to `to` with a filled head; `width` the shaft's width in pixels.
void drawArrow(QPainter& painter, QPointF from, QPointF to, double width);

}  // namespace unbolt::views
