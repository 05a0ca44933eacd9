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

}  // namespace

PrimitiveBvh::PrimitiveBvh(const std::vector<CSpacePrimitive>& primitives)
{
    const std::size_t n = primitives.size();
    if (n == 0)
        return;
    std::vector<BuildItem> items(n);
    double scale = 0;
    for (std::size_t i = 0; i < n; ++i) {
        BuildItem& item = items[i];
        item.index = std::uint32_t(i);
        for (int k = 0; k < 3; ++k) {
            item.lo[k] = std::numeric_limits<double>::infinity();
            item.hi[k] = -item.lo[k];
        }
        for (int c = 0; c < primitives[i].cornerCount(); ++c)
            for (int k = 0; k < 3; ++k) {
                item.lo[k] = std::min(item.lo[k], primitives[i].corners[std::size_t(c)][k]);
                item.hi[k] = std::max(item.hi[k], primitives[i].corners[std::size_t(c)][k]);
                scale = std::max(scale, std::abs(primitives[i].corners[std::size_t(c)][k]));
            }
        for (int k = 0; k < 3; ++k)
            item.centre[k] = 0.5 * (item.lo[k] + item.hi[k]);
    }
    // Boxes grow by a hair so that rounding in the slab test can never lose a hit.
    const double pad = 1e-12 * std::max(scale, 1e-300);

    m_nodes.reserve(2 * n / kLeafSize + 2);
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
        int axis = 0;
        for (int k = 1; k < 3; ++k)
            if (chi[k] - clo[k] > chi[axis] - clo[axis])
                axis = k;
        const std::uint32_t middle = task.begin + (task.end - task.begin) / 2;
        std::nth_element(items.begin() + task.begin, items.begin() + middle, items.begin() + task.end,
                         [axis](const BuildItem& x, const BuildItem& y) {
                             return x.centre[axis] != y.centre[axis] ? x.centre[axis] < y.centre[axis]
                                                                     : x.index < y.index;
                         });
        node.first = std::uint32_t(m_nodes.size());
        node.count = 0;
        m_nodes[task.node] = node;
        m_nodes.emplace_back();
        m_nodes.emplace_back();
        tasks.push_back({node.first, task.begin, middle});
        tasks.push_back({node.first + 1, middle, task.end});
    }

    m_primitives.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        const CSpacePrimitive& source = primitives[items[i].index];
        PackedPrimitive& p = m_primitives[i];
        for (int c = 0; c < 4; ++c)
            for (int k = 0; k < 3; ++k)
                p.corners[c][k] = source.corners[std::size_t(c)][k];
        for (int k = 0; k < 3; ++k)
            p.normal[k] = source.normal[k];
        p.cornerCount = std::uint8_t(source.cornerCount());
        p.twoSided = source.twoSided ? 1 : 0;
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
