// Inward simplification by half-edge collapses (inward_simplification.h).
#include "unbolt/gpu/inward_simplification.h"

#include "unbolt/gpu/mesh_preparation.h"
#include "unbolt/gpu/triangle_bvh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <queue>
#include <set>

namespace unbolt::gpu {
namespace {

// A collapse may move the surface outward by this share of the deviation bound: the repair's
// vertices are floats, so a flat face's vertices scatter about its plane by about 1e-7 of
// their coordinates, and an exact test would keep every such face.
constexpr double kOutwardTolerance = 1e-3;
// A face may turn by at most 60° in one collapse (cos 60°), and no new face may be thinner than
// an angle of about 0.06° (its sine), which the engine's ray tests would only graze.
constexpr double kMinimumNormalCosine = 0.5;
constexpr double kMinimumSine = 1e-3;
// Rounds of keeping the vertices around crossings that a simplification made.
constexpr int kCrossingRounds = 4;
// No collapse leaves a vertex with more faces than this: each check and each collapse sorts the
// rings around the vertex, and on big copies (a LEGO Truck part closed at a voxel of 1/8 LDU,
// 600k vertices) single vertices gathered thousands of faces, which made the simplification
// quadratic (an import of 15 minutes).
constexpr std::size_t kMaximumFacesAtVertex = 64;

using Quadric = Eigen::Matrix4d;

double quadricError(const Quadric& q, const Eigen::Vector3d& p)
{
    const Eigen::Vector4d h(p.x(), p.y(), p.z(), 1);
    return h.dot(q * h);
}

bool contains(const Triangle& t, std::uint32_t v)
{
    return t[0] == v || t[1] == v || t[2] == v;
}

// A triangle by its corners in a fixed order, to find it in another mesh.
using Corners = std::array<double, 9>;

Corners corners(const TriangleMesh& mesh, const Triangle& t)
{
    std::array<std::array<double, 3>, 3> points;
    for (int k = 0; k < 3; ++k)
        points[k] = {mesh.vertices[t[k]].x(), mesh.vertices[t[k]].y(), mesh.vertices[t[k]].z()};
    std::sort(points.begin(), points.end());
    Corners out;
    for (int k = 0; k < 9; ++k)
        out[k] = points[k / 3][k % 3];
    return out;
}

BoundingBox triangleBox(const TriangleVertices& t)
{
    BoundingBox box;
    box.extend(t.a);
    box.extend(t.b);
    box.extend(t.c);
    return box;
}

class InwardSimplifier {
public:
    InwardSimplifier(const TriangleMesh& mesh, double maximumDeviation, const std::vector<char>& locked)
        : m_points(mesh.vertices), m_locked(locked), m_triangles(mesh.triangles), m_trianglesOf(mesh.vertices.size()),
          m_quadrics(mesh.vertices.size(), Quadric::Zero()), m_stamps(mesh.vertices.size(), 0),
          m_limit(maximumDeviation * maximumDeviation), m_tolerance(kOutwardTolerance * maximumDeviation),
          m_aliveTriangles(mesh.triangles.size())
    {
        for (std::uint32_t t = 0; t < m_triangles.size(); ++t) {
            const Eigen::Vector3d normal = faceNormal(m_triangles[t]);
            const Eigen::Vector4d plane(normal.x(), normal.y(), normal.z(), -normal.dot(m_points[m_triangles[t][0]]));
            for (const std::uint32_t v : m_triangles[t]) {
                m_trianglesOf[v].push_back(t);
                m_quadrics[v] += plane * plane.transpose();
            }
        }
    }

    void run()
    {
        for (std::uint32_t v = 0; v < m_points.size(); ++v)
            for (const std::uint32_t w : neighbours(v))
                push(v, w);
        while (!m_queue.empty()) {
            const Collapse c = m_queue.top();
            m_queue.pop();
            if (c.stampFrom != m_stamps[c.from] || c.stampTo != m_stamps[c.to] || m_trianglesOf[c.from].empty() ||
                !canCollapse(c.from, c.to))
                continue;
            collapse(c.from, c.to);
        }
    }

