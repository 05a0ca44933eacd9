// Constraints are honoured (a designated action is used, an excluded direction never is, a
// fused group moves together and is then taken apart), the planner is deterministic and
// cancellable, and the sequence JSON follows DESIGN.md §7.
#include "planned_example.h"
#include "project_codec.h"

#include "unbolt/examples/generators.h"
#include "unbolt/model/example_assembly.h"
#include "unbolt/model/planner_note_text.h"
#include "unbolt/model/sequence_json.h"

#include <QJsonArray>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace unbolt::planner_tests {
namespace {

const PlannedExample& container()
{
    static const auto e = planExample(examples::generate("container"));
    return *e;
}

int stepMoving(const model::PlanResult& r, const std::vector<std::uint32_t>& parts)
{
    for (std::size_t i = 0; i < r.steps.size(); ++i)
        if (r.steps[i].parts == parts)
            return int(i);
    return -1;
}

TEST(PlannerConstraints, DesignatedActionIsUsed)
{
    const PlannedExample& e = container();
    const auto lid = std::uint32_t(e.partNamed("lid"));
    const gpu::CubeMapSampler& sampler = e.model.store.broadSampler();
    const std::uint32_t s = sampler.nearest(Eigen::Vector3d(1, 1, 0).normalized());
    model::PlanConstraints c;
    c.designated.push_back({{lid}, model::translationMotion(model::MotionSource::Broad, s, sampler.direction(s))});
    const model::PlanResult r = e.plan(c);
    EXPECT_TRUE(r.reachedTargets()) << describe(r);
    const int step = stepMoving(r, {lid});
    ASSERT_GE(step, 0) << describe(r);
    EXPECT_EQ(r.steps[std::size_t(step)].motion, c.designated[0].motion);
    const ValidationReport v = e.validator->validate(r);
    EXPECT_TRUE(v.ok()) << v.summary();

    // A custom two-segment path for the lid, tested on demand: up, then sideways.
    model::Motion path;
    path.source = model::MotionSource::Path;
    path.segments = {{Eigen::Vector3d::UnitY(), 0.1}, {Eigen::Vector3d::UnitX(), HUGE_VAL}};
    c.designated = {{{lid}, path}};
    const model::PlanResult p = e.plan(c);
    EXPECT_TRUE(p.reachedTargets()) << describe(p);
    const int pathStep = stepMoving(p, {lid});
    ASSERT_GE(pathStep, 0);
    EXPECT_EQ(p.steps[std::size_t(pathStep)].motion, path);
    EXPECT_TRUE(e.validator->validate(p).ok()) << e.validator->validate(p).summary();
}

TEST(PlannerConstraints, BlockedDesignatedActionLeavesTheUnitStuck)
{
    const PlannedExample& e = container();
    const auto block = std::uint32_t(e.partNamed("inner block"));
    const auto lid = std::uint32_t(e.partNamed("lid"));
    const gpu::CubeMapSampler& sampler = e.model.store.broadSampler();
    const std::uint32_t down = sampler.nearest(-Eigen::Vector3d::UnitY());
    model::PlanConstraints c;
    c.targets = {block};
    c.base = std::uint32_t(e.example.facts.basePart);
    c.designated.push_back(
        {{block}, model::translationMotion(model::MotionSource::Broad, down, sampler.direction(down))});
    const model::PlanResult r = e.plan(c);
    ASSERT_EQ(r.stuck.size(), 1u) << describe(r);
    EXPECT_EQ(r.stuck[0].parts, std::vector<std::uint32_t>{block});
    EXPECT_EQ(r.stuck[0].blockedBy, std::vector<std::uint32_t>{std::uint32_t(e.example.facts.basePart)});
    EXPECT_EQ(stepMoving(r, {lid}), -1) << "nothing is taken out for an unreachable target";
}

TEST(PlannerConstraints, ExcludedDirectionIsNeverUsed)
{
    const PlannedExample& e = container();
    model::PlanConstraints c;
    const double tolerance = 30.0 * M_PI / 180.0;
    c.excluded.push_back({Eigen::Vector3d::UnitY(), tolerance});
    const model::PlanResult r = e.plan(c);
    EXPECT_TRUE(r.reachedTargets()) << describe(r);
    for (const model::PlanStep& s : r.steps)
        for (const gpu::PathSegment& seg : s.motion.segments)
            EXPECT_LT(seg.direction.normalized().dot(Eigen::Vector3d::UnitY()), std::cos(tolerance)) << describe(r);
    const ValidationReport v = e.validator->validate(r);
    EXPECT_TRUE(v.ok()) << v.summary();
}

TEST(PlannerConstraints, FusedGroupMovesTogetherThenComesApart)
{
    const PlannedExample& e = container();
    const auto lid = std::uint32_t(e.partNamed("lid"));
    const auto left = std::uint32_t(e.partNamed("wall.left"));
    std::vector<std::uint32_t> group{std::min(lid, left), std::max(lid, left)};
    model::PlanConstraints c;
    c.partitions = {group};
    c.base = std::uint32_t(e.example.facts.basePart);  // else the heavy group itself would stay
    const model::PlanResult r = e.plan(c);
    EXPECT_TRUE(r.reachedTargets()) << describe(r);
    const int step = stepMoving(r, group);
    ASSERT_GE(step, 0) << describe(r);
    EXPECT_EQ(r.steps[std::size_t(step)].parent, -1);
    // Then the group is planned on its own: one member leaves the other.
    int inside = -1;
    for (std::size_t i = 0; i < r.steps.size(); ++i)
        if (r.steps[i].parent == step)
            inside = int(i);
    ASSERT_GT(inside, step) << describe(r);
    EXPECT_EQ(r.steps[std::size_t(inside)].parts.size(), 1u);
    EXPECT_EQ(r.steps[std::size_t(inside)].depth, 1);
    for (const model::PlanStep& s : r.steps) {
        if (s.parent < 0 && s.parts.size() == 1) {
            EXPECT_TRUE(s.parts[0] != lid && s.parts[0] != left) << "members never move alone at the top level";
        }
    }
    const ValidationReport v = e.validator->validate(r);
    EXPECT_TRUE(v.ok()) << v.summary() << "\n" << describe(r);

    // Overlapping partitions are refused.
    c.partitions.push_back({lid, std::uint32_t(e.partNamed("wall.right"))});
    EXPECT_THROW(e.plan(c), model::PlanConstraintError);
}

TEST(Planner, IsDeterministic)
{
    const PlannedExample& e = container();
    const model::PlanResult a = e.plan(), b = e.plan();
    ASSERT_EQ(a.steps.size(), b.steps.size());
    for (std::size_t i = 0; i < a.steps.size(); ++i) {
        EXPECT_EQ(a.steps[i].parts, b.steps[i].parts);
        EXPECT_EQ(a.steps[i].motion, b.steps[i].motion);
    }
    // A fresh planner over a fresh preprocessing gives the same sequence.
    const auto again = planExample(examples::generate("container"));
    const model::PlanResult c = again->plan();
    ASSERT_EQ(a.steps.size(), c.steps.size());
    for (std::size_t i = 0; i < a.steps.size(); ++i)
        EXPECT_EQ(a.steps[i].parts, c.steps[i].parts);
}

TEST(Planner, CanBeCancelled)
{
    const PlannedExample& e = container();
    gpu::TaskControl control;
    control.requestCancel();
    EXPECT_THROW(e.planner->plan({}, &control), gpu::Cancelled);
}

// The note on pairs that never separate names the parts by name, the first twelve pairs and
// then a count; the JSON carries it with the pairs as part lists.
TEST(SequenceJson, NotesNameThePartsByName)
{
    model::Assembly assembly;
    assembly.geometries.resize(1);  // empty: the JSON's bounding boxes need one
    for (int p = 0; p < 30; ++p) {
        model::Part part;
        part.name = QStringLiteral("link %1").arg(p);
        part.geometry = 0;
        assembly.parts.push_back(part);
    }
    model::PlannerNote note{model::NoteKind::InseparablePairs, "14 pair(s) …", {}, {}};
    for (std::uint32_t p = 0; p < 28; p += 2)
        note.pairs.push_back({{p}, {p + 1}});
    note.pairs.back().second.push_back(29);  // a fused unit: named "link 27 + link 29"
    const QString text = model::plannerNoteText(note, assembly);
    EXPECT_TRUE(text.startsWith(QStringLiteral("14 pair"))) << text.toStdString();
    EXPECT_TRUE(text.contains(QStringLiteral(": link 0 – link 1; link 2 – link 3;"))) << text.toStdString();
    EXPECT_TRUE(text.endsWith(QStringLiteral("link 22 – link 23 and 2 more"))) << text.toStdString();
    EXPECT_EQ(model::pairNames(note.pairs.back(), assembly), QStringLiteral("link 26 – link 27 + link 29"));

    model::PlanResult r;
    r.notes = {note, {model::NoteKind::Other, "an old note", {}, {}}};
    const QJsonArray notes = model::sequenceJson(assembly, r)[QStringLiteral("notes")].toArray();
    ASSERT_EQ(notes.size(), 2);
    EXPECT_EQ(notes[0].toObject()[QStringLiteral("text")].toString(), text);
    const QJsonArray pairs = notes[0].toObject()[QStringLiteral("pairs")].toArray();
    ASSERT_EQ(pairs.size(), 14);
    EXPECT_EQ(pairs[13].toArray(), (QJsonArray{QJsonArray{26}, QJsonArray{27, 29}}));
    EXPECT_EQ(notes[1].toObject()[QStringLiteral("kind")].toString(), QStringLiteral("other"));
    EXPECT_EQ(notes[1].toObject()[QStringLiteral("text")].toString(), QStringLiteral("an old note"));
}

// The project file keeps a plan's notes whole (kinds, parts, pairs); a plan saved before notes
// had kinds (its notes' texts and nothing after the peel rounds) reads with notes of text only.
TEST(PlanCodec, NotesKeepTheirPartsAndOlderPlansReadAsText)
{
    model::PlanResult plan;
    plan.notes = {{model::NoteKind::InseparablePairs, "2 pair(s)", {0, 1, 2, 3}, {{{0}, {1, 2}}, {{1, 2}, {3}}}},
                  {model::NoteKind::TargetIsBase, "target part 4", {4}, {}}};
    plan.peelRounds = 3;
    const std::vector<std::uint8_t> bytes = model::codec::encodePlan(plan);
    EXPECT_EQ(model::codec::decodePlan(bytes, 5).notes, plan.notes);

    // What the kinds and parts add at the end: per note its kind, parts and pairs.
    std::size_t added = 0;
    for (const model::PlannerNote& note : plan.notes) {
        added += 1 + 4 + 4 * note.parts.size() + 4;
        for (const model::InseparablePair& pair : note.pairs)
            added += 8 + 4 * (pair.first.size() + pair.second.size());
    }
    const std::vector<std::uint8_t> older(bytes.begin(), bytes.end() - std::ptrdiff_t(added));
    const model::PlanResult read = model::codec::decodePlan(older, 5);
    ASSERT_EQ(read.notes.size(), 2u);
    EXPECT_EQ(read.notes[0], (model::PlannerNote{model::NoteKind::Other, "2 pair(s)", {}, {}}));
    EXPECT_EQ(read.notes[1].text, "target part 4");
    EXPECT_EQ(read.peelRounds, 3);
    EXPECT_THROW(model::codec::decodePlan(bytes, 4), model::codec::CodecError);  // part 4 out of range
}

TEST(SequenceJson, FollowsTheContract)
{
    const PlannedExample& e = container();
    const model::PlanResult r = e.plan();
    const model::Assembly assembly = model::assemblyFromExample(e.example);
    const QJsonObject json = model::sequenceJson(assembly, r);
    EXPECT_EQ(json[QStringLiteral("format")].toString(), QStringLiteral("unbolt-sequence"));
    EXPECT_EQ(json[QStringLiteral("version")].toInt(), 1);
    EXPECT_EQ(json[QStringLiteral("units")].toString(), QStringLiteral("m"));
    const QJsonArray parts = json[QStringLiteral("parts")].toArray();
    ASSERT_EQ(parts.size(), qsizetype(assembly.parts.size()));
    EXPECT_EQ(parts[0].toObject()[QStringLiteral("name")].toString(), assembly.parts[0].name);
    EXPECT_EQ(parts[0].toObject()[QStringLiteral("bbox_max")].toArray().size(), 3);
    const QJsonArray steps = json[QStringLiteral("steps")].toArray();
    ASSERT_EQ(steps.size(), qsizetype(r.steps.size()));
    const QJsonObject motion = steps[0].toObject()[QStringLiteral("motion")].toObject();
    EXPECT_EQ(motion[QStringLiteral("kind")].toString(), QStringLiteral("translate"));
    EXPECT_EQ(motion[QStringLiteral("direction")].toArray().size(), 3);
    EXPECT_EQ(json[QStringLiteral("remaining")].toArray().size(), 1);
    EXPECT_TRUE(json[QStringLiteral("stuck")].toArray().isEmpty());
}

}  // namespace
}  // namespace unbolt::planner_tests
