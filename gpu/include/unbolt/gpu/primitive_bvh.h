// A bounding-volume hierarchy over one catalog entry's C-space primitives, answering the ray
// queries of every sampler: coverage (any hit, back faces culled), first hit (depths) and the
// list of hit-free candidates. Plain arrays, so the CUDA backend can copy them as they are.
#pragma once

#include "unbolt/gpu/cspace_primitives.h"
#include "unbolt/gpu/ray_primitive.h"

#include <cstdint>
#include <vector>

namespace unbolt::gpu {

struct PackedPrimitive {
    double corners[4][3];
    double normal[3];
    std::uint8_t cornerCount;
    std::uint8_t twoSided;
};

struct PrimitiveBvhNode {
    double lo[3], hi[3];
    std::uint32_t first;  // leaf: first primitive; inner: left child (right child = first + 1)
    std::uint32_t count;  // primitives in a leaf; 0 for inner nodes
};

// Which primitives a query considers, relative to the ray's origin o:
// Coverage keeps those facing away from o (n·(x₀ − o) > 0) — a ray entering M also leaves it
// through such a primitive; Entering keeps those facing o (first-hit depths); All keeps all.
enum class Culling : std::uint8_t { All, Coverage, Entering };

class PrimitiveBvh {
public:
    PrimitiveBvh() = default;
    explicit PrimitiveBvh(const std::vector<CSpacePrimitive>& primitives);

    bool empty() const { return m_primitives.empty(); }
    std::size_t size() const { return m_primitives.size(); }
    const std::vector<PackedPrimitive>& primitives() const { return m_primitives; }
    const std::vector<PrimitiveBvhNode>& nodes() const { return m_nodes; }

    // True when the ray origin + t·direction (t > 0) hits a primitive that `culling` keeps.
    bool anyHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, Culling culling) const;
    // The smallest t > 0 of such a hit, or infinity.
    double firstHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, Culling culling) const;
    // Hits with t ∈ (0, maxT]: true when one exists (segments of cascaded paths).
    bool hitWithin(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double maxT, Culling culling) const;

private:
    template <bool First>
    double traverse(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double maxT,
                    Culling culling) const;

    std::vector<PackedPrimitive> m_primitives;
    std::vector<PrimitiveBvhNode> m_nodes;
};

// Whether a primitive takes part in a query from `origin` (shared with the CUDA backend).
UNBOLT_HOST_DEVICE inline bool keepPrimitive(const PackedPrimitive& p, const double origin[3], Culling culling)
{
    if (culling == Culling::All || p.twoSided)
        return true;
    const double offset = p.normal[0] * (p.corners[0][0] - origin[0]) + p.normal[1] * (p.corners[0][1] - origin[1]) +
                          p.normal[2] * (p.corners[0][2] - origin[2]);
    return culling == Culling::Coverage ? offset > 0 : offset < 0;
}

}  // namespace unbolt::gpu
