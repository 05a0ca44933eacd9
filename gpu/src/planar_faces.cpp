// Grouping of tied coplanar triangles (see planar_faces.h).
#include "unbolt/gpu/planar_faces.h"

#include "unbolt/gpu/prepared_geometry.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace unbolt::gpu {
namespace {

bool unitNormal(const Eigen::Vector3d& n)
{
    const double n2 = n.squaredNorm();
    return n2 > 1 - 1e-9 && n2 < 1 + 1e-9;
}

// Connected components of a face's boundary edges: one vertex of each.
std::vector<std::uint32_t> boundaryComponents(const PlanarFace& face)
{
    const auto local = [&](std::uint32_t v) {
        return std::size_t(std::lower_bound(face.vertices.begin(), face.vertices.end(), v) - face.vertices.begin());
    };
    std::vector<std::size_t> parent(face.vertices.size());
    std::iota(parent.begin(), parent.end(), std::size_t(0));
    const auto root = [&](std::size_t x) {
        while (parent[x] != x)
            x = parent[x] = parent[parent[x]];
        return x;
    };
    for (const auto& [a, b] : face.boundary)
        parent[root(local(a))] = root(local(b));
    std::vector<std::uint32_t> out;
    std::vector<char> seen(face.vertices.size(), 0);
    for (const auto& edge : face.boundary) {
        const std::size_t r = root(local(edge[0]));
        if (!seen[r]) {
            seen[r] = 1;
            out.push_back(edge[0]);
        }
    }
    return out;
}

}  // namespace

PlanarFaces findPlanarFaces(const TriangleMesh& mesh, const std::vector<Eigen::Vector3d>& faceNormals,
                            const std::vector<EdgeFeature>& edges)
{
    const std::size_t triangleCount = mesh.triangles.size();
    PlanarFaces out;
    out.faceOfTriangle.assign(triangleCount, kNoPlanarFace);

    // Only triangles whose three edges are regular (exactly two faces) join faces, so that every
    // edge of a face's triangles is seen below with both its sides.
    std::vector<int> regularEdges(triangleCount, 0);
    std::vector<std::vector<std::uint32_t>> adjacent(triangleCount);
    for (const EdgeFeature& e : edges) {
        if (e.irregular || e.faces[0] == kNoFace || e.faces[1] == kNoFace)
            continue;
        ++regularEdges[e.faces[0]];
        ++regularEdges[e.faces[1]];
        adjacent[e.faces[0]].push_back(e.faces[1]);
        adjacent[e.faces[1]].push_back(e.faces[0]);
    }
    const auto groupable = [&](std::uint32_t t) { return regularEdges[t] == 3 && unitNormal(faceNormals[t]); };

    const double tolerance = kPlanarFaceAngle * std::max(boundingBox(mesh).diagonal(), 1e-300);
    std::vector<std::uint32_t> stack;
    for (std::uint32_t seed = 0; seed < triangleCount; ++seed) {
        if (out.faceOfTriangle[seed] != kNoPlanarFace || !groupable(seed))
            continue;
        const Eigen::Vector3d& normal = faceNormals[seed];
        const double offset = normal.dot(mesh.vertices[mesh.triangles[seed][0]]);
        const auto inPlane = [&](std::uint32_t t) {
            if (!groupable(t) || normal.cross(faceNormals[t]).norm() > kPlanarFaceAngle ||
                normal.dot(faceNormals[t]) <= 0)
                return false;
            for (std::uint32_t v : mesh.triangles[t])
                if (std::abs(normal.dot(mesh.vertices[v]) - offset) > tolerance)
                    return false;
            return true;
        };
        const std::uint32_t id = std::uint32_t(out.faces.size());
        PlanarFace face;
        face.normal = normal;
        out.faceOfTriangle[seed] = id;
        stack.assign(1, seed);
        while (!stack.empty()) {
            const std::uint32_t t = stack.back();
            stack.pop_back();
            face.triangles.push_back(t);
            for (std::uint32_t u : adjacent[t])
                if (out.faceOfTriangle[u] == kNoPlanarFace && inPlane(u)) {
                    out.faceOfTriangle[u] = id;
                    stack.push_back(u);
                }
        }
        if (face.triangles.size() < 2) {
            out.faceOfTriangle[seed] = kNoPlanarFace;
            continue;
        }
        std::sort(face.triangles.begin(), face.triangles.end());
        for (std::uint32_t t : face.triangles)
            face.vertices.insert(face.vertices.end(), mesh.triangles[t].begin(), mesh.triangles[t].end());
        std::sort(face.vertices.begin(), face.vertices.end());
        face.vertices.erase(std::unique(face.vertices.begin(), face.vertices.end()), face.vertices.end());
        out.faces.push_back(std::move(face));
    }

    out.interiorEdge.assign(edges.size(), 0);
    for (std::size_t i = 0; i < edges.size(); ++i) {
        const EdgeFeature& e = edges[i];
        if (e.irregular || e.faces[0] == kNoFace || e.faces[1] == kNoFace)
            continue;
        const std::uint32_t f0 = out.faceOfTriangle[e.faces[0]], f1 = out.faceOfTriangle[e.faces[1]];
        if (f0 == f1) {
            out.interiorEdge[i] = f0 != kNoPlanarFace;
            continue;  // interior to a face, or in none
        }
        for (std::uint32_t f : {f0, f1})
            if (f != kNoPlanarFace)
                out.faces[f].boundary.push_back({e.v0, e.v1});
    }
    for (PlanarFace& face : out.faces)
        face.boundaryComponents = boundaryComponents(face);
    return out;
}

}  // namespace unbolt::gpu
