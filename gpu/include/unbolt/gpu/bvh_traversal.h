// The flat arrays of a primitive BVH and the one traversal both backends run (DESIGN.md §3):
// the CPU through PrimitiveBvh, the CUDA backend in its kernel. Same operations in the same
// order (no FMA, the same stack discipline), so every ray gets the same answer bit for bit.
// Free of Eigen and of the standard library's algorithms so that nvcc compiles it for the device.
#pragma once

#include "unbolt/gpu/ray_primitive.h"

#include <cstdint>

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

// Whether a primitive takes part in a query from `origin`.
UNBOLT_HOST_DEVICE inline bool keepPrimitive(const PackedPrimitive& p, const double origin[3], Culling culling)
{
    if (culling == Culling::All || p.twoSided)
        return true;
    const double offset = p.normal[0] * (p.corners[0][0] - origin[0]) + p.normal[1] * (p.corners[0][1] - origin[1]) +
                          p.normal[2] * (p.corners[0][2] - origin[2]);
    return culling == Culling::Coverage ? offset > 0 : offset < 0;
}

inline constexpr int kBvhStackDepth = 128;

// Whether the ray o + t·d meets the node's box for some t ∈ [0, limit] (inverse = 1/d).
UNBOLT_HOST_DEVICE inline bool rayMeetsNode(const PrimitiveBvhNode& node, const double o[3], const double d[3],
                                            const double inverse[3], double limit)
{
    double t0 = 0, t1 = limit;
    for (int k = 0; k < 3; ++k) {
        if (d[k] == 0) {
            if (!(o[k] >= node.lo[k] && o[k] <= node.hi[k]))
                return false;
            continue;
        }
        double a = (node.lo[k] - o[k]) * inverse[k], b = (node.hi[k] - o[k]) * inverse[k];
        if (a > b) {
            const double swap = a;
            a = b;
            b = swap;
        }
        t0 = t0 < a ? a : t0;  // std::max(t0, a), NaN keeps t0
        t1 = b < t1 ? b : t1;  // std::min(t1, b), NaN keeps t1
        if (!(t0 <= t1))
            return false;
    }
    return true;
}

// The smallest t ∈ (0, maxT] of a hit (first = true) or the t of any hit found first (first =
// false), or +infinity (passed in as `none`) when nothing that `culling` keeps is hit.
UNBOLT_HOST_DEVICE inline double traverseBvh(const PrimitiveBvhNode* nodes, const PackedPrimitive* primitives,
                                             const double o[3], const double d[3], double maxT, Culling culling,
                                             bool first, double none)
{
    const WatertightRay ray = makeWatertightRay(o, d);
    double inverse[3];
    for (int k = 0; k < 3; ++k)
        inverse[k] = 1.0 / d[k];
    double best = none;
    double limit = maxT;
    std::uint32_t stack[kBvhStackDepth];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const PrimitiveBvhNode& node = nodes[stack[--top]];
        if (!rayMeetsNode(node, o, d, inverse, limit))
            continue;
        if (node.count == 0) {
            stack[top++] = node.first;
            stack[top++] = node.first + 1;
            continue;
        }
        for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
            const PackedPrimitive& p = primitives[i];
            if (!keepPrimitive(p, o, culling))
                continue;
            const double t = primitiveHit(ray, p.corners, p.cornerCount);
            if (t > 0 && t <= limit) {
                if (!first)
                    return t;
                best = t;
                limit = t;
            }
        }
    }
    return best;
}

// One ray of a batch (CPU and CUDA backends answer the same batches).
enum class RayMode : std::uint8_t {
    CoverageAny,    // result 1 when the ray hits a primitive facing away from its origin, else 0
    EnteringFirst,  // result: the first hit t of a primitive facing the origin, or +infinity
};

struct RayQuery {
    double origin[3];
    double direction[3];
    RayMode mode;
};

UNBOLT_HOST_DEVICE inline double answerRay(const PrimitiveBvhNode* nodes, const PackedPrimitive* primitives,
                                           const RayQuery& q, double infinity)
{
    if (q.mode == RayMode::CoverageAny)
        return traverseBvh(nodes, primitives, q.origin, q.direction, infinity, Culling::Coverage, false, infinity) <
                       infinity
                   ? 1.0
                   : 0.0;
    return traverseBvh(nodes, primitives, q.origin, q.direction, infinity, Culling::Entering, true, infinity);
}

}  // namespace unbolt::gpu
