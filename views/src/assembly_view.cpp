// The 3D view: camera tools, hide/fade state, painting and picking (see assembly_view.h; the
// mouse handling is in assembly_view_input.cpp).
#include "unbolt/views/assembly_view.h"

#include "assembly_renderer.h"
#include "unbolt/model/project.h"
#include "unbolt/views/part_selection.h"
#include "unbolt/views/viewport_overlay.h"

#include <QPainter>
#include <QSurfaceFormat>

#include <algorithm>
#include <cmath>

namespace unbolt::views {

QSurfaceFormat viewSurfaceFormat()
{
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    format.setSamples(4);
    return format;
}

AssemblyView::AssemblyView(model::Project* project, PartSelection* selection, QObject* parent)
    : QObject(parent), m_project(project), m_selection(selection), m_renderer(std::make_unique<AssemblyRenderer>())
{
    connect(m_project, &model::Project::changed, this, &AssemblyView::onProjectChanged);
    if (m_selection) {
        connect(m_selection, &PartSelection::selectionChanged, this, &AssemblyView::repaintNeeded);
        connect(m_selection, &PartSelection::hoveredChanged, this, &AssemblyView::repaintNeeded);
        connect(m_selection, &PartSelection::highlightChanged, this, &AssemblyView::repaintNeeded);
    }
    modelReplaced();
}

AssemblyView::~AssemblyView() = default;

const model::Assembly& AssemblyView::assembly() const
{
    return m_project->assembly();
}

const FrameStatistics& AssemblyView::lastFrame() const
{
    return m_renderer->lastFrame();
}

bool AssemblyView::initializeGL(QString* error)
{
    return m_renderer->initialize(error);
}

void AssemblyView::releaseGL()
{
    m_renderer->release();
}

void AssemblyView::resize(QSize logicalPixels, qreal devicePixelRatio)
{
    m_size = QSize(std::max(logicalPixels.width(), 1), std::max(logicalPixels.height(), 1));
    m_devicePixelRatio = devicePixelRatio > 0 ? devicePixelRatio : 1.0;
    m_camera.setViewportSize(m_size);
}

void AssemblyView::refillRenderList()
{
    fillRenderList(assembly(), m_display, m_selection, m_renderList, m_offsets);
    if (m_previewParts.empty())
        return;
    for (InstanceData& instance : m_renderList.instances)
        if (std::binary_search(m_previewParts.begin(), m_previewParts.end(), instance.part))
            for (int k = 0; k < 3; ++k)
                instance.translation[k] += float(m_previewOffset[k]);
}

// --- Overlays.

void AssemblyView::addOverlay(ViewportOverlay* overlay)
{
    if (!overlay || std::find(m_overlays.begin(), m_overlays.end(), overlay) != m_overlays.end())
        return;
    m_overlays.push_back(overlay);
    connect(overlay, &ViewportOverlay::changed, this, &AssemblyView::repaintNeeded);
    connect(overlay, &QObject::destroyed, this, [this, overlay] {
        std::erase(m_overlays, overlay);
        if (m_hoveredOverlay == overlay)
            m_hoveredOverlay = nullptr;
        emit repaintNeeded();
    });
    emit repaintNeeded();
}

void AssemblyView::removeOverlay(ViewportOverlay* overlay)
{
    if (std::find(m_overlays.begin(), m_overlays.end(), overlay) == m_overlays.end())
        return;
    disconnect(overlay, nullptr, this, nullptr);
    if (m_hoveredOverlay == overlay) {
        overlay->leave();
        m_hoveredOverlay = nullptr;
    }
    std::erase(m_overlays, overlay);
    emit repaintNeeded();
}

void AssemblyView::paintOverlays(QPainter& painter) const
{
    for (const ViewportOverlay* overlay : m_overlays)
        overlay->paint(painter, m_camera);
}

void AssemblyView::setPreviewOffset(std::vector<std::uint32_t> parts, const Eigen::Vector3d& offset)
{
    std::sort(parts.begin(), parts.end());
    m_previewParts = std::move(parts);
    m_previewOffset = offset;
    emit repaintNeeded();
}

void AssemblyView::setFadedOpacity(double opacity)
{
    if (m_renderer->fadedOpacity() == float(opacity))
        return;
    m_renderer->setFadedOpacity(float(opacity));
    emit repaintNeeded();
}

void AssemblyView::setPaperBackground(bool paper)
{
    m_renderer->setPaperBackground(paper);
    emit repaintNeeded();
}

void AssemblyView::paintGL(unsigned framebuffer)
{
    if (!m_renderer->isInitialized())
        return;
    refillRenderList();
    const QSize pixels(int(std::lround(m_size.width() * m_devicePixelRatio)),
                       int(std::lround(m_size.height() * m_devicePixelRatio)));
    m_renderer->draw(assembly(), m_renderList, m_camera, framebuffer, pixels);
}

void AssemblyView::onProjectChanged(const model::ProjectChange& change)
{
    if (change.what & model::ModelChanged) {
        modelReplaced();
        fitAll();
        return;
    }
    // Colours and visibility are read from the assembly when the render list is filled.
    if (change.what & (model::PartColoursChanged | model::PartVisibilityChanged))
        emit repaintNeeded();
}

void AssemblyView::modelReplaced()
{
    m_display.assign(assembly().parts.size(), PartDisplay::Shown);
    m_offsets.clear();
    m_renderer->invalidateGeometry();
    m_camera.setWorldUp(assembly().up);
    m_camera.setSceneBounds(model::worldBoundingBox(assembly()));
    m_camera.setStandardView(StandardView::Isometric);
    m_camera.fit(model::worldBoundingBox(assembly()));
    emit repaintNeeded();
}

// --- Camera tools.

gpu::BoundingBox AssemblyView::drawnBounds(const std::vector<std::uint32_t>& parts) const
{
    gpu::BoundingBox bounds;
    for (std::uint32_t part : parts)
        if (isDrawn(part))
            bounds.extend(model::worldBoundingBox(assembly(), assembly().parts[part]));
    return bounds;
}

void AssemblyView::fitAll()
{
    std::vector<std::uint32_t> all(assembly().parts.size());
    for (std::uint32_t i = 0; i < all.size(); ++i)
        all[i] = i;
    gpu::BoundingBox bounds = drawnBounds(all);
    if (bounds.isEmpty())  // everything hidden: frame the whole model rather than nothing
        bounds = model::worldBoundingBox(assembly());
    m_camera.fit(bounds);
    emit repaintNeeded();
}

void AssemblyView::fitSelection()
{
    const gpu::BoundingBox bounds = m_selection ? drawnBounds(m_selection->selected()) : gpu::BoundingBox{};
    if (bounds.isEmpty()) {
        fitAll();
        return;
    }
    m_camera.fit(bounds);
    emit repaintNeeded();
}

void AssemblyView::setStandardView(StandardView view)
{
    m_camera.setStandardView(view);
    fitAll();
}

void AssemblyView::setProjection(Projection projection)
{
    m_camera.setProjection(projection);
    emit repaintNeeded();
}

void AssemblyView::toggleProjection()
{
    setProjection(m_camera.projection() == Projection::Perspective ? Projection::Orthographic
                                                                   : Projection::Perspective);
}

// --- What is shown.

void AssemblyView::setDisplay(const std::vector<std::uint32_t>& parts, PartDisplay display)
{
    for (std::uint32_t part : parts)
        if (part < m_display.size())
            m_display[part] = display;
    emit repaintNeeded();
}

void AssemblyView::hide(const std::vector<std::uint32_t>& parts)
{
    setDisplay(parts, PartDisplay::Hidden);
    // A hidden part under the pointer would stay tinted in the panels.
    if (m_selection && m_selection->hovered() && !isDrawn(*m_selection->hovered()))
        m_selection->setHovered(std::nullopt);
}

void AssemblyView::fade(const std::vector<std::uint32_t>& parts)
{
    setDisplay(parts, PartDisplay::Faded);
}

void AssemblyView::isolate(const std::vector<std::uint32_t>& parts)
{
    if (parts.empty())
        return;  // isolating nothing would leave an empty view the user has to undo
    std::fill(m_display.begin(), m_display.end(), PartDisplay::Hidden);
    setDisplay(parts, PartDisplay::Shown);
}

void AssemblyView::showAll()
{
    std::fill(m_display.begin(), m_display.end(), PartDisplay::Shown);
    emit repaintNeeded();
}

PartDisplay AssemblyView::display(std::uint32_t part) const
{
    return part < m_display.size() ? m_display[part] : PartDisplay::Hidden;
}

bool AssemblyView::isDrawn(std::uint32_t part) const
{
    return isPartDrawn(assembly(), m_display, part);
}

void AssemblyView::setPartOffsets(std::vector<Eigen::Vector3d> offsets)
{
    m_offsets = std::move(offsets);
    emit repaintNeeded();
}

// --- Picking.

QRect AssemblyView::devicePixels(const QRect& logical) const
{
    const auto scale = [&](int v) { return int(std::floor(v * m_devicePixelRatio)); };
    const QPoint topLeft(scale(logical.left()), scale(logical.top()));
    const QPoint bottomRight(scale(logical.right() + 1), scale(logical.bottom() + 1));
    return QRect(topLeft,
                 QSize(std::max(bottomRight.x() - topLeft.x(), 1), std::max(bottomRight.y() - topLeft.y(), 1)));
}

std::vector<std::uint32_t> AssemblyView::partsIn(const QRect& rect)
{
    std::vector<std::uint32_t> parts;
    if (!m_surface || !m_renderer->isInitialized() || rect.isEmpty())
        return parts;
    const unsigned framebuffer = m_surface->makeContextCurrent();
    refillRenderList();
    const QSize pixels(int(std::lround(m_size.width() * m_devicePixelRatio)),
                       int(std::lround(m_size.height() * m_devicePixelRatio)));
    const std::vector<std::uint32_t> ids =
        m_renderer->pickIds(assembly(), m_renderList, m_camera, pixels, devicePixels(rect), framebuffer);
    m_surface->doneContextCurrent();
    for (std::uint32_t id : ids)
        if (id != 0 && id - 1 < assembly().parts.size())
            parts.push_back(id - 1);
    std::sort(parts.begin(), parts.end());
    parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
    return parts;
}

std::optional<std::uint32_t> AssemblyView::partAt(QPoint pixel)
{
    const std::vector<std::uint32_t> parts = partsIn(QRect(pixel, QSize(1, 1)));
    if (parts.empty())
        return std::nullopt;
    return parts.front();
}

}  // namespace unbolt::views
