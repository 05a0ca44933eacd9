// The Gauss-map index (see gauss_map_index.h). Cells are the leaves of a quadtree on each of the
// six cube faces; a feature is registered in every leaf whose bounding cap (slightly enlarged)
// may meet the feature's dilated set on the sphere, found by descending the quadtree and
// pruning a cell only when its cap provably misses the set. A query point lies in some closed
// leaf, and that leaf's cap contains it, so no tie on a cell border can be lost.
#include "unbolt/gpu/gauss_map_index.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace unbolt::gpu {
namespace {

constexpr int kMaxLevel = 6;
constexpr double kTwoPi = 2 * std::numbers::pi;
constexpr double kEpsilon = std::numeric_limits<double>::epsilon();
// Absolute slack of every cap test, far above the rounding of the tests themselves.
constexpr double kTestSlack = 1e-12;
// Angular error of a filter's edge–edge unit normal m/|m|: the filter accepts |m| down to
// 1e-12·|e||e'| and the cross product is exact to about 1.7e-16·|e||e'| (with 3× margin).
constexpr double kCrossSlack = 5e-4;

// A cell's bounding cap on the unit sphere.
struct CellCap {
    Eigen::Vector3d centre;
    double cosRadius = 1, sinRadius = 0;
};

int axisOf(int face)
{
    return face / 2;
}
double signOf(int face)
{
    return face % 2 == 0 ? 1.0 : -1.0;
}

// The point of cube face `face` at face coordinates (s, t) in [−1, 1]².
Eigen::Vector3d facePoint(int face, double s, double t)
{
    const int a = axisOf(face);
    Eigen::Vector3d p;
    p[a] = signOf(face);
    p[(a + 1) % 3] = s;
    p[(a + 2) % 3] = t;
    return p;
}

std::size_t levelOffset(int level)
{
    return std::size_t(6) * ((std::size_t(1) << (2 * level)) - 1) / 3;
}

// Caps of every quadtree cell of every level up to kMaxLevel, built once.
const std::vector<CellCap>& cellCaps()
{
    static const std::vector<CellCap> caps = [] {
        std::vector<CellCap> out(levelOffset(kMaxLevel + 1));
        for (int level = 0; level <= kMaxLevel; ++level) {
            const int n = 1 << level;
            for (int face = 0; face < 6; ++face)
                for (int j = 0; j < n; ++j)
                    for (int i = 0; i < n; ++i) {
                        const double s0 = -1 + 2.0 * i / n, s1 = -1 + 2.0 * (i + 1) / n;
                        const double t0 = -1 + 2.0 * j / n, t1 = -1 + 2.0 * (j + 1) / n;
                        const Eigen::Vector3d c = facePoint(face, 0.5 * (s0 + s1), 0.5 * (t0 + t1)).normalized();
                        // Great-circle edges: the cell is the spherical hull of its corners, so a
                        // cap holding the corners holds the cell.
                        double radius = 0;
                        for (const auto& [s, t] : {std::pair{s0, t0}, {s1, t0}, {s0, t1}, {s1, t1}}) {
                            const Eigen::Vector3d p = facePoint(face, s, t).normalized();
                            radius = std::max(radius, std::atan2(c.cross(p).norm(), c.dot(p)));
                        }
                        radius = radius * (1 + 1e-6) + 1e-9;
                        CellCap& cap = out[levelOffset(level) + std::size_t(face) * n * n + std::size_t(j) * n + i];
                        cap = {c, std::cos(radius), std::sin(radius)};
                    }
        }
        return out;
    }();
    return caps;
}

// Appends every leaf (at `level`) whose cap passes `mayTouch`, descending from the six faces.
template <class MayTouch>
void collectLeaves(int level, const MayTouch& mayTouch, std::vector<std::uint32_t>& leaves)
{
    const std::vector<CellCap>& caps = cellCaps();
    struct Cell {
        int level, face, i, j;
    };
    Cell stack[4 * kMaxLevel + 8];
    int top = 0;
    for (int face = 5; face >= 0; --face)
        stack[top++] = {0, face, 0, 0};
    while (top > 0) {
        const Cell c = stack[--top];
        const int n = 1 << c.level;
        const CellCap& cap = caps[levelOffset(c.level) + std::size_t(c.face) * n * n + std::size_t(c.j) * n + c.i];
        if (!mayTouch(cap))
            continue;
        if (c.level == level) {
            leaves.push_back(std::uint32_t(std::size_t(c.face) * n * n + std::size_t(c.j) * n + c.i));
            continue;
        }
        for (int k = 3; k >= 0; --k)
            stack[top++] = {c.level + 1, c.face, 2 * c.i + (k & 1), 2 * c.j + (k >> 1)};
    }
}

// The leaf at `level` holding `direction` (any non-zero vector).
std::uint32_t leafOf(const Eigen::Vector3d& direction, int level)
{
    int a = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(direction[i]) > std::abs(direction[a]))
            a = i;
    const int face = 2 * a + (direction[a] < 0 ? 1 : 0);
    const double major = std::abs(direction[a]);
    const int n = 1 << level;
    const auto cell = [&](double c) { return std::clamp(int(std::floor((c / major + 1) * 0.5 * n)), 0, n - 1); };
    const int i = cell(direction[(a + 1) % 3]), j = cell(direction[(a + 2) % 3]);
    return std::uint32_t(std::size_t(face) * n * n + std::size_t(j) * n + i);
}

