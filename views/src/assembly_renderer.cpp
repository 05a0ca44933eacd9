// The viewport's GL buffers, passes and id buffer (see assembly_renderer.h).
#include "assembly_renderer.h"

#include "unbolt/views/render_mesh.h"

#include <QMatrix4x4>
#include <QVector2D>

#include <algorithm>
#include <cstring>

namespace unbolt::views {
namespace {

// Vertex attribute locations, as part.vert declares them.
enum Attribute : GLuint {
    PositionAttribute = 0,
    NormalAttribute = 1,
    AxisXAttribute = 2,
    AxisYAttribute = 3,
    AxisZAttribute = 4,
    TranslationAttribute = 5,
    ColourAttribute = 6,
    PartAttribute = 7,
    StateAttribute = 8,
};

// Faded parts are context, not content: their edges a little stronger than their faces, so
// their outline stays readable.
constexpr float kFadedEdgeEmphasis = 0.30f / 0.22f;
constexpr float kOutlinePixels = 1.5f;  // logical pixels
// Background gradient, sRGB.
const QVector3D kBackgroundTop(0.78f, 0.82f, 0.88f);
const QVector3D kBackgroundBottom(0.97f, 0.97f, 0.98f);

QMatrix4x4 toQt(const Eigen::Matrix4d& m)
{
    QMatrix4x4 result;
    for (int row = 0; row < 4; ++row)
        for (int column = 0; column < 4; ++column)
            result(row, column) = float(m(row, column));
    return result;
}

const void* byteOffset(std::size_t bytes)
{
    return reinterpret_cast<const void*>(bytes);
}

std::unique_ptr<QOpenGLShaderProgram> buildProgram(const QString& vertex, const QString& fragment, QString* error)
{
    auto program = std::make_unique<QOpenGLShaderProgram>();
    const QString prefix = QStringLiteral(":/unbolt/shaders/");
    if (!program->addShaderFromSourceFile(QOpenGLShader::Vertex, prefix + vertex) ||
        !program->addShaderFromSourceFile(QOpenGLShader::Fragment, prefix + fragment) || !program->link()) {
        if (error)
            *error = program->log();
        return nullptr;
    }
    return program;
}

template <typename T>
bool sameContents(const std::vector<T>& a, const std::vector<T>& b)
{
    return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}

}  // namespace

AssemblyRenderer::AssemblyRenderer() = default;

AssemblyRenderer::~AssemblyRenderer() = default;

bool AssemblyRenderer::initialize(QString* error)
{
    m_context.attach();
    m_fillProgram = buildProgram(QStringLiteral("part.vert"), QStringLiteral("part_fill.frag"), error);
    m_edgeProgram = buildProgram(QStringLiteral("part.vert"), QStringLiteral("part_edge.frag"), error);
    m_idProgram = buildProgram(QStringLiteral("part.vert"), QStringLiteral("part_id.frag"), error);
    m_backgroundProgram = buildProgram(QStringLiteral("background.vert"), QStringLiteral("background.frag"), error);
    if (!m_fillProgram || !m_edgeProgram || !m_idProgram || !m_backgroundProgram)
        return false;
    QOpenGLExtraFunctions& gl = m_context.gl();
    gl.glGenVertexArrays(1, &m_emptyVertexArray);
    gl.glGenBuffers(1, &m_instanceBuffer);
    gl.glGenBuffers(1, &m_stateBuffer);
    m_initialized = true;
    return true;
}

void AssemblyRenderer::release()
{
    if (!m_initialized)
        return;
    m_context.attach();
    QOpenGLExtraFunctions& gl = m_context.gl();
    releaseGeometry();
    gl.glDeleteVertexArrays(1, &m_emptyVertexArray);
    gl.glDeleteBuffers(1, &m_instanceBuffer);
    gl.glDeleteBuffers(1, &m_stateBuffer);
    if (m_idFramebuffer) {
        gl.glDeleteFramebuffers(1, &m_idFramebuffer);
        gl.glDeleteRenderbuffers(1, &m_idColour);
        gl.glDeleteRenderbuffers(1, &m_idDepth);
    }
    m_idFramebuffer = m_idColour = m_idDepth = 0;
    m_emptyVertexArray = m_instanceBuffer = m_stateBuffer = 0;
    m_fillProgram.reset();
    m_edgeProgram.reset();
    m_idProgram.reset();
    m_backgroundProgram.reset();
    m_uploadedInstances.clear();
    m_uploadedStates.clear();
    m_instancesUploaded = false;
    m_idValid = false;
    m_initialized = false;
}

void AssemblyRenderer::releaseGeometry()
{
    QOpenGLExtraFunctions& gl = m_context.gl();
    for (GeometryBuffers& buffers : m_geometry) {
        gl.glDeleteVertexArrays(1, &buffers.vertexArray);
        gl.glDeleteBuffers(1, &buffers.vertexBuffer);
        gl.glDeleteBuffers(1, &buffers.indexBuffer);
    }
    m_geometry.clear();
    m_geometryValid = false;
    m_idValid = false;
}

void AssemblyRenderer::uploadGeometry(const model::Assembly& assembly)
{
    releaseGeometry();
    QOpenGLExtraFunctions& gl = m_context.gl();
    m_geometry.resize(assembly.geometries.size());
    for (std::size_t g = 0; g < assembly.geometries.size(); ++g) {
        const RenderMesh mesh = buildRenderMesh(assembly.geometries[g].mesh);
        GeometryBuffers& buffers = m_geometry[g];
        gl.glGenVertexArrays(1, &buffers.vertexArray);
        gl.glGenBuffers(1, &buffers.vertexBuffer);
        gl.glGenBuffers(1, &buffers.indexBuffer);
        m_context.bindVertexArray(buffers.vertexArray);

        gl.glBindBuffer(GL_ARRAY_BUFFER, buffers.vertexBuffer);
        const auto vertexBytes = GLsizeiptr(mesh.vertices.size() * sizeof(RenderVertex));
        gl.glBufferData(GL_ARRAY_BUFFER, vertexBytes, mesh.vertices.data(), GL_STATIC_DRAW);
        gl.glEnableVertexAttribArray(PositionAttribute);
        gl.glVertexAttribPointer(PositionAttribute, 3, GL_FLOAT, GL_FALSE, sizeof(RenderVertex),
                                 byteOffset(offsetof(RenderVertex, position)));
        gl.glEnableVertexAttribArray(NormalAttribute);
        gl.glVertexAttribPointer(NormalAttribute, 3, GL_FLOAT, GL_FALSE, sizeof(RenderVertex),
                                 byteOffset(offsetof(RenderVertex, normal)));

        std::vector<std::uint32_t> indices = mesh.triangles;
        indices.insert(indices.end(), mesh.edges.begin(), mesh.edges.end());
        gl.glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, buffers.indexBuffer);
        const auto indexBytes = GLsizeiptr(indices.size() * sizeof(std::uint32_t));
        gl.glBufferData(GL_ELEMENT_ARRAY_BUFFER, indexBytes, indices.data(), GL_STATIC_DRAW);
        buffers.triangleIndices = GLsizei(mesh.triangles.size());
        buffers.edgeIndices = GLsizei(mesh.edges.size());

        // The instance attributes advance once per instance; their offsets are set per batch.
        for (GLuint a = AxisXAttribute; a <= StateAttribute; ++a) {
            gl.glEnableVertexAttribArray(a);
            gl.glVertexAttribDivisor(a, 1);
        }
        m_statistics.uploadedBytes += std::size_t(vertexBytes + indexBytes);
    }
    m_context.bindVertexArray(0);
    m_geometryValid = true;
}

