// Dense-cone, depth and dual-translation blocking of one moving unit (a part, or a fused group
// sampled on demand) against the other parts, and the queries the planner asks of it given
// the parts that remain (DESIGN.md §4).
#pragma once

#include "unbolt/gpu/direction_samplers.h"
#include "unbolt/gpu/sample_mask.h"

#include <array>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace unbolt::gpu {

// What one blocker does to one moving unit.
struct DirectedBlocking {
    std::uint32_t blocker = 0;
    std::array<CompactMask, 6> dense;  // over the cone samples around principal direction K
    // Distance along principal direction K (the exact axis) to the first hit; infinity: none.
    std::array<double, 6> depth{infinity(), infinity(), infinity(), infinity(), infinity(), infinity()};
    CompactMask dual;  // secondary blocking over the dual samples j·N + i

    static constexpr double infinity() { return std::numeric_limits<double>::infinity(); }
    bool empty() const;
    bool operator==(const DirectedBlocking&) const = default;
};

// A straight motion from a dense cone.
struct ConeMotion {
    int axis = 0;
    std::uint32_t sample = 0;
    Eigen::Vector3d direction = Eigen::Vector3d::Zero();
};

// A dual translation: `length` along `first` (to midpoint i), then along `second` to infinity.
struct DualMotion {
    int axisA = 0, axisB = 0, midpoint = 0;
    Eigen::Vector3d first = Eigen::Vector3d::Zero();
    double length = 0;
    Eigen::Vector3d second = Eigen::Vector3d::Zero();
};

// Queries over one unit's directed records. `present[p]` says which parts remain (all when
// empty); the unit's own members never appear among the records. Holds references: keep the
// layout, axes and records alive while it is used.
class MotionQueries {
public:
    MotionQueries(const MotionLayout& layout, const MotionAxes& axes, std::span<const DirectedBlocking> records)
        : m_layout(&layout), m_axes(&axes), m_records(records)
    {
    }

    const MotionAxes& axes() const { return *m_axes; }
    const MotionLayout& layout() const { return *m_layout; }
    // The unit's records, by blocker: what a caller that keeps its own present-state needs.
    std::span<const DirectedBlocking> records() const { return m_records; }
    ConeMotion coneSample(int axis, std::uint32_t sample) const;
    DualMotion dualSample(int axisA, int axisB, int midpoint) const;

    // Cone samples around direction K that no present part blocks.
    SampleMask freeConeSamples(int axis, const std::vector<char>& present = {}) const;
    // Along K the unit is free iff some cone sample is free of all present blockers; the motion
    // is the centre sample if free, else the free sample nearest to the axis (ties by id).
    std::optional<ConeMotion> coneMotion(int axis, const std::vector<char>& present = {}) const;
    // The nearest present primary hit along direction K (infinity: none).
    double primaryDepth(int axis, const std::vector<char>& present = {}) const;
    // Midpoints i of pair (Kα, Kβ) with s_i below the nearest present primary hit along Kα
    // and no present secondary blocker at i.
    SampleMask feasibleDualMidpoints(int axisA, int axisB, const std::vector<char>& present = {}) const;
    // Every feasible dual motion, by pair index, then midpoint.
    std::vector<DualMotion> feasibleDualMotions(const std::vector<char>& present = {}) const;

    // Present parts that block cone sample `sample` around K.
    std::vector<std::uint32_t> coneBlockers(int axis, std::uint32_t sample,
                                            const std::vector<char>& present = {}) const;
    // Present parts that make dual midpoint i infeasible: a primary hit along Kα at or before
    // s_i, or a secondary block at i.
    std::vector<std::uint32_t> dualBlockers(int axisA, int axisB, int midpoint,
                                            const std::vector<char>& present = {}) const;

private:
    bool counts(const DirectedBlocking& r, const std::vector<char>& present) const
    {
        return present.empty() || present[r.blocker];
    }

    const MotionLayout* m_layout;
    const MotionAxes* m_axes;
    std::span<const DirectedBlocking> m_records;
};

}  // namespace unbolt::gpu
