// Erosion: every face plane moves inward by at least ε, flat faces stay flat, thin parts fail.
#include "test_meshes.h"

#include "unbolt/gpu/erosion.h"
#include "unbolt/gpu/mesh_preparation.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

namespace unbolt::gpu {
namespace {

// Checks the eroded mesh against the original: each vertex lies at least ε inside every
// original plane of its incident triangles, and each multi-triangle flat face stays flat.
void expectProperErosion(const TriangleMesh& original, const ErodedMesh& eroded, double epsilon)
{
    ASSERT_EQ(eroded.report.status, ErosionStatus::Eroded) << eroded.report.problem;
    EXPECT_EQ(eroded.report.facesBelowEpsilon, 0u);
    EXPECT_EQ(eroded.report.bentPlanarFaces, 0u);
    EXPECT_GE(eroded.report.minimumFaceOffset, epsilon * (1 - 1e-6));
    for (const Triangle& t : original.triangles) {
        const Eigen::Vector3d n = triangleAreaVector(original, t).normalized();
        const double offset = n.dot(original.vertices[t[0]]);
        for (std::uint32_t v : t)
            EXPECT_LE(n.dot(eroded.mesh.vertices[v]) - offset, -epsilon * (1 - 1e-6));
    }
    const std::vector<std::uint32_t> faces = planarFaces(original, 1e-5, 1e-12);
    for (std::size_t i = 0; i < original.triangles.size(); ++i)
        for (std::size_t j = i + 1; j < original.triangles.size(); ++j) {
            if (faces[i] != faces[j])
                continue;
            const Eigen::Vector3d n = triangleAreaVector(original, original.triangles[i]).normalized();
            const double plane = n.dot(eroded.mesh.vertices[original.triangles[i][0]]);
            for (std::uint32_t v : original.triangles[j])
                EXPECT_NEAR(n.dot(eroded.mesh.vertices[v]), plane, 1e-9 * epsilon + 1e-15);
        }
    EXPECT_LT(signedVolume(eroded.mesh), signedVolume(original));
}

TEST(Erosion, BoxShrinksByEpsilonOnEverySide)
{
    const TriangleMesh box = test::box({0, 0, 0}, {2, 3, 4});
    const ErodedMesh eroded = erodeMesh(box, true, {0.1});
    expectProperErosion(box, eroded, 0.1);
    const BoundingBox b = boundingBox(eroded.mesh);
    EXPECT_TRUE(b.min.isApprox(Eigen::Vector3d(0.1, 0.1, 0.1), 1e-12));
    EXPECT_TRUE(b.max.isApprox(Eigen::Vector3d(1.9, 2.9, 3.9), 1e-12));
}

TEST(Erosion, RandomBoxesAndCylindersUnderRandomMotions)
{
    std::mt19937 random(17);
    std::uniform_real_distribution<double> size(0.5, 5), unit(-1, 1);
    for (int trial = 0; trial < 30; ++trial) {
        TriangleMesh mesh = trial % 2 ? test::box({0, 0, 0}, {size(random), size(random), size(random)})
                                      : test::cylinder(size(random) / 2, 0, size(random), 8 + int(random() % 40));
        const Eigen::Matrix3d r =
            Eigen::Quaterniond(Eigen::Vector4d(unit(random), unit(random), unit(random), unit(random)).normalized())
                .toRotationMatrix();
        for (Eigen::Vector3d& v : mesh.vertices)
            v = r * v + Eigen::Vector3d(3, -2, 1);
        const PreparedMesh prepared = prepareMesh(mesh);
        const double epsilon = 0.01 * (1 + trial % 3);
        expectProperErosion(prepared.mesh, erodeMesh(prepared.mesh, prepared.report.closed, {epsilon}), epsilon);
    }
}

TEST(Erosion, TessellatedBoxFacesStayFlat)
{
    // A box whose faces are split into many triangles (as CAD tessellators do).
    TriangleMesh mesh;
    const int n = 4;
    auto grid = [&](const Eigen::Vector3d& origin, const Eigen::Vector3d& u, const Eigen::Vector3d& v) {
        const std::uint32_t base = std::uint32_t(mesh.vertices.size());
        for (int i = 0; i <= n; ++i)
            for (int j = 0; j <= n; ++j)
                mesh.vertices.push_back(origin + u * (double(i) / n) + v * (double(j) / n));
        for (int i = 0; i < n; ++i)
            for (int j = 0; j < n; ++j) {
                const std::uint32_t a = base + std::uint32_t(i * (n + 1) + j), b = a + std::uint32_t(n + 1);
                mesh.triangles.push_back({a, b, b + 1});
                mesh.triangles.push_back({a, b + 1, a + 1});
            }
    };
    const Eigen::Vector3d x(2, 0, 0), y(0, 1, 0), z(0, 0, 1.5);
    grid({0, 0, 0}, y, x);
    grid(z, x, y);
    grid({0, 0, 0}, x, z);
    grid(y, z, x);
    grid({0, 0, 0}, z, y);
    grid(x, y, z);
    const PreparedMesh prepared = prepareMesh(mesh);
    ASSERT_TRUE(prepared.report.closed);
    ASSERT_GT(signedVolume(prepared.mesh), 0);
    expectProperErosion(prepared.mesh, erodeMesh(prepared.mesh, true, {0.05}), 0.05);
}

TEST(Erosion, PartsThinnerThanTwoEpsilonFail)
{
    const TriangleMesh plate = test::box({0, 0, 0}, {1, 1, 0.05});
    const ErodedMesh eroded = erodeMesh(plate, true, {0.03});
    EXPECT_EQ(eroded.report.status, ErosionStatus::Failed);
    EXPECT_TRUE(eroded.report.thinnerThanTwoEpsilon);
    EXPECT_FALSE(eroded.report.problem.empty());
}

TEST(Erosion, OpenMeshesAreFlaggedForVolumetricRepair)
{
    TriangleMesh open = test::box({0, 0, 0}, {1, 1, 1});
    open.triangles.pop_back();
    const ErodedMesh eroded = erodeMesh(open, false, {0.01});
    EXPECT_EQ(eroded.report.status, ErosionStatus::NeedsVolumetricRepair);
    EXPECT_EQ(eroded.mesh.vertices, open.vertices);
}

TEST(Erosion, MiteredDisplacementSolvesPyramidApex)
{
    // Four planes meeting at an apex: no exact miter, the minimum-norm feasible point instead.
    std::vector<Eigen::Vector3d> normals;
    for (int k = 0; k < 4; ++k) {
        const double a = k * std::acos(-1.0) / 2;
        normals.push_back(Eigen::Vector3d(std::cos(a), std::sin(a), 0.7).normalized());
    }
    normals[0] = Eigen::Vector3d(1, 0, 0.3).normalized();  // make it irregular
    Eigen::Vector3d d;
    ASSERT_TRUE(miteredDisplacement(normals, 0.1, d));
    for (const Eigen::Vector3d& n : normals)
        EXPECT_LE(n.dot(d), -0.1 + 1e-12);
    // Opposite planes (a zero-thickness sheet) have no inward move.
    EXPECT_FALSE(miteredDisplacement({Eigen::Vector3d::UnitZ(), -Eigen::Vector3d::UnitZ()}, 0.1, d));
}

TEST(ErosionDefaults, EpsilonCoversTheSagittaOfCurvedParts)
{
    const TriangleMesh coarse = test::cylinder(1.0, 0, 1, 12);
    const double sagitta = tessellationSagitta(coarse, 0.6);
    // Twelve segments: the true sagitta is r(1 − cos 15°).
    EXPECT_NEAR(sagitta, 1.0 - std::cos(std::acos(-1.0) / 12), 0.01);
    const double epsilon = defaultEpsilon(100.0, {&coarse});
    EXPECT_GE(epsilon, 1.5 * sagitta);
    EXPECT_EQ(defaultEpsilon(100.0, {}), 100.0 * 1e-4);
    EXPECT_EQ(tessellationSagitta(test::box({0, 0, 0}, {1, 1, 1}), 0.6), 0.0);
    EXPECT_NEAR(epsilonCap(test::box({0, 0, 0}, {5, 5, 0.2})), 0.02, 1e-12);
}

}  // namespace
}  // namespace unbolt::gpu
