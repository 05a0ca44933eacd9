// The sequence views' canvas (see sequence_canvas.h).
#include "unbolt/views/sequence_canvas.h"

#include <QMouseEvent>
#include <QPainter>

namespace unbolt::views {

SequenceCanvas::SequenceCanvas(model::Project* project, QWidget* parent) : QWidget(parent), m_renderer(project)
{
    setMinimumSize(160, 120);
    setMouseTracking(true);
    connect(&m_renderer.view(), &AssemblyView::repaintNeeded, this, &SequenceCanvas::viewChanged);
    connect(&m_renderer.selection(), &PartSelection::selectionChanged, this, &SequenceCanvas::clicked);
}

void SequenceCanvas::setPicture(SequencePicture picture)
{
    m_picture = std::move(picture);
    viewChanged();
}

void SequenceCanvas::frame(const gpu::BoundingBox& bounds)
{
    m_framed = bounds.isEmpty() ? m_picture.bounds : bounds;
    m_renderer.view().resize(size());
    m_renderer.frame(m_framed);
    viewChanged();
}

QImage SequenceCanvas::renderPicture(QSize size)
{
    const QSize own = this->size();
    if (size.isEmpty())
        size = own;
    m_rendering = true;
    QImage image = m_renderer.render(m_picture, size);
    m_renderer.view().resize(own);
    m_rendering = false;
    return image;
}

void SequenceCanvas::viewChanged()
{
    if (m_rendering)
        return;
    m_dirty = true;
    update();
}

void SequenceCanvas::clicked()
{
    const std::vector<std::uint32_t> selected = m_renderer.selection().selected();
    if (selected.empty())
        return;
    m_renderer.selection().clear();
    emit partClicked(selected.front());
}

void SequenceCanvas::paintEvent(QPaintEvent*)
{
    if (m_dirty || m_image.size() != size()) {
        m_rendering = true;
        m_image = m_renderer.render(m_picture, size());
        m_rendering = false;
        m_dirty = false;
    }
    QPainter painter(this);
    if (m_image.isNull()) {
        painter.fillRect(rect(), palette().window());
        painter.drawText(rect(), Qt::AlignCenter, m_renderer.offscreen().errorString());
        return;
    }
    painter.drawImage(0, 0, m_image);
}

void SequenceCanvas::resizeEvent(QResizeEvent* event)
{
    m_renderer.view().resize(size());
    if (!m_framed.isEmpty())
        m_renderer.frame(m_framed);  // the new shape needs another distance to show it all
    QWidget::resizeEvent(event);
}

void SequenceCanvas::mousePressEvent(QMouseEvent* event)
{
    m_renderer.view().mousePress(event);
}

void SequenceCanvas::mouseMoveEvent(QMouseEvent* event)
{
    m_renderer.view().mouseMove(event);
}

void SequenceCanvas::mouseReleaseEvent(QMouseEvent* event)
{
    m_renderer.view().mouseRelease(event);
}

void SequenceCanvas::wheelEvent(QWheelEvent* event)
{
    m_renderer.view().wheel(event);
}

void SequenceCanvas::leaveEvent(QEvent* event)
{
    m_renderer.view().pointerLeft();
    QWidget::leaveEvent(event);
}

}  // namespace unbolt::views
