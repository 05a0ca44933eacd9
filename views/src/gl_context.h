// A thin wrapper of the current OpenGL 3.3 core context that remembers the state the viewport
// sets (bound program, vertex array, depth, blending, culling, polygon offset), so a frame of
// many batches issues each state change once. Qt (QPainter, QOpenGLWidget) may change state
// behind it, so every frame starts with invalidate().
#pragma once

#include <QOpenGLExtraFunctions>

#include <optional>

namespace unbolt::views {

class GlContext {
public:
    // The functions of the context current now; call with a current context.
    void attach();
    QOpenGLExtraFunctions& gl() { return *m_gl; }

    // Forgets what is cached: the next request of each state issues its GL call.
    void invalidate();

    void useProgram(GLuint program);
    void bindVertexArray(GLuint vertexArray);
    void bindFramebuffer(GLuint framebuffer);
    void setDepthTest(bool on);
    void setDepthWrite(bool on);
    void setBlend(bool on);  // premultiplied-free "over": src alpha, one minus src alpha
    enum class Culling { None, BackFaces, FrontFaces };
    void setCulling(Culling culling);
    void setPolygonOffset(bool on);  // pushes filled triangles back so their edges win

private:
    void setCapability(std::optional<bool>& cached, GLenum capability, bool on);

    QOpenGLExtraFunctions* m_gl = nullptr;
    std::optional<GLuint> m_program;
    std::optional<GLuint> m_vertexArray;
    std::optional<GLuint> m_framebuffer;
    std::optional<bool> m_depthTest;
    std::optional<bool> m_depthWrite;
    std::optional<bool> m_blend;
    std::optional<Culling> m_culling;
    std::optional<bool> m_polygonOffset;
};

}  // namespace unbolt::views
