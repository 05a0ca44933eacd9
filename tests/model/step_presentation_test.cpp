// The presentation of a sequence: the finite separation of motions to infinity, poses over a
// step, action-diagram groups and guides, exploded offsets, and the assembly order reversing
// steps and paths; on unit cubes stacked so every expected length can be worked out by hand.
#include "unbolt/model/step_presentation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace unbolt::model {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

gpu::BoundingBox box(Eigen::Vector3d min, Eigen::Vector3d max)
{
    return {std::move(min), std::move(max)};
}

// Unit cubes with their lower corners at `corners`.
Assembly cubes(const std::vector<Eigen::Vector3d>& corners)
{
    Assembly assembly;
    Geometry cube;
    for (int c = 0; c < 8; ++c)
        cube.mesh.vertices.emplace_back(c & 1, (c >> 1) & 1, (c >> 2) & 1);
    assembly.geometries.push_back(cube);
    for (const Eigen::Vector3d& corner : corners) {
        Part part;
        part.geometry = 0;
        part.transform.translation = corner;
        assembly.parts.push_back(part);
    }
    return assembly;
}

Motion straight(const Eigen::Vector3d& direction)
{
    return translationMotion(MotionSource::WorldAxis, 0, direction);
}

PlanStep stepOf(std::vector<std::uint32_t> parts, Motion motion, int parent = -1)
{
    PlanStep step;
    step.parts = std::move(parts);
    step.motion = std::move(motion);
    step.parent = parent;
    step.depth = parent < 0 ? 0 : 1;
    return step;
}

// Base, middle and top cube stacked along y; the top leaves upward, then the middle sideways.
struct Stack {
    Assembly assembly = cubes({{0, 0, 0}, {0, 1, 0}, {0, 2, 0}});
    PlanResult plan;
    double margin = 0;
    Stack()
    {
        plan.steps = {stepOf({2}, straight(Eigen::Vector3d::UnitY())), stepOf({1}, straight(Eigen::Vector3d::UnitX()))};
        plan.remaining = {0};
        margin = separationMargin(assembly);
    }
};

void expectNear(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected)
{
    EXPECT_NEAR((actual - expected).norm(), 0.0, 1e-9) << actual.transpose() << " vs " << expected.transpose();
}

TEST(SeparationDistance, MovesUntilTheBoxesAreApartByTheMargin)
{
    const gpu::BoundingBox unit = box({0, 0, 0}, {1, 1, 1});
    const std::vector<gpu::BoundingBox> same{unit};
    EXPECT_NEAR(separationDistance(unit, Eigen::Vector3d::UnitX(), same, 0.1), 1.1, 1e-12);
    EXPECT_NEAR(separationDistance(unit, -Eigen::Vector3d::UnitY(), same, 0.1), 1.1, 1e-12);
    // Diagonal: apart on x (or z) once s/√2 exceeds 1.1.
    const Eigen::Vector3d diagonal = Eigen::Vector3d(1, 0, 1).normalized();
    EXPECT_NEAR(separationDistance(unit, diagonal, same, 0.1), 1.1 * std::sqrt(2.0), 1e-12);
    // Already apart sideways: no motion is needed; behind the motion: neither.
    const std::vector<gpu::BoundingBox> aside{box({0, 3, 0}, {1, 4, 1}), box({-5, 0, 0}, {-4, 1, 1})};
    EXPECT_EQ(separationDistance(unit, Eigen::Vector3d::UnitX(), aside, 0.1), 0.0);
    // The farthest obstacle decides.
    const std::vector<gpu::BoundingBox> row{box({1, 0, 0}, {2, 1, 1}), box({2, 0, 0}, {5, 1, 1})};
    EXPECT_NEAR(separationDistance(unit, Eigen::Vector3d::UnitX(), row, 0.1), 5.1, 1e-12);
}

TEST(StepPresentation, MotionsToInfinityEndOnceTheUnitClearsWhatRemains)
{
    const Stack s;
    const StepPresentation presentation(s.assembly, s.plan, PresentationOrder::Disassembly);
    ASSERT_EQ(presentation.size(), 2u);
    EXPECT_NEAR(presentation.margin(), 0.05 * std::sqrt(11.0), 1e-12);
    // The top touches the middle: it rises by the margin. The middle then clears the base.
    expectNear(presentation.step(0).separated, Eigen::Vector3d(0, s.margin, 0));
    expectNear(presentation.step(1).separated, Eigen::Vector3d(1 + s.margin, 0, 0));
    ASSERT_EQ(presentation.step(1).path.size(), 2u);
    expectNear(presentation.step(1).path.front(), Eigen::Vector3d::Zero());
    EXPECT_NEAR(presentation.step(1).length(), 1 + s.margin, 1e-12);
    expectNear(presentation.step(1).anchor, Eigen::Vector3d(0.5, 1.5, 0.5));
    EXPECT_EQ(presentation.directionCount(), 2);
}

