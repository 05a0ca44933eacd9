// The primitive BVH (see primitive_bvh.h).
#include "unbolt/gpu/primitive_bvh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace unbolt::gpu {
namespace {

constexpr std::uint32_t kLeafSize = 4;

struct BuildItem {
    double lo[3], hi[3], centre[3];
    std::uint32_t index;
};

constexpr int kBins = 16;

double halfArea(const double lo[3], const double hi[3])
{
    const double x = hi[0] - lo[0], y = hi[1] - lo[1], z = hi[2] - lo[2];
    return x * y + y * z + z * x;
}

// The binned surface-area split of items [begin, end) (centres within [clo, chi]): partitions
// them and returns the first item of the right side, or begin when no plane separates them.
// The tree's shape only changes how fast a ray is answered, never the answer.
std::uint32_t sahSplit(std::vector<BuildItem>& items, std::uint32_t begin, std::uint32_t end, const double clo[3],
                       const double chi[3])
{
    struct Bin {
        double lo[3], hi[3];
        std::uint32_t count = 0;
        void clear()
        {
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::numeric_limits<double>::infinity();
                hi[k] = -lo[k];
            }
            count = 0;
        }
        void add(const double l[3], const double h[3], std::uint32_t n)
        {
            for (int k = 0; k < 3; ++k) {
                lo[k] = std::min(lo[k], l[k]);
                hi[k] = std::max(hi[k], h[k]);
            }
            count += n;
        }
    };
    const auto binOf = [&](const BuildItem& item, int axis) {
        const double extent = chi[axis] - clo[axis];
        const int b = int(double(kBins) * (item.centre[axis] - clo[axis]) / extent);
        return std::clamp(b, 0, kBins - 1);
    };
    double bestCost = std::numeric_limits<double>::infinity();
    int bestAxis = -1, bestPlane = 0;
    Bin bins[kBins];
    // Only along the longest axis of the centres: a third of the binning, nearly the same tree.
    int longest = 0;
    for (int k = 1; k < 3; ++k)
        if (chi[k] - clo[k] > chi[longest] - clo[longest])
            longest = k;
    for (int axis = longest; axis == longest; ++axis) {
        if (!(chi[axis] - clo[axis] > 0))
            continue;
        for (Bin& b : bins)
            b.clear();
        for (std::uint32_t i = begin; i < end; ++i)
            bins[binOf(items[i], axis)].add(items[i].lo, items[i].hi, 1);
        // Costs of the planes after bins 0 … kBins − 2, from both sides.
        double rightCost[kBins];
        Bin right;
        right.clear();
        for (int b = kBins - 1; b > 0; --b) {
            right.add(bins[b].lo, bins[b].hi, bins[b].count);
            rightCost[b - 1] = right.count ? double(right.count) * halfArea(right.lo, right.hi) : 0;
        }
        Bin left;
        left.clear();
        for (int b = 0; b + 1 < kBins; ++b) {
            left.add(bins[b].lo, bins[b].hi, bins[b].count);
            if (left.count == 0 || left.count == end - begin)
                continue;
            const double cost = double(left.count) * halfArea(left.lo, left.hi) + rightCost[b];
            if (cost < bestCost) {
                bestCost = cost;
                bestAxis = axis;
                bestPlane = b;
            }
        }
    }
    if (bestAxis < 0)
        return begin;
    const auto split = std::partition(items.begin() + begin, items.begin() + end,
                                      [&](const BuildItem& item) { return binOf(item, bestAxis) <= bestPlane; });
    return std::uint32_t(split - items.begin());
}

}  // namespace

