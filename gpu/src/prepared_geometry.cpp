// Features of prepared geometries (see prepared_geometry.h).
#include "unbolt/gpu/prepared_geometry.h"

#include "unbolt/gpu/gauss_map_index.h"

#include <Eigen/Geometry>

#include <algorithm>

namespace unbolt::gpu {

PreparedGeometry prepareGeometry(const TriangleMesh& mesh, bool closed, double epsilon)
{
    PreparedGeometry g;
    g.closed = closed;
    g.frame = principalFrame(mesh);
    if (epsilon > 0) {
        ErodedMesh eroded = erodeMesh(mesh, closed, {epsilon});
        g.mesh = std::move(eroded.mesh);
        g.erosion = eroded.report;
    } else {
        g.mesh = mesh;
    }
    const TriangleMesh& m = g.mesh;
    g.faceNormals.resize(m.triangles.size());
    for (std::size_t t = 0; t < m.triangles.size(); ++t)
        g.faceNormals[t] = triangleAreaVector(m, m.triangles[t]).normalized();

    // Edge uses grouped by undirected edge.
    struct Use {
        std::uint64_t key;
        std::uint32_t triangle;
        int corner;  // the edge runs from corner to corner + 1
    };
    std::vector<Use> uses;
    uses.reserve(3 * m.triangles.size());
    for (std::uint32_t t = 0; t < m.triangles.size(); ++t)
        for (int k = 0; k < 3; ++k) {
            std::uint32_t a = m.triangles[t][k], b = m.triangles[t][(k + 1) % 3];
            if (a > b)
                std::swap(a, b);
            uses.push_back({(std::uint64_t(a) << 32) | b, t, k});
        }
    std::sort(uses.begin(), uses.end(),
              [](const Use& x, const Use& y) { return x.key != y.key ? x.key < y.key : x.triangle < y.triangle; });
    g.neighbours.assign(m.vertices.size(), {});
    g.irregularVertex.assign(m.vertices.size(), 0);
    for (std::size_t i = 0; i < uses.size();) {
        std::size_t j = i;
        while (j < uses.size() && uses[j].key == uses[i].key)
            ++j;
        EdgeFeature edge;
        edge.v0 = std::uint32_t(uses[i].key >> 32);
        edge.v1 = std::uint32_t(uses[i].key & 0xffffffffu);
        const Eigen::Vector3d p = m.vertices[edge.v0];
        const Eigen::Vector3d axis = (m.vertices[edge.v1] - p).normalized();
        const std::size_t count = j - i;
        edge.irregular = count != 2;
        for (std::size_t k = 0; k < std::min<std::size_t>(count, 2); ++k) {
            edge.faces[k] = uses[i + k].triangle;
            const Triangle& tri = m.triangles[uses[i + k].triangle];
            const Eigen::Vector3d r = m.vertices[tri[(uses[i + k].corner + 2) % 3]] - p;
            edge.inFace[k] = (r - r.dot(axis) * axis).normalized();
        }
        if (count == 2) {
            // Reflex when face 1 rises above face 0's plane (beyond a relative tolerance).
            const Eigen::Vector3d& n0 = g.faceNormals[uses[i].triangle];
            edge.reflex = n0.dot(edge.inFace[1]) > 1e-9;
        }
        if (edge.irregular) {
            g.irregularVertex[edge.v0] = 1;
            g.irregularVertex[edge.v1] = 1;
        }
        g.neighbours[edge.v0].push_back(edge.v1);
        g.neighbours[edge.v1].push_back(edge.v0);
        g.edges.push_back(edge);
        i = j;
    }

    const BoundingBox box = boundingBox(m);
    if (!box.isEmpty()) {
        g.boundingCentre = 0.5 * (box.min + box.max);
        for (const Eigen::Vector3d& v : m.vertices)
            g.boundingRadius = std::max(g.boundingRadius, (v - g.boundingCentre).norm());
    }
    g.planarFaces = findPlanarFaces(m, g.faceNormals, g.edges);
    if (closed)
        g.core = solidCore(m);
    g.gaussMap = std::make_shared<const GaussMapIndex>(g);
    return g;
}

}  // namespace unbolt::gpu
