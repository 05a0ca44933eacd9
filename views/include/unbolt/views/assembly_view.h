// The 3D view of the assembly, shared by the on-screen ViewportWidget and the OffscreenView
// (thumbnails, exported images, tests), so both render exactly the same: the camera, the mouse
// tools (orbit, pan, zoom toward the pointer, click and box selection, hover), the view's
// hide/fade/isolate state, and picking through an id buffer. It fills a render list from the
// project's assembly each frame and hands it to its renderer; it never owns a window.
//
// Mouse: left drag orbits, right or middle drag pans, the wheel zooms toward the pointer; a
// click selects (Ctrl toggles, a click on the background clears); Shift + left drag (or any
// left drag with the BoxSelect tool) selects every part seen inside the rubber band, Ctrl +
// Shift adds to the selection.
#pragma once

#include "unbolt/views/camera.h"
#include "unbolt/views/render_list.h"

#include <QObject>
#include <QPoint>
#include <QRect>

#include <memory>
#include <optional>
#include <vector>

class QMouseEvent;
class QPainter;
class QSurfaceFormat;
class QWheelEvent;

namespace unbolt::model {
class Project;
struct ProjectChange;
}  // namespace unbolt::model

namespace unbolt::views {

class AssemblyRenderer;
class PartSelection;
class ViewportOverlay;

// What a view draws into: it makes the GL context current for picks outside a paint.
class ViewSurface {
public:
    virtual ~ViewSurface() = default;
    // Makes the surface's context current and returns the framebuffer to draw into.
    virtual unsigned makeContextCurrent() = 0;
    virtual void doneContextCurrent() = 0;
};

// The surface format every view asks for: OpenGL 3.3 core, 24-bit depth, 4x multisampling.
QSurfaceFormat viewSurfaceFormat();

class AssemblyView : public QObject {
    Q_OBJECT
public:
    enum class Tool { Navigate, BoxSelect };

    AssemblyView(model::Project* project, PartSelection* selection, QObject* parent = nullptr);
    ~AssemblyView() override;

    Camera& camera() { return m_camera; }
    const Camera& camera() const { return m_camera; }
    const model::Project* project() const { return m_project; }

    // --- GL lifetime, called by the surface with its context current.
    void setSurface(ViewSurface* surface) { m_surface = surface; }
    bool initializeGL(QString* error = nullptr);
    void releaseGL();
    // The surface's size in logical pixels (mouse coordinates) and its device pixel ratio.
    void resize(QSize logicalPixels, qreal devicePixelRatio = 1.0);
    QSize size() const { return m_size; }
    void paintGL(unsigned framebuffer);
    const FrameStatistics& lastFrame() const;
    // White behind the model instead of the gradient: pictures for print and export.
    void setPaperBackground(bool paper);
    // How opaque faded parts are drawn (model::StepDisplay::fadedOpacity; 0.22 unless set).
    void setFadedOpacity(double opacity);

    // --- Camera tools.
    void fitAll();
    void fitSelection();                      // fits the selected parts that are drawn; nothing selected: all
    void setStandardView(StandardView view);  // keeps the model in view (fits all)
    void setProjection(Projection projection);
    void toggleProjection();
    // Zooms by `notches` wheel notches (> 0 in) toward the middle of the view.
    void zoomSteps(double notches);

    // --- What is shown. The view's own state, not the document's: Part::visible (changed
    // through SetPartVisibilityCommand) hides a part whatever the view says.
    void hide(const std::vector<std::uint32_t>& parts);
    void fade(const std::vector<std::uint32_t>& parts);
    void isolate(const std::vector<std::uint32_t>& parts);  // hides every other part
    void showAll();                                         // clears hidden and faded
    PartDisplay display(std::uint32_t part) const;
    bool isDrawn(std::uint32_t part) const;
    // Parts translated from their assembled pose (one offset per part; empty: none), as the
    // sequence views show them; a new model clears them.
    void setPartOffsets(std::vector<Eigen::Vector3d> offsets);
    const std::vector<Eigen::Vector3d>& partOffsets() const { return m_offsets; }

    // --- Tools' overlays (viewport_overlay.h), painted in the order added, offered the pointer
    // last added first. The view does not own them; a destroyed overlay leaves by itself.
    void addOverlay(ViewportOverlay* overlay);
    void removeOverlay(ViewportOverlay* overlay);
    void paintOverlays(QPainter& painter) const;
    // Draws `parts` moved by `offset` (a tool's preview: the unit along a drawn path); the
    // document is not changed. An empty list ends the preview.
    void setPreviewOffset(std::vector<std::uint32_t> parts, const Eigen::Vector3d& offset);
    const std::vector<std::uint32_t>& previewParts() const { return m_previewParts; }
    const Eigen::Vector3d& previewOffset() const { return m_previewOffset; }

    // --- Picking, in logical pixels; only parts drawn opaque are picked.
    std::optional<std::uint32_t> partAt(QPoint pixel);
    std::vector<std::uint32_t> partsIn(const QRect& rect);  // sorted, unique

    // --- Input, forwarded by the widget.
    void setTool(Tool tool) { m_tool = tool; }
    Tool tool() const { return m_tool; }
    void mousePress(QMouseEvent* event);
    void mouseMove(QMouseEvent* event);
    void mouseRelease(QMouseEvent* event);
    void wheel(QWheelEvent* event);
    void pointerLeft();
    // The rubber band of a box selection in progress, in logical pixels.
    std::optional<QRect> rubberBand() const;

signals:
    // Something the frame shows changed: the surface should repaint.
    void repaintNeeded();
    // A right click (no drag) at `pixel`, over `part` (−1: the background): the surface
    // shows the editor's context menu there.
    void contextMenuRequested(QPoint pixel, int part);

private:
    enum class Drag { None, Pending, Orbit, Pan, Box };

    void onProjectChanged(const model::ProjectChange& change);
    void modelReplaced();
    const model::Assembly& assembly() const;
    gpu::BoundingBox drawnBounds(const std::vector<std::uint32_t>& parts) const;
    void setDisplay(const std::vector<std::uint32_t>& parts, PartDisplay display);
    void refillRenderList();
    QRect devicePixels(const QRect& logical) const;
    void finishClick(QMouseEvent* event);
    void finishBox(QMouseEvent* event);

    model::Project* m_project;
    PartSelection* m_selection;
    ViewSurface* m_surface = nullptr;
    std::unique_ptr<AssemblyRenderer> m_renderer;
    Camera m_camera;
    RenderList m_renderList;
    std::vector<PartDisplay> m_display;
    std::vector<Eigen::Vector3d> m_offsets;
    QSize m_size{640, 480};
    qreal m_devicePixelRatio = 1.0;

    Tool m_tool = Tool::Navigate;
    Drag m_drag = Drag::None;
    Qt::MouseButton m_dragButton = Qt::NoButton;
    Qt::KeyboardModifiers m_pressModifiers;
    QPoint m_pressPosition;
    QPoint m_lastPosition;
    std::vector<ViewportOverlay*> m_overlays;
    ViewportOverlay* m_hoveredOverlay = nullptr;
    std::vector<std::uint32_t> m_previewParts;  // sorted
    Eigen::Vector3d m_previewOffset = Eigen::Vector3d::Zero();
};

}  // namespace unbolt::views
