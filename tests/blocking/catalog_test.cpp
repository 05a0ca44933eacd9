// The constellation catalog: invariant under rigid motions of the whole assembly, mirrored
// parts differ, the paper's Figure 5 situation reuses one entry, exhaustion as defined.
#include "test_meshes.h"

#include "unbolt/gpu/constellation_catalog.h"
#include "unbolt/gpu/mesh_preparation.h"
#include "unbolt/gpu/thread_pool.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

namespace unbolt::gpu {
namespace {

Eigen::Matrix3d randomRotation(std::mt19937& random)
{
    std::normal_distribution<double> normal;
    return Eigen::Quaterniond(
               Eigen::Vector4d(normal(random), normal(random), normal(random), normal(random)).normalized())
        .toRotationMatrix();
}

Eigen::Matrix3d rotationZ(double angle)
{
    return Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

// A random assembly of a few geometries, with repeated relative orientations.
Scene randomScene(std::mt19937& random, int parts)
{
    Scene scene;
    scene.geometries.push_back(test::box({0, 0, 0}, {1, 2, 3}));
    scene.geometries.push_back(test::cylinder(0.5, 0, 2, 12));
    scene.geometries.push_back(test::box({-1, -1, 0}, {1, 1, 0.5}));
    const std::vector<Eigen::Matrix3d> orientations{Eigen::Matrix3d::Identity(), rotationZ(M_PI / 2),
                                                    randomRotation(random)};
    std::uniform_real_distribution<double> position(-10, 10);
    for (int i = 0; i < parts; ++i) {
        ScenePart part;
        part.geometry = std::uint32_t(random() % 3);
        part.rotation = orientations[random() % 3];
        part.translation = {position(random), position(random), position(random)};
        scene.parts.push_back(part);
    }
    return scene;
}

// The partition of pairs into entries, independent of entry numbering.
std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> partition(const ConstellationCatalog& catalog)
{
    auto groups = catalog.pairsByEntry();
    std::sort(groups.begin(), groups.end());
    return groups;
}

TEST(ConstellationCatalog, IdenticalUnderRigidMotionsOfTheWholeAssembly)
{
    std::mt19937 random(23);
    for (int trial = 0; trial < 5; ++trial) {
        const Scene scene = randomScene(random, 30);
        const ConstellationCatalog reference = ConstellationCatalog::build(scene, {1e-6, true});
        Scene moved = scene;
        const Eigen::Matrix3d q = randomRotation(random);
        const Eigen::Vector3d shift(5, -7, 11);
        for (ScenePart& part : moved.parts) {
            part.rotation = q * part.rotation;
            part.translation = q * part.translation + shift;
        }
        const ConstellationCatalog catalog = ConstellationCatalog::build(moved, {1e-6, true});
        EXPECT_EQ(catalog.entries().size(), reference.entries().size());
        EXPECT_EQ(partition(catalog), partition(reference));
        for (std::uint32_t a = 0; a < 30; ++a)
            for (std::uint32_t b = 0; b < 30; ++b) {
                if (a != b) {
                    EXPECT_EQ(catalog.constellationOf(a, b).reversed, reference.constellationOf(a, b).reversed);
                }
            }
        // Reuse is real: far fewer entries than pairs with only nine (geometry, rotation) kinds.
        EXPECT_LT(catalog.entries().size(), catalog.pairCount() / 4);
    }
}

TEST(ConstellationCatalog, FigureFiveCopiesReuseOneEntry)
{
    // A bolt above a plate, and rotated and translated copies of the same constellation.
    Scene scene;
    scene.geometries.push_back(test::cylinder(0.2, 0, 2, 16));
    scene.geometries.push_back(test::box({-1, -1, -0.5}, {1, 1, 0}));
    for (int copy = 0; copy < 3; ++copy) {
        const Eigen::Matrix3d r =
            Eigen::AngleAxisd(0.4 * copy, Eigen::Vector3d(1, 2, 0).normalized()).toRotationMatrix();
        const Eigen::Vector3d t(10.0 * copy, 3.0 * copy, -copy);
        scene.parts.push_back({0, r, t});
        scene.parts.push_back({1, r, t + r * Eigen::Vector3d(0, 0, -0.01)});
    }
    const ConstellationCatalog catalog = ConstellationCatalog::build(scene, {1e-9, true});
    const PairConstellation first = catalog.constellationOf(0, 1);
    EXPECT_EQ(catalog.constellationOf(2, 3).entry, first.entry);
    EXPECT_EQ(catalog.constellationOf(4, 5).entry, first.entry);
    EXPECT_FALSE(first.reversed);
    // The reverse order uses the same entry, reversed.
    EXPECT_EQ(catalog.constellationOf(1, 0).entry, first.entry);
    EXPECT_TRUE(catalog.constellationOf(1, 0).reversed);
    EXPECT_EQ(catalog.entries()[first.entry].pairCount, 3u);
}

TEST(ConstellationCatalog, MirroredPartsAndOtherRotationsGetTheirOwnEntries)
{
    // A mirror image is another geometry (geometry identity never matches det = −1).
    TriangleMesh lShape = test::box({0, 0, 0}, {3, 1, 1});
    TriangleMesh mirrored = lShape;
    for (Eigen::Vector3d& v : mirrored.vertices)
        v.x() = -v.x();
    for (Triangle& t : mirrored.triangles)
        std::swap(t[1], t[2]);
    Scene scene;
    scene.geometries = {test::cylinder(0.2, 0, 2, 8), lShape, mirrored};
    scene.parts = {{0, Eigen::Matrix3d::Identity(), {0, 0, 0}},
                   {1, Eigen::Matrix3d::Identity(), {1, 0, 0}},
                   {0, Eigen::Matrix3d::Identity(), {5, 0, 0}},
                   {2, Eigen::Matrix3d::Identity(), {6, 0, 0}},
                   {0, rotationZ(0.3), {9, 0, 0}},
                   {1, Eigen::Matrix3d::Identity(), {10, 0, 0}}};
    const ConstellationCatalog catalog = ConstellationCatalog::build(scene, {1e-9, true});
    EXPECT_NE(catalog.constellationOf(0, 1).entry, catalog.constellationOf(2, 3).entry);
    EXPECT_NE(catalog.constellationOf(0, 1).entry, catalog.constellationOf(4, 5).entry);
    // Same rotation, other positions: one entry (translation is not part of the key).
    EXPECT_EQ(catalog.constellationOf(0, 1).entry, catalog.constellationOf(0, 5).entry);
}

TEST(ConstellationCatalog, ToleranceMergesNearlyEqualRotationsOnly)
{
    Scene scene;
    scene.geometries = {test::box({0, 0, 0}, {1, 1, 1})};
    scene.parts = {{0, Eigen::Matrix3d::Identity(), {0, 0, 0}}, {0, rotationZ(0.5), {2, 0, 0}},
                   {0, Eigen::Matrix3d::Identity(), {0, 5, 0}}, {0, rotationZ(0.5 + 1e-10), {2, 5, 0}},
                   {0, Eigen::Matrix3d::Identity(), {0, 9, 0}}, {0, rotationZ(0.5 + 1e-3), {2, 9, 0}}};
    const ConstellationCatalog catalog = ConstellationCatalog::build(scene, {1e-7, true});
    EXPECT_EQ(catalog.constellationOf(0, 1).entry, catalog.constellationOf(2, 3).entry);
    EXPECT_NE(catalog.constellationOf(0, 1).entry, catalog.constellationOf(4, 5).entry);
}

TEST(ConstellationCatalog, ExhaustionAndDisabledCatalog)
{
    std::mt19937 random(3);
    const Scene scene = randomScene(random, 12);
    const ConstellationCatalog off = ConstellationCatalog::build(scene, {1e-6, false});
    EXPECT_EQ(off.entries().size(), off.pairCount());
    EXPECT_EQ(off.exhaustion(), 1.0);
    const ConstellationCatalog on = ConstellationCatalog::build(scene, {1e-6, true});
    EXPECT_EQ(on.pairCount(), 66u);
    EXPECT_DOUBLE_EQ(on.exhaustion(), double(on.entries().size()) / 66.0);
    std::size_t total = 0;
    for (const CatalogEntry& e : on.entries())
        total += e.pairCount;
    EXPECT_EQ(total, 66u);
}

TEST(ConstellationCatalog, BuiltOnThreadsIsTheOneThreadCatalog)
{
    // Enough parts for several blocks of lookups; a third of the parts in rotations of their own
    // (new entries in every block, some of them of geometry pairs seen before) and some in
    // rotations within the tolerance of another (matches in neighbouring cells).
    std::mt19937 random(41);
    Scene scene = randomScene(random, 700);
    std::uniform_real_distribution<double> unit(0, 1);
    for (ScenePart& part : scene.parts) {
        const double u = unit(random);
        if (u < 0.3)
            part.rotation = randomRotation(random);
        else if (u < 0.4)
            part.rotation = rotationZ(M_PI / 2 + 1e-9 * unit(random));
    }
    ThreadPool pool(4);
    for (const bool enabled : {true, false}) {
        const ConstellationCatalog one = ConstellationCatalog::build(scene, {1e-6, enabled});
        const ConstellationCatalog many = ConstellationCatalog::build(scene, {1e-6, enabled}, &pool);
        ASSERT_EQ(many.entries().size(), one.entries().size());
        for (std::size_t e = 0; e < one.entries().size(); ++e) {
            EXPECT_EQ(many.entries()[e].geometryA, one.entries()[e].geometryA);
            EXPECT_EQ(many.entries()[e].geometryB, one.entries()[e].geometryB);
            EXPECT_EQ(many.entries()[e].relativeRotation, one.entries()[e].relativeRotation);
            EXPECT_EQ(many.entries()[e].pairCount, one.entries()[e].pairCount);
        }
        std::size_t differing = 0;
        for (std::uint32_t a = 0; a < 700; ++a)
            for (std::uint32_t b = a + 1; b < 700; ++b)
                differing += many.constellationOf(a, b).entry != one.constellationOf(a, b).entry ||
                             many.constellationOf(a, b).reversed != one.constellationOf(a, b).reversed;
        EXPECT_EQ(differing, 0u);
        if (enabled) {
            EXPECT_LT(one.entries().size(), one.pairCount() / 2);  // reuse, so lookups matter
        }
    }
}

}  // namespace
}  // namespace unbolt::gpu
