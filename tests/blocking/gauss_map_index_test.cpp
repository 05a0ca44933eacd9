// The Gauss-map index path of generatePrimitives() against the brute-force loops: identical
// primitives (bit for bit, in the same order) and counts on the examples' meshes, randomized
// boxes, cylinders, tessellated flat faces and open meshes, under random and axis-aligned K;
// and the speed-up on the valve's catalog entries (printed, not asserted).
#include "../../bench/example_scene.h"
#include "test_meshes.h"

#include "unbolt/examples/generators.h"
#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/gpu/gauss_map_index.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <random>

namespace unbolt::gpu {
namespace {

bool sameBits(const Eigen::Vector3d& x, const Eigen::Vector3d& y)
{
    return std::memcmp(x.data(), y.data(), sizeof(double) * 3) == 0;
}

void expectIdentical(const EntryPrimitives& expected, const EntryPrimitives& actual, const std::string& context)
{
    EXPECT_EQ(expected.candidates.faceVertex, actual.candidates.faceVertex) << context;
    EXPECT_EQ(expected.candidates.vertexFace, actual.candidates.vertexFace) << context;
    EXPECT_EQ(expected.candidates.edgeEdge, actual.candidates.edgeEdge) << context;
    EXPECT_EQ(expected.kept.faceVertex, actual.kept.faceVertex) << context;
    EXPECT_EQ(expected.kept.vertexFace, actual.kept.vertexFace) << context;
    EXPECT_EQ(expected.kept.edgeEdge, actual.kept.edgeEdge) << context;
    ASSERT_EQ(expected.primitives.size(), actual.primitives.size()) << context;
    for (std::size_t i = 0; i < expected.primitives.size(); ++i) {
        const CSpacePrimitive& x = expected.primitives[i];
        const CSpacePrimitive& y = actual.primitives[i];
        bool same = x.kind == y.kind && x.twoSided == y.twoSided && sameBits(x.normal, y.normal);
        for (std::size_t c = 0; c < 4; ++c)
            same = same && sameBits(x.corners[c], y.corners[c]);
        ASSERT_TRUE(same) << context << ": primitive " << i << " of " << expected.primitives.size() << " differs";
    }
}

// The index path without coplanar grouping (which changes the primitives, not the samples:
// coplanar_grouping_test.cpp) reproduces the loops exactly.
PrimitiveOptions ungrouped(PrimitiveOptions options = {})
{
    options.groupCoplanar = false;
    return options;
}

void expectSameAsBruteForce(const PreparedGeometry& a, const PreparedGeometry& b, const Eigen::Matrix3d& k,
                            const std::string& context, const PrimitiveOptions& options = {})
{
    expectIdentical(generatePrimitivesBruteForce(a, b, k, options), generatePrimitives(a, b, k, ungrouped(options)),
                    context);
}

// The 24 proper rotations that map the axes onto signed axes.
std::vector<Eigen::Matrix3d> axisAlignedRotations()
{
    std::vector<Eigen::Matrix3d> out;
    const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
    for (const auto& p : perms)
        for (int signs = 0; signs < 8; ++signs) {
            Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
            for (int r = 0; r < 3; ++r)
                m(r, p[r]) = signs & (1 << r) ? -1.0 : 1.0;
            if (m.determinant() > 0)
                out.push_back(m);
        }
    return out;
}

Eigen::Matrix3d randomRotation(std::mt19937& rng)
{
    std::normal_distribution<double> normal;
    Eigen::Quaterniond q(normal(rng), normal(rng), normal(rng), normal(rng));
    return q.normalized().toRotationMatrix();
}

// A rotation about a coordinate axis by a multiple of 15°: exact ties on one axis only.
Eigen::Matrix3d partlyAlignedRotation(std::mt19937& rng)
{
    const int axis = int(rng() % 3), steps = int(rng() % 24);
    return Eigen::AngleAxisd(steps * M_PI / 12, Eigen::Vector3d::Unit(axis)).toRotationMatrix();
}

// A box with every face cut into an n×n grid of quads (two triangles each), welded.
TriangleMesh tessellatedBox(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, int n)
{
    TriangleMesh mesh;
    std::map<std::array<int, 3>, std::uint32_t> index;
    const auto vertex = [&](std::array<int, 3> c) {
        auto [it, added] = index.emplace(c, std::uint32_t(mesh.vertices.size()));
        if (added) {
            Eigen::Vector3d p;
            for (int i = 0; i < 3; ++i)
                p[i] = lo[i] + (hi[i] - lo[i]) * c[std::size_t(i)] / n;
            mesh.vertices.push_back(p);
        }
        return it->second;
    };
    for (int axis = 0; axis < 3; ++axis)
        for (int side = 0; side < 2; ++side) {
            const int u = (axis + 1) % 3, v = (axis + 2) % 3;
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j) {
                    std::array<std::uint32_t, 4> q;
                    for (int c = 0; c < 4; ++c) {
                        std::array<int, 3> g{};
                        g[std::size_t(axis)] = side * n;
                        g[std::size_t(u)] = i + ((c == 1 || c == 2) ? 1 : 0);
                        g[std::size_t(v)] = j + (c >= 2 ? 1 : 0);
                        q[std::size_t(c)] = vertex(g);
                    }
                    // (u, v) is right-handed about +axis: counter-clockwise seen from outside at side 1.
                    if (side == 1) {
                        mesh.triangles.push_back({q[0], q[1], q[2]});
                        mesh.triangles.push_back({q[0], q[2], q[3]});
                    } else {
                        mesh.triangles.push_back({q[0], q[2], q[1]});
                        mesh.triangles.push_back({q[0], q[3], q[2]});
                    }
                }
        }
    return mesh;
}

PreparedGeometry prepared(const TriangleMesh& mesh, bool closed = true)
{
    return prepareGeometry(mesh, closed, 0);
}

std::vector<PreparedGeometry> exampleGeometries(const char* kind)
{
    const Scene scene = bench::sceneFromExample(examples::generate(kind));
    std::vector<PreparedGeometry> out;
    for (const TriangleMesh& mesh : scene.geometries)
        out.push_back(prepared(mesh));
    return out;
}

TEST(GaussMapIndex, TessellatedBoxIsClosedAndOutward)
{
    const TriangleMesh mesh = tessellatedBox({0, 0, 0}, {1, 2, 3}, 3);
    const PreparedGeometry g = prepared(mesh);
    EXPECT_EQ(g.mesh.vertices.size(), 6u * 4 + 12u * 2 + 8u);  // face interiors, edges, corners
    for (const EdgeFeature& e : g.edges)
        EXPECT_FALSE(e.irregular || e.reflex);
    for (std::size_t t = 0; t < g.faceNormals.size(); ++t) {
        const Triangle& tri = g.mesh.triangles[t];
        const Eigen::Vector3d centre =
            (g.mesh.vertices[tri[0]] + g.mesh.vertices[tri[1]] + g.mesh.vertices[tri[2]]) / 3;
        EXPECT_GT(g.faceNormals[t].dot(centre - Eigen::Vector3d(0.5, 1, 1.5)), 0);
    }
}

TEST(GaussMapIndex, BoxesAndCylindersMatchBruteForce)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> coordinate(-2, 2), size(0.1, 3);
    const std::vector<Eigen::Matrix3d> aligned = axisAlignedRotations();
    ASSERT_EQ(aligned.size(), 24u);
    std::vector<PreparedGeometry> shapes;
    for (int i = 0; i < 6; ++i) {
        const Eigen::Vector3d lo(coordinate(rng), coordinate(rng), coordinate(rng));
        shapes.push_back(prepared(test::box(lo, lo + Eigen::Vector3d(size(rng), size(rng), size(rng)))));
        shapes.push_back(
            prepared(test::cylinder(size(rng), coordinate(rng), coordinate(rng) + 4, 3 + int(rng() % 40))));
    }
    shapes.push_back(prepared(test::cylinder(1, 0, 1, 4)));  // a square prism: ties everywhere
    for (std::size_t i = 0; i < shapes.size(); ++i)
        for (std::size_t j = 0; j < shapes.size(); ++j) {
            const std::string context = "shapes " + std::to_string(i) + ", " + std::to_string(j);
            expectSameAsBruteForce(shapes[i], shapes[j], Eigen::Matrix3d::Identity(), context + " identity");
            expectSameAsBruteForce(shapes[i], shapes[j], aligned[rng() % aligned.size()], context + " aligned");
            expectSameAsBruteForce(shapes[i], shapes[j], partlyAlignedRotation(rng), context + " partly aligned");
            expectSameAsBruteForce(shapes[i], shapes[j], randomRotation(rng), context + " random");
        }
}