// cos and sin of (cap radius + dilation).
std::pair<double, double> grown(const CellCap& cap, double cosD, double sinD)
{
    return {cap.cosRadius * cosD - cap.sinRadius * sinD, cap.sinRadius * cosD + cap.cosRadius * sinD};
}

bool capMeetsArc(const CellCap& cap, const GaussArc& arc, double cosD, double sinD)
{
    const auto [cosR, sinR] = grown(cap, cosD, sinD);
    if (cosR <= 0)
        return true;  // radius + dilation reaches a right angle: every arc is that close
    const Eigen::Vector3d& c = cap.centre;
    const double x = c.dot(arc.e1), y = c.dot(arc.e2), z = c.dot(arc.axis);
    // Distance to the whole circle is atan2(|z|, h): farther than R misses every piece.
    const double h = std::sqrt(x * x + y * y);
    if (std::abs(z) * cosR > h * sinR + kTestSlack)
        return false;
    const double angle = std::atan2(y, x);
    for (int p = 0; p < arc.pieces; ++p) {
        double rel = angle - arc.start[std::size_t(p)];
        rel -= kTwoPi * std::floor(rel / kTwoPi);
        // The nearest point of the circle lies inside the piece; else the nearest is an end.
        if (rel <= arc.length[std::size_t(p)])
            return true;
        if (c.dot(arc.ends[std::size_t(2 * p)]) >= cosR - kTestSlack ||
            c.dot(arc.ends[std::size_t(2 * p + 1)]) >= cosR - kTestSlack)
            return true;
    }
    return false;
}

// Compressed rows from (leaf, item) pairs listed with ascending items.
void fillCells(std::size_t cellCount, const std::vector<std::pair<std::uint32_t, std::uint32_t>>& pairs,
               std::vector<std::uint32_t>& start, std::vector<std::uint32_t>& items)
{
    start.assign(cellCount + 1, 0);
    for (const auto& pair : pairs)
        ++start[pair.first + 1];
    for (std::size_t c = 0; c < cellCount; ++c)
        start[c + 1] += start[c];
    items.resize(pairs.size());
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (const auto& pair : pairs)
        items[fill[pair.first]++] = pair.second;
}

