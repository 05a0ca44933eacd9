// The render list: what one frame of the viewport draws, filled from the assembly, the view's
// hide/fade state and the selection each frame. Plain data (no GL): parts are grouped into
// batches of one geometry, each instance carrying its transform, colour, part id and state, so
// the renderer draws a batch with one instanced call and uploads instance data only when it
// differs from the last frame's.
#pragma once

#include "unbolt/model/assembly.h"

#include <cstdint>
#include <vector>

namespace unbolt::views {

class PartSelection;

// How the view shows a part (on top of Part::visible, which hides it in any case).
enum class PartDisplay : std::uint8_t { Shown, Faded, Hidden };

// The state bits of an instance, as the shaders read them.
enum InstanceStateBit : std::uint32_t {
    InstanceSelected = 1u << 0,
    InstanceHovered = 1u << 1,
    InstanceHighlighted = 1u << 2,
};

// Per-instance vertex attributes: the part's rigid transform (rotation columns, translation),
// its linear RGBA colour and its index in Assembly::parts.
struct InstanceData {
    float axisX[3];
    float axisY[3];
    float axisZ[3];
    float translation[3];
    float colour[4];
    std::uint32_t part;
};

// Instances [first, first + count) of one geometry.
struct RenderBatch {
    int geometry = -1;
    std::uint32_t first = 0;
    std::uint32_t count = 0;
};

struct RenderList {
    // Opaque instances first (grouped by geometry), then translucent (faded) ones.
    std::vector<InstanceData> instances;
    std::vector<std::uint32_t> states;  // InstanceStateBit flags, one per instance
    std::vector<RenderBatch> opaque;
    std::vector<RenderBatch> translucent;
};

// What the last frame (or pick) drawing a render list cost, for tests and the status bar.
struct FrameStatistics {
    std::size_t uploadedBytes = 0;  // geometry and instance data sent to the GPU
    int drawCalls = 0;
    std::size_t triangles = 0;
};

// `display` has one entry per part (missing entries count as Shown). Selection state comes
// from `selection` (may be null). `offsets` (one per part, or empty) translate parts from their
// assembled pose, as the sequence views show them.
void fillRenderList(const model::Assembly& assembly, const std::vector<PartDisplay>& display,
                    const PartSelection* selection, RenderList& list, const std::vector<Eigen::Vector3d>& offsets = {});

// Whether the part is drawn at all (its own visibility and the view's hide state).
bool isPartDrawn(const model::Assembly& assembly, const std::vector<PartDisplay>& display, std::uint32_t part);

}  // namespace unbolt::views