    TriangleMesh result() const
    {
        TriangleMesh mesh;
        std::vector<std::uint32_t> index(m_points.size(), 0);
        for (std::uint32_t v = 0; v < m_points.size(); ++v)
            if (!m_trianglesOf[v].empty()) {
                index[v] = std::uint32_t(mesh.vertices.size());
                mesh.vertices.push_back(m_points[v]);
            }
        std::vector<char> seen(m_triangles.size(), 0);
        for (const std::vector<std::uint32_t>& around : m_trianglesOf)
            for (const std::uint32_t t : around)
                if (!seen[t]) {
                    seen[t] = 1;
                    const Triangle& tri = m_triangles[t];
                    mesh.triangles.push_back({index[tri[0]], index[tri[1]], index[tri[2]]});
                }
        return mesh;
    }

private:
    struct Collapse {
        double cost;
        std::uint32_t from, to;  // `from` goes, its faces take `to` instead
        std::uint32_t stampFrom, stampTo;
        bool operator>(const Collapse& other) const { return cost > other.cost; }
    };

    Eigen::Vector3d faceNormal(const Triangle& t) const
    {
        return (m_points[t[1]] - m_points[t[0]]).cross(m_points[t[2]] - m_points[t[0]]).normalized();
    }

    std::vector<std::uint32_t> neighbours(std::uint32_t v) const
    {
        std::vector<std::uint32_t> out;
        for (const std::uint32_t t : m_trianglesOf[v])
            for (const std::uint32_t w : m_triangles[t])
                if (w != v)
                    out.push_back(w);
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return out;
    }

    void push(std::uint32_t from, std::uint32_t to)
    {
        if (!m_locked.empty() && m_locked[from])
            return;
        const double cost = quadricError(m_quadrics[from] + m_quadrics[to], m_points[to]);
        if (cost <= m_limit)
            m_queue.push({cost, from, to, m_stamps[from], m_stamps[to]});
    }

    // The two faces on the edge, and no other vertex both ends see (else the collapse would
    // pinch the surface or fold a tetrahedron flat).
    bool keepsManifold(std::uint32_t from, std::uint32_t to) const
    {
        if (m_aliveTriangles <= 4)
            return false;
        const std::size_t onEdge =
            std::size_t(std::count_if(m_trianglesOf[from].begin(), m_trianglesOf[from].end(),
                                      [&](std::uint32_t t) { return contains(m_triangles[t], to); }));
        if (onEdge != 2)
            return false;
        const std::vector<std::uint32_t> a = neighbours(from), b = neighbours(to);
        std::vector<std::uint32_t> common;
        std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(common));
        return common.size() == 2;
    }

    // Every face that moves keeps `to` on its inner side, turns little and stays a triangle.
    bool staysInside(std::uint32_t from, std::uint32_t to) const
    {
        const Eigen::Vector3d& target = m_points[to];
        for (const std::uint32_t t : m_trianglesOf[from]) {
            Triangle moved = m_triangles[t];
            if (contains(moved, to))
                continue;
            const Eigen::Vector3d before = faceNormal(moved);
            if (!(before.dot(target - m_points[from]) <= m_tolerance))
                return false;
            std::replace(moved.begin(), moved.end(), from, to);
            const Eigen::Vector3d e1 = m_points[moved[1]] - m_points[moved[0]];
            const Eigen::Vector3d e2 = m_points[moved[2]] - m_points[moved[0]];
            const Eigen::Vector3d area = e1.cross(e2);
            if (!(area.norm() > kMinimumSine * e1.norm() * e2.norm()) ||
                area.normalized().dot(before) < kMinimumNormalCosine)
                return false;
        }
        return true;
    }

    bool canCollapse(std::uint32_t from, std::uint32_t to) const
    {
        // `to` keeps its faces and takes those of `from`, less the two on the edge (in both lists).
        const bool fewFaces = m_trianglesOf[from].size() + m_trianglesOf[to].size() <= kMaximumFacesAtVertex + 4;
        return fewFaces && keepsManifold(from, to) && staysInside(from, to);
    }

    void forget(std::uint32_t t, std::uint32_t v)
    {
        std::vector<std::uint32_t>& around = m_trianglesOf[v];
        around.erase(std::find(around.begin(), around.end(), t));
    }

