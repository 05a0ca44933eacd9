// The primitive BVH (see primitive_bvh.h).
#include "unbolt/gpu/primitive_bvh.h"

#include "unbolt/gpu/radix_tree.h"

#include "unbolt/gpu/thread_pool.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <functional>
#include <limits>
#include <utility>

namespace unbolt::gpu {
namespace {

constexpr std::uint32_t kLeafSize = kBvhLeafSize;
constexpr int kBins = 16;

// The tree is built on single-precision boxes rounded outward (radix_tree.h), a third the size.
struct Box : FloatBox {
    static Box empty() { return {FloatBox::empty()}; }
    double halfArea() const
    {
        const double x = double(hi[0]) - lo[0], y = double(hi[1]) - lo[1], z = double(hi[2]) - lo[2];
        return x * y + y * z + z * x;
    }
    int longestAxis() const
    {
        int axis = 0;
        for (int k = 1; k < 3; ++k)
            if (hi[k] - lo[k] > hi[axis] - lo[axis])
                axis = k;
        return axis;
    }
};

struct BuildItem {
    Box box;
    std::uint32_t index;

    // Twice the centre (only ever compared).
    float centre(int axis) const { return box.centre(axis); }
    void centre(float c[3]) const
    {
        for (int k = 0; k < 3; ++k)
            c[k] = centre(k);
    }
};

// Items [begin, end) of one node, the union of their boxes and the bounds of their centres.
struct Range {
    std::uint32_t begin, end;
    Box box, centres;
    std::uint32_t size() const { return end - begin; }
};

// Ranges grown item by item.
struct RangeBounds {
    Box box = Box::empty(), centres = Box::empty();

    void grow(const BuildItem& item)
    {
        float c[3];
        item.centre(c);
        box.grow(item.box);
        centres.grow(c);
    }
    Range range(std::uint32_t begin, std::uint32_t end) const { return {begin, end, box, centres}; }
};

// The bounds of the items of [begin, end).
Range measured(const LargeVector<BuildItem>& items, std::uint32_t begin, std::uint32_t end)
{
    RangeBounds bounds;
    for (std::uint32_t i = begin; i < end; ++i)
        bounds.grow(items[i]);
    return bounds.range(begin, end);
}

// std::partition's own swaps (libstdc++'s, for bidirectional iterators: the trees stay as they
// were), measuring each side on the way instead of in two more passes.
template <typename Left>
std::pair<Range, Range> partitioned(LargeVector<BuildItem>& items, const Range& range, Left left)
{
    RangeBounds lower, upper;
    std::uint32_t first = range.begin, last = range.end;
    while (true) {
        for (; first != last && left(items[first]); ++first)
            lower.grow(items[first]);
        if (first == last)
            break;
        for (--last; first != last && !left(items[last]); --last)
            upper.grow(items[last]);
        if (first == last) {
            upper.grow(items[first]);  // where the first loop stopped
            break;
        }
        std::swap(items[first], items[last]);
        lower.grow(items[first++]);
        upper.grow(items[last]);
    }
    return {lower.range(range.begin, first), upper.range(first, range.end)};
}

// Splits `range` in two by the binned surface-area heuristic along the longest axis of its
// centres, or at the median of that axis when no plane separates them.
std::pair<Range, Range> split(LargeVector<BuildItem>& items, const Range& range)
{
    const int axis = range.centres.longestAxis();
    const float origin = range.centres.lo[axis];
    const float extent = range.centres.hi[axis] - origin;
    const float binsPerLength = float(kBins) / extent;
    const auto binOf = [&](const BuildItem& item) {
        const float t = (item.centre(axis) - origin) * binsPerLength;
        return t >= float(kBins - 1) ? kBins - 1 : t > 0 ? int(t) : 0;  // NaN: bin 0
    };
    int bestPlane = -1;
    if (extent > 0 && std::isfinite(binsPerLength)) {
        Box bins[kBins];
        std::uint32_t counts[kBins] = {};
        for (Box& b : bins)
            b = Box::empty();
        for (std::uint32_t i = range.begin; i < range.end; ++i) {
            const int b = binOf(items[i]);
            bins[b].grow(items[i].box);
            ++counts[b];
        }
        // Costs of the planes after bins 0 … kBins − 2, from both sides.
        double rightCost[kBins];
        Box right = Box::empty();
        std::uint32_t rightCount = 0;
        for (int b = kBins - 1; b > 0; --b) {
            right.grow(bins[b]);
            rightCount += counts[b];
            rightCost[b - 1] = rightCount ? double(rightCount) * right.halfArea() : 0;
        }
        Box left = Box::empty();
        std::uint32_t leftCount = 0;
        double bestCost = std::numeric_limits<double>::infinity();
        for (int b = 0; b + 1 < kBins; ++b) {
            left.grow(bins[b]);
            leftCount += counts[b];
            if (leftCount == 0 || leftCount == range.size())
                continue;
            const double cost = double(leftCount) * left.halfArea() + rightCost[b];
            if (cost < bestCost) {
                bestCost = cost;
                bestPlane = b;
            }
        }
    }
    if (bestPlane >= 0)
        return partitioned(items, range, [&](const BuildItem& item) { return binOf(item) <= bestPlane; });
    // No useful plane (all centres in one bin): split at the median.
    const std::uint32_t middle = range.begin + range.size() / 2;
    std::nth_element(items.begin() + range.begin, items.begin() + middle, items.begin() + range.end,
                     [axis](const BuildItem& x, const BuildItem& y) {
                         return x.centre(axis) != y.centre(axis) ? x.centre(axis) < y.centre(axis) : x.index < y.index;
                     });
    return {measured(items, range.begin, middle), measured(items, middle, range.end)};
}

// A tree of more primitives than BvhThreading::parallelAbove is built on threads of its own: the
// top levels on one thread until no range holds more than a 64th of the primitives, the subtrees
// below in parallel, each into nodes of its own that are then appended. The cut depends on the
// primitives alone, never on the number of threads, so every machine builds the same tree; a
// smaller tree is built as one subtree (the layout single-threaded builds always had).
constexpr std::uint32_t kSubtreesPerTree = 64;
// Chunks of the per-primitive passes.
constexpr std::size_t kItemsPerChunk = std::size_t(1) << 16;

// How one tree is built: on how many threads, and the most primitives of a subtree grown apart.
struct BuildPlan {
    unsigned threads;
    std::uint32_t subtreeItems;

