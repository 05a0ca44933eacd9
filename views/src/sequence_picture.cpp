// Pictures of the sequence and their renderer (see sequence_picture.h).
#include "unbolt/views/sequence_picture.h"

#include "unbolt/model/project.h"
#include "unbolt/views/step_camera.h"

#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>
#include <QPolygonF>
#include <QRadialGradient>

#include <algorithm>
#include <cmath>
#include <optional>

namespace unbolt::views {
namespace {

// Instruction colours: guides a dark slate, arrows a signal red, halos amber.
const QColor kGuideColour(45, 60, 85);
const QColor kArrowColour(205, 40, 35);
const QColor kHaloColour(255, 176, 0);
const QColor kCalloutColour(20, 105, 145);
constexpr double kInsetFraction = 0.34;  // of the picture's shorter side
constexpr double kCloseUpScale = 3.0;    // the inset shows this much around the small part

gpu::BoundingBox translated(const gpu::BoundingBox& box, const Eigen::Vector3d& offset)
{
    if (box.isEmpty())
        return box;
    return {box.min + offset, box.max + offset};
}

gpu::BoundingBox partBounds(const model::Assembly& assembly, std::uint32_t part)
{
    const model::Part& p = assembly.parts[part];
    if (p.geometry < 0 || std::size_t(p.geometry) >= assembly.geometries.size())
        return {};
    return model::worldBoundingBox(assembly, p);
}

SequencePicture picturePosed(const model::Assembly& assembly, std::vector<model::PartPose> poses)
{
    SequencePicture picture;
    picture.poses = std::move(poses);
    picture.poses.resize(assembly.parts.size());
    for (std::uint32_t p = 0; p < picture.poses.size(); ++p)
        if (picture.poses[p].present)
            picture.bounds.extend(translated(partBounds(assembly, p), picture.poses[p].offset));
    return picture;
}

std::vector<std::uint32_t> smallParts(const model::StepPresentation& presentation, std::size_t first, std::size_t count)
{
    std::vector<std::uint32_t> parts;
    for (std::size_t i = first; i < std::min(first + count, presentation.size()); ++i)
        if (presentation.step(i).small)
            parts.insert(parts.end(), presentation.step(i).parts.begin(), presentation.step(i).parts.end());
    return parts;
}

std::optional<QPointF> toPixel(const Camera& camera, const Eigen::Vector3d& world)
{
    const Eigen::Vector3d p = camera.project(world);
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || p.z() < -1.0 || p.z() > 1.0)
        return std::nullopt;
    return QPointF(p.x(), p.y());
}

// The screen rectangle of a box, or an empty one when a corner is behind the eye.
QRectF screenRect(const Camera& camera, const gpu::BoundingBox& box)
{
    if (box.isEmpty())
        return {};
    QRectF rect;
    for (int corner = 0; corner < 8; ++corner) {
        const Eigen::Vector3d c((corner & 1) ? box.max.x() : box.min.x(), (corner & 2) ? box.max.y() : box.min.y(),
                                (corner & 4) ? box.max.z() : box.min.z());
        const std::optional<QPointF> pixel = toPixel(camera, c);
        if (!pixel)
            return {};
        rect = rect.isNull() ? QRectF(*pixel, QSizeF(0.01, 0.01)) : rect.united(QRectF(*pixel, QSizeF(0.01, 0.01)));
    }
    return rect;
}

void drawArrow(QPainter& painter, QPointF from, QPointF to, double scale)
{
    const QPointF along = to - from;
    const double length = std::hypot(along.x(), along.y());
    if (length < scale)
        return;
    const QPointF unit = along / length;
    const QPointF normal(-unit.y(), unit.x());
    const double head = std::min(11.0 * scale, 0.6 * length);
    const QPointF base = to - unit * head;
    painter.setPen(QPen(kArrowColour, 2.5 * scale, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(from, base);
    painter.setPen(Qt::NoPen);
    painter.setBrush(kArrowColour);
    painter.drawPolygon(QPolygonF({to, base + normal * head * 0.45, base - normal * head * 0.45}));
}

void drawCallouts(QPainter& painter, const Camera& camera, const model::Assembly& assembly,
                  const SequencePicture& picture, double scale)
{
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setStyleHint(QFont::SansSerif);
    font.setPixelSize(std::max(6, int(std::lround(12.0 * scale))));
    const QFontMetricsF metrics(font);
    const double height = camera.viewportSize().height();
    for (const model::Callout& callout : picture.callouts) {
        if (callout.part >= picture.poses.size() || !picture.poses[callout.part].present || callout.text.isEmpty())
            continue;
        const std::optional<QPointF> anchor = toPixel(camera, calloutAnchor(assembly, picture, callout));
        if (!anchor)
            continue;
        const QPointF label = *anchor + QPointF(callout.offsetX, callout.offsetY) * height;
        QRectF box(QPointF(0, 0),
                   QSizeF(metrics.horizontalAdvance(callout.text) + 12.0 * scale, metrics.height() + 6.0 * scale));
        box.moveCenter(label);
        // The leader as a path (vector in PDF and SVG), a dot on the part, the label over its end.
        QPainterPath leader(*anchor);
        leader.lineTo(label);
        painter.setPen(QPen(kCalloutColour, 1.3 * scale, Qt::SolidLine, Qt::RoundCap));
        painter.setBrush(Qt::NoBrush);
        painter.drawPath(leader);
        painter.setPen(Qt::NoPen);
        painter.setBrush(kCalloutColour);
        painter.drawEllipse(*anchor, 2.8 * scale, 2.8 * scale);
        painter.setPen(QPen(kCalloutColour, 1.3 * scale));
        painter.setBrush(Qt::white);
        painter.drawRoundedRect(box, 3.0 * scale, 3.0 * scale);
        painter.setFont(font);
        painter.setPen(kCalloutColour.darker(160));
        painter.drawText(box, Qt::AlignCenter, callout.text);
    }
}

}  // namespace

// --- Builders.

SequencePicture explodedPicture(const model::Assembly& assembly, const model::StepPresentation& presentation,
                                double amount)
{
    std::vector<model::PartPose> poses(assembly.parts.size());
    const std::vector<Eigen::Vector3d> offsets = presentation.explodedOffsets(amount);
    for (std::size_t p = 0; p < poses.size() && p < offsets.size(); ++p)
        poses[p].offset = offsets[p];
    return picturePosed(assembly, std::move(poses));
}

SequencePicture fastForwardPicture(const model::Assembly& assembly, const model::StepPresentation& presentation,
                                   double time)
{
    if (presentation.empty())
        return picturePosed(assembly, std::vector<model::PartPose>(assembly.parts.size()));
    const double clamped = std::clamp(time, 0.0, double(presentation.size()));
    const std::size_t index = std::min(std::size_t(clamped), presentation.size() - 1);
    SequencePicture picture = picturePosed(assembly, presentation.posesAt(index, clamped - double(index)));
    picture.emphasised = presentation.step(index).parts;
    return picture;
}

SequencePicture actionDiagramPicture(const model::Assembly& assembly, const model::StepPresentation& presentation,
                                     std::size_t first, std::size_t count)
{
    SequencePicture picture = picturePosed(assembly, presentation.groupPoses(first, count));
    const std::vector<std::uint32_t> moved = presentation.groupParts(first, count);
    for (std::uint32_t p = 0; p < picture.poses.size(); ++p)
        if (picture.poses[p].present && !std::binary_search(moved.begin(), moved.end(), p))
            picture.faded.push_back(p);
    picture.guides = presentation.groupGuides(first, count);
    return picture;
}

SequencePicture progressivePicture(const model::Assembly& assembly, const model::StepPresentation& presentation,
                                   std::size_t index, double t)
{
    SequencePicture picture = picturePosed(assembly, presentation.posesAt(index, t));
    if (index >= presentation.size())
        return picture;
    picture.emphasised = presentation.step(index).parts;
    picture.guides = presentation.groupGuides(index, 1);
    picture.closeUp = smallParts(presentation, index, 1);
    picture.halos = picture.closeUp;
    return picture;
}

SequencePicture thumbnailPicture(const model::Assembly& assembly, const model::StepPresentation& presentation,
                                 std::size_t index)
{
    std::vector<model::PartPose> poses = presentation.posesAt(index, 0.0);
    if (index < presentation.size())
        for (std::uint32_t p : presentation.step(index).parts)
            if (p < poses.size())
                poses[p].offset = presentation.step(index).separated;
    SequencePicture picture = picturePosed(assembly, std::move(poses));
    if (index >= presentation.size())
        return picture;
    const model::PresentedStep& step = presentation.step(index);
    picture.emphasised = step.parts;
    picture.guides = presentation.groupGuides(index, 1);
    if (step.small) {
        picture.halos = step.parts;
        for (std::uint32_t p = 0; p < picture.poses.size(); ++p)
            if (picture.poses[p].present && !std::binary_search(step.parts.begin(), step.parts.end(), p))
                picture.faded.push_back(p);
    }
    return picture;
}

SequencePicture stepPicture(const model::Assembly& assembly, const model::StepPresentation& presentation,
                            std::size_t index, const model::StepDisplay& display,
                            const std::vector<model::Callout>& callouts)
{
    SequencePicture diagram = actionDiagramPicture(assembly, presentation, index, 1);
    if (index >= presentation.size())
        return diagram;
    const std::vector<std::uint32_t>& moving = presentation.step(index).parts;
    std::vector<model::PartPose> poses = std::move(diagram.poses);
    std::vector<std::uint32_t> faded;
    for (std::uint32_t p = 0; p < poses.size(); ++p) {
        if (std::binary_search(moving.begin(), moving.end(), p))
            continue;
        if (poses[p].present && display.context == model::ContextDisplay::Hidden) {
            poses[p].present = false;
        } else if (poses[p].present && display.context == model::ContextDisplay::Faded) {
            faded.push_back(p);
        } else if (!poses[p].present && display.removed == model::RemovedDisplay::Ghosted) {
            poses[p] = model::PartPose();  // where it was, see-through
            faded.push_back(p);
        }
    }
    SequencePicture picture = picturePosed(assembly, std::move(poses));
    picture.faded = std::move(faded);
    picture.guides = std::move(diagram.guides);
    if (display.highlightMoving)
        picture.emphasised = moving;
    picture.callouts = callouts;
    picture.fadedOpacity = display.fadedOpacity;
    return picture;
}

gpu::BoundingBox regionOfChange(const model::StepPresentation& presentation, std::size_t first, std::size_t count)
{
    gpu::BoundingBox region;
    for (std::size_t i = first; i < std::min(first + count, presentation.size()); ++i) {
        region.extend(presentation.step(i).bounds);
        region.extend(translated(presentation.step(i).bounds, presentation.step(i).separated));
    }
    return region;
}

Eigen::Vector3d calloutAnchor(const model::Assembly& assembly, const SequencePicture& picture,
                              const model::Callout& callout)
{
    const Eigen::Vector3d offset =
        callout.part < picture.poses.size() ? picture.poses[callout.part].offset : Eigen::Vector3d::Zero();
    return model::calloutAnchor(assembly, callout.part) + offset;
}

void drawPictureGuides(QPainter& painter, const Camera& camera, const model::Assembly& assembly,
                       const SequencePicture& picture, double scale)
{
    for (const model::PresentationGuide& guide : picture.guides) {
        std::vector<QPointF> pixels;
        for (const Eigen::Vector3d& point : guide.points)
            if (const std::optional<QPointF> pixel = toPixel(camera, point))
                pixels.push_back(*pixel);
        if (pixels.size() < 2)
            continue;
        QPen dashed(kGuideColour, 1.5 * scale, Qt::CustomDashLine, Qt::FlatCap);
        dashed.setDashPattern({5.0, 4.0});
        painter.setPen(dashed);
        painter.setBrush(Qt::NoBrush);
        painter.drawPolyline(pixels.data(), int(pixels.size()));
        // One arrow along each segment, over its middle, pointing the way the part goes.
        for (std::size_t i = 1; i < pixels.size(); ++i) {
            const QPointF a = pixels[i - 1];
            const QPointF b = pixels[i];
            drawArrow(painter, a + 0.25 * (b - a), a + 0.75 * (b - a), scale);
        }
    }
    for (std::uint32_t part : picture.halos) {
        if (part >= picture.poses.size())
            continue;
        const QRectF rect = screenRect(camera, translated(partBounds(assembly, part), picture.poses[part].offset));
        if (rect.isNull())
            continue;
        const double radius = std::max(16.0 * scale, 0.5 * std::hypot(rect.width(), rect.height()) + 8.0 * scale);
        if (painter.device() && painter.device()->devType() != QInternal::Image) {
            // PDF and SVG drop a gradient's alpha: a translucent ring of one colour instead.
            QColor ring = kHaloColour;
            ring.setAlpha(90);
            painter.setPen(QPen(ring, 0.5 * radius));
            painter.setBrush(Qt::NoBrush);
            painter.drawEllipse(rect.center(), 1.2 * radius, 1.2 * radius);
            painter.setPen(QPen(kHaloColour.darker(115), 2.0 * scale));
            painter.drawEllipse(rect.center(), radius, radius);
            continue;
        }
        QRadialGradient glow(rect.center(), radius * 1.4);
        QColor clear = kHaloColour;
        clear.setAlpha(0);
        QColor strong = kHaloColour;
        strong.setAlpha(150);
        glow.setColorAt(0.0, clear);
        glow.setColorAt(0.55, clear);
        glow.setColorAt(0.72, strong);
        glow.setColorAt(1.0, clear);
        painter.setPen(Qt::NoPen);
        painter.setBrush(glow);
        painter.drawEllipse(rect.center(), radius * 1.4, radius * 1.4);
        painter.setPen(QPen(kHaloColour.darker(115), 2.0 * scale));
        painter.setBrush(Qt::NoBrush);
        painter.drawEllipse(rect.center(), radius, radius);
    }
    drawCallouts(painter, camera, assembly, picture, scale);
}

// --- The renderer.

SequenceRenderer::SequenceRenderer(model::Project* project) : m_project(project), m_offscreen(project, &m_selection) {}

void SequenceRenderer::stage(const SequencePicture& picture)
{
    const model::Assembly& assembly = m_project->assembly();
    const std::size_t n = assembly.parts.size();
    std::vector<Eigen::Vector3d> offsets(n, Eigen::Vector3d::Zero());
    std::vector<std::uint32_t> absent;
    for (std::uint32_t p = 0; p < n; ++p) {
        const bool present = p >= picture.poses.size() || picture.poses[p].present;
        if (!present)
            absent.push_back(p);
        else if (p < picture.poses.size())
            offsets[p] = picture.poses[p].offset;
    }
    AssemblyView& v = view();
    v.showAll();
    v.hide(absent);
    v.fade(picture.faded);
    v.setFadedOpacity(picture.fadedOpacity);
    v.setPartOffsets(std::move(offsets));
    if (m_selection.highlighted() != picture.emphasised)
        m_selection.highlight(picture.emphasised);
    // The near and far planes must enclose what is drawn, wherever the parts went.
    gpu::BoundingBox scene = model::worldBoundingBox(assembly);
    scene.extend(picture.bounds);
    scene.extend(m_framed);
    v.camera().setSceneBounds(scene);
}

void SequenceRenderer::frame(const gpu::BoundingBox& bounds)
{
    m_framed = bounds;
    if (!bounds.isEmpty())
        view().camera().fit(bounds);
}

void SequenceRenderer::showStep(const std::optional<model::StepCamera>& saved, const gpu::BoundingBox& framing)
{
    m_framed = framing;
    views::showStep(view().camera(), saved, framing);
}

QImage SequenceRenderer::render(const SequencePicture& picture, QSize size)
{
    stage(picture);
    QImage image = m_offscreen.renderImage(size);
    if (image.isNull())
        return image;
    {
        QPainter painter(&image);
        painter.setRenderHint(QPainter::Antialiasing);
        drawGuides(painter, picture);
    }
    if (!picture.closeUp.empty())
        drawInset(image, picture);
    return image;
}

QImage SequenceRenderer::renderShaded(const SequencePicture& picture, QSize size, QRect* inset)
{
    stage(picture);
    QImage image = m_offscreen.renderImage(size);
    QRect target;
    if (!image.isNull() && !picture.closeUp.empty())
        target = drawInset(image, picture);
    if (inset)
        *inset = target;
    return image;
}

void SequenceRenderer::drawGuides(QPainter& painter, const SequencePicture& picture, double scale)
{
    drawPictureGuides(painter, view().camera(), m_project->assembly(), picture, scale);
}

QRect SequenceRenderer::drawInset(QImage& image, const SequencePicture& picture)
{
    const model::Assembly& assembly = m_project->assembly();
    gpu::BoundingBox focus;
    for (std::uint32_t part : picture.closeUp)
        if (part < picture.poses.size())
            focus.extend(translated(partBounds(assembly, part), picture.poses[part].offset));
    if (focus.isEmpty())
        return {};
    const Eigen::Vector3d centre = 0.5 * (focus.min + focus.max);
    const Eigen::Vector3d half = 0.5 * kCloseUpScale * (focus.max - focus.min).cwiseMax(1e-9);
    const QRectF halo = screenRect(view().camera(), focus);

    // The same view, the camera closer and the rest faded, so the part shows even inside
    // others: render, then put camera, size and staging back.
    std::vector<std::uint32_t> context;
    for (std::uint32_t p = 0; p < picture.poses.size(); ++p)
        if (picture.poses[p].present &&
            std::find(picture.closeUp.begin(), picture.closeUp.end(), p) == picture.closeUp.end())
            context.push_back(p);
    view().fade(context);
    const Camera saved = view().camera();
    const QSize size = image.size();
    const int side = std::max(96, int(kInsetFraction * std::min(size.width(), size.height())));
    const QSize insetSize(side, side);
    view().camera().setViewportSize(insetSize);
    view().camera().fit({centre - half, centre + half});
    const QImage inset = m_offscreen.renderImage(insetSize);
    view().camera() = saved;
    view().resize(size, 1.0);
    stage(picture);
    if (inset.isNull())
        return {};

    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    const QRect target(size.width() - side - 8, 8, side, side);
    if (!halo.isNull()) {
        painter.setPen(QPen(kHaloColour.darker(115), 1.5, Qt::DotLine));
        painter.drawLine(halo.center(), QPointF(target.left(), target.bottom()));
    }
    painter.drawImage(target, inset);
    painter.setPen(QPen(kHaloColour.darker(115), 3.0));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(target);
    return target;
}

}  // namespace unbolt::views