void AssemblyRenderer::uploadInstances(const RenderList& list)
{
    QOpenGLExtraFunctions& gl = m_context.gl();
    if (!m_instancesUploaded || !sameContents(list.instances, m_uploadedInstances)) {
        gl.glBindBuffer(GL_ARRAY_BUFFER, m_instanceBuffer);
        const auto bytes = GLsizeiptr(list.instances.size() * sizeof(InstanceData));
        gl.glBufferData(GL_ARRAY_BUFFER, bytes, list.instances.data(), GL_DYNAMIC_DRAW);
        m_uploadedInstances = list.instances;
        m_statistics.uploadedBytes += std::size_t(bytes);
        ++m_instanceRevision;
    }
    // Hover and selection touch only these four bytes an instance.
    if (!m_instancesUploaded || !sameContents(list.states, m_uploadedStates)) {
        gl.glBindBuffer(GL_ARRAY_BUFFER, m_stateBuffer);
        const auto bytes = GLsizeiptr(list.states.size() * sizeof(std::uint32_t));
        gl.glBufferData(GL_ARRAY_BUFFER, bytes, list.states.data(), GL_DYNAMIC_DRAW);
        m_uploadedStates = list.states;
        m_statistics.uploadedBytes += std::size_t(bytes);
    }
    m_instancesUploaded = true;
}