    BuildPlan(std::size_t primitives, std::size_t parallelAbove)
        : threads(primitives > parallelAbove ? usableCores() : 1),
          subtreeItems(std::uint32_t(primitives > parallelAbove ? primitives / kSubtreesPerTree : primitives))
    {
    }
    // body(begin, end) over [0, count) in fixed chunks.
    void forEachChunk(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body) const
    {
        forEachChunkOnOwnThreads(count, kItemsPerChunk, threads, body);
    }
};

// A node's slot and what it will hold, while a tree grows top down.
template <typename Items>
struct NodeTask {
    std::uint32_t node;
    Items items;
};

// Grows the tree below `root` depth first into `nodes` (the root's slot exists): a task of at
// most kLeafSize items becomes a leaf, the others split in two (split(items) → children's items)
// with their children's slots side by side after every earlier node. settle(node, items) sets
// what a node knows of its items (its box where known, and a leaf's range). Tasks of at most
// `subtreeItems` items other than the root are not grown but left in `subtrees` (when given).
template <typename Items, typename Split, typename Settle>
void growTree(LargeVector<PrimitiveBvhNode>& nodes, NodeTask<Items> root, std::uint32_t subtreeItems, Split split,
              Settle settle, std::vector<NodeTask<Items>>* subtrees)
{
    std::vector<NodeTask<Items>> tasks{root};
    while (!tasks.empty()) {
        const NodeTask<Items> task = tasks.back();
        tasks.pop_back();
        const std::uint32_t size = task.items.size();
        if (subtrees && size <= subtreeItems && task.node != root.node) {
            subtrees->push_back(task);
            continue;
        }
        PrimitiveBvhNode node{};
        settle(node, task.items);
        if (size <= kLeafSize) {
            node.first = task.items.begin;
            node.count = size;
            nodes[task.node] = node;
            continue;
        }
        const auto [left, right] = split(task.items);
        node.first = std::uint32_t(nodes.size());
        node.count = 0;
        nodes[task.node] = node;
        nodes.emplace_back();
        nodes.emplace_back();
        tasks.push_back({node.first, left});
        tasks.push_back({node.first + 1, right});
    }
}

// Builds the tree of the items `root` holds: grow(nodes, task, subtrees) grows a task's tree
// (collecting subtrees where `subtrees` is given) and finish(nodes, end) completes nodes
// [0, end) once all below them are (their boxes, bottom up). Big trees grow their top on this thread and their subtrees
// in parallel.
template <typename Items, typename Grow, typename Finish>
void buildTree(LargeVector<PrimitiveBvhNode>& nodes, const Items& root, const BuildPlan& plan, Grow grow, Finish finish)
{
    nodes.emplace_back();
    if (plan.subtreeItems >= root.size()) {
        grow(nodes, NodeTask<Items>{0, root}, nullptr);
        finish(nodes, nodes.size());
        return;
    }
    std::vector<NodeTask<Items>> subtrees;
    grow(nodes, NodeTask<Items>{0, root}, &subtrees);
    const std::size_t top = nodes.size();
    std::vector<LargeVector<PrimitiveBvhNode>> built(subtrees.size());
    forEachChunkOnOwnThreads(subtrees.size(), 1, plan.threads, [&](std::size_t begin, std::size_t end) {
        for (std::size_t t = begin; t < end; ++t) {
            LargeVector<PrimitiveBvhNode>& local = built[t];
            local.reserve(std::size_t(subtrees[t].items.size()) / 2 + 2);
            local.emplace_back();
            grow(local, NodeTask<Items>{0, subtrees[t].items}, nullptr);
            finish(local, local.size());
        }
    });
    // Each subtree's root goes to its slot, its other nodes after the top, children renumbered.
    std::size_t total = top;
    for (const auto& local : built)
        total += local.size() - 1;
    nodes.reserve(total);
    for (std::size_t t = 0; t < subtrees.size(); ++t) {
        const std::uint32_t base = std::uint32_t(nodes.size()) - 1;  // local index i ≥ 1 → base + i
        const auto renumbered = [base](PrimitiveBvhNode node) {
            if (node.count == 0)
                node.first += base;
            return node;
        };
        nodes[subtrees[t].node] = renumbered(built[t][0]);
        for (std::size_t i = 1; i < built[t].size(); ++i)
            nodes.push_back(renumbered(built[t][i]));
        LargeVector<PrimitiveBvhNode>().swap(built[t]);
    }
    finish(nodes, top);
}

// The tree of binned surface-area splits, top down; every node's box is its range's.
void buildSurfaceAreaTree(LargeVector<BuildItem>& items, const Range& root, double pad, const BuildPlan& plan,
                          LargeVector<PrimitiveBvhNode>& nodes)
{
    const auto grow = [&](LargeVector<PrimitiveBvhNode>& into, NodeTask<Range> task,
                          std::vector<NodeTask<Range>>* subtrees) {
        growTree(
            into, task, plan.subtreeItems, [&](const Range& range) { return split(items, range); },
            [&](PrimitiveBvhNode& node, const Range& range) { setNodeBox(node, range.box, pad); }, subtrees);
    };
    buildTree(nodes, root, plan, grow, [](LargeVector<PrimitiveBvhNode>&, std::size_t) {});
}

using MortonKey = std::pair<std::uint64_t, std::uint32_t>;  // (code, item)

// Sorts keys by code, ties in item order: what std::sort of the pairs gives, since items come
// numbered in order. Least significant digit first, 11 bits a pass over the 63-bit codes; each
// pass counts digits per chunk of keys and scatters the chunks in parallel, every chunk from
// its own offsets, so the passes stay stable.
void sortByCode(LargeVector<MortonKey>& keys, const BuildPlan& plan)
{
    constexpr int kDigitBits = 11;
    constexpr std::size_t kDigits = std::size_t(1) << kDigitBits;
    constexpr std::uint64_t kDigitMask = kDigits - 1;
    const std::size_t n = keys.size();
    const std::size_t chunks = (n + kItemsPerChunk - 1) / kItemsPerChunk;
    LargeVector<MortonKey> sorted(n);
    std::vector<std::uint32_t> starts(chunks * kDigits);  // chunk c's first slot of digit d: [c·kDigits + d]
    for (int shift = 0; shift < 63; shift += kDigitBits) {
        const auto digit = [shift](const MortonKey& key) { return std::size_t(key.first >> shift & kDigitMask); };
        plan.forEachChunk(n, [&](std::size_t begin, std::size_t end) {
            std::uint32_t* counts = starts.data() + begin / kItemsPerChunk * kDigits;
            std::fill(counts, counts + kDigits, 0);
            for (std::size_t i = begin; i < end; ++i)
                ++counts[digit(keys[i])];
        });
        std::uint32_t start = 0;
        bool oneDigit = false;
        for (std::size_t d = 0; d < kDigits; ++d) {
            const std::uint32_t digitStart = start;
            for (std::size_t c = 0; c < chunks; ++c)
                start += std::exchange(starts[c * kDigits + d], start);
            oneDigit = oneDigit || start - digitStart == n;
        }
        if (oneDigit)
            continue;  // one digit for all: the order stays
        plan.forEachChunk(n, [&](std::size_t begin, std::size_t end) {
            std::uint32_t* next = starts.data() + begin / kItemsPerChunk * kDigits;
            for (std::size_t i = begin; i < end; ++i)
                sorted[next[digit(keys[i])]++] = keys[i];
        });
        keys.swap(sorted);
    }
}

// Items [begin, end) of a Morton-ordered node.
struct KeyRange {
    std::uint32_t begin, end;
    std::uint32_t size() const { return end - begin; }
};

// The tree of items sorted along a Morton curve through their centres: each node splits where
// the highest bit of its codes changes (or, where they are all equal, where the highest bit of
// their positions does), and boxes are gathered bottom-up: the radix tree of radix_tree.h, which
// the CUDA backend builds node by node. Linear work after the sort, where surface-area splits
// take a pass over the items per level.
void buildMortonTree(LargeVector<BuildItem>& items, const Range& root, double pad, const BuildPlan& plan,
                     LargeVector<PrimitiveBvhNode>& nodes)
{
    const std::uint32_t n = std::uint32_t(items.size());
    LargeVector<MortonKey> keys(n);
    plan.forEachChunk(n, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
            keys[i] = {mortonCode(items[i].box, root.centres), std::uint32_t(i)};
        }
    });
    sortByCode(keys, plan);
    {
        LargeVector<BuildItem> sorted(n);
        plan.forEachChunk(n, [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i)
                sorted[i] = items[keys[i].second];
        });
        items = std::move(sorted);
    }
    const auto split = [&](const KeyRange& range) {
        const std::uint64_t first = keys[range.begin].first, last = keys[range.end - 1].first;
        std::uint32_t middle = equalCodesSplit(range.begin, range.end);
        if (first != last) {
            const std::uint64_t bit = std::uint64_t(1) << (63 - std::countl_zero(first ^ last));
            middle = std::uint32_t(std::partition_point(keys.begin() + range.begin, keys.begin() + range.end,
                                                        [bit](const auto& key) { return !(key.first & bit); }) -
                                   keys.begin());
        }
        return std::pair{KeyRange{range.begin, middle}, KeyRange{middle, range.end}};
    };
    const auto settle = [&](PrimitiveBvhNode& node, const KeyRange& range) {
        if (range.size() <= kLeafSize)
            setNodeBox(node, measured(items, range.begin, range.end).box, pad);
    };
    const auto grow = [&](LargeVector<PrimitiveBvhNode>& into, NodeTask<KeyRange> task,
                          std::vector<NodeTask<KeyRange>>* subtrees) {
        growTree(into, task, plan.subtreeItems, split, settle, subtrees);
    };
    // Children come after their parent: one sweep from the back fills every inner box.
    const auto innerBoxes = [](LargeVector<PrimitiveBvhNode>& into, std::size_t end) {
        for (std::size_t i = end; i-- > 0;) {
            PrimitiveBvhNode& node = into[i];
            if (node.count > 0)
                continue;
            mergeNodeBoxes(node, into[node.first], into[node.first + 1]);
        }
    };
    buildTree(nodes, KeyRange{0, n}, plan, grow, innerBoxes);
}

