// A bounding-volume hierarchy over a mesh's triangles (median split, axis-aligned boxes) for
// overlap, proximity and ray queries in the mesh's own frame.
#pragma once

#include "unbolt/gpu/mesh.h"
#include "unbolt/gpu/triangle_geometry.h"

#include <cstdint>
#include <vector>

namespace unbolt::gpu {

class TriangleBvh {
public:
    TriangleBvh() = default;
    // Keeps a pointer to `mesh`, which must outlive the tree and not change.
    explicit TriangleBvh(const TriangleMesh& mesh);

    const TriangleMesh& mesh() const { return *m_mesh; }
    BoundingBox bounds() const { return m_nodes.empty() ? BoundingBox{} : m_nodes.front().box; }
    TriangleVertices triangle(std::uint32_t t) const
    {
        const Triangle& tri = m_mesh->triangles[t];
        return {m_mesh->vertices[tri[0]], m_mesh->vertices[tri[1]], m_mesh->vertices[tri[2]]};
    }

    // Calls visit(triangle) for every triangle whose box overlaps `box`.
    template <typename Visit>
    void forEachOverlapping(const BoundingBox& box, Visit&& visit) const
    {
        if (m_nodes.empty())
            return;
        std::uint32_t stack[64];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& node = m_nodes[stack[--top]];
            if (!overlaps(node.box, box))
                continue;
            if (node.count > 0) {
                for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
                    if (overlaps(m_triangleBoxes[i], box))
                        visit(m_order[i]);
            } else {
                stack[top++] = node.first;
                stack[top++] = node.first + 1;
            }
        }
    }

    // Distance from p to the surface (infinity for an empty mesh), and the closest point.
    double distanceTo(const Eigen::Vector3d& p, Eigen::Vector3d* closest = nullptr) const;

    // Calls visit(triangle) for every triangle the ray origin + t·direction crosses at t > 0
    // (Möller–Trumbore, for parity counts).
    template <typename Visit>
    void forEachRayHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, Visit&& visit) const
    {
        if (m_nodes.empty())
            return;
        std::uint32_t stack[64];
        int top = 0;
        stack[top++] = 0;
        while (top > 0) {
            const Node& node = m_nodes[stack[--top]];
            if (!rayMeetsBox(node.box, origin, direction))
                continue;
            if (node.count > 0) {
                for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
                    if (rayCrossesTriangle(origin, direction, triangle(m_order[i])))
                        visit(m_order[i]);
            } else {
                stack[top++] = node.first;
                stack[top++] = node.first + 1;
            }
        }
    }

    // Nearest ray hit t in (0, maxT] of origin + t·direction, or a negative value for none.
    double raycast(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double maxT) const;

    static bool rayMeetsBox(const BoundingBox& box, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction);
    static bool rayCrossesTriangle(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                                   const TriangleVertices& t);

    static bool overlaps(const BoundingBox& a, const BoundingBox& b)
    {
        return (a.min.array() <= b.max.array()).all() && (b.min.array() <= a.max.array()).all();
    }

private:
    struct Node {
        BoundingBox box;
        std::uint32_t first = 0;  // leaf: first index into m_order; inner: left child (right = +1)
        std::uint32_t count = 0;  // triangles in a leaf, 0 for inner nodes
    };
    void build(std::uint32_t node, std::uint32_t begin, std::uint32_t end, std::vector<Eigen::Vector3d>& centroids,
               int depth);

    const TriangleMesh* m_mesh = nullptr;
    std::vector<Node> m_nodes;
    std::vector<std::uint32_t> m_order;
    std::vector<BoundingBox> m_triangleBoxes;  // in m_order's order
};

}  // namespace unbolt::gpu
