// Motion queries over the blocking store and over contacts alone (see planner_motions.h).
#include "unbolt/model/planner_motions.h"

#include "unbolt/gpu/mesh_preparation.h"

#include <algorithm>
#include <array>
#include <bit>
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

StoreUnitMotions::StoreUnitMotions(const gpu::BlockingStore& store, const Eigen::Vector3d& up,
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

std::optional<gpu::MotionQueries> StoreUnitMotions::denseQueries(std::span<const std::uint32_t> unit) const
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
        gpu::UnitBlocking sampled =
            gpu::sampleUnit(*m_onDemand->scene, *m_onDemand->geometries, m_store->motionLayout(), unit, {},
                            m_onDemand->primitives, nullptr, &sharedBvhs());
        it = m_groups.emplace(std::move(key), std::move(sampled)).first;
    }
    return it->second.queries(m_store->motionLayout());
}

gpu::SharedPairBvhs& StoreUnitMotions::sharedBvhs() const
{
    if (!m_sharedBvhs)
        m_sharedBvhs = std::make_unique<gpu::SharedPairBvhs>(*m_onDemand->scene, *m_onDemand->geometries,
                                                             m_onDemand->primitives, m_onDemand->sharingTolerance);
    return *m_sharedBvhs;
}

std::vector<int> StoreUnitMotions::principalOrder(const gpu::MotionAxes& axes) const
{
    // The most upward principal direction first: lifting reads best in instructions.
    std::vector<int> order{0, 1, 2, 3, 4, 5};
    std::stable_sort(order.begin(), order.end(),
                     [&](int a, int b) { return axes.direction(a).dot(m_up) > axes.direction(b).dot(m_up) + 1e-12; });
    return order;
}

Motion StoreUnitMotions::coneMotion(const gpu::MotionQueries& q, int axis, std::uint32_t sample) const
{
    const gpu::ConeMotion c = q.coneSample(axis, sample);
    return translationMotion(MotionSource::Principal,
                             std::int64_t(axis) * m_store->motionLayout().cone.sampleCount() + sample, c.direction);
}

Motion StoreUnitMotions::dualMotion(const gpu::MotionQueries& q, int axisA, int axisB, int midpoint) const
{
    const gpu::DualMotion d = q.dualSample(axisA, axisB, midpoint);
    Motion m;
    m.source = MotionSource::Dual;
    m.sample = std::int64_t(gpu::dualPairIndex(axisA, axisB)) * m_store->motionLayout().dualMidpoints + midpoint;
    m.segments.push_back({d.first, d.length});
    m.segments.push_back({d.second, std::numeric_limits<double>::infinity()});
    return m;
}

gpu::SampleMask StoreUnitMotions::freeBroad(std::span<const std::uint32_t> unit, const std::vector<char>& present) const
{
    if (unit.size() == 1)
        return m_store->freeBroadSamples(unit.front(), present);
    return m_store->freeBroadSamples(unit, present);
}

namespace {

// What the present records do to a unit, gathered in one pass over them: per principal
// direction whether some blocker covers its whole cone or part of it, the nearest primary hit,
// and the OR of the secondary (dual) masks.
// Which principal cones the present records cover wholly (bit K of `full`) or in part.
struct PresentCones {
    std::uint8_t full = 0, partial = 0;
};

PresentCones presentCones(std::span<const StoreUnitMotions::ConeSummary> records, const std::vector<char>& present)
{
    PresentCones c;
    for (const StoreUnitMotions::ConeSummary& r : records) {
        if (!present.empty() && !present[r.blocker])
            continue;
        c.full |= r.full;
        c.partial |= r.partial;
        if (c.full == 0x3f)
            break;  // every cone is covered: nothing more to learn
    }
    return c;
}

// The nearest present primary hit along each principal direction, and the OR of the present
// records' secondary (dual) masks; nullopt when one record blocks every dual sample.
struct PresentDual {
    std::array<double, 6> depth{};
    gpu::SampleMask blocked;
};

std::optional<PresentDual> presentDual(const StoreUnitMotions::DualSummary& records, std::uint32_t samples,
                                       const std::vector<char>& present)
{
    PresentDual d;
    d.depth.fill(gpu::DirectedBlocking::infinity());
    d.blocked = gpu::SampleMask(samples);
    std::vector<std::uint64_t>& out = d.blocked.words();
    const std::size_t words = out.size();
    for (std::size_t r = 0; r < records.blockers.size(); ++r) {
        if (!present.empty() && !present[records.blockers[r]])
            continue;
        if (records.full[r])
            return std::nullopt;
        for (std::size_t k = 0; k < 6; ++k)
            d.depth[k] = std::min(d.depth[k], records.depths[r][k]);
        const std::uint64_t* in = records.bits.data() + r * words;
        for (std::size_t w = 0; w < words; ++w)
            out[w] |= in[w];
    }
    return d;
}

}  // namespace