TEST(StepPresentation, CascadedPathsKeepTheirFiniteSegments)
{
    Stack s;
    Motion path;
    path.source = MotionSource::Path;
    path.segments = {{Eigen::Vector3d::UnitZ(), 0.25}, {Eigen::Vector3d::UnitX(), kInfinity}};
    s.plan.steps[1].motion = path;
    const StepPresentation presentation(s.assembly, s.plan, PresentationOrder::Disassembly);
    const PresentedStep& step = presentation.step(1);
    ASSERT_EQ(step.path.size(), 3u);
    expectNear(step.path[1], Eigen::Vector3d(0, 0, 0.25));
    expectNear(step.path[2], Eigen::Vector3d(1 + s.margin, 0, 0.25));
    // Halfway by arc length lies on the second segment.
    const double half = 0.5 * (0.25 + 1 + s.margin);
    expectNear(step.offsetAt(0.5), Eigen::Vector3d(half - 0.25, 0, 0.25));
    // Exploding follows the bend: a tenth of the way out is still on the first segment.
    const double tenth = 0.1 * (0.25 + 1 + s.margin);
    expectNear(presentation.explodedOffsets(0.1)[1], Eigen::Vector3d(0, 0, tenth));
    expectNear(presentation.explodedOffsets(1.0)[1], step.separated);
}

TEST(StepPresentation, PosesShowWhatIsPresentAndTheMovingUnitOnItsPath)
{
    const Stack s;
    const StepPresentation presentation(s.assembly, s.plan, PresentationOrder::Disassembly);
    const std::vector<PartPose> poses = presentation.posesAt(1, 0.5);
    ASSERT_EQ(poses.size(), 3u);
    EXPECT_TRUE(poses[0].present);
    expectNear(poses[0].offset, Eigen::Vector3d::Zero());
    EXPECT_TRUE(poses[1].present);
    expectNear(poses[1].offset, Eigen::Vector3d(0.5 * (1 + s.margin), 0, 0));
    EXPECT_FALSE(poses[2].present);  // removed by the first step
    EXPECT_EQ(presentation.stepMoving(1), 1u);
    EXPECT_EQ(presentation.stepMoving(0), std::nullopt);
}

TEST(StepPresentation, AssemblyOrderReversesTheStepsAndEveryPath)
{
    const Stack s;
    const StepPresentation disassembly(s.assembly, s.plan, PresentationOrder::Disassembly);
    const StepPresentation assembly(s.assembly, s.plan, PresentationOrder::Assembly);
    ASSERT_EQ(assembly.size(), 2u);
    EXPECT_EQ(assembly.step(0).planStep, 1u);
    EXPECT_EQ(assembly.step(1).planStep, 0u);
    EXPECT_EQ(assembly.stepOfPlanStep(0), 1u);
    // The middle comes in from where disassembly took it, and ends assembled.
    expectNear(assembly.step(0).path.front(), disassembly.step(1).separated);
    expectNear(assembly.step(0).path.back(), Eigen::Vector3d::Zero());
    expectNear(assembly.step(0).separated, disassembly.step(1).separated);
    expectNear(assembly.step(0).offsetAt(0.0), disassembly.step(1).offsetAt(1.0));
    expectNear(assembly.step(0).offsetAt(0.25), disassembly.step(1).offsetAt(0.75));
    // Assembling the middle, the top is not there yet; at the start the middle is far out.
    const std::vector<PartPose> start = assembly.posesAt(0, 0.0);
    EXPECT_TRUE(start[0].present);
    EXPECT_FALSE(start[2].present);
    expectNear(start[1].offset, disassembly.step(1).separated);
    expectNear(assembly.posesAt(0, 1.0)[1].offset, Eigen::Vector3d::Zero());
    // Guides point the other way: toward the assembled pose.
    const std::vector<PresentationGuide> in = assembly.groupGuides(0, 1);
    const std::vector<PresentationGuide> out = disassembly.groupGuides(1, 1);
    ASSERT_EQ(in.size(), 1u);
    ASSERT_EQ(out.size(), 1u);
    expectNear(in[0].points.front(), out[0].points.back());
    expectNear(in[0].points.back(), out[0].points.front());
    expectNear(out[0].points.front(), Eigen::Vector3d(0.5, 1.5, 0.5));
}

TEST(StepPresentation, GroupsOffsetTheirPartsOverWhatWasPresentWhenTheyStarted)
{
    const Stack s;
    for (const PresentationOrder order : {PresentationOrder::Disassembly, PresentationOrder::Assembly}) {
        const StepPresentation presentation(s.assembly, s.plan, order);
        const std::vector<PartPose> poses = presentation.groupPoses(0, 2);
        for (const PartPose& pose : poses)
            EXPECT_TRUE(pose.present);
        expectNear(poses[0].offset, Eigen::Vector3d::Zero());
        expectNear(poses[1].offset, Eigen::Vector3d(1 + s.margin, 0, 0));
        expectNear(poses[2].offset, Eigen::Vector3d(0, s.margin, 0));
        EXPECT_EQ(presentation.groupParts(0, 2), (std::vector<std::uint32_t>{1, 2}));
        EXPECT_EQ(presentation.groupGuides(0, 2).size(), 2u);
    }
}

