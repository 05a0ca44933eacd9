// Mesh preparation: welding, degenerate and duplicate removal, orientation, closed/open.
#include "test_meshes.h"

#include "unbolt/gpu/mesh_preparation.h"
#include "unbolt/gpu/triangle_bvh.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace unbolt::gpu {
namespace {

TriangleMesh merged(const TriangleMesh& a, const TriangleMesh& b)
{
    TriangleMesh out = a;
    const std::uint32_t base = std::uint32_t(out.vertices.size());
    out.vertices.insert(out.vertices.end(), b.vertices.begin(), b.vertices.end());
    for (Triangle t : b.triangles)
        out.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    return out;
}

TriangleMesh reversed(TriangleMesh mesh)
{
    for (Triangle& t : mesh.triangles)
        std::swap(t[1], t[2]);
    return mesh;
}

TEST(MeshPreparation, WeldsSplitVerticesIntoAClosedBox)
{
    const TriangleMesh box = test::box({0, 0, 0}, {1, 2, 3});
    const PreparedMesh prepared = prepareMesh(test::unwelded(box));
    EXPECT_EQ(prepared.mesh.vertices.size(), 8u);
    EXPECT_EQ(prepared.mesh.triangles.size(), 12u);
    EXPECT_EQ(prepared.report.weldedVertices, 36u - 8u);
    EXPECT_TRUE(prepared.report.closed);
    EXPECT_EQ(prepared.report.shells, 1u);
    EXPECT_NEAR(signedVolume(prepared.mesh), 6.0, 1e-12);
}

TEST(MeshPreparation, OrientsRandomlyFlippedTrianglesOutward)
{
    std::mt19937 random(7);
    for (int trial = 0; trial < 20; ++trial) {
        TriangleMesh mesh = test::cylinder(0.5, -1, 2, 24);
        for (Triangle& t : mesh.triangles)
            if (random() % 2)
                std::swap(t[1], t[2]);
        const PreparedMesh prepared = prepareMesh(mesh);
        ASSERT_TRUE(prepared.report.closed);
        EXPECT_GT(signedVolume(prepared.mesh), 0);
        // Every edge is used once in each direction.
        std::vector<std::pair<std::uint32_t, std::uint32_t>> directed;
        for (const Triangle& t : prepared.mesh.triangles)
            for (int k = 0; k < 3; ++k)
                directed.emplace_back(t[k], t[(k + 1) % 3]);
        std::sort(directed.begin(), directed.end());
        EXPECT_EQ(std::adjacent_find(directed.begin(), directed.end()), directed.end());
    }
}

TEST(MeshPreparation, AnInsideOutMeshIsTurnedOutward)
{
    const PreparedMesh prepared = prepareMesh(reversed(test::box({0, 0, 0}, {1, 1, 1})));
    EXPECT_TRUE(prepared.report.closed);
    EXPECT_NEAR(signedVolume(prepared.mesh), 1.0, 1e-12);
    EXPECT_EQ(prepared.report.flippedTriangles, 12u);
}

TEST(MeshPreparation, CavitiesFaceInward)
{
    // A hollow box: the outer shell outward, the inner shell (the cavity) inward.
    const TriangleMesh outer = test::box({0, 0, 0}, {4, 4, 4});
    const TriangleMesh inner = test::box({1, 1, 1}, {3, 3, 3});
    const PreparedMesh prepared = prepareMesh(merged(outer, inner));
    EXPECT_TRUE(prepared.report.closed);
    EXPECT_EQ(prepared.report.shells, 2u);
    EXPECT_NEAR(signedVolume(prepared.mesh), 64.0 - 8.0, 1e-9);
}

TEST(MeshPreparation, DisjointShellsAllFaceOutward)
{
    const PreparedMesh prepared =
        prepareMesh(merged(test::box({0, 0, 0}, {1, 1, 1}), reversed(test::box({2, 0, 0}, {3, 1, 1}))));
    EXPECT_EQ(prepared.report.shells, 2u);
    EXPECT_NEAR(signedVolume(prepared.mesh), 2.0, 1e-12);
}

TEST(MeshPreparation, DropsDegenerateAndDuplicateTriangles)
{
    TriangleMesh mesh = test::box({0, 0, 0}, {1, 1, 1});
    mesh.triangles.push_back({0, 0, 1});               // repeated vertex
    mesh.triangles.push_back(mesh.triangles.front());  // exact duplicate
    const PreparedMesh prepared = prepareMesh(mesh);
    EXPECT_EQ(prepared.report.degenerateTriangles, 1u);
    EXPECT_EQ(prepared.report.duplicateTriangles, 1u);
    EXPECT_EQ(prepared.mesh.triangles.size(), 12u);
    EXPECT_TRUE(prepared.report.closed);
}

TEST(MeshPreparation, CollinearSliverIsSplitAwayKeepingTheMeshClosed)
{
    // A box whose top quad has a vertex in the middle of one edge: the sliver (a, m, c) lies on
    // the edge, the neighbour across it must be split at m.
    TriangleMesh mesh = test::box({0, 0, 0}, {2, 1, 1});
    const std::uint32_t m = std::uint32_t(mesh.vertices.size());
    mesh.vertices.emplace_back(1, 0, 1);  // middle of the edge from vertex 4 (0,0,1) to 5 (2,0,1)
    // Replace the top's triangle (4,5,7) by (4,m,7) and (m,5,7), and the front's (0,5,4) by
    // (0,5,4) kept plus a sliver (4,5,m) turned inward to be dropped: instead add the sliver.
    for (Triangle& t : mesh.triangles)
        if (t == Triangle{4, 5, 7})
            t = {4, m, 7};
    mesh.triangles.push_back({m, 5, 7});
    mesh.triangles.push_back({4, 5, m});  // zero-area sliver along the edge 4–5
    const PreparedMesh prepared = prepareMesh(mesh);
    EXPECT_EQ(prepared.report.degenerateTriangles, 1u);
    EXPECT_EQ(prepared.report.splitNeedles, 1u);
    EXPECT_TRUE(prepared.report.closed);
    EXPECT_NEAR(signedVolume(prepared.mesh), 2.0, 1e-12);
}

TEST(MeshPreparation, OpenAndNonManifoldMeshesAreReported)
{
    TriangleMesh open = test::box({0, 0, 0}, {1, 1, 1});
    open.triangles.pop_back();
    const PreparedMesh openPrepared = prepareMesh(open);
    EXPECT_FALSE(openPrepared.report.closed);
    EXPECT_EQ(openPrepared.report.boundaryEdges, 3u);

    // Two boxes sharing one edge exactly: that edge has four triangles.
    const PreparedMesh touching = prepareMesh(merged(test::box({0, 0, 0}, {1, 1, 1}), test::box({1, 1, 0}, {2, 2, 1})));
    EXPECT_FALSE(touching.report.closed);
    EXPECT_GT(touching.report.nonManifoldEdges, 0u);
}

TEST(MeshPreparation, NonFiniteAndDanglingTrianglesAreDropped)
{
    TriangleMesh mesh = test::box({0, 0, 0}, {1, 1, 1});
    mesh.vertices.emplace_back(std::nan(""), 0, 0);
    mesh.triangles.push_back({0, 1, 8});
    mesh.triangles.push_back({0, 1, 99});
    const PreparedMesh prepared = prepareMesh(mesh);
    EXPECT_EQ(prepared.report.nonFiniteTriangles, 2u);
    EXPECT_TRUE(prepared.report.closed);
    EXPECT_EQ(prepared.mesh.vertices.size(), 8u);
}

TEST(MeshPreparation, EmptyMeshIsOpenAndEmpty)
{
    const PreparedMesh prepared = prepareMesh(TriangleMesh{});
    EXPECT_FALSE(prepared.report.closed);
    EXPECT_TRUE(prepared.mesh.triangles.empty());
}

TEST(MeshPreparation, PointInsideClosedMesh)
{
    const TriangleMesh box = test::box({0, 0, 0}, {1, 1, 1});
    EXPECT_TRUE(isInsideClosedMesh(box, {0.3, 0.6, 0.2}));
    EXPECT_FALSE(isInsideClosedMesh(box, {1.3, 0.6, 0.2}));
}

TEST(MeshPreparation, PointInsideThroughABvhAgreesWithEveryTriangle)
{
    std::mt19937 random(23);
    std::uniform_real_distribution<double> coordinate(-1.2, 1.2);
    for (const TriangleMesh& mesh : {test::box({-1, -0.5, -0.2}, {1, 0.5, 0.7}), test::cylinder(0.9, -1, 1, 17)}) {
        const TriangleBvh tree(mesh);
        int inside = 0;
        for (int i = 0; i < 5000; ++i) {
            const Eigen::Vector3d p(coordinate(random), coordinate(random), coordinate(random));
            const bool expected = isInsideClosedMesh(mesh, p);
            ASSERT_EQ(isInsideClosedMesh(tree, p), expected) << p.transpose();
            inside += expected;
        }
        EXPECT_GT(inside, 500);
        EXPECT_LT(inside, 4500);
    }
}

}  // namespace
}  // namespace unbolt::gpu
