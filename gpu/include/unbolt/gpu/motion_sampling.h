// On-demand blocking (DESIGN.md §4): dense, depth and dual samples of a fused group of parts
// moving as one along the group's own principal axes, and cascaded paths the user draws,
// tested against the C-space obstacles of the parts that remain.
#pragma once

#include "unbolt/gpu/cspace_primitives.h"
#include "unbolt/gpu/motion_queries.h"
#include "unbolt/gpu/prepared_geometry.h"
#include "unbolt/gpu/scene.h"
#include "unbolt/gpu/thread_pool.h"

#include <cstddef>
#include <deque>
#include <future>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <utility>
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

class PrimitiveBvh;

// Pair BVHs kept between on-demand queries and shared, as the catalog shares entries
// (constellation_catalog.h), by pairs whose obstacle is the same up to a rigid motion: a pair
// (m, b) uses the BVH of the first ordered pair (a, c), by index, with the same two geometries
// and ‖K_ac − K_mb‖_F · radius(G_c) ≤ `tolerance` (itself when there is none earlier). That is
// a function of the pair alone, so answers never depend on which groups were asked before,
// and congruent fused groups (a tower's lamps) build their BVHs once. At most `byteLimit` is
// held (the oldest go first and are rebuilt when asked again). Thread-safe.
class SharedPairBvhs {
public:
    SharedPairBvhs(const Scene& scene, const std::vector<PreparedGeometry>& geometries, PrimitiveOptions options,
                   double tolerance, std::size_t byteLimit = std::size_t(1) << 30);
    ~SharedPairBvhs();

    // The pair whose BVH (moving, blocker) uses, and that BVH.
    std::pair<std::uint32_t, std::uint32_t> representative(std::uint32_t moving, std::uint32_t blocker) const;
    std::shared_ptr<const PrimitiveBvh> bvh(std::pair<std::uint32_t, std::uint32_t> representative);
    double tolerance() const { return m_tolerance; }

    std::size_t built() const;  // BVHs built so far (each once, rebuilds after eviction included)
    std::size_t reused() const;

private:
    using PairKey = std::pair<std::uint32_t, std::uint32_t>;
    const Scene* m_scene;
    const std::vector<PreparedGeometry>* m_geometries;
    PrimitiveOptions m_options;
    double m_tolerance;
    std::size_t m_byteLimit;
    std::vector<std::vector<std::uint32_t>> m_partsOfGeometry;  // ascending
    std::vector<double> m_radii;                                // per geometry
    mutable std::mutex m_mutex;
    std::map<PairKey, std::shared_future<std::shared_ptr<const PrimitiveBvh>>> m_bvhs;  // built or being built
    std::deque<PairKey> m_age;                                                          // built ones, oldest first
    std::size_t m_bytes = 0, m_built = 0, m_reused = 0;
};

// A group's dense, depth and dual blocking against each non-member, computed on demand.
struct UnitBlocking {
    std::vector<std::uint32_t> members;
    MotionAxes axes;
    DirectedRecords records;  // by blocker; only blockers that block something

    MotionQueries queries(const MotionLayout& layout) const { return {layout, axes, records.range()}; }
};

// Samples `members` moving as one against every non-member with present[p] (all when
// `present` is empty). A member's own blocking by another member is ignored; the unit's
// blocking by B is the OR over members (depths: the nearest). With `shared`, pair BVHs come from
// (and stay in) it; it must be made for the same scene, geometries and options.
UnitBlocking sampleUnit(const Scene& scene, const std::vector<PreparedGeometry>& geometries, const MotionLayout& layout,
                        std::span<const std::uint32_t> members, const std::vector<char>& present = {},
                        const PrimitiveOptions& options = {}, ThreadPool* pool = nullptr,
                        SharedPairBvhs* shared = nullptr);

// The non-members (with present[p]) that block each segment of a path of `members` moving as
// one: segment j starts where the earlier segments end and is tested as a segment (a ray when
// its length is infinite) against every primitive (no culling: a segment need not leave M).
// With `shared`, pair BVHs come from (and stay in) it; it must be made for the same scene,
// geometries and options.
std::vector<std::vector<std::uint32_t>>
pathBlockers(const Scene& scene, const std::vector<PreparedGeometry>& geometries,
             std::span<const std::uint32_t> members, std::span<const PathSegment> path,
             const std::vector<char>& present = {}, const PrimitiveOptions& options = {}, ThreadPool* pool = nullptr,
             SharedPairBvhs* shared = nullptr);

}  // namespace unbolt::gpu