// The bounds of all items, measured in chunks (boxes only grow, so the order does not matter).
Range measuredAll(const LargeVector<BuildItem>& items, const BuildPlan& plan)
{
    const std::size_t n = items.size();
    std::vector<RangeBounds> chunks((n + kItemsPerChunk - 1) / kItemsPerChunk);
    plan.forEachChunk(n, [&](std::size_t begin, std::size_t end) {
        RangeBounds& bounds = chunks[begin / kItemsPerChunk];
        for (std::size_t i = begin; i < end; ++i)
            bounds.grow(items[i]);
    });
    RangeBounds all;
    for (const RangeBounds& chunk : chunks) {
        all.box.grow(chunk.box);
        all.centres.grow(chunk.centres);
    }
    return all.range(0, std::uint32_t(n));
}

}  // namespace

PackedPrimitive packedPrimitive(const CSpacePrimitive& source)
{
    PackedPrimitive p;
    for (int c = 0; c < 4; ++c)
        for (int k = 0; k < 3; ++k)
            p.corners[c][k] = source.corners[std::size_t(c)][k];
    for (int k = 0; k < 3; ++k)
        p.normal[k] = source.normal[k];
    p.cornerCount = std::uint8_t(source.cornerCount());
    p.twoSided = source.twoSided ? 1 : 0;
    return p;
}

