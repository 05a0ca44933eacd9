// The primitive BVH (primitive_bvh.h): trees of surface-area splits and of Morton order answer
// every ray exactly as a scan of all primitives does, and every node's box holds its primitives.
#include "test_meshes.h"

#include "unbolt/gpu/cspace_primitives.h"
#include "unbolt/gpu/prepared_geometry.h"
#include "unbolt/gpu/primitive_bvh.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <limits>
#include <random>
#include <string>

namespace unbolt::gpu {
namespace {

constexpr double kNone = std::numeric_limits<double>::infinity();

// The first (or any) hit by looking at every primitive: what a tree must reproduce.
double scanAll(const PrimitiveBvh& bvh, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
               Culling culling)
{
    const double o[3] = {origin.x(), origin.y(), origin.z()}, d[3] = {direction.x(), direction.y(), direction.z()};
    const WatertightRay ray = makeWatertightRay(o, d);
    double best = kNone;
    for (const PackedPrimitive& p : bvh.primitives()) {
        if (!keepPrimitive(p, o, culling))
            continue;
        const double t = primitiveHit(ray, p.corners, p.cornerCount);
        if (t > 0 && t < best)
            best = t;
    }
    return best;
}

// Depth of the tree below `node`, checking on the way that each box holds its subtree's corners
// and counting the primitives of its leaves.
int checkedDepth(const PrimitiveBvh& bvh, std::uint32_t index, std::size_t& leafPrimitives)
{
    const PrimitiveBvhNode& node = bvh.nodes()[index];
    const auto inside = [&](const PrimitiveBvhNode& box, const PackedPrimitive& p) {
        for (int c = 0; c < p.cornerCount; ++c)
            for (int k = 0; k < 3; ++k)
                if (!(p.corners[c][k] >= box.lo[k] && p.corners[c][k] <= box.hi[k]))
                    return false;
        return true;
    };
    if (node.count > 0) {
        for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
            EXPECT_TRUE(inside(node, bvh.primitives()[i])) << "primitive " << i << " outside its leaf";
        leafPrimitives += node.count;
        return 1;
    }
    for (const std::uint32_t child : {node.first, node.first + 1})
        for (int k = 0; k < 3; ++k) {
            EXPECT_LE(node.lo[k], bvh.nodes()[child].lo[k]);
            EXPECT_GE(node.hi[k], bvh.nodes()[child].hi[k]);
        }
    return 1 +
           std::max(checkedDepth(bvh, node.first, leafPrimitives), checkedDepth(bvh, node.first + 1, leafPrimitives));
}

void expectSoundTree(const PrimitiveBvh& bvh, std::size_t primitives, const std::string& context)
{
    ASSERT_EQ(bvh.size(), primitives) << context;
    if (primitives == 0)
        return;
    std::size_t leafPrimitives = 0;
    EXPECT_LT(checkedDepth(bvh, 0, leafPrimitives), kBvhStackDepth) << context;
    EXPECT_EQ(leafPrimitives, primitives) << context;
}

// Rays from around and inside the obstacle: both trees give the scan's answers, bit for bit.
void expectTreesAnswerLikeTheScan(const LargeVector<CSpacePrimitive>& primitives, const std::string& context)
{
    const PrimitiveBvh surfaceArea(primitives, BvhBuild::SurfaceArea), morton(primitives, BvhBuild::Morton);
    expectSoundTree(surfaceArea, primitives.size(), context + ", surface-area splits");
    expectSoundTree(morton, primitives.size(), context + ", Morton order");
    std::mt19937 random(11);
    std::normal_distribution<double> normal;
    int hits = 0;
    for (int i = 0; i < 600; ++i) {
        const Eigen::Vector3d origin = 0.6 * Eigen::Vector3d(normal(random), normal(random), normal(random));
        const Eigen::Vector3d direction = Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized();
        for (const Culling culling : {Culling::All, Culling::Coverage, Culling::Entering}) {
            const double expected = scanAll(surfaceArea, origin, direction, culling);
            hits += expected < kNone ? 1 : 0;
            for (const PrimitiveBvh* tree : {&surfaceArea, &morton}) {
                const char* kind = tree == &morton ? "Morton" : "surface-area";
                ASSERT_EQ(tree->firstHit(origin, direction, culling), expected)
                    << context << ", " << kind << " ray " << i;
                ASSERT_EQ(tree->anyHit(origin, direction, culling), expected < kNone)
                    << context << ", " << kind << " ray " << i;
            }
        }
    }
    EXPECT_GT(hits, 300) << context;  // the rays meet the obstacle, not only empty space
}

TEST(PrimitiveBvh, BothTreesAnswerLikeAScanOfEveryPrimitive)
{
    const TriangleMesh block = test::box({-0.5, -0.3, 0}, {0.5, 0.3, 0.4});
    const TriangleMesh rod = test::cylinder(0.2, -0.6, 0.6, 24);
    const PreparedGeometry ga = prepareGeometry(block, true, 0), gb = prepareGeometry(rod, true, 0);
    const Eigen::Matrix3d tilted(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
    expectTreesAnswerLikeTheScan(generatePrimitives(ga, gb, tilted).primitives, "block, tilted rod");
    expectTreesAnswerLikeTheScan(generatePrimitives(gb, gb, Eigen::Matrix3d::Identity()).primitives, "rod, rod");
}

// Trees of many primitives grow their top on one thread and their subtrees on threads of their
// own (here from 2,000 primitives on): sound, and every ray answered as a single-threaded tree of
// the same primitives answers it (which the scan above vouches for), with all three cullings.
TEST(PrimitiveBvh, TreesBuiltOnThreadsAnswerLikeSingleThreadedOnes)
{
    std::mt19937 random(5);
    std::uniform_real_distribution<double> position(-1, 1), offset(-0.02, 0.02);
    LargeVector<CSpacePrimitive> triangles;
    for (int i = 0; i < 150000; ++i) {  // more than two chunks of the parallel passes
        CSpacePrimitive p;
        const Eigen::Vector3d centre(position(random), position(random), position(random));
        for (std::size_t c = 0; c < 3; ++c)
            p.corners[c] = centre + Eigen::Vector3d(offset(random), offset(random), offset(random));
        p.corners[3] = p.corners[2];
        p.normal = (p.corners[1] - p.corners[0]).cross(p.corners[2] - p.corners[0]).normalized();
        p.twoSided = i % 7 == 0;
        triangles.push_back(p);
    }
    std::normal_distribution<double> normal;
    for (const BvhBuild build : {BvhBuild::SurfaceArea, BvhBuild::Morton}) {
        const std::string context = build == BvhBuild::Morton ? "Morton" : "surface-area";
        const PrimitiveBvh one(triangles, build), many(triangles, build, 2000);
        expectSoundTree(many, triangles.size(), context + " on threads");
        int hits = 0;
        for (int i = 0; i < 2000; ++i) {
            const Eigen::Vector3d origin(position(random), position(random), position(random));
            const Eigen::Vector3d direction =
                Eigen::Vector3d(normal(random), normal(random), normal(random)).normalized();
            for (const Culling culling : {Culling::All, Culling::Coverage, Culling::Entering}) {
                const double expected = one.firstHit(origin, direction, culling);
                hits += expected < kNone ? 1 : 0;
                ASSERT_EQ(many.firstHit(origin, direction, culling), expected) << context << " ray " << i;
                ASSERT_EQ(many.anyHit(origin, direction, culling), expected < kNone) << context << " ray " << i;
                ASSERT_EQ(many.hitWithin(origin, direction, 0.5, culling),
                          one.hitWithin(origin, direction, 0.5, culling))
                    << context << " ray " << i;
            }
        }
        EXPECT_GT(hits, 1000) << context;
    }
}

TEST(PrimitiveBvh, CoincidentAndSinglePrimitivesGiveSoundTrees)
{
    CSpacePrimitive triangle;
    triangle.corners = {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(1, 0, 1), Eigen::Vector3d(0, 1, 1),
                        Eigen::Vector3d(0, 1, 1)};
    triangle.normal = Eigen::Vector3d::UnitZ();
    for (const std::size_t count : {std::size_t(0), std::size_t(1), std::size_t(5000)}) {
        const LargeVector<CSpacePrimitive> copies(count, triangle);  // every centre in one place
        for (const BvhBuild build : {BvhBuild::SurfaceArea, BvhBuild::Morton}) {
            const PrimitiveBvh bvh(copies, build);
            const std::string context = std::to_string(count) + (build == BvhBuild::Morton ? " Morton" : " SAH");
            expectSoundTree(bvh, count, context);
            EXPECT_EQ(bvh.firstHit({0.2, 0.2, 0}, {0, 0, 1}, Culling::All), count ? 1.0 : kNone) << context;
        }
    }
}

}  // namespace
}  // namespace unbolt::gpu
