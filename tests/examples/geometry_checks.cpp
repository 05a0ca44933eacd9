// Geometric oracles: closest-point routines after Ericson, "Real-Time Collision Detection".
#include "geometry_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace unbolt::examples::test {
namespace {

using Eigen::Vector3d;

Vector3d closestOnTriangle(const Vector3d& p, const Vector3d& a, const Vector3d& b, const Vector3d& c)
{
    const Vector3d ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0)
        return a;
    const Vector3d bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3)
        return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
        return a + ab * (d1 / (d1 - d3));
    const Vector3d cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
        return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
        return a + ac * (d2 / (d2 - d6));
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
    const double denom = 1.0 / (va + vb + vc);
    return a + ab * (vb * denom) + ac * (vc * denom);
}

double segmentSegmentDistanceSq(const Vector3d& p1, const Vector3d& q1, const Vector3d& p2, const Vector3d& q2)
{
    const Vector3d d1 = q1 - p1, d2 = q2 - p2, r = p1 - p2;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    double s = 0, t = 0;
    const double eps = 1e-300;
    if (a <= eps && e <= eps)
        return r.squaredNorm();
    if (a <= eps) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = d1.dot(r);
        if (e <= eps) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = d1.dot(d2);
            const double denom = a * e - b * b;
            s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
            t = (b * s + f) / e;
            if (t < 0) {
                t = 0;
                s = std::clamp(-c / a, 0.0, 1.0);
            } else if (t > 1) {
                t = 1;
                s = std::clamp((b - c) / a, 0.0, 1.0);
            }
        }
    }
    return (p1 + d1 * s - (p2 + d2 * t)).squaredNorm();
}

bool segmentHitsTriangle(const Vector3d& p, const Vector3d& q, const Vector3d& a, const Vector3d& b, const Vector3d& c)
{
    const Vector3d n = (b - a).cross(c - a);
    const double dp = n.dot(p - a), dq = n.dot(q - a);
    if ((dp > 0 && dq > 0) || (dp < 0 && dq < 0) || dp == dq)
        return false;
    const Vector3d x = p + (q - p) * (dp / (dp - dq));
    const double s1 = n.dot((b - a).cross(x - a)), s2 = n.dot((c - b).cross(x - b)), s3 = n.dot((a - c).cross(x - c));
    return s1 >= 0 && s2 >= 0 && s3 >= 0;
}

double triangleDistanceSq(const std::array<Vector3d, 3>& s, const std::array<Vector3d, 3>& t)
{
    for (int i = 0; i < 3; ++i) {
        if (segmentHitsTriangle(s[std::size_t(i)], s[std::size_t((i + 1) % 3)], t[0], t[1], t[2]))
            return 0;
        if (segmentHitsTriangle(t[std::size_t(i)], t[std::size_t((i + 1) % 3)], s[0], s[1], s[2]))
            return 0;
    }
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < 3; ++i) {
        best =
            std::min(best, (closestOnTriangle(s[std::size_t(i)], t[0], t[1], t[2]) - s[std::size_t(i)]).squaredNorm());
        best =
            std::min(best, (closestOnTriangle(t[std::size_t(i)], s[0], s[1], s[2]) - t[std::size_t(i)]).squaredNorm());
        for (int j = 0; j < 3; ++j)
            best = std::min(best, segmentSegmentDistanceSq(s[std::size_t(i)], s[std::size_t((i + 1) % 3)],
                                                           t[std::size_t(j)], t[std::size_t((j + 1) % 3)]));
    }
    return best;
}

bool boxOverlap(const Vector3d& alo, const Vector3d& ahi, const Vector3d& blo, const Vector3d& bhi, double margin)
{
    for (int k = 0; k < 3; ++k)
        if (alo[k] > bhi[k] + margin || blo[k] > ahi[k] + margin)
            return false;
    return true;
}

