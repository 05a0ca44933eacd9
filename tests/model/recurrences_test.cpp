// Recurring constellations (paper §4.3) on the generated tower, studs and radial engine: the
// instances found are exactly the generator's documented repeats, member by member, and a
// constraint propagated to them reaches each as one undoable edit.
#include "example_contacts.h"

#include "unbolt/model/blocking_scene.h"
#include "unbolt/model/constraint_commands.h"
#include "unbolt/model/constraint_propagation.h"
#include "unbolt/model/project.h"
#include "unbolt/model/recurrences.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace unbolt::model {
namespace {

using test::exampleWithContacts;
using test::sortedParts;

// The groups of the generator's recurringGroups that repeat `mesh sequence` of `first`.
std::vector<std::vector<int>> groupsLike(const examples::Assembly& example, const std::vector<int>& first)
{
    const auto meshes = [&](const std::vector<int>& group) {
        std::vector<int> list;
        for (int p : group)
            list.push_back(example.parts[std::size_t(p)].mesh);
        return list;
    };
    std::vector<std::vector<int>> groups;
    for (const std::vector<int>& group : example.facts.recurringGroups)
        if (meshes(group) == meshes(first))
            groups.push_back(group);
    return groups;
}

// The search from groups[0] finds exactly `groups`, each member mapped to the member in the
// same place of its group.
void expectInstancesAre(const Recurrences& found, const std::vector<std::vector<int>>& groups)
{
    ASSERT_FALSE(groups.empty());
    ASSERT_EQ(found.selection, sortedParts(groups[0]));
    ASSERT_EQ(found.instances.size(), groups.size());
    EXPECT_EQ(found.instances[0].parts, found.selection);
    std::map<std::vector<std::uint32_t>, const Recurrence*> byParts;
    for (const Recurrence& r : found.instances)
        byParts[r.parts] = &r;
    ASSERT_EQ(byParts.size(), groups.size()) << "instances are not distinct";
    for (const std::vector<int>& group : groups) {
        const auto it = byParts.find(sortedParts(group));
        ASSERT_NE(it, byParts.end()) << "a generated repeat was not found, first part " << group[0];
        for (std::size_t m = 0; m < group.size(); ++m) {
            const std::vector<std::uint32_t> member{std::uint32_t(groups[0][m])};
            EXPECT_EQ(mappedParts(found, *it->second, member), std::vector<std::uint32_t>{std::uint32_t(group[m])});
        }
    }
}

TEST(Recurrences, TowerLampsColumnsAndArchesAreTheGeneratedRepeats)
{
    // Contacts computed from the geometry, on a small tower.
    const auto tower = exampleWithContacts("tower", {{"levels", 2}, {"bays", 8}}, true);
    for (std::size_t kind = 0; kind < 3; ++kind) {
        // recurringGroups start with a column, then an arch; the lamps come last.
        const std::vector<int>& first =
            kind == 2 ? tower.example.facts.recurringGroups.back() : tower.example.facts.recurringGroups[kind * 8];
        const std::vector<std::vector<int>> groups = groupsLike(tower.example, first);
        ASSERT_EQ(groups.size(), 16u);
        std::vector<std::vector<int>> ordered = groups;
        std::stable_partition(ordered.begin(), ordered.end(), [&](const std::vector<int>& g) { return g == first; });
        const std::vector<std::uint32_t> selection = sortedParts(first);
        expectInstancesAre(findRecurrences(tower.assembly, tower.contacts, selection), ordered);
    }
}

TEST(Recurrences, FullTowerFindsAll320Lamps)
{
    // The 4,193-part tower with its documented contacts (computing them takes long here).
    const auto tower = exampleWithContacts("tower", {}, false);
    ASSERT_EQ(tower.assembly.parts.size(), 4193u);
    const std::vector<std::vector<int>> lamps = groupsLike(tower.example, tower.example.facts.recurringGroups.back());
    ASSERT_EQ(lamps.size(), 320u);
    ASSERT_EQ(tower.example.facts.recurringGroups.size(), 960u);
    const std::vector<int> first = lamps.front();
    expectInstancesAre(findRecurrences(tower.assembly, tower.contacts, sortedParts(first)), lamps);
}

TEST(Recurrences, StudsBrickPairsAreTheGeneratedRepeats)
{
    const auto studs = exampleWithContacts("studs", {{"columns", 2}, {"rows", 2}, {"layers", 5}}, true);
    const std::vector<std::vector<int>>& groups = studs.example.facts.recurringGroups;
    ASSERT_EQ(groups.size(), 8u);  // layers 0 and 2, four bricks each
    expectInstancesAre(findRecurrences(studs.assembly, studs.contacts, sortedParts(groups[0])), groups);

    // One brick alone recurs as every brick.
    const Recurrences single = findRecurrences(studs.assembly, studs.contacts, std::vector<std::uint32_t>{1});
    EXPECT_EQ(single.instances.size(), 20u);
}

TEST(Recurrences, RadialUnitsAreTheGeneratedRepeats)
{
    const auto radial = exampleWithContacts("radial", {{"cylinders", 5}}, true);
    const std::vector<std::vector<int>>& groups = radial.example.facts.recurringGroups;
    ASSERT_EQ(groups.size(), 5u);
    const Recurrences found = findRecurrences(radial.assembly, radial.contacts, sortedParts(groups[0]));
    expectInstancesAre(found, groups);
    // Each instance's motion is the turn about the crank axis that carries unit 1 onto it.
    for (std::size_t k = 0; k < groups.size(); ++k) {
        const double theta = 2 * M_PI * double(k) / double(groups.size());
        const Eigen::Matrix3d turn = Eigen::AngleAxisd(-theta, Eigen::Vector3d::UnitY()).toRotationMatrix();
        const auto it = std::find_if(found.instances.begin(), found.instances.end(),
                                     [&](const Recurrence& r) { return r.parts == sortedParts(groups[k]); });
        ASSERT_NE(it, found.instances.end());
        EXPECT_LT((it->motion.rotation - turn).norm(), 1e-9) << "unit " << k + 1;
    }
}

TEST(Recurrences, PlacementContactsAndConnectivityDecide)
{
    auto tower = exampleWithContacts("tower", {{"levels", 2}, {"bays", 8}}, false);
    const std::vector<std::vector<int>> lamps = groupsLike(tower.example, tower.example.facts.recurringGroups.back());
    const std::vector<std::uint32_t> selection = sortedParts(lamps[0]);
    ASSERT_EQ(findRecurrences(tower.assembly, tower.contacts, selection).instances.size(), 16u);

    // A ring hung a little off its place (under 1 % of its size) is no longer an instance;
    // with a looser tolerance it still is.
    const std::uint32_t ring = std::uint32_t(lamps[3][1]);
    Assembly moved = tower.assembly;
    moved.parts[ring].transform.translation.x() += 0.003;
    EXPECT_EQ(findRecurrences(moved, tower.contacts, selection).instances.size(), 15u);
    EXPECT_EQ(findRecurrences(moved, tower.contacts, selection, 0.05).instances.size(), 16u);

    // Without the bracket–ring contact of one lamp that lamp does not recur.
    gpu::ContactGraph cut = tower.contacts;
    const std::uint32_t bracket = std::uint32_t(lamps[3][0]);
    std::erase_if(cut.contacts, [&](const gpu::Contact& c) { return c.a == bracket && c.b == ring; });
    std::erase(cut.neighbours[bracket], ring);
    std::erase(cut.neighbours[ring], bracket);
    EXPECT_EQ(findRecurrences(tower.assembly, cut, selection).instances.size(), 15u);

    // Parts that do not touch are no constellation; an empty selection is none either.
    const std::vector<std::uint32_t> apart{selection[0], std::uint32_t(tower.example.facts.basePart)};
    EXPECT_THROW(findRecurrences(tower.assembly, tower.contacts, apart), RecurrenceError);
    EXPECT_THROW(findRecurrences(tower.assembly, tower.contacts, std::vector<std::uint32_t>{}), RecurrenceError);
    EXPECT_THROW(findRecurrences(tower.assembly, tower.contacts, std::vector<std::uint32_t>{99999}), RecurrenceError);
}

TEST(Recurrences, FramesTurnedByASymmetryStillMatch)
{
    // As a file whose instances were detected may give them: some rings' frames turned a
    // quarter turn about their axis and some brackets' (the seeds') a half turn, shapes unmoved.
    auto tower = exampleWithContacts("tower", {{"levels", 2}, {"bays", 8}}, false);
    const std::vector<std::vector<int>> lamps = groupsLike(tower.example, tower.example.facts.recurringGroups.back());
    const Eigen::Matrix3d quarter = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const Eigen::Matrix3d half = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()).toRotationMatrix();
    for (std::size_t k = 0; k < lamps.size(); ++k) {
        if (k % 2 == 1)
            tower.assembly.parts[std::size_t(lamps[k][1])].transform.rotation *= quarter;
        if (k % 3 == 1)
            tower.assembly.parts[std::size_t(lamps[k][0])].transform.rotation *= half;
    }
    const Recurrences found = findRecurrences(tower.assembly, tower.contacts, sortedParts(lamps[0]));
    std::vector<std::vector<std::uint32_t>> parts, expected;
    for (const Recurrence& r : found.instances)
        parts.push_back(r.parts);
    for (const std::vector<int>& lamp : lamps)
        expected.push_back(sortedParts(lamp));
    std::sort(parts.begin(), parts.end());
    EXPECT_EQ(parts, expected);
}

