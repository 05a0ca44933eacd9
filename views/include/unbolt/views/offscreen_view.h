// The 3D view without a window: renders the same AssemblyView the viewport shows into a
// multisampled framebuffer object of an offscreen surface, for thumbnails, exported images and
// tests. Needs a QGuiApplication; create and use it on the GUI thread.
#pragma once

#include "unbolt/views/assembly_view.h"

#include <QImage>
#include <QOffscreenSurface>
#include <QOpenGLContext>

#include <memory>

class QOpenGLFramebufferObject;

namespace unbolt::views {

class OffscreenView : public ViewSurface {
public:
    OffscreenView(model::Project* project, PartSelection* selection);
    ~OffscreenView() override;

    // False when no OpenGL 3.3 core context could be made (then renderImage returns null).
    bool isValid() const { return m_valid; }
    QString errorString() const { return m_error; }
    AssemblyView& view() { return m_view; }

    // Sets the view's size to `size` and renders one frame. Picks that follow use that size.
    QImage renderImage(QSize size);

    unsigned makeContextCurrent() override;
    void doneContextCurrent() override;

private:
    QOpenGLContext m_context;
    QOffscreenSurface m_surface;
    std::unique_ptr<QOpenGLFramebufferObject> m_framebuffer;
    AssemblyView m_view;
    bool m_valid = false;
    QString m_error;
};

}  // namespace unbolt::views
