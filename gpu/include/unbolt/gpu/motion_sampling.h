// On-demand blocking (DESIGN.md §4): dense, depth and dual samples of a fused group of parts
// moving as one along the group's own principal axes, and cascaded paths the user draws,
// tested against the C-space obstacles of the parts that remain.
#pragma once

#include "unbolt/gpu/cspace_primitives.h"
#include "unbolt/gpu/motion_queries.h"
#include "unbolt/gpu/prepared_geometry.h"
#include "unbolt/gpu/scene.h"
#include "unbolt/gpu/thread_pool.h"

#include <limits>
#include <span>
#include <vector>

namespace unbolt::gpu {

// One straight piece of a cascaded path: `length` along the unit `direction`; the last
// segment of a path usually has length infinity ("to infinity").
struct PathSegment {
    Eigen::Vector3d direction = Eigen::Vector3d::UnitX();
    double length = std::numeric_limits<double>::infinity();
};

// The principal directions of a group moving as one: R·frame of its geometry for a single
// part (as the store has them), else the principal frame of the union of the members' world
// surfaces (their own frames do not apply to the group).
MotionAxes unitAxes(const Scene& scene, const std::vector<PreparedGeometry>& geometries,
                    std::span<const std::uint32_t> members);

// A group's dense, depth and dual blocking against each non-member, computed on demand.
struct UnitBlocking {
    std::vector<std::uint32_t> members;
    MotionAxes axes;
    DirectedRecords records;  // by blocker; only blockers that block something

    MotionQueries queries(const MotionLayout& layout) const { return {layout, axes, records.range()}; }
};

// Samples `members` moving as one against every non-member with present[p] (all when
// `present` is empty). A member's own blocking by another member is ignored; the unit's
// blocking by B is the OR over members (depths: the nearest).
UnitBlocking sampleUnit(const Scene& scene, const std::vector<PreparedGeometry>& geometries, const MotionLayout& layout,
                        std::span<const std::uint32_t> members, const std::vector<char>& present = {},
                        const PrimitiveOptions& options = {}, ThreadPool* pool = nullptr);

// The non-members (with present[p]) that block each segment of a path of `members` moving as
// one: segment j starts where the earlier segments end and is tested as a segment (a ray when
// its length is infinite) against every primitive (no culling: a segment need not leave M).
std::vector<std::vector<std::uint32_t>>
pathBlockers(const Scene& scene, const std::vector<PreparedGeometry>& geometries,
             std::span<const std::uint32_t> members, std::span<const PathSegment> path,
             const std::vector<char>& present = {}, const PrimitiveOptions& options = {}, ThreadPool* pool = nullptr);

}  // namespace unbolt::gpu
