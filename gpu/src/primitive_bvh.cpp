// The primitive BVH (see primitive_bvh.h).
#include "unbolt/gpu/primitive_bvh.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <utility>

namespace unbolt::gpu {
namespace {

constexpr std::uint32_t kLeafSize = 4;
constexpr int kBins = 16;

// Single-precision bounds, rounded outward: the tree is built on boxes of a third the size, and a
// box that only grows can never lose a hit. The tree's shape only changes how fast a ray is
// answered, never the answer.
float below(double x)
{
    const float f = float(x);
    return double(f) > x ? std::nextafter(f, -std::numeric_limits<float>::infinity()) : f;
}
float above(double x)
{
    const float f = float(x);
    return double(f) < x ? std::nextafter(f, std::numeric_limits<float>::infinity()) : f;
}

struct Box {
    float lo[3], hi[3];

    static Box empty()
    {
        Box b;
        for (int k = 0; k < 3; ++k) {
            b.lo[k] = std::numeric_limits<float>::infinity();
            b.hi[k] = -std::numeric_limits<float>::infinity();
        }
        return b;
    }
    void grow(const Box& o)
    {
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], o.lo[k]);
            hi[k] = std::max(hi[k], o.hi[k]);
        }
    }
    void grow(const float p[3])
    {
        for (int k = 0; k < 3; ++k) {
            lo[k] = std::min(lo[k], p[k]);
            hi[k] = std::max(hi[k], p[k]);
        }
    }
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
    float centre(int axis) const { return box.lo[axis] + box.hi[axis]; }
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

PackedPrimitive packed(const CSpacePrimitive& source)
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

// A node's box: the items' single-precision bounds grown by `pad` in double precision.
void setNodeBox(PrimitiveBvhNode& node, const Box& box, double pad)
{
    for (int k = 0; k < 3; ++k) {
        node.lo[k] = double(box.lo[k]) - pad;
        node.hi[k] = double(box.hi[k]) + pad;
    }
}

// The tree of binned surface-area splits, top down.
void buildSurfaceAreaTree(LargeVector<BuildItem>& items, double pad, LargeVector<PrimitiveBvhNode>& nodes)
{
    struct Task {
        std::uint32_t node;
        Range range;
    };
    std::vector<Task> tasks{{0, measured(items, 0, std::uint32_t(items.size()))}};
    nodes.emplace_back();
    while (!tasks.empty()) {
        const Task task = tasks.back();
        tasks.pop_back();
        PrimitiveBvhNode node{};
        setNodeBox(node, task.range.box, pad);
        if (task.range.size() <= kLeafSize) {
            node.first = task.range.begin;
            node.count = task.range.size();
            nodes[task.node] = node;
            continue;
        }
        const auto [left, right] = split(items, task.range);
        node.first = std::uint32_t(nodes.size());
        node.count = 0;
        nodes[task.node] = node;
        nodes.emplace_back();
        nodes.emplace_back();
        tasks.push_back({node.first, left});
        tasks.push_back({node.first + 1, right});
    }
}

// Bits 0, 3, 6, … of the result are those of x (21 bits).
std::uint64_t spreadBits(std::uint64_t x)
{
    x &= 0x1fffff;
    x = (x | x << 32) & 0x1f00000000ffffULL;
    x = (x | x << 16) & 0x1f0000ff0000ffULL;
    x = (x | x << 8) & 0x100f00f00f00f00fULL;
    x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
    x = (x | x << 2) & 0x1249249249249249ULL;
    return x;
}

using MortonKey = std::pair<std::uint64_t, std::uint32_t>;  // (code, item)

// Sorts keys by code, ties in item order: what std::sort of the pairs gives, since items come
// numbered in order. Least significant digit first, 11 bits a pass over the 63-bit codes.
void sortByCode(LargeVector<MortonKey>& keys)
{
    constexpr int kDigitBits = 11;
    constexpr std::uint64_t kDigitMask = (std::uint64_t(1) << kDigitBits) - 1;
    LargeVector<MortonKey> sorted(keys.size());
    std::vector<std::uint32_t> starts(std::size_t(kDigitMask) + 1);
    for (int shift = 0; shift < 63; shift += kDigitBits) {
        std::fill(starts.begin(), starts.end(), 0);
        for (const MortonKey& key : keys)
            ++starts[(key.first >> shift) & kDigitMask];
        if (std::find(starts.begin(), starts.end(), keys.size()) != starts.end())
            continue;  // one digit for all: the order stays
        std::uint32_t start = 0;
        for (std::uint32_t& s : starts)
            start += std::exchange(s, start);
        for (const MortonKey& key : keys)
            sorted[starts[(key.first >> shift) & kDigitMask]++] = key;
        keys.swap(sorted);
    }
}

