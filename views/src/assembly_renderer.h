// The GL side of the viewport: per-geometry vertex and index buffers (uploaded once per model),
// the instance buffers (uploaded only when the render list changes them), the shader programs,
// the drawing passes and the id buffer for picking. Every call needs the context current.
#pragma once

#include "gl_context.h"
#include "unbolt/views/camera.h"
#include "unbolt/views/render_list.h"

#include <QOpenGLShaderProgram>
#include <QRect>

#include <memory>
#include <vector>

namespace unbolt::views {

class AssemblyRenderer {
public:
    AssemblyRenderer();
    ~AssemblyRenderer();
    AssemblyRenderer(const AssemblyRenderer&) = delete;
    AssemblyRenderer& operator=(const AssemblyRenderer&) = delete;

    // Compiles the shaders; false (with `error`) when the context cannot run them.
    bool initialize(QString* error);
    bool isInitialized() const { return m_initialized; }
    // Frees every GL object (before the context goes away).
    void release();
    // The assembly was replaced: its geometry buffers are rebuilt on the next draw or pick.
    void invalidateGeometry() { m_geometryValid = false; }

    // Draws the frame into `framebuffer` (device pixels `pixels`).
    void draw(const model::Assembly& assembly, const RenderList& list, const Camera& camera, GLuint framebuffer,
              QSize pixels);
    // The id buffer values (part index + 1, 0 for background) in `rect` (device pixels, origin
    // top left); the id buffer is redrawn only when camera, size or instances changed.
    std::vector<std::uint32_t> pickIds(const model::Assembly& assembly, const RenderList& list, const Camera& camera,
                                       QSize pixels, const QRect& rect, GLuint restoreFramebuffer);

    const FrameStatistics& lastFrame() const { return m_statistics; }
    // White behind the model instead of the viewport's gradient (pictures for print).
    void setPaperBackground(bool paper) { m_paperBackground = paper; }
    // How opaque faded parts are drawn, 0 … 1.
    void setFadedOpacity(float opacity) { m_fadedOpacity = opacity; }
    float fadedOpacity() const { return m_fadedOpacity; }

private:
    struct GeometryBuffers {
        GLuint vertexArray = 0;
        GLuint vertexBuffer = 0;
        GLuint indexBuffer = 0;  // triangle indices, then edge indices
        GLsizei triangleIndices = 0;
        GLsizei edgeIndices = 0;
    };
    enum class Primitives { Triangles, Edges };

    void prepare(const model::Assembly& assembly, const RenderList& list);
    void uploadGeometry(const model::Assembly& assembly);
    void releaseGeometry();
    void uploadInstances(const RenderList& list);
    void pointInstancesAt(std::uint32_t first);
    void setCameraUniforms(QOpenGLShaderProgram& program, const Camera& camera);
    void drawBatches(const std::vector<RenderBatch>& batches, Primitives primitives);
    void drawBackground();
    void renderIdBuffer(const RenderList& list, const Camera& camera, QSize pixels);

    GlContext m_context;
    bool m_initialized = false;
    std::unique_ptr<QOpenGLShaderProgram> m_fillProgram;
    std::unique_ptr<QOpenGLShaderProgram> m_edgeProgram;
    std::unique_ptr<QOpenGLShaderProgram> m_idProgram;
    std::unique_ptr<QOpenGLShaderProgram> m_backgroundProgram;
    GLuint m_emptyVertexArray = 0;
    bool m_paperBackground = false;
    float m_fadedOpacity = 0.22f;

    std::vector<GeometryBuffers> m_geometry;
    bool m_geometryValid = false;

    GLuint m_instanceBuffer = 0;
    GLuint m_stateBuffer = 0;
    std::vector<InstanceData> m_uploadedInstances;
    std::vector<std::uint32_t> m_uploadedStates;
    bool m_instancesUploaded = false;
    std::uint64_t m_instanceRevision = 0;  // counts uploads of instance (not state) data

    GLuint m_idFramebuffer = 0;
    GLuint m_idColour = 0;
    GLuint m_idDepth = 0;
    QSize m_idSize;
    bool m_idValid = false;
    Eigen::Matrix4d m_idViewProjection = Eigen::Matrix4d::Zero();
    std::uint64_t m_idInstanceRevision = 0;

    FrameStatistics m_statistics;
};

}  // namespace unbolt::views