TEST(PropagateConstraint, FuseReachesEveryLampAndUndoRestores)
{
    const auto tower = exampleWithContacts("tower", {{"levels", 2}, {"bays", 8}}, false);
    Project project;
    ProjectData data;
    data.assembly = tower.assembly;
    project.reset(data);
    const ProjectData before = project.data();
    const std::vector<std::vector<int>> lamps = groupsLike(tower.example, tower.example.facts.recurringGroups.back());
    const Recurrences found = findRecurrences(tower.assembly, tower.contacts, sortedParts(lamps[0]));

    const std::vector<Partition> fuses = propagatedFuse(project, found, {QStringLiteral("Lamp"), found.selection});
    ASSERT_EQ(fuses.size(), lamps.size());
    project.undoStack()->push(new PropagateConstraintCommand(&project, fuses));
    EXPECT_EQ(project.undoStack()->count(), 1);
    std::vector<std::vector<std::uint32_t>> fused, expected;
    for (const Partition& p : project.data().partitions)
        fused.push_back(p.parts);
    for (const std::vector<int>& lamp : lamps)
        expected.push_back(sortedParts(lamp));
    std::sort(fused.begin(), fused.end());
    std::sort(expected.begin(), expected.end());
    EXPECT_EQ(fused, expected);
    const ProjectData after = project.data();

    // Propagating again fuses nothing more: every lamp is fused already.
    EXPECT_TRUE(propagatedFuse(project, found, {QStringLiteral("Lamp"), found.selection}).empty());

    // A designated motion of the selection's lamp reaches every fused lamp, turned with it.
    Motion away;
    away.source = MotionSource::Path;
    const Eigen::Vector3d outward = tower.assembly.parts[found.selection[0]].transform.rotation.col(0);
    away.segments.push_back({outward, std::numeric_limits<double>::infinity()});
    const std::vector<DesignatedMotion> motions = propagatedMotion(project, found, {found.selection, away});
    ASSERT_EQ(motions.size(), lamps.size());
    for (const DesignatedMotion& m : motions) {
        ASSERT_EQ(m.motion.segments.size(), 1u);
        // The bracket's own local x in the world, for each lamp.
        const Eigen::Vector3d own = tower.assembly.parts[m.parts[0]].transform.rotation.col(0);
        EXPECT_LT((m.motion.segments[0].direction - own).norm(), 1e-9);
    }
    project.undoStack()->push(new PropagateConstraintCommand(&project, motions));
    EXPECT_EQ(project.data().constraints.designated.size(), lamps.size());

    project.undoStack()->undo();
    EXPECT_TRUE(sameProject(project.data(), after));
    project.undoStack()->undo();
    EXPECT_TRUE(sameProject(project.data(), before));
    project.undoStack()->redo();
    project.undoStack()->redo();
    EXPECT_EQ(project.data().constraints.designated.size(), lamps.size());
    EXPECT_EQ(project.data().partitions.size(), lamps.size());
}

