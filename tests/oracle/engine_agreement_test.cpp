// The engine's broad blocking against the exact oracle (issue 5, DESIGN.md §3–§4): random rigid
// placements of non-convex parts, nearly touching pairs (2ε gaps after erosion), sub-assemblies
// of the press example; filtered = unfiltered primitives; catalog on = off.
#include "../blocking/test_meshes.h"
#include "agreement.h"
#include "shapes.h"

#include "unbolt/examples/generators.h"

#include <gtest/gtest.h>

#include <iostream>
#include <map>
#include <optional>
#include <random>
#include <string>

namespace unbolt::oracle {
namespace {

struct NamedScene {
    std::string name;
    gpu::Scene scene;
    gpu::BlockingSettings settings;
};

gpu::BlockingSettings settingsFor(int resolution, std::optional<double> epsilon)
{
    gpu::BlockingSettings settings;
    settings.broadResolution = resolution;
    settings.epsilon = epsilon;
    return settings;
}

// x → g·x + c for every part: the whole scene in a generic orientation, so that no sample
// direction is aligned with its faces and edges.
void moveRigidly(gpu::Scene& scene, const Eigen::Matrix3d& g, const Eigen::Vector3d& c)
{
    for (gpu::ScenePart& part : scene.parts) {
        part.rotation = g * part.rotation;
        part.translation = g * part.translation + c;
    }
}

void moveRandomly(gpu::Scene& scene, std::mt19937& random)
{
    std::uniform_real_distribution<double> offset(-3, 3);
    moveRigidly(scene, shapes::randomRotation(random), {offset(random), offset(random), offset(random)});
}

bool boxesOverlap(const gpu::BoundingBox& x, const gpu::BoundingBox& y, double margin)
{
    return ((x.min.array() - margin) <= y.max.array()).all() && ((y.min.array() - margin) <= x.max.array()).all();
}

// Non-convex parts (and a few convex ones) at random positions and rotations, some sharing one
// rotation. World boxes kept apart guarantee no overlap, yet concavities face their neighbours.
gpu::Scene randomNonConvexScene(std::mt19937& random, int parts)
{
    gpu::Scene scene;
    scene.geometries = {shapes::lBlock(),
                        shapes::holedBox(),
                        shapes::slotBlock(),
                        shapes::prism(7, 0.45, -0.6, 0.6, 0.3),
                        shapes::tube(9, 0.6, 0.35, -0.4, 0.4, 0.1),
                        shapes::box({-0.5, -0.3, -0.2}, {0.5, 0.3, 0.2})};
    std::uniform_real_distribution<double> position(-1.6, 1.6);
    const Eigen::Matrix3d shared = shapes::randomRotation(random);
    while (int(scene.parts.size()) < parts) {
        gpu::ScenePart part;
        part.geometry = std::uint32_t(random() % scene.geometries.size());
        part.rotation = random() % 3 == 0 ? shared : shapes::randomRotation(random);
        part.translation = {position(random), position(random), position(random)};
        scene.parts.push_back(part);
        const gpu::BoundingBox box = gpu::worldBoundingBox(scene, scene.parts.size() - 1);
        for (std::size_t other = 0; other + 1 < scene.parts.size(); ++other)
            if (boxesOverlap(box, gpu::worldBoundingBox(scene, other), 0.02)) {
                scene.parts.pop_back();
                break;
            }
    }
    return scene;
}

// A plate, an L resting on it and a slotted block resting on it against the L's side.
gpu::Scene stackedOnAPlate(std::mt19937& random)
{
    std::uniform_real_distribution<double> shift(-0.3, 0.3);
    gpu::Scene scene;
    scene.geometries = {shapes::box({0, 0, -0.5}, {2.6, 2.2, 0}), shapes::lBlock(), shapes::slotBlock()};
    const double x = 0.4 + shift(random), y = 0.4 + shift(random);
    scene.parts.push_back({0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()});
    scene.parts.push_back({1, Eigen::Matrix3d::Identity(), {x, y, 0}});
    scene.parts.push_back({2, Eigen::Matrix3d::Identity(), {x + 1.7, y - 0.2 + 0.5 * shift(random), 0}});
    return scene;
}

// A pin through the square hole of a block, touching one wall of the hole, and a sleeve on the
// pin (same polygon as the pin: coinciding faces) resting on the block.
gpu::Scene pinInAHole(std::mt19937& random)
{
    std::uniform_real_distribution<double> shift(-0.05, 0.05);
    gpu::Scene scene;
    scene.geometries = {shapes::holedBox(), shapes::prism(8, 0.3, -0.5, 1.3), shapes::tube(8, 0.5, 0.3, 0, 0.4)};
    const Eigen::Vector2d centre(1.05 - 0.3, 0.75 + shift(random));  // its vertex at angle 0 on the wall x = 1.05
    scene.parts.push_back({0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()});
    scene.parts.push_back({1, Eigen::Matrix3d::Identity(), {centre.x(), centre.y(), 0}});
    scene.parts.push_back({2, Eigen::Matrix3d::Identity(), {centre.x(), centre.y(), 0.8}});
    return scene;
}

// A bar in the slot of a U-block, on the slot's floor and against one of its walls.
gpu::Scene barInASlot(std::mt19937& random)
{
    std::uniform_real_distribution<double> shift(-0.1, 0.1);
    gpu::Scene scene;
    scene.geometries = {shapes::slotBlock(), shapes::box({0, 0, 0}, {0.5, 0.8, 0.5})};
    scene.parts.push_back({0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()});
    scene.parts.push_back({1, Eigen::Matrix3d::Identity(), {0.4, 0.45, 0.2 + shift(random)}});
    return scene;
}

// Two equal blocks stacked with coinciding side faces (ties the filter must keep), an L on top.
gpu::Scene flushStack(std::mt19937& random)
{
    std::uniform_real_distribution<double> shift(0, 0.3);
    gpu::Scene scene;
    scene.geometries = {shapes::box({0, 0, 0}, {1.7, 1.9, 0.5}), shapes::lBlock()};
    scene.parts.push_back({0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()});
    scene.parts.push_back({0, Eigen::Matrix3d::Identity(), {0, 0, 0.5}});
    scene.parts.push_back({1, Eigen::Matrix3d::Identity(), {0, shift(random), 1.0}});
    return scene;
}

// Two bars crossing at right angles, one resting on the other, and a third bar across the
// top one: sliding the top bars down and sideways is blocked by edge-edge contact only.
gpu::Scene crossedBars(std::mt19937& random)
{
    std::uniform_real_distribution<double> shift(-0.3, 0.3);
    gpu::Scene scene;
    scene.geometries = {shapes::box({-1.5, -0.2, 0}, {1.5, 0.2, 0.4})};
    const Eigen::Matrix3d quarter = Eigen::AngleAxisd(std::acos(-1.0) / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    scene.parts.push_back({0, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()});
    scene.parts.push_back({0, quarter, {shift(random), 0, 0.4}});
    scene.parts.push_back({0, Eigen::Matrix3d::Identity(), {0, shift(random), 0.8}});
    return scene;
}

std::vector<NamedScene> randomScenes()
{
    std::vector<NamedScene> scenes;
    for (unsigned seed : {11u, 12u, 13u, 14u}) {
        std::mt19937 random(seed);
        scenes.push_back({"random non-convex, seed " + std::to_string(seed), randomNonConvexScene(random, 7),
                          settingsFor(15, 0.01)});
    }
    return scenes;
}

std::vector<NamedScene> nearlyTouchingScenes()
{
    std::vector<NamedScene> scenes;
    using Builder = gpu::Scene (*)(std::mt19937&);
    const std::pair<const char*, Builder> builders[] = {{"stacked on a plate", stackedOnAPlate},
                                                        {"pin in a hole", pinInAHole},
                                                        {"bar in a slot", barInASlot},
                                                        {"flush stack", flushStack},
                                                        {"crossed bars", crossedBars}};
    for (unsigned seed : {21u, 22u, 23u})
        for (const auto& [name, build] : builders) {
            std::mt19937 random(seed);
            gpu::Scene scene = build(random);
            moveRandomly(scene, random);
            scenes.push_back({std::string(name) + ", seed " + std::to_string(seed), scene, settingsFor(15, 0.01)});
        }
    return scenes;
}

// The scene of the listed parts only (and the geometries they use).
gpu::Scene partsOf(const gpu::Scene& whole, const std::vector<std::size_t>& parts)
{
    gpu::Scene scene;
    std::map<std::uint32_t, std::uint32_t> geometryIndex;
    for (std::size_t p : parts) {
        gpu::ScenePart part = whole.parts[p];
        const auto [it, added] = geometryIndex.try_emplace(part.geometry, std::uint32_t(scene.geometries.size()));
        if (added)
            scene.geometries.push_back(whole.geometries[part.geometry]);
        part.geometry = it->second;
        scene.parts.push_back(part);
    }
    return scene;
}

// Sub-assemblies of the press example: nothing when the generator is not available.
std::vector<NamedScene> pressScenes(std::string& unavailable)
{
    examples::Assembly press;
    try {
        press = examples::generate("press");
    } catch (const std::exception& e) {
        unavailable = e.what();
        return {};
    }
    const std::vector<std::vector<std::string>> groups = {{"pinion", "shaft", "collar"},
                                                          {"washer.front.001", "screw.cover.001"},
                                                          {"lever", "knob.top", "knob.bottom"},
                                                          {"base", "column", "anvil", "workpiece"}};
    const gpu::Scene whole = sceneFromAssembly(press);
    std::vector<NamedScene> scenes;
    std::mt19937 random(31);
    for (const auto& group : groups) {
        std::vector<std::size_t> parts;
        std::string name = "press:";
        for (const std::string& partName : group)
            for (std::size_t p = 0; p < press.parts.size(); ++p)
                if (press.parts[p].name == partName) {
                    parts.push_back(p);
                    name += " " + partName;
                }
        if (parts.size() != group.size()) {
            unavailable = "the press no longer has the parts of " + name;
            return {};
        }
        gpu::Scene scene = partsOf(whole, parts);
        moveRandomly(scene, random);
        scenes.push_back({name, scene, settingsFor(11, std::nullopt)});
    }
    return scenes;
}

Agreement expectAgreement(const NamedScene& named)
{
    const gpu::BlockingModel model = gpu::preprocess(named.scene, named.settings);
    EXPECT_TRUE(model.overlaps.empty()) << named.name << ": parts overlap";
    for (const gpu::GeometryReport& r : model.geometryReports)
        if (!r.problem.empty())
            std::cout << "  " << named.name << ": geometry " << r.geometry << ": " << r.problem << "\n";
    const Agreement agreement = compareStoreWithOracle(named.scene, model);
    std::cout << "  " << named.name << " (r = " << named.settings.broadResolution << ", ε = " << model.epsilon
              << ", preprocess " << model.statistics.secondsTotal << " s): " << agreement.summary() << "\n";
    EXPECT_EQ(agreement.mismatches, 0u) << named.name << ": " << agreement.summary() << "\n" << agreement.report;
    return agreement;
}

// Something to compare: blocked and free samples, and blocking that only the edge sweeps see.
void expectAllKindsOfSamples(const std::vector<NamedScene>& scenes, bool edgeOnly)
{
    std::size_t samples = 0, blocked = 0, edges = 0;
    for (const NamedScene& scene : scenes) {
        const Agreement agreement = expectAgreement(scene);
        samples += agreement.samples;
        blocked += agreement.oracleBlocked;
        edges += agreement.edgeOnly;
    }
    EXPECT_GT(blocked, 0u);
    EXPECT_LT(blocked, samples);
    if (edgeOnly) {
        EXPECT_GT(edges, 0u);
    }
}

TEST(EngineAgreesWithOracle, RandomPlacementsOfNonConvexParts)
{
    expectAllKindsOfSamples(randomScenes(), false);
}

TEST(EngineAgreesWithOracle, NearlyTouchingPairs)
{
    expectAllKindsOfSamples(nearlyTouchingScenes(), true);
}

TEST(EngineAgreesWithOracle, PressSubassemblies)
{
    std::string unavailable;
    const std::vector<NamedScene> scenes = pressScenes(unavailable);
    if (scenes.empty())
        GTEST_SKIP() << "press example not available: " << unavailable;
    expectAllKindsOfSamples(scenes, false);
}

// Two parts whose detail is finer than ε (the per-vertex offset folds on their rivets), one on
// the other: eroded after their inward simplification, they slide apart along the face they
// touch on, and the store agrees with the oracle on the eroded solids.
TEST(EngineAgreesWithOracle, PartsErodedAfterSimplificationSlideApart)
{
    gpu::Scene scene;
    scene.geometries.push_back(gpu::test::boxWithARivet());
    scene.parts.push_back({0, Eigen::Matrix3d::Identity(), {0, 0, 0}});
    scene.parts.push_back({0, Eigen::Matrix3d::Identity(), {0, 0, 2}});  // resting on the first
    const NamedScene named{"riveted boxes", scene, settingsFor(11, 0.1)};
    expectAgreement(named);
    const gpu::BlockingModel model = gpu::preprocess(scene, named.settings);
    ASSERT_EQ(model.geometryReports.size(), 1u);
    EXPECT_EQ(model.geometryReports[0].status, gpu::ErosionStatus::Eroded);
    EXPECT_GT(model.geometryReports[0].simplification, 0.0);
    const gpu::CubeMapSampler& sampler = model.store.broadSampler();
    EXPECT_TRUE(model.store.broadBlocked(1, 0, sampler.nearest({0, 0, -1})));
    for (const Eigen::Vector3d& along : {Eigen::Vector3d(1, 0.05, 0.02), Eigen::Vector3d(-0.05, 1, 0.02)}) {
        EXPECT_FALSE(model.store.broadBlocked(1, 0, sampler.nearest(along)));
        EXPECT_FALSE(model.store.broadBlocked(0, 1, sampler.nearest(-along)));
    }
}

// The press as generated, less its two largest meshes (head, long cap screws) to keep the time
// down: axis-aligned, so the face-centre samples run exactly along its faces and edges (ties the
// random placements avoid), with pins in holes of the same polygon.
TEST(EngineAgreesWithOracle, PressAsGenerated)
{
    examples::Assembly press;
    try {
        press = examples::generate("press");
    } catch (const std::exception& e) {
        GTEST_SKIP() << "press example not available: " << e.what();
    }
    std::vector<std::size_t> parts;
    for (std::size_t p = 0; p < press.parts.size(); ++p) {
        const std::string& mesh = press.meshes[std::size_t(press.parts[p].mesh)].name;
        if (mesh != "head" && mesh != "cap screw M8x143")
            parts.push_back(p);
    }
    const gpu::Scene scene = partsOf(sceneFromAssembly(press), parts);
    expectAllKindsOfSamples({{"press less head and long screws", scene, settingsFor(9, std::nullopt)}}, false);
}

TEST(FilteredPrimitives, SampleLikeUnfilteredOnTheSamePairs)
{
    std::vector<NamedScene> scenes = randomScenes();
    for (NamedScene& s : nearlyTouchingScenes())
        scenes.push_back(std::move(s));
    std::string unavailable;
    for (NamedScene& s : pressScenes(unavailable))
        scenes.push_back(std::move(s));
    gpu::PrimitiveCounts candidates, kept;
    for (const NamedScene& named : scenes) {
        const gpu::BlockingModel model = gpu::preprocess(named.scene, named.settings);
        const gpu::CubeMapSampler& sampler = model.store.broadSampler();
        for (std::uint32_t a = 0; a < named.scene.parts.size(); ++a)
            for (std::uint32_t b = 0; b < named.scene.parts.size(); ++b) {
                if (a == b)
                    continue;
                const gpu::SampleMask filtered =
                    gpu::sampleBroadPair(named.scene, model.geometries, sampler, a, b, {true});
                const gpu::SampleMask unfiltered =
                    gpu::sampleBroadPair(named.scene, model.geometries, sampler, a, b, {false});
                EXPECT_EQ(filtered, unfiltered) << named.name << ": moving " << a << " against " << b;
                EXPECT_EQ(model.store.broadMask(a, b), filtered) << named.name << ": moving " << a << " against " << b;
            }
        const gpu::PreprocessStatistics& stats = model.statistics;
        ASSERT_GT(stats.primitivesKept.total(), 0u) << named.name;
        std::cout << "  " << named.name << ": " << stats.primitivesCandidates.total() << " candidates, "
                  << stats.primitivesKept.total() << " kept, reduction "
                  << double(stats.primitivesCandidates.total()) / double(stats.primitivesKept.total()) << "\n";
        candidates += stats.primitivesCandidates;
        kept += stats.primitivesKept;
    }
    const double reduction = double(candidates.total()) / double(kept.total());
    std::cout << "  all scenes: " << candidates.total() << " candidates (FV " << candidates.faceVertex << ", VF "
              << candidates.vertexFace << ", EE " << candidates.edgeEdge << "), " << kept.total() << " kept (FV "
              << kept.faceVertex << ", VF " << kept.vertexFace << ", EE " << kept.edgeEdge << "): reduction "
              << reduction << "\n";
    RecordProperty("reduction_factor", std::to_string(reduction));
    EXPECT_GT(reduction, 1.0);
}

TEST(Catalog, OnAndOffGiveIdenticalStoresUnderRepeatedRotations)
{
    // Eight parts of three geometries under two rotations: many pairs share (geometries, K).
    gpu::Scene scene;
    scene.geometries = {shapes::lBlock(), shapes::holedBox(), shapes::tube(9, 0.6, 0.35, -0.4, 0.4, 0.1)};
    std::mt19937 random(41);
    const Eigen::Matrix3d rotations[2] = {shapes::randomRotation(random), shapes::randomRotation(random)};
    std::uniform_real_distribution<double> position(-2, 2);
    while (scene.parts.size() < 8) {
        scene.parts.push_back({std::uint32_t(scene.parts.size() % 3),
                               rotations[scene.parts.size() % 2 ? 0 : 1],
                               {position(random), position(random), position(random)}});
        const gpu::BoundingBox box = gpu::worldBoundingBox(scene, scene.parts.size() - 1);
        for (std::size_t other = 0; other + 1 < scene.parts.size(); ++other)
            if (boxesOverlap(box, gpu::worldBoundingBox(scene, other), 0.02)) {
                scene.parts.pop_back();
                break;
            }
    }
    gpu::BlockingSettings on = settingsFor(11, 0.01);
    gpu::BlockingSettings off = on;
    off.catalog = false;
    const gpu::BlockingModel withCatalog = gpu::preprocess(scene, on);
    const gpu::BlockingModel without = gpu::preprocess(scene, off);
    std::cout << "  catalog entries: " << withCatalog.statistics.catalogEntries << " with the catalog, "
              << without.statistics.catalogEntries << " without\n";
    EXPECT_LT(withCatalog.statistics.catalogEntries, without.statistics.catalogEntries);
    EXPECT_GT(withCatalog.store.storedPairs(), 0u);
    // Broad masks bit for bit; first-hit depths (dense/dual records) up to their last bits,
    // since each pair is sampled against differently rounded primitives.
    for (std::uint32_t a = 0; a < scene.parts.size(); ++a)
        for (std::uint32_t b = 0; b < scene.parts.size(); ++b) {
            if (a == b)
                continue;
            EXPECT_EQ(withCatalog.store.broadMask(a, b), without.store.broadMask(a, b)) << a << " moving against " << b;
        }
    EXPECT_TRUE(withCatalog.store.equivalent(without.store));
    // And both are right.
    const Agreement agreement = compareStoreWithOracle(scene, withCatalog);
    std::cout << "  " << agreement.summary() << "\n";
    EXPECT_EQ(agreement.mismatches, 0u) << agreement.summary() << "\n" << agreement.report;
}

}  // namespace
}  // namespace unbolt::oracle
