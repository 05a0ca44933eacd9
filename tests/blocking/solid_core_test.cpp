// Solid cores (solid_core.h): the box of a part lies inside it, every ray through the core of an
// obstacle really hits its primitives, and preprocessing gives the same store with the
// shortcuts on and off.
#include "../../bench/example_scene.h"
#include "test_meshes.h"

#include "unbolt/examples/generators.h"
#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/gpu/mesh_preparation.h"
#include "unbolt/gpu/prepared_geometry.h"
#include "unbolt/gpu/primitive_bvh.h"
#include "unbolt/gpu/solid_core.h"
#include "unbolt/gpu/triangle_bvh.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

namespace unbolt::gpu {
namespace {

Eigen::Vector3d randomPointIn(const CoreBox& core, std::mt19937& random)
{
    std::uniform_real_distribution<double> unit(-1, 1);
    const Eigen::Vector3d x(unit(random), unit(random), unit(random));
    return core.centre + core.axes * x.cwiseProduct(core.half);
}

// Random points of the core are inside the mesh and away from its surface.
void expectCoreInside(const TriangleMesh& mesh, const CoreBox& core)
{
    const TriangleBvh tree(mesh);
    std::mt19937 random(3);
    for (int i = 0; i < 300; ++i) {
        const Eigen::Vector3d p = randomPointIn(core, random);
        ASSERT_TRUE(isInsideClosedMesh(mesh, p)) << p.transpose();
        ASSERT_GT(tree.distanceTo(p), 0) << p.transpose();
    }
}

TEST(SolidCore, OfABoxFillsIt)
{
    const TriangleMesh mesh = test::box({-1, -2, 0}, {3, 1, 0.5});
    const std::optional<CoreBox> core = solidCore(mesh);
    ASSERT_TRUE(core);
    EXPECT_NEAR(core->centre.x(), 1, 1e-3);
    EXPECT_NEAR(core->half.x(), 2, 1e-3);
    EXPECT_NEAR(core->half.y(), 1.5, 1e-3);
    EXPECT_NEAR(core->half.z(), 0.25, 1e-3);
    EXPECT_LT(core->half.x(), 2);  // kept away from the faces
    expectCoreInside(mesh, *core);
}

TEST(SolidCore, OfAStudBrickAvoidsSocketsAndStuds)
{
    const examples::Assembly studs = examples::generate("studs", {{"columns", 1}, {"rows", 1}, {"layers", 1}});
    const Scene scene = bench::sceneFromExample(studs);
    for (const TriangleMesh& mesh : scene.geometries) {
        const std::optional<CoreBox> core = solidCore(mesh);
        ASSERT_TRUE(core);
        expectCoreInside(mesh, *core);
        const BoundingBox bounds = boundingBox(mesh);
        // Most of the block: the full width and depth, most of the height.
        EXPECT_GT(2 * core->half.x(), 0.9 * (bounds.max.x() - bounds.min.x()));
        EXPECT_GT(2 * core->half.z(), 0.9 * (bounds.max.z() - bounds.min.z()));
        EXPECT_GT(2 * core->half.y(), 0.5 * (bounds.max.y() - bounds.min.y()));
    }
}

TEST(SolidCore, NoneWhereTheCentreIsAHole)
{
    // A square frame: bounding-box centre and vertex mean both lie in the hole.
    TriangleMesh frame;
    for (const auto& [lo, hi] : std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>>{
             {{-2, -2, 0}, {2, -1, 1}}, {{-2, 1, 0}, {2, 2, 1}}, {{-2, -1, 0}, {-1, 1, 1}}, {{1, -1, 0}, {2, 1, 1}}}) {
        const TriangleMesh piece = test::box(lo, hi);
        const auto offset = std::uint32_t(frame.vertices.size());
        frame.vertices.insert(frame.vertices.end(), piece.vertices.begin(), piece.vertices.end());
        for (Triangle t : piece.triangles)
            frame.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
    }
    EXPECT_FALSE(solidCore(frame));
}

// Every ray through an obstacle's core, from origins all around it, hits a primitive that
// coverage keeps: the claim the shortcut rests on.
void expectCoreRaysHit(const TriangleMesh& a, const TriangleMesh& b, const Eigen::Matrix3d& k,
                       const std::string& context)
{
    const PreparedGeometry ga = prepareGeometry(a, true, 0), gb = prepareGeometry(b, true, 0);
    const std::optional<CoreBox> core = obstacleCore(ga.core, gb.core, k);
    ASSERT_TRUE(core) << context;
    const PrimitiveBvh bvh(generatePrimitives(ga, gb, k).primitives);
    std::mt19937 random(5);
    std::normal_distribution<double> normal;
    const double radius = ga.boundingRadius + gb.boundingRadius;
    int crossing = 0;
    for (int i = 0; i < 4000; ++i) {
        const Eigen::Vector3d origin =
            core->centre + 2.5 * radius * Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized();
        const Eigen::Vector3d direction = (randomPointIn(*core, random) - origin).normalized();
        if (!rayCrossesCore(*core, origin, direction))
            continue;
        ++crossing;
        ASSERT_TRUE(bvh.anyHit(origin, direction, Culling::Coverage)) << context << " ray " << i;
    }
    EXPECT_GT(crossing, 3000) << context;
}

TEST(ObstacleCore, RaysThroughItHitThePrimitives)
{
    const TriangleMesh block = test::box({-0.5, -0.3, 0}, {0.5, 0.3, 0.4});
    const TriangleMesh rod = test::cylinder(0.2, -0.6, 0.6, 12);
    expectCoreRaysHit(block, rod, Eigen::Matrix3d::Identity(), "block, rod");
    expectCoreRaysHit(block, block, Eigen::Matrix3d(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ())),
                      "block, block turned 90°");
    expectCoreRaysHit(rod, block, Eigen::Matrix3d(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())),
                      "rod, tilted block");
}

