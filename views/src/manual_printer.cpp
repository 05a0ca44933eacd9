// Painting instruction manuals onto paged devices and step pictures (see manual_printer.h).
#include "unbolt/views/manual_printer.h"

#include "unbolt/model/step_tools.h"
#include "unbolt/views/step_camera.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QPainterPath>
#include <QPdfWriter>
#include <QPrinter>
#include <QRegion>
#include <QSaveFile>
#include <QSvgGenerator>
#include <QSvgRenderer>

#include <algorithm>
#include <cmath>

namespace unbolt::views {
namespace {

// The manual's colours: ink a dark slate, rules and boxes light greys, the step numbers' accent.
const QColor kInk(30, 36, 48);
const QColor kMutedInk(95, 104, 120);
const QColor kRule(200, 205, 212);
const QColor kPanel(242, 244, 247);
const QColor kAccent(45, 60, 85);
constexpr double kMaxPicturePixels = 2400;  // per side: enough for 300 dpi on A4
constexpr double kThumbnailPoints = 44;     // thumbnails are rendered once, this big at the dpi
constexpr double kPartsStripHeight = 50;
constexpr double kEntryWidth = 58;       // a parts list entry: the count beside, the name below
constexpr double kWideEntryWidth = 118;  // the count and name beside the thumbnail

QString tr(const char* text)
{
    return QCoreApplication::translate("unbolt::views::ManualPrinter", text);
}

QFont manualFont(int pixels, bool bold = false, bool italic = false)
{
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setStyleHint(QFont::SansSerif);
    font.setPixelSize(pixels);  // points: the painter is scaled to points
    font.setBold(bold);
    font.setItalic(italic);
    return font;
}

QSize pixelsFor(const QSizeF& points, double dpi)
{
    const double scale = std::min(dpi / 72.0, kMaxPicturePixels / std::max(points.width(), points.height()));
    return QSize(std::max(1, int(std::lround(points.width() * scale))),
                 std::max(1, int(std::lround(points.height() * scale))));
}

// A step's tool and action icons at the right end of `row`, drawn from their SVGs (vector in a
// PDF), each followed by its size when it has one. Returns the width used.
double paintToolIcons(QPainter& painter, const QRectF& row, const std::vector<model::ToolUse>& uses)
{
    const double icon = std::min(row.height() - 6, 24.0);
    painter.setFont(manualFont(9, true));
    double width = 0;
    for (const model::ToolUse& use : uses)
        width += icon + 4 + (use.size.isEmpty() ? 0 : painter.fontMetrics().horizontalAdvance(use.size) + 2);
    width = std::min(width, 0.5 * row.width());
    double x = row.right() - width;
    for (const model::ToolUse& use : uses) {
        const double text = use.size.isEmpty() ? 0 : painter.fontMetrics().horizontalAdvance(use.size) + 2;
        if (x + icon + text > row.right() + 0.5)
            break;
        QSvgRenderer svg(QStringLiteral(":/unbolt/tools/%1.svg").arg(model::stepToolId(use.tool)));
        svg.render(&painter, QRectF(x, row.center().y() - icon / 2, icon, icon));
        x += icon;
        if (text > 0) {
            painter.setPen(kInk);
            painter.drawText(QRectF(x + 1, row.top(), text, row.height()), Qt::AlignLeft | Qt::AlignVCenter, use.size);
            x += text;
        }
        x += 4;
    }
    return width;
}

SequencePicture assembledPicture(const model::Assembly& assembly)
{
    SequencePicture picture;
    picture.poses.resize(assembly.parts.size());
    picture.bounds = model::worldBoundingBox(assembly);
    return picture;
}

}  // namespace

ManualPrinter::ManualPrinter(model::Project* project, ManualSettings settings)
    : m_project(project), m_renderer(std::make_unique<SequenceRenderer>(project))
{
    const model::ProjectData& data = project->data();
    m_presentation = manualPresentation(data, settings.order);
    m_steps = manualSteps(data, m_presentation);
    m_materials = billOfMaterials(data.assembly);
    m_layout = ManualLayout(settings, m_steps.size(), m_materials.size());
    m_title = settings.title;
    if (m_title.isEmpty())
        m_title = QFileInfo(data.assembly.sourcePath).completeBaseName();
    if (m_title.isEmpty())
        m_title = tr("Assembly");
    m_renderer->view().setPaperBackground(true);
}

ManualPrinter::~ManualPrinter() = default;

bool ManualPrinter::canRenderPictures() const
{
    return m_renderer->isValid();
}

void ManualPrinter::print(QPagedPaintDevice& device, gpu::TaskControl* control)
{
    device.setPageLayout(m_layout.pageLayout());
    QPainter painter(&device);
    const double dpi = device.logicalDpiX();
    painter.scale(dpi / 72.0, dpi / 72.0);
    const std::size_t pages = m_layout.pageCount();
    for (std::size_t p = 0; p < pages; ++p) {
        if (control) {
            control->throwIfCancelled();
            control->report(double(p) / double(pages), "page");
        }
        if (p > 0)
            device.newPage();
        paintPage(painter, p, std::min(dpi, double(m_layout.settings().dpi)));
    }
    if (control)
        control->report(1.0, "page");
}

void ManualPrinter::print(QPrinter& printer, gpu::TaskControl* control)
{
    printer.setFullPage(true);  // the layout keeps its own margins
    print(static_cast<QPagedPaintDevice&>(printer), control);
}

void ManualPrinter::writePdf(const QString& path, gpu::TaskControl* control)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        throw ManualExportError(tr("%1: cannot write (%2)").arg(path, file.errorString()).toStdString());
    {
        QPdfWriter writer(&file);
        writer.setResolution(m_layout.settings().dpi);
        writer.setTitle(m_title);
        writer.setCreator(QStringLiteral("Unbolt"));
        try {
            print(writer, control);
        } catch (const gpu::Cancelled&) {
            file.cancelWriting();
            throw;
        }
    }
    if (!file.commit())
        throw ManualExportError(tr("%1: cannot write (%2)").arg(path, file.errorString()).toStdString());
}

