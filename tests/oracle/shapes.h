// Closed, outward-oriented test solids for the oracle tests: unions of grid cells (L-blocks,
// slots, boxes with a through hole — non-convex, with reflex edges and tessellated planar faces),
// prisms and tubes, and random rigid motions.
#pragma once

#include "unbolt/gpu/mesh.h"

#include <Eigen/Geometry>

#include <cmath>
#include <functional>
#include <map>
#include <random>
#include <tuple>
#include <vector>

namespace unbolt::oracle::shapes {

using gpu::TriangleMesh;

// Appends the quad c0..c3 (cyclic) as two triangles facing `outward`.
inline void addQuad(TriangleMesh& mesh, std::array<std::uint32_t, 4> c, const Eigen::Vector3d& outward)
{
    const Eigen::Vector3d n =
        (mesh.vertices[c[1]] - mesh.vertices[c[0]]).cross(mesh.vertices[c[2]] - mesh.vertices[c[0]]);
    if (n.dot(outward) < 0)
        std::swap(c[1], c[3]);
    mesh.triangles.push_back({c[0], c[1], c[2]});
    mesh.triangles.push_back({c[0], c[2], c[3]});
}

// The union of the cells [xs[i], xs[i+1]] × [ys[j], ys[j+1]] × [zs[k], zs[k+1]] with
// filled(i, j, k). Cells that touch only along an edge or at a corner would be non-manifold:
// the shapes below avoid them.
inline TriangleMesh cellSolid(const std::vector<double>& xs, const std::vector<double>& ys,
                              const std::vector<double>& zs, const std::function<bool(int, int, int)>& filled)
{
    TriangleMesh mesh;
    std::map<std::tuple<int, int, int>, std::uint32_t> index;
    auto vertex = [&](int i, int j, int k) {
        const auto [it, added] = index.try_emplace({i, j, k}, std::uint32_t(mesh.vertices.size()));
        if (added)
            mesh.vertices.emplace_back(xs[std::size_t(i)], ys[std::size_t(j)], zs[std::size_t(k)]);
        return it->second;
    };
    const int nx = int(xs.size()) - 1, ny = int(ys.size()) - 1, nz = int(zs.size()) - 1;
    auto inside = [&](int i, int j, int k) {
        return i >= 0 && j >= 0 && k >= 0 && i < nx && j < ny && k < nz && filled(i, j, k);
    };
    for (int i = 0; i < nx; ++i)
        for (int j = 0; j < ny; ++j)
            for (int k = 0; k < nz; ++k) {
                if (!inside(i, j, k))
                    continue;
                for (int axis = 0; axis < 3; ++axis)
                    for (int side = 0; side < 2; ++side) {
                        int n[3] = {i, j, k};
                        n[axis] += side ? 1 : -1;
                        if (inside(n[0], n[1], n[2]))
                            continue;
                        // The face's four lattice corners, cyclic in the two other axes.
                        const int u = (axis + 1) % 3, v = (axis + 2) % 3;
                        std::array<std::uint32_t, 4> c{};
                        const int du[4] = {0, 1, 1, 0}, dv[4] = {0, 0, 1, 1};
                        for (int q = 0; q < 4; ++q) {
                            int p[3] = {i, j, k};
                            p[axis] += side;
                            p[u] += du[q];
                            p[v] += dv[q];
                            c[std::size_t(q)] = vertex(p[0], p[1], p[2]);
                        }
                        Eigen::Vector3d outward = Eigen::Vector3d::Zero();
                        outward[axis] = side ? 1 : -1;
                        addQuad(mesh, c, outward);
                    }
            }
    return mesh;
}

// An L: three of four columns of a 2 × 2 block.
inline TriangleMesh lBlock()
{
    return cellSolid({0, 0.9, 1.7}, {0, 0.7, 1.9}, {0, 0.6}, [](int i, int j, int) { return i == 0 || j == 0; });
}

// A box with a square through hole along z.
inline TriangleMesh holedBox()
{
    return cellSolid({0, 0.35, 1.05, 1.45}, {0, 0.4, 1.1, 1.5}, {0, 0.8},
                     [](int i, int j, int) { return !(i == 1 && j == 1); });
}

// A U: a block with a slot open towards +y.
inline TriangleMesh slotBlock()
{
    return cellSolid({0, 0.4, 1.2, 1.6}, {0, 0.45, 1.0}, {0, 0.9},
                     [](int i, int j, int) { return !(i == 1 && j == 1); });
}

// A box [lo, hi] (as cells: the faces are split into two triangles each).
inline TriangleMesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
    return cellSolid({lo.x(), hi.x()}, {lo.y(), hi.y()}, {lo.z(), hi.z()}, [](int, int, int) { return true; });
}

// A regular `sides`-gon of circumradius r extruded along z over [z0, z1] (corner 0 at `phase`).
inline TriangleMesh prism(int sides, double r, double z0, double z1, double phase = 0)
{
    TriangleMesh mesh;
    for (int i = 0; i < sides; ++i) {
        const double a = phase + 2 * std::acos(-1.0) * i / sides;
        mesh.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z0);
        mesh.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z1);
    }
    const auto bottom = std::uint32_t(mesh.vertices.size());
    mesh.vertices.emplace_back(0, 0, z0);
    mesh.vertices.emplace_back(0, 0, z1);
    const std::uint32_t top = bottom + 1;
    for (int i = 0; i < sides; ++i) {
        const auto a0 = std::uint32_t(2 * i), a1 = a0 + 1;
        const auto b0 = std::uint32_t(2 * ((i + 1) % sides)), b1 = b0 + 1;
        mesh.triangles.push_back({a0, b0, b1});
        mesh.triangles.push_back({a0, b1, a1});
        mesh.triangles.push_back({bottom, b0, a0});
        mesh.triangles.push_back({top, a1, b1});
    }
    return mesh;
}

// A tube: outer and inner regular `sides`-gons (same phase) extruded along z over [z0, z1].
inline TriangleMesh tube(int sides, double outer, double inner, double z0, double z1, double phase = 0)
{
    TriangleMesh mesh;
    for (int i = 0; i < sides; ++i) {
        const double a = phase + 2 * std::acos(-1.0) * i / sides;
        for (double r : {outer, inner})
            for (double z : {z0, z1})
                mesh.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
    // Vertex 4i + 0: outer z0, 1: outer z1, 2: inner z0, 3: inner z1.
    for (int i = 0; i < sides; ++i) {
        const auto a = std::uint32_t(4 * i), b = std::uint32_t(4 * ((i + 1) % sides));
        const Eigen::Vector3d radial = 0.5 * (mesh.vertices[a] + mesh.vertices[b]);
        const Eigen::Vector3d out(radial.x(), radial.y(), 0);
        addQuad(mesh, {a, b, b + 1, a + 1}, out);           // outer wall
        addQuad(mesh, {a + 2, b + 2, b + 3, a + 3}, -out);  // inner wall faces the axis
        addQuad(mesh, {a, b, b + 2, a + 2}, -Eigen::Vector3d::UnitZ());
        addQuad(mesh, {a + 1, b + 1, b + 3, a + 3}, Eigen::Vector3d::UnitZ());
    }
    return mesh;
}

inline Eigen::Matrix3d randomRotation(std::mt19937& random)
{
    std::normal_distribution<double> normal;
    return Eigen::Quaterniond(
               Eigen::Vector4d(normal(random), normal(random), normal(random), normal(random)).normalized())
        .toRotationMatrix();
}

}  // namespace unbolt::oracle::shapes
