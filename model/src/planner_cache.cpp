// PlanCache (see planner_cache.h).
#include "planner_cache.h"

#include <cstring>

namespace unbolt::model {

namespace {

std::uint64_t splitMix(std::uint64_t x)
{
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

std::uint64_t hashCombine(std::uint64_t seed, std::uint64_t value)
{
    return splitMix(seed ^ (value + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2)));
}

}  // namespace

std::uint64_t zobristA(std::uint32_t part)
{
    return splitMix(2 * std::uint64_t(part) + 1);
}

std::uint64_t zobristB(std::uint32_t part)
{
    return splitMix(splitMix(2 * std::uint64_t(part) + 2) ^ 0x5bd1e9955bd1e995ull);
}

std::vector<double> rulesSignature(const MotionRules& rules)
{
    std::vector<double> signature{rules.dual ? 1.0 : 0.0};
    if (rules.designated) {
        signature.insert(signature.end(), {1.0, double(rules.designated->source), double(rules.designated->sample)});
        for (const gpu::PathSegment& s : rules.designated->segments)
            signature.insert(signature.end(), {s.direction.x(), s.direction.y(), s.direction.z(), s.length});
    }
    for (const ExcludedDirection& e : rules.excluded)
        signature.insert(signature.end(), {2.0, e.direction.x(), e.direction.y(), e.direction.z(), e.tolerance});
    return signature;
}

std::size_t PlanCache::Data::UnitKeyHash::operator()(const UnitKey& key) const
{
    std::uint64_t h = key.unit.size();
    for (std::uint32_t p : key.unit)
        h = hashCombine(h, p);
    for (double x : key.rules) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &x, sizeof bits);
        h = hashCombine(h, bits);
    }
    return std::size_t(h);
}

PlanCache::Data::UnitEntry& PlanCache::Data::entry(const UnitMotions& queries, const std::vector<std::uint32_t>& unit,
                                                   const MotionRules& rules, const std::vector<double>& signature)
{
    if (motions != &queries) {
        units.clear();
        watchers.assign(queries.partCount(), {});
        m_unindexed.clear();
        answers = 0;
        motions = &queries;
    }
    m_probe.unit.assign(unit.begin(), unit.end());
    m_probe.rules.assign(signature.begin(), signature.end());
    auto it = units.find(m_probe);
    if (it == units.end()) {
        UnitEntry fresh;
        fresh.potential = queries.potentialBlockers(unit, rules);
        it = units.emplace(m_probe, std::move(fresh)).first;
        m_unindexed.push_back(&it->second);
    }
    return it->second;
}

void PlanCache::Data::indexWatchers()
{
    if (m_unindexed.empty())
        return;
    // Plain push_back: its geometric growth keeps a part that many levels' entries watch from
    // being copied again for every level (an exact reserve per level did that).
    for (UnitEntry* e : m_unindexed)
        for (std::uint32_t p : e->potential)
            if (p < watchers.size())
                watchers[p].push_back(e);
    m_unindexed.clear();
}

PlanCache::PlanCache() : m_data(std::make_unique<Data>()) {}

PlanCache::~PlanCache() = default;

void PlanCache::clear()
{
    m_data = std::make_unique<Data>();
}

std::size_t PlanCache::answers() const
{
    return m_data->answers;
}

}  // namespace unbolt::model