// Angle bounding the rounding of an edge direction after rotating its end points: the
// rotated coordinates are exact to about 9ε·|p|; generous constant, plus an absolute floor.
double roundingSlack(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1)
{
    return 64 * kEpsilon * (p0.norm() + p1.norm()) / (p1 - p0).norm() + 1e-9;
}

// The closed set {p on the circle ⊥ axis : p·t ≤ bound for both t} as at most two pieces; false
// when the data is degenerate.
bool ownGaussArc(const Eigen::Vector3d& axis, const Eigen::Vector3d (&inFace)[2], double bound, GaussArc& arc)
{
    Eigen::Vector3d e1 = inFace[0] - inFace[0].dot(axis) * axis;
    if (!(e1.norm() > 0.5))
        return false;
    e1.normalize();
    arc.e1 = e1;
    arc.e2 = axis.cross(e1);
    arc.axis = axis;
    // Forbidden open intervals (β − γ, β + γ) where p·t > bound.
    std::array<std::pair<double, double>, 3> forbidden;
    int count = 0;
    for (const Eigen::Vector3d& t : inFace) {
        const double x = t.dot(arc.e1), y = t.dot(arc.e2), r = std::hypot(x, y);
        if (!(r > 0.5 && r < 1.5))
            return false;
        if (bound >= r)
            continue;
        const double gamma = std::acos(bound / r) - 1e-9;
        double lo = std::atan2(y, x) - gamma;
        lo -= kTwoPi * std::floor(lo / kTwoPi);
        forbidden[std::size_t(count++)] = {lo, lo + 2 * gamma};
    }
    arc.pieces = 0;
    if (count == 0) {
        arc.pieces = 1;
        arc.start[0] = 0;
        arc.length[0] = kTwoPi;
    } else {
        if (count == 2 && forbidden[1].first < forbidden[0].first)
            std::swap(forbidden[0], forbidden[1]);
        forbidden[std::size_t(count)] = {forbidden[0].first + kTwoPi, forbidden[0].second + kTwoPi};
        double reach = forbidden[0].second;
        for (int i = 1; i <= count; ++i) {
            if (forbidden[std::size_t(i)].first > reach) {
                arc.start[std::size_t(arc.pieces)] = reach;
                arc.length[std::size_t(arc.pieces)] = forbidden[std::size_t(i)].first - reach;
                ++arc.pieces;
            }
            reach = std::max(reach, forbidden[std::size_t(i)].second);
        }
    }
    for (int p = 0; p < arc.pieces; ++p)
        for (int end = 0; end < 2; ++end) {
            const double alpha = arc.start[std::size_t(p)] + end * arc.length[std::size_t(p)];
            arc.ends[std::size_t(2 * p + end)] = std::cos(alpha) * arc.e1 + std::sin(alpha) * arc.e2;
        }
    return true;
}

}  // namespace

GaussArc GaussArc::transformed(const Eigen::Matrix3d& m) const
{
    GaussArc out = *this;
    out.e1 = m * e1;
    out.e2 = m * e2;
    out.axis = m * axis;  // only its line matters
    for (std::size_t i = 0; i < ends.size(); ++i)
        out.ends[i] = m * ends[i];
    return out;
}

GaussArc GaussArc::fullCircle(const Eigen::Vector3d& axis, double dilation)
{
    GaussArc arc;
    arc.axis = axis.normalized();
    arc.e1 = arc.axis.unitOrthogonal();
    arc.e2 = arc.axis.cross(arc.e1);
    arc.pieces = 1;
    arc.start[0] = 0;
    arc.length[0] = kTwoPi;
    arc.ends = {arc.e1, arc.e1, arc.e1, arc.e1};
    arc.dilation = dilation;
    return arc;
}

double GaussMapIndex::arcDilation(double slack)
{
    return 1.5 * (kCrossSlack + slack);
}