TEST(GaussMapIndex, EveryAxisAlignedRotationOfBoxesMatchesBruteForce)
{
    const PreparedGeometry a = prepared(test::box({0, 0, 0}, {1, 2, 3}));
    const PreparedGeometry b = prepared(tessellatedBox({-1, 0.5, 0}, {1, 1, 4}, 2));
    const PreparedGeometry c = prepared(test::cylinder(0.5, 0, 2, 8));
    int index = 0;
    for (const Eigen::Matrix3d& k : axisAlignedRotations()) {
        const std::string context = "rotation " + std::to_string(index++);
        expectSameAsBruteForce(a, b, k, context + " box–tessellated");
        expectSameAsBruteForce(b, a, k, context + " tessellated–box");
        expectSameAsBruteForce(a, a, k, context + " box–box");
        expectSameAsBruteForce(c, b, k, context + " cylinder–tessellated");
        expectSameAsBruteForce(c, c, k, context + " cylinder–cylinder");
    }
}

TEST(GaussMapIndex, TessellatedFlatFacesMatchBruteForce)
{
    std::mt19937 rng(11);
    const PreparedGeometry fine = prepared(tessellatedBox({0, 0, 0}, {2, 1, 1}, 6));
    const PreparedGeometry coarse = prepared(tessellatedBox({0.3, -1, 0.2}, {0.9, 0, 3}, 3));
    const PreparedGeometry prism = prepared(test::cylinder(0.7, -1, 1, 6));
    for (const Eigen::Matrix3d& k : {Eigen::Matrix3d(Eigen::Matrix3d::Identity()), axisAlignedRotations()[5],
                                     partlyAlignedRotation(rng), randomRotation(rng)}) {
        expectSameAsBruteForce(fine, coarse, k, "fine–coarse");
        expectSameAsBruteForce(coarse, fine, k, "coarse–fine");
        expectSameAsBruteForce(fine, fine, k, "fine–fine");
        expectSameAsBruteForce(prism, fine, k, "prism–fine");
    }
}