    void collapse(std::uint32_t from, std::uint32_t to)
    {
        for (const std::uint32_t t : m_trianglesOf[from]) {
            Triangle& tri = m_triangles[t];
            if (contains(tri, to)) {
                for (const std::uint32_t v : tri)
                    if (v != from)
                        forget(t, v);
                --m_aliveTriangles;
            } else {
                std::replace(tri.begin(), tri.end(), from, to);
                m_trianglesOf[to].push_back(t);
            }
        }
        m_trianglesOf[from].clear();
        m_quadrics[to] += m_quadrics[from];
        // Every vertex whose faces changed: `to` and its ring. Their queued collapses go stale.
        std::vector<std::uint32_t> changed = neighbours(to);
        changed.push_back(to);
        for (const std::uint32_t v : changed)
            ++m_stamps[v];
        for (const std::uint32_t v : changed)
            for (const std::uint32_t w : neighbours(v)) {
                push(v, w);
                push(w, v);
            }
    }

    std::vector<Eigen::Vector3d> m_points;
    const std::vector<char>& m_locked;
    std::vector<Triangle> m_triangles;
    std::vector<std::vector<std::uint32_t>> m_trianglesOf;  // vertex → its live faces
    std::vector<Quadric> m_quadrics;
    std::vector<std::uint32_t> m_stamps;  // bumped when a vertex's faces change
    std::priority_queue<Collapse, std::vector<Collapse>, std::greater<>> m_queue;
    double m_limit;
    double m_tolerance;
    std::size_t m_aliveTriangles;
};

}  // namespace

TriangleMesh simplifyInward(const TriangleMesh& closed, double maximumDeviation, const std::vector<char>& locked)
{
    InwardSimplifier simplifier(closed, maximumDeviation, locked);
    simplifier.run();
    return simplifier.result();
}

std::vector<BoundingBox> selfIntersections(const TriangleMesh& mesh, const TriangleMesh& before)
{
    std::set<Corners> earlier;
    for (const Triangle& t : before.triangles)
        earlier.insert(corners(before, t));
    const auto isEarlier = [&](const Triangle& t) { return earlier.count(corners(mesh, t)) > 0; };
    const TriangleBvh bvh(mesh);
    std::vector<BoundingBox> crossings;
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        const TriangleVertices a = bvh.triangle(t);
        const BoundingBox box = triangleBox(a);
        bvh.forEachOverlapping(box, [&](std::uint32_t other) {
            if (other <= t)
                return;
            for (const std::uint32_t x : mesh.triangles[t])
                if (contains(mesh.triangles[other], x))
                    return;  // neighbours meet by construction
            const TriangleVertices b = bvh.triangle(other);
            if (trianglesIntersect(a, b) && !(isEarlier(mesh.triangles[t]) && isEarlier(mesh.triangles[other]))) {
                BoundingBox both = box;
                both.extend(triangleBox(b).min);
                both.extend(triangleBox(b).max);
                crossings.push_back(both);
            }
        });
    }
    return crossings;
}

std::optional<TriangleMesh> simplifiedWithoutNewCrossings(const TriangleMesh& mesh, double deviation)
{
    std::vector<char> locked(mesh.vertices.size(), 0);
    for (int round = 1; round <= kCrossingRounds; ++round) {
        PreparedMesh simplified = prepareMesh(simplifyInward(mesh, deviation, locked));
        if (!simplified.report.closed)
            return std::nullopt;
        const std::vector<BoundingBox> crossings = selfIntersections(simplified.mesh, mesh);
        if (crossings.empty())
            return std::move(simplified.mesh);
        const Eigen::Vector3d margin = Eigen::Vector3d::Constant((round - 1) * deviation);
        for (const BoundingBox& box : crossings)
            for (std::size_t v = 0; v < mesh.vertices.size(); ++v)
                if ((mesh.vertices[v].array() >= (box.min - margin).array()).all() &&
                    (mesh.vertices[v].array() <= (box.max + margin).array()).all())
                    locked[v] = 1;
    }
    return std::nullopt;
}

}  // namespace unbolt::gpu
