// The planner on the example assemblies, every sequence replayed by the independent validator:
// container (local-only planning fails where global planning succeeds), wall (stability),
// interlock (stuck, with the interlocking group), press, valve, and randomized stacks.
#include "planned_example.h"

#include "unbolt/examples/generators.h"
#include "unbolt/examples/mesh_builder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace unbolt::planner_tests {
namespace {

std::vector<std::uint32_t> movedParts(const model::PlanResult& r)
{
    std::vector<std::uint32_t> parts;
    for (const model::PlanStep& s : r.steps)
        if (s.parent < 0)
            parts.insert(parts.end(), s.parts.begin(), s.parts.end());
    std::sort(parts.begin(), parts.end());
    return parts;
}

int stepOf(const model::PlanResult& r, std::uint32_t part)
{
    for (std::size_t i = 0; i < r.steps.size(); ++i)
        if (r.steps[i].parent < 0 && std::count(r.steps[i].parts.begin(), r.steps[i].parts.end(), part))
            return int(i);
    return -1;
}

void expectValid(const PlannedExample& e, const model::PlanResult& r)
{
    const ValidationReport v = e.validator->validate(r);
    EXPECT_TRUE(v.ok()) << v.summary() << "\n" << describe(r);
}

TEST(PlannerExamples, ContainerFullDisassemblyIsValid)
{
    const auto e = planExample(examples::generate("container"));
    const model::PlanResult r = e->plan();
    EXPECT_TRUE(r.reachedTargets()) << describe(r);
    EXPECT_EQ(r.steps.size(), e->scene.parts.size() - 1) << describe(r);
    ASSERT_EQ(r.remaining.size(), 1u);
    EXPECT_EQ(int(r.remaining[0]), e->example.facts.basePart) << "the heaviest part (ties: first) stays";
    EXPECT_LT(stepOf(r, std::uint32_t(e->partNamed("lid"))), stepOf(r, std::uint32_t(e->partNamed("inner block"))));
    expectValid(*e, r);
}

TEST(PlannerExamples, ContainerLocalOnlySequenceFailsValidation)
{
    const auto e = planExample(examples::generate("container"));
    ASSERT_FALSE(e->example.facts.locallyFreeGloballyBlocked.empty());
    const auto block = std::uint32_t(e->example.facts.locallyFreeGloballyBlocked[0].part);
    model::PlanConstraints c;
    c.targets = {block};
    c.base = std::uint32_t(e->example.facts.basePart);

    const model::PlanResult global = e->plan(c);
    EXPECT_TRUE(global.reachedTargets()) << describe(global);
    EXPECT_NE(stepOf(global, std::uint32_t(e->partNamed("lid"))), -1) << "the lid must come off first\n"
                                                                      << describe(global);
    expectValid(*e, global);

    // Table 1's "Global": the block was free under local blocking while the lid was on.
    model::PlanOptions compare;
    compare.localComparison = e->local.get();
    compare.tableStatistics = true;
    const model::PlanResult compared = e->planner->plan({}, nullptr, compare);
    EXPECT_TRUE(std::binary_search(compared.statistics.locallyFreeGloballyBlocked.begin(),
                                   compared.statistics.locallyFreeGloballyBlocked.end(), block))
        << describe(compared);
    EXPECT_TRUE(compared.statistics.neededDual.empty());

    const model::PlanResult local = e->planLocally(c);
    EXPECT_TRUE(local.reachedTargets()) << describe(local);
    const ValidationReport v = e->validator->validate(local);
    EXPECT_FALSE(v.collisions.empty()) << "local blocking lets the block pass through the lid\n" << describe(local);
}

TEST(PlannerExamples, WallFullDisassemblyLeavesNothingFloating)
{
    const auto e = planExample(examples::generate("wall"));
    model::PlanConstraints c;
    c.base = std::uint32_t(e->example.facts.basePart);
    const model::PlanResult r = e->plan(c);
    EXPECT_TRUE(r.reachedTargets()) << describe(r);
    EXPECT_EQ(r.remaining, std::vector<std::uint32_t>{*c.base});
    expectValid(*e, r);
}

TEST(PlannerExamples, WallLintelTargetTakesTheStackFirst)
{
    const auto e = planExample(examples::generate("wall"));
    const auto lintel = std::uint32_t(e->partNamed("lintel"));
    const examples::FloatingRemoval* fact = nullptr;
    for (const examples::FloatingRemoval& f : e->example.facts.floatingRemovals)
        if (f.removed == std::vector<int>{int(lintel)})
            fact = &f;
    ASSERT_NE(fact, nullptr);
    model::PlanConstraints c;
    c.targets = {lintel};
    c.base = std::uint32_t(e->example.facts.basePart);
    const model::PlanResult r = e->plan(c);
    EXPECT_TRUE(r.reachedTargets()) << describe(r);
    const std::vector<std::uint32_t> moved = movedParts(r);
    for (int p : fact->floating)
        EXPECT_TRUE(std::binary_search(moved.begin(), moved.end(), std::uint32_t(p))) << "stack brick " << p;
    for (int p : fact->floating)
        EXPECT_LT(stepOf(r, std::uint32_t(p)), stepOf(r, lintel));
    EXPECT_LT(moved.size(), e->scene.parts.size() - 1) << "the piers stay";
    expectValid(*e, r);
}

TEST(PlannerExamples, InterlockedLinksAreStuckAsAGroup)
{
    const auto e = planExample(examples::generate("interlock"));
    const model::PlanResult r = e->plan();
    ASSERT_FALSE(r.reachedTargets()) << describe(r);
    ASSERT_EQ(r.stuck.size(), 1u);
    EXPECT_EQ(r.stuck[0].parts, std::vector<std::uint32_t>{1});
    EXPECT_EQ(r.stuck[0].blockedBy, std::vector<std::uint32_t>{0});
    ASSERT_TRUE(r.interlocking);
    EXPECT_EQ(r.interlocking->parts, (std::vector<std::uint32_t>{0, 1}));
    EXPECT_TRUE(r.interlocking->verified);
    // Fusing the group, as the user would, makes the plan go through: the chain stays whole.
    model::PlanConstraints fused;
    fused.partitions = {r.interlocking->parts};
    const model::PlanResult after = e->plan(fused);
    EXPECT_TRUE(after.reachedTargets()) << describe(after);
    EXPECT_EQ(after.remaining, (std::vector<std::uint32_t>{0, 1}));
}

// A block sunk into the base deeper than the erosion (modelled interference, as in the
// reciprocating saw's CAD): it is stuck, and the note names the pair that no motion separates
// even alone, while the block that only touches the base still comes off.
TEST(PlannerExamples, OverlappingPairIsNamedInTheNotes)
{
    examples::Assembly a;
    a.kind = "overlap";
    a.meshes.push_back(examples::box({0, 0, 0}, {0.3, 0.05, 0.3}, "base"));
    a.meshes.push_back(examples::box({0, 0, 0}, {0.05, 0.05, 0.05}, "block"));
    for (const auto& [name, at] :
         {std::pair{"base", Eigen::Vector3d(0, 0, 0)}, std::pair{"sunk", Eigen::Vector3d(0.05, 0.02, 0.05)},
          std::pair{"resting", Eigen::Vector3d(0.2, 0.05, 0.2)}}) {
        examples::Part part;
        part.name = name;
        part.mesh = std::string(name) == "base" ? 0 : 1;
        part.translation = at;
        a.parts.push_back(part);
    }
    const auto e = planExample(a);
    const model::PlanResult r = e->plan();
    ASSERT_EQ(r.stuck.size(), 1u) << describe(r);
    EXPECT_EQ(r.stuck[0].parts, std::vector<std::uint32_t>{1});
    EXPECT_EQ(movedParts(r), std::vector<std::uint32_t>{2});
    const auto note = std::find_if(r.notes.begin(), r.notes.end(), [](const model::PlannerNote& n) {
        return n.kind == model::NoteKind::InseparablePairs;
    });
    ASSERT_NE(note, r.notes.end()) << describe(r);
    ASSERT_EQ(note->pairs.size(), 1u) << note->text;
    EXPECT_EQ(note->pairs[0], (model::InseparablePair{{0}, {1}}));
    EXPECT_EQ(note->parts, (std::vector<std::uint32_t>{0, 1}));
    EXPECT_EQ(note->text.substr(0, note->text.find(' ')), "1");
    EXPECT_NE(note->text.find(" 0–1"), std::string::npos) << note->text;
    expectValid(*e, r);
}

// The true interlock is named too (the motions cannot tell it from an overlap); parts stuck
// only because the user excluded every direction are not: alone, each pair comes apart.
TEST(PlannerExamples, OnlyPairsThatNeverSeparateAreNamed)
{
    auto named = [](const model::PlanResult& r) {
        return std::any_of(r.notes.begin(), r.notes.end(), [](const model::PlannerNote& n) {
            return n.kind == model::NoteKind::InseparablePairs && !n.pairs.empty();
        });
    };
    EXPECT_TRUE(named(planExample(examples::generate("interlock"))->plan()));
    const auto press = planExample(examples::generate("press"));
    model::PlanConstraints c;
    c.excluded.push_back({Eigen::Vector3d::UnitY(), M_PI});  // within 180° of +Y: every direction
    const model::PlanResult r = press->plan(c);
    ASSERT_FALSE(r.reachedTargets()) << describe(r);
    EXPECT_FALSE(named(r)) << describe(r);
}

TEST(PlannerExamples, PressFullDisassemblyIsValid)
{
    const auto e = planExample(examples::generate("press"));
    model::PlanConstraints c;
    c.base = std::uint32_t(e->example.facts.basePart);
    const model::PlanResult r = e->plan(c);
    // The pinion hangs on the shaft alone (backlash all round) inside the head: pulling the
    // shaft would leave it floating, so without user constraints (the paper needed two
    // interactions here too) the plan stops with a report. What it did plan must be valid.
    expectValid(*e, r);
    EXPECT_GE(r.steps.size(), 10u) << describe(r);
    for (const model::StuckUnit& s : r.stuck) {
        EXPECT_TRUE(s.best.has_value()) << describe(r);
        EXPECT_EQ(s.blockedBy.empty(), s.reason == model::StuckReason::WouldLeaveFloating) << describe(r);
    }
    const int shaft = e->partNamed("shaft");
    ASSERT_GE(shaft, 0);
    bool shaftReported = r.reachedTargets();
    for (const model::StuckUnit& s : r.stuck)
        shaftReported = shaftReported || (s.parts == std::vector<std::uint32_t>{std::uint32_t(shaft)} &&
                                          s.reason == model::StuckReason::WouldLeaveFloating);
    EXPECT_TRUE(shaftReported) << describe(r);
}

// The valve's bonnet bolts and pocketed nuts on the body (the full valve's dense and
// dual sampling takes minutes on the CPU; `unbolt-cli plan valve.glb` does it whole): every
// pocketed nut needs a dual translation, after its bolt.
TEST(PlannerExamples, ValvePocketNutsLeaveByDualMoves)
{
    const examples::Assembly valve = examples::generate("valve");
    ASSERT_FALSE(valve.facts.needsDualMove.empty());
    examples::Assembly subset = valve;
    subset.parts.clear();
    subset.parts.push_back(valve.parts[std::size_t(valve.facts.basePart)]);
    std::vector<std::uint32_t> nuts, bolts;
    for (const std::vector<int>& group : valve.facts.recurringGroups) {
        if (group.size() != 3 ||
            !std::count(valve.facts.needsDualMove.begin(), valve.facts.needsDualMove.end(), group[2]))
            continue;
        // Bolt and nut (a washer without the bonnet under it would be trapped on the bolt).
        for (int k = 1; k < 3; ++k)
            subset.parts.push_back(valve.parts[std::size_t(group[std::size_t(k)])]);
        bolts.push_back(std::uint32_t(subset.parts.size() - 2));
        nuts.push_back(std::uint32_t(subset.parts.size() - 1));
    }
    ASSERT_EQ(nuts.size(), valve.facts.needsDualMove.size());
    const auto e = planExample(subset, coarseSettings(8));  // s = 2, 4, 6, 8 mm over the nut
    model::PlanConstraints c;
    c.base = 0;
    const model::PlanResult r = e->plan(c);
    EXPECT_TRUE(r.reachedTargets()) << describe(r);
    for (std::size_t i = 0; i < nuts.size(); ++i) {
        const int step = stepOf(r, nuts[i]);
        ASSERT_GE(step, 0) << describe(r);
        const model::Motion& m = r.steps[std::size_t(step)].motion;
        EXPECT_EQ(m.source, model::MotionSource::Dual) << describe(r);
        EXPECT_EQ(m.segments.size(), 2u);
        EXPECT_LT(stepOf(r, bolts[i]), step) << "the bolt holds the nut";
    }
    expectValid(*e, r);
    std::vector<std::uint32_t> sortedNuts = nuts;
    std::sort(sortedNuts.begin(), sortedNuts.end());
    model::PlanOptions statistics;
    statistics.tableStatistics = true;
    EXPECT_EQ(e->planner->plan(c, nullptr, statistics).statistics.neededDual, sortedNuts)
        << "Table 1's \"Dual\": the nuts, and only they";

    // With straight translations only the nuts are stuck in their pockets, blocked by the body.
    c.dualMotions = false;
    const PlannedExample* straight = e.get();
    const model::PlanResult s = straight->plan(c);
    EXPECT_EQ(s.stuck.size(), nuts.size()) << describe(s);
    for (const model::StuckUnit& u : s.stuck) {
        EXPECT_TRUE(std::count(nuts.begin(), nuts.end(), u.parts[0])) << describe(s);
        EXPECT_EQ(u.blockedBy, std::vector<std::uint32_t>{0}) << "only the body holds a nut\n" << describe(s);
    }
    expectValid(*straight, s);
}

// Randomized stacks of boxes: columns on a slab, some capped by a beam over two columns.
examples::Assembly randomStacks(unsigned seed)
{
    std::mt19937 random(seed);
    std::uniform_real_distribution<double> size(0.05, 0.12), shift(-0.02, 0.02);
    std::uniform_int_distribution<int> height(1, 4), columnsCount(2, 4);
    examples::Assembly a;
    a.kind = "stacks";
    a.up = Eigen::Vector3d::UnitY();
    const int columns = columnsCount(random);
    const double pitch = 0.3;
    a.meshes.push_back(examples::box({-0.2, -0.05, -0.2}, {pitch * columns, 0, 0.2}, "slab"));
    examples::Part slab;
    slab.name = "slab";
    slab.mesh = 0;
    a.parts.push_back(slab);
    std::vector<double> tops(std::size_t(columns), 0.0);
    for (int c = 0; c < columns; ++c) {
        double y = 0;
        const int h = height(random);
        for (int k = 0; k < h; ++k) {
            const double w = size(random), t = 0.5 * size(random), d = size(random);
            const double x = pitch * c + shift(random), z = shift(random);
            a.meshes.push_back(examples::box({-w / 2, 0, -d / 2}, {w / 2, t, d / 2}, "box"));
            examples::Part part;
            part.name = "box." + std::to_string(c) + "." + std::to_string(k);
            part.mesh = int(a.meshes.size()) - 1;
            part.translation = {x, y, z};
            a.parts.push_back(part);
            y += t;
        }
        tops[std::size_t(c)] = y;
    }
    // A beam over columns 0 and 1, on a riser that brings the lower column up to the higher.
    const double top = std::max(tops[0], tops[1]);
    for (int c = 0; c < 2; ++c)
        if (tops[std::size_t(c)] < top) {
            a.meshes.push_back(examples::box({-0.02, 0, -0.02}, {0.02, top - tops[std::size_t(c)], 0.02}, "riser"));
            examples::Part riser;
            riser.name = "riser." + std::to_string(c);
            riser.mesh = int(a.meshes.size()) - 1;
            riser.translation = {pitch * c, tops[std::size_t(c)], 0};
            a.parts.push_back(riser);
        }
    a.meshes.push_back(examples::box({-0.03, 0, -0.03}, {pitch + 0.03, 0.03, 0.03}, "beam"));
    examples::Part beam;
    beam.name = "beam";
    beam.mesh = int(a.meshes.size()) - 1;
    beam.translation = {0, top, 0};
    a.parts.push_back(beam);
    return a;
}

TEST(PlannerExamples, RandomizedStacksAreValid)
{
    for (unsigned seed = 1; seed <= 4; ++seed) {
        SCOPED_TRACE("seed " + std::to_string(seed));
        const auto e = planExample(randomStacks(seed));
        model::PlanConstraints c;
        c.base = 0;
        const model::PlanResult r = e->plan(c);
        EXPECT_TRUE(r.reachedTargets()) << describe(r);
        EXPECT_EQ(r.steps.size(), e->scene.parts.size() - 1);
        expectValid(*e, r);
        // Taking out the lowest box of column 0 needs everything above it out first.
        model::PlanConstraints target;
        target.base = 0;
        target.targets = {1};
        const model::PlanResult t = e->plan(target);
        EXPECT_TRUE(t.reachedTargets()) << describe(t);
        expectValid(*e, t);
    }
}

}  // namespace
}  // namespace unbolt::planner_tests
