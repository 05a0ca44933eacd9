// A bounding-volume hierarchy over one catalog entry's C-space primitives, answering the ray
// queries of every sampler: coverage (any hit, back faces culled), first hit (depths) and the
// list of hit-free candidates. Plain arrays, so the CUDA backend can copy them as they are.
#pragma once

#include "unbolt/gpu/bvh_traversal.h"
#include "unbolt/gpu/cspace_primitives.h"
#include "unbolt/gpu/large_buffer.h"

#include <cstdint>
#include <vector>

namespace unbolt::gpu {

// How the tree is split. Either answers every ray the same; they differ in speed. Surface-area
// splits answer rays about twice as fast, Morton order builds two to three times faster: the
// better choice where an entry's rays are few for its primitives (one pair of big parts).
enum class BvhBuild : std::uint8_t { SurfaceArea, Morton };

// A primitive as the tree keeps it (and the CUDA backend copies it).
PackedPrimitive packedPrimitive(const CSpacePrimitive& primitive);

class PrimitiveBvh {
public:
    // Trees of more primitives than this are built on threads of their own, in subtrees cut by
    // the primitives alone: the same tree on every machine, whatever its number of cores.
    static constexpr std::size_t kParallelAbove = std::size_t(1) << 20;

    PrimitiveBvh() = default;
    explicit PrimitiveBvh(LargeVector<CSpacePrimitive> primitives, BvhBuild build = BvhBuild::SurfaceArea,
                          std::size_t parallelAbove = kParallelAbove);

    bool empty() const { return m_primitives.empty(); }
    std::size_t size() const { return m_primitives.size(); }
    const LargeVector<PackedPrimitive>& primitives() const { return m_primitives; }
    const LargeVector<PrimitiveBvhNode>& nodes() const { return m_nodes; }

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

    LargeVector<PackedPrimitive> m_primitives;
    LargeVector<PrimitiveBvhNode> m_nodes;
};

}  // namespace unbolt::gpu
