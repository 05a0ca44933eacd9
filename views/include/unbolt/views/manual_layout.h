// The page layout of an instruction manual, computed before anything is painted: page size,
// orientation and margins, a cover page (title, the assembled model, the bill of materials, its
// continuation pages when long), then the steps in a grid of cells per page, in disassembly or
// assembly order. Geometry is in points (1/72 inch) from the page's top left corner, so one layout
// serves print, PDF and preview at any resolution. What a page shows of a step comes from one
// struct, ManualStep, filled from the project by manualSteps().
#pragma once

#include "unbolt/model/project_data.h"
#include "unbolt/model/step_presentation.h"

#include <QMarginsF>
#include <QPageLayout>
#include <QPageSize>
#include <QRectF>
#include <QString>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

namespace unbolt::views {

// One line of a parts list: parts of one geometry, shown by one of them.
struct ManualPartEntry {
    QString name;
    int count = 0;
    std::uint32_t part = 0;  // the part whose picture stands for the line
};

// Everything a page shows of one step, filled in manualSteps().
struct ManualStep {
    int number = 0;                     // 1-based, in the manual's order
    std::size_t presented = 0;          // index into the StepPresentation: the action diagram drawn
    QString title;                      // the author's, else what the step does
    QString notes;                      // the author's notes, empty if none
    std::vector<model::ToolUse> tools;  // the author's tools and actions, drawn as icons
    std::vector<ManualPartEntry> parts;
    bool closeUp = true;  // small units get a halo and a close-up inset
    // The author's view of the step: its camera (none: frame the moving parts), callouts and
    // display (the project's default unless the step has its own).
    std::optional<model::StepCamera> camera;
    std::vector<model::Callout> callouts;
    model::StepDisplay display;
};

struct ManualSettings {
    QString title;  // empty: the model's name
    QPageSize pageSize = QPageSize(QPageSize::A4);
    QPageLayout::Orientation orientation = QPageLayout::Portrait;
    QMarginsF marginsMillimetres{15, 15, 15, 15};
    int columns = 2;
    int rows = 2;
    model::PresentationOrder order = model::PresentationOrder::Disassembly;
    int dpi = 300;  // pictures are rendered at this resolution
};

enum class ManualPageKind { Cover, Materials, Steps };

struct ManualPage {
    ManualPageKind kind = ManualPageKind::Steps;
    int number = 0;                  // 1-based
    std::size_t firstEntry = 0;      // Cover, Materials: the first bill-of-materials line shown
    std::size_t entryCount = 0;      // and how many
    std::vector<std::size_t> steps;  // Steps: indices into the manual's steps, by cell
};

class ManualLayout {
public:
    ManualLayout() = default;
    ManualLayout(const ManualSettings& settings, std::size_t stepCount, std::size_t materialCount);

    const ManualSettings& settings() const { return m_settings; }
    const std::vector<ManualPage>& pages() const { return m_pages; }
    std::size_t pageCount() const { return m_pages.size(); }
    // The page in points, oriented; a page layout with no margins (the layout keeps its own).
    QSizeF pageSize() const { return m_pageSize; }
    QPageLayout pageLayout() const;

    QRectF contentRect() const;               // the page within its margins, above the footer
    QRectF footerRect() const;                // page number and title
    QRectF cellRect(std::size_t cell) const;  // a step's cell on a steps page
    // The cover: title block, the assembled picture, the bill of materials below.
    QRectF coverTitleRect() const;
    QRectF coverPictureRect() const;
    QRectF materialsRect(ManualPageKind kind) const;    // Cover or Materials
    static constexpr double kMaterialRowHeight = 34.0;  // points: a thumbnail, count and name
    static constexpr double kMaterialHeadingHeight = 26.0;
    std::size_t materialRowsPerPage(ManualPageKind kind) const;  // both columns together

private:
    ManualSettings m_settings;
    QSizeF m_pageSize;
    std::vector<ManualPage> m_pages;
};

// The bill of materials: one line per distinct geometry (the geometry's name, else the part's),
// in order of first appearance.
std::vector<ManualPartEntry> billOfMaterials(const model::Assembly& assembly);
// The parts of one step, grouped the same way.
std::vector<ManualPartEntry> partsList(const model::Assembly& assembly, const std::vector<std::uint32_t>& parts);
// The presentation a manual shows: the author's arrangement of the sequence (step_authoring.h:
// grouped, merged, reordered steps) in `order`; empty without a sequence.
model::StepPresentation manualPresentation(const model::ProjectData& data, model::PresentationOrder order);
// The manual's steps from the project: one per presented step of manualPresentation(), in its
// order, with the author's titles, notes, tools, cameras, callouts and display (kept by the
// authored step's parts).
std::vector<ManualStep> manualSteps(const model::ProjectData& data, const model::StepPresentation& presentation);

}  // namespace unbolt::views
