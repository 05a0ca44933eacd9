// The radix tree of radix_tree.h, built node by node the way the CUDA backend builds it (each
// node on its own, boxes gathered bottom up whatever order the nodes come in), is the very tree
// PrimitiveBvh's Morton build grows top down: the same boxes, leaves and primitives, node for
// node. And the primitives assembled from feature pairs (primitive_assembly.h) are those
// generation builds.
#include "test_meshes.h"

#include "unbolt/gpu/cspace_primitives.h"
#include "unbolt/gpu/prepared_geometry.h"
#include "unbolt/gpu/primitive_bvh.h"
#include "unbolt/gpu/radix_tree.h"

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace unbolt::gpu {
namespace {

// The tree the device builds, built here with its steps run over every index in turn (the inner
// boxes in an order of our choosing: the result must not depend on it).
struct DeviceLikeTree {
    std::vector<PrimitiveBvhNode> nodes;
    std::vector<PackedPrimitive> primitives;
};

DeviceLikeTree buildLikeTheDevice(const LargeVector<CSpacePrimitive>& source, std::mt19937& random)
{
    const std::uint32_t n = std::uint32_t(source.size());
    std::vector<PackedPrimitive> packed(n);
    std::vector<FloatBox> boxes(n);
    FloatBox centres = FloatBox::empty();
    double scale = 0;
    for (std::uint32_t i = 0; i < n; ++i) {
        packed[i] = packedPrimitive(source[i]);
        boxes[i] = primitiveBox(packed[i], scale);
        const float centre[3] = {boxes[i].centre(0), boxes[i].centre(1), boxes[i].centre(2)};
        centres.grow(centre);
    }
    const double pad = boxPad(scale);
    std::vector<std::uint64_t> codes(n);
    std::vector<std::uint32_t> order(n);
    for (std::uint32_t i = 0; i < n; ++i)
        codes[i] = mortonCode(boxes[i], centres);
    std::iota(order.begin(), order.end(), 0u);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t x, std::uint32_t y) { return codes[x] < codes[y]; });
    std::vector<std::uint64_t> sorted(n);
    for (std::uint32_t i = 0; i < n; ++i)
        sorted[i] = codes[order[i]];

    DeviceLikeTree tree;
    for (std::uint32_t i = 0; i < n; ++i)
        tree.primitives.push_back(packed[order[i]]);
    if (n <= kBvhLeafSize) {
        tree.nodes.push_back(leafNode(boxes.data(), order.data(), 0, n, pad));
        return tree;
    }
    const std::uint32_t inner = n - 1;
    std::vector<RadixNode> radix(inner);
    std::vector<std::uint32_t> pairUsed(inner, 7), pairSlot(inner), slotOf(inner, 0), parentOf(inner, 0),
        leafChildren(inner, 0);
    std::vector<std::uint32_t> splits(inner, 0);
    for (std::uint32_t i = 0; i < inner; ++i) {
        radix[i] = radixNode(sorted.data(), n, i);
        pairUsed[radix[i].split] = radix[i].size() > kBvhLeafSize ? 1 : 0;
        ++splits[radix[i].split];
    }
    for (std::uint32_t s = 0; s < inner; ++s)
        EXPECT_EQ(splits[s], 1u) << "split " << s << " of " << n << " keys";
    std::exclusive_scan(pairUsed.begin(), pairUsed.end(), pairSlot.begin(), 0u);
    tree.nodes.resize(1 + 2 * std::size_t(pairSlot.back() + pairUsed.back()));
    const RadixLayout layout{radix.data(),    pairSlot.data(),     slotOf.data(),
                             parentOf.data(), leafChildren.data(), tree.nodes.data()};
    std::vector<std::uint32_t> shuffled(inner);
    std::iota(shuffled.begin(), shuffled.end(), 0u);
    std::shuffle(shuffled.begin(), shuffled.end(), random);
    for (const std::uint32_t i : shuffled)
        placeChildren(layout, i, boxes.data(), order.data(), pad);
    std::vector<std::uint32_t> arrivals(inner, 0);
    const auto arrive = [&](std::uint32_t at, std::uint32_t done) {
        return std::exchange(arrivals[at], arrivals[at] + done);
    };
    const auto loadBox = [](const PrimitiveBvhNode* node, PrimitiveBvhNode& out) { out = *node; };
    std::shuffle(shuffled.begin(), shuffled.end(), random);
    for (const std::uint32_t i : shuffled)
        completeUpwards(layout, i, arrive, loadBox);
    return tree;
}