QStringList ManualPrinter::writeStepImages(const QString& folder, ImageFormat format, double dpi,
                                           gpu::TaskControl* control)
{
    if (!QDir().mkpath(folder))
        throw ManualExportError(tr("%1: cannot make the folder").arg(folder).toStdString());
    const int digits = std::max(2, int(QString::number(m_steps.size()).size()));
    const QString suffix = format == ImageFormat::Png ? QStringLiteral("png") : QStringLiteral("svg");
    QStringList written;
    for (std::size_t s = 0; s < m_steps.size(); ++s) {
        if (control) {
            control->throwIfCancelled();
            control->report(double(s) / double(m_steps.size()), "step");
        }
        const QString path = QDir(folder).filePath(
            QStringLiteral("step-%1.%2").arg(m_steps[s].number, digits, 10, QLatin1Char('0')).arg(suffix));
        if (format == ImageFormat::Png) {
            if (!stepImage(s, dpi).save(path, "PNG"))
                throw ManualExportError(tr("%1: cannot write").arg(path).toStdString());
        } else {
            QSvgGenerator svg;
            svg.setFileName(path);
            svg.setSize(kStepSheetSize.toSize());
            svg.setViewBox(QRectF(QPointF(0, 0), kStepSheetSize));
            svg.setTitle(m_steps[s].title);
            svg.setDescription(tr("%1, step %2").arg(m_title).arg(m_steps[s].number));
            QPainter painter;
            if (!painter.begin(&svg))
                throw ManualExportError(tr("%1: cannot write").arg(path).toStdString());
            painter.fillRect(QRectF(QPointF(0, 0), kStepSheetSize), Qt::white);
            paintStep(painter, m_steps[s], QRectF(QPointF(0, 0), kStepSheetSize).adjusted(6, 6, -6, -6), dpi);
            painter.end();
        }
        written << path;
    }
    if (control)
        control->report(1.0, "step");
    return written;
}

