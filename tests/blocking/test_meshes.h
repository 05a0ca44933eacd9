// Small closed meshes for blocking-engine tests (boxes and cylinders), a scene of them, and
// coarse sampling settings for comparing whole stores quickly.
#pragma once

#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/gpu/mesh.h"
#include "unbolt/gpu/mesh_preparation.h"
#include "unbolt/gpu/scene.h"

#include <cmath>

namespace unbolt::gpu::test {

// Axis-aligned box [lo, hi], outward oriented, 12 triangles.
inline TriangleMesh box(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi)
{
    TriangleMesh mesh;
    for (int i = 0; i < 8; ++i)
        mesh.vertices.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
    const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
    for (const auto& q : quads) {
        mesh.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[1]), std::uint32_t(q[2])});
        mesh.triangles.push_back({std::uint32_t(q[0]), std::uint32_t(q[2]), std::uint32_t(q[3])});
    }
    return mesh;
}

// Cylinder along z with `segments` sides, radius r, from z0 to z1, outward oriented.
inline TriangleMesh cylinder(double r, double z0, double z1, int segments)
{
    TriangleMesh mesh;
    const double pi = std::acos(-1.0);
    for (int i = 0; i < segments; ++i) {
        const double a = 2 * pi * i / segments;
        mesh.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z0);
        mesh.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z1);
    }
    const std::uint32_t bottom = std::uint32_t(mesh.vertices.size());
    mesh.vertices.emplace_back(0, 0, z0);
    const std::uint32_t top = std::uint32_t(mesh.vertices.size());
    mesh.vertices.emplace_back(0, 0, z1);
    for (int i = 0; i < segments; ++i) {
        const std::uint32_t a0 = std::uint32_t(2 * i), a1 = a0 + 1;
        const std::uint32_t b0 = std::uint32_t(2 * ((i + 1) % segments)), b1 = b0 + 1;
        mesh.triangles.push_back({a0, b0, b1});
        mesh.triangles.push_back({a0, b1, a1});
        mesh.triangles.push_back({bottom, b0, a0});
        mesh.triangles.push_back({top, a1, b1});
    }
    return mesh;
}

// A block resting on a 10 × 10 × 1 plate, and a lid (a second plate) floating above it at z = 5.
inline Scene blockUnderLidScene()
{
    Scene scene;
    scene.geometries.push_back(box({0, 0, 0}, {10, 10, 1}));
    scene.geometries.push_back(box({0, 0, 0}, {2, 2, 2}));
    scene.parts.push_back({0, Eigen::Matrix3d::Identity(), {0, 0, 0}});
    scene.parts.push_back({1, Eigen::Matrix3d::Identity(), {4, 4, 1}});
    scene.parts.push_back({0, Eigen::Matrix3d::Identity(), {0, 0, 5}});
    return scene;
}

// Few samples of every kind, on the CPU: for tests that compare two whole preprocessing runs.
inline BlockingSettings coarseSettings()
{
    BlockingSettings settings;
    settings.broadResolution = 15;
    settings.denseResolution = 5;
    settings.coneAngle = 0.1;
    settings.dualMidpoints = 8;
    settings.backend = BackendRequest::Cpu;
    return settings;
}

// Splits every triangle's vertices apart (as files with per-face normals store them).
inline TriangleMesh unwelded(const TriangleMesh& mesh)
{
    TriangleMesh out;
    for (const Triangle& t : mesh.triangles) {
        const std::uint32_t base = std::uint32_t(out.vertices.size());
        for (std::uint32_t v : t)
            out.vertices.push_back(mesh.vertices[v]);
        out.triangles.push_back({base, base + 1, base + 2});
    }
    return out;
}

// The box [0, 10] × [0, 10] × [0, 2] with a rivet head on its +x side: a pyramid 0.02 wide and
// 0.01 high, much finer than ε, as CAD tessellation of small features is.
inline TriangleMesh boxWithARivet()
{
    TriangleMesh mesh = box({0, 0, 0}, {10, 10, 2});
    // The +x face (vertices 1, 3, 5, 7 of test::box) as a ring around the rivet's base.
    std::erase_if(mesh.triangles, [&](const Triangle& t) {
        return mesh.vertices[t[0]].x() == 10 && mesh.vertices[t[1]].x() == 10 && mesh.vertices[t[2]].x() == 10;
    });
    const auto add = [&](double x, double y, double z) {
        mesh.vertices.emplace_back(x, y, z);
        return std::uint32_t(mesh.vertices.size() - 1);
    };
    const double w = 0.01;
    const std::uint32_t base[4] = {add(10, 5 - w, 1 - w), add(10, 5 + w, 1 - w), add(10, 5 + w, 1 + w),
                                   add(10, 5 - w, 1 + w)};
    const std::uint32_t apex = add(10.01, 5, 1);
    const std::uint32_t corners[4] = {1, 3, 7, 5};  // (10,0,0) (10,10,0) (10,10,2) (10,0,2)
    for (int k = 0; k < 4; ++k) {
        const std::uint32_t a = corners[k], b = corners[(k + 1) % 4], p = base[k], q = base[(k + 1) % 4];
        mesh.triangles.push_back({a, b, q});
        mesh.triangles.push_back({a, q, p});
        mesh.triangles.push_back({p, q, apex});
    }
    return prepareMesh(mesh).mesh;
}

}  // namespace unbolt::gpu::test
