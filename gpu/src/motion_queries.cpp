// Queries over dense, depth and dual records (see motion_queries.h).
#include "unbolt/gpu/motion_queries.h"

#include <algorithm>
#include <bit>
#include <cmath>

namespace unbolt::gpu {

bool DirectedBlocking::empty() const
{
    for (int k = 0; k < 6; ++k)
        if (dense[std::size_t(k)].any() || depth[std::size_t(k)] < infinity())
            return false;
    return !dual.any();
}

std::array<double, 6> DirectedRecord::depths() const
{
    std::array<double, 6> d;
    for (int k = 0; k < 6; ++k)
        d[std::size_t(k)] = depth(k);
    return d;
}

DirectedBlocking DirectedRecord::toBlocking() const
{
    DirectedBlocking r;
    r.blocker = blocker();
    r.depth = depths();
    const auto compact = [](const MaskView& m) {
        return CompactMask::fromParts(m.encoding(), m.size(),
                                      std::vector<std::uint32_t>(m.data().begin(), m.data().end()));
    };
    for (int k = 0; k < 6; ++k)
        r.dense[std::size_t(k)] = compact(dense(k));
    r.dual = compact(dual());
    return r;
}

void DirectedRecords::reserve(std::size_t records, std::size_t depths, std::size_t words)
{
    m_entries.reserve(records);
    m_depths.reserve(depths);
    m_words.reserve(words);
}

void DirectedRecords::append(const DirectedBlocking& r)
{
    DirectedEntry e;
    e.blocker = r.blocker;
    e.depths = m_depths.size();
    e.words = m_words.size();
    for (int k = 0; k < 6; ++k)
        if (r.depth[std::size_t(k)] < DirectedBlocking::infinity()) {
            e.finite |= std::uint8_t(1u << k);
            m_depths.push_back(r.depth[std::size_t(k)]);
        }
    for (std::size_t k = 0; k < 7; ++k) {
        const CompactMask& m = k < 6 ? r.dense[k] : r.dual;
        e.encoding[k] = m.encoding();
        m_words.insert(m_words.end(), m.data().begin(), m.data().end());
        e.ends[k] = std::uint32_t(m_words.size() - e.words);
    }
    m_entries.push_back(e);
}

void DirectedRecords::appendChecked(std::uint32_t blocker, std::uint8_t finite, std::span<const double> depths,
                                    const std::array<MaskEncoding, 7>& encoding,
                                    const std::array<std::uint32_t, 7>& counts, std::span<const std::uint32_t> masks)
{
    if (finite >= 64 || std::size_t(std::popcount(unsigned(finite))) != depths.size())
        throw StoreFormatError("blocking data is corrupt (depth flags)");
    for (double d : depths)
        if (!(d >= 0) || !std::isfinite(d))
            throw StoreFormatError("blocking data is corrupt (depth)");
    DirectedEntry e;
    e.blocker = blocker;
    e.finite = finite;
    e.encoding = encoding;
    e.depths = m_depths.size();
    e.words = m_words.size();
    std::uint64_t end = 0;
    for (std::size_t k = 0; k < 7; ++k) {
        if (end + counts[k] > masks.size())
            throw StoreFormatError("blocking data is corrupt (mask words)");
        MaskView::validate(encoding[k], k < 6 ? m_coneSamples : m_dualSamples, masks.subspan(end, counts[k]));
        end += counts[k];
        e.ends[k] = std::uint32_t(end);
    }
    if (end != masks.size())
        throw StoreFormatError("blocking data is corrupt (mask words)");
    m_depths.insert(m_depths.end(), depths.begin(), depths.end());
    m_words.insert(m_words.end(), masks.begin(), masks.end());
    m_entries.push_back(e);
}

bool DirectedRecords::operator==(const DirectedRecords& other) const
{
    // Entries hold offsets that follow from the contents, so equal contents give equal bytes.
    if (m_coneSamples != other.m_coneSamples || m_dualSamples != other.m_dualSamples ||
        m_entries.size() != other.m_entries.size() || m_depths != other.m_depths || m_words != other.m_words)
        return false;
    for (std::size_t i = 0; i < m_entries.size(); ++i) {
        const DirectedEntry &x = m_entries[i], &y = other.m_entries[i];
        if (x.blocker != y.blocker || x.finite != y.finite || x.encoding != y.encoding || x.depths != y.depths ||
            x.words != y.words || x.ends != y.ends)
            return false;
    }
    return true;
}

void DirectedRecords::snapDepths(const DirectedRecords& reference, double tolerance)
{
    if (m_depths.size() != reference.m_depths.size())
        return;
    for (std::size_t i = 0; i < m_depths.size(); ++i)
        if (std::abs(m_depths[i] - reference.m_depths[i]) <= tolerance)
            m_depths[i] = reference.m_depths[i];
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
    for (const DirectedRecord r : m_records)
        if (counts(r, present))
            r.dense(axis).orInto(blocked);
    return blocked.complement();
}

std::optional<std::uint32_t> MotionQueries::firstFreeConeSample(int axis, const std::vector<char>& present,
                                                                const std::function<bool(std::uint32_t)>& accept) const
{
    std::vector<MaskView> masks;
    for (const DirectedRecord r : m_records)
        if (counts(r, present)) {
            const MaskView mask = r.dense(axis);
            if (mask.encoding() == MaskEncoding::Full)
                return std::nullopt;
            if (mask.any())
                masks.push_back(mask);
        }
    // The blocked bits of a word, ORed over the masks when the search first reaches it: the
    // nearest samples are usually free, so most words are never looked at.
    const std::size_t words = (std::size_t(m_layout->cone.sampleCount()) + 63) / 64;
    std::vector<std::uint64_t> blocked(words, 0);
    std::vector<char> known(words, 0);
    for (std::uint32_t s : m_layout->cone.byDistance()) {
        const std::uint32_t w = s >> 6;
        if (!known[w]) {
            known[w] = 1;
            for (const MaskView& mask : masks)
                blocked[w] |= mask.word(w);
        }
        if (!(blocked[w] >> (s & 63) & 1) && accept(s))
            return s;
    }
    return std::nullopt;
}

std::optional<ConeMotion> MotionQueries::coneMotion(int axis, const std::vector<char>& present) const
{
    const std::optional<std::uint32_t> s = firstFreeConeSample(axis, present, [](std::uint32_t) { return true; });
    return s ? std::optional<ConeMotion>(coneSample(axis, *s)) : std::nullopt;
}

double MotionQueries::primaryDepth(int axis, const std::vector<char>& present) const
{
    double depth = DirectedBlocking::infinity();
    for (const DirectedRecord r : m_records)
        if (counts(r, present))
            depth = std::min(depth, r.depth(axis));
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
        for (const DirectedRecord r : m_records)
            if (counts(r, present) && r.dual().test(base + std::uint32_t(i))) {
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
    for (const DirectedRecord r : m_records)
        if (counts(r, present) && r.dense(axis).test(sample))
            blockers.push_back(r.blocker());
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
    for (const DirectedRecord r : m_records)
        if (counts(r, present) && (r.depth(axisA) <= s || r.dual().test(id)))
            blockers.push_back(r.blocker());
    std::sort(blockers.begin(), blockers.end());
    return blockers;
}

}  // namespace unbolt::gpu