PrimitiveBvh::PrimitiveBvh(LargeVector<CSpacePrimitive> primitives, BvhBuild build, std::size_t parallelAbove)
{
    const std::size_t n = primitives.size();
    if (n == 0)
        return;
    const BuildPlan plan(n, parallelAbove);
    LargeVector<BuildItem> items(n);
    std::vector<double> scales((n + kItemsPerChunk - 1) / kItemsPerChunk, 0.0);
    plan.forEachChunk(n, [&](std::size_t begin, std::size_t end) {
        double& scale = scales[begin / kItemsPerChunk];
        for (std::size_t i = begin; i < end; ++i) {
            items[i] = {{primitiveBox(packedPrimitive(primitives[i]), scale)}, std::uint32_t(i)};
        }
    });
    const double pad = boxPad(*std::max_element(scales.begin(), scales.end()));

    const Range root = measuredAll(items, plan);
    m_nodes.reserve(n + 2);  // surface-area splits leave about 0.65 nodes per primitive
    if (build == BvhBuild::Morton)
        buildMortonTree(items, root, pad, plan, m_nodes);
    else
        buildSurfaceAreaTree(items, root, pad, plan, m_nodes);

    // Packed in leaf order; the input goes when the constructor returns.
    m_primitives.resize(n);
    plan.forEachChunk(n, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i)
            m_primitives[i] = packedPrimitive(primitives[items[i].index]);
    });
}