void AssemblyRenderer::prepare(const model::Assembly& assembly, const RenderList& list)
{
    m_context.invalidate();
    if (!m_geometryValid || m_geometry.size() != assembly.geometries.size())
        uploadGeometry(assembly);
    uploadInstances(list);
}

void AssemblyRenderer::pointInstancesAt(std::uint32_t first)
{
    QOpenGLExtraFunctions& gl = m_context.gl();
    const std::size_t base = std::size_t(first) * sizeof(InstanceData);
    const auto stride = GLsizei(sizeof(InstanceData));
    gl.glBindBuffer(GL_ARRAY_BUFFER, m_instanceBuffer);
    gl.glVertexAttribPointer(AxisXAttribute, 3, GL_FLOAT, GL_FALSE, stride,
                             byteOffset(base + offsetof(InstanceData, axisX)));
    gl.glVertexAttribPointer(AxisYAttribute, 3, GL_FLOAT, GL_FALSE, stride,
                             byteOffset(base + offsetof(InstanceData, axisY)));
    gl.glVertexAttribPointer(AxisZAttribute, 3, GL_FLOAT, GL_FALSE, stride,
                             byteOffset(base + offsetof(InstanceData, axisZ)));
    gl.glVertexAttribPointer(TranslationAttribute, 3, GL_FLOAT, GL_FALSE, stride,
                             byteOffset(base + offsetof(InstanceData, translation)));
    gl.glVertexAttribPointer(ColourAttribute, 4, GL_FLOAT, GL_FALSE, stride,
                             byteOffset(base + offsetof(InstanceData, colour)));
    gl.glVertexAttribIPointer(PartAttribute, 1, GL_UNSIGNED_INT, stride,
                              byteOffset(base + offsetof(InstanceData, part)));
    gl.glBindBuffer(GL_ARRAY_BUFFER, m_stateBuffer);
    gl.glVertexAttribIPointer(StateAttribute, 1, GL_UNSIGNED_INT, sizeof(std::uint32_t),
                              byteOffset(std::size_t(first) * sizeof(std::uint32_t)));
}

void AssemblyRenderer::setCameraUniforms(QOpenGLShaderProgram& program, const Camera& camera)
{
    m_context.useProgram(program.programId());
    program.setUniformValue("u_view", toQt(camera.viewMatrix()));
    program.setUniformValue("u_projection", toQt(camera.projectionMatrix()));
}

void AssemblyRenderer::drawBatches(const std::vector<RenderBatch>& batches, Primitives primitives)
{
    QOpenGLExtraFunctions& gl = m_context.gl();
    for (const RenderBatch& batch : batches) {
        if (batch.geometry < 0 || std::size_t(batch.geometry) >= m_geometry.size())
            continue;
        const GeometryBuffers& buffers = m_geometry[std::size_t(batch.geometry)];
        const bool triangles = primitives == Primitives::Triangles;
        const GLsizei count = triangles ? buffers.triangleIndices : buffers.edgeIndices;
        if (count == 0)
            continue;
        m_context.bindVertexArray(buffers.vertexArray);
        pointInstancesAt(batch.first);
        const std::size_t offset = triangles ? 0 : std::size_t(buffers.triangleIndices) * sizeof(std::uint32_t);
        gl.glDrawElementsInstanced(triangles ? GL_TRIANGLES : GL_LINES, count, GL_UNSIGNED_INT, byteOffset(offset),
                                   GLsizei(batch.count));
        ++m_statistics.drawCalls;
        if (triangles)
            m_statistics.triangles += std::size_t(count / 3) * batch.count;
    }
}