TEST(PropagateConstraint, RadialPlugActionTurnsWithEachCylinder)
{
    const auto radial = exampleWithContacts("radial", {{"cylinders", 5}}, false);
    Project project;
    ProjectData data;
    data.assembly = radial.assembly;
    project.reset(data);
    const std::vector<std::vector<int>>& units = radial.example.facts.recurringGroups;
    const Recurrences found = findRecurrences(radial.assembly, radial.contacts, sortedParts(units[0]));
    ASSERT_EQ(found.instances.size(), units.size());

    // The plug (third member) pulled out along its cylinder's axis: the unit's local +y.
    const auto plug = [&](std::size_t k) { return std::uint32_t(units[k][2]); };
    const auto axis = [&](std::size_t k) -> Eigen::Vector3d {
        return radial.example.parts[std::size_t(units[k][0])].rotation.col(1);
    };
    Motion out;
    out.source = MotionSource::Path;
    out.segments.push_back({axis(0), 0.05});
    out.segments.push_back({Eigen::Vector3d::UnitY(), std::numeric_limits<double>::infinity()});
    const std::vector<DesignatedMotion> motions = propagatedMotion(project, found, {{plug(0)}, out});
    ASSERT_EQ(motions.size(), units.size());
    for (std::size_t k = 0; k < units.size(); ++k) {
        const auto it = std::find_if(motions.begin(), motions.end(),
                                     [&](const DesignatedMotion& m) { return m.parts == std::vector{plug(k)}; });
        ASSERT_NE(it, motions.end()) << "cylinder " << k + 1;
        ASSERT_EQ(it->motion.segments.size(), 2u);
        EXPECT_LT((it->motion.segments[0].direction - axis(k)).norm(), 1e-9);
        EXPECT_EQ(it->motion.segments[0].length, 0.05);
        // The second leg turns too: +y is the crank axis, which every turn keeps.
        EXPECT_LT((it->motion.segments[1].direction - Eigen::Vector3d::UnitY()).norm(), 1e-9);
    }
    const ProjectData before = project.data();
    project.undoStack()->push(new PropagateConstraintCommand(&project, motions));
    EXPECT_EQ(project.data().constraints.designated.size(), units.size());
    project.undoStack()->undo();
    EXPECT_TRUE(sameProject(project.data(), before));

    // A constraint on parts outside the selection cannot be propagated from it.
    EXPECT_THROW(propagatedMotion(project, found, {{std::uint32_t(radial.example.facts.basePart)}, out}),
                 RecurrenceError);
}