std::array<Vector3d, 3> corners(const PlacedPart& part, std::size_t t)
{
    const auto& tri = part.triangles[t];
    return {part.vertices[tri[0]], part.vertices[tri[1]], part.vertices[tri[2]]};
}

std::vector<std::size_t> trianglesNear(const PlacedPart& part, const Vector3d& lo, const Vector3d& hi, double margin)
{
    std::vector<std::size_t> result;
    for (std::size_t t = 0; t < part.triangles.size(); ++t)
        if (boxOverlap(part.triangleLo[t], part.triangleHi[t], lo, hi, margin))
            result.push_back(t);
    return result;
}

// Ray parity with three generic, nearly axis-parallel directions (so a slab test on the
// triangle bounds prefilters) and a majority vote; a ray grazing an edge or vertex abstains.
bool insideByParity(const PlacedPart& solid, const Vector3d& p)
{
    static const Vector3d directions[3] = {Vector3d(1.0, 0.0013717, 0.0021131).normalized(),
                                           Vector3d(-0.0017321, 1.0, 0.0011447).normalized(),
                                           Vector3d(0.0012345, -0.0019873, 1.0).normalized()};
    const double reach = (solid.hi - solid.lo).norm();
    int insideVotes = 0, outsideVotes = 0;
    for (int axis = 0; axis < 3; ++axis) {
        const Vector3d& d = directions[axis];
        // Over the solid's extent the ray drifts this far off its main axis.
        const double drift = reach * 0.0025 + 1e-12;
        int hits = 0;
        bool ambiguous = false;
        const auto& bins = solid.bins[std::size_t(axis)];
        const int axisU = (axis + 1) % 3, axisV = (axis + 2) % 3;
        const auto binRange = [&](int k, double cell) {
            const double rel = p[k] - solid.lo[k];
            return std::array<int, 2>{std::clamp(int(std::floor((rel - drift) / cell)), 0, bins.size - 1),
                                      std::clamp(int(std::floor((rel + drift) / cell)), 0, bins.size - 1)};
        };
        const auto ru = binRange(axisU, bins.cellU), rv = binRange(axisV, bins.cellV);
        std::vector<std::uint32_t> candidates;
        for (int bu = ru[0]; bu <= ru[1]; ++bu)
            for (int bv = rv[0]; bv <= rv[1]; ++bv) {
                const auto& cell = bins.cells[std::size_t(bu * bins.size + bv)];
                candidates.insert(candidates.end(), cell.begin(), cell.end());
            }
        std::sort(candidates.begin(), candidates.end());
        candidates.erase(std::unique(candidates.begin(), candidates.end()), candidates.end());
        for (std::size_t ci = 0; ci < candidates.size() && !ambiguous; ++ci) {
            const std::size_t t = candidates[ci];
            bool candidate = solid.triangleHi[t][axis] >= p[axis];
            for (int k = 0; k < 3 && candidate; ++k)
                if (k != axis)
                    candidate = solid.triangleLo[t][k] <= p[k] + drift && solid.triangleHi[t][k] >= p[k] - drift;
            if (!candidate)
                continue;
            const auto c = corners(solid, t);
            const Vector3d e1 = c[1] - c[0], e2 = c[2] - c[0];
            const Vector3d h = d.cross(e2);
            const double det = e1.dot(h);
            const double scale = e1.norm() * e2.norm();
            if (std::abs(det) < 1e-12 * scale)
                continue;  // parallel: the ray meets the neighbours instead
            const Vector3d s = p - c[0];
            const double u = s.dot(h) / det;
            const Vector3d qv = s.cross(e1);
            const double v = d.dot(qv) / det;
            const double tt = e2.dot(qv) / det;
            if (tt <= 0)
                continue;
            const double eps = 1e-9;
            if (u < -eps || v < -eps || u + v > 1 + eps)
                continue;
            if (u < eps || v < eps || u + v > 1 - eps) {
                ambiguous = true;
                break;
            }
            ++hits;
        }
        if (ambiguous)
            continue;
        (hits % 2 ? insideVotes : outsideVotes) += 1;
    }
    return insideVotes > outsideVotes;
}