// The tree of items sorted along a Morton curve through their centres: each node splits where
// the highest bit of its codes changes (or at the middle where they are all equal), and boxes
// are gathered bottom-up. Linear work after the sort, where surface-area splits take a pass
// over the items per level.
void buildMortonTree(LargeVector<BuildItem>& items, double pad, LargeVector<PrimitiveBvhNode>& nodes)
{
    const std::uint32_t n = std::uint32_t(items.size());
    const Range root = measured(items, 0, n);
    LargeVector<MortonKey> keys;
    keys.reserve(n);
    for (std::uint32_t i = 0; i < n; ++i) {
        float c[3];
        items[i].centre(c);
        std::uint64_t code = 0;
        for (int k = 0; k < 3; ++k) {
            const float extent = root.centres.hi[k] - root.centres.lo[k];
            const double unit = extent > 0 ? double(c[k] - root.centres.lo[k]) / double(extent) : 0.0;
            const double cell = (unit > 0 ? std::min(unit, 1.0) : 0.0) * double((1u << 21) - 1);  // NaN: 0
            code |= spreadBits(std::uint64_t(cell)) << k;
        }
        keys.emplace_back(code, i);
    }
    sortByCode(keys);
    {
        LargeVector<BuildItem> sorted;
        sorted.reserve(n);
        for (const auto& key : keys)
            sorted.push_back(items[key.second]);
        items = std::move(sorted);
    }
    struct Task {
        std::uint32_t node, begin, end;
    };
    std::vector<Task> tasks{{0, 0, n}};
    nodes.emplace_back();
    while (!tasks.empty()) {
        const Task task = tasks.back();
        tasks.pop_back();
        PrimitiveBvhNode& node = nodes[task.node];
        if (task.end - task.begin <= kLeafSize) {
            node.first = task.begin;
            node.count = task.end - task.begin;
            setNodeBox(node, measured(items, task.begin, task.end).box, pad);
            continue;
        }
        const std::uint64_t first = keys[task.begin].first, last = keys[task.end - 1].first;
        std::uint32_t middle = task.begin + (task.end - task.begin) / 2;
        if (first != last) {
            const std::uint64_t bit = std::uint64_t(1) << (63 - std::countl_zero(first ^ last));
            middle = std::uint32_t(std::partition_point(keys.begin() + task.begin, keys.begin() + task.end,
                                                        [bit](const auto& key) { return !(key.first & bit); }) -
                                   keys.begin());
        }
        node.first = std::uint32_t(nodes.size());
        node.count = 0;
        nodes.emplace_back();
        nodes.emplace_back();
        tasks.push_back({node.first, task.begin, middle});
        tasks.push_back({node.first + 1, middle, task.end});
    }
    // Children come after their parent: one sweep from the back fills every inner box.
    for (std::size_t i = nodes.size(); i-- > 0;) {
        PrimitiveBvhNode& node = nodes[i];
        if (node.count > 0)
            continue;
        const PrimitiveBvhNode &left = nodes[node.first], &right = nodes[node.first + 1];
        for (int k = 0; k < 3; ++k) {
            node.lo[k] = std::min(left.lo[k], right.lo[k]);
            node.hi[k] = std::max(left.hi[k], right.hi[k]);
        }
    }
}

}  // namespace

PrimitiveBvh::PrimitiveBvh(LargeVector<CSpacePrimitive> primitives, BvhBuild build)
{
    const std::size_t n = primitives.size();
    if (n == 0)
        return;
    LargeVector<BuildItem> items;
    items.reserve(n);  // not value-initialised: every item is written
    double scale = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const CSpacePrimitive& p = primitives[i];
        Eigen::Vector3d lo = p.corners[0], hi = p.corners[0];
        for (int c = 1; c < p.cornerCount(); ++c) {
            lo = lo.cwiseMin(p.corners[std::size_t(c)]);
            hi = hi.cwiseMax(p.corners[std::size_t(c)]);
        }
        BuildItem item;
        item.index = std::uint32_t(i);
        for (int k = 0; k < 3; ++k) {
            item.box.lo[k] = below(lo[k]);
            item.box.hi[k] = above(hi[k]);
            scale = std::max({scale, std::abs(lo[k]), std::abs(hi[k])});
        }
        items.push_back(item);
    }
    // Boxes grow by a hair more so that rounding in the slab test can never lose a hit.
    const double pad = 1e-12 * std::max(scale, 1e-300);

    m_nodes.reserve(n + 2);  // surface-area splits leave about 0.65 nodes per primitive
    if (build == BvhBuild::Morton)
        buildMortonTree(items, pad, m_nodes);
    else
        buildSurfaceAreaTree(items, pad, m_nodes);

    // Packed in leaf order; the input goes when the constructor returns.
    m_primitives.reserve(n);
    for (const BuildItem& item : items)
        m_primitives.push_back(packed(primitives[item.index]));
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
