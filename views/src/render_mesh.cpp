// Crease-split normals and feature edges of one geometry (see render_mesh.h).
#include "unbolt/views/render_mesh.h"

#include <algorithm>
#include <cmath>

namespace unbolt::views {
namespace {

struct TriangleNormals {
    std::vector<Eigen::Vector3d> area;  // area-weighted, for smoothing
    std::vector<Eigen::Vector3d> unit;  // zero for degenerate triangles
};

TriangleNormals triangleNormals(const gpu::TriangleMesh& mesh)
{
    TriangleNormals normals;
    normals.area.reserve(mesh.triangles.size());
    normals.unit.reserve(mesh.triangles.size());
    for (const gpu::Triangle& t : mesh.triangles) {
        const Eigen::Vector3d a = gpu::triangleAreaVector(mesh, t);
        normals.area.push_back(a);
        const double length = a.norm();
        normals.unit.push_back(length > 0 ? Eigen::Vector3d(a / length) : Eigen::Vector3d::Zero());
    }
    return normals;
}

// The triangles around each vertex, in compressed rows.
struct VertexTriangles {
    std::vector<std::uint32_t> offsets;
    std::vector<std::uint32_t> triangles;
};

VertexTriangles vertexTriangles(const gpu::TriangleMesh& mesh)
{
    VertexTriangles result;
    result.offsets.assign(mesh.vertices.size() + 1, 0);
    for (const gpu::Triangle& t : mesh.triangles)
        for (std::uint32_t v : t)
            ++result.offsets[v + 1];
    for (std::size_t i = 1; i < result.offsets.size(); ++i)
        result.offsets[i] += result.offsets[i - 1];
    result.triangles.resize(result.offsets.back());
    std::vector<std::uint32_t> fill(result.offsets.begin(), result.offsets.end() - 1);
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t)
        for (std::uint32_t v : mesh.triangles[t])
            result.triangles[fill[v]++] = t;
    return result;
}

RenderVertex renderVertex(const Eigen::Vector3d& position, const Eigen::Vector3d& normal)
{
    RenderVertex v{};
    for (int i = 0; i < 3; ++i) {
        v.position[i] = float(position[i]);
        v.normal[i] = float(normal[i]);
    }
    return v;
}

bool sameNormal(const RenderVertex& v, const Eigen::Vector3d& normal)
{
    return v.normal[0] == float(normal.x()) && v.normal[1] == float(normal.y()) && v.normal[2] == float(normal.z());
}

// Appends the feature edges; `firstCopy` maps a mesh vertex to one of its render vertices.
void appendFeatureEdges(const gpu::TriangleMesh& mesh, const TriangleNormals& normals, double cosFeature,
                        const std::vector<std::uint32_t>& firstCopy, RenderMesh& out)
{
    struct HalfEdge {
        std::uint64_t key;
        std::uint32_t triangle;
        bool operator<(const HalfEdge& other) const
        {
            return key < other.key || (key == other.key && triangle < other.triangle);
        }
    };
    std::vector<HalfEdge> halfEdges;
    halfEdges.reserve(3 * mesh.triangles.size());
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        const gpu::Triangle& tri = mesh.triangles[t];
        for (int i = 0; i < 3; ++i) {
            const std::uint32_t a = std::min(tri[i], tri[(i + 1) % 3]);
            const std::uint32_t b = std::max(tri[i], tri[(i + 1) % 3]);
            if (a != b)
                halfEdges.push_back({(std::uint64_t(a) << 32) | b, t});
        }
    }
    std::sort(halfEdges.begin(), halfEdges.end());
    for (std::size_t i = 0; i < halfEdges.size();) {
        std::size_t j = i + 1;
        while (j < halfEdges.size() && halfEdges[j].key == halfEdges[i].key)
            ++j;
        // Boundary and non-manifold edges always show; a manifold edge shows at a crease.
        bool feature = j - i != 2;
        if (!feature)
            feature = normals.unit[halfEdges[i].triangle].dot(normals.unit[halfEdges[i + 1].triangle]) < cosFeature;
        if (feature) {
            out.edges.push_back(firstCopy[std::uint32_t(halfEdges[i].key >> 32)]);
            out.edges.push_back(firstCopy[std::uint32_t(halfEdges[i].key & 0xffffffffu)]);
        }
        i = j;
    }
}

}  // namespace

RenderMesh buildRenderMesh(const gpu::TriangleMesh& mesh, double featureAngleDegrees)
{
    const double cosFeature = std::cos(featureAngleDegrees * 3.14159265358979323846 / 180.0);
    const TriangleNormals normals = triangleNormals(mesh);
    const VertexTriangles around = vertexTriangles(mesh);

    RenderMesh out;
    out.vertices.reserve(mesh.vertices.size());
    out.triangles.resize(3 * mesh.triangles.size());
    // The render vertices made for each mesh vertex so far, to share equal normals.
    std::vector<std::vector<std::uint32_t>> copies(mesh.vertices.size());
    std::vector<std::uint32_t> firstCopy(mesh.vertices.size(), 0);
    for (std::uint32_t t = 0; t < mesh.triangles.size(); ++t) {
        for (int corner = 0; corner < 3; ++corner) {
            const std::uint32_t v = mesh.triangles[t][corner];
            // A corner's normal averages the faces around its vertex within the crease angle
            // of its own face; the fixed summation order makes equal sets give equal bits.
            Eigen::Vector3d sum = Eigen::Vector3d::Zero();
            for (std::uint32_t k = around.offsets[v]; k < around.offsets[v + 1]; ++k) {
                const std::uint32_t other = around.triangles[k];
                if (normals.unit[t].dot(normals.unit[other]) >= cosFeature)
                    sum += normals.area[other];
            }
            if (sum.norm() == 0)
                sum = normals.area[t].norm() > 0 ? normals.area[t] : Eigen::Vector3d::UnitZ();
            const Eigen::Vector3d normal = sum.normalized();
            std::uint32_t index = 0;
            const auto found = std::find_if(copies[v].begin(), copies[v].end(),
                                            [&](std::uint32_t c) { return sameNormal(out.vertices[c], normal); });
            if (found != copies[v].end()) {
                index = *found;
            } else {
                index = std::uint32_t(out.vertices.size());
                out.vertices.push_back(renderVertex(mesh.vertices[v], normal));
                if (copies[v].empty())
                    firstCopy[v] = index;
                copies[v].push_back(index);
            }
            out.triangles[3 * t + corner] = index;
        }
    }
    appendFeatureEdges(mesh, normals, cosFeature, firstCopy, out);
    return out;
}

}  // namespace unbolt::views