double PrimitiveBvh::traverse(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double maxT,
                              Culling culling, bool first) const
{
    const double o[3] = {origin.x(), origin.y(), origin.z()};
    const double d[3] = {direction.x(), direction.y(), direction.z()};
    return traverseBvh(m_nodes.data(), m_primitives.data(), o, d, maxT, culling, first,
                       std::numeric_limits<double>::infinity());
}

void PrimitiveBvh::answer(const RayQuery* queries, std::size_t count, double* results) const
{
    const double infinity = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < count; ++i) {
        if (empty())
            results[i] = queries[i].mode == RayMode::CoverageAny ? 0.0 : infinity;
        else
            results[i] = answerRay(m_nodes.data(), m_primitives.data(), queries[i], infinity);
    }
}

bool PrimitiveBvh::anyHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, Culling culling) const
{
    return !empty() && traverse(origin, direction, std::numeric_limits<double>::infinity(), culling, false) <
                           std::numeric_limits<double>::infinity();
}

double PrimitiveBvh::firstHit(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, Culling culling) const
{
    if (empty())
        return std::numeric_limits<double>::infinity();
    return traverse(origin, direction, std::numeric_limits<double>::infinity(), culling, true);
}

bool PrimitiveBvh::hitWithin(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double maxT,
                             Culling culling) const
{
    return !empty() && traverse(origin, direction, maxT, culling, false) < std::numeric_limits<double>::infinity();
}

}  // namespace unbolt::gpu