TEST(ObstacleCore, IsTheBoxSumForAlignedParts)
{
    CoreBox a, b;
    a.centre = {1, 0, 0};
    a.half = {1, 2, 3};
    b.centre = {0, 1, 0};
    b.half = {0.5, 0.25, 0.125};
    const Eigen::Matrix3d quarter = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const std::optional<CoreBox> sum = obstacleCore(a, b, quarter);
    ASSERT_TRUE(sum);
    EXPECT_TRUE(sum->centre.isApprox(Eigen::Vector3d(-2, 0, 0), 1e-12));
    EXPECT_NEAR(sum->half.x(), 1.25, 1e-9);
    EXPECT_NEAR(sum->half.y(), 2.5, 1e-9);
    EXPECT_NEAR(sum->half.z(), 3.125, 1e-9);
    EXPECT_FALSE(obstacleCore(std::nullopt, b, quarter));
}

BlockingSettings smallSettings(bool cores)
{
    BlockingSettings settings = test::coarseSettings();
    settings.solidCores = cores;
    return settings;
}

// The same samples with the shortcuts on and off, and the shortcuts really taken.
void expectSameStores(const Scene& scene, const std::string& context)
{
    const BlockingModel with = preprocess(scene, smallSettings(true));
    const BlockingModel without = preprocess(scene, smallSettings(false));
    const StoreDifferences differences = with.store.differences(without.store);
    EXPECT_EQ(differences.total(), 0u) << context << ": broad " << differences.broad << ", dense " << differences.dense
                                       << ", depth " << differences.depth << ", dual " << differences.dual;
    EXPECT_GT(differences.compared, 0u) << context;
    EXPECT_GT(with.statistics.raysByCore + with.statistics.raysByBounds, 0u) << context;
    EXPECT_LT(with.statistics.raysCast, without.statistics.raysCast) << context;
    EXPECT_EQ(without.statistics.raysByCore + without.statistics.raysByBounds, 0u) << context;
}

class CoredExample : public ::testing::TestWithParam<const char*> {};

TEST_P(CoredExample, StoreIsTheSameWithoutShortcuts)
{
    expectSameStores(bench::sceneFromExample(examples::generate(GetParam())), GetParam());
}

INSTANTIATE_TEST_SUITE_P(Examples, CoredExample, ::testing::Values("container", "press", "wall", "interlock"));

TEST(SolidCoreShortcuts, SmallStudTowerGivesTheSameStore)
{
    expectSameStores(bench::sceneFromExample(examples::generate("studs", {{"columns", 2}, {"rows", 1}, {"layers", 4}})),
                     "studs 2x1x4");
}

TEST(SolidCoreShortcuts, RandomTiltedStacksGiveTheSameStore)
{
    std::mt19937 random(17);
    for (int round = 0; round < 3; ++round) {
        Scene scene;
        scene.geometries = {test::box({-0.5, -0.5, 0}, {0.5, 0.5, 0.3}), test::cylinder(0.4, 0, 0.25, 10)};
        std::uniform_real_distribution<double> offset(-0.4, 0.4);
        std::uniform_real_distribution<double> angle(-0.3, 0.3);
        double z = 0;
        for (int level = 0; level < 5; ++level) {
            ScenePart part;
            part.geometry = std::uint32_t(random() % scene.geometries.size());
            part.rotation = (Eigen::AngleAxisd(angle(random), Eigen::Vector3d::UnitX()) *
                             Eigen::AngleAxisd(3 * angle(random), Eigen::Vector3d::UnitZ()))
                                .toRotationMatrix();
            part.translation = {offset(random), offset(random), z};
            z += 0.45;
            scene.parts.push_back(part);
        }
        expectSameStores(scene, "stack " + std::to_string(round));
    }
}

}  // namespace
}  // namespace unbolt::gpu
