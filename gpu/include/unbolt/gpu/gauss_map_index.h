// Gauss-map index of one prepared geometry (DESIGN.md §3): vertex regions, edge Gauss arcs and
// edge directions bucketed on a cube-map grid of the sphere, so that generatePrimitives() finds
// the feature pairs that can pass the conservative filter without looping over all of them.
// Every query returns a superset of what the exact filter keeps (cells are dilated by their
// circumradius, the filter tolerance and bounds on the rounding of the filter's own arithmetic);
// the caller then runs the exact per-pair filter, so results equal the brute-force loops.
#pragma once

#include "unbolt/gpu/cspace_primitives.h"
#include "unbolt/gpu/prepared_geometry.h"

#include <array>
#include <cstdint>
#include <vector>

namespace unbolt::gpu {

// Part of a great circle: the points cos α·e1 + sin α·e2 for α in [start, start + length] of one
// of its pieces, within `dilation` (radians). `axis` = e1 × e2.
struct GaussArc {
    Eigen::Vector3d e1 = Eigen::Vector3d::UnitX(), e2 = Eigen::Vector3d::UnitY(), axis = Eigen::Vector3d::UnitZ();
    std::array<double, 2> start{}, length{};
    std::array<Eigen::Vector3d, 4> ends;  // the pieces' end points: piece i spans ends[2i] to ends[2i+1]
    int pieces = 0;
    double dilation = 0;

    GaussArc transformed(const Eigen::Matrix3d& m) const;  // m·arc, m orthogonal
    static GaussArc fullCircle(const Eigen::Vector3d& axis, double dilation);
};

// How an edge takes part in edge–edge pairs under the filter.
enum class EdgeRole : std::uint8_t {
    Never,   // reflex: no pair passes
    Always,  // boundary, non-manifold or degenerate data: paired with every edge
    Arc,     // convex (or flat): passes only where its Gauss arc meets the other's
};

class GaussMapIndex {
public:
    // The largest filter tolerance the index covers; generatePrimitives() falls back to the
    // brute-force loops above it.
    static constexpr double kTolerance = 1e-6;
    // The dilation of an edge's Gauss arc whose rotated end points round by `slack` (radians).
    static double arcDilation(double slack);

    GaussMapIndex() = default;
    explicit GaussMapIndex(const PreparedGeometry& g);

    // Whether the index was built from a geometry of g's sizes (a guard against stale caches).
    bool matches(const PreparedGeometry& g) const;
    int resolution() const { return 1 << m_level; }  // G: G×G cells per cube face

    // Vertices v for which the filter's "v extreme against `direction`" may hold (direction
    // unit), ascending, into `out`.
    void vertexCandidates(const Eigen::Vector3d& direction, std::vector<std::uint32_t>& out) const;

    // Edges (role Arc or Always) whose Gauss arc may meet `query`, appended to `out` unsorted; an
    // edge already stamped with `stamp` in `stamps` (sized like the edges) is skipped.
    void arcCandidates(const GaussArc& query, std::vector<std::uint32_t>& out, std::vector<std::uint32_t>& stamps,
                       std::uint32_t stamp) const;

    // Edges whose direction may lie within `dilation` of ±direction (unit): every edge the
    // filter's parallel test could call parallel to it, appended like arcCandidates().
    void parallelCandidates(const Eigen::Vector3d& direction, double dilation, std::vector<std::uint32_t>& out,
                            std::vector<std::uint32_t>& stamps, std::uint32_t stamp) const;

    EdgeRole edgeRole(std::size_t e) const { return m_edgeRoles[e]; }
    // Role Arc: the edge's own Gauss arc in the geometry's frame, already dilated for rounding.
    const GaussArc& edgeArc(std::size_t e) const { return m_edgeArcs[e]; }
    // Unit edge direction and the angle that bounds the rounding of its rotated copy; a
    // negative bound marks a degenerate edge (to be compared with everything).
    const Eigen::Vector3d& edgeDirection(std::size_t e) const { return m_edgeDirections[e]; }
    double directionSlack(std::size_t e) const { return m_directionSlack[e]; }

private:
    // Items per leaf cell in compressed rows: cell c holds items[start[c] .. start[c+1]).
    struct CellLists {
        std::vector<std::uint32_t> start, items;
    };

    int m_level = 3;
    std::size_t m_vertexCount = 0, m_edgeCount = 0, m_triangleCount = 0;
    CellLists m_vertexCells, m_arcCells, m_directionCells;
    std::vector<std::uint32_t> m_alwaysVertices, m_alwaysArcs, m_alwaysDirections;
    std::vector<EdgeRole> m_edgeRoles;
    std::vector<GaussArc> m_edgeArcs;
    std::vector<Eigen::Vector3d> m_edgeDirections;
    std::vector<double> m_directionSlack;
};

// The brute-force loops over every feature pair: the reference the index path must reproduce
// exactly (tests, benchmarks), and the path taken for an unfiltered generation.
EntryPrimitives generatePrimitivesBruteForce(const PreparedGeometry& a, const PreparedGeometry& b,
                                             const Eigen::Matrix3d& k, const PrimitiveOptions& options = {});

}  // namespace unbolt::gpu