TEST(PropagateConstraint, SampledMotionsBecomeTheInstancesOwnSamples)
{
    // A small preprocessed radial engine: every kind of sampled motion of unit 1's plug, carried
    // to the other units, is the sample the planner can test for that unit's plug.
    const auto radial = exampleWithContacts("radial", {{"cylinders", 3}}, false);
    gpu::BlockingSettings settings;
    settings.broadResolution = 9;
    settings.denseResolution = 5;
    settings.dualMidpoints = 4;
    settings.backend = gpu::BackendRequest::Cpu;
    ProjectData data;
    data.assembly = radial.assembly;
    data.blocking = blockingData(gpu::preprocess(blockingScene(radial.assembly), settings));
    Project project;
    project.reset(data);
    const gpu::BlockingStore& store = project.data().blocking->store;
    const std::vector<std::vector<int>>& units = radial.example.facts.recurringGroups;
    const Recurrences found = findRecurrences(radial.assembly, radial.contacts, sortedParts(units[0]));
    ASSERT_EQ(found.instances.size(), 3u);
    const std::uint32_t plug = std::uint32_t(units[0][2]);
    const gpu::MotionQueries q = store.motions(plug);
    const std::uint32_t cone = store.motionLayout().cone.sampleCount();

    const gpu::ConeMotion principal = q.coneSample(2, 1);
    const gpu::DualMotion dual = q.dualSample(0, 2, 3);
    const std::uint32_t broad = store.broadSampler().nearest(Eigen::Vector3d(0.3, 0.8, 0.5).normalized());
    Motion dualMotion;
    dualMotion.source = MotionSource::Dual;
    dualMotion.sample = std::int64_t(gpu::dualPairIndex(0, 2)) * 4 + 3;
    dualMotion.segments = {{dual.first, dual.length}, {dual.second, std::numeric_limits<double>::infinity()}};
    const std::vector<Motion> motions{
        translationMotion(MotionSource::Principal, 2 * cone + 1, principal.direction), dualMotion,
        translationMotion(MotionSource::Broad, broad, store.broadSampler().direction(broad))};
    const StoreUnitMotions planner(store, radial.assembly.up);
    for (const Motion& motion : motions) {
        const std::vector<DesignatedMotion> carried = propagatedMotion(project, found, {{plug}, motion});
        ASSERT_EQ(carried.size(), 3u);
        for (std::size_t k = 1; k < carried.size(); ++k) {
            const Motion& m = carried[k].motion;
            const Eigen::Matrix3d& turn = found.instances[k].motion.rotation;
            EXPECT_EQ(m.source, motion.source);
            ASSERT_EQ(m.segments.size(), motion.segments.size());
            const double apart = (m.segments[0].direction - turn * motion.segments[0].direction).norm();
            if (motion.source == MotionSource::Broad) {
                EXPECT_LT(apart, 0.2);  // the nearest of the coarse world samples
            } else {
                // The same sample of a congruent part: the turned direction itself.
                EXPECT_EQ(m.sample, motion.sample);
                EXPECT_LT(apart, 1e-9);
            }
            EXPECT_NO_THROW(planner.blockers(carried[k].parts, m, {}));
        }
    }

    // Without a store a broad motion cannot name a turned sample: it becomes a path.
    const Eigen::Matrix3d quarter = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
    const Motion path = carriedMotion(motions[2], quarter, std::vector<std::uint32_t>{0}, nullptr);
    EXPECT_EQ(path.source, MotionSource::Path);
    ASSERT_EQ(path.segments.size(), 1u);
    EXPECT_LT((path.segments[0].direction - quarter * motions[2].segments[0].direction).norm(), 1e-12);
}

}  // namespace
}  // namespace unbolt::model
