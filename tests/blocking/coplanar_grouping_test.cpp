// Coplanar grouping (planar_faces.h): the faces found, the cover of tied face pairs against the
// feature pairs it replaces (same rays hit, same first hits), and identical stores with the
// grouping on and off on examples and randomized stacks.
#include "../../bench/example_scene.h"
#include "test_meshes.h"

#include "unbolt/examples/generators.h"
#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/gpu/prepared_geometry.h"
#include "unbolt/gpu/primitive_bvh.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <random>

namespace unbolt::gpu {
namespace {

// An annulus prism around z (a washer): inner radius r0, outer r1, height h.
TriangleMesh ring(double r0, double r1, double h, int segments)
{
    TriangleMesh mesh;
    const double pi = std::acos(-1.0);
    for (int i = 0; i < segments; ++i) {
        const double a = 2 * pi * i / segments;
        for (double r : {r0, r1})
            for (double z : {0.0, h})
                mesh.vertices.emplace_back(r * std::cos(a), r * std::sin(a), z);
    }
    // Vertex 4i + 2·outer + top.
    const auto v = [&](int i, int outer, int top) { return std::uint32_t(4 * (i % segments) + 2 * outer + top); };
    const auto quad = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
        mesh.triangles.push_back({a, b, c});
        mesh.triangles.push_back({a, c, d});
    };
    for (int i = 0; i < segments; ++i) {
        const int j = i + 1;
        quad(v(i, 0, 1), v(i, 1, 1), v(j, 1, 1), v(j, 0, 1));  // top, normal +z
        quad(v(i, 0, 0), v(j, 0, 0), v(j, 1, 0), v(i, 1, 0));  // bottom, normal −z
        quad(v(i, 1, 0), v(j, 1, 0), v(j, 1, 1), v(i, 1, 1));  // outer wall
        quad(v(i, 0, 0), v(i, 0, 1), v(j, 0, 1), v(j, 0, 0));  // inner wall
    }
    return mesh;
}

PreparedGeometry prepared(const TriangleMesh& mesh)
{
    return prepareGeometry(mesh, true, 0);
}

TEST(PlanarFaces, BoxHasSixFacesOfTwoTriangles)
{
    const PreparedGeometry g = prepared(test::box({0, 0, 0}, {1, 2, 3}));
    ASSERT_EQ(g.planarFaces.faces.size(), 6u);
    for (const PlanarFace& f : g.planarFaces.faces) {
        EXPECT_EQ(f.triangles.size(), 2u);
        EXPECT_EQ(f.vertices.size(), 4u);
        EXPECT_EQ(f.boundary.size(), 4u);
        EXPECT_EQ(f.boundaryComponents.size(), 1u);
    }
    int interior = 0;
    for (char flat : g.planarFaces.interiorEdge)
        interior += flat;
    EXPECT_EQ(interior, 6);  // each face's diagonal
}

TEST(PlanarFaces, RingFacesHaveTwoBoundaryLoops)
{
    const int segments = 24;
    const PreparedGeometry g = prepared(ring(1, 2, 0.5, segments));
    // Top, bottom and one quad per wall segment.
    ASSERT_EQ(g.planarFaces.faces.size(), std::size_t(2 + 2 * segments));
    std::size_t annuli = 0;
    for (const PlanarFace& f : g.planarFaces.faces) {
        if (f.triangles.size() == std::size_t(2 * segments)) {
            ++annuli;
            EXPECT_EQ(f.boundary.size(), std::size_t(2 * segments));
            EXPECT_EQ(f.boundaryComponents.size(), 2u);
            EXPECT_NEAR(std::abs(f.normal.z()), 1.0, 1e-12);
        } else {
            EXPECT_EQ(f.triangles.size(), 2u);
        }
    }
    EXPECT_EQ(annuli, 2u);
}

TEST(PlanarFaces, CylinderCapsAreFacesAndBentSurfacesAreNot)
{
    const PreparedGeometry g = prepared(test::cylinder(1, 0, 2, 16));
    std::size_t caps = 0, quads = 0;
    for (const PlanarFace& f : g.planarFaces.faces) {
        caps += f.triangles.size() == 16 ? 1 : 0;
        quads += f.triangles.size() == 2 ? 1 : 0;
    }
    EXPECT_EQ(caps, 2u);
    EXPECT_EQ(quads, 16u);
    // A sphere-like bent surface: no two triangles share a plane.
    TriangleMesh tetra;
    tetra.vertices = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    tetra.triangles = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
    EXPECT_TRUE(prepared(tetra).planarFaces.faces.empty());
}

// Rays from outside the obstacle's bounding sphere: the grouped and ungrouped primitives must
// report the same coverage hits and the same first entering hits.
void expectSameRays(const PreparedGeometry& a, const PreparedGeometry& b, const Eigen::Matrix3d& k,
                    std::mt19937& random, const std::string& context)
{
    PrimitiveOptions grouped, ungrouped;
    ungrouped.groupCoplanar = false;
    const EntryPrimitives with = generatePrimitives(a, b, k, grouped);
    const EntryPrimitives without = generatePrimitives(a, b, k, ungrouped);
    ASSERT_GT(with.tiedFacePairs, 0u) << context;
    EXPECT_LT(with.primitives.size(), without.primitives.size()) << context;
    const PrimitiveBvh bvhWith(with.primitives), bvhWithout(without.primitives);

    const Eigen::Vector3d centre = k * b.boundingCentre - a.boundingCentre;
    const double radius = a.boundingRadius + b.boundingRadius;
    std::normal_distribution<double> gauss;
    std::uniform_real_distribution<double> unit(0, 1);
    std::size_t hits = 0;
    for (int i = 0; i < 4000; ++i) {
        const Eigen::Vector3d out = Eigen::Vector3d(gauss(random), gauss(random), gauss(random)).normalized();
        const Eigen::Vector3d origin = centre + 1.5 * radius * out;
        // Aim at a random point of the sphere, half of the rays near the tied planes' normals.
        const Eigen::Vector3d target =
            centre + radius * unit(random) * Eigen::Vector3d(gauss(random), gauss(random), gauss(random)).normalized();
        const Eigen::Vector3d d = (target - origin).normalized();
        const bool hitWith = bvhWith.anyHit(origin, d, Culling::Coverage);
        ASSERT_EQ(hitWith, bvhWithout.anyHit(origin, d, Culling::Coverage)) << context << " ray " << i;
        const double firstWith = bvhWith.firstHit(origin, d, Culling::Entering);
        const double firstWithout = bvhWithout.firstHit(origin, d, Culling::Entering);
        ASSERT_EQ(std::isinf(firstWith), std::isinf(firstWithout)) << context << " ray " << i;
        if (!std::isinf(firstWith)) {
            ASSERT_NEAR(firstWith, firstWithout, 1e-9 * radius) << context << " ray " << i;
        }
        hits += hitWith ? 1 : 0;
    }
    EXPECT_GT(hits, 400u) << context;
}

TEST(CoplanarGrouping, CoverMeetsTheSameRaysAsTheFeaturePairs)
{
    std::mt19937 random(5);
    const PreparedGeometry box = prepared(test::box({-1, -1, -0.5}, {1, 1, 0.5}));
    const PreparedGeometry washer = prepared(ring(0.6, 1.4, 0.4, 20));
    const PreparedGeometry disc = prepared(test::cylinder(1.2, 0, 0.6, 18));
    const Eigen::Matrix3d identity = Eigen::Matrix3d::Identity();
    const Eigen::Matrix3d flipX = Eigen::AngleAxisd(std::acos(-1.0), Eigen::Vector3d::UnitX()).toRotationMatrix();
    const Eigen::Matrix3d turnZ = Eigen::AngleAxisd(0.37, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    expectSameRays(box, box, identity, random, "box/box");
    expectSameRays(washer, box, identity, random, "washer/box");
    expectSameRays(box, washer, turnZ, random, "box/washer turned");
    expectSameRays(washer, washer, turnZ, random, "washer/washer turned");
    expectSameRays(washer, disc, flipX * turnZ, random, "washer/disc flipped");
    expectSameRays(disc, washer, identity, random, "disc/washer");
}

BlockingSettings smallSettings(bool grouping)
{
    BlockingSettings settings = test::coarseSettings();
    settings.primitives.groupCoplanar = grouping;
    return settings;
}

void expectEquivalentStores(const Scene& scene, const std::string& context)
{
    const BlockingModel grouped = preprocess(scene, smallSettings(true));
    const BlockingModel ungrouped = preprocess(scene, smallSettings(false));
    EXPECT_LT(grouped.statistics.primitivesKept.total(), ungrouped.statistics.primitivesKept.total()) << context;
    EXPECT_TRUE(grouped.store.equivalent(ungrouped.store)) << context;
}

class GroupedExample : public ::testing::TestWithParam<const char*> {};

TEST_P(GroupedExample, StoreIsTheSameWithoutGrouping)
{
    expectEquivalentStores(bench::sceneFromExample(examples::generate(GetParam())), GetParam());
}

INSTANTIATE_TEST_SUITE_P(Examples, GroupedExample, ::testing::Values("container", "press", "wall", "interlock"));

TEST(CoplanarGrouping, ValveBodyWithBoltWasherAndNutGivesTheSameStore)
{
    const examples::Assembly valve = examples::generate("valve");
    Scene full = bench::sceneFromExample(valve);
    // The body with one bolt, washer and nut: the valve's tied flat faces.
    Scene scene;
    scene.geometries = full.geometries;
    std::vector<bool> taken(valve.meshes.size(), false);
    for (std::size_t p = 0; p < valve.parts.size(); ++p) {
        const std::string& name = valve.meshes[valve.parts[p].mesh].name;
        const bool wanted =
            name == "valve body" || name == "bolt M10" || name == "washer M10" || name == "square nut M10";
        if (wanted && !taken[valve.parts[p].mesh]) {
            taken[valve.parts[p].mesh] = true;
            scene.parts.push_back(full.parts[p]);
        }
    }
    ASSERT_EQ(scene.parts.size(), 4u);
    expectEquivalentStores(scene, "valve subset");
}

TEST(CoplanarGrouping, RandomStacksOfWashersAndBlocksGiveTheSameStore)
{
    std::mt19937 random(11);
    for (int round = 0; round < 3; ++round) {
        Scene scene;
        scene.geometries = {ring(0.3, 0.8, 0.2, 12), test::box({-0.5, -0.5, 0}, {0.5, 0.5, 0.3}),
                            test::cylinder(0.4, 0, 0.25, 10)};
        std::uniform_real_distribution<double> offset(-0.4, 0.4);
        std::uniform_real_distribution<double> angle(0, 6.28);
        double z = 0;
        for (int level = 0; level < 5; ++level) {
            ScenePart part;
            part.geometry = std::uint32_t(random() % scene.geometries.size());
            part.rotation = Eigen::AngleAxisd(angle(random), Eigen::Vector3d::UnitZ()).toRotationMatrix();
            part.translation = {offset(random), offset(random), z};
            z += part.geometry == 0 ? 0.2 : part.geometry == 1 ? 0.3 : 0.25;
            scene.parts.push_back(part);
        }
        expectEquivalentStores(scene, "stack " + std::to_string(round));
    }
}

}  // namespace
}  // namespace unbolt::gpu