std::span<const StoreUnitMotions::ConeSummary> StoreUnitMotions::coneSummary(std::span<const std::uint32_t> unit,
                                                                             const gpu::MotionQueries& q) const
{
    auto summarize = [&](std::vector<ConeSummary>& out) {
        out.clear();
        for (const gpu::DirectedRecord r : q.records()) {
            ConeSummary c{r.blocker(), 0, 0};
            for (int k = 0; k < 6; ++k) {
                const gpu::CompactMask::Encoding e = r.dense(k).encoding();
                if (e == gpu::CompactMask::Encoding::Full)
                    c.full |= std::uint8_t(1u << k);
                else if (e != gpu::CompactMask::Encoding::Empty)
                    c.partial |= std::uint8_t(1u << k);
            }
            if (c.full || c.partial)
                out.push_back(c);
        }
    };
    if (unit.size() > 1) {
        summarize(m_groupSummary);
        return m_groupSummary;
    }
    if (m_coneSummaries.empty())
        m_coneSummaries.resize(m_store->partCount());
    std::optional<std::vector<ConeSummary>>& known = m_coneSummaries[unit.front()];
    if (!known)
        summarize(known.emplace());
    return *known;
}

const StoreUnitMotions::DualSummary& StoreUnitMotions::dualSummary(std::span<const std::uint32_t> unit,
                                                                   const gpu::MotionQueries& q) const
{
    auto summarize = [&](DualSummary& out) {
        out = {};
        const std::uint32_t samples = std::uint32_t(gpu::kDualPairs * q.layout().dualMidpoints);
        for (const gpu::DirectedRecord r : q.records()) {
            const gpu::MaskView dual = r.dual();
            if (!r.anyDepth() && !dual.any())
                continue;
            out.blockers.push_back(r.blocker());
            out.depths.push_back(r.depths());
            out.full.push_back(dual.encoding() == gpu::CompactMask::Encoding::Full);
            gpu::SampleMask bits(samples);
            if (dual.any() && !out.full.back())
                dual.orInto(bits);
            out.bits.insert(out.bits.end(), bits.words().begin(), bits.words().end());
        }
    };
    if (unit.size() > 1) {
        summarize(m_groupDual);
        return m_groupDual;
    }
    if (m_dualSummaries.empty())
        m_dualSummaries.resize(m_store->partCount());
    std::optional<DualSummary>& known = m_dualSummaries[unit.front()];
    if (!known)
        summarize(known.emplace());
    return *known;
}

bool StoreUnitMotions::broadFree(std::span<const std::uint32_t> unit, std::uint32_t sample,
                                 const std::vector<char>& present) const
{
    if (unit.size() == 1)
        return !m_store->anyBroadBlocker(unit.front(), sample, present);
    return m_store->broadBlockers(unit, sample, present).empty();
}

