// The viewport's cached GL state (see gl_context.h).
#include "gl_context.h"

#include <QOpenGLContext>

namespace unbolt::views {

void GlContext::attach()
{
    m_gl = QOpenGLContext::currentContext()->extraFunctions();
    invalidate();
}

void GlContext::invalidate()
{
    m_program.reset();
    m_vertexArray.reset();
    m_framebuffer.reset();
    m_depthTest.reset();
    m_depthWrite.reset();
    m_blend.reset();
    m_culling.reset();
    m_polygonOffset.reset();
}

void GlContext::useProgram(GLuint program)
{
    if (m_program == program)
        return;
    m_gl->glUseProgram(program);
    m_program = program;
}

void GlContext::bindVertexArray(GLuint vertexArray)
{
    if (m_vertexArray == vertexArray)
        return;
    m_gl->glBindVertexArray(vertexArray);
    m_vertexArray = vertexArray;
}

void GlContext::bindFramebuffer(GLuint framebuffer)
{
    if (m_framebuffer == framebuffer)
        return;
    m_gl->glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
    m_framebuffer = framebuffer;
}

void GlContext::setCapability(std::optional<bool>& cached, GLenum capability, bool on)
{
    if (cached == on)
        return;
    if (on)
        m_gl->glEnable(capability);
    else
        m_gl->glDisable(capability);
    cached = on;
}

void GlContext::setDepthTest(bool on)
{
    setCapability(m_depthTest, GL_DEPTH_TEST, on);
}

void GlContext::setDepthWrite(bool on)
{
    if (m_depthWrite == on)
        return;
    m_gl->glDepthMask(on ? GL_TRUE : GL_FALSE);
    m_depthWrite = on;
}

void GlContext::setBlend(bool on)
{
    if (m_blend != on && on)
        m_gl->glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ONE, GL_ONE_MINUS_SRC_ALPHA);
    setCapability(m_blend, GL_BLEND, on);
}

void GlContext::setCulling(Culling culling)
{
    if (m_culling == culling)
        return;
    if (culling == Culling::None) {
        m_gl->glDisable(GL_CULL_FACE);
    } else {
        m_gl->glEnable(GL_CULL_FACE);
        m_gl->glCullFace(culling == Culling::BackFaces ? GL_BACK : GL_FRONT);
    }
    m_culling = culling;
}

void GlContext::setPolygonOffset(bool on)
{
    if (m_polygonOffset != on && on)
        m_gl->glPolygonOffset(1.0f, 1.0f);
    setCapability(m_polygonOffset, GL_POLYGON_OFFSET_FILL, on);
}

}  // namespace unbolt::views