bool sameBytes(const double* x, const double* y, std::size_t count)
{
    return std::memcmp(x, y, count * sizeof(double)) == 0;
}

// Walks both trees from their roots: the same boxes, the same leaves and the same primitives in
// them, child by child.
void expectSameTree(const PrimitiveBvh& expected, std::uint32_t e, const DeviceLikeTree& actual, std::uint32_t a,
                    const std::string& context, std::size_t& leafPrimitives)
{
    ASSERT_LT(e, expected.nodes().size()) << context;
    ASSERT_LT(a, actual.nodes.size()) << context;
    const PrimitiveBvhNode& x = expected.nodes()[e];
    const PrimitiveBvhNode& y = actual.nodes[a];
    ASSERT_TRUE(sameBytes(x.lo, y.lo, 3) && sameBytes(x.hi, y.hi, 3)) << context << ": node " << e << " / " << a;
    ASSERT_EQ(x.count, y.count) << context << ": node " << e << " / " << a;
    if (x.count > 0) {
        ASSERT_EQ(x.first, y.first) << context;
        for (std::uint32_t i = x.first; i < x.first + x.count; ++i)
            ASSERT_EQ(
                std::memcmp(&expected.primitives()[i], &actual.primitives[i], offsetof(PackedPrimitive, twoSided) + 1),
                0)
                << context << ": primitive " << i;
        leafPrimitives += x.count;
        return;
    }
    expectSameTree(expected, x.first, actual, y.first, context, leafPrimitives);
    expectSameTree(expected, x.first + 1, actual, y.first + 1, context, leafPrimitives);
}

// Random triangles and parallelograms: corners on a coarse grid (many equal Morton codes, whole
// runs of them) or anywhere, and some repeated outright.
LargeVector<CSpacePrimitive> randomPrimitives(std::size_t count, bool coarse, std::mt19937& random)
{
    std::uniform_real_distribution<double> anywhere(-3.0, 5.0);
    std::uniform_int_distribution<int> grid(-2, 2);
    LargeVector<CSpacePrimitive> out;
    while (out.size() < count) {
        if (!out.empty() && random() % 5 == 0) {
            out.push_back(out[random() % out.size()]);
            continue;
        }
        CSpacePrimitive p;
        p.kind = random() % 3 == 0 ? PrimitiveKind::EdgeEdge : PrimitiveKind::FaceVertex;
        const Eigen::Vector3d base = coarse ? Eigen::Vector3d(grid(random), grid(random), grid(random))
                                            : Eigen::Vector3d(anywhere(random), anywhere(random), anywhere(random));
        for (Eigen::Vector3d& c : p.corners)
            c = base + (coarse ? 0.25 : 0.5) * Eigen::Vector3d(anywhere(random), anywhere(random), anywhere(random));
        if (p.kind != PrimitiveKind::EdgeEdge)
            p.corners[3] = p.corners[2];
        p.normal = (p.corners[1] - p.corners[0]).cross(p.corners[2] - p.corners[0]).normalized();
        p.twoSided = random() % 4 == 0;
        out.push_back(p);
    }
    return out;
}

TEST(RadixTree, NodeByNodeIsTheMortonTreeGrownTopDown)
{
    std::mt19937 random(1234);
    for (const bool coarse : {true, false})
        for (const std::size_t count : {1, 2, 3, 4, 5, 6, 9, 17, 64, 333, 1000, 4097}) {
            const LargeVector<CSpacePrimitive> primitives = randomPrimitives(count, coarse, random);
            // Subtrees grown apart above 100 primitives: the same tree as one grown whole.
            for (const std::size_t parallelAbove : {std::size_t(100), PrimitiveBvh::kParallelAbove}) {
                const std::string context = std::to_string(count) + (coarse ? " coarse" : " scattered") +
                                            " primitives, subtrees above " + std::to_string(parallelAbove);
                const PrimitiveBvh expected(primitives, BvhBuild::Morton, parallelAbove);
                const DeviceLikeTree actual = buildLikeTheDevice(primitives, random);
                std::size_t leafPrimitives = 0;
                expectSameTree(expected, 0, actual, 0, context, leafPrimitives);
                EXPECT_EQ(leafPrimitives, count) << context;
            }
        }
}

