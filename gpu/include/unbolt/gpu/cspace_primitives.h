// C-space primitives of one catalog entry (DESIGN.md §3): the convolution of K·G_B and −G_A
// as FV and VF triangles and EE parallelograms in A's local frame, with the conservative filter
// that keeps every primitive that can touch the boundary of M = K·B ⊖ A.
#pragma once

#include "unbolt/gpu/large_buffer.h"
#include "unbolt/gpu/prepared_geometry.h"

#include <array>
#include <cstdint>
#include <functional>
#include <vector>

namespace unbolt::gpu {

enum class PrimitiveKind : std::uint8_t { FaceVertex, VertexFace, EdgeEdge };

struct CSpacePrimitive {
    std::array<Eigen::Vector3d, 4> corners;            // a triangle uses the first three
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();  // outward normal of M where it is ∂M
    PrimitiveKind kind = PrimitiveKind::FaceVertex;
    bool twoSided = false;  // the filter could not orient it: never culled
    int cornerCount() const { return kind == PrimitiveKind::EdgeEdge ? 4 : 3; }
};

struct PrimitiveCounts {
    std::size_t faceVertex = 0, vertexFace = 0, edgeEdge = 0;
    std::size_t total() const { return faceVertex + vertexFace + edgeEdge; }
    PrimitiveCounts& operator+=(const PrimitiveCounts& o)
    {
        faceVertex += o.faceVertex;
        vertexFace += o.vertexFace;
        edgeEdge += o.edgeEdge;
        return *this;
    }
};

struct PrimitiveOptions {
    bool filter = true;
    double tolerance = 1e-7;  // inclusive sign tests on unit vectors
    // Replace the feature pairs of tied planar faces by a cover of their planar Minkowski sum
    // (filtered generation only; see planar_faces.h).
    bool groupCoplanar = true;
    // Entries with more feature-pair candidates than this generate on threads of their own (the
    // same primitives in the same order): the biggest entries of an assembly take seconds each
    // and would otherwise trail at the end of preprocessing while the other workers wait.
    double parallelCandidates = 2e7;
};

struct EntryPrimitives {
    LargeVector<CSpacePrimitive> primitives;
    PrimitiveCounts candidates;  // all feature pairs (non-degenerate)
    PrimitiveCounts kept;        // what `primitives` holds, by kind
    // Coplanar grouping: the tied face pairs, and the cover primitives emitted for their feature
    // pairs (counted in `kept` too).
    std::size_t tiedFacePairs = 0;
    std::size_t coverPrimitives = 0;
};

// All feature pairs of the entry of A and B (FV, VF and EE candidates): roughly what its
// generation costs.
double featurePairCount(const PreparedGeometry& a, const PreparedGeometry& b);

// Whether generatePrimitives() runs on threads of its own for A and B (PrimitiveOptions::
// parallelCandidates).
bool generatesOnThreads(const PreparedGeometry& a, const PreparedGeometry& b, const PrimitiveOptions& options);

// Told how many primitives generation will build at most, once the kept feature pairs are
// known and before the primitives are stored: a caller may wait there for the memory they need.
using PrimitiveBoundCallback = std::function<void(std::size_t primitives)>;

// The primitives of C_K = K·G_B ⊖ G_A (A moving, B static) in A's local frame.
EntryPrimitives generatePrimitives(const PreparedGeometry& a, const PreparedGeometry& b, const Eigen::Matrix3d& k,
                                   const PrimitiveOptions& options = {},
                                   const PrimitiveBoundCallback& beforeBuilding = {});

}  // namespace unbolt::gpu
