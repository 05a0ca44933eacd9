// Dense cones, depths and dual translations: the store against a direct recomputation from
// fresh per-pair BVHs (no catalog, no silhouette culling), its queries, its binary form, the
// cone layout and the settings checks.
#include "test_meshes.h"

#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/gpu/motion_sampling.h"
#include "unbolt/gpu/primitive_bvh.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <cstring>
#include <optional>
#include <random>

namespace unbolt::gpu {
namespace {

BlockingSettings motionSettings(int dense = 5, double alphaDegrees = 10, int dual = 6)
{
    BlockingSettings settings;
    settings.broadResolution = 7;
    settings.denseResolution = dense;
    settings.coneAngle = alphaDegrees * M_PI / 180;
    settings.dualMidpoints = dual;
    settings.epsilon = 0.01;
    return settings;
}

// Boxes and cylinders at random poses, bounding spheres apart, plus a plate under them all.
Scene randomScene(std::mt19937& random, int parts)
{
    Scene scene;
    scene.geometries.push_back(test::box({-1, -0.5, -0.25}, {1, 0.5, 0.25}));
    scene.geometries.push_back(test::cylinder(0.4, -0.6, 0.6, 8));
    scene.geometries.push_back(test::box({-4, -4, -0.2}, {4, 4, 0.2}));
    scene.parts.push_back({2, Eigen::Matrix3d::Identity(), {0, 0, -3.7}});
    std::normal_distribution<double> normal;
    std::uniform_real_distribution<double> position(-2.5, 2.5);
    while (int(scene.parts.size()) < parts) {
        ScenePart part;
        part.geometry = std::uint32_t(random() % 2);
        part.rotation =
            Eigen::Quaterniond(
                Eigen::Vector4d(normal(random), normal(random), normal(random), normal(random)).normalized())
                .toRotationMatrix();
        part.translation = {position(random), position(random), position(random)};
        bool clear = part.translation.z() > -2.2;
        for (std::size_t o = 1; o < scene.parts.size(); ++o)
            clear = clear && (scene.parts[o].translation - part.translation).norm() > 2.3;
        if (clear)
            scene.parts.push_back(part);
    }
    return scene;
}

// The direct answer for `moving` against `blocker`: a BVH of this pair's own primitives, every
// sample cast, depths with no culling at all.
struct DirectPair {
    std::array<std::vector<char>, 6> dense;
    std::array<double, 6> depth;
    std::vector<char> dual;
};

DirectPair directPair(const Scene& scene, const BlockingModel& model, const MotionLayout& layout, std::uint32_t moving,
                      std::uint32_t blocker)
{
    const ScenePart& m = scene.parts[moving];
    const ScenePart& b = scene.parts[blocker];
    const Eigen::Matrix3d k = m.rotation.transpose() * b.rotation;
    const PrimitiveBvh bvh(
        generatePrimitives(model.geometries[m.geometry], model.geometries[b.geometry], k).primitives);
    const Eigen::Vector3d origin = m.rotation.transpose() * (m.translation - b.translation);
    const Eigen::Matrix3d toLocal = m.rotation.transpose();
    const MotionAxes axes = partAxes(scene, model.geometries, moving);
    DirectPair direct;
    for (int a = 0; a < 6; ++a) {
        for (std::uint32_t s = 0; s < layout.cone.sampleCount(); ++s)
            direct.dense[std::size_t(a)].push_back(
                bvh.anyHit(origin, toLocal * layout.cone.direction(axes, a, s), Culling::Coverage));
        const Eigen::Vector3d v = toLocal * axes.direction(a);
        double depth = bvh.firstHit(origin, v, Culling::All);
        if (!(depth < DirectedBlocking::infinity()) && bvh.anyHit(origin, v, Culling::Coverage))
            depth = 0;
        direct.depth[std::size_t(a)] = depth;
    }
    for (int j = 0; j < kDualPairs; ++j) {
        const auto [ka, kb] = dualPairAxes(j);
        for (int i = 0; i < layout.dualMidpoints; ++i) {
            const Eigen::Vector3d start = origin + toLocal * (layout.midpoint(axes, ka, i) * axes.direction(ka));
            direct.dual.push_back(bvh.anyHit(start, toLocal * axes.direction(kb), Culling::Coverage));
        }
    }
    return direct;
}

TEST(MotionSampling, StoreEqualsDirectRecomputation)
{
    std::mt19937 random(41);
    for (int trial = 0; trial < 2; ++trial) {
        const Scene scene = randomScene(random, 5);
        const BlockingModel model = preprocess(scene, motionSettings());
        const MotionLayout& layout = model.store.motionLayout();
        const std::size_t n = scene.parts.size();
        std::size_t denseBlocked = 0, dualBlocked = 0, finiteDepths = 0;
        std::vector<std::vector<DirectPair>> direct(n);
        for (std::uint32_t a = 0; a < n; ++a)
            for (std::uint32_t b = 0; b < n; ++b) {
                direct[a].push_back(a == b ? DirectPair{} : directPair(scene, model, layout, a, b));
                if (a == b)
                    continue;
                const DirectPair& d = direct[a][b];
                const std::optional<DirectedRecord> stored = model.store.directed(a, b);
                const DirectedBlocking r = stored ? stored->toBlocking() : DirectedBlocking{};
                for (std::size_t k = 0; k < 6; ++k) {
                    for (std::uint32_t s = 0; s < layout.cone.sampleCount(); ++s) {
                        EXPECT_EQ(r.dense[k].test(s), bool(d.dense[k][s]))
                            << a << " " << b << " axis " << k << " " << s;
                        denseBlocked += d.dense[k][s];
                    }
                    if (d.depth[k] < DirectedBlocking::infinity()) {
                        EXPECT_NEAR(r.depth[k], d.depth[k], 1e-9) << a << " " << b << " axis " << k;
                        ++finiteDepths;
                    } else {
                        EXPECT_EQ(r.depth[k], DirectedBlocking::infinity()) << a << " " << b << " axis " << k;
                    }
                }
                for (std::uint32_t s = 0; s < layout.dualSampleCount(); ++s) {
                    EXPECT_EQ(r.dual.test(s), bool(d.dual[s])) << a << " " << b << " dual " << s;
                    dualBlocked += d.dual[s];
                }
            }
        EXPECT_GT(denseBlocked, 0u);
        EXPECT_GT(dualBlocked, 0u);
        EXPECT_GT(finiteDepths, 0u);

        // Queries for random sets of remaining parts follow the definitions of DESIGN.md §4.
        for (int round = 0; round < 4; ++round) {
            std::vector<char> present(n);
            for (char& p : present)
                p = char(random() % 3 != 0);
            for (std::uint32_t a = 0; a < n; ++a) {
                const MotionQueries q = model.store.motions(a);
                for (int k = 0; k < 6; ++k) {
                    const SampleMask free = q.freeConeSamples(k, present);
                    double depth = DirectedBlocking::infinity();
                    for (std::uint32_t b = 0; b < n; ++b)
                        if (b != a && present[b])
                            depth = std::min(depth, direct[a][b].depth[std::size_t(k)]);
                    if (depth < DirectedBlocking::infinity()) {
                        EXPECT_NEAR(q.primaryDepth(k, present), depth, 1e-9);
                    } else {
                        EXPECT_EQ(q.primaryDepth(k, present), depth);
                    }
                    std::optional<std::uint32_t> chosen, second;
                    for (std::uint32_t s : layout.cone.byDistance()) {
                        bool blocked = false;
                        for (std::uint32_t b = 0; b < n; ++b)
                            blocked = blocked || (b != a && present[b] && direct[a][b].dense[std::size_t(k)][s]);
                        EXPECT_EQ(free.test(s), !blocked);
                        if (!blocked && chosen && !second)
                            second = s;
                        if (!blocked && !chosen)
                            chosen = s;
                    }
                    const auto motion = q.coneMotion(k, present);
                    ASSERT_EQ(motion.has_value(), chosen.has_value());
                    if (motion) {
                        EXPECT_EQ(motion->sample, *chosen);
                        // The search goes on past a sample the caller refuses.
                        EXPECT_EQ(q.firstFreeConeSample(k, present, [&](std::uint32_t s) { return s != *chosen; }),
                                  second);
                    }
                }
                for (int j = 0; j < kDualPairs; ++j) {
                    const auto [ka, kb] = dualPairAxes(j);
                    const SampleMask feasible = q.feasibleDualMidpoints(ka, kb, present);
                    for (int i = 0; i < layout.dualMidpoints; ++i) {
                        const double s = layout.midpoint(model.store.axes(a), ka, i);
                        bool ok = true;
                        for (std::uint32_t b = 0; b < n; ++b)
                            if (b != a && present[b])
                                ok = ok && !direct[a][b].dual[std::size_t(j * layout.dualMidpoints + i)] &&
                                     s < direct[a][b].depth[std::size_t(ka)] - 1e-9;
                        EXPECT_EQ(feasible.test(std::uint32_t(i)), ok) << a << " pair " << j << " midpoint " << i;
                        EXPECT_EQ(q.dualBlockers(ka, kb, i, present).empty(), ok);
                    }
                }
            }
        }

        // On-demand sampling of a single part gives what the store has.
        for (std::uint32_t a = 0; a < n; ++a) {
            const std::uint32_t members[] = {a};
            const UnitBlocking unit = sampleUnit(scene, model.geometries, layout, members);
            for (std::uint32_t b = 0; b < n; ++b) {
                if (b == a)
                    continue;
                const std::optional<DirectedRecord> inStore = model.store.directed(a, b);
                const DirectedRecordRange records = unit.records.range();
                auto found = std::find_if(records.begin(), records.end(),
                                          [b](const DirectedRecord& r) { return r.blocker() == b; });
                ASSERT_EQ(inStore.has_value(), found != records.end()) << a << " " << b;
                if (!inStore)
                    continue;
                const DirectedBlocking stored = inStore->toBlocking(), onDemand = (*found).toBlocking();
                EXPECT_EQ(stored.dense, onDemand.dense);
                EXPECT_EQ(stored.dual, onDemand.dual);
                for (std::size_t k = 0; k < 6; ++k) {
                    if (stored.depth[k] < DirectedBlocking::infinity()) {
                        EXPECT_NEAR(stored.depth[k], onDemand.depth[k], 1e-9);
                    } else {
                        EXPECT_EQ(stored.depth[k], onDemand.depth[k]);
                    }
                }
            }
        }
    }
}

int axisAlong(const MotionAxes& axes, const Eigen::Vector3d& d)
{
    for (int k = 0; k < 6; ++k)
        if (axes.direction(k).dot(d) > 0.999)
            return k;
    return -1;
}

TEST(MotionSampling, DepthsAndConesOfABlockOnAPlate)
{
    const Scene scene = test::blockUnderLidScene();
    const BlockingModel model = preprocess(scene, motionSettings(7, 2, 8));
    const MotionQueries block = model.store.motions(1);
    const int up = axisAlong(block.axes(), Eigen::Vector3d::UnitZ());
    const int down = axisAlong(block.axes(), -Eigen::Vector3d::UnitZ());
    const int side = axisAlong(block.axes(), Eigen::Vector3d::UnitX());
    ASSERT_GE(up, 0);
    ASSERT_GE(down, 0);
    ASSERT_GE(side, 0);
    // Eroded by ε = 0.01 each: the gaps are 2ε below and 2 + 2ε above.
    EXPECT_NEAR(block.primaryDepth(down), 0.02, 1e-9);
    EXPECT_NEAR(block.primaryDepth(up), 2.02, 1e-9);
    EXPECT_EQ(block.primaryDepth(side), DirectedBlocking::infinity());
    EXPECT_FALSE(block.coneMotion(down));
    EXPECT_FALSE(block.coneMotion(up));
    EXPECT_TRUE(block.coneMotion(up, {1, 1, 0}));  // without the lid
    const auto sideways = block.coneMotion(side);
    ASSERT_TRUE(sideways);
    EXPECT_EQ(sideways->sample, model.store.motionLayout().cone.centre());
    EXPECT_EQ(sideways->direction, block.axes().direction(side));
    EXPECT_EQ(block.coneBlockers(up, 0), (std::vector<std::uint32_t>{2}));
    // Up a little, then sideways: the lid is 2 above, so every midpoint below 2.02 is feasible.
    const SampleMask feasible = block.feasibleDualMidpoints(up, side);
    ASSERT_TRUE(feasible.any());
    for (std::uint32_t i = 0; i < feasible.size(); ++i)
        EXPECT_EQ(feasible.test(i), model.store.motionLayout().midpoint(block.axes(), up, int(i)) < 2.02) << i;
    // Down first is blocked by the plate at once.
    EXPECT_FALSE(block.feasibleDualMidpoints(down, side).any());
    EXPECT_EQ(block.dualBlockers(down, side, 0), (std::vector<std::uint32_t>{0}));
}

TEST(MotionSampling, PreprocessingIsDeterministic)
{
    std::mt19937 random(43);
    const Scene scene = randomScene(random, 6);
    const BlockingModel first = preprocess(scene, motionSettings());
    const BlockingModel second = preprocess(scene, motionSettings());
    EXPECT_EQ(first.store, second.store);
    EXPECT_EQ(first.store.serialize(), second.store.serialize());
}

TEST(MotionSampling, StoreSerializesAndRejectsDamage)
{
    std::mt19937 random(47);
    const BlockingModel model = preprocess(randomScene(random, 5), motionSettings());
    ASSERT_GT(model.store.storedDirectedPairs(), 0u);
    const std::vector<std::uint8_t> bytes = model.store.serialize();
    const BlockingStore back = BlockingStore::deserialize(bytes);
    EXPECT_EQ(back, model.store);
    EXPECT_EQ(back.motions(1).primaryDepth(0), model.store.motions(1).primaryDepth(0));
    for (std::size_t cut : {std::size_t(0), std::size_t(7), bytes.size() / 3, bytes.size() / 2, bytes.size() - 1})
        EXPECT_THROW(BlockingStore::deserialize(std::span(bytes.data(), cut)), StoreFormatError) << cut;
    // Flipping bytes anywhere in the directed records is caught or reads as different data;
    // it never crashes. A bad mask encoding and a bad depth flag are caught.
    int caught = 0;
    for (std::size_t at = bytes.size() / 2; at < bytes.size(); at += 97) {
        std::vector<std::uint8_t> damaged = bytes;
        damaged[at] = 0xFF;
        try {
            (void)BlockingStore::deserialize(damaged);
        } catch (const StoreFormatError&) {
            ++caught;
        }
    }
    EXPECT_GT(caught, 0);
    std::vector<std::uint8_t> trailing = bytes;
    trailing.push_back(0);
    EXPECT_THROW(BlockingStore::deserialize(trailing), StoreFormatError);
    const StoreSizes sizes = model.store.sizes();
    EXPECT_GT(sizes.dense, 0u);
    EXPECT_GT(sizes.dual, 0u);
    EXPECT_EQ(sizes.total, model.store.byteSize());
}

// The bytes versions 2 and 3 of the store begin with: the header, every broad pair's raw
// 64-bit words, then the motion layout and the parts' axes.
std::vector<std::uint8_t> oldStorePrefix(const BlockingStore& store, std::uint32_t version)
{
    std::vector<std::uint8_t> bytes;
    const auto put = [&bytes](const auto& value) {
        const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
        bytes.insert(bytes.end(), p, p + sizeof value);
    };
    put(std::uint32_t(0x4B4C4255));
    put(version);
    put(store.partCount());
    put(std::int32_t(store.broadSampler().resolution()));
    put(std::uint64_t(store.storedPairs()));
    for (std::uint32_t lower = 0; lower < store.partCount(); ++lower)
        for (std::uint32_t higher : store.broadPartners(lower))
            if (higher > lower) {
                put(lower);
                put(higher);
                const SampleMask mask = store.broadMask(lower, higher);
                for (std::uint64_t w : mask.words())
                    put(w);
            }
    put(std::uint8_t(1));
    const MotionLayout& layout = store.motionLayout();
    put(std::int32_t(layout.cone.resolution()));
    put(layout.cone.halfAngle());
    put(std::int32_t(layout.dualMidpoints));
    put(layout.diameter);
    for (std::uint32_t p = 0; p < store.partCount(); ++p) {
        for (int i = 0; i < 9; ++i)
            put(store.axes(p).axes(i % 3, i / 3));
        for (int i = 0; i < 3; ++i)
            put(store.axes(p).extent[i]);
    }
    return bytes;
}

// Version 4's bytes of the broad pairs (what follows the 24-byte header, which ends with their
// count, up to the motion flag).
std::size_t compactBroadBytes(const BlockingStore& store)
{
    std::size_t bytes = 0;
    for (std::uint32_t lower = 0; lower < store.partCount(); ++lower)
        for (std::uint32_t higher : store.broadPartners(lower))
            if (higher > lower) {
                const CompactMask mask(store.broadMask(lower, higher));
                bytes += 9 + (mask.encoding() == MaskEncoding::Runs ? 4 : 0) + 4 * mask.data().size();
            }
    return bytes;
}

// Projects saved with version 2 of the store (a 5-byte header per mask) still open, to the same
// store; their truncations are refused.
TEST(MotionSampling, StoreReadsVersion2)
{
    std::mt19937 random(53);
    const BlockingModel model = preprocess(randomScene(random, 5), motionSettings());
    const BlockingStore& store = model.store;
    ASSERT_GT(store.storedDirectedPairs(), 0u);
    std::vector<std::uint8_t> bytes = oldStorePrefix(store, 2);
    const auto put = [&bytes](const auto& value) {
        const auto* p = reinterpret_cast<const std::uint8_t*>(&value);
        bytes.insert(bytes.end(), p, p + sizeof value);
    };
    put(std::uint64_t(store.storedDirectedPairs()));
    for (std::uint32_t moving = 0; moving < store.partCount(); ++moving)
        for (const DirectedRecord r : store.motions(moving).records()) {
            put(moving);
            put(r.blocker());
            std::uint8_t finite = 0;
            for (int k = 0; k < 6; ++k)
                finite |= std::uint8_t((r.depth(k) < DirectedBlocking::infinity() ? 1 : 0) << k);
            put(finite);
            for (int k = 0; k < 6; ++k)
                if (finite >> k & 1)
                    put(r.depth(k));
            for (int k = 0; k < 7; ++k) {
                const MaskView m = k < 6 ? r.dense(k) : r.dual();
                put(std::uint8_t(m.encoding()));
                put(std::uint32_t(m.data().size()));
                for (std::uint32_t w : m.data())
                    put(w);
            }
        }
    EXPECT_EQ(BlockingStore::deserialize(bytes), store);
    EXPECT_GT(bytes.size(), store.serialize().size());
    for (std::size_t cut : {bytes.size() / 2, bytes.size() - 1})
        EXPECT_THROW(BlockingStore::deserialize(std::span(bytes.data(), cut)), StoreFormatError) << cut;
    const std::uint32_t unknown = 99;
    std::memcpy(bytes.data() + 4, &unknown, 4);
    EXPECT_THROW(BlockingStore::deserialize(bytes), StoreFormatError);
}

// Version 3 (raw broad words, directed records as version 4 writes them) still opens, to the
// same store; version 4 is smaller.
TEST(MotionSampling, StoreReadsVersion3)
{
    std::mt19937 random(59);
    const BlockingModel model = preprocess(randomScene(random, 5), motionSettings());
    const BlockingStore& store = model.store;
    ASSERT_GT(store.storedPairs(), 0u);
    const std::vector<std::uint8_t> current = store.serialize();
    std::vector<std::uint8_t> bytes = oldStorePrefix(store, 3);
    const std::size_t directed = 24 + compactBroadBytes(store) + 1 + 24 + store.partCount() * 96;
    ASSERT_LT(directed, current.size());
    bytes.insert(bytes.end(), current.begin() + std::ptrdiff_t(directed), current.end());
    EXPECT_EQ(BlockingStore::deserialize(bytes), store);
    EXPECT_GT(bytes.size(), current.size());
    for (std::size_t cut : {std::size_t(30), bytes.size() / 2, bytes.size() - 1})
        EXPECT_THROW(BlockingStore::deserialize(std::span(bytes.data(), cut)), StoreFormatError) << cut;
}

// The pieces a sink receives are the bytes serialize() returns; a store read from pieces cut
// anywhere (here a few bytes each, so values straddle them) is the same store.
TEST(MotionSampling, StoreStreamsInPieces)
{
    std::mt19937 random(61);
    const BlockingModel model = preprocess(randomScene(random, 5), motionSettings());
    const std::vector<std::uint8_t> bytes = model.store.serialize();
    std::vector<std::uint8_t> streamed;
    model.store.serialize(
        [&](std::span<const std::uint8_t> piece) { streamed.insert(streamed.end(), piece.begin(), piece.end()); });
    EXPECT_EQ(streamed, bytes);
    const auto readInPieces = [&](std::size_t pieceBytes, std::size_t available, std::uint64_t total) {
        std::size_t at = 0;
        return BlockingStore::deserialize(total, [&]() {
            const std::size_t n = std::min(pieceBytes, available - at);
            at += n;
            return std::span<const std::uint8_t>(bytes.data() + at - n, n);
        });
    };
    for (std::size_t pieceBytes : {std::size_t(1), std::size_t(3), std::size_t(1000)})
        EXPECT_EQ(readInPieces(pieceBytes, bytes.size(), bytes.size()), model.store) << pieceBytes;
    // Fewer bytes than announced, or more, are refused.
    EXPECT_THROW(readInPieces(7, bytes.size() - 5, bytes.size()), StoreFormatError);
    EXPECT_THROW(readInPieces(7, bytes.size(), bytes.size() - 5), StoreFormatError);
}

TEST(CompactMask, EncodingsRoundTrip)
{
    std::mt19937 random(5);
    for (int pattern = 0; pattern < 5; ++pattern) {
        SampleMask mask(300);
        for (std::uint32_t i = 0; i < 300; ++i)
            if ((pattern == 1) || (pattern == 2 && i >= 40 && i < 90) || (pattern == 3 && random() % 2) ||
                (pattern == 4 && (i == 0 || i == 299)))
                mask.set(i);
        const CompactMask compact(mask);
        EXPECT_EQ(compact.expand(), mask) << pattern;
        for (std::uint32_t i = 0; i < 300; ++i)
            EXPECT_EQ(compact.test(i), mask.test(i)) << pattern << " " << i;
        const CompactMask::Encoding expected[] = {CompactMask::Encoding::Empty, CompactMask::Encoding::Full,
                                                  CompactMask::Encoding::Runs, CompactMask::Encoding::Bits,
                                                  CompactMask::Encoding::Runs};
        EXPECT_EQ(compact.encoding(), expected[pattern]);
    }
    EXPECT_THROW(CompactMask::fromParts(CompactMask::Encoding::Runs, 10, {5, 6}), StoreFormatError);
    EXPECT_THROW(CompactMask::fromParts(CompactMask::Encoding::Bits, 100, {1}), StoreFormatError);
    EXPECT_THROW(CompactMask::fromParts(CompactMask::Encoding(9), 10, {}), StoreFormatError);
}

// The compact form and its word access against a bit-by-bit reference, on random masks of
// every length around word boundaries, with runs of random lengths.
TEST(CompactMask, AgreesWithBitByBitReferenceOnRandomMasks)
{
    std::mt19937 random(11);
    for (int trial = 0; trial < 400; ++trial) {
        const std::uint32_t size = 1 + std::uint32_t(random() % 300);
        SampleMask mask(size);
        const int runLength = 1 + int(random() % 40);
        for (std::uint32_t i = 0; i < size;) {
            const std::uint32_t length = 1 + std::uint32_t(random() % std::uint32_t(runLength));
            if (random() % 2)
                for (std::uint32_t j = i; j < std::min(size, i + length); ++j)
                    mask.set(j);
            i += length;
        }
        std::vector<std::uint32_t> runs;  // the reference: runs bit by bit
        for (std::uint32_t i = 0; i < size;) {
            if (!mask.test(i)) {
                ++i;
                continue;
            }
            std::uint32_t end = i;
            while (end < size && mask.test(end))
                ++end;
            runs.insert(runs.end(), {i, end - i});
            i = end;
        }
        const CompactMask compact(mask);
        const std::uint32_t set = mask.count();
        const auto expected = set == 0                                       ? CompactMask::Encoding::Empty
                              : set == size                                  ? CompactMask::Encoding::Full
                              : runs.size() <= (std::size_t(size) + 31) / 32 ? CompactMask::Encoding::Runs
                                                                             : CompactMask::Encoding::Bits;
        ASSERT_EQ(compact.encoding(), expected) << trial;
        if (expected == CompactMask::Encoding::Runs) {
            EXPECT_EQ(compact.data(), runs) << trial;
        }
        EXPECT_EQ(compact.expand(), mask) << trial;
        const MaskView view = compact.view();
        for (std::uint32_t w = 0; w < mask.words().size(); ++w)
            EXPECT_EQ(view.word(w), mask.words()[w]) << trial << " word " << w;
        const SampleMask flipped = mask.complement();
        for (std::uint32_t i = 0; i < size; ++i)
            EXPECT_NE(flipped.test(i), mask.test(i)) << trial << " " << i;
        EXPECT_EQ(flipped.count(), size - set) << trial;
    }
}

TEST(ConeSampler, LayoutCentreAndCone)
{
    const double alpha = 2 * M_PI / 180;
    const ConeSampler cone(33, alpha);
    EXPECT_EQ(cone.resolution(), 33);
    EXPECT_GT(cone.sampleCount(), 800u);
    EXPECT_LT(cone.sampleCount(), 33u * 33u);
    EXPECT_EQ(cone.gridCell(cone.centre()), 16u * 33u + 16u);
    EXPECT_EQ(cone.byDistance().front(), cone.centre());
    MotionAxes axes;
    axes.axes = Eigen::Quaterniond(Eigen::Vector4d(0.2, 0.4, -0.1, 0.9).normalized()).toRotationMatrix();
    for (int k = 0; k < 6; ++k) {
        EXPECT_EQ(cone.direction(axes, k, cone.centre()), axes.direction(k)) << k;
        for (std::uint32_t s = 0; s < cone.sampleCount(); ++s) {
            EXPECT_LE(std::acos(std::min(1.0, cone.direction(axes, k, s).dot(axes.direction(k)))), alpha + 1e-12);
            if (s > 0) {
                EXPECT_GT(cone.gridCell(s), cone.gridCell(s - 1));  // row-major, absent cells skipped
            }
        }
    }
    // The dual pair index covers the 24 perpendicular pairs once each.
    for (int j = 0; j < kDualPairs; ++j) {
        const auto [a, b] = dualPairAxes(j);
        EXPECT_TRUE(perpendicularAxes(a, b));
        EXPECT_EQ(dualPairIndex(a, b), j);
    }
    // Midpoints: half over the own extent, the rest up to the diameter, increasing, s_0 > 0.
    EXPECT_DOUBLE_EQ(dualMidpointDistance(0, 64, 8, 100), 0.25);
    EXPECT_DOUBLE_EQ(dualMidpointDistance(31, 64, 8, 100), 8);
    EXPECT_DOUBLE_EQ(dualMidpointDistance(63, 64, 8, 100), 100);
    for (int i = 1; i < 64; ++i)
        EXPECT_GT(dualMidpointDistance(i, 64, 8, 100), dualMidpointDistance(i - 1, 64, 8, 100));
}

TEST(BlockingSettings, ValidationRejectsBadValues)
{
    EXPECT_TRUE(settingsProblem(BlockingSettings{}).empty());
    BlockingSettings even;
    even.denseResolution = 32;
    EXPECT_FALSE(settingsProblem(even).empty());
    EXPECT_THROW(preprocess(test::blockUnderLidScene(), even), std::invalid_argument);
    for (int r : {0, -1})
        EXPECT_FALSE(settingsProblem([&] {
                         BlockingSettings s;
                         s.denseResolution = r;
                         return s;
                     }())
                         .empty());
    for (double alpha : {0.0, -0.1, M_PI / 2, std::nan("")}) {
        BlockingSettings s;
        s.coneAngle = alpha;
        EXPECT_FALSE(settingsProblem(s).empty()) << alpha;
    }
    BlockingSettings dual;
    dual.dualMidpoints = -1;
    EXPECT_FALSE(settingsProblem(dual).empty());
    dual.dualMidpoints = 0;  // off
    EXPECT_TRUE(settingsProblem(dual).empty());
    const BlockingModel off = preprocess(test::blockUnderLidScene(), [] {
        BlockingSettings s = motionSettings(1, 2, 0);
        return s;
    }());
    EXPECT_EQ(off.store.motionLayout().cone.sampleCount(), 1u);
    EXPECT_FALSE(off.store.motions(1).feasibleDualMidpoints(4, 0).any());
}

// A row of congruent fused groups (a box through a ring of cylinders, each on its own plate),
// translated copies of one another: sharing pair BVHs gives every group exactly what it gets
// with BVHs of its own, builds the obstacles of a repeated neighbourhood once, and stays right
// when its byte limit evicts everything.
TEST(SharedPairBvhs, CongruentGroupsReuseObstaclesAndGetTheSameBlocking)
{
    Scene scene;
    scene.geometries.push_back(test::box({-1, -0.3, -0.3}, {1, 0.3, 0.3}));
    scene.geometries.push_back(test::cylinder(0.35, -0.5, 0.5, 8));
    scene.geometries.push_back(test::box({-1.2, -1.2, -0.2}, {1.2, 1.2, 0.2}));
    // Four copies in a row, and a fifth turned about z (its pairs have other K: they must not
    // take the others' obstacles).
    constexpr int kGroups = 5;
    std::vector<std::vector<std::uint32_t>> groups;
    for (int g = 0; g < kGroups; ++g) {
        const Eigen::Vector3d at(2.3 * g, 0, 0);
        const Eigen::Matrix3d r =
            g == 4 ? Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitZ()).toRotationMatrix() : Eigen::Matrix3d::Identity();
        const std::uint32_t first = std::uint32_t(scene.parts.size());
        scene.parts.push_back({0, r, at});
        scene.parts.push_back({1, r, at + r * Eigen::Vector3d(0.6, 0, 0.9)});
        scene.parts.push_back({2, r, at + r * Eigen::Vector3d(0, 0, -0.5)});
        groups.push_back({first, first + 1});
    }
    const BlockingModel model = preprocess(scene, motionSettings());
    const MotionLayout& layout = model.store.motionLayout();
    const double tolerance = catalogTolerance(scene, model.epsilon);

