// The triangle BVH (see triangle_bvh.h).
#include "unbolt/gpu/triangle_bvh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <numeric>

namespace unbolt::gpu {
namespace {
constexpr std::uint32_t kLeafSize = 4;
constexpr int kMaximumDepth = 48;  // the query stack holds 64 entries
}  // namespace

TriangleBvh::TriangleBvh(const TriangleMesh& mesh) : m_mesh(&mesh)
{
    const std::uint32_t n = std::uint32_t(mesh.triangles.size());
    if (n == 0)
        return;
    m_order.resize(n);
    std::iota(m_order.begin(), m_order.end(), 0u);
    std::vector<Eigen::Vector3d> centroids(n);
    for (std::uint32_t t = 0; t < n; ++t) {
        const TriangleVertices v = triangle(t);
        centroids[t] = (v.a + v.b + v.c) / 3.0;
    }
    m_nodes.reserve(2 * n / kLeafSize + 2);
    m_nodes.emplace_back();
    build(0, 0, n, centroids, 0);
    m_triangleBoxes.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        const TriangleVertices v = triangle(m_order[i]);
        BoundingBox box;
        box.extend(v.a);
        box.extend(v.b);
        box.extend(v.c);
        m_triangleBoxes[i] = box;
    }
}

void TriangleBvh::build(std::uint32_t node, std::uint32_t begin, std::uint32_t end,
                        std::vector<Eigen::Vector3d>& centroids, int depth)
{
    BoundingBox box, centroidBox;
    for (std::uint32_t i = begin; i < end; ++i) {
        const TriangleVertices v = triangle(m_order[i]);
        box.extend(v.a);
        box.extend(v.b);
        box.extend(v.c);
        centroidBox.extend(centroids[m_order[i]]);
    }
    m_nodes[node].box = box;
    if (end - begin <= kLeafSize || depth >= kMaximumDepth) {
        m_nodes[node].first = begin;
        m_nodes[node].count = end - begin;
        return;
    }
    int axis = 0;
    (centroidBox.max - centroidBox.min).maxCoeff(&axis);
    const std::uint32_t middle = begin + (end - begin) / 2;
    std::nth_element(m_order.begin() + begin, m_order.begin() + middle, m_order.begin() + end,
                     [&](std::uint32_t x, std::uint32_t y) { return centroids[x][axis] < centroids[y][axis]; });
    const std::uint32_t left = std::uint32_t(m_nodes.size());
    m_nodes.emplace_back();
    m_nodes.emplace_back();
    m_nodes[node].first = left;
    m_nodes[node].count = 0;
    build(left, begin, middle, centroids, depth + 1);
    build(left + 1, middle, end, centroids, depth + 1);
}

bool TriangleBvh::rayMeetsBox(const BoundingBox& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction)
{
    double t0 = 0, t1 = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
        if (direction[k] == 0) {
            if (origin[k] < box.min[k] || origin[k] > box.max[k])
                return false;
            continue;
        }
        double a = (box.min[k] - origin[k]) / direction[k], b = (box.max[k] - origin[k]) / direction[k];
        if (a > b)
            std::swap(a, b);
        t0 = std::max(t0, a);
        t1 = std::min(t1, b);
    }
    return t0 <= t1 * (1 + 1e-12) + 1e-300;
}

bool TriangleBvh::rayCrossesTriangle(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                     const TriangleVertices& v)
{
    const Eigen::Vector3d e1 = v.b - v.a, e2 = v.c - v.a, p = direction.cross(e2);
    const double det = e1.dot(p);
    if (det == 0)
        return false;
    const double inverse = 1.0 / det;
    const Eigen::Vector3d s = origin - v.a;
    const double u = s.dot(p) * inverse;
    if (u < 0 || u > 1)
        return false;
    const Eigen::Vector3d q = s.cross(e1);
    const double w = direction.dot(q) * inverse;
    if (w < 0 || u + w > 1)
        return false;
    return e2.dot(q) * inverse > 0;
}

double TriangleBvh::distanceTo(const Eigen::Vector3d& p, Eigen::Vector3d* closest) const
{
    double best = std::numeric_limits<double>::infinity();
    if (m_nodes.empty())
        return best;
    auto boxDistance2 = [&](const BoundingBox& b) {
        return (b.min - p).cwiseMax(p - b.max).cwiseMax(0.0).squaredNorm();
    };
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = m_nodes[stack[--top]];
        if (boxDistance2(node.box) >= best * best)
            continue;
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                const Eigen::Vector3d q = closestPointOnTriangle(p, triangle(m_order[i]));
                const double d = (q - p).norm();
                if (d < best) {
                    best = d;
                    if (closest)
                        *closest = q;
                }
            }
        } else {
            // Visit the nearer child first.
            const std::uint32_t a = node.first, b = node.first + 1;
            const bool aFirst = boxDistance2(m_nodes[a].box) <= boxDistance2(m_nodes[b].box);
            stack[top++] = aFirst ? b : a;
            stack[top++] = aFirst ? a : b;
        }
    }
    return best;
}

double TriangleBvh::raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double maxT) const
{
    double best = -1;
    if (m_nodes.empty())
        return best;
    const Eigen::Vector3d inverse = direction.cwiseInverse();
    auto slab = [&](const BoundingBox& b, double limit) {
        double t0 = 0, t1 = limit;
        for (int k = 0; k < 3; ++k) {
            double a = (b.min[k] - origin[k]) * inverse[k], c = (b.max[k] - origin[k]) * inverse[k];
            if (std::isnan(a) || std::isnan(c)) {
                if (origin[k] < b.min[k] || origin[k] > b.max[k])
                    return false;
                continue;
            }
            if (a > c)
                std::swap(a, c);
            t0 = std::max(t0, a);
            t1 = std::min(t1, c);
        }
        return t0 <= t1;
    };
    double limit = maxT;
    std::uint32_t stack[64];
    int top = 0;
    stack[top++] = 0;
    while (top > 0) {
        const Node& node = m_nodes[stack[--top]];
        if (!slab(node.box, limit))
            continue;
        if (node.count > 0) {
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i) {
                const TriangleVertices v = triangle(m_order[i]);
                const Eigen::Vector3d e1 = v.b - v.a, e2 = v.c - v.a, p = direction.cross(e2);
                const double det = e1.dot(p);
                if (det == 0)
                    continue;
                const Eigen::Vector3d s = origin - v.a;
                const double u = s.dot(p) / det;
                if (u < 0 || u > 1)
                    continue;
                const Eigen::Vector3d q = s.cross(e1);
                const double w = direction.dot(q) / det;
                if (w < 0 || u + w > 1)
                    continue;
                const double t = e2.dot(q) / det;
                if (t > 0 && t <= limit) {
                    limit = t;
                    best = t;
                }
            }
        } else {
            stack[top++] = node.first;
            stack[top++] = node.first + 1;
        }
    }
    return best;
}

}  // namespace unbolt::gpu