double distanceToSurface(const PlacedPart& solid, const Vector3d& p, double tolerance)
{
    // Points on the surface are common (touching parts): find a face within tolerance first.
    for (std::size_t t = 0; t < solid.triangles.size(); ++t) {
        if (!boxOverlap(solid.triangleLo[t], solid.triangleHi[t], p, p, tolerance))
            continue;
        const auto c = corners(solid, t);
        if ((closestOnTriangle(p, c[0], c[1], c[2]) - p).norm() <= tolerance)
            return 0;
    }
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t t = 0; t < solid.triangles.size(); ++t) {
        const auto c = corners(solid, t);
        best = std::min(best, (closestOnTriangle(p, c[0], c[1], c[2]) - p).squaredNorm());
    }
    return std::sqrt(best);
}

bool vertexInside(const PlacedPart& x, const PlacedPart& y, double tolerance)
{
    for (const auto& p : x.vertices) {
        bool inBox = true;
        for (int k = 0; k < 3; ++k)
            inBox = inBox && p[k] > y.lo[k] + tolerance && p[k] < y.hi[k] - tolerance;
        if (!inBox)
            continue;
        if (insideByParity(y, p) && distanceToSurface(y, p, tolerance) > tolerance)
            return true;
    }
    return false;
}

bool edgeCrossesFace(const PlacedPart& x, const PlacedPart& y, double tolerance)
{
    const auto candidates = trianglesNear(y, x.lo, x.hi, tolerance);
    for (const auto& e : x.edges) {
        const Vector3d& p = x.vertices[e[0]];
        const Vector3d& q = x.vertices[e[1]];
        const Vector3d elo = p.cwiseMin(q), ehi = p.cwiseMax(q);
        if (!boxOverlap(elo, ehi, y.lo, y.hi, tolerance))
            continue;
        for (const std::size_t t : candidates) {
            if (!boxOverlap(elo, ehi, y.triangleLo[t], y.triangleHi[t], 0))
                continue;
            const auto c = corners(y, t);
            Vector3d n = (c[1] - c[0]).cross(c[2] - c[0]);
            const double area2 = n.norm();
            if (area2 == 0)
                continue;
            n /= area2;
            const double dp = n.dot(p - c[0]), dq = n.dot(q - c[0]);
            if (!((dp > tolerance && dq < -tolerance) || (dp < -tolerance && dq > tolerance)))
                continue;
            const Vector3d hit = p + (q - p) * (dp / (dp - dq));
            // Distance from the crossing point to each edge line of the face, inside positive.
            bool inside = true;
            for (int i = 0; i < 3 && inside; ++i) {
                const Vector3d& a = c[std::size_t(i)];
                const Vector3d& b = c[std::size_t((i + 1) % 3)];
                const Vector3d inward = n.cross(b - a).normalized();
                inside = inward.dot(hit - a) > tolerance;
            }
            if (inside)
                return true;
        }
    }
    return false;
}

}  // namespace

