// Split stack (paper §4.3) on the generated studs and tower: the partitions are the storeys
// or layers between the separators and those below and above them, as the parts' names say
// where the generator put them; the separators stay single parts.
#include "example_contacts.h"

#include "unbolt/model/constraint_commands.h"
#include "unbolt/model/project.h"
#include "unbolt/model/split_stack.h"

#include <QRegularExpression>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

namespace unbolt::model {
namespace {

using test::exampleWithContacts;

// Where the generator put a part, from its name: 0 below, 1 between, 2 above, −1 separator.
using Placement = std::function<int(const QString& name)>;

// The level number of names such as "brick.L3.c0.r1" or "column.base.L2.5".
int levelOf(const QString& name)
{
    static const QRegularExpression level(QStringLiteral("\\.L(\\d+)\\."));
    const QRegularExpressionMatch m = level.match(name);
    return m.hasMatch() ? m.captured(1).toInt() : -1;
}

void expectSlots(const Assembly& assembly, const SplitStack& stack, const Placement& placement)
{
    ASSERT_EQ(stack.sections.size(), 3u);
    std::array<std::vector<std::uint32_t>, 3> expected;
    std::vector<std::uint32_t> separators;
    for (std::uint32_t p = 0; p < assembly.parts.size(); ++p) {
        const int where = placement(assembly.parts[p].name);
        (where < 0 ? separators : expected[std::size_t(where)]).push_back(p);
    }
    for (std::size_t k = 0; k < 3; ++k)
        EXPECT_EQ(stack.sections[k].parts, expected[k]) << "section " << k;
    EXPECT_TRUE(stack.unassigned.empty());
    std::vector<std::uint32_t> layers;
    for (const std::vector<std::uint32_t>& layer : stack.layers)
        layers.insert(layers.end(), layer.begin(), layer.end());
    std::sort(layers.begin(), layers.end());
    EXPECT_EQ(layers, separators);
    EXPECT_LT(stack.sections[0].to, stack.sections[1].to);
}

std::vector<std::uint32_t> partsWhere(const Assembly& assembly, const std::function<bool(const QString&)>& chosen)
{
    std::vector<std::uint32_t> parts;
    for (std::uint32_t p = 0; p < assembly.parts.size(); ++p)
        if (chosen(assembly.parts[p].name))
            parts.push_back(p);
    return parts;
}

TEST(SplitStack, StudsColumnSplitsAtTwoBricks)
{
    const auto studs = exampleWithContacts("studs", {{"columns", 1}, {"rows", 1}, {"layers", 8}}, true);
    const auto brick = [&](int l) { return test::partNamed(studs.assembly, QStringLiteral("brick.L%1.c0.r0").arg(l)); };
    const SplitStack stack = splitStack(studs.assembly, studs.contacts, std::vector<std::uint32_t>{brick(5), brick(2)});
    expectSlots(studs.assembly, stack, [](const QString& name) {
        const int l = levelOf(name);
        return l == 2 || l == 5 ? -1 : l < 2 ? 0 : l < 5 ? 1 : 2;  // the base plate has no level: below
    });
    // The axis runs up through both separators, whatever order they were given in.
    EXPECT_GT(stack.axis.dot(studs.assembly.up), 0.8);  // slanted by the running bond
    ASSERT_EQ(stack.layers.size(), 2u);
    EXPECT_EQ(stack.layers[0], std::vector<std::uint32_t>{brick(2)});
    // Three partitions; the separators stay single parts.
    const std::vector<Partition> partitions = stack.partitions(QStringLiteral("Stack"));
    ASSERT_EQ(partitions.size(), 3u);
    EXPECT_EQ(partitions[0].name, QStringLiteral("Stack 1"));
}

TEST(SplitStack, StudsTwoRowsFitTheAxisThroughFourSeparators)
{
    const auto studs = exampleWithContacts("studs", {{"columns", 1}, {"rows", 2}, {"layers", 8}}, true);
    const std::vector<std::uint32_t> separators =
        partsWhere(studs.assembly, [](const QString& name) { return levelOf(name) == 2 || levelOf(name) == 5; });
    ASSERT_EQ(separators.size(), 4u);
    const SplitStack stack = splitStack(studs.assembly, studs.contacts, separators);
    EXPECT_EQ(stack.layers.size(), 4u);  // bricks side by side do not touch: four layers, two heights
    ASSERT_EQ(stack.sections.size(), 5u);
    // Between the two bricks of one height nothing lies: the sections there are empty.
    std::array<std::vector<std::uint32_t>, 3> expected;
    for (std::uint32_t p = 0; p < studs.assembly.parts.size(); ++p) {
        const int l = levelOf(studs.assembly.parts[p].name);
        if (l != 2 && l != 5)
            expected[l < 2 ? 0 : l < 5 ? 1 : 2].push_back(p);
    }
    EXPECT_EQ(stack.sections[0].parts, expected[0]);
    EXPECT_TRUE(stack.sections[1].parts.empty());
    EXPECT_EQ(stack.sections[2].parts, expected[1]);
    EXPECT_TRUE(stack.sections[3].parts.empty());
    EXPECT_EQ(stack.sections[4].parts, expected[2]);
    EXPECT_EQ(stack.partitions(QStringLiteral("Stack")).size(), 3u);
}

TEST(SplitStack, TowerSplitsAtTwoFloorRings)
{
    const auto tower = exampleWithContacts("tower", {{"levels", 4}, {"bays", 8}}, false);
    const auto isFloor = [](const QString& name, int k) {
        return name.startsWith(QStringLiteral("floor.L%1.").arg(k));
    };
    const std::vector<std::uint32_t> separators =
        partsWhere(tower.assembly, [&](const QString& name) { return isFloor(name, 1) || isFloor(name, 3); });
    ASSERT_EQ(separators.size(), 16u);
    const SplitStack stack = splitStack(tower.assembly, tower.contacts, separators);
    EXPECT_EQ(stack.layers.size(), 2u);  // each ring of touching floor segments is one layer
    expectSlots(tower.assembly, stack, [&](const QString& name) {
        if (isFloor(name, 1) || isFloor(name, 3))
            return -1;
        if (name == QLatin1String("ground"))
            return 0;
        if (name.startsWith(QLatin1String("roof.")))
            return 2;
        const int k = levelOf(name);
        if (name.startsWith(QLatin1String("floor.")))
            return k < 1 ? 0 : k < 3 ? 1 : 2;
        return k < 1 ? 0 : k < 3 ? 1 : 2;  // a storey's parts and the lamps on its floor
    });
    // The stacking axis is the leaning tower's own axis: tilted from the vertical.
    const double tilt = std::acos(stack.axis.dot(tower.assembly.up)) * 180 / M_PI;
    EXPECT_NEAR(tilt, 3.97, 0.01);

    // As one undoable edit on a project.
    Project project;
    ProjectData data;
    data.assembly = tower.assembly;
    project.reset(data);
    const ProjectData before = project.data();
    project.undoStack()->push(new SplitStackCommand(&project, stack.partitions(QStringLiteral("Stack"))));
    EXPECT_EQ(project.data().partitions.size(), 3u);
    project.undoStack()->undo();
    EXPECT_TRUE(sameProject(project.data(), before));
}

TEST(SplitStack, ComponentsReachingAcrossALayerStayUnfused)
{
    // Two bricks per layer: separating at one of each pair leaves the other to tie the layers
    // below and above together, so nothing lies wholly between the separators.
    const auto studs = exampleWithContacts("studs", {{"columns", 2}, {"rows", 1}, {"layers", 8}}, false);
    const std::vector<std::uint32_t> separators{test::partNamed(studs.assembly, QStringLiteral("brick.L2.c0.r0")),
                                                test::partNamed(studs.assembly, QStringLiteral("brick.L5.c0.r0"))};
    const SplitStack stack = splitStack(studs.assembly, studs.contacts, separators);
    std::vector<std::uint32_t> others;
    for (std::uint32_t p = 0; p < studs.assembly.parts.size(); ++p)
        if (p != separators[0] && p != separators[1])
            others.push_back(p);
    EXPECT_EQ(stack.unassigned, others);
    EXPECT_TRUE(stack.partitions(QStringLiteral("Stack")).empty());
}

TEST(SplitStack, NeedsSeparatorsAtTwoPlaces)
{
    const auto studs = exampleWithContacts("studs", {{"columns", 1}, {"rows", 1}, {"layers", 4}}, false);
    const std::uint32_t b1 = test::partNamed(studs.assembly, QStringLiteral("brick.L1.c0.r0"));
    const std::uint32_t b2 = test::partNamed(studs.assembly, QStringLiteral("brick.L2.c0.r0"));
    EXPECT_THROW(splitStack(studs.assembly, studs.contacts, std::vector<std::uint32_t>{b1}), SplitStackError);
    // Two touching bricks are one layer.
    EXPECT_THROW(splitStack(studs.assembly, studs.contacts, std::vector<std::uint32_t>{b1, b2}), SplitStackError);
    EXPECT_THROW(splitStack(studs.assembly, studs.contacts, std::vector<std::uint32_t>{b1, 999}), SplitStackError);
}

}  // namespace
}  // namespace unbolt::model