TEST(GaussMapIndex, OpenAndUnweldedMeshesMatchBruteForce)
{
    std::mt19937 rng(13);
    TriangleMesh open = tessellatedBox({0, 0, 0}, {1, 1, 1}, 2);
    open.triangles.resize(open.triangles.size() - 8);  // one face missing: boundary edges
    const PreparedGeometry a = prepared(open, false);
    const PreparedGeometry b = prepared(test::unwelded(test::cylinder(0.5, 0, 1, 7)), false);
    const PreparedGeometry c = prepared(test::cylinder(0.4, 0, 2, 9));
    for (const Eigen::Matrix3d& k : {Eigen::Matrix3d(Eigen::Matrix3d::Identity()), randomRotation(rng)}) {
        expectSameAsBruteForce(a, c, k, "open–cylinder");
        expectSameAsBruteForce(c, a, k, "cylinder–open");
        expectSameAsBruteForce(b, c, k, "unwelded–cylinder");
        expectSameAsBruteForce(c, b, k, "cylinder–unwelded");
        expectSameAsBruteForce(a, b, k, "open–unwelded");
    }
}

TEST(GaussMapIndex, TolerancesAndUnfilteredMatchBruteForce)
{
    std::mt19937 rng(17);
    const PreparedGeometry a = prepared(tessellatedBox({0, 0, 0}, {1, 1, 1}, 2));
    const PreparedGeometry b = prepared(test::cylinder(0.5, 0, 1, 12));
    for (double tolerance : {0.0, 1e-9, 1e-7, 1e-6, 1e-3}) {
        const Eigen::Matrix3d k = randomRotation(rng);
        expectSameAsBruteForce(a, b, k, "tolerance " + std::to_string(tolerance), {true, tolerance});
        expectSameAsBruteForce(b, a, Eigen::Matrix3d::Identity(), "tolerance " + std::to_string(tolerance),
                               {true, tolerance});
    }
    expectSameAsBruteForce(a, b, randomRotation(rng), "unfiltered", {false, 1e-7});
}

// Big entries generate on threads of their own, loop by loop in chunks: the primitives are
// those of one thread, in the same order, with coplanar grouping and without.
TEST(GaussMapIndex, GenerationOnThreadsGivesTheSamePrimitivesInOrder)
{
    std::mt19937 rng(23);
    const PreparedGeometry fine = prepared(tessellatedBox({0, 0, 0}, {1, 2, 1}, 10));  // 1,200 triangles
    const PreparedGeometry round = prepared(test::cylinder(0.4, -1, 2, 120));
    PrimitiveOptions onThreads;
    onThreads.parallelCandidates = 0;
    for (const bool grouping : {true, false}) {
        PrimitiveOptions one, many = onThreads;
        one.groupCoplanar = many.groupCoplanar = grouping;
        for (const Eigen::Matrix3d& k : {Eigen::Matrix3d::Identity().eval(), randomRotation(rng)}) {
            const std::string context = grouping ? "grouped" : "ungrouped";
            expectIdentical(generatePrimitives(fine, round, k, one), generatePrimitives(fine, round, k, many),
                            context + ", box–cylinder");
            expectIdentical(generatePrimitives(fine, fine, k, one), generatePrimitives(fine, fine, k, many),
                            context + ", box–box");
        }
    }
}

