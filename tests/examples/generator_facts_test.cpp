// The documented facts of each generator, checked by construction: parameter validation, the
// tower's size, floating removals through the contact graph, and swept-motion probes (a part moved
// in small steps must or must not run into others) for blocking, dual moves and interlocking.
#include "example_cases.h"
#include "geometry_checks.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <deque>
#include <random>
#include <set>

namespace unbolt::examples::test {
namespace {

const Assembly& byLabel(const std::string& label)
{
    for (const auto& c : exampleCases())
        if (c.label == label)
            return assemblyOf(c);
    throw std::logic_error("no such case");
}

int partNamed(const Assembly& a, const std::string& name)
{
    for (std::size_t i = 0; i < a.parts.size(); ++i)
        if (a.parts[i].name == name)
            return int(i);
    return -1;
}

std::string numberedName(const std::string& stem, int n)
{
    char digits[16];
    std::snprintf(digits, sizeof digits, "%03d", n);
    return stem + "." + digits;
}

std::size_t triangleCount(const Assembly& a)
{
    std::size_t n = 0;
    for (const auto& part : a.parts)
        n += a.meshes[std::size_t(part.mesh)].triangles.size();
    return n;
}

// Moves `mover` along the polyline `path` (offsets from its start, first point 0) in steps of at
// most `step`; returns the parts it runs into at the first colliding step (empty: free).
std::set<int> firstBlockers(const Assembly& a, const std::vector<PlacedPart>& placed, int mover,
                            const std::vector<Eigen::Vector3d>& path, double step, const std::set<int>& absent)
{
    const double tolerance = 1e-9 * modelDiagonal(a);
    for (std::size_t leg = 0; leg + 1 < path.size(); ++leg) {
        const Eigen::Vector3d from = path[leg], to = path[leg + 1];
        const int steps = std::max(1, int(std::ceil((to - from).norm() / step)));
        for (int s = 1; s <= steps; ++s) {
            const PlacedPart m = moved(placed[std::size_t(mover)], from + (to - from) * (double(s) / steps));
            std::set<int> hit;
            for (int j = 0; j < int(placed.size()); ++j)
                if (j != mover && !absent.count(j) && interpenetrate(m, placed[std::size_t(j)], tolerance))
                    hit.insert(j);
            if (!hit.empty())
                return hit;
        }
    }
    return {};
}

std::vector<Eigen::Vector3d> probeDirections(int randomCount)
{
    std::vector<Eigen::Vector3d> dirs;
    for (int x = -1; x <= 1; ++x)
        for (int y = -1; y <= 1; ++y)
            for (int z = -1; z <= 1; ++z)
                if (x || y || z)
                    dirs.push_back(Eigen::Vector3d(x, y, z).normalized());
    std::mt19937 random(12345);
    std::normal_distribution<double> gauss;
    for (int i = 0; i < randomCount; ++i)
        dirs.push_back(Eigen::Vector3d(gauss(random), gauss(random), gauss(random)).normalized());
    return dirs;
}

TEST(GeneratorSpecs, ListEveryKindInOrderWithValidDefaults)
{
    const std::vector<std::string> kinds{"container", "press",  "valve",  "wall",     "studs",
                                         "tower",     "engine", "radial", "interlock"};
    const auto& specs = generatorSpecs();
    ASSERT_EQ(specs.size(), kinds.size());
    for (std::size_t i = 0; i < kinds.size(); ++i) {
        EXPECT_EQ(specs[i].kind, kinds[i]);
        EXPECT_FALSE(specs[i].description.empty());
        EXPECT_FALSE(specs[i].parameters.empty());
        for (const auto& p : specs[i].parameters) {
            EXPECT_LE(p.minValue, p.defaultValue) << p.name;
            EXPECT_LE(p.defaultValue, p.maxValue) << p.name;
            EXPECT_FALSE(p.description.empty()) << p.name;
        }
    }
}

TEST(GeneratorSpecs, RejectUnknownKindsParametersAndBadValues)
{
    EXPECT_THROW(generate("teapot"), GeneratorError);
    EXPECT_THROW(generate("studs", {{"colour", 1}}), GeneratorError);
    EXPECT_THROW(generate("studs", {{"layers", 0}}), GeneratorError);
    EXPECT_THROW(generate("studs", {{"layers", 1e6}}), GeneratorError);
    EXPECT_THROW(generate("studs", {{"layers", 2.5}}), GeneratorError);
    EXPECT_THROW(generate("tower", {{"tilt", -1}}), GeneratorError);
    EXPECT_THROW(generate("tower", {{"tilt", std::nan("")}}), GeneratorError);
    EXPECT_THROW(generate("interlock", {{"links", 1}}), GeneratorError);
    EXPECT_NO_THROW(generate("tower", {{"levels", 1}, {"bays", 8}, {"tilt", 0.5}}));
    EXPECT_NO_THROW(generate("studs", {{"columns", 1}, {"rows", 1}, {"layers", 1}}));
}

TEST(TowerFacts, DocumentedSettingHas4193PartsAndAboutHalfAMillionTriangles)
{
    const Assembly& a = byLabel("tower_4193");
    EXPECT_EQ(a.facts.partCount, 4193);
    EXPECT_EQ(int(a.parts.size()), 4193);
    const std::size_t triangles = triangleCount(a);
    EXPECT_GE(triangles, 450000u);
    EXPECT_LE(triangles, 550000u);
    EXPECT_EQ(a.facts.interlockingPairs.size(), 320u);
    EXPECT_GE(a.facts.recurringGroups.size(), 900u);
    EXPECT_LT(a.facts.uniqueMeshCount, 20);
    // The lean puts every part off the world axes.
    for (const auto& part : a.parts) {
        const Eigen::Vector3d up = part.rotation * Eigen::Vector3d::UnitY();
        EXPECT_GT(std::acos(std::min(1.0, up.y())), 3.0 * 3.14159265358979 / 180) << part.name;
    }
    const std::set<std::array<int, 2>> contacts(a.facts.contacts.begin(), a.facts.contacts.end());
    for (const auto& pair : a.facts.interlockingPairs)
        EXPECT_TRUE(contacts.count(pair));
}

TEST(TowerFacts, PartCountFollowsTheFormula)
{
    for (const auto& [levels, bays] : {std::pair{1, 8}, std::pair{3, 12}}) {
        const Assembly a = generate("tower", {{"levels", levels}, {"bays", bays}});
        EXPECT_EQ(a.facts.partCount, 1 + bays * (13 * levels + 1));
    }
}

TEST(InterlockFacts, NoTranslationSeparatesTheLinks)
{
    const Assembly& a = byLabel("interlock_default");
    ASSERT_EQ(a.facts.interlockingPairs.size(), 1u);
    const auto placed = placeParts(a);
    const double reach = 2 * modelDiagonal(a), step = 0.002;
    for (const auto& d : probeDirections(200)) {
        const auto hit = firstBlockers(a, placed, 1, {Eigen::Vector3d::Zero(), reach * d}, step, {});
        EXPECT_EQ(hit, std::set<int>{0}) << "link 2 escapes along " << d.transpose();
    }
    const Assembly& chain = byLabel("interlock_chain");
    EXPECT_EQ(chain.facts.interlockingPairs.size(), 4u);
    EXPECT_EQ(chain.facts.contacts.size(), 4u);
}

TEST(ContainerFacts, InnerBlockIsLocallyFreeUpButTheLidBlocks)
{
    for (const std::string label : {"container_default", "container_size2"}) {
        const Assembly& a = byLabel(label);
        ASSERT_EQ(a.facts.locallyFreeGloballyBlocked.size(), 1u);
        const auto& fact = a.facts.locallyFreeGloballyBlocked[0];
        const auto placed = placeParts(a);
        const double diag = modelDiagonal(a);
        // A short move slides along the touching wall and leaves the bottom: locally free.
        EXPECT_TRUE(firstBlockers(a, placed, fact.part, {Eigen::Vector3d::Zero(), 0.01 * diag * fact.direction},
                                  0.001 * diag, {})
                        .empty());
        const auto hit =
            firstBlockers(a, placed, fact.part, {Eigen::Vector3d::Zero(), diag * fact.direction}, 0.002 * diag, {});
        EXPECT_EQ(hit, std::set<int>(fact.globalBlockers.begin(), fact.globalBlockers.end()));
        // Without the lid it comes out.
        std::set<int> absent(fact.globalBlockers.begin(), fact.globalBlockers.end());
        EXPECT_TRUE(
            firstBlockers(a, placed, fact.part, {Eigen::Vector3d::Zero(), diag * fact.direction}, 0.002 * diag, absent)
                .empty());
    }
}

TEST(ValveFacts, PocketNutsNeedADualMoveOnceTheBoltIsOut)
{
    for (const std::string label : {"valve_default", "valve_two_pockets"}) {
        const Assembly& a = byLabel(label);
        const auto placed = placeParts(a);
        const double reach = 0.3, step = 0.0005;
        const std::set<int> dual(a.facts.needsDualMove.begin(), a.facts.needsDualMove.end());
        EXPECT_EQ(dual.size(), label == "valve_default" ? 4u : 2u);
        for (int n = 1; n <= 4; ++n) {
            const bool pocketed = partNamed(a, numberedName("nut.pocket", n)) >= 0;
            const int nut = partNamed(a, numberedName(pocketed ? "nut.pocket" : "nut.recess", n));
            const int bolt = partNamed(a, numberedName("bolt.bonnet", n));
            ASSERT_GE(nut, 0);
            ASSERT_GE(bolt, 0);
            EXPECT_EQ(dual.count(nut), pocketed ? 1u : 0u);
            // The bolt itself leaves straight up its axis.
            EXPECT_TRUE(
                firstBlockers(a, placed, bolt, {Eigen::Vector3d::Zero(), Eigen::Vector3d(0, reach, 0)}, 0.002, {})
                    .empty());
            const Eigen::Matrix3d& r = a.parts[std::size_t(nut)].rotation;
            const Eigen::Vector3d down = -(r * Eigen::Vector3d::UnitY()), out = r * Eigen::Vector3d::UnitX();
            const std::set<int> absent{bolt};
            if (pocketed) {
                for (const auto& d : probeDirections(60))
                    EXPECT_FALSE(
                        firstBlockers(a, placed, nut, {Eigen::Vector3d::Zero(), reach * d}, step, absent).empty())
                        << a.parts[std::size_t(nut)].name << " escapes straight along " << d.transpose();
                for (const double drop : {0.0035, 0.004, 0.0045}) {
                    const std::vector<Eigen::Vector3d> l{Eigen::Vector3d::Zero(), drop * down,
                                                         drop * down + reach * out};
                    EXPECT_TRUE(firstBlockers(a, placed, nut, l, step, absent).empty())
                        << a.parts[std::size_t(nut)].name;
                }
                // Too short a drop meets the lip, too long a drop the floor.
                EXPECT_FALSE(firstBlockers(a, placed, nut,
                                           {Eigen::Vector3d::Zero(), 0.002 * down, 0.002 * down + reach * out}, step,
                                           absent)
                                 .empty());
                EXPECT_FALSE(
                    firstBlockers(a, placed, nut, {Eigen::Vector3d::Zero(), 0.006 * down}, step, absent).empty());
            } else {
                EXPECT_TRUE(
                    firstBlockers(a, placed, nut, {Eigen::Vector3d::Zero(), reach * out}, step, absent).empty());
            }
        }
    }
}

TEST(StudsFacts, AStudLockedBrickOnlyComesOutUpward)
{
    const Assembly& a = byLabel("studs_small");
    const auto placed = placeParts(a);
    const int top = partNamed(a, "brick.L2.c0.r0");
    ASSERT_GE(top, 0);
    const double reach = modelDiagonal(a), step = 0.0005;
    EXPECT_TRUE(
        firstBlockers(a, placed, top, {Eigen::Vector3d::Zero(), Eigen::Vector3d(0, reach, 0)}, step, {}).empty());
    for (const Eigen::Vector3d& d :
         {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(-1, 0, 0), Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, 0, -1),
          Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(1, 1, 0).normalized()})
        EXPECT_FALSE(firstBlockers(a, placed, top, {Eigen::Vector3d::Zero(), reach * d}, step, {}).empty())
            << d.transpose();
}

TEST(WallFacts, FloatingRemovalsDisconnectExactlyTheDocumentedParts)
{
    for (const std::string label : {"wall_default", "wall_wide"}) {
        const Assembly& a = byLabel(label);
        ASSERT_FALSE(a.facts.floatingRemovals.empty());
        std::vector<std::vector<int>> adjacent(a.parts.size());
        for (const auto& c : a.facts.contacts) {
            adjacent[std::size_t(c[0])].push_back(c[1]);
            adjacent[std::size_t(c[1])].push_back(c[0]);
        }
        for (const auto& removal : a.facts.floatingRemovals) {
            std::vector<bool> gone(a.parts.size(), false), reached(a.parts.size(), false);
            for (const int i : removal.removed)
                gone[std::size_t(i)] = true;
            std::deque<int> queue{a.facts.basePart};
            reached[std::size_t(a.facts.basePart)] = true;
            while (!queue.empty()) {
                const int i = queue.front();
                queue.pop_front();
                for (const int j : adjacent[std::size_t(i)])
                    if (!gone[std::size_t(j)] && !reached[std::size_t(j)]) {
                        reached[std::size_t(j)] = true;
                        queue.push_back(j);
                    }
            }
            std::vector<int> floating;
            for (std::size_t i = 0; i < a.parts.size(); ++i)
                if (!gone[i] && !reached[i])
                    floating.push_back(int(i));
            std::vector<int> documented = removal.floating;
            std::sort(documented.begin(), documented.end());
            EXPECT_EQ(floating, documented);
        }
    }
}

TEST(SizeFacts, PressEngineAndStudsHaveTheAdvertisedSizes)
{
    EXPECT_EQ(byLabel("press_default").facts.partCount, 22);
    EXPECT_EQ(byLabel("valve_default").facts.partCount, 38);
    const Assembly& engine = byLabel("engine_default");
    EXPECT_GE(engine.facts.partCount, 450);
    EXPECT_LE(engine.facts.partCount, 550);
    EXPECT_GE(triangleCount(engine), 450000u);
    EXPECT_LE(triangleCount(engine), 550000u);
    EXPECT_EQ(byLabel("studs_default").facts.partCount, 501);
    const Assembly& radial = byLabel("radial_default");
    EXPECT_EQ(radial.facts.recurringGroups.size(), 9u);
    // Thousands of bricks stay possible.
    EXPECT_EQ(generate("studs", {{"columns", 8}, {"rows", 8}, {"layers", 40}}).facts.partCount, 1 + 8 * 8 * 40);
}

}  // namespace
}  // namespace unbolt::examples::test