TEST(StepPresentation, ExplodedUnitsClearTheExplodedUnitsRemovedAfterThem)
{
    // Four cubes in a column, the top three lifted one after another.
    const Assembly assembly = cubes({{0, 0, 0}, {0, 1, 0}, {0, 2, 0}, {0, 3, 0}});
    PlanResult plan;
    for (std::uint32_t p : {3u, 2u, 1u})
        plan.steps.push_back(stepOf({p}, straight(Eigen::Vector3d::UnitY())));
    const StepPresentation presentation(assembly, plan, PresentationOrder::Disassembly);
    const std::vector<Eigen::Vector3d> offsets = presentation.explodedOffsets(1.0);
    expectNear(offsets[0], Eigen::Vector3d::Zero());
    for (std::uint32_t p = 1; p < 3; ++p) {
        // Each lifted cube sits above the one lifted after it, apart from it.
        const double gap = (p + 1 + offsets[p + 1].y()) - (p + 1 + offsets[p].y());
        EXPECT_GT(gap, 0.0) << p;
        EXPECT_GT(offsets[p + 1].y(), offsets[p].y());
    }
    // Collapsing scales every offset.
    expectNear(presentation.explodedOffsets(0.5)[3], 0.5 * offsets[3]);
    expectNear(presentation.explodedOffsets(0.0)[3], Eigen::Vector3d::Zero());
    EXPECT_EQ(presentation.directionCount(), 1);
    EXPECT_FALSE(presentation.step(0).small);  // a quarter of the column is not small
}

TEST(StepPresentation, UnitsFarSmallerThanTheAssemblyAreSmall)
{
    Assembly assembly = cubes({{0, 0, 0}, {1, 0, 0}});
    assembly.parts[0].transform.rotation *= 10.0;  // not rigid, but only its box matters here
    PlanResult plan;
    plan.steps = {stepOf({1}, straight(Eigen::Vector3d::UnitY()))};
    EXPECT_TRUE(StepPresentation(assembly, plan, PresentationOrder::Disassembly).step(0).small);
}

TEST(StepPresentation, SubAssembliesAreTakenApartOnTheirOwn)
{
    // Parts 1 and 2 leave together sideways, then the sub-assembly is taken apart: 2 lifts off 1.
    const Assembly assembly = cubes({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
    PlanResult plan;
    plan.steps = {stepOf({1, 2}, straight(Eigen::Vector3d::UnitX())),
                  stepOf({2}, straight(Eigen::Vector3d::UnitY()), 0)};
    const StepPresentation presentation(assembly, plan, PresentationOrder::Disassembly);
    const double margin = presentation.margin();
    expectNear(presentation.step(0).separated, Eigen::Vector3d(margin, 0, 0));
    // Only part 1 remains in the sub-assembly: 2 rises by the margin above it.
    expectNear(presentation.step(1).separated, Eigen::Vector3d(0, margin, 0));
    const std::vector<PartPose> poses = presentation.posesAt(1, 0.0);
    EXPECT_FALSE(poses[0].present);
    EXPECT_TRUE(poses[1].present);
    EXPECT_TRUE(poses[2].present);
    EXPECT_EQ(presentation.stepMoving(2), 1u);
    EXPECT_EQ(presentation.stepMoving(1), 0u);
    // In one group, part 2 is moved with its sub-assembly, then on its own; its guide starts
    // where the sub-assembly went.
    const std::vector<PartPose> group = presentation.groupPoses(0, 2);
    expectNear(group[2].offset, Eigen::Vector3d(margin, margin, 0));
    const std::vector<PresentationGuide> guides = presentation.groupGuides(0, 2);
    expectNear(guides[1].points.front(), Eigen::Vector3d(1.5 + margin, 1.5, 0.5));
    // Exploded: the sub-assembly's offset carries its members.
    const std::vector<Eigen::Vector3d> exploded = presentation.explodedOffsets(1.0);
    EXPECT_NEAR(exploded[2].x(), exploded[1].x(), 1e-12);
    EXPECT_GT(exploded[2].y(), exploded[1].y());
    EXPECT_GT(exploded[1].x(), 0.0);
    const StepPresentation assembled(assembly, plan, PresentationOrder::Assembly);
    EXPECT_EQ(assembled.step(0).parent, 1u);  // built first, then put in with its sub-assembly
}

}  // namespace
}  // namespace unbolt::model
