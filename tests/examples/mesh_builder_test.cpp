// The mesh toolkit's primitives, and the geometric oracles the generator tests rely on.
#include "geometry_checks.h"

#include "unbolt/examples/grid_solid.h"
#include "unbolt/examples/mesh_builder.h"

#include <gtest/gtest.h>

#include <cmath>

namespace unbolt::examples::test {
namespace {

constexpr double kPi = 3.14159265358979323846;

void expectValid(const Mesh& mesh)
{
    const MeshReport report = inspectMesh(mesh);
    EXPECT_TRUE(report.closedManifold) << mesh.name << ": " << report.problem;
    EXPECT_TRUE(report.consistentlyOriented) << mesh.name << ": " << report.problem;
    EXPECT_EQ(report.degenerateTriangles, 0) << mesh.name;
    EXPECT_GT(report.minShellVolume, 0) << mesh.name;
}

Assembly twoParts(const Mesh& a, const Mesh& b, const Eigen::Vector3d& offsetB)
{
    Assembly assembly;
    assembly.meshes = {a, b};
    assembly.parts.resize(2);
    assembly.parts[0].mesh = 0;
    assembly.parts[1].mesh = 1;
    assembly.parts[1].translation = offsetB;
    return assembly;
}

TEST(MeshBuilder, BoxHasExactVolume)
{
    const Mesh m = box({0, 0, 0}, {1, 2, 3});
    expectValid(m);
    EXPECT_DOUBLE_EQ(signedVolume(m), 6.0);
}

TEST(MeshBuilder, ConcaveExtrusionIsValid)
{
    // An L shape with a collinear vertex on one side, either winding.
    std::vector<Eigen::Vector2d> l{{0, 0}, {2, 0}, {2, 1}, {1, 1}, {1, 2}, {0, 2}, {0, 1}};
    const Mesh m = extrudePolygon(l, 0, 1);
    expectValid(m);
    EXPECT_NEAR(signedVolume(m), 3.0, 1e-12);
    std::reverse(l.begin(), l.end());
    EXPECT_NEAR(signedVolume(extrudePolygon(l, 0, 1)), 3.0, 1e-12);
}

TEST(MeshBuilder, AnnulusAndLatheAreValid)
{
    const Mesh ring = extrudeAnnulus(rectangleLoop({-1, -1}, {1, 1}, 4), circleLoop({0, 0}, 0.5, 16), 0, 1);
    expectValid(ring);
    const double holeArea = 0.5 * 16 * 0.25 * std::sin(2 * kPi / 16);
    EXPECT_NEAR(signedVolume(ring), 4.0 - holeArea, 1e-12);
    const Mesh cylinder = cylinderY(1.0, 0, 2, 4);  // a 4-segment lathe is a square prism
    expectValid(cylinder);
    EXPECT_NEAR(signedVolume(cylinder), 4.0, 1e-12);
    expectValid(tubeY(1.0, 0.5, 0, 1, 24));
    expectValid(rectangularCup({0, 0, 0}, {1, 1, 1}, 0.1, 0.1));
    EXPECT_NEAR(signedVolume(rectangularCup({0, 0, 0}, {1, 1, 1}, 0.1, 0.1)), 1.0 - 0.8 * 0.8 * 0.9, 1e-12);
}

TEST(MeshBuilder, QuarterTurnsAreExact)
{
    for (int k = -4; k <= 4; ++k)
        for (const auto& m : {quarterTurnX(k), quarterTurnY(k), quarterTurnZ(k)}) {
            EXPECT_EQ(m.determinant(), 1.0);
            for (int i = 0; i < 9; ++i)
                EXPECT_TRUE(m.data()[i] == 0 || m.data()[i] == 1 || m.data()[i] == -1);
        }
    EXPECT_EQ(quarterTurnY(1) * Eigen::Vector3d::UnitX(), -Eigen::Vector3d::UnitZ());
}

TEST(GridSolidTest, HolesPocketsAndBlindEndsAreWatertight)
{
    GridSolid solid({0, 1, 1.4, 2.6, 3, 4}, {0, 1, 2, 3}, {0, 1, 1.4, 2.6, 3, 4}, 16);
    solid.fill({0, 0, 0}, {4, 3, 4});
    solid.drill({2, 1, 2}, {2, 3, 2}, 1, 0.5);          // blind from the top
    solid.drill({0, 0.5, 0.5}, {4, 0.5, 0.5}, 0, 0.4);  // through along x
    solid.fill({0, 2, 0}, {1, 3, 4}, false);            // a step
    const Mesh m = solid.build("block");
    expectValid(m);
}

TEST(GeometryChecks, DetectTouchingApartAndOverlap)
{
    const Mesh a = box({0, 0, 0}, {1, 1, 1});
    {
        const auto placed = placeParts(twoParts(a, a, {1, 0.5, 0.25}));
        EXPECT_TRUE(comeWithin(placed[0], placed[1], 1e-9));
        EXPECT_FALSE(interpenetrate(placed[0], placed[1], 1e-9));
    }
    {
        const auto placed = placeParts(twoParts(a, a, {1.01, 0, 0}));
        EXPECT_FALSE(comeWithin(placed[0], placed[1], 1e-3));
        EXPECT_TRUE(comeWithin(placed[0], placed[1], 0.011));
    }
    {
        const auto placed = placeParts(twoParts(a, a, {0.99, 0.5, 0.5}));
        EXPECT_TRUE(interpenetrate(placed[0], placed[1], 1e-9));
    }
    {  // edges crossing, no vertex inside: a cross of two bars
        const auto placed =
            placeParts(twoParts(box({0, 0.4, -1}, {1, 0.6, 2}), box({-1, 0.45, 0}, {2, 0.55, 1}), {0, 0, 0}));
        EXPECT_TRUE(interpenetrate(placed[0], placed[1], 1e-9));
    }
}

TEST(GeometryChecks, PinInHoleTouchesButAFatterPinOverlaps)
{
    GridSolid plate({-1, 1}, {0, 0.5}, {-1, 1}, 24);
    plate.fill({-1, 0, -1}, {1, 0.5, 1});
    plate.drill({0, 0, 0}, {0, 0.5, 0}, 1, 0.4);
    const Mesh holed = plate.build("plate");
    expectValid(holed);
    {
        const auto placed = placeParts(twoParts(holed, cylinderY(0.4, -0.5, 1.0, 24), {0, 0, 0}));
        EXPECT_TRUE(comeWithin(placed[0], placed[1], 1e-12));
        EXPECT_FALSE(interpenetrate(placed[0], placed[1], 1e-12));
    }
    {
        const auto placed = placeParts(twoParts(holed, cylinderY(0.41, -0.5, 1.0, 24), {0, 0, 0}));
        EXPECT_TRUE(interpenetrate(placed[0], placed[1], 1e-9));
    }
    {  // pin turned a quarter turn about x fits a hole drilled along z
        GridSolid side({-1, 1}, {-1, 1}, {0, 0.5}, 24);
        side.fill({-1, -1, 0}, {1, 1, 0.5});
        side.drill({0, 0, 0}, {0, 0, 0.5}, 2, 0.4);
        Assembly assembly = twoParts(side.build("side"), cylinderY(0.4, -0.5, 1.0, 24), {0, 0, 0});
        assembly.parts[1].rotation = quarterTurnX(1);
        const auto placed = placeParts(assembly);
        EXPECT_TRUE(comeWithin(placed[0], placed[1], 1e-12));
        EXPECT_FALSE(interpenetrate(placed[0], placed[1], 1e-12));
    }
}

TEST(GeometryChecks, InspectMeshFindsFlippedAndOpenMeshes)
{
    Mesh m = box({0, 0, 0}, {1, 1, 1});
    std::swap(m.triangles[0][1], m.triangles[0][2]);
    EXPECT_FALSE(inspectMesh(m).consistentlyOriented);
    Mesh open = box({0, 0, 0}, {1, 1, 1});
    open.triangles.pop_back();
    EXPECT_FALSE(inspectMesh(open).closedManifold);
    Mesh inverted = box({0, 0, 0}, {1, 1, 1});
    reverseOrientation(inverted);
    EXPECT_LT(inspectMesh(inverted).minShellVolume, 0);
}

}  // namespace
}  // namespace unbolt::examples::test
