// The page layout of instruction manuals (see manual_layout.h).
#include "unbolt/views/manual_layout.h"

#include "unbolt/model/step_authoring.h"
#include "unbolt/model/step_view_commands.h"

#include <QCoreApplication>
#include <QStringList>

#include <algorithm>
#include <cmath>
#include <map>

namespace unbolt::views {
namespace {

constexpr double kPointsPerMillimetre = 72.0 / 25.4;
constexpr double kFooterHeight = 24.0;
constexpr double kCellGap = 14.0;
constexpr double kCoverTitleHeight = 84.0;
constexpr double kCoverPictureShare = 0.46;  // of the content height

QString tr(const char* text)
{
    return QCoreApplication::translate("unbolt::views::ManualLayout", text);
}

}  // namespace

ManualLayout::ManualLayout(const ManualSettings& settings, std::size_t stepCount, std::size_t materialCount)
    : m_settings(settings)
{
    m_settings.columns = std::max(1, m_settings.columns);
    m_settings.rows = std::max(1, m_settings.rows);
    const QSizeF portrait = m_settings.pageSize.size(QPageSize::Point);
    m_pageSize = m_settings.orientation == QPageLayout::Landscape ? portrait.transposed() : portrait;

    ManualPage cover;
    cover.kind = ManualPageKind::Cover;
    cover.entryCount = std::min(materialCount, materialRowsPerPage(ManualPageKind::Cover));
    m_pages.push_back(cover);
    const std::size_t perMaterialsPage = std::max<std::size_t>(1, materialRowsPerPage(ManualPageKind::Materials));
    for (std::size_t first = cover.entryCount; first < materialCount; first += perMaterialsPage) {
        ManualPage page;
        page.kind = ManualPageKind::Materials;
        page.firstEntry = first;
        page.entryCount = std::min(perMaterialsPage, materialCount - first);
        m_pages.push_back(page);
    }
    const std::size_t perPage = std::size_t(m_settings.columns) * std::size_t(m_settings.rows);
    for (std::size_t first = 0; first < stepCount; first += perPage) {
        ManualPage page;
        for (std::size_t s = first; s < std::min(stepCount, first + perPage); ++s)
            page.steps.push_back(s);
        m_pages.push_back(page);
    }
    for (std::size_t p = 0; p < m_pages.size(); ++p)
        m_pages[p].number = int(p + 1);
}

QPageLayout ManualLayout::pageLayout() const
{
    return QPageLayout(m_settings.pageSize, m_settings.orientation, QMarginsF(0, 0, 0, 0), QPageLayout::Point);
}

QRectF ManualLayout::contentRect() const
{
    const QMarginsF m = m_settings.marginsMillimetres * kPointsPerMillimetre;
    return QRectF(m.left(), m.top(), m_pageSize.width() - m.left() - m.right(),
                  m_pageSize.height() - m.top() - m.bottom() - kFooterHeight);
}

QRectF ManualLayout::footerRect() const
{
    const QRectF content = contentRect();
    return QRectF(content.left(), content.bottom(), content.width(), kFooterHeight);
}

QRectF ManualLayout::cellRect(std::size_t cell) const
{
    const QRectF content = contentRect();
    const int columns = m_settings.columns;
    const int rows = m_settings.rows;
    const double width = (content.width() - kCellGap * (columns - 1)) / columns;
    const double height = (content.height() - kCellGap * (rows - 1)) / rows;
    const int column = int(cell % std::size_t(columns));
    const int row = int(cell / std::size_t(columns));
    return QRectF(content.left() + column * (width + kCellGap), content.top() + row * (height + kCellGap), width,
                  height);
}

QRectF ManualLayout::coverTitleRect() const
{
    const QRectF content = contentRect();
    return QRectF(content.topLeft(), QSizeF(content.width(), kCoverTitleHeight));
}

QRectF ManualLayout::coverPictureRect() const
{
    const QRectF content = contentRect();
    return QRectF(content.left(), content.top() + kCoverTitleHeight, content.width(),
                  kCoverPictureShare * content.height());
}

QRectF ManualLayout::materialsRect(ManualPageKind kind) const
{
    const QRectF content = contentRect();
    if (kind != ManualPageKind::Cover)
        return content;
    const double top = coverPictureRect().bottom() + 10.0;
    return QRectF(content.left(), top, content.width(), content.bottom() - top);
}

std::size_t ManualLayout::materialRowsPerPage(ManualPageKind kind) const
{
    const double height = materialsRect(kind).height() - kMaterialHeadingHeight;
    return height <= 0 ? 0 : 2 * std::size_t(std::floor(height / kMaterialRowHeight));
}

namespace {

QString entryName(const model::Assembly& assembly, std::uint32_t part)
{
    const model::Part& p = assembly.parts[part];
    if (p.geometry >= 0 && std::size_t(p.geometry) < assembly.geometries.size() &&
        !assembly.geometries[std::size_t(p.geometry)].name.isEmpty())
        return assembly.geometries[std::size_t(p.geometry)].name;
    return p.name;
}

}  // namespace

std::vector<ManualPartEntry> partsList(const model::Assembly& assembly, const std::vector<std::uint32_t>& parts)
{
    std::vector<ManualPartEntry> entries;
    std::map<int, std::size_t> lineOf;  // by geometry
    for (std::uint32_t part : parts) {
        if (part >= assembly.parts.size())
            continue;
        const int geometry = assembly.parts[part].geometry;
        const auto [it, added] = lineOf.try_emplace(geometry, entries.size());
        if (added)
            entries.push_back({entryName(assembly, part), 0, part});
        ++entries[it->second].count;
    }
    return entries;
}

std::vector<ManualPartEntry> billOfMaterials(const model::Assembly& assembly)
{
    std::vector<std::uint32_t> all(assembly.parts.size());
    for (std::uint32_t p = 0; p < all.size(); ++p)
        all[p] = p;
    return partsList(assembly, all);
}

model::StepPresentation manualPresentation(const model::ProjectData& data, model::PresentationOrder order)
{
    if (!data.sequence)
        return {};
    return model::StepPresentation(data.assembly, model::authoredSequence(data).plan, order);
}

std::vector<ManualStep> manualSteps(const model::ProjectData& data, const model::StepPresentation& presentation)
{
    std::vector<ManualStep> steps;
    if (!data.sequence)
        return steps;
    const model::Assembly& assembly = data.assembly;
    const bool assembling = presentation.order() == model::PresentationOrder::Assembly;
    const model::AuthoredSequence authored = model::authoredSequence(data);
    const std::vector<model::StepSheet> sheets = model::stepSheets(data, authored);
    for (std::size_t i = 0; i < presentation.size(); ++i) {
        const model::PresentedStep& presented = presentation.step(i);
        ManualStep step;
        step.number = int(i + 1);
        step.presented = i;
        step.parts = partsList(assembly, presented.parts);
        const std::optional<std::size_t> sheet = authored.stepOfPresented(presented.planStep);
        if (sheet && *sheet < sheets.size()) {
            const model::StepSheet& s = sheets[*sheet];
            const auto annotation = data.annotations.find(s.parts);
            if (annotation != data.annotations.end() && !annotation->second.title.isEmpty())
                step.title = s.title;  // the author's; else what the step does, below
            step.notes = s.notes;
            step.tools = s.tools;
            const model::StepView view = model::stepViewOf(data, s.parts);
            step.camera = view.camera;
            step.callouts = view.callouts;
        }
        step.display =
            sheet && *sheet < sheets.size() ? model::stepDisplayOf(data, sheets[*sheet].parts) : data.stepDisplay;
        if (step.title.isEmpty()) {
            QStringList names;
            for (const ManualPartEntry& entry : step.parts)
                names << (entry.count > 1 ? QStringLiteral("%1 × %2").arg(entry.count).arg(entry.name) : entry.name);
            step.title = (assembling ? tr("Attach %1") : tr("Remove %1")).arg(names.join(QStringLiteral(", ")));
        }
        steps.push_back(std::move(step));
    }
    return steps;
}

}  // namespace unbolt::views