void AssemblyRenderer::drawBackground()
{
    m_context.setDepthTest(false);
    m_context.setDepthWrite(false);
    m_context.useProgram(m_backgroundProgram->programId());
    m_backgroundProgram->setUniformValue("u_top", kBackgroundTop);
    m_backgroundProgram->setUniformValue("u_bottom", kBackgroundBottom);
    m_context.bindVertexArray(m_emptyVertexArray);
    m_context.gl().glDrawArrays(GL_TRIANGLES, 0, 3);
    ++m_statistics.drawCalls;
}

void AssemblyRenderer::draw(const model::Assembly& assembly, const RenderList& list, const Camera& camera,
                            GLuint framebuffer, QSize pixels)
{
    m_statistics = {};
    prepare(assembly, list);
    QOpenGLExtraFunctions& gl = m_context.gl();
    m_context.bindFramebuffer(framebuffer);
    gl.glViewport(0, 0, pixels.width(), pixels.height());
    m_context.setDepthWrite(true);
    if (m_paperBackground)
        gl.glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
    else
        gl.glClearColor(kBackgroundBottom.x(), kBackgroundBottom.y(), kBackgroundBottom.z(), 1.0f);
    gl.glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    m_context.setBlend(false);
    m_context.setCulling(GlContext::Culling::None);
    if (!m_paperBackground)
        drawBackground();

    gl.glDepthFunc(GL_LEQUAL);
    m_context.setDepthTest(true);
    m_context.setDepthWrite(true);
    const bool orthographic = camera.projection() == Projection::Orthographic;
    // Opaque parts, then their edges on top (the fill is pushed back by polygon offset).
    setCameraUniforms(*m_fillProgram, camera);
    m_fillProgram->setUniformValue("u_orthographic", orthographic);
    m_fillProgram->setUniformValue("u_alpha", 1.0f);
    m_context.setPolygonOffset(true);
    drawBatches(list.opaque, Primitives::Triangles);
    m_context.setPolygonOffset(false);
    setCameraUniforms(*m_edgeProgram, camera);
    m_edgeProgram->setUniformValue("u_alpha", 1.0f);
    drawBatches(list.opaque, Primitives::Edges);
    // The selection's outline: the back faces of selected parts, pushed out by a pixel or two,
    // show around their silhouettes (curved parts have no feature edge there).
    const bool anySelected = std::any_of(list.states.begin(), list.states.end(),
                                         [](std::uint32_t state) { return state & InstanceSelected; });
    if (anySelected) {
        m_context.setCulling(GlContext::Culling::FrontFaces);
        m_edgeProgram->setUniformValue("u_outlinePixels",
                                       kOutlinePixels * float(pixels.height()) / float(camera.viewportSize().height()));
        m_edgeProgram->setUniformValue("u_viewportPixels", QVector2D(float(pixels.width()), float(pixels.height())));
        drawBatches(list.opaque, Primitives::Triangles);
        m_edgeProgram->setUniformValue("u_outlinePixels", 0.0f);
        m_context.setCulling(GlContext::Culling::None);
    }

    // Faded parts: blended over, without writing depth so they never hide one another; back
    // faces culled so a closed part does not double its own opacity.
    if (!list.translucent.empty()) {
        m_context.setBlend(true);
        m_context.setDepthWrite(false);
        m_context.setCulling(GlContext::Culling::BackFaces);
        m_context.useProgram(m_fillProgram->programId());
        m_fillProgram->setUniformValue("u_alpha", m_fadedOpacity);
        m_context.setPolygonOffset(true);
        drawBatches(list.translucent, Primitives::Triangles);
        m_context.setPolygonOffset(false);
        m_context.useProgram(m_edgeProgram->programId());
        m_edgeProgram->setUniformValue("u_alpha", std::min(1.0f, m_fadedOpacity * kFadedEdgeEmphasis));
        drawBatches(list.translucent, Primitives::Edges);
    }
    // Leave the defaults Qt's compositing expects.
    m_context.setBlend(false);
    m_context.setCulling(GlContext::Culling::None);
    m_context.setDepthWrite(true);
    m_context.bindVertexArray(0);
    m_context.useProgram(0);
}