    SharedPairBvhs shared(scene, model.geometries, {}, tolerance);
    SharedPairBvhs evicting(scene, model.geometries, {}, tolerance, 1);
    std::size_t builtAfterFirst = 0;
    for (int g = 0; g < kGroups; ++g) {
        const UnitBlocking own = sampleUnit(scene, model.geometries, layout, groups[std::size_t(g)]);
        const UnitBlocking fromShared =
            sampleUnit(scene, model.geometries, layout, groups[std::size_t(g)], {}, {}, nullptr, &shared);
        const UnitBlocking fromEvicting =
            sampleUnit(scene, model.geometries, layout, groups[std::size_t(g)], {}, {}, nullptr, &evicting);
        for (const UnitBlocking* other : {&fromShared, &fromEvicting}) {
            ASSERT_EQ(own.records.size(), other->records.size()) << "group " << g;
            std::size_t i = 0;
            for (const DirectedRecord r : other->records.range()) {
                const DirectedBlocking a = own.records[i++].toBlocking(), b = r.toBlocking();
                EXPECT_EQ(a.blocker, b.blocker);
                EXPECT_EQ(a.dense, b.dense);
                EXPECT_EQ(a.dual, b.dual);
                EXPECT_EQ(a.depth, b.depth);
            }
        }
        if (g == 0)
            builtAfterFirst = shared.built();
        if (g == 3) {
            EXPECT_EQ(shared.built(), builtAfterFirst);
        }
    }
    // The obstacle depends on the two geometries and K alone: one BVH per ordered pair of
    // geometries and K; the first group builds those of K = I and K = R (against the turned
    // group), the turned group those of K = Rᵀ, and nobody else builds any.
    EXPECT_GT(builtAfterFirst, 6u);
    EXPECT_LE(builtAfterFirst, 12u);
    EXPECT_GT(shared.built(), builtAfterFirst);
    EXPECT_LE(shared.built(), builtAfterFirst + 6);
    EXPECT_GT(shared.reused(), 0u);
    EXPECT_GT(evicting.built(), shared.built());
    EXPECT_EQ(shared.representative(groups[3][0], groups[3][1] + 1), shared.representative(0, 2));
}

}  // namespace
}  // namespace unbolt::gpu
