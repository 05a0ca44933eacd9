// A bounding-volume hierarchy over one catalog entry's C-space primitives, answering the ray
// queries of every sampler: coverage (any hit, back faces culled), first hit (depths) and the
// list of hit-free candidates. Plain arrays, so the CUDA backend can copy them as they are.
#pragma once

#include "unbolt/gpu/bvh_traversal.h"
#include "unbolt/gpu/cspace_primitives.h"

#include <cstdint>
#include <vector>

namespace unbolt::gpu {

class PrimitiveBvh {
public:
    PrimitiveBvh() = default;
    explicit PrimitiveBvh(std::vector<CSpacePrimitive> primitives);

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
    // answerRay() for each query (the CPU executor of ray batches).
    void answer(const RayQuery* queries, std::size_t count, double* results) const;

private:
    double traverse(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double maxT, Culling culling,
                    bool first) const;

    std::vector<PackedPrimitive> m_primitives;
    std::vector<PrimitiveBvhNode> m_nodes;
};

}  // namespace unbolt::gpu