MeshReport inspectMesh(const examples::Mesh& mesh)
{
    MeshReport report;
    const std::size_t nv = mesh.vertices.size();
    std::vector<std::uint64_t> directed;
    directed.reserve(mesh.triangles.size() * 3);
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
    for (const auto& v : mesh.vertices) {
        lo = lo.cwiseMin(v);
        hi = hi.cwiseMax(v);
    }
    const double diag = (hi - lo).norm();
    std::vector<bool> used(nv, false);
    for (const auto& t : mesh.triangles) {
        for (int i = 0; i < 3; ++i) {
            if (t[std::size_t(i)] >= nv) {
                report.closedManifold = false;
                report.problem = "vertex index out of range";
                return report;
            }
            used[t[std::size_t(i)]] = true;
            directed.push_back((std::uint64_t(t[std::size_t(i)]) << 32) | t[std::size_t((i + 1) % 3)]);
        }
        const double area =
            0.5 * (mesh.vertices[t[1]] - mesh.vertices[t[0]]).cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]).norm();
        if (area <= 1e-14 * diag * diag || t[0] == t[1] || t[1] == t[2] || t[0] == t[2])
            ++report.degenerateTriangles;
    }
    report.unusedVertices = int(std::count(used.begin(), used.end(), false));
    std::sort(directed.begin(), directed.end());
    for (std::size_t i = 0; i < directed.size(); ++i) {
        const std::uint64_t e = directed[i];
        const bool repeated = (i + 1 < directed.size() && directed[i + 1] == e) || (i > 0 && directed[i - 1] == e);
        const std::uint64_t reverse = (e << 32) | (e >> 32);
        const bool hasReverse = std::binary_search(directed.begin(), directed.end(), reverse);
        if (repeated) {
            report.consistentlyOriented = false;
            if (report.problem.empty())
                report.problem = "directed edge used twice (" + std::to_string(e >> 32) + "," +
                                 std::to_string(e & 0xffffffffu) + ")";
        }
        if (!hasReverse) {
            report.closedManifold = false;
            if (report.problem.empty())
                report.problem = "edge without its reverse (" + std::to_string(e >> 32) + "," +
                                 std::to_string(e & 0xffffffffu) + ")";
        }
    }
    // Shells by union-find over the triangles.
    std::vector<std::uint32_t> parent(nv);
    std::iota(parent.begin(), parent.end(), 0u);
    const auto find = [&](std::uint32_t x) {
        while (parent[x] != x)
            x = parent[x] = parent[parent[x]];
        return x;
    };
    for (const auto& t : mesh.triangles) {
        parent[find(t[1])] = find(t[0]);
        parent[find(t[2])] = find(t[0]);
    }
    std::vector<double> volume(nv, 0.0);
    std::vector<bool> isRoot(nv, false);
    for (const auto& t : mesh.triangles) {
        const std::uint32_t r = find(t[0]);
        isRoot[r] = true;
        volume[r] += mesh.vertices[t[0]].dot(mesh.vertices[t[1]].cross(mesh.vertices[t[2]])) / 6.0;
    }
    report.minShellVolume = std::numeric_limits<double>::infinity();
    for (std::size_t v = 0; v < nv; ++v)
        if (isRoot[v]) {
            ++report.shells;
            report.minShellVolume = std::min(report.minShellVolume, volume[v]);
        }
    return report;
}

std::vector<PlacedPart> placeParts(const examples::Assembly& assembly)
{
    return placeParts(assembly, std::vector<Eigen::Vector3d>(assembly.parts.size(), Eigen::Vector3d::Zero()));
}