TEST(RadixTree, AllCodesEqualSplitAtThePositionsHighestBit)
{
    // Every key the same code: the tree over positions alone, as the top-down build splits it.
    std::vector<std::uint64_t> codes(13, 42);
    const RadixNode root = radixNode(codes.data(), 13, 0);
    EXPECT_EQ(root.first, 0u);
    EXPECT_EQ(root.last, 12u);
    EXPECT_EQ(root.split + 1, equalCodesSplit(0, 13));
    EXPECT_EQ(equalCodesSplit(0, 13), 8u);
    EXPECT_EQ(equalCodesSplit(8, 13), 12u);
    EXPECT_EQ(equalCodesSplit(3, 5), 4u);
}

// Primitive by primitive, what the device assembles from the pairs and covers it is given.
void expectAssembledAsGenerated(const PreparedGeometry& a, const PreparedGeometry& b, const Eigen::Matrix3d& k,
                                const std::string& context)
{
    const EntryPrimitives generated = generatePrimitives(a, b, k);
    std::optional<EntryFeaturePairs> pairs = findFeaturePairs(a, b, k);
    ASSERT_TRUE(pairs) << context;
    ASSERT_EQ(pairs->size(), generated.primitives.size()) << context;
    AssemblyInput in;
    in.arrays = pairs->arrays(a, b);
    std::vector<FeaturePair> all;
    for (const auto& chunks : pairs->pairs)
        for (const LargeVector<FeaturePair>& chunk : chunks)
            all.insert(all.end(), chunk.begin(), chunk.end());
    std::vector<PackedPrimitive> covers;
    for (const CSpacePrimitive& p : pairs->covers)
        covers.push_back(packedPrimitive(p));
    in.pairs = all.data();
    in.faceVertexCount = pairs->pairCount(PrimitiveKind::FaceVertex);
    in.vertexFaceCount = pairs->pairCount(PrimitiveKind::VertexFace);
    in.edgeEdgeCount = pairs->pairCount(PrimitiveKind::EdgeEdge);
    in.covers = covers.data();
    in.coverCount = covers.size();
    ASSERT_EQ(in.size(), generated.primitives.size()) << context;
    for (std::size_t i = 0; i < in.size(); ++i) {
        PackedPrimitive p;
        assemblePrimitive(in, i, p);
        const PackedPrimitive expected = packedPrimitive(generated.primitives[i]);
        ASSERT_EQ(std::memcmp(&p, &expected, offsetof(PackedPrimitive, twoSided) + 1), 0)
            << context << ": primitive " << i;
    }
}

TEST(RadixTree, AssembledFeaturePairsAreTheGeneratedPrimitives)
{
    const PreparedGeometry block = prepareGeometry(test::box({-0.5, -0.3, 0}, {0.5, 0.3, 0.4}), true, 0);
    const PreparedGeometry rod = prepareGeometry(test::cylinder(0.2, -0.6, 0.6, 24), true, 0);
    const Eigen::Matrix3d tilted = Eigen::AngleAxisd(0.3, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    expectAssembledAsGenerated(block, rod, tilted, "block, tilted rod");
    EXPECT_GT(findFeaturePairs(block, rod, tilted)->pairCount(PrimitiveKind::EdgeEdge), 0u);
    // Square faces tied to each other: their covers come after the pairs.
    const Eigen::Matrix3d quarter = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    const std::optional<EntryFeaturePairs> tied = findFeaturePairs(block, block, quarter);
    ASSERT_TRUE(tied);
    EXPECT_GT(tied->covers.size(), 0u);
    expectAssembledAsGenerated(block, block, quarter, "block, block turned a quarter");
}

}  // namespace
}  // namespace unbolt::gpu
