// Exact-enough double-precision primitives on triangles: closest points, distances and
// intersection tests used by erosion checks and contact detection.
#pragma once

#include <Eigen/Core>

namespace unbolt::gpu {

struct TriangleVertices {
    Eigen::Vector3d a, b, c;
};

// The point of triangle t closest to p (Ericson, Real-Time Collision Detection §5.1.5).
Eigen::Vector3d closestPointOnTriangle(const Eigen::Vector3d& p, const TriangleVertices& t);

// Squared distance between segments [p0, p1] and [q0, q1], with the closest points.
double segmentSegmentDistanceSquared(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, const Eigen::Vector3d& q0,
                                     const Eigen::Vector3d& q1, Eigen::Vector3d& onP, Eigen::Vector3d& onQ);

// Distance between two triangles, with a closest point on each (onS on s, onT on t).
double triangleDistance(const TriangleVertices& s, const TriangleVertices& t, Eigen::Vector3d& onS,
                        Eigen::Vector3d& onT);
// The same for triangles known not to intersect, without testing that: the same value.
double disjointTriangleDistance(const TriangleVertices& s, const TriangleVertices& t, Eigen::Vector3d& onS,
                                Eigen::Vector3d& onT);

// True when the segment [p, q] crosses the triangle's interior or boundary (non-coplanar case).
bool segmentIntersectsTriangle(const Eigen::Vector3d& p, const Eigen::Vector3d& q, const TriangleVertices& t);

// True when two non-coplanar triangles intersect (some edge of one crosses the other).
bool trianglesIntersect(const TriangleVertices& s, const TriangleVertices& t);

}  // namespace unbolt::gpu
