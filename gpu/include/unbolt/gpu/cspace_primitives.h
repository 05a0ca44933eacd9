// C-space primitives of one catalog entry (DESIGN.md §3): the convolution of K·G_B and −G_A
// as FV and VF triangles and EE parallelograms in A's local frame, with the conservative filter
// that keeps every primitive that can touch the boundary of M = K·B ⊖ A.
#pragma once

#include "unbolt/gpu/large_buffer.h"
#include "unbolt/gpu/prepared_geometry.h"
#include "unbolt/gpu/primitive_assembly.h"

#include <array>
#include <cstdint>
#include <functional>
#include <optional>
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

// What one entry's generation counted.
struct EntryCounts {
    PrimitiveCounts candidates;  // all feature pairs (non-degenerate)
    PrimitiveCounts kept;        // the primitives, by kind
    // Coplanar grouping: the tied face pairs, and the cover primitives emitted for their feature
    // pairs (counted in `kept` too).
    std::size_t tiedFacePairs = 0;
    std::size_t coverPrimitives = 0;
};

struct EntryPrimitives : EntryCounts {
    LargeVector<CSpacePrimitive> primitives;
};

// One entry's kept feature pairs before their primitives are built (primitive_assembly.h): what
// the filtered generation finds on the CPU, and what the CUDA backend builds the primitives and
// their tree from on the card.
struct EntryFeaturePairs : EntryCounts {
    // FV, VF and EE pairs (PrimitiveKind order), each kind in chunks of loop order.
    std::array<std::vector<LargeVector<FeaturePair>>, 3> pairs;
    LargeVector<CSpacePrimitive> covers;  // the tie covers, built on the CPU, after the pairs
    // B in A's frame, and the edges' ends (AssemblyArrays).
    std::vector<Eigen::Vector3d> bVertices, bNormals;
    std::vector<std::uint32_t> aEdges, bEdges;
    std::size_t pairCount(PrimitiveKind kind) const;
    std::size_t size() const { return kept.total(); }
    // The arrays primitives are assembled from (A's own and B's triangles from the geometries).
    AssemblyArrays arrays(const PreparedGeometry& a, const PreparedGeometry& b) const;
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

// The kept feature pairs of C_K = K·G_B ⊖ G_A, or nothing where the filtered generation does
// not apply (filter off, a tolerance the Gauss-map index does not cover, K not orthogonal) and
// only generatePrimitives() makes the primitives.
std::optional<EntryFeaturePairs> findFeaturePairs(const PreparedGeometry& a, const PreparedGeometry& b,
                                                  const Eigen::Matrix3d& k, const PrimitiveOptions& options = {});

// The primitives of found feature pairs, in generation order (on threads of their own where
// generation ran on them).
EntryPrimitives assemblePrimitives(const PreparedGeometry& a, const PreparedGeometry& b, EntryFeaturePairs pairs,
                                   const PrimitiveOptions& options = {});

// The primitives of C_K = K·G_B ⊖ G_A (A moving, B static) in A's local frame.
EntryPrimitives generatePrimitives(const PreparedGeometry& a, const PreparedGeometry& b, const Eigen::Matrix3d& k,
                                   const PrimitiveOptions& options = {},
                                   const PrimitiveBoundCallback& beforeBuilding = {});

}  // namespace unbolt::gpu