TEST(GaussMapIndex, GeometryWithoutIndexMatchesBruteForce)
{
    PreparedGeometry a = prepared(test::cylinder(0.5, 0, 1, 12));
    PreparedGeometry b = prepared(test::box({0, 0, 0}, {1, 1, 1}));
    a.gaussMap.reset();
    expectSameAsBruteForce(a, b, Eigen::Matrix3d::Identity(), "no index");
}

class GaussMapExample : public ::testing::TestWithParam<const char*> {};

TEST_P(GaussMapExample, RandomPairsMatchBruteForce)
{
    const std::vector<PreparedGeometry> geometries = exampleGeometries(GetParam());
    ASSERT_FALSE(geometries.empty());
    std::mt19937 rng(19);
    const std::vector<Eigen::Matrix3d> aligned = axisAlignedRotations();
    const std::size_t n = geometries.size();
    // Pairs of up to ~4M feature pairs keep the brute force quick; the valve's biggest entries
    // are compared in GaussMapBenchmark.
    const auto pairCount = [&](std::size_t i, std::size_t j) {
        const PreparedGeometry &a = geometries[i], &b = geometries[j];
        return b.mesh.triangles.size() * a.mesh.vertices.size() + a.mesh.triangles.size() * b.mesh.vertices.size() +
               a.edges.size() * b.edges.size();
    };
    for (int trial = 0; trial < 12; ++trial) {
        std::size_t i = rng() % n, j = rng() % n;
        while (pairCount(i, j) > 4'000'000)
            i = rng() % n, j = rng() % n;
        const std::string context = std::string(GetParam()) + " " + std::to_string(i) + "–" + std::to_string(j);
        const Eigen::Matrix3d ks[] = {Eigen::Matrix3d::Identity(), aligned[rng() % aligned.size()],
                                      partlyAlignedRotation(rng), randomRotation(rng)};
        for (const Eigen::Matrix3d& k : ks)
            expectSameAsBruteForce(geometries[i], geometries[j], k, context);
    }
}

INSTANTIATE_TEST_SUITE_P(Examples, GaussMapExample, ::testing::Values("press", "valve", "radial", "container"));

// Times both paths over the valve's catalog entries (eroded geometries, the catalog's K) and
// compares them. Minutes of brute force, hence disabled: run with
// --gtest_filter='GaussMapBenchmark*' --gtest_also_run_disabled_tests.
TEST(GaussMapBenchmark, DISABLED_ValveCatalogEntries)
{
    const Scene scene = bench::sceneFromExample(examples::generate("valve"));
    BlockingSettings settings;
    settings.broadResolution = 0;
    const BlockingModel model = preprocess(scene, settings);
    using Clock = std::chrono::steady_clock;
    double bruteSeconds = 0, indexSeconds = 0;
    struct Timing {
        std::size_t entry;
        double brute, index;
        std::size_t kept, candidates;
    };
    std::vector<Timing> timings;
    for (std::size_t e = 0; e < model.catalog.entries().size(); ++e) {
        const CatalogEntry& entry = model.catalog.entries()[e];
        const PreparedGeometry& a = model.geometries[entry.geometryA];
        const PreparedGeometry& b = model.geometries[entry.geometryB];
        const auto t0 = Clock::now();
        const EntryPrimitives brute = generatePrimitivesBruteForce(a, b, entry.relativeRotation);
        const auto t1 = Clock::now();
        const EntryPrimitives indexed = generatePrimitives(a, b, entry.relativeRotation, ungrouped());
        const auto t2 = Clock::now();
        expectIdentical(brute, indexed, "valve entry " + std::to_string(e));
        const double tb = std::chrono::duration<double>(t1 - t0).count();
        const double ti = std::chrono::duration<double>(t2 - t1).count();
        bruteSeconds += tb;
        indexSeconds += ti;
        timings.push_back({e, tb, ti, indexed.kept.total(), indexed.candidates.total()});
    }
    std::sort(timings.begin(), timings.end(), [](const Timing& x, const Timing& y) { return x.brute > y.brute; });
    std::printf("valve: %zu catalog entries, generatePrimitives brute force %.3f s, Gauss-map index %.3f s (%.1fx)\n",
                model.catalog.entries().size(), bruteSeconds, indexSeconds,
                bruteSeconds / std::max(indexSeconds, 1e-9));
    for (std::size_t i = 0; i < std::min<std::size_t>(5, timings.size()); ++i)
        std::printf("  entry %zu: %zu of %zu pairs kept, brute force %.4f s, index %.4f s (%.1fx)\n", timings[i].entry,
                    timings[i].kept, timings[i].candidates, timings[i].brute, timings[i].index,
                    timings[i].brute / std::max(timings[i].index, 1e-9));
}

}  // namespace
}  // namespace unbolt::gpu
