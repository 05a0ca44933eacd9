// Motions beyond straight lines on known geometry: the valve's pocket nuts need a dual
// translation, a cascaded path through an L-shaped channel, and fused groups moving as one.
#include "../../bench/example_scene.h"
#include "test_meshes.h"

#include "unbolt/examples/generators.h"
#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/gpu/motion_sampling.h"

#include <gtest/gtest.h>

namespace unbolt::gpu {
namespace {

int partNamed(const examples::Assembly& a, const std::string& name)
{
    for (std::size_t i = 0; i < a.parts.size(); ++i)
        if (a.parts[i].name == name)
            return int(i);
    return -1;
}

TEST(MotionExamples, ValvePocketNutsNeedADualTranslation)
{
    const examples::Assembly valve = examples::generate("valve");
    ASSERT_FALSE(valve.facts.needsDualMove.empty());
    const Scene full = bench::sceneFromExample(valve);
    // The body and the pocketed nuts, their bolts removed: the nuts' motions only meet the body
    // (the full valve takes minutes on the CPU). The bolts are checked on demand below.
    Scene scene;
    scene.geometries = full.geometries;
    scene.parts.push_back(full.parts[std::size_t(partNamed(valve, "body"))]);
    std::vector<int> bolts;
    for (const int nut : valve.facts.needsDualMove) {
        scene.parts.push_back(full.parts[std::size_t(nut)]);
        for (const std::vector<int>& group : valve.facts.recurringGroups)
            if (group.size() == 3 && group[2] == nut)
                bolts.push_back(group[1]);
    }
    ASSERT_EQ(bolts.size(), valve.facts.needsDualMove.size());
    BlockingSettings settings;
    settings.broadResolution = 15;
    settings.denseResolution = 5;
    settings.dualMidpoints = 16;  // 8 over the nut's 8 mm height: s = 1, 2, …, 8 mm
    const BlockingModel model = preprocess(scene, settings);
    for (std::uint32_t nut = 1; nut < scene.parts.size(); ++nut) {
        const int original = valve.facts.needsDualMove[nut - 1];
        const std::string& name = valve.parts[std::size_t(original)].name;
        const MotionQueries q = model.store.motions(nut);
        EXPECT_FALSE(model.store.freeBroadSamples(nut).any()) << name;
        for (int k = 0; k < 6; ++k)
            EXPECT_FALSE(q.coneMotion(k)) << name << " axis " << k;
        const std::vector<DualMotion> duals = q.feasibleDualMotions();
        ASSERT_FALSE(duals.empty()) << name;
        // Every one drops 3..5 mm first (give or take the erosion gap 2ε), then leaves through
        // the pocket's window (world ±z, away from the body's centre).
        const double outward = scene.parts[nut].translation.z() > 0 ? 1.0 : -1.0;
        for (const DualMotion& d : duals) {
            EXPECT_GT(d.first.dot(-Eigen::Vector3d::UnitY()), 0.999) << name;
            EXPECT_GT(d.length, 0.003 - 2 * model.epsilon - 1e-9) << name;
            EXPECT_LT(d.length, 0.005 + 2 * model.epsilon + 1e-9) << name;
            EXPECT_GT(d.second.dot(outward * Eigen::Vector3d::UnitZ()), 0.999) << name;
            EXPECT_TRUE(q.dualBlockers(d.axisA, d.axisB, d.midpoint).empty());
        }
        // The same motion as a cascaded path (for one nut: each costs the body's obstacle
        // again) is free of the body; the bolt lets the nut slide down but not out.
        const DualMotion& d = duals.front();
        const PathSegment path[] = {{d.first, d.length}, {d.second, PathSegment{}.length}};
        if (nut == 1) {
            const std::uint32_t moving[] = {nut};
            const auto free = pathBlockers(scene, model.geometries, moving, path);
            EXPECT_TRUE(free[0].empty() && free[1].empty()) << name;
        }
        Scene withBolt;
        withBolt.geometries = scene.geometries;
        withBolt.parts = {scene.parts[nut], full.parts[std::size_t(bolts[nut - 1])]};
        const std::uint32_t first[] = {0};
        const auto blocked = pathBlockers(withBolt, model.geometries, first, path);
        EXPECT_TRUE(blocked[0].empty()) << name;
        EXPECT_EQ(blocked[1], (std::vector<std::uint32_t>{1})) << name;
    }
}

// A unit cube in an L-shaped channel: along +x for a while, then +y out of the walls; floor
// and ceiling close it in z.
Scene channelScene()
{
    Scene scene;
    auto add = [&](const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
        scene.geometries.push_back(test::box(lo, hi));
        scene.parts.push_back({std::uint32_t(scene.geometries.size() - 1), Eigen::Matrix3d::Identity(), {0, 0, 0}});
    };
    add({0, 0, 0}, {1, 1, 1});                // 0: the cube
    add({-1, -1, -1}, {7, 10, -0.2});         // 1: floor
    add({-1, -1, 1.2}, {7, 10, 2});           // 2: ceiling
    add({-1, -1, -0.2}, {7, -0.2, 1.2});      // 3: wall below the first leg
    add({-1, -0.2, -0.2}, {-0.2, 1.2, 1.2});  // 4: the channel's closed end
    add({-1, 1.2, -0.2}, {4.8, 10, 1.2});     // 5: the inner corner block
    add({6.2, -0.2, -0.2}, {7, 10, 1.2});     // 6: the outer wall
    return scene;
}

TEST(MotionExamples, CascadedPathThroughAnLShapedChannel)
{
    const Scene scene = channelScene();
    BlockingSettings settings;
    settings.broadResolution = 0;
    settings.denseResolution = 3;
    settings.dualMidpoints = 0;
    settings.epsilon = 0.01;
    const BlockingModel model = preprocess(scene, settings);
    const std::uint32_t cube[] = {0};
    const PathSegment free[] = {{Eigen::Vector3d::UnitX(), 5.1}, {Eigen::Vector3d::UnitY(), PathSegment{}.length}};
    const auto freeBlockers = pathBlockers(scene, model.geometries, cube, free);
    ASSERT_EQ(freeBlockers.size(), 2u);
    EXPECT_TRUE(freeBlockers[0].empty());
    EXPECT_TRUE(freeBlockers[1].empty());
    // Turning too early runs into the corner block; too late (or never) into the outer wall.
    const PathSegment early[] = {{Eigen::Vector3d::UnitX(), 3}, {Eigen::Vector3d::UnitY(), PathSegment{}.length}};
    const auto earlyBlockers = pathBlockers(scene, model.geometries, cube, early);
    EXPECT_TRUE(earlyBlockers[0].empty());
    EXPECT_EQ(earlyBlockers[1], (std::vector<std::uint32_t>{5}));
    const PathSegment late[] = {{Eigen::Vector3d::UnitX(), 5.5}, {Eigen::Vector3d::UnitY(), PathSegment{}.length}};
    EXPECT_EQ(pathBlockers(scene, model.geometries, cube, late)[0], (std::vector<std::uint32_t>{6}));
    // Without the outer wall the late turn is free; a segment ending short of a wall is free.
    std::vector<char> present(scene.parts.size(), 1);
    present[6] = 0;
    EXPECT_TRUE(pathBlockers(scene, model.geometries, cube, late, present)[0].empty());
    const PathSegment shortOfTheWall[] = {{Eigen::Vector3d::UnitY(), 0.1}};
    EXPECT_TRUE(pathBlockers(scene, model.geometries, cube, shortOfTheWall)[0].empty());
    // No straight motion gets out, and neither does a dual one (they turn at the wrong place).
    const MotionQueries q = model.store.motions(0);
    for (int k = 0; k < 6; ++k)
        EXPECT_FALSE(q.coneMotion(k)) << k;
}

// A block on a plate with a cap resting on the block.
Scene cappedBlockScene()
{
    Scene scene;
    scene.geometries.push_back(test::box({0, 0, 0}, {10, 10, 1}));
    scene.geometries.push_back(test::box({0, 0, 0}, {2, 2, 2}));
    scene.geometries.push_back(test::box({0, 0, 0}, {2, 2, 1}));
    scene.parts.push_back({0, Eigen::Matrix3d::Identity(), {0, 0, 0}});  // plate
    scene.parts.push_back({1, Eigen::Matrix3d::Identity(), {4, 4, 1}});  // block
    scene.parts.push_back({2, Eigen::Matrix3d::Identity(), {4, 4, 3}});  // cap
    return scene;
}

TEST(MotionExamples, FusedPartsMoveTogether)
{
    const Scene scene = cappedBlockScene();
    BlockingSettings settings;
    settings.broadResolution = 9;
    settings.denseResolution = 5;
    settings.dualMidpoints = 8;
    settings.epsilon = 0.01;
    const BlockingModel model = preprocess(scene, settings);
    const MotionLayout& layout = model.store.motionLayout();
    const std::uint32_t group[] = {1, 2};
    const UnitBlocking unit = sampleUnit(scene, model.geometries, layout, group);
    // The group's frame is its own: e1 along z, the union's longest extent (3).
    EXPECT_GT(std::abs(unit.axes.axes.col(0).z()), 0.999);
    EXPECT_NEAR(unit.axes.extent.x(), 3, 1e-9);
    int up = -1, down = -1;
    for (int k = 0; k < 6; ++k) {
        up = unit.axes.direction(k).z() > 0.999 ? k : up;
        down = unit.axes.direction(k).z() < -0.999 ? k : down;
    }
    ASSERT_GE(up, 0);
    ASSERT_GE(down, 0);
    const MotionQueries q = unit.queries(layout);
    // Members never block each other; only the plate remains as a blocker.
    ASSERT_EQ(unit.records.size(), 1u);
    EXPECT_EQ(unit.records[0].blocker(), 0u);
    const auto lift = q.coneMotion(up);
    ASSERT_TRUE(lift);
    EXPECT_EQ(lift->direction, unit.axes.direction(up));
    EXPECT_FALSE(q.coneMotion(down));
    EXPECT_EQ(q.coneBlockers(down, layout.cone.centre()), (std::vector<std::uint32_t>{0}));
    EXPECT_NEAR(q.primaryDepth(down), 0.02, 1e-9);
    // The block alone cannot lift: the cap is on it.
    const int blockUp = [&] {
        for (int k = 0; k < 6; ++k)
            if (model.store.axes(1).direction(k).z() > 0.999)
                return k;
        return -1;
    }();
    ASSERT_GE(blockUp, 0);
    EXPECT_FALSE(model.store.motions(1).coneMotion(blockUp));
    // Broad samples and paths for the group: the OR over members, members ignored.
    const std::uint32_t upSample = model.store.broadSampler().nearest(Eigen::Vector3d::UnitZ());
    EXPECT_TRUE(model.store.freeBroadSamples(group).test(upSample));
    EXPECT_FALSE(model.store.freeBroadSamples(1).test(upSample));
    EXPECT_TRUE(model.store.broadBlockers(group, upSample).empty());
    const PathSegment upward[] = {{Eigen::Vector3d::UnitZ(), PathSegment{}.length}};
    EXPECT_TRUE(pathBlockers(scene, model.geometries, group, upward)[0].empty());
    const std::uint32_t block[] = {1};
    EXPECT_EQ(pathBlockers(scene, model.geometries, block, upward)[0], (std::vector<std::uint32_t>{2}));
    // Locally (contacts only) the plate blocks the group downward; the cap is a member.
    EXPECT_EQ(localBlockers(model.contacts, group, -Eigen::Vector3d::UnitZ()), (std::vector<std::uint32_t>{0}));
    EXPECT_EQ(localBlockers(model.contacts, block, Eigen::Vector3d::UnitZ()), (std::vector<std::uint32_t>{2}));
    const PathSegment downward[] = {{-Eigen::Vector3d::UnitZ(), 0.5}};
    EXPECT_EQ(pathBlockers(scene, model.geometries, group, downward)[0], (std::vector<std::uint32_t>{0}));
}

}  // namespace
}  // namespace unbolt::gpu