GaussMapIndex::GaussMapIndex(const PreparedGeometry& g)
    : m_vertexCount(g.mesh.vertices.size()), m_edgeCount(g.edges.size()), m_triangleCount(g.mesh.triangles.size())
{
    const std::vector<Eigen::Vector3d>& vertices = g.mesh.vertices;
    const std::size_t features = m_vertexCount + m_edgeCount;
    while (m_level < kMaxLevel && (std::size_t(1) << (2 * m_level)) * 8 < features)
        ++m_level;
    const std::size_t cellCount = std::size_t(6) << (2 * m_level);
    std::vector<std::uint32_t> leaves;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;

    // Vertex v passes against n iff n·(w − v) ≥ −tol·|w − v| for its neighbours w: a cap meets
    // that half-space (widened by μ) iff centre·ê ≥ −sin(radius + asin μ).
    struct Constraint {
        Eigen::Vector3d direction;
        double sinMu, cosMu;
    };
    std::vector<Constraint> constraints;
    for (std::uint32_t v = 0; v < m_vertexCount; ++v) {
        constraints.clear();
        if (!g.irregularVertex[v])
            for (std::uint32_t w : g.neighbours[v]) {
                const Eigen::Vector3d edge = vertices[w] - vertices[v];
                const double mu = kTolerance * (1 + 1e-6) + roundingSlack(vertices[v], vertices[w]);
                if (mu < 1)  // else (or NaN, zero length) the edge can never reject
                    constraints.push_back({edge.normalized(), mu, std::sqrt(1 - mu * mu)});
            }
        if (g.irregularVertex[v] || constraints.empty()) {
            m_alwaysVertices.push_back(v);
            continue;
        }
        leaves.clear();
        collectLeaves(
            m_level,
            [&](const CellCap& cap) {
                for (const Constraint& k : constraints) {
                    const auto [cosR, sinR] = grown(cap, k.cosMu, k.sinMu);
                    if (cosR > 0 && cap.centre.dot(k.direction) < -sinR - kTestSlack)
                        return false;
                }
                return true;
            },
            leaves);
        for (std::uint32_t leaf : leaves)
            pairs.emplace_back(leaf, v);
    }
    fillCells(cellCount, pairs, m_vertexCells.start, m_vertexCells.items);

    // Edges: roles, own Gauss arcs and directions.
    m_edgeRoles.assign(m_edgeCount, EdgeRole::Always);
    m_edgeArcs.assign(m_edgeCount, GaussArc{});
    m_edgeDirections.assign(m_edgeCount, Eigen::Vector3d::Zero());
    m_directionSlack.assign(m_edgeCount, -1.0);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> directionPairs;
    pairs.clear();
    for (std::uint32_t e = 0; e < m_edgeCount; ++e) {
        const EdgeFeature& edge = g.edges[e];
        const Eigen::Vector3d& p0 = vertices[edge.v0];
        const Eigen::Vector3d& p1 = vertices[edge.v1];
        const double slack = roundingSlack(p0, p1);
        const bool directed = slack < 0.01 && (p1 - p0).allFinite();
        if (directed) {
            m_edgeDirections[e] = (p1 - p0).normalized();
            m_directionSlack[e] = slack;
            const Eigen::Vector3d d = m_edgeDirections[e];
            const double cosD = std::cos(1e-9), sinD = std::sin(1e-9);
            leaves.clear();
            collectLeaves(
                m_level,
                [&](const CellCap& cap) {
                    const auto [cosR, sinR] = grown(cap, cosD, sinD);
                    return cosR <= 0 || std::abs(cap.centre.dot(d)) >= cosR - kTestSlack;
                },
                leaves);
            for (std::uint32_t leaf : leaves)
                directionPairs.emplace_back(leaf, e);
        } else {
            m_alwaysDirections.push_back(e);
        }

        if (edge.reflex && !edge.irregular) {
            m_edgeRoles[e] = EdgeRole::Never;
            continue;
        }
        GaussArc& arc = m_edgeArcs[e];
        const double delta = kCrossSlack + slack;
        if (edge.irregular || !directed ||
            !ownGaussArc(m_edgeDirections[e], edge.inFace, kTolerance + 2 * delta, arc)) {
            m_alwaysArcs.push_back(e);
            continue;
        }
        m_edgeRoles[e] = EdgeRole::Arc;
        arc.dilation = arcDilation(slack);
        const double cosD = std::cos(arc.dilation), sinD = std::sin(arc.dilation);
        leaves.clear();
        collectLeaves(
            m_level, [&](const CellCap& cap) { return capMeetsArc(cap, arc, cosD, sinD); }, leaves);
        for (std::uint32_t leaf : leaves)
            pairs.emplace_back(leaf, e);
    }
    fillCells(cellCount, pairs, m_arcCells.start, m_arcCells.items);
    fillCells(cellCount, directionPairs, m_directionCells.start, m_directionCells.items);
}

