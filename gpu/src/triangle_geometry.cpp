// Triangle closest points, distances and intersections (see triangle_geometry.h).
#include "unbolt/gpu/triangle_geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>

namespace unbolt::gpu {

Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const TriangleVertices& t)
{
    const Eigen::Vector3d ab = t.b - t.a, ac = t.c - t.a, ap = p - t.a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0 && d2 <= 0)
        return t.a;
    const Eigen::Vector3d bp = p - t.b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0 && d4 <= d3)
        return t.b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0 && d1 >= 0 && d3 <= 0)
        return t.a + d1 / (d1 - d3) * ab;
    const Eigen::Vector3d cp = p - t.c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0 && d5 <= d6)
        return t.c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0 && d2 >= 0 && d6 <= 0)
        return t.a + d2 / (d2 - d6) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
        return t.b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (t.c - t.b);
    const double denominator = 1.0 / (va + vb + vc);
    return t.a + ab * (vb * denominator) + ac * (vc * denominator);
}

double segmentSegmentDistanceSquared(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                                     const Eigen::Vector3d& q1, Eigen::Vector3d& onP, Eigen::Vector3d& onQ)
{
    // Ericson §5.1.9.
    const Eigen::Vector3d d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
    const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
    double s = 0, t = 0;
    if (a <= 0 && e <= 0) {
        onP = p0;
        onQ = q0;
        return (onP - onQ).squaredNorm();
    }
    if (a <= 0) {
        t = std::clamp(f / e, 0.0, 1.0);
    } else {
        const double c = d1.dot(r);
        if (e <= 0) {
            s = std::clamp(-c / a, 0.0, 1.0);
        } else {
            const double b = d1.dot(d2), denominator = a * e - b * b;
            s = denominator > 0 ? std::clamp((b * f - c * e) / denominator, 0.0, 1.0) : 0.0;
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
    onP = p0 + d1 * s;
    onQ = q0 + d2 * t;
    return (onP - onQ).squaredNorm();
}

bool segmentIntersectsTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const TriangleVertices& t)
{
    const Eigen::Vector3d normal = (t.b - t.a).cross(t.c - t.a);
    const double dp = normal.dot(p - t.a), dq = normal.dot(q - t.a);
    if ((dp > 0 && dq > 0) || (dp < 0 && dq < 0) || dp == dq)
        return false;
    const Eigen::Vector3d x = p + (q - p) * (dp / (dp - dq));
    // Inside test with edge normals (inclusive).
    const double e0 = normal.dot((t.b - t.a).cross(x - t.a));
    const double e1 = normal.dot((t.c - t.b).cross(x - t.b));
    const double e2 = normal.dot((t.a - t.c).cross(x - t.c));
    return (e0 >= 0 && e1 >= 0 && e2 >= 0) || (e0 <= 0 && e1 <= 0 && e2 <= 0);
}

bool trianglesIntersect(const TriangleVertices& s, const TriangleVertices& t)
{
    const std::array<std::pair<const Eigen::Vector3d*, const Eigen::Vector3d*>, 3> edgesS{
        {{&s.a, &s.b}, {&s.b, &s.c}, {&s.c, &s.a}}};
    const std::array<std::pair<const Eigen::Vector3d*, const Eigen::Vector3d*>, 3> edgesT{
        {{&t.a, &t.b}, {&t.b, &t.c}, {&t.c, &t.a}}};
    for (const auto& [p, q] : edgesS)
        if (segmentIntersectsTriangle(*p, *q, t))
            return true;
    for (const auto& [p, q] : edgesT)
        if (segmentIntersectsTriangle(*p, *q, s))
            return true;
    return false;
}

double triangleDistance(const TriangleVertices& s, const TriangleVertices& t, Eigen::Vector3d& onS,
                        Eigen::Vector3d& onT)
{
    if (trianglesIntersect(s, t)) {
        onS = onT = closestPointOnTriangle(s.a, t);
        return 0;
    }
    return disjointTriangleDistance(s, t, onS, onT);
}

double disjointTriangleDistance(const TriangleVertices& s, const TriangleVertices& t, Eigen::Vector3d& onS,
                                Eigen::Vector3d& onT)
{
    // The minimum is attained at an edge pair or at a vertex against a face.
    double best = std::numeric_limits<double>::infinity();
    const std::array<const Eigen::Vector3d*, 3> vs{&s.a, &s.b, &s.c}, vt{&t.a, &t.b, &t.c};
    Eigen::Vector3d p, q;
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const double d = segmentSegmentDistanceSquared(*vs[i], *vs[(i + 1) % 3], *vt[j], *vt[(j + 1) % 3], p, q);
            if (d < best) {
                best = d;
                onS = p;
                onT = q;
            }
        }
    for (int i = 0; i < 3; ++i) {
        q = closestPointOnTriangle(*vs[i], t);
        const double d = (q - *vs[i]).squaredNorm();
        if (d < best) {
            best = d;
            onS = *vs[i];
            onT = q;
        }
        p = closestPointOnTriangle(*vt[i], s);
        const double e = (p - *vt[i]).squaredNorm();
        if (e < best) {
            best = e;
            onS = p;
            onT = *vt[i];
        }
    }
    return std::sqrt(best);
}

}  // namespace unbolt::gpu
