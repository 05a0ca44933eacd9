// Broad sampling: expected blocking of simple stacks, filtered = unfiltered, catalog on = off,
// the antipodal remap, silhouette culling, store queries and its binary form.
#include "test_meshes.h"

#include "unbolt/gpu/blocking_engine.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

namespace unbolt::gpu {
namespace {

BlockingSettings smallSettings(int resolution = 15)
{
    BlockingSettings settings;
    settings.broadResolution = resolution;
    settings.epsilon = 0.01;
    return settings;
}

TEST(BroadSampling, BlockOnPlateUnderALid)
{
    const Scene scene = test::blockUnderLidScene();
    const BlockingModel model = preprocess(scene, smallSettings());
    const CubeMapSampler& sampler = model.store.broadSampler();
    const std::uint32_t up = sampler.nearest({0, 0, 1}), down = sampler.nearest({0, 0, -1});
    const std::uint32_t side = sampler.nearest({1, 0.05, 0.02});
    // The block: the plate blocks it downward, the lid upward; sideways it slides free.
    EXPECT_TRUE(model.store.broadBlocked(1, 0, down));
    EXPECT_FALSE(model.store.broadBlocked(1, 0, up));
    EXPECT_TRUE(model.store.broadBlocked(1, 2, up));
    EXPECT_FALSE(model.store.broadBlocked(1, 0, side));
    EXPECT_FALSE(model.store.broadBlocked(1, 2, side));
    EXPECT_EQ(model.store.broadBlockers(1, up), (std::vector<std::uint32_t>{2}));
    EXPECT_TRUE(model.store.freeBroadSamples(1).test(side));
    EXPECT_FALSE(model.store.freeBroadSamples(1).test(up));
    // Without the lid present, up is free.
    EXPECT_TRUE(model.store.freeBroadSamples(1, {1, 1, 0}).test(up));
    // The reverse order: the plate moving up hits the block (and the lid).
    EXPECT_TRUE(model.store.broadBlocked(0, 1, up));
    EXPECT_TRUE(model.store.broadBlocked(0, 2, up));
    EXPECT_TRUE(model.overlaps.empty());
    EXPECT_EQ(model.contacts.contacts.size(), 1u);
}

Scene randomScene(std::mt19937& random, int parts)
{
    Scene scene;
    scene.geometries.push_back(test::box({-1, -0.5, -0.25}, {1, 0.5, 0.25}));
    scene.geometries.push_back(test::cylinder(0.4, -0.6, 0.6, 10));
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> position(-2.5, 2.5);
    const Eigen::Matrix3d shared =
        Eigen::Quaterniond(Eigen::Vector4d(0.3, -0.2, 0.9, 0.1).normalized()).toRotationMatrix();
    while (int(scene.parts.size()) < parts) {
        ScenePart part;
        part.geometry = std::uint32_t(random() % 2);
        part.rotation =
            random() % 2
                ? shared
                : Eigen::Quaterniond(
                      Eigen::Vector4d(normal(random), normal(random), normal(random), normal(random)).normalized())
                      .toRotationMatrix();
        part.translation = {position(random), position(random), position(random)};
        // Keep parts apart (bounding spheres disjoint) so no pair overlaps.
        bool clear = true;
        for (const ScenePart& other : scene.parts)
            clear = clear && (other.translation - part.translation).norm() > 2.3;
        if (clear)
            scene.parts.push_back(part);
    }
    return scene;
}

// A cube boxed in by six slabs: the store's answers for random sets of present parts equal the
// OR of the pair masks, also where the early stop (every sample already blocked) kicks in.
TEST(BroadSampling, StoreQueriesEqualTheOrOfPairMasks)
{
    Scene scene;
    auto add = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
        scene.geometries.push_back(test::box(lo, hi));
        scene.parts.push_back(
            {std::uint32_t(scene.geometries.size() - 1), Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()});
    };
    add({0, 0, 0}, {1, 1, 1});
    for (int axis = 0; axis < 3; ++axis)
        for (double side : {-1.0, 1.0}) {
            Eigen::Vector3d lo(-0.5, -0.5, -0.5), hi(1.5, 1.5, 1.5);
            (side < 0 ? hi : lo)[axis] = side < 0 ? 0.0 : 1.0;
            (side < 0 ? lo : hi)[axis] = side < 0 ? -0.3 : 1.3;
            add(lo, hi);
        }
    const BlockingModel model = preprocess(scene, smallSettings(9));
    const BlockingStore& store = model.store;
    const std::uint32_t n = std::uint32_t(scene.parts.size()), samples = store.broadSampler().sampleCount();
    EXPECT_FALSE(store.freeBroadSamples(0).any());  // boxed in
    std::mt19937 random(3);
    for (int round = 0; round < 40; ++round) {
        std::vector<char> present(n);
        for (char& p : present)
            p = char(round == 0 || random() % 3 != 0);
        for (std::uint32_t a = 0; a < n; ++a) {
            SampleMask blocked(samples);
            for (std::uint32_t b = 0; b < n; ++b)
                if (b != a && present[b])
                    blocked |= store.broadMask(a, b);
            const SampleMask free = store.freeBroadSamples(a, present);
            for (std::uint32_t s = 0; s < samples; ++s) {
                ASSERT_EQ(free.test(s), !blocked.test(s)) << round << " part " << a << " sample " << s;
                ASSERT_EQ(store.anyBroadBlocker(a, s, present), blocked.test(s)) << round << " " << a << " " << s;
                ASSERT_EQ(store.broadBlockers(a, s, present).empty(), !blocked.test(s));
            }
        }
    }
}

TEST(BroadSampling, FilteredEqualsUnfilteredAndCullingIsExact)
{
    std::mt19937 random(29);
    const Scene scene = randomScene(random, 6);
    BlockingSettings settings = smallSettings(13);
    const BlockingModel model = preprocess(scene, settings);
    const CubeMapSampler& sampler = model.store.broadSampler();
    std::size_t blocked = 0;
    for (std::uint32_t a = 0; a < scene.parts.size(); ++a)
        for (std::uint32_t b = 0; b < scene.parts.size(); ++b) {
            if (a == b)
                continue;
            const SampleMask filtered = sampleBroadPair(scene, model.geometries, sampler, a, b, {true});
            const SampleMask unfiltered = sampleBroadPair(scene, model.geometries, sampler, a, b, {false});
            EXPECT_EQ(filtered, unfiltered) << a << " " << b;
            // The store (silhouette culling, catalog, antipodal remap) says the same.
            EXPECT_EQ(model.store.broadMask(a, b), filtered) << a << " " << b;
            blocked += filtered.count();
        }
    EXPECT_GT(blocked, 0u);
    EXPECT_LT(model.statistics.primitivesKept.total(), model.statistics.primitivesCandidates.total());
}

TEST(BroadSampling, CatalogOnAndOffGiveIdenticalStores)
{
    std::mt19937 random(31);
    const Scene scene = randomScene(random, 7);
    BlockingSettings on = smallSettings(11);
    BlockingSettings off = on;
    off.catalog = false;
    const BlockingModel withCatalog = preprocess(scene, on);
    const BlockingModel without = preprocess(scene, off);
    EXPECT_LT(withCatalog.statistics.catalogEntries, without.statistics.catalogEntries);
    EXPECT_TRUE(withCatalog.store.equivalent(without.store));
}

TEST(BroadSampling, OverlappingPartsAreReportedWithTheirDepth)
{
    Scene scene = test::blockUnderLidScene();
    scene.parts[1].translation.z() = 0.7;  // the block sinks 0.3 into the plate
    const BlockingModel model = preprocess(scene, smallSettings());
    ASSERT_EQ(model.overlaps.size(), 1u);
    EXPECT_EQ(model.overlaps[0].a, 0u);
    EXPECT_EQ(model.overlaps[0].b, 1u);
    EXPECT_NEAR(model.overlaps[0].depth, 0.3, 0.05);
    // Every direction is blocked for an overlapping pair.
    EXPECT_EQ(model.store.broadMask(1, 0).count(), model.store.broadSampler().sampleCount());
}

TEST(BroadSampling, StoreSerializesAndRejectsDamage)
{
    const BlockingModel model = preprocess(test::blockUnderLidScene(), smallSettings());
    const std::vector<std::uint8_t> bytes = model.store.serialize();
    EXPECT_EQ(BlockingStore::deserialize(bytes), model.store);
    for (std::size_t cut : {std::size_t(0), std::size_t(3), bytes.size() / 2, bytes.size() - 1})
        EXPECT_THROW(BlockingStore::deserialize(std::span(bytes.data(), cut)), StoreFormatError) << cut;
    std::vector<std::uint8_t> wrongVersion = bytes;
    wrongVersion[4] = 99;
    EXPECT_THROW(BlockingStore::deserialize(wrongVersion), StoreFormatError);
}

TEST(CubeMapSampler, AntipodesAndNearest)
{
    const CubeMapSampler sampler(9);
    EXPECT_EQ(sampler.sampleCount(), 6u * 81u);
    for (std::uint32_t s = 0; s < sampler.sampleCount(); ++s) {
        EXPECT_TRUE(sampler.direction(sampler.antipode(s)).isApprox(-sampler.direction(s), 1e-15));
        EXPECT_EQ(sampler.nearest(sampler.direction(s)), s);
    }
    std::vector<std::uint32_t> cone;
    const Eigen::Vector3d axis = Eigen::Vector3d(1, 1, 0.2).normalized();
    sampler.samplesInCone(axis, 0.3, cone);
    for (std::uint32_t s = 0; s < sampler.sampleCount(); ++s) {
        const bool inside = sampler.direction(s).dot(axis) >= std::cos(0.3);
        EXPECT_EQ(std::find(cone.begin(), cone.end(), s) != cone.end(), inside) << s;
    }
}

}  // namespace
}  // namespace unbolt::gpu

namespace unbolt::gpu {
namespace {

TEST(BlockingStoreDifferences, CountEverySampleThatDiffers)
{
    const Scene scene = test::blockUnderLidScene();
    BlockingSettings settings = smallSettings();
    settings.denseResolution = 5;
    settings.dualMidpoints = 4;
    const BlockingModel model = preprocess(scene, settings);
    const StoreDifferences same = model.store.differences(model.store);
    EXPECT_EQ(same.total(), 0u);
    EXPECT_GT(same.compared, 0u);
    Scene moved = scene;
    moved.parts[1].translation.x() += 3;  // the block slides off the middle, under the lid's edge
    const BlockingModel other = preprocess(moved, settings);
    const StoreDifferences d = model.store.differences(other.store);
    EXPECT_GT(d.broad, 0u);
    EXPECT_GT(d.depth + d.dense + d.dual, 0u);
    EXPECT_EQ(other.store.differences(model.store).total(), d.total());
}

}  // namespace
}  // namespace unbolt::gpu
