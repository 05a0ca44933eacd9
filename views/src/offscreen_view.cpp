// The offscreen 3D view (see offscreen_view.h).
#include "unbolt/views/offscreen_view.h"

#include <QPainter>

#include <QCoreApplication>
#include <QOpenGLFramebufferObject>

namespace unbolt::views {

OffscreenView::OffscreenView(model::Project* project, PartSelection* selection) : m_view(project, selection)
{
    m_context.setFormat(viewSurfaceFormat());
    m_surface.setFormat(m_context.format());
    m_surface.create();
    if (!m_context.create() || !m_context.makeCurrent(&m_surface)) {
        m_error =
            QCoreApplication::translate("unbolt::views::OffscreenView", "Could not create an OpenGL 3.3 context.");
        return;
    }
    const QSurfaceFormat actual = m_context.format();
    if (actual.majorVersion() * 10 + actual.minorVersion() < 33) {
        m_error = QCoreApplication::translate("unbolt::views::OffscreenView",
                                              "OpenGL 3.3 is needed, the driver offers %1.%2.")
                      .arg(actual.majorVersion())
                      .arg(actual.minorVersion());
        m_context.doneCurrent();
        return;
    }
    m_view.setSurface(this);
    m_valid = m_view.initializeGL(&m_error);
    m_context.doneCurrent();
}

OffscreenView::~OffscreenView()
{
    if (m_context.makeCurrent(&m_surface)) {
        m_view.releaseGL();
        m_framebuffer.reset();
        m_context.doneCurrent();
    }
}

unsigned OffscreenView::makeContextCurrent()
{
    m_context.makeCurrent(&m_surface);
    return m_framebuffer ? m_framebuffer->handle() : 0;
}

void OffscreenView::doneContextCurrent()
{
    m_context.doneCurrent();
}

QImage OffscreenView::renderImage(QSize size)
{
    if (!m_valid || size.isEmpty())
        return {};
    m_context.makeCurrent(&m_surface);
    if (!m_framebuffer || m_framebuffer->size() != size) {
        QOpenGLFramebufferObjectFormat format;
        format.setAttachment(QOpenGLFramebufferObject::CombinedDepthStencil);
        format.setSamples(4);
        m_framebuffer = std::make_unique<QOpenGLFramebufferObject>(size, format);
    }
    m_view.resize(size, 1.0);
    m_view.paintGL(m_framebuffer->handle());
    // toImage resolves the multisampled buffer and flips GL's bottom-up rows to QImage's.
    QImage image = m_framebuffer->toImage();
    m_context.doneCurrent();
    image = image.convertToFormat(QImage::Format_RGB32);
    QPainter painter(&image);  // the tools' overlays, as the viewport paints them
    m_view.paintOverlays(painter);
    return image;
}

}  // namespace unbolt::views
