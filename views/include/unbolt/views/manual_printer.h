// Paints an instruction manual (manual_layout.h) with QPainter onto any paged device, so print,
// print preview and PDF share one code path: vector text and lines, pictures rendered through
// the shared SequenceRenderer at the device's resolution, guides and arrows drawn as vector paths
// over them. Also one picture per step as PNG or SVG (the step's cell on its own). GUI thread only
// (the pictures come from an OffscreenView).
#pragma once

#include "unbolt/gpu/task_control.h"
#include "unbolt/model/project.h"
#include "unbolt/views/manual_layout.h"
#include "unbolt/views/sequence_picture.h"

#include <QImage>
#include <QPainter>
#include <QStringList>

#include <map>
#include <memory>
#include <stdexcept>

class QPagedPaintDevice;
class QPrinter;

namespace unbolt::views {

// A file or folder that could not be written.
class ManualExportError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class ManualPrinter {
public:
    // `project` (its sequence: none gives a cover page alone) must outlive the printer.
    ManualPrinter(model::Project* project, ManualSettings settings);
    ~ManualPrinter();

    const ManualLayout& layout() const { return m_layout; }
    const std::vector<ManualStep>& steps() const { return m_steps; }
    const std::vector<ManualPartEntry>& materials() const { return m_materials; }
    const model::StepPresentation& presentation() const { return m_presentation; }
    QString title() const { return m_title; }
    // False when no OpenGL context could be made: the pages then show no pictures.
    bool canRenderPictures() const;

    // Every page onto `device` (its page layout set from the layout's), progress and cancel
    // through `control` (throws gpu::Cancelled between pages).
    void print(QPagedPaintDevice& device, gpu::TaskControl* control = nullptr);
    void print(QPrinter& printer, gpu::TaskControl* control = nullptr);
    // A PDF at the settings' resolution; replaced atomically, left alone when cancelled. Throws
    // ManualExportError, gpu::Cancelled.
    void writePdf(const QString& path, gpu::TaskControl* control = nullptr);
    enum class ImageFormat { Png, Svg };
    // step-01.png … (or .svg) in `folder` (made if missing); returns the files written. Throws
    // ManualExportError, gpu::Cancelled.
    QStringList writeStepImages(const QString& folder, ImageFormat format, double dpi = 150,
                                gpu::TaskControl* control = nullptr);

    // A page as an image at `dpi` (previews, tests).
    QImage pageImage(std::size_t page, double dpi);
    // One step on its own, as writeStepImages draws it, at `dpi`.
    QImage stepImage(std::size_t step, double dpi);
    static constexpr QSizeF kStepSheetSize{420.0, 340.0};  // points

    // Painting, the painter in points from the page's top left; `dpi` sets the pictures' pixels.
    void paintPage(QPainter& painter, std::size_t page, double dpi);
    void paintStep(QPainter& painter, const ManualStep& step, const QRectF& cell, double dpi);

private:
    void paintCover(QPainter& painter, const ManualPage& page, double dpi);
    void paintMaterials(QPainter& painter, const ManualPage& page, const QRectF& area, double dpi);
    void paintFooter(QPainter& painter, const ManualPage& page);
    void paintPartsStrip(QPainter& painter, const std::vector<ManualPartEntry>& parts, const QRectF& strip, double dpi);
    // The picture rendered into `target` (points) at `dpi`, its guides and callouts as vector
    // paths; framed to fit its bounds, or with the camera as it is (a step's own).
    enum class Framing { Fit, Kept };
    void paintPicture(QPainter& painter, const SequencePicture& picture, const QRectF& target, double dpi,
                      Framing framing = Framing::Fit);
    void paintThumbnail(QPainter& painter, std::uint32_t part, const QRectF& target, double dpi);

    model::Project* m_project;
    model::StepPresentation m_presentation;
    std::vector<ManualStep> m_steps;
    std::vector<ManualPartEntry> m_materials;
    ManualLayout m_layout;
    QString m_title;
    std::unique_ptr<SequenceRenderer> m_renderer;
    std::map<std::uint32_t, QImage> m_thumbnails;  // by part, square
};

}  // namespace unbolt::views
