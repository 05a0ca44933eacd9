// The brute-force oracle (see oracle.h), on CGAL's exact predicates over the double world
// coordinates: the only translation unit of the tests that includes CGAL (it compiles slowly).
#include "oracle.h"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <thread>

namespace unbolt::oracle {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Vector = Kernel::Vector_3;
using Ray = Kernel::Ray_3;
using Segment = Kernel::Segment_3;
using Triangle = Kernel::Triangle_3;
using TriangleIterator = std::vector<Triangle>::const_iterator;
using SegmentIterator = std::vector<Segment>::const_iterator;
using TriangleTree =
    CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_triangle_primitive<Kernel, TriangleIterator>>>;
using SegmentTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, CGAL::AABB_segment_primitive<Kernel, SegmentIterator>>>;

struct OracleSolid::Trees {
    std::vector<Point> points;
    std::vector<Triangle> triangles;
    std::vector<Segment> segments;
    TriangleTree triangleTree;
    SegmentTree segmentTree;
};

namespace {

Point point(const Eigen::Vector3d& p)
{
    return {p.x(), p.y(), p.z()};
}

// A power of two at least twice the extent of both solids: the vertex rays' second points and
// the strips' far ends are p + L·d, which scales d exactly and rounds only the sum.
double sweepLength(const OracleSolid& a, const OracleSolid& b)
{
    const Eigen::Vector3d lo = a.boxMin().cwiseMin(b.boxMin()), hi = a.boxMax().cwiseMax(b.boxMax());
    const double extent = std::max({(hi - lo).norm(), lo.cwiseAbs().maxCoeff(), hi.cwiseAbs().maxCoeff(), 1e-300});
    return std::exp2(std::ceil(std::log2(2 * extent)) + 1);
}

Witness vertexRays(const OracleSolid& from, const OracleSolid& to, const Eigen::Vector3d& d, WitnessKind kind,
                   double length)
{
    const OracleSolid::Trees& source = from.trees();
    const OracleSolid::Trees& target = to.trees();
    const bool bounded = std::isfinite(length);
    const Eigen::Vector3d step = (bounded ? length : sweepLength(from, to)) * d;
    const Vector offset(step.x(), step.y(), step.z());
    for (std::size_t v = 0; v < source.points.size(); ++v) {
        const auto hit =
            bounded
                ? target.triangleTree.any_intersected_primitive(Segment(source.points[v], source.points[v] + offset))
                : target.triangleTree.any_intersected_primitive(Ray(source.points[v], source.points[v] + offset));
        if (hit)
            return {kind, std::uint32_t(v), std::uint32_t(*hit - target.triangles.cbegin())};
    }
    return {};
}

}  // namespace

std::string describe(const Witness& witness)
{
    switch (witness.kind) {
    case WitnessKind::None:
        return "free";
    case WitnessKind::VertexOfMoving:
        return "(1) moving vertex " + std::to_string(witness.movingFeature) + " hits static triangle " +
               std::to_string(witness.staticFeature) + " [FV primitive]";
    case WitnessKind::VertexOfStatic:
        return "(2) static vertex " + std::to_string(witness.staticFeature) + " hits moving triangle " +
               std::to_string(witness.movingFeature) + " [VF primitive]";
    case WitnessKind::EdgeEdge:
        return "(3) moving edge " + std::to_string(witness.movingFeature) + " sweeps across static edge " +
               std::to_string(witness.staticFeature) + " [EE primitive]";
    }
    return "?";
}

WorldMesh placeMesh(const gpu::TriangleMesh& local, const Eigen::Matrix3d& rotation, const Eigen::Vector3d& translation)
{
    WorldMesh world;
    world.vertices.reserve(local.vertices.size());
    for (const Eigen::Vector3d& x : local.vertices)
        world.vertices.push_back(rotation * x + translation);
    world.triangles.assign(local.triangles.begin(), local.triangles.end());
    return world;
}

OracleSolid::OracleSolid(WorldMesh mesh) : m_mesh(std::move(mesh)), m_trees(std::make_unique<Trees>())
{
    m_min = Eigen::Vector3d::Constant(HUGE_VAL);
    m_max = Eigen::Vector3d::Constant(-HUGE_VAL);
    for (const Eigen::Vector3d& v : m_mesh.vertices) {
        m_min = m_min.cwiseMin(v);
        m_max = m_max.cwiseMax(v);
        m_trees->points.push_back(point(v));
    }
    for (const auto& t : m_mesh.triangles) {
        m_trees->triangles.emplace_back(m_trees->points[t[0]], m_trees->points[t[1]], m_trees->points[t[2]]);
        for (int k = 0; k < 3; ++k)
            m_edges.push_back({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
    }
    m_centre = 0.5 * (m_min + m_max);
    for (const Eigen::Vector3d& v : m_mesh.vertices)
        m_radius = std::max(m_radius, (v - m_centre).norm());
    m_radius = m_radius * (1 + 1e-9) + 1e-12 * m_centre.norm();
    std::sort(m_edges.begin(), m_edges.end());
    m_edges.erase(std::unique(m_edges.begin(), m_edges.end()), m_edges.end());
    for (const auto& e : m_edges)
        m_trees->segments.emplace_back(m_trees->points[e[0]], m_trees->points[e[1]]);
    // Built now, so that concurrent queries never trigger the lazy build.
    m_trees->triangleTree.insert(m_trees->triangles.cbegin(), m_trees->triangles.cend());
    m_trees->triangleTree.build();
    m_trees->segmentTree.insert(m_trees->segments.cbegin(), m_trees->segments.cend());
    m_trees->segmentTree.build();
}

OracleSolid::~OracleSolid() = default;
OracleSolid::OracleSolid(OracleSolid&&) noexcept = default;
OracleSolid& OracleSolid::operator=(OracleSolid&&) noexcept = default;

Witness movingVertexRays(const OracleSolid& moving, const OracleSolid& fixed, const Eigen::Vector3d& d, double length)
{
    return vertexRays(moving, fixed, d, WitnessKind::VertexOfMoving, length);
}

Witness staticVertexRays(const OracleSolid& moving, const OracleSolid& fixed, const Eigen::Vector3d& d, double length)
{
    Witness w = vertexRays(fixed, moving, -d, WitnessKind::VertexOfStatic, length);
    std::swap(w.movingFeature, w.staticFeature);
    return w;
}

Witness edgeSweeps(const OracleSolid& moving, const OracleSolid& fixed, const Eigen::Vector3d& d, double length)
{
    const OracleSolid::Trees& m = moving.trees();
    const OracleSolid::Trees& f = fixed.trees();
    const Eigen::Vector3d step = (std::isfinite(length) ? length : sweepLength(moving, fixed)) * d;
    const Vector offset(step.x(), step.y(), step.z());
    for (std::size_t e = 0; e < moving.edges().size(); ++e) {
        const Point& p0 = m.points[moving.edges()[e][0]];
        const Point& p1 = m.points[moving.edges()[e][1]];
        const Point far0 = p0 + offset, far1 = p1 + offset;
        // An edge parallel to d sweeps no area; its end points' rays (case 1) cover it.
        for (const Triangle& strip : {Triangle(p0, p1, far1), Triangle(p0, far1, far0)}) {
            if (strip.is_degenerate())
                continue;
            if (const auto hit = f.segmentTree.any_intersected_primitive(strip))
                return {WitnessKind::EdgeEdge, std::uint32_t(e), std::uint32_t(*hit - f.segments.cbegin())};
        }
    }
    return {};
}

Witness translationCollision(const OracleSolid& moving, const OracleSolid& fixed, const Eigen::Vector3d& d,
                             double length)
{
    // Only a shortcut, with a wide margin: the exact cases below decide everything near.
    const Eigen::Vector3d apart = fixed.centre() - moving.centre();
    const double along = std::max(0.0, apart.dot(d));
    const double reach = moving.radius() + fixed.radius();
    if ((apart - along * d).norm() > reach * (1 + 1e-6) + 1e-9 * apart.norm())
        return {};
    if (Witness w = movingVertexRays(moving, fixed, d, length))
        return w;
    if (Witness w = staticVertexRays(moving, fixed, d, length))
        return w;
    return edgeSweeps(moving, fixed, d, length);
}

std::vector<WitnessKind> blockedDirections(const OracleSolid& moving, const OracleSolid& fixed,
                                           const std::vector<Eigen::Vector3d>& directions)
{
    std::vector<WitnessKind> blocked(directions.size(), WitnessKind::None);
    std::atomic<std::size_t> next{0};
    auto work = [&] {
        for (std::size_t i; (i = next.fetch_add(1)) < directions.size();)
            blocked[i] = translationCollision(moving, fixed, directions[i]).kind;
    };
    const unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t)
        pool.emplace_back(work);
    work();
    for (std::thread& t : pool)
        t.join();
    return blocked;
}

}  // namespace unbolt::oracle
