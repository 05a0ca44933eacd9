// Filling the render list from the assembly (see render_list.h).
#include "unbolt/views/render_list.h"

#include "unbolt/views/part_selection.h"

#include <algorithm>

namespace unbolt::views {
namespace {

PartDisplay displayOf(const std::vector<PartDisplay>& display, std::uint32_t part)
{
    return part < display.size() ? display[part] : PartDisplay::Shown;
}

InstanceData instanceData(const model::Part& part, std::uint32_t index, const Eigen::Vector3d& offset)
{
    InstanceData data{};
    for (int i = 0; i < 3; ++i) {
        data.axisX[i] = float(part.transform.rotation(i, 0));
        data.axisY[i] = float(part.transform.rotation(i, 1));
        data.axisZ[i] = float(part.transform.rotation(i, 2));
        data.translation[i] = float(part.transform.translation[i] + offset[i]);
    }
    std::copy(part.colour.begin(), part.colour.end(), data.colour);
    data.part = index;
    return data;
}

bool contains(const std::vector<std::uint32_t>& sorted, std::uint32_t part)
{
    return std::binary_search(sorted.begin(), sorted.end(), part);
}

// Appends the batches of the parts in `parts` (already in geometry order).
void appendBatches(const model::Assembly& assembly, const std::vector<std::uint32_t>& parts,
                   const PartSelection* selection, const std::vector<Eigen::Vector3d>& offsets, RenderList& list,
                   std::vector<RenderBatch>& batches)
{
    for (std::uint32_t index : parts) {
        const model::Part& part = assembly.parts[index];
        const auto first = std::uint32_t(list.instances.size());
        if (batches.empty() || batches.back().geometry != part.geometry)
            batches.push_back({part.geometry, first, 0});
        ++batches.back().count;
        list.instances.push_back(
            instanceData(part, index, index < offsets.size() ? offsets[index] : Eigen::Vector3d::Zero()));
        std::uint32_t state = 0;
        if (selection) {
            if (selection->isSelected(index))
                state |= InstanceSelected;
            if (selection->hovered() == index)
                state |= InstanceHovered;
            if (contains(selection->highlighted(), index))
                state |= InstanceHighlighted;
        }
        list.states.push_back(state);
    }
}

}  // namespace

bool isPartDrawn(const model::Assembly& assembly, const std::vector<PartDisplay>& display, std::uint32_t part)
{
    if (part >= assembly.parts.size())
        return false;
    const model::Part& p = assembly.parts[part];
    return p.visible && p.geometry >= 0 && std::size_t(p.geometry) < assembly.geometries.size() &&
           displayOf(display, part) != PartDisplay::Hidden;
}

void fillRenderList(const model::Assembly& assembly, const std::vector<PartDisplay>& display,
                    const PartSelection* selection, RenderList& list, const std::vector<Eigen::Vector3d>& offsets)
{
    list.instances.clear();
    list.states.clear();
    list.opaque.clear();
    list.translucent.clear();
    std::vector<std::uint32_t> opaque;
    std::vector<std::uint32_t> translucent;
    for (std::uint32_t part = 0; part < assembly.parts.size(); ++part) {
        if (!isPartDrawn(assembly, display, part))
            continue;
        (displayOf(display, part) == PartDisplay::Faded ? translucent : opaque).push_back(part);
    }
    // Stable, so instances of one geometry keep part order and frames compare equal.
    const auto byGeometry = [&](std::uint32_t a, std::uint32_t b) {
        return assembly.parts[a].geometry < assembly.parts[b].geometry;
    };
    std::stable_sort(opaque.begin(), opaque.end(), byGeometry);
    std::stable_sort(translucent.begin(), translucent.end(), byGeometry);
    list.instances.reserve(opaque.size() + translucent.size());
    list.states.reserve(opaque.size() + translucent.size());
    appendBatches(assembly, opaque, selection, offsets, list, list.opaque);
    appendBatches(assembly, translucent, selection, offsets, list, list.translucent);
}

}  // namespace unbolt::views