// The same preference order as always (principal cones, world axes, dual, other broad
// samples), answered from one pass over the unit's records: a cone fully covered by one
// present blocker is skipped and an untouched one is free without building masks.
std::optional<Motion> StoreUnitMotions::freeMotion(std::span<const std::uint32_t> unit,
                                                   const std::vector<char>& present, const MotionRules& rules) const
{
    if (rules.designated) {
        if (!rules.allows(*rules.designated) || !blockers(unit, *rules.designated, present).empty())
            return std::nullopt;
        return *rules.designated;
    }
    const std::optional<gpu::MotionQueries> dense = denseQueries(unit);
    const int midpoints = m_store->motionLayout().dualMidpoints;
    const bool dual = dense && rules.dual && midpoints > 0;
    if (dense) {
        const PresentCones cones = presentCones(coneSummary(unit, *dense), present);
        const gpu::ConeSampler& cone = m_store->motionLayout().cone;
        for (int axis : principalOrder(dense->axes())) {
            if (cones.full >> axis & 1)
                continue;
            std::optional<Motion> found;
            auto take = [&](std::uint32_t s) {
                Motion m = coneMotion(*dense, axis, s);
                if (rules.allows(m))
                    found = std::move(m);
                return found.has_value();
            };
            if (cones.partial >> axis & 1) {
                dense->firstFreeConeSample(axis, present, take);
            } else {
                for (std::uint32_t s : cone.byDistance())
                    if (take(s))
                        break;
            }
            if (found)
                return found;
        }
    }
    const gpu::CubeMapSampler& sampler = m_store->broadSampler();
    for (std::uint32_t s : m_worldAxes)
        if (rules.allows(sampler.direction(s)) && broadFree(unit, s, present))
            return translationMotion(MotionSource::WorldAxis, s, sampler.direction(s));
    const std::optional<PresentDual> dualState =
        dual ? presentDual(dualSummary(unit, *dense), std::uint32_t(gpu::kDualPairs * midpoints), present)
             : std::optional<PresentDual>();
    if (dualState) {
        const gpu::MotionLayout& layout = m_store->motionLayout();
        for (int j = 0; j < gpu::kDualPairs; ++j) {
            const auto [a, b] = gpu::dualPairAxes(j);
            for (int i = 0; i < midpoints; ++i) {
                if (!(layout.midpoint(dense->axes(), a, i) < dualState->depth[std::size_t(a)]))
                    break;  // s_i grows with i
                if (dualState->blocked.test(std::uint32_t(j * midpoints + i)))
                    continue;
                Motion m = dualMotion(*dense, a, b, i);
                if (rules.allows(m))
                    return m;
            }
        }
    }
    if (sampler.sampleCount() > 0) {
        const gpu::SampleMask free = freeBroad(unit, present);
        for (std::uint32_t s : m_broadOrder)
            if (!m_isWorldAxis[s] && free.test(s) && rules.allows(sampler.direction(s)))
                return translationMotion(MotionSource::Broad, s, sampler.direction(s));
    }
    return std::nullopt;
}

std::vector<std::uint32_t> StoreUnitMotions::storedPotential(std::span<const std::uint32_t> unit) const
{
    std::vector<std::uint32_t> list;
    if (m_store->broadSampler().sampleCount() > 0)
        for (std::uint32_t m : unit) {
            const std::vector<std::uint32_t> partners = m_store->broadPartners(m);
            list.insert(list.end(), partners.begin(), partners.end());
        }
    if (const std::optional<gpu::MotionQueries> dense = denseQueries(unit))
        for (const gpu::DirectedRecord r : dense->records())
            list.push_back(r.blocker());
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    std::erase_if(list, [&](std::uint32_t p) { return std::binary_search(unit.begin(), unit.end(), p); });
    return list;
}

std::vector<std::uint32_t> StoreUnitMotions::potentialBlockers(std::span<const std::uint32_t> unit,
                                                               const MotionRules& rules) const
{
    std::vector<std::uint32_t> list;
    if (unit.size() == 1) {
        // What the store says about one part never changes: work it out once.
        if (m_partPotential.empty())
            m_partPotential.resize(m_store->partCount());
        std::optional<std::vector<std::uint32_t>>& known = m_partPotential[unit.front()];
        if (!known)
            known = storedPotential(unit);
        list = *known;
    } else {
        list = storedPotential(unit);
    }
    if (rules.designated &&
        (rules.designated->source == MotionSource::Path || rules.designated->source == MotionSource::Designated)) {
        const std::vector<std::uint32_t> path = blockers(unit, *rules.designated, {});
        const std::size_t middle = list.size();
        list.insert(list.end(), path.begin(), path.end());
        std::inplace_merge(list.begin(), list.begin() + std::ptrdiff_t(middle), list.end());
        list.erase(std::unique(list.begin(), list.end()), list.end());
    }
    return list;
}

