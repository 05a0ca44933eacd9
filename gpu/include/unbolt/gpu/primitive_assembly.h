// How a kept feature pair becomes its C-space primitive (DESIGN.md §3): the FV and VF triangles
// and the EE parallelogram of cspace_primitives.h, built from plain arrays by one fixed order of
// double operations (no FMA), so that the CPU and the CUDA backend build the very same bits.
// Free of Eigen and of the standard library's algorithms so that nvcc compiles it for the device.
#pragma once

#include "unbolt/gpu/bvh_traversal.h"

#include <cmath>
#include <cstdint>

namespace unbolt::gpu {

// A kept feature pair: FV (B's facet, A's vertex), VF (A's facet, B's vertex) or EE (B's edge,
// A's edge with the orientation bits below).
struct FeaturePair {
    std::uint32_t first, second;
};

// The orientation an EE pair was kept with, in the top bits of its second index: the outward
// normal is −m/|m| (m = e_B × e_A) when kEdgeEdgePositive is set, else +m/|m|, and a pair the
// filter could not orient is two-sided.
inline constexpr std::uint32_t kEdgeEdgePositive = 1u << 31;
inline constexpr std::uint32_t kEdgeEdgeTwoSided = 1u << 30;
inline constexpr std::uint32_t kEdgeEdgeIndex = kEdgeEdgeTwoSided - 1;

UNBOLT_HOST_DEVICE inline std::uint32_t orientedEdge(std::uint32_t edge, bool positive, bool negative)
{
    return edge | (positive ? kEdgeEdgePositive : 0u) | (positive == negative ? kEdgeEdgeTwoSided : 0u);
}

// One catalog entry's geometry as generation sees it, A moving and B rotated into A's frame by
// K: three doubles per vertex and normal, three indices per triangle, two per edge.
struct AssemblyArrays {
    const double* aVertices = nullptr;
    const double* bVertices = nullptr;  // K·v
    const std::uint32_t* aTriangles = nullptr;
    const std::uint32_t* bTriangles = nullptr;
    const double* aNormals = nullptr;  // per triangle of A
    const double* bNormals = nullptr;  // K·n per triangle of B
    const std::uint32_t* aEdges = nullptr;
    const std::uint32_t* bEdges = nullptr;
};

namespace assembly {

UNBOLT_HOST_DEVICE inline void difference(const double* x, const double* y, double out[3])
{
    for (int k = 0; k < 3; ++k)
        out[k] = x[k] - y[k];
}

UNBOLT_HOST_DEVICE inline void copy3(const double* x, double out[3])
{
    for (int k = 0; k < 3; ++k)
        out[k] = x[k];
}

}  // namespace assembly

// FV: B's facet f shifted by −(A's vertex v); normal K·n_f.
UNBOLT_HOST_DEVICE inline void faceVertexCorners(const AssemblyArrays& g, std::uint32_t f, std::uint32_t v,
                                                 PackedPrimitive& p)
{
    const double* a = g.aVertices + 3 * std::size_t(v);
    for (int c = 0; c < 3; ++c)
        assembly::difference(g.bVertices + 3 * std::size_t(g.bTriangles[3 * std::size_t(f) + c]), a, p.corners[c]);
    assembly::copy3(p.corners[2], p.corners[3]);
    p.cornerCount = 3;
    p.twoSided = 0;
}

UNBOLT_HOST_DEVICE inline void assembleFaceVertex(const AssemblyArrays& g, FeaturePair pair, PackedPrimitive& p)
{
    faceVertexCorners(g, pair.first, pair.second, p);
    assembly::copy3(g.bNormals + 3 * std::size_t(pair.first), p.normal);
}

// VF: B's vertex w minus A's facet f (−A reverses the facet's orientation); normal −n_f.
UNBOLT_HOST_DEVICE inline void vertexFaceCorners(const AssemblyArrays& g, std::uint32_t f, std::uint32_t w,
                                                 PackedPrimitive& p)
{
    const double* b = g.bVertices + 3 * std::size_t(w);
    const std::uint32_t* t = g.aTriangles + 3 * std::size_t(f);
    assembly::difference(b, g.aVertices + 3 * std::size_t(t[0]), p.corners[0]);
    assembly::difference(b, g.aVertices + 3 * std::size_t(t[2]), p.corners[1]);
    assembly::difference(b, g.aVertices + 3 * std::size_t(t[1]), p.corners[2]);
    assembly::copy3(p.corners[2], p.corners[3]);
    p.cornerCount = 3;
    p.twoSided = 0;
}

UNBOLT_HOST_DEVICE inline void assembleVertexFace(const AssemblyArrays& g, FeaturePair pair, PackedPrimitive& p)
{
    vertexFaceCorners(g, pair.first, pair.second, p);
    const double* n = g.aNormals + 3 * std::size_t(pair.first);
    for (int k = 0; k < 3; ++k)
        p.normal[k] = -n[k];
}

// EE: B's edge (p0, p1) minus A's edge (q0, q1), the parallelogram p0 − q0, p1 − q0, p1 − q1,
// p0 − q1, with the outward normal its orientation bits give (pair.second, see above).
UNBOLT_HOST_DEVICE inline void assembleEdgeEdge(const AssemblyArrays& g, FeaturePair pair, PackedPrimitive& p)
{
    const std::uint32_t eb = pair.first, ea = pair.second & kEdgeEdgeIndex;
    const double* p0 = g.bVertices + 3 * std::size_t(g.bEdges[2 * std::size_t(eb)]);
    const double* p1 = g.bVertices + 3 * std::size_t(g.bEdges[2 * std::size_t(eb) + 1]);
    const double* q0 = g.aVertices + 3 * std::size_t(g.aEdges[2 * std::size_t(ea)]);
    const double* q1 = g.aVertices + 3 * std::size_t(g.aEdges[2 * std::size_t(ea) + 1]);
    double dirB[3], dirA[3];
    assembly::difference(p1, p0, dirB);
    assembly::difference(q1, q0, dirA);
    const double m[3] = {dirB[1] * dirA[2] - dirB[2] * dirA[1], dirB[2] * dirA[0] - dirB[0] * dirA[2],
                         dirB[0] * dirA[1] - dirB[1] * dirA[0]};
    const double length = sqrt((m[0] * m[0] + m[1] * m[1]) + m[2] * m[2]);
    const double sign = (pair.second & kEdgeEdgePositive) ? -1.0 : 1.0;
    for (int k = 0; k < 3; ++k)
        p.normal[k] = sign * m[k] / length;
    assembly::difference(p0, q0, p.corners[0]);
    assembly::difference(p1, q0, p.corners[1]);
    assembly::difference(p1, q1, p.corners[2]);
    assembly::difference(p0, q1, p.corners[3]);
    p.cornerCount = 4;
    p.twoSided = (pair.second & kEdgeEdgeTwoSided) ? 1 : 0;
}

// The entry's primitives in generation order: FV pairs, VF pairs, EE pairs, then the tie covers
// as they were built.
struct AssemblyInput {
    AssemblyArrays arrays;
    const FeaturePair* pairs = nullptr;  // FV, then VF, then EE
    std::size_t faceVertexCount = 0, vertexFaceCount = 0, edgeEdgeCount = 0;
    const PackedPrimitive* covers = nullptr;
    std::size_t coverCount = 0;

    UNBOLT_HOST_DEVICE std::size_t size() const
    {
        return faceVertexCount + vertexFaceCount + edgeEdgeCount + coverCount;
    }
};

// Primitive i of the entry.
UNBOLT_HOST_DEVICE inline void assemblePrimitive(const AssemblyInput& in, std::size_t i, PackedPrimitive& p)
{
    const std::size_t vertexFaceStart = in.faceVertexCount;
    const std::size_t edgeEdgeStart = vertexFaceStart + in.vertexFaceCount;
    const std::size_t coverStart = edgeEdgeStart + in.edgeEdgeCount;
    if (i < vertexFaceStart)
        assembleFaceVertex(in.arrays, in.pairs[i], p);
    else if (i < edgeEdgeStart)
        assembleVertexFace(in.arrays, in.pairs[i], p);
    else if (i < coverStart)
        assembleEdgeEdge(in.arrays, in.pairs[i], p);
    else
        p = in.covers[i - coverStart];
}

}  // namespace unbolt::gpu
