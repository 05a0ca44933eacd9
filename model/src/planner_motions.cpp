// Motion queries over the blocking store and over contacts alone (see planner_motions.h).
#include "unbolt/model/planner_motions.h"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace unbolt::model {

const char* motionSourceName(MotionSource source)
{
    switch (source) {
    case MotionSource::Designated:
        return "designated";
    case MotionSource::Principal:
        return "principal";
    case MotionSource::WorldAxis:
        return "world-axis";
    case MotionSource::Dual:
        return "dual";
    case MotionSource::Broad:
        return "broad";
    case MotionSource::Path:
        return "path";
    }
    return "?";
}

bool Motion::operator==(const Motion& other) const
{
    if (source != other.source || sample != other.sample || segments.size() != other.segments.size())
        return false;
    for (std::size_t i = 0; i < segments.size(); ++i)
        if (segments[i].direction != other.segments[i].direction || segments[i].length != other.segments[i].length)
            return false;
    return true;
}

Motion translationMotion(MotionSource source, std::int64_t sample, const Eigen::Vector3d& direction)
{
    Motion m;
    m.source = source;
    m.sample = sample;
    m.segments.push_back({direction, std::numeric_limits<double>::infinity()});
    return m;
}

bool ExcludedDirection::excludes(const Eigen::Vector3d& d) const
{
    const double n = direction.norm() * d.norm();
    if (n == 0)
        return false;
    return d.dot(direction) / n >= std::cos(tolerance);
}

bool MotionRules::allows(const Eigen::Vector3d& direction) const
{
    for (const ExcludedDirection& e : excluded)
        if (e.excludes(direction))
            return false;
    return true;
}

bool MotionRules::allows(const Motion& motion) const
{
    if (!dual && motion.source == MotionSource::Dual)
        return false;
    for (const gpu::PathSegment& s : motion.segments)
        if (!allows(s.direction))
            return false;
    return true;
}

