// ε per part and the fallback for parts whose per-vertex offset folds (erodeGeometry): a
// thin-walled part gets an ε below its half-wall, a finely filleted one is eroded after an
// inward simplification, and either result lies inside the part, within the stated bound.
#include "test_meshes.h"

#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/gpu/erosion.h"
#include "unbolt/gpu/inward_simplification.h"
#include "unbolt/gpu/mesh_preparation.h"
#include "unbolt/gpu/triangle_bvh.h"

#include <gtest/gtest.h>

namespace unbolt::gpu {
namespace {

// A closed 10 × 10 × 10 box with a cavity: walls 0.5 thick, though its principal extents are 10.
TriangleMesh hollowBox()
{
    TriangleMesh mesh = test::box({0, 0, 0}, {10, 10, 10});
    const TriangleMesh cavity = test::box({0.5, 0.5, 0.5}, {9.5, 9.5, 9.5});
    const std::uint32_t base = std::uint32_t(mesh.vertices.size());
    mesh.vertices.insert(mesh.vertices.end(), cavity.vertices.begin(), cavity.vertices.end());
    for (const Triangle& t : cavity.triangles)
        mesh.triangles.push_back({base + t[0], base + t[2], base + t[1]});  // facing into the cavity
    return mesh;
}

struct Eroded {
    GeometryReport report;
    PreparedGeometry prepared;
};

Eroded erodeAlone(const TriangleMesh& mesh, double epsilon)
{
    Scene scene;
    scene.geometries.push_back(mesh);
    scene.parts.push_back({0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()});
    Eroded out;
    out.report = erodeGeometry(scene, 0, epsilon, {}, out.prepared);
    return out;
}

// Every vertex of `eroded` lies inside `part`, at least `epsilon` from its surface and at most
// `bound`; every vertex of `part` lies within `bound` of the eroded surface.
void expectInsideWithin(const TriangleMesh& part, const TriangleMesh& eroded, double epsilon, double bound)
{
    const TriangleBvh partTree(part), erodedTree(eroded);
    double nearest = std::numeric_limits<double>::infinity(), farthest = 0;
    for (const Eigen::Vector3d& v : eroded.vertices) {
        EXPECT_TRUE(isInsideClosedMesh(partTree, v));
        nearest = std::min(nearest, partTree.distanceTo(v));
        farthest = std::max(farthest, partTree.distanceTo(v));
    }
    for (const Eigen::Vector3d& v : part.vertices)
        farthest = std::max(farthest, erodedTree.distanceTo(v));
    EXPECT_GE(nearest, epsilon * (1 - 1e-6));
    EXPECT_LE(farthest, bound);
}

TEST(PartErosion, WallThicknessSeesTheWallsNotTheExtents)
{
    EXPECT_NEAR(wallThickness(hollowBox(), 0.05), 0.5, 1e-9);
    EXPECT_NEAR(wallThickness(test::box({0, 0, 0}, {5, 5, 0.2}), 0.05), 0.2, 1e-9);
    // The cap keeps ε to a quarter of the wall, below the 1.0 of a tenth of the extent.
    EXPECT_NEAR(epsilonCap(hollowBox()), 0.125, 1e-9);
    // A solid box keeps the cap of its extent (the examples' ε does not change).
    EXPECT_NEAR(epsilonCap(test::box({0, 0, 0}, {5, 5, 0.2})), 0.02, 1e-12);
}

TEST(PartErosion, AThinWalledPartGetsAnEpsilonBelowItsHalfWallAndErodes)
{
    const TriangleMesh part = hollowBox();
    const Eroded eroded = erodeAlone(part, 1.0);
    ASSERT_EQ(eroded.report.status, ErosionStatus::Eroded) << eroded.report.problem;
    EXPECT_LT(eroded.report.epsilon, 0.25);
    EXPECT_NEAR(eroded.report.epsilon, 0.125, 1e-9);
    EXPECT_FALSE(eroded.report.thin);  // the first ε tried was already right
    EXPECT_EQ(eroded.report.simplification, 0.0);
    expectInsideWithin(part, eroded.prepared.mesh, 0.125, 0.125 * std::sqrt(3.0) + 1e-9);
}

TEST(PartErosion, APartWithDetailFinerThanEpsilonErodesAfterAnInwardSimplification)
{
    const TriangleMesh part = test::boxWithARivet();
    ASSERT_TRUE(isClosedManifold(part));
    ASSERT_GT(signedVolume(part), 0);
    const double epsilon = 0.1;
    // The rivet is finer than ε: the per-vertex offset folds on it.
    EXPECT_EQ(erodeMesh(part, true, {epsilon}).report.status, ErosionStatus::Failed);
    const Eroded eroded = erodeAlone(part, epsilon);
    ASSERT_EQ(eroded.report.status, ErosionStatus::Eroded) << eroded.report.problem;
    EXPECT_EQ(eroded.report.epsilon, epsilon);
    EXPECT_EQ(eroded.report.simplification, epsilon);
    const TriangleMesh& mesh = eroded.prepared.mesh;
    EXPECT_LT(mesh.triangles.size(), part.triangles.size());
    EXPECT_TRUE(prepareMesh(mesh).report.closed);
    EXPECT_TRUE(selfIntersections(mesh).empty());
    // Inside by ε, within ε + the simplification (times a corner's miter, √3) of the part.
    expectInsideWithin(part, mesh, epsilon, std::sqrt(3.0) * (epsilon + eroded.report.simplification));
    // Reopened projects rebuild the same mesh from the report alone.
    Scene scene;
    scene.geometries.push_back(part);
    EXPECT_EQ(prepareAsReported(scene, eroded.report).mesh.vertices, mesh.vertices);
}

}  // namespace
}  // namespace unbolt::gpu