void AssemblyRenderer::renderIdBuffer(const RenderList& list, const Camera& camera, QSize pixels)
{
    QOpenGLExtraFunctions& gl = m_context.gl();
    if (!m_idFramebuffer) {
        gl.glGenFramebuffers(1, &m_idFramebuffer);
        gl.glGenRenderbuffers(1, &m_idColour);
        gl.glGenRenderbuffers(1, &m_idDepth);
    }
    m_context.bindFramebuffer(m_idFramebuffer);
    if (m_idSize != pixels) {
        gl.glBindRenderbuffer(GL_RENDERBUFFER, m_idColour);
        gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_R32UI, pixels.width(), pixels.height());
        gl.glBindRenderbuffer(GL_RENDERBUFFER, m_idDepth);
        gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, pixels.width(), pixels.height());
        gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, m_idColour);
        gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, m_idDepth);
        m_idSize = pixels;
    }
    gl.glViewport(0, 0, pixels.width(), pixels.height());
    m_context.setDepthWrite(true);
    const GLuint background[4] = {0, 0, 0, 0};
    gl.glClearBufferuiv(GL_COLOR, 0, background);
    const GLfloat farDepth = 1.0f;
    gl.glClearBufferfv(GL_DEPTH, 0, &farDepth);
    m_context.setBlend(false);
    m_context.setCulling(GlContext::Culling::None);
    m_context.setPolygonOffset(false);
    m_context.setDepthTest(true);
    gl.glDepthFunc(GL_LEQUAL);
    // Faded parts are not picked: they are context, and what they cover stays selectable.
    setCameraUniforms(*m_idProgram, camera);
    drawBatches(list.opaque, Primitives::Triangles);
    m_idViewProjection = camera.viewProjectionMatrix();
    m_idInstanceRevision = m_instanceRevision;
    m_idValid = true;
}

std::vector<std::uint32_t> AssemblyRenderer::pickIds(const model::Assembly& assembly, const RenderList& list,
                                                     const Camera& camera, QSize pixels, const QRect& rect,
                                                     GLuint restoreFramebuffer)
{
    std::vector<std::uint32_t> ids;
    if (!m_initialized || pixels.isEmpty())
        return ids;
    m_statistics = {};
    prepare(assembly, list);
    const bool current = m_idValid && m_idSize == pixels && m_idViewProjection == camera.viewProjectionMatrix() &&
                         m_idInstanceRevision == m_instanceRevision;
    if (!current)
        renderIdBuffer(list, camera, pixels);
    const QRect clipped = rect.intersected(QRect(QPoint(0, 0), pixels));
    if (!clipped.isEmpty()) {
        QOpenGLExtraFunctions& gl = m_context.gl();
        m_context.bindFramebuffer(m_idFramebuffer);
        ids.resize(std::size_t(clipped.width()) * std::size_t(clipped.height()));
        gl.glPixelStorei(GL_PACK_ALIGNMENT, 4);
        // GL rows start at the bottom.
        const int glY = pixels.height() - clipped.y() - clipped.height();
        gl.glReadPixels(clipped.x(), glY, clipped.width(), clipped.height(), GL_RED_INTEGER, GL_UNSIGNED_INT,
                        ids.data());
    }
    m_context.bindFramebuffer(restoreFramebuffer);
    m_context.bindVertexArray(0);
    m_context.useProgram(0);
    return ids;
}

}  // namespace unbolt::views
