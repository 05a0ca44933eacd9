// The widget every sequence view draws in: shows the SequencePicture it is given, rendered by a
// SequenceRenderer (the shared offscreen view), and passes the mouse to that view, so the user
// orbits, pans and zooms as in the viewport; a click on a part reports it (partClicked) instead
// of selecting it.
#pragma once

#include "unbolt/views/sequence_picture.h"

#include <QWidget>

namespace unbolt::views {

class SequenceCanvas : public QWidget {
    Q_OBJECT
public:
    explicit SequenceCanvas(model::Project* project, QWidget* parent = nullptr);

    SequenceRenderer& renderer() { return m_renderer; }
    const SequencePicture& picture() const { return m_picture; }
    void setPicture(SequencePicture picture);
    // Frames `bounds` with the current orientation (the picture's bounds when empty), again
    // whenever the canvas is resized.
    void frame(const gpu::BoundingBox& bounds = {});
    // The picture as the canvas shows it, at `size` (its own size when empty): for screenshots,
    // print and tests.
    QImage renderPicture(QSize size = {});

    QSize sizeHint() const override { return {480, 360}; }

signals:
    void partClicked(std::uint32_t part);

protected:
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    void viewChanged();
    void clicked();

    SequenceRenderer m_renderer;
    SequencePicture m_picture;
    QImage m_image;
    gpu::BoundingBox m_framed;
    bool m_dirty = true;
    bool m_rendering = false;  // the renderer's own staging asks for repaints: not another frame
};

}  // namespace unbolt::views
