// The questions of the editor's constraint tools (motion_inspection.h) on the preprocessed
// container: which unit a selection is, which parts are present when the plan comes to a
// unit, and that every candidate's blockers are what the planner's motions say of it.
#include "project_fixtures.h"

#include "unbolt/model/motion_inspection.h"
#include "unbolt/model/planning_context.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace unbolt::model {
namespace {

using test::preprocessedContainer;

TEST(MotionInspection, SelectedUnitIsOnePartOrExactlyAPartition)
{
    ProjectData data = preprocessedContainer();
    data.partitions.push_back({QStringLiteral("lid"), {1, 2}});
    EXPECT_EQ(selectedUnit(data, std::vector<std::uint32_t>{3}), (std::vector<std::uint32_t>{3}));
    EXPECT_EQ(selectedUnit(data, std::vector<std::uint32_t>{2, 1, 2}), (std::vector<std::uint32_t>{1, 2}));
    EXPECT_TRUE(selectedUnit(data, std::vector<std::uint32_t>{1, 3}).empty());
    EXPECT_TRUE(selectedUnit(data, std::vector<std::uint32_t>{}).empty());
    EXPECT_TRUE(selectedUnit(data, std::vector<std::uint32_t>{9999}).empty());
    data.partitions.front().enabled = false;  // switched off: no unit the planner moves
    EXPECT_TRUE(selectedUnit(data, std::vector<std::uint32_t>{1, 2}).empty());
}

TEST(MotionInspection, PresentWhenRemovedLeavesOutEarlierSteps)
{
    ProjectData data = preprocessedContainer();
    const auto n = data.assembly.parts.size();
    EXPECT_EQ(presentWhenRemoved(data, std::vector<std::uint32_t>{0}), std::vector<char>(n, 1));
    PlanResult plan;
    plan.steps.push_back({{3}, translationMotion(MotionSource::Broad, 0, Eigen::Vector3d::UnitY()), {}, -1, 0});
    plan.steps.push_back({{1, 2}, translationMotion(MotionSource::Broad, 0, Eigen::Vector3d::UnitY()), {}, -1, 0});
    data.sequence = plan;
    std::vector<char> expected(n, 1);
    EXPECT_EQ(presentWhenRemoved(data, std::vector<std::uint32_t>{3}), expected);
    expected[3] = 0;
    EXPECT_EQ(presentWhenRemoved(data, std::vector<std::uint32_t>{2}), expected);
    expected[1] = expected[2] = 0;  // a unit no step moves: asked about what remains
    EXPECT_EQ(presentWhenRemoved(data, std::vector<std::uint32_t>{0}), expected);
}

TEST(MotionInspection, CandidatesCarryThePlannersBlockers)
{
    const ProjectData& data = preprocessedContainer();
    const MotionInspector inspector(data);
    EXPECT_EQ(inspector.blockingRevision(), data.blockingRevision);
    const PlanningContext context(data.assembly, *data.blocking);
    bool sawFree = false, sawBlocked = false;
    for (std::uint32_t part = 0; part < data.assembly.parts.size(); ++part) {
        const std::vector<std::uint32_t> unit{part};
        const UnitInspection inspection = inspector.inspect(data, unit);
        EXPECT_EQ(inspection.unit, unit);
        EXPECT_GT(inspection.radius, 0.0);
        ASSERT_FALSE(inspection.candidates.empty());
        for (const CandidateMotion& candidate : inspection.candidates) {
            EXPECT_EQ(candidate.blockers, context.motions().blockers(unit, candidate.motion, inspection.present));
            EXPECT_EQ(candidate.blockers, inspector.blockers(unit, candidate.motion, inspection.present));
            EXPECT_FALSE(std::binary_search(candidate.blockers.begin(), candidate.blockers.end(), part));
            (candidate.feasible() ? sawFree : sawBlocked) = true;
        }
    }
    EXPECT_TRUE(sawFree);
    EXPECT_TRUE(sawBlocked);
}

TEST(MotionInspection, PathCollisionsAreTestedSegmentBySegment)
{
    const ProjectData& data = preprocessedContainer();
    const MotionInspector inspector(data);
    const std::vector<char> all(data.assembly.parts.size(), 1);
    // A part blocked along a world axis runs into a part on a path that way, in one segment
    // or the other; a path never reports the moving part itself.
    bool checked = false;
    for (std::uint32_t part = 0; part < data.assembly.parts.size() && !checked; ++part) {
        const std::vector<std::uint32_t> unit{part};
        for (const CandidateMotion& c : inspector.inspect(data, unit).candidates) {
            if (c.motion.source != MotionSource::WorldAxis || c.feasible())
                continue;
            const Eigen::Vector3d d = c.motion.segments.front().direction;
            const std::vector<gpu::PathSegment> path{{d, 0.5 * inspector.inspect(data, unit).radius},
                                                     {d, std::numeric_limits<double>::infinity()}};
            const auto hits = inspector.pathCollisions(unit, path, all);
            ASSERT_EQ(hits.size(), 2u);
            std::vector<std::uint32_t> both = hits[0];
            both.insert(both.end(), hits[1].begin(), hits[1].end());
            std::sort(both.begin(), both.end());
            both.erase(std::unique(both.begin(), both.end()), both.end());
            EXPECT_FALSE(both.empty());
            EXPECT_FALSE(std::binary_search(both.begin(), both.end(), part));
            // The planner's own test of the same path finds the same parts.
            EXPECT_EQ(inspector.blockers(unit, customPath(path), all), both);
            checked = true;
            break;
        }
    }
    EXPECT_TRUE(checked);
    const Motion typed = customTranslation(Eigen::Vector3d(0, 3, 0));
    EXPECT_EQ(typed.source, MotionSource::Path);
    EXPECT_TRUE(typed.isTranslation());
    EXPECT_DOUBLE_EQ(typed.segments.front().direction.norm(), 1.0);
}

}  // namespace
}  // namespace unbolt::model