QImage ManualPrinter::pageImage(std::size_t page, double dpi)
{
    const QSizeF points = m_layout.pageSize();
    QImage image(QSize(int(std::lround(points.width() * dpi / 72.0)), int(std::lround(points.height() * dpi / 72.0))),
                 QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    painter.scale(dpi / 72.0, dpi / 72.0);
    paintPage(painter, page, dpi);
    return image;
}

QImage ManualPrinter::stepImage(std::size_t step, double dpi)
{
    QImage image(pixelsFor(kStepSheetSize, dpi), QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    painter.scale(double(image.width()) / kStepSheetSize.width(), double(image.height()) / kStepSheetSize.height());
    paintStep(painter, m_steps[step], QRectF(QPointF(0, 0), kStepSheetSize).adjusted(6, 6, -6, -6), dpi);
    return image;
}

void ManualPrinter::paintPage(QPainter& painter, std::size_t index, double dpi)
{
    const ManualPage& page = m_layout.pages()[index];
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    painter.fillRect(QRectF(QPointF(0, 0), m_layout.pageSize()), Qt::white);
    switch (page.kind) {
    case ManualPageKind::Cover:
        paintCover(painter, page, dpi);
        break;
    case ManualPageKind::Materials:
        paintMaterials(painter, page, m_layout.materialsRect(page.kind), dpi);
        break;
    case ManualPageKind::Steps:
        for (std::size_t cell = 0; cell < page.steps.size(); ++cell)
            paintStep(painter, m_steps[page.steps[cell]], m_layout.cellRect(cell), dpi);
        break;
    }
    paintFooter(painter, page);
    painter.restore();
}

void ManualPrinter::paintCover(QPainter& painter, const ManualPage& page, double dpi)
{
    const QRectF title = m_layout.coverTitleRect();
    painter.setPen(kInk);
    painter.setFont(manualFont(30, true));
    painter.drawText(QRectF(title.left(), title.top(), title.width(), 40), Qt::AlignLeft | Qt::AlignBottom, m_title);
    const bool assembling = m_layout.settings().order == model::PresentationOrder::Assembly;
    painter.setPen(kMutedInk);
    painter.setFont(manualFont(13));
    const QString kind = assembling ? tr("Assembly instructions") : tr("Disassembly instructions");
    const QString counts = tr("%1 steps · %2 parts").arg(m_steps.size()).arg(m_project->data().assembly.parts.size());
    painter.drawText(QRectF(title.left(), title.top() + 46, title.width(), 20), Qt::AlignLeft | Qt::AlignVCenter,
                     kind + QStringLiteral("  ·  ") + counts);
    painter.fillRect(QRectF(title.left(), title.bottom() - 8, title.width(), 3), kAccent);

    const QRectF picture = m_layout.coverPictureRect().adjusted(0, 4, 0, -4);
    paintPicture(painter, assembledPicture(m_project->data().assembly), picture, dpi);
    paintMaterials(painter, page, m_layout.materialsRect(ManualPageKind::Cover), dpi);
}

void ManualPrinter::paintMaterials(QPainter& painter, const ManualPage& page, const QRectF& area, double dpi)
{
    if (page.entryCount == 0)
        return;
    painter.setPen(kInk);
    painter.setFont(manualFont(14, true));
    const QString heading =
        page.kind == ManualPageKind::Cover ? tr("Bill of materials") : tr("Bill of materials (continued)");
    painter.drawText(QRectF(area.left(), area.top(), area.width(), ManualLayout::kMaterialHeadingHeight - 6),
                     Qt::AlignLeft | Qt::AlignVCenter, heading);
    painter.setPen(QPen(kRule, 0.75));
    painter.drawLine(QPointF(area.left(), area.top() + ManualLayout::kMaterialHeadingHeight - 4),
                     QPointF(area.right(), area.top() + ManualLayout::kMaterialHeadingHeight - 4));
    const std::size_t perColumn = (page.entryCount + 1) / 2;
    const double columnWidth = (area.width() - 16) / 2;
    const double row = ManualLayout::kMaterialRowHeight;
    for (std::size_t i = 0; i < page.entryCount; ++i) {
        const ManualPartEntry& entry = m_materials[page.firstEntry + i];
        const double x = area.left() + double(i / perColumn) * (columnWidth + 16);
        const double y = area.top() + ManualLayout::kMaterialHeadingHeight + double(i % perColumn) * row;
        const QRectF thumbnail(x, y + 2, row - 4, row - 4);
        paintThumbnail(painter, entry.part, thumbnail, dpi);
        painter.setPen(kInk);
        painter.setFont(manualFont(11, true));
        const QRectF count(thumbnail.right() + 6, y, 34, row);
        painter.drawText(count, Qt::AlignRight | Qt::AlignVCenter, QStringLiteral("%1×").arg(entry.count));
        painter.setFont(manualFont(11));
        const QRectF name(count.right() + 8, y, x + columnWidth - count.right() - 8, row);
        painter.drawText(name, Qt::AlignLeft | Qt::AlignVCenter,
                         painter.fontMetrics().elidedText(entry.name, Qt::ElideRight, int(name.width())));
    }
}

void ManualPrinter::paintFooter(QPainter& painter, const ManualPage& page)
{
    const QRectF footer = m_layout.footerRect();
    painter.setPen(QPen(kRule, 0.75));
    painter.drawLine(QPointF(footer.left(), footer.top() + 8), QPointF(footer.right(), footer.top() + 8));
    painter.setPen(kMutedInk);
    painter.setFont(manualFont(9));
    const QRectF text = footer.adjusted(0, 10, 0, 0);
    painter.drawText(text, Qt::AlignLeft | Qt::AlignVCenter, m_title);
    painter.drawText(text, Qt::AlignRight | Qt::AlignVCenter,
                     tr("Page %1 of %2").arg(page.number).arg(m_layout.pageCount()));
}

void ManualPrinter::paintStep(QPainter& painter, const ManualStep& step, const QRectF& cell, double dpi)
{
    painter.save();
    painter.setPen(QPen(kRule, 0.75));
    painter.setBrush(Qt::NoBrush);
    painter.drawRoundedRect(cell, 5, 5);
    const QRectF inner = cell.adjusted(10, 8, -10, -8);

    // The number, large, with the title beside it.
    painter.setPen(kAccent);
    painter.setFont(manualFont(28, true));
    const QString number = QString::number(step.number);
    const double numberWidth = std::max(34.0, double(painter.fontMetrics().horizontalAdvance(number)) + 8);
    const QRectF numberRect(inner.left(), inner.top(), numberWidth, 34);
    painter.drawText(numberRect, Qt::AlignLeft | Qt::AlignVCenter, number);
    const QRectF row(numberRect.right() + 4, inner.top(), inner.right() - numberRect.right() - 4, 34);
    const double tools = step.tools.empty() ? 0.0 : paintToolIcons(painter, row, step.tools) + 6;
    painter.setPen(kInk);
    painter.setFont(manualFont(11, true));
    const QRectF titleRect(row.left(), row.top(), row.width() - tools, row.height());
    const QString title = painter.fontMetrics().elidedText(step.title, Qt::ElideRight, int(2 * titleRect.width() - 20));
    painter.drawText(titleRect, Qt::AlignLeft | Qt::AlignVCenter | Qt::TextWordWrap, title);

    // The parts this step moves, then the notes at the bottom; the picture takes what is left.
    const QRectF strip(inner.left(), numberRect.bottom() + 4, inner.width(), kPartsStripHeight);
    paintPartsStrip(painter, step.parts, strip, dpi);
    double notesHeight = 0;
    if (!step.notes.isEmpty()) {
        painter.setFont(manualFont(9, false, true));
        const QRectF bound =
            painter.boundingRect(QRectF(0, 0, inner.width() - 10, 1000), Qt::AlignLeft | Qt::TextWordWrap, step.notes);
        notesHeight = std::min(bound.height(), 0.3 * inner.height()) + 6;
        const QRectF notes(inner.left() + 10, inner.bottom() - notesHeight + 6, inner.width() - 10, notesHeight - 6);
        painter.fillRect(QRectF(inner.left(), notes.top(), 2.5, notes.height()), kAccent);
        painter.setPen(kInk);
        painter.drawText(notes, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, step.notes);
    }
    const QRectF picture(inner.left(), strip.bottom() + 6, inner.width(),
                         inner.bottom() - notesHeight - strip.bottom() - 6);
    if (picture.height() > 10 && step.presented < m_presentation.size()) {
        const model::Assembly& assembly = m_project->data().assembly;
        SequencePicture diagram = stepPicture(assembly, m_presentation, step.presented, step.display, step.callouts);
        if (step.closeUp && m_presentation.step(step.presented).small) {
            diagram.halos = m_presentation.step(step.presented).parts;
            diagram.closeUp = diagram.halos;
        }
        // The step's own camera for its picture only: the cover and the thumbnails keep theirs.
        const Camera before = m_renderer->view().camera();
        const QSize pixels = pixelsFor(picture.size(), dpi);
        m_renderer->view().resize(pixels);
        m_renderer->showStep(step.camera, defaultStepFraming(m_presentation, step.presented, diagram.bounds));
        paintPicture(painter, diagram, picture, dpi, Framing::Kept);
        m_renderer->view().camera() = before;
    }
    painter.restore();
}

void ManualPrinter::paintPartsStrip(QPainter& painter, const std::vector<ManualPartEntry>& parts, const QRectF& strip,
                                    double dpi)
{
    painter.setPen(Qt::NoPen);
    painter.setBrush(kPanel);
    painter.drawRoundedRect(strip, 4, 4);
    // Wide entries (thumbnail, count and name beside it) while they fit, else narrow ones.
    const double entryWidth =
        double(parts.size()) * kWideEntryWidth <= strip.width() - 8 ? kWideEntryWidth : kEntryWidth;
    const std::size_t fit = std::max<std::size_t>(1, std::size_t((strip.width() - 8) / entryWidth));
    const std::size_t shown = parts.size() > fit ? fit - 1 : parts.size();
    for (std::size_t i = 0; i < shown; ++i) {
        const ManualPartEntry& entry = parts[i];
        const QRectF slot(strip.left() + 4 + double(i) * entryWidth, strip.top() + 2, entryWidth, strip.height() - 4);
        const QRectF thumbnail(slot.left() + 2, slot.top() + 1, 30, 30);
        paintThumbnail(painter, entry.part, thumbnail, dpi);
        painter.setPen(kInk);
        const bool wide = entryWidth == kWideEntryWidth;
        const QRectF text = wide ? QRectF(thumbnail.right() + 5, thumbnail.top(), slot.right() - thumbnail.right() - 8,
                                          thumbnail.height())
                                 : QRectF(slot.left() + 2, thumbnail.bottom() + 1, slot.width() - 6,
                                          slot.bottom() - thumbnail.bottom());
        painter.setFont(manualFont(10, true));
        if (wide)
            painter.drawText(QRectF(text.left(), text.top(), text.width(), 0.5 * text.height()),
                             Qt::AlignLeft | Qt::AlignBottom, QStringLiteral("%1×").arg(entry.count));
        else
            painter.drawText(QRectF(thumbnail.right() + 1, thumbnail.top(), slot.right() - thumbnail.right() - 2, 30),
                             Qt::AlignLeft | Qt::AlignBottom, QStringLiteral("%1×").arg(entry.count));
        painter.setFont(manualFont(wide ? 8 : 7));
        const QRectF name = wide ? QRectF(text.left(), text.center().y() + 1, text.width(), 0.5 * text.height()) : text;
        painter.drawText(name, Qt::AlignLeft | Qt::AlignTop,
                         painter.fontMetrics().elidedText(entry.name, Qt::ElideRight, int(name.width())));
    }
    if (shown < parts.size()) {
        int more = 0;
        for (std::size_t i = shown; i < parts.size(); ++i)
            more += parts[i].count;
        painter.setPen(kMutedInk);
        painter.setFont(manualFont(10, true));
        painter.drawText(
            QRectF(strip.left() + 4 + double(shown) * kEntryWidth, strip.top(), kEntryWidth, strip.height()),
            Qt::AlignCenter, tr("+%1 more").arg(more));
    }
}

void ManualPrinter::paintPicture(QPainter& painter, const SequencePicture& picture, const QRectF& target, double dpi,
                                 Framing framing)
{
    if (!m_renderer->isValid() || target.isEmpty())
        return;
    const QSize pixels = pixelsFor(target.size(), dpi);
    if (framing == Framing::Fit) {
        m_renderer->view().resize(pixels);
        m_renderer->frame(picture.bounds);
    }
    QRect inset;
    const QImage image = m_renderer->renderShaded(picture, pixels, &inset);
    if (image.isNull())
        return;
    painter.drawImage(target, image);
    // Guides and arrows as vector paths in the image's pixels, kept off the close-up inset.
    painter.save();
    painter.translate(target.topLeft());
    painter.scale(target.width() / pixels.width(), target.height() / pixels.height());
    QRegion clip(QRect(QPoint(0, 0), pixels));
    if (!inset.isNull())
        clip -= QRegion(inset);
    painter.setClipRegion(clip);
    painter.setRenderHint(QPainter::Antialiasing);
    m_renderer->drawGuides(painter, picture, 0.8 * pixels.width() / target.width());
    painter.restore();
}

void ManualPrinter::paintThumbnail(QPainter& painter, std::uint32_t part, const QRectF& target, double dpi)
{
    painter.save();
    painter.setPen(QPen(kRule, 0.5));
    painter.setBrush(Qt::white);
    painter.drawRoundedRect(target, 3, 3);
    const model::Assembly& assembly = m_project->data().assembly;
    auto found = m_thumbnails.find(part);
    if (found == m_thumbnails.end() && m_renderer->isValid() && part < assembly.parts.size()) {
        SequencePicture alone;
        alone.poses.resize(assembly.parts.size());
        for (model::PartPose& pose : alone.poses)
            pose.present = false;
        alone.poses[part].present = true;
        alone.bounds = model::worldBoundingBox(assembly, assembly.parts[part]);
        const QSize pixels = pixelsFor(QSizeF(kThumbnailPoints, kThumbnailPoints), dpi);
        m_renderer->view().resize(pixels);
        m_renderer->frame(alone.bounds);
        found = m_thumbnails.emplace(part, m_renderer->render(alone, pixels)).first;
    }
    if (found != m_thumbnails.end() && !found->second.isNull())
        painter.drawImage(target.adjusted(1.5, 1.5, -1.5, -1.5), found->second);
    painter.restore();
}

}  // namespace unbolt::views
