// The contact graph: touching pairs found, gaps above δ not, areas and normals as built,
// local blocking from contact normals.
#include "test_meshes.h"

#include "unbolt/gpu/contact_graph.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

namespace unbolt::gpu {
namespace {

// Three boxes: a base plate, a block resting on it, a second block beside the first leaving a
// gap, and a pin standing in a hole-free spot on the plate.
Scene stackScene()
{
    Scene scene;
    scene.geometries.push_back(test::box({0, 0, 0}, {10, 10, 1}));  // plate
    scene.geometries.push_back(test::box({0, 0, 0}, {2, 2, 2}));    // block
    scene.parts.push_back({0, Eigen::Matrix3d::Identity(), {0, 0, 0}});
    scene.parts.push_back({1, Eigen::Matrix3d::Identity(), {1, 1, 1}});    // on the plate
    scene.parts.push_back({1, Eigen::Matrix3d::Identity(), {3.5, 1, 1}});  // 0.5 beside block 1
    scene.parts.push_back({1, Eigen::Matrix3d::Identity(), {1, 1, 3}});    // on block 1
    return scene;
}

TEST(ContactGraph, FindsTouchingPairsOnly)
{
    const Scene scene = stackScene();
    const ContactGraph graph = buildContactGraph(scene, {0.01});
    ASSERT_EQ(graph.contacts.size(), 3u);
    EXPECT_NE(graph.find(0, 1), nullptr);
    EXPECT_NE(graph.find(0, 2), nullptr);
    EXPECT_NE(graph.find(1, 3), nullptr);
    EXPECT_EQ(graph.find(1, 2), nullptr);  // 0.5 apart
    EXPECT_EQ(graph.find(0, 3), nullptr);
    EXPECT_EQ(graph.neighbours[1].size(), 2u);
    // The block's footprint is 2 × 2.
    EXPECT_NEAR(graph.find(0, 1)->area, 4.0, 0.6);
    EXPECT_NEAR(graph.find(1, 3)->area, 4.0, 0.6);
}

TEST(ContactGraph, NormalsAndLocalBlocking)
{
    const Scene scene = stackScene();
    const ContactGraph graph = buildContactGraph(scene, {0.01});
    const Contact* contact = graph.find(0, 1);
    ASSERT_NE(contact, nullptr);
    // Normals are b's outward normals (b = the block): its bottom face points down.
    ASSERT_EQ(contact->normals.size(), 1u);
    EXPECT_TRUE(contact->normals[0].isApprox(-Eigen::Vector3d::UnitZ(), 1e-9));
    // The plate blocks the block going down, not up or sideways; the block blocks the plate up.
    EXPECT_TRUE(graph.locallyBlocks(1, 0, -Eigen::Vector3d::UnitZ()));
    EXPECT_FALSE(graph.locallyBlocks(1, 0, Eigen::Vector3d::UnitZ()));
    EXPECT_FALSE(graph.locallyBlocks(1, 0, Eigen::Vector3d::UnitX()));
    EXPECT_TRUE(graph.locallyBlocks(0, 1, Eigen::Vector3d::UnitZ()));
    EXPECT_FALSE(graph.locallyBlocks(1, 2, Eigen::Vector3d::UnitX()));  // not in contact
}

TEST(ContactGraph, WithinDeltaButNotTouchingStillCounts)
{
    Scene scene = stackScene();
    scene.parts[2].translation.x() = 3.005;  // 0.005 beside block 1
    const ContactGraph graph = buildContactGraph(scene, {0.01});
    const Contact* contact = graph.find(1, 2);
    ASSERT_NE(contact, nullptr);
    EXPECT_NEAR(contact->distance, 0.005, 1e-9);
    EXPECT_TRUE(graph.locallyBlocks(1, 2, Eigen::Vector3d::UnitX()));
    EXPECT_TRUE(graph.locallyBlocks(2, 1, -Eigen::Vector3d::UnitX()));
}

TEST(ContactGraph, PinInHoleContactsAllAround)
{
    // A tessellated pin standing in a ring whose hole has the same polygon: normals all around.
    Scene scene;
    scene.geometries.push_back(test::cylinder(0.5, 0, 3, 16));
    // The ring as 16 boxes is overkill; use four plates hugging the pin's bounding square.
    scene.geometries.push_back(test::box({0.5, -1, 0}, {1.5, 1, 1}));
    scene.parts.push_back({0, Eigen::Matrix3d::Identity(), {0, 0, 0}});
    for (int k = 0; k < 4; ++k)
        scene.parts.push_back(
            {1, Eigen::AngleAxisd(k * M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix(), {0, 0, 0}});
    const ContactGraph graph = buildContactGraph(scene, {1e-6});
    for (std::uint32_t k = 1; k <= 4; ++k) {
        ASSERT_NE(graph.find(0, k), nullptr) << k;
    }
    EXPECT_TRUE(graph.locallyBlocks(0, 1, Eigen::Vector3d::UnitX()));
    EXPECT_FALSE(graph.locallyBlocks(0, 1, Eigen::Vector3d::UnitZ()));
}

TEST(ContactGraph, AlreadyErodedCopiesAllowForTheirOwnErosion)
{
    // A 2-unit block's copy eroded by 0.2 (as the import closes open parts): stacked on the
    // plate it lies 0.2 above it, two stacked copies 0.4 apart; a block that was not eroded and
    // floats 0.2 above the plate is not in contact.
    Scene scene;
    scene.geometries.push_back(test::box({0, 0, 0}, {10, 10, 1}));
    scene.geometries.push_back(test::box({0.2, 0.2, 0.2}, {1.8, 1.8, 1.8}));
    scene.geometries.push_back(test::box({0, 0, 0}, {2, 2, 2}));
    scene.alreadyEroded = {0, 0.2, 0};
    scene.parts.push_back({0, Eigen::Matrix3d::Identity(), {0, 0, 0}});
    scene.parts.push_back({1, Eigen::Matrix3d::Identity(), {1, 1, 1}});
    scene.parts.push_back({1, Eigen::Matrix3d::Identity(), {1, 1, 3}});
    scene.parts.push_back({2, Eigen::Matrix3d::Identity(), {5, 5, 1.2}});
    const ContactOptions options{0.01};
    EXPECT_DOUBLE_EQ(pairDelta(scene, options, 0, 1), 0.21);
    EXPECT_DOUBLE_EQ(pairDelta(scene, options, 1, 2), 0.41);
    EXPECT_DOUBLE_EQ(pairDelta(scene, options, 0, 3), 0.01);
    const ContactGraph graph = buildContactGraph(scene, options);
    ASSERT_NE(graph.find(0, 1), nullptr);
    EXPECT_NEAR(graph.find(0, 1)->distance, 0.2, 1e-9);
    ASSERT_NE(graph.find(1, 2), nullptr);
    EXPECT_NEAR(graph.find(1, 2)->distance, 0.4, 1e-9);
    EXPECT_EQ(graph.find(0, 3), nullptr);
    EXPECT_EQ(graph.contacts.size(), 2u);
}

TEST(ContactGraph, FartherApartThanIsATrueLowerBoundOfTheDistance)
{
    const TriangleVertices floor{{0, 0, 0}, {4, 0, 0}, {0, 4, 0}};
    const TriangleVertices above{{0, 0, 1}, {4, 0, 1}, {0, 4, 1.5}};
    EXPECT_TRUE(fartherApartThan(floor, above, 0.9));
    EXPECT_FALSE(fartherApartThan(floor, above, 1.0)) << "no margin taken off the distance";
    const TriangleVertices touching{{1, 1, 0}, {2, 1, 1}, {1, 2, 1}};
    EXPECT_FALSE(fartherApartThan(floor, touching, 0));
    const TriangleVertices needle{{0, 0, 2}, {1, 1, 2}, {2, 2, 2}};  // no plane of its own
    EXPECT_TRUE(fartherApartThan(floor, needle, 1.5)) << "the floor's plane still separates";
    EXPECT_FALSE(fartherApartThan(needle, needle, 0));
    // Random pairs: whenever it says apart, the exact distance agrees.
    std::mt19937 random(7);
    std::uniform_real_distribution<double> coordinate(-1, 1);
    auto point = [&] { return Eigen::Vector3d(coordinate(random), coordinate(random), coordinate(random)); };
    int apart = 0;
    for (int i = 0; i < 20000; ++i) {
        const TriangleVertices s{point(), point(), point()};
        const Eigen::Vector3d shift = 0.5 * point();
        const TriangleVertices t{point() + shift, point() + shift, point() + shift};
        const double distance = 0.1 * std::abs(coordinate(random));
        Eigen::Vector3d p, q;
        if (fartherApartThan(s, t, distance)) {
            ++apart;
            EXPECT_GT(triangleDistance(s, t, p, q), distance) << i;
        }
    }
    EXPECT_GT(apart, 1000);
}

TEST(ContactGraph, DefaultDelta)
{
    EXPECT_DOUBLE_EQ(defaultContactDelta(0.001, 10.0), 0.002 + 0.001);
}

}  // namespace
}  // namespace unbolt::gpu