std::vector<std::uint32_t> worldAxisSamples(const gpu::CubeMapSampler& sampler, const Eigen::Vector3d& up)
{
    std::vector<std::uint32_t> samples;
    if (sampler.sampleCount() == 0)
        return samples;
    std::vector<std::pair<double, int>> axes;
    for (int k = 0; k < 6; ++k) {
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        d[k / 2] = k % 2 == 0 ? 1.0 : -1.0;
        axes.push_back({-d.dot(up), k});
    }
    std::stable_sort(axes.begin(), axes.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (const auto& [key, k] : axes) {
        Eigen::Vector3d d = Eigen::Vector3d::Zero();
        d[k / 2] = k % 2 == 0 ? 1.0 : -1.0;
        const std::uint32_t s = sampler.nearest(d);
        if (std::find(samples.begin(), samples.end(), s) == samples.end())
            samples.push_back(s);
    }
    return samples;
}

std::vector<std::uint32_t> upwardSampleOrder(const gpu::CubeMapSampler& sampler, const Eigen::Vector3d& up)
{
    std::vector<std::uint32_t> order(sampler.sampleCount());
    std::iota(order.begin(), order.end(), 0u);
    std::vector<double> key(order.size());
    for (std::uint32_t s = 0; s < order.size(); ++s)
        key[s] = -sampler.direction(s).dot(up);
    std::stable_sort(order.begin(), order.end(), [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
    return order;
}

// --- global blocking from the store --------------------------------------------------------

StoreMotionQueries::StoreMotionQueries(const gpu::BlockingStore& store, const Eigen::Vector3d& up,
                                       std::optional<OnDemandGeometry> onDemand)
    : m_store(&store), m_up(up.norm() > 0 ? up.normalized() : Eigen::Vector3d::UnitY()), m_onDemand(onDemand)
{
    if (m_onDemand && (!m_onDemand->scene || !m_onDemand->geometries))
        m_onDemand.reset();
    const gpu::CubeMapSampler& sampler = store.broadSampler();
    m_worldAxes = worldAxisSamples(sampler, m_up);
    m_broadOrder = upwardSampleOrder(sampler, m_up);
    m_isWorldAxis.assign(sampler.sampleCount(), 0);
    for (std::uint32_t s : m_worldAxes)
        m_isWorldAxis[s] = 1;
}

std::optional<gpu::MotionQueries> StoreMotionQueries::denseQueries(std::span<const std::uint32_t> unit) const
{
    if (!m_store->hasMotionSamples())
        return std::nullopt;
    if (unit.size() == 1)
        return m_store->motions(unit.front());
    if (!m_onDemand)
        return std::nullopt;
    std::vector<std::uint32_t> key(unit.begin(), unit.end());
    auto it = m_groups.find(key);
    if (it == m_groups.end()) {
        gpu::UnitBlocking sampled = gpu::sampleUnit(*m_onDemand->scene, *m_onDemand->geometries,
                                                    m_store->motionLayout(), unit, {}, m_onDemand->primitives);
        it = m_groups.emplace(std::move(key), std::move(sampled)).first;
    }
    return it->second.queries(m_store->motionLayout());
}

std::vector<int> StoreMotionQueries::principalOrder(const gpu::MotionAxes& axes) const
{
    // The most upward principal direction first: lifting reads best in instructions.
    std::vector<int> order{0, 1, 2, 3, 4, 5};
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return axes.direction(a).dot(m_up) > axes.direction(b).dot(m_up) + 1e-12; });
    return order;
}

Motion StoreMotionQueries::coneMotion(const gpu::MotionQueries& q, int axis, std::uint32_t sample) const
{
    const gpu::ConeMotion c = q.coneSample(axis, sample);
    return translationMotion(MotionSource::Principal,
                             std::int64_t(axis) * m_store->motionLayout().cone.sampleCount() + sample, c.direction);
}

Motion StoreMotionQueries::dualMotion(const gpu::MotionQueries& q, int axisA, int axisB, int midpoint) const
{
    const gpu::DualMotion d = q.dualSample(axisA, axisB, midpoint);
    Motion m;
    m.source = MotionSource::Dual;
    m.sample = std::int64_t(gpu::dualPairIndex(axisA, axisB)) * m_store->motionLayout().dualMidpoints + midpoint;
    m.segments.push_back({d.first, d.length});
    m.segments.push_back({d.second, std::numeric_limits<double>::infinity()});
    return m;
}

gpu::SampleMask StoreMotionQueries::freeBroad(std::span<const std::uint32_t> unit,
                                              const std::vector<char>& present) const
{
    if (unit.size() == 1)
        return m_store->freeBroadSamples(unit.front(), present);
    return m_store->freeBroadSamples(unit, present);
}

std::optional<Motion> StoreMotionQueries::freeMotion(std::span<const std::uint32_t> unit,
                                                     const std::vector<char>& present, const MotionRules& rules) const
{
    if (rules.designated) {
        if (!rules.allows(*rules.designated) || !blockers(unit, *rules.designated, present).empty())
            return std::nullopt;
        return *rules.designated;
    }
    const std::optional<gpu::MotionQueries> dense = denseQueries(unit);
    if (dense) {
        const gpu::ConeSampler& cone = m_store->motionLayout().cone;
        for (int axis : principalOrder(dense->axes())) {
            const gpu::SampleMask free = dense->freeConeSamples(axis, present);
            for (std::uint32_t s : cone.byDistance())
                if (free.test(s)) {
                    Motion m = coneMotion(*dense, axis, s);
                    if (rules.allows(m))
                        return m;
                }
        }
    }
    const gpu::CubeMapSampler& sampler = m_store->broadSampler();
    gpu::SampleMask free;
    if (sampler.sampleCount() > 0) {
        free = freeBroad(unit, present);
        for (std::uint32_t s : m_worldAxes)
            if (free.test(s) && rules.allows(sampler.direction(s)))
                return translationMotion(MotionSource::WorldAxis, s, sampler.direction(s));
    }
    if (dense && rules.dual && m_store->motionLayout().dualMidpoints > 0) {
        for (const gpu::DualMotion& d : dense->feasibleDualMotions(present)) {
            Motion m = dualMotion(*dense, d.axisA, d.axisB, d.midpoint);
            if (rules.allows(m))
                return m;
        }
    }
    if (sampler.sampleCount() > 0)
        for (std::uint32_t s : m_broadOrder)
            if (!m_isWorldAxis[s] && free.test(s) && rules.allows(sampler.direction(s)))
                return translationMotion(MotionSource::Broad, s, sampler.direction(s));
    return std::nullopt;
}

std::vector<CandidateMotion> StoreMotionQueries::candidates(std::span<const std::uint32_t> unit,
                                                            const std::vector<char>& present,
                                                            const MotionRules& rules) const
{
    std::vector<CandidateMotion> out;
    if (rules.designated) {
        out.push_back({*rules.designated, blockers(unit, *rules.designated, present)});
        return out;
    }
    const std::optional<gpu::MotionQueries> dense = denseQueries(unit);
    const gpu::ConeSampler& cone = m_store->motionLayout().cone;
    if (dense)
        for (int axis : principalOrder(dense->axes())) {
            // The motion the planner would take along the axis, else the axis itself.
            const gpu::SampleMask free = dense->freeConeSamples(axis, present);
            std::uint32_t chosen = cone.centre();
            for (std::uint32_t s : cone.byDistance())
                if (free.test(s) && rules.allows(coneMotion(*dense, axis, s))) {
                    chosen = s;
                    break;
                }
            Motion m = coneMotion(*dense, axis, chosen);
            if (rules.allows(m))
                out.push_back({m, dense->coneBlockers(axis, chosen, present)});
        }
    const gpu::CubeMapSampler& sampler = m_store->broadSampler();
    std::vector<std::uint32_t> unitVector(unit.begin(), unit.end());
    auto broadBlockers = [&](std::uint32_t s) {
        return unit.size() == 1 ? m_store->broadBlockers(unit.front(), s, present)
                                : m_store->broadBlockers(std::span<const std::uint32_t>(unitVector), s, present);
    };
    for (std::uint32_t s : m_worldAxes)
        if (rules.allows(sampler.direction(s)))
            out.push_back({translationMotion(MotionSource::WorldAxis, s, sampler.direction(s)), broadBlockers(s)});
    if (dense && rules.dual && m_store->motionLayout().dualMidpoints > 0) {
        const int n = m_store->motionLayout().dualMidpoints;
        for (int j = 0; j < gpu::kDualPairs; ++j) {
            const auto [a, b] = gpu::dualPairAxes(j);
            // The first feasible midpoint, else the one with the fewest blockers.
            std::optional<CandidateMotion> best;
            for (int i = 0; i < n; ++i) {
                Motion m = dualMotion(*dense, a, b, i);
                if (!rules.allows(m))
                    continue;
                std::vector<std::uint32_t> list = dense->dualBlockers(a, b, i, present);
                if (!best || list.size() < best->blockers.size())
                    best = CandidateMotion{std::move(m), std::move(list)};
                if (best->blockers.empty())
                    break;
            }
            if (best)
                out.push_back(std::move(*best));
        }
    }
    if (sampler.sampleCount() > 0) {
        // The least-blocked other broad sample: count present blockers per sample once.
        std::vector<std::uint32_t> counts(sampler.sampleCount(), 0);
        for (std::uint32_t b = 0; b < m_store->partCount(); ++b) {
            if ((!present.empty() && !present[b]) || std::binary_search(unit.begin(), unit.end(), b))
                continue;
            gpu::SampleMask mask(sampler.sampleCount());
            for (std::uint32_t member : unit)
                mask |= m_store->broadMask(member, b);
            if (!mask.any())
                continue;
            for (std::uint32_t s = 0; s < sampler.sampleCount(); ++s)
                counts[s] += mask.test(s) ? 1 : 0;
        }
        std::optional<std::uint32_t> best;
        for (std::uint32_t s : m_broadOrder)
            if (!m_isWorldAxis[s] && rules.allows(sampler.direction(s)) && (!best || counts[s] < counts[*best]))
                best = s;
        if (best)
            out.push_back(
                {translationMotion(MotionSource::Broad, *best, sampler.direction(*best)), broadBlockers(*best)});
    }
    return out;
}

std::vector<std::uint32_t> StoreMotionQueries::blockers(std::span<const std::uint32_t> unit, const Motion& motion,
                                                        const std::vector<char>& present) const
{
    auto counts = [&](std::uint32_t p) {
        return (present.empty() || present[p]) && !std::binary_search(unit.begin(), unit.end(), p);
    };
    switch (motion.source) {
    case MotionSource::Broad:
    case MotionSource::WorldAxis: {
        const std::uint32_t s = std::uint32_t(motion.sample);
        if (motion.sample < 0 || s >= m_store->broadSampler().sampleCount())
            throw std::invalid_argument("a broad motion names a sample the store does not have");
        std::vector<std::uint32_t> list;
        if (unit.size() == 1)
            list = m_store->broadBlockers(unit.front(), s, present);
        else
            list = m_store->broadBlockers(unit, s, present);
        std::erase_if(list, [&](std::uint32_t p) { return !counts(p); });
        return list;
    }
    case MotionSource::Principal:
    case MotionSource::Dual: {
        const std::optional<gpu::MotionQueries> dense = denseQueries(unit);
        if (!dense)
            throw std::invalid_argument("a dense or dual motion needs the unit's motion samples");
        const gpu::MotionLayout& layout = m_store->motionLayout();
        std::vector<std::uint32_t> list;
        if (motion.source == MotionSource::Principal) {
            const std::int64_t n = layout.cone.sampleCount();
            list = dense->coneBlockers(int(motion.sample / n), std::uint32_t(motion.sample % n), present);
        } else {
            const int n = layout.dualMidpoints;
            const auto [a, b] = gpu::dualPairAxes(int(motion.sample / n));
            list = dense->dualBlockers(a, b, int(motion.sample % n), present);
        }
        std::erase_if(list, [&](std::uint32_t p) { return !counts(p); });
        return list;
    }
    case MotionSource::Designated:
    case MotionSource::Path:
        break;
    }
    if (!m_onDemand)
        throw std::invalid_argument("custom paths are tested on demand and need the prepared geometries");
    std::vector<double> pathKey;
    for (const gpu::PathSegment& s : motion.segments)
        pathKey.insert(pathKey.end(), {s.direction.x(), s.direction.y(), s.direction.z(), s.length});
    auto key = std::make_pair(std::vector<std::uint32_t>(unit.begin(), unit.end()), std::move(pathKey));
    auto it = m_paths.find(key);
    if (it == m_paths.end()) {
        std::vector<std::uint32_t> all;
        for (const std::vector<std::uint32_t>& segment : gpu::pathBlockers(
                 *m_onDemand->scene, *m_onDemand->geometries, unit, motion.segments, {}, m_onDemand->primitives))
            all.insert(all.end(), segment.begin(), segment.end());
        std::sort(all.begin(), all.end());
        all.erase(std::unique(all.begin(), all.end()), all.end());
        it = m_paths.emplace(std::move(key), std::move(all)).first;
    }
    std::vector<std::uint32_t> list;
    for (std::uint32_t p : it->second)
        if (counts(p))
            list.push_back(p);
    return list;
}

// --- local blocking from contacts --------------------------------------------------------

LocalMotionQueries::LocalMotionQueries(const gpu::ContactGraph& contacts, const Eigen::Vector3d& up,
                                       int broadResolution, std::vector<gpu::MotionAxes> partAxes)
    : m_contacts(&contacts), m_sampler(broadResolution), m_axes(std::move(partAxes))
{
    const Eigen::Vector3d u = up.norm() > 0 ? up.normalized() : Eigen::Vector3d::UnitY();
    m_worldAxes = worldAxisSamples(m_sampler, u);
    m_broadOrder = upwardSampleOrder(m_sampler, u);
}

std::vector<Motion> LocalMotionQueries::orderedMotions(std::span<const std::uint32_t> unit) const
{
    std::vector<Motion> motions;
    if (unit.size() == 1 && unit.front() < m_axes.size())
        for (int k = 0; k < 6; ++k)
            motions.push_back(translationMotion(MotionSource::Principal, k, m_axes[unit.front()].direction(k)));
    for (std::uint32_t s : m_worldAxes)
        motions.push_back(translationMotion(MotionSource::WorldAxis, s, m_sampler.direction(s)));
    for (std::uint32_t s : m_broadOrder)
        if (std::find(m_worldAxes.begin(), m_worldAxes.end(), s) == m_worldAxes.end())
            motions.push_back(translationMotion(MotionSource::Broad, s, m_sampler.direction(s)));
    return motions;
}

std::optional<Motion> LocalMotionQueries::freeMotion(std::span<const std::uint32_t> unit,
                                                     const std::vector<char>& present, const MotionRules& rules) const
{
    if (rules.designated)
        return rules.allows(*rules.designated) && blockers(unit, *rules.designated, present).empty()
                   ? std::optional<Motion>(*rules.designated)
                   : std::nullopt;
    for (const Motion& m : orderedMotions(unit))
        if (rules.allows(m) && blockers(unit, m, present).empty())
            return m;
    return std::nullopt;
}

std::vector<CandidateMotion> LocalMotionQueries::candidates(std::span<const std::uint32_t> unit,
                                                            const std::vector<char>& present,
                                                            const MotionRules& rules) const
{
    std::vector<CandidateMotion> out;
    if (rules.designated) {
        out.push_back({*rules.designated, blockers(unit, *rules.designated, present)});
        return out;
    }
    std::optional<CandidateMotion> bestBroad;
    for (const Motion& m : orderedMotions(unit)) {
        if (!rules.allows(m))
            continue;
        CandidateMotion c{m, blockers(unit, m, present)};
        if (m.source != MotionSource::Broad)
            out.push_back(std::move(c));
        else if (!bestBroad || c.blockers.size() < bestBroad->blockers.size())
            bestBroad = std::move(c);
    }
    if (bestBroad)
        out.push_back(std::move(*bestBroad));
    return out;
}

std::vector<std::uint32_t> LocalMotionQueries::blockers(std::span<const std::uint32_t> unit, const Motion& motion,
                                                        const std::vector<char>& present) const
{
    std::vector<std::uint32_t> list;
    for (std::uint32_t member : unit) {
        if (member >= m_contacts->neighbours.size())
            continue;
        for (std::uint32_t other : m_contacts->neighbours[member]) {
            if ((!present.empty() && !present[other]) || std::binary_search(unit.begin(), unit.end(), other))
                continue;
            for (const gpu::PathSegment& s : motion.segments)
                if (m_contacts->locallyBlocks(member, other, s.direction)) {
                    list.push_back(other);
                    break;
                }
        }
    }
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    return list;
}

}  // namespace unbolt::model
