// The brute-force oracle of DESIGN.md §3: exact continuous collision detection of one placed
// solid translated along a direction against another, independent of the engine's C-space
// primitives. CGAL (exact predicates) stays inside oracle.cpp; this header speaks Eigen and std.
#pragma once

#include "unbolt/gpu/mesh.h"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace unbolt::oracle {

// A triangle mesh in world coordinates: the reference geometry the oracle decides on.
struct WorldMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
};

// x_world = rotation · x + translation for every vertex, computed once in double.
WorldMesh placeMesh(const gpu::TriangleMesh& local, const Eigen::Matrix3d& rotation,
                    const Eigen::Vector3d& translation);

// Which feature pair of the convolution first showed a collision.
enum class WitnessKind : std::uint8_t {
    None,
    VertexOfMoving,  // (1) the ray from a vertex of the moving solid along d hits a static triangle
    VertexOfStatic,  // (2) the ray from a static vertex along −d hits a moving triangle
    EdgeEdge,        // (3) a moving edge swept along d crosses a static edge
};

struct Witness {
    WitnessKind kind = WitnessKind::None;
    // (1): moving vertex, static triangle; (2): static vertex, moving triangle;
    // (3): moving edge, static edge (indices into OracleSolid::edges()).
    std::uint32_t movingFeature = 0, staticFeature = 0;
    explicit operator bool() const { return kind != WitnessKind::None; }
};

std::string describe(const Witness& witness);

// One placed solid with its AABB trees over triangles and over (undirected) edges.
class OracleSolid {
public:
    explicit OracleSolid(WorldMesh mesh);
    ~OracleSolid();
    OracleSolid(OracleSolid&&) noexcept;
    OracleSolid& operator=(OracleSolid&&) noexcept;

    const WorldMesh& mesh() const { return m_mesh; }
    const std::vector<std::array<std::uint32_t, 2>>& edges() const { return m_edges; }
    const Eigen::Vector3d& boxMin() const { return m_min; }
    const Eigen::Vector3d& boxMax() const { return m_max; }
    // A ball around every vertex: centre of the box, radius slightly enlarged.
    const Eigen::Vector3d& centre() const { return m_centre; }
    double radius() const { return m_radius; }

    struct Trees;
    const Trees& trees() const { return *m_trees; }

private:
    WorldMesh m_mesh;
    std::vector<std::array<std::uint32_t, 2>> m_edges;
    Eigen::Vector3d m_min, m_max, m_centre;
    double m_radius = 0;
    std::unique_ptr<Trees> m_trees;
};

inline constexpr double kToInfinity = HUGE_VAL;

// The three cases separately (for diagnosis); each returns its first witness or None. A
// finite `length` limits the translation to s ≤ length (segments instead of rays).
Witness movingVertexRays(const OracleSolid& moving, const OracleSolid& fixed, const Eigen::Vector3d& d,
                         double length = kToInfinity);
Witness staticVertexRays(const OracleSolid& moving, const OracleSolid& fixed, const Eigen::Vector3d& d,
                         double length = kToInfinity);
Witness edgeSweeps(const OracleSolid& moving, const OracleSolid& fixed, const Eigen::Vector3d& d,
                   double length = kToInfinity);

// Does `moving`, translated by s·d for some 0 < s (≤ length), meet `fixed`? The first witness
// of (1), (2), (3); None at once when the swept bounding ball of `moving` clearly misses that
// of `fixed`. `d` is a unit vector.
Witness translationCollision(const OracleSolid& moving, const OracleSolid& fixed, const Eigen::Vector3d& d,
                             double length = kToInfinity);

// translationCollision(...).kind for every direction (None: free), spread over the machine's cores.
std::vector<WitnessKind> blockedDirections(const OracleSolid& moving, const OracleSolid& fixed,
                                           const std::vector<Eigen::Vector3d>& directions);

}  // namespace unbolt::oracle