std::vector<PlacedPart> placeParts(const examples::Assembly& assembly, const std::vector<Eigen::Vector3d>& offsets)
{
    std::vector<std::vector<std::array<std::uint32_t, 2>>> meshEdges(assembly.meshes.size());
    for (std::size_t m = 0; m < assembly.meshes.size(); ++m) {
        auto& edges = meshEdges[m];
        for (const auto& t : assembly.meshes[m].triangles)
            for (int i = 0; i < 3; ++i) {
                const auto a = t[std::size_t(i)], b = t[std::size_t((i + 1) % 3)];
                edges.push_back({std::min(a, b), std::max(a, b)});
            }
        std::sort(edges.begin(), edges.end());
        edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    }
    std::vector<PlacedPart> placed;
    placed.reserve(assembly.parts.size());
    for (std::size_t i = 0; i < assembly.parts.size(); ++i) {
        const auto& part = assembly.parts[i];
        const auto& mesh = assembly.meshes[std::size_t(part.mesh)];
        PlacedPart p;
        p.lo = Eigen::Vector3d::Constant(1e300);
        p.hi = -p.lo;
        for (const auto& v : mesh.vertices) {
            p.vertices.push_back(part.rotation * v + part.translation + offsets[i]);
            p.lo = p.lo.cwiseMin(p.vertices.back());
            p.hi = p.hi.cwiseMax(p.vertices.back());
        }
        p.triangles = mesh.triangles;
        p.edges = meshEdges[std::size_t(part.mesh)];
        for (std::size_t t = 0; t < p.triangles.size(); ++t) {
            const auto c = corners(p, t);
            p.triangleLo.push_back(c[0].cwiseMin(c[1]).cwiseMin(c[2]));
            p.triangleHi.push_back(c[0].cwiseMax(c[1]).cwiseMax(c[2]));
        }
        for (int axis = 0; axis < 3; ++axis) {
            auto& bins = p.bins[std::size_t(axis)];
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            bins.size = std::clamp(int(std::sqrt(double(p.triangles.size()) / 8.0)), 1, 64);
            bins.cellU = std::max((p.hi[u] - p.lo[u]) / bins.size, 1e-300);
            bins.cellV = std::max((p.hi[v] - p.lo[v]) / bins.size, 1e-300);
            bins.cells.assign(std::size_t(bins.size * bins.size), {});
            const auto cellOf = [&](double x, int k, double cell) {
                return std::clamp(int(std::floor((x - p.lo[k]) / cell)), 0, bins.size - 1);
            };
            for (std::size_t t = 0; t < p.triangles.size(); ++t)
                for (int bu = cellOf(p.triangleLo[t][u], u, bins.cellU);
                     bu <= cellOf(p.triangleHi[t][u], u, bins.cellU); ++bu)
                    for (int bv = cellOf(p.triangleLo[t][v], v, bins.cellV);
                         bv <= cellOf(p.triangleHi[t][v], v, bins.cellV); ++bv)
                        bins.cells[std::size_t(bu * bins.size + bv)].push_back(std::uint32_t(t));
        }
        placed.push_back(std::move(p));
    }
    return placed;
}

PlacedPart moved(const PlacedPart& part, const Eigen::Vector3d& offset)
{
    PlacedPart result = part;
    for (auto& v : result.vertices)
        v += offset;
    for (auto& v : result.triangleLo)
        v += offset;
    for (auto& v : result.triangleHi)
        v += offset;
    result.lo += offset;
    result.hi += offset;
    return result;
}

bool boxesOverlap(const PlacedPart& a, const PlacedPart& b, double margin)
{
    return boxOverlap(a.lo, a.hi, b.lo, b.hi, margin);
}

bool comeWithin(const PlacedPart& a, const PlacedPart& b, double distance)
{
    if (!boxesOverlap(a, b, distance))
        return false;
    const auto ta = trianglesNear(a, b.lo, b.hi, distance);
    const auto tb = trianglesNear(b, a.lo, a.hi, distance);
    const double d2 = distance * distance;
    for (const std::size_t i : ta)
        for (const std::size_t j : tb) {
            if (!boxOverlap(a.triangleLo[i], a.triangleHi[i], b.triangleLo[j], b.triangleHi[j], distance))
                continue;
            if (triangleDistanceSq(corners(a, i), corners(b, j)) <= d2)
                return true;
        }
    return false;
}

bool interpenetrate(const PlacedPart& a, const PlacedPart& b, double tolerance)
{
    if (!boxesOverlap(a, b, -tolerance))
        return false;
    return vertexInside(a, b, tolerance) || vertexInside(b, a, tolerance) || edgeCrossesFace(a, b, tolerance) ||
           edgeCrossesFace(b, a, tolerance);
}

double modelDiagonal(const examples::Assembly& assembly)
{
    return (assembly.facts.bboxMax - assembly.facts.bboxMin).norm();
}

}  // namespace unbolt::examples::test
