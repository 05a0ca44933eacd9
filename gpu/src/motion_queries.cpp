// Queries over dense, depth and dual records (see motion_queries.h).
#include "unbolt/gpu/motion_queries.h"

#include <algorithm>

namespace unbolt::gpu {

bool DirectedBlocking::empty() const
{
    for (int k = 0; k < 6; ++k)
        if (dense[std::size_t(k)].any() || depth[std::size_t(k)] < infinity())
            return false;
    return !dual.any();
}

ConeMotion MotionQueries::coneSample(int axis, std::uint32_t sample) const
{
    return {axis, sample, m_layout->cone.direction(*m_axes, axis, sample)};
}

DualMotion MotionQueries::dualSample(int axisA, int axisB, int midpoint) const
{
    return {axisA,
            axisB,
            midpoint,
            m_axes->direction(axisA),
            m_layout->midpoint(*m_axes, axisA, midpoint),
            m_axes->direction(axisB)};
}

SampleMask MotionQueries::freeConeSamples(int axis, const std::vector<char>& present) const
{
    const std::uint32_t n = m_layout->cone.sampleCount();
    SampleMask blocked(n);
    for (const DirectedBlocking& r : m_records)
        if (counts(r, present))
            r.dense[std::size_t(axis)].orInto(blocked);
    SampleMask free(n);
    for (std::uint32_t s = 0; s < n; ++s)
        if (!blocked.test(s))
            free.set(s);
    return free;
}

std::optional<ConeMotion> MotionQueries::coneMotion(int axis, const std::vector<char>& present) const
{
    const SampleMask free = freeConeSamples(axis, present);
    for (std::uint32_t s : m_layout->cone.byDistance())
        if (free.test(s))
            return coneSample(axis, s);
    return std::nullopt;
}

double MotionQueries::primaryDepth(int axis, const std::vector<char>& present) const
{
    double depth = DirectedBlocking::infinity();
    for (const DirectedBlocking& r : m_records)
        if (counts(r, present))
            depth = std::min(depth, r.depth[std::size_t(axis)]);
    return depth;
}

SampleMask MotionQueries::feasibleDualMidpoints(int axisA, int axisB, const std::vector<char>& present) const
{
    const int n = m_layout->dualMidpoints;
    SampleMask feasible(std::uint32_t(std::max(n, 0)));
    if (n <= 0 || !perpendicularAxes(axisA, axisB))
        return feasible;
    const std::uint32_t base = std::uint32_t(dualPairIndex(axisA, axisB) * n);
    const double depth = primaryDepth(axisA, present);
    for (int i = 0; i < n; ++i) {
        if (!(m_layout->midpoint(*m_axes, axisA, i) < depth))
            break;  // s_i grows with i
        bool blocked = false;
        for (const DirectedBlocking& r : m_records)
            if (counts(r, present) && r.dual.test(base + std::uint32_t(i))) {
                blocked = true;
                break;
            }
        if (!blocked)
            feasible.set(std::uint32_t(i));
    }
    return feasible;
}

std::vector<DualMotion> MotionQueries::feasibleDualMotions(const std::vector<char>& present) const
{
    std::vector<DualMotion> motions;
    for (int j = 0; j < kDualPairs; ++j) {
        const auto [a, b] = dualPairAxes(j);
        const SampleMask feasible = feasibleDualMidpoints(a, b, present);
        for (std::uint32_t i = 0; i < feasible.size(); ++i)
            if (feasible.test(i))
                motions.push_back(dualSample(a, b, int(i)));
    }
    return motions;
}

std::vector<std::uint32_t> MotionQueries::coneBlockers(int axis, std::uint32_t sample,
                                                       const std::vector<char>& present) const
{
    std::vector<std::uint32_t> blockers;
    for (const DirectedBlocking& r : m_records)
        if (counts(r, present) && r.dense[std::size_t(axis)].test(sample))
            blockers.push_back(r.blocker);
    std::sort(blockers.begin(), blockers.end());
    return blockers;
}

std::vector<std::uint32_t> MotionQueries::dualBlockers(int axisA, int axisB, int midpoint,
                                                       const std::vector<char>& present) const
{
    std::vector<std::uint32_t> blockers;
    if (!perpendicularAxes(axisA, axisB) || midpoint < 0 || midpoint >= m_layout->dualMidpoints)
        return blockers;
    const std::uint32_t id = std::uint32_t(dualPairIndex(axisA, axisB) * m_layout->dualMidpoints + midpoint);
    const double s = m_layout->midpoint(*m_axes, axisA, midpoint);
    for (const DirectedBlocking& r : m_records)
        if (counts(r, present) && (r.depth[std::size_t(axisA)] <= s || r.dual.test(id)))
            blockers.push_back(r.blocker);
    std::sort(blockers.begin(), blockers.end());
    return blockers;
}

}  // namespace unbolt::gpu