PrimitiveBvh::PrimitiveBvh(std::vector<CSpacePrimitive> primitives)
{
    const std::size_t n = primitives.size();
    if (n == 0)
        return;
    // Packed first and the input freed, so that an entry of tens of millions of primitives
    // never holds both forms while its tree is built (DESIGN.md §3: memory bounded).
    m_primitives.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const CSpacePrimitive& source = primitives[i];
        PackedPrimitive& p = m_primitives[i];
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 3; ++k)
                p.corners[c][k] = source.corners[std::size_t(c)][k];
        for (int k = 0; k < 3; ++k)
            p.normal[k] = source.normal[k];
        p.cornerCount = std::uint8_t(source.cornerCount());
        p.twoSided = source.twoSided ? 1 : 0;
    }
    primitives = {};

    std::vector<BuildItem> items(n);
    double scale = 0;
    for (std::size_t i = 0; i < n; ++i) {
        BuildItem& item = items[i];
        item.index = std::uint32_t(i);
        for (int k = 0; k < 3; ++k) {
            item.lo[k] = std::numeric_limits<double>::infinity();
            item.hi[k] = -item.lo[k];
        }
        const PackedPrimitive& p = m_primitives[i];
        for (int c = 0; c < p.cornerCount; ++c)
            for (int k = 0; k < 3; ++k) {
                item.lo[k] = std::min(item.lo[k], p.corners[c][k]);
                item.hi[k] = std::max(item.hi[k], p.corners[c][k]);
                scale = std::max(scale, std::abs(p.corners[c][k]));
            }
        for (int k = 0; k < 3; ++k)
            item.centre[k] = 0.5 * (item.lo[k] + item.hi[k]);
    }
    // Boxes grow by a hair so that rounding in the slab test can never lose a hit.
    const double pad = 1e-12 * std::max(scale, 1e-300);

    m_nodes.reserve(n + 2);  // surface-area splits leave about 0.65 nodes per primitive
    struct Task {
        std::uint32_t node, begin, end;
    };
    std::vector<Task> tasks{{0, 0, std::uint32_t(n)}};
    m_nodes.emplace_back();
    while (!tasks.empty()) {
        const Task task = tasks.back();
        tasks.pop_back();
        PrimitiveBvhNode node{};
        double clo[3], chi[3];
        for (int k = 0; k < 3; ++k) {
            node.lo[k] = clo[k] = std::numeric_limits<double>::infinity();
            node.hi[k] = chi[k] = -std::numeric_limits<double>::infinity();
        }
        for (std::uint32_t i = task.begin; i < task.end; ++i)
            for (int k = 0; k < 3; ++k) {
                node.lo[k] = std::min(node.lo[k], items[i].lo[k] - pad);
                node.hi[k] = std::max(node.hi[k], items[i].hi[k] + pad);
                clo[k] = std::min(clo[k], items[i].centre[k]);
                chi[k] = std::max(chi[k], items[i].centre[k]);
            }
        if (task.end - task.begin <= kLeafSize) {
            node.first = task.begin;
            node.count = task.end - task.begin;
            m_nodes[task.node] = node;
            continue;
        }
        std::uint32_t middle = sahSplit(items, task.begin, task.end, clo, chi);
        if (middle == task.begin || middle == task.end) {
            // No useful plane (all centres in one bin): split at the median of the longest axis.
            int axis = 0;
            for (int k = 1; k < 3; ++k)
                if (chi[k] - clo[k] > chi[axis] - clo[axis])
                    axis = k;
            middle = task.begin + (task.end - task.begin) / 2;
            std::nth_element(items.begin() + task.begin, items.begin() + middle, items.begin() + task.end,
                             [axis](const BuildItem& x, const BuildItem& y) {
                                 return x.centre[axis] != y.centre[axis] ? x.centre[axis] < y.centre[axis]
                                                                         : x.index < y.index;
                             });
        }
        node.first = std::uint32_t(m_nodes.size());
        node.count = 0;
        m_nodes[task.node] = node;
        m_nodes.emplace_back();
        m_nodes.emplace_back();
        tasks.push_back({node.first, task.begin, middle});
        tasks.push_back({node.first + 1, middle, task.end});
    }

    // Into leaf order in place, cycle by cycle: slot i takes the primitive items[i] names.
    std::vector<bool> placed(n, false);
    for (std::size_t start = 0; start < n; ++start) {
        if (placed[start])
            continue;
        const PackedPrimitive first = m_primitives[start];
        std::size_t slot = start;
        while (true) {
            placed[slot] = true;
            const std::size_t source = items[slot].index;
            if (source == start) {
                m_primitives[slot] = first;
                break;
            }
            m_primitives[slot] = m_primitives[source];
            slot = source;
        }
    }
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