bool GaussMapIndex::matches(const PreparedGeometry& g) const
{
    return g.mesh.vertices.size() == m_vertexCount && g.edges.size() == m_edgeCount &&
           g.mesh.triangles.size() == m_triangleCount && m_vertexCells.start.size() > 1;
}

void GaussMapIndex::vertexCandidates(const Eigen::Vector3d& direction, std::vector<std::uint32_t>& out) const
{
    const std::uint32_t leaf = leafOf(direction, m_level);
    const auto first = m_vertexCells.items.begin() + m_vertexCells.start[leaf];
    const auto last = m_vertexCells.items.begin() + m_vertexCells.start[leaf + 1];
    out.resize(std::size_t(last - first) + m_alwaysVertices.size());
    std::merge(first, last, m_alwaysVertices.begin(), m_alwaysVertices.end(), out.begin());
}

void GaussMapIndex::arcCandidates(const GaussArc& query, std::vector<std::uint32_t>& out,
                                  std::vector<std::uint32_t>& stamps, std::uint32_t stamp) const
{
    thread_local std::vector<std::uint32_t> leaves;
    leaves.clear();
    const double cosD = std::cos(query.dilation), sinD = std::sin(query.dilation);
    collectLeaves(
        m_level, [&](const CellCap& cap) { return capMeetsArc(cap, query, cosD, sinD); }, leaves);
    const auto add = [&](std::uint32_t e) {
        if (stamps[e] != stamp) {
            stamps[e] = stamp;
            out.push_back(e);
        }
    };
    for (std::uint32_t leaf : leaves)
        for (std::uint32_t i = m_arcCells.start[leaf]; i < m_arcCells.start[leaf + 1]; ++i)
            add(m_arcCells.items[i]);
    for (std::uint32_t e : m_alwaysArcs)
        add(e);
}

void GaussMapIndex::parallelCandidates(const Eigen::Vector3d& direction, double dilation,
                                       std::vector<std::uint32_t>& out, std::vector<std::uint32_t>& stamps,
                                       std::uint32_t stamp) const
{
    thread_local std::vector<std::uint32_t> leaves;
    leaves.clear();
    const double cosD = std::cos(dilation), sinD = std::sin(dilation);
    const Eigen::Vector3d d = direction.normalized();
    collectLeaves(
        m_level,
        [&](const CellCap& cap) {
            const auto [cosR, sinR] = grown(cap, cosD, sinD);
            return cosR <= 0 || std::abs(cap.centre.dot(d)) >= cosR - kTestSlack;
        },
        leaves);
    const auto add = [&](std::uint32_t e) {
        if (stamps[e] != stamp) {
            stamps[e] = stamp;
            out.push_back(e);
        }
    };
    for (std::uint32_t leaf : leaves)
        for (std::uint32_t i = m_directionCells.start[leaf]; i < m_directionCells.start[leaf + 1]; ++i)
            add(m_directionCells.items[i]);
    for (std::uint32_t e : m_alwaysDirections)
        add(e);
}

}  // namespace unbolt::gpu