std::vector<CandidateMotion> StoreUnitMotions::candidates(std::span<const std::uint32_t> unit,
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
    const PresentCones cones = dense ? presentCones(coneSummary(unit, *dense), present) : PresentCones{};
    if (dense)
        for (int axis : principalOrder(dense->axes())) {
            // The motion the planner would take along the axis, else the axis itself (at once
            // when one present record covers the whole cone).
            std::uint32_t chosen = cone.centre();
            if (!(cones.full >> axis & 1))
                chosen =
                    dense
                        ->firstFreeConeSample(
                            axis, present, [&](std::uint32_t s) { return rules.allows(coneMotion(*dense, axis, s)); })
                        .value_or(chosen);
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
        const gpu::MotionLayout& layout = m_store->motionLayout();
        const int n = layout.dualMidpoints;
        // Present blockers per dual sample (a primary hit at or before the midpoint, or a
        // secondary block), counted in one pass over the records.
        std::vector<double> distance(std::size_t(6 * n));
        for (int a = 0; a < 6; ++a)
            for (int i = 0; i < n; ++i)
                distance[std::size_t(a * n + i)] = layout.midpoint(dense->axes(), a, i);
        const DualSummary& records = dualSummary(unit, *dense);
        const std::size_t words = (std::size_t(gpu::kDualPairs * n) + 63) / 64;
        auto blocks = [&](std::size_t r, int j, int i) {
            const int a = gpu::dualPairAxes(j)[0];
            const std::size_t id = std::size_t(j * n + i);
            return records.full[r] || records.depths[r][std::size_t(a)] <= distance[std::size_t(a * n + i)] ||
                   (records.bits[r * words + id / 64] >> (id % 64) & 1);
        };
        std::vector<std::uint32_t> counts(std::size_t(gpu::kDualPairs * n), 0);
        for (std::size_t r = 0; r < records.blockers.size(); ++r)
            if (present.empty() || present[records.blockers[r]])
                for (int j = 0; j < gpu::kDualPairs; ++j)
                    for (int i = 0; i < n; ++i)
                        counts[std::size_t(j * n + i)] += blocks(r, j, i) ? 1 : 0;
        for (int j = 0; j < gpu::kDualPairs; ++j) {
            const auto [a, b] = gpu::dualPairAxes(j);
            if (!rules.allows(dualMotion(*dense, a, b, 0)))
                continue;  // both legs are the same for every midpoint of the pair
            // The first feasible midpoint, else the first with the fewest blockers.
            int best = 0;
            for (int i = 1; i < n; ++i)
                if (counts[std::size_t(j * n + i)] < counts[std::size_t(j * n + best)])
                    best = i;
            std::vector<std::uint32_t> list;
            for (std::size_t r = 0; r < records.blockers.size(); ++r)
                if ((present.empty() || present[records.blockers[r]]) && blocks(r, j, best))
                    list.push_back(records.blockers[r]);
            out.push_back({dualMotion(*dense, a, b, best), std::move(list)});
        }
    }
    if (sampler.sampleCount() > 0) {
        // The least-blocked other broad sample: count present blockers per sample once.
        std::vector<std::uint32_t> counts(sampler.sampleCount(), 0);
        std::vector<std::uint32_t> partners;
        for (std::uint32_t member : unit) {
            const std::vector<std::uint32_t> own = m_store->broadPartners(member);
            partners.insert(partners.end(), own.begin(), own.end());
        }
        std::sort(partners.begin(), partners.end());
        partners.erase(std::unique(partners.begin(), partners.end()), partners.end());
        for (std::uint32_t b : partners) {
            if ((!present.empty() && !present[b]) || std::binary_search(unit.begin(), unit.end(), b))
                continue;
            gpu::SampleMask mask(sampler.sampleCount());
            for (std::uint32_t member : unit)
                mask |= m_store->broadMask(member, b);
            const std::vector<std::uint64_t>& words = mask.words();
            for (std::size_t w = 0; w < words.size(); ++w)
                for (std::uint64_t bits = words[w]; bits; bits &= bits - 1)
                    ++counts[64 * w + std::size_t(std::countr_zero(bits))];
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

std::vector<std::uint32_t> StoreUnitMotions::blockers(std::span<const std::uint32_t> unit, const Motion& motion,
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
        throw PlanConstraintError("a custom path is tested on demand and needs the project's prepared geometry, "
                                  "which this planner was not given");
    std::vector<double> pathKey;
    for (const gpu::PathSegment& s : motion.segments)
        pathKey.insert(pathKey.end(), {s.direction.x(), s.direction.y(), s.direction.z(), s.length});
    auto key = std::make_pair(std::vector<std::uint32_t>(unit.begin(), unit.end()), std::move(pathKey));
    auto it = m_paths.find(key);
    if (it == m_paths.end()) {
        std::vector<std::uint32_t> all;
        for (const std::vector<std::uint32_t>& segment :
             gpu::pathBlockers(*m_onDemand->scene, *m_onDemand->geometries, unit, motion.segments, {},
                               m_onDemand->primitives, nullptr, &sharedBvhs()))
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

std::optional<PlannerNote> StoreUnitMotions::limitation(std::span<const std::uint32_t> unit) const
{
    if (unit.size() < 2 || m_onDemand || !m_store->hasMotionSamples())
        return std::nullopt;
    std::string parts;
    for (std::uint32_t p : unit)
        parts += (parts.empty() ? "" : ", ") + std::to_string(p);
    const bool broad = m_store->broadSampler().sampleCount() > 0;
    PlannerNote note;
    note.kind = broad ? NoteKind::FusedOnlyBroad : NoteKind::FusedCannotMove;
    note.text =
        "fused group {" + parts + "} has no dense or dual samples of its own (no prepared geometry was given)" +
        (broad ? ": only its members' broad samples are used" : " and the store has no broad samples: it cannot move");
    note.parts.assign(unit.begin(), unit.end());
    return note;
}

std::vector<gpu::PreparedGeometry> preparedGeometries(const gpu::Scene& scene,
                                                      const std::vector<gpu::GeometryReport>& reports)
{
    std::vector<gpu::PreparedGeometry> prepared(scene.geometries.size());
    std::vector<char> reported(scene.geometries.size(), 0);
    for (const gpu::GeometryReport& r : reports)
        if (r.geometry < scene.geometries.size()) {
            prepared[r.geometry] = gpu::prepareAsReported(scene, r);
            reported[r.geometry] = 1;
        }
    for (std::size_t g = 0; g < scene.geometries.size(); ++g)
        if (!reported[g])
            prepared[g] = gpu::prepareGeometry(scene.geometries[g], gpu::isClosedManifold(scene.geometries[g]), 0);
    return prepared;
}

// --- local blocking from contacts --------------------------------------------------------

LocalUnitMotions::LocalUnitMotions(const gpu::ContactGraph& contacts, const Eigen::Vector3d& up, int broadResolution,
                                   std::vector<gpu::MotionAxes> partAxes)
    : m_contacts(&contacts), m_sampler(broadResolution), m_axes(std::move(partAxes))
{
    const Eigen::Vector3d u = up.norm() > 0 ? up.normalized() : Eigen::Vector3d::UnitY();
    m_worldAxes = worldAxisSamples(m_sampler, u);
    m_broadOrder = upwardSampleOrder(m_sampler, u);
}

std::vector<Motion> LocalUnitMotions::orderedMotions(std::span<const std::uint32_t> unit) const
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

std::optional<Motion> LocalUnitMotions::freeMotion(std::span<const std::uint32_t> unit,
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

std::vector<CandidateMotion> LocalUnitMotions::candidates(std::span<const std::uint32_t> unit,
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

std::vector<std::uint32_t> LocalUnitMotions::potentialBlockers(std::span<const std::uint32_t> unit,
                                                               const MotionRules&) const
{
    std::vector<std::uint32_t> list;
    for (std::uint32_t member : unit)
        if (member < m_contacts->neighbours.size())
            for (std::uint32_t other : m_contacts->neighbours[member])
                if (!std::binary_search(unit.begin(), unit.end(), other))
                    list.push_back(other);
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
    return list;
}

std::vector<std::uint32_t> LocalUnitMotions::blockers(std::span<const std::uint32_t> unit, const Motion& motion,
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
