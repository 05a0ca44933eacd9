// The inside of PlanCache (planner.h): per unit and rules, its potential blockers, its free
// motion for each set of absent potential blockers seen so far and the blockers of the motions
// it was removed by; per part, the entries that watch it (hold it among their potential
// blockers), so that a level need not build that index again.
#pragma once

#include "unbolt/model/planner.h"

#include <cstdint>
#include <optional>
#include <unordered_map>
#include <vector>

namespace unbolt::model {

// Two independent Zobrist keys of a part: XORed over a set, they name the set.
std::uint64_t zobristA(std::uint32_t part);
std::uint64_t zobristB(std::uint32_t part);

// Everything a unit's answers depend on besides the present parts: its designated motion,
// the excluded directions and whether dual motions are allowed.
std::vector<double> rulesSignature(const MotionRules& rules);

struct PlanCache::Data {
    struct UnitKey {
        std::vector<std::uint32_t> unit;
        std::vector<double> rules;
        bool operator==(const UnitKey&) const = default;
    };
    struct UnitKeyHash {
        std::size_t operator()(const UnitKey& key) const;
    };
    struct AbsentKey {
        std::uint64_t a = 0, b = 0;
        bool operator==(const AbsentKey&) const = default;
    };
    struct AbsentKeyHash {
        std::size_t operator()(const AbsentKey& key) const { return std::size_t(key.a ^ (key.b >> 7)); }
    };
    // A motion of the unit (its source and sample: within one entry they name it) and the
    // parts of the level it leaves (two Zobrist keys of that set).
    struct BlockersKey {
        std::uint64_t a = 0, b = 0;
        std::int64_t sample = 0;
        std::uint8_t source = 0;
        bool operator==(const BlockersKey&) const = default;
    };
    struct BlockersKeyHash {
        std::size_t operator()(const BlockersKey& key) const
        {
            return std::size_t(key.a ^ (key.b >> 7) ^ (std::uint64_t(key.sample) * 0x9e3779b97f4a7c15ull) ^ key.source);
        }
    };
    struct UnitEntry {
        std::vector<std::uint32_t> potential;  // UnitMotions::potentialBlockers
        std::unordered_map<AbsentKey, std::optional<Motion>, AbsentKeyHash> free;
        std::unordered_map<BlockersKey, std::vector<std::uint32_t>, BlockersKeyHash> blockers;
        // The level (numbered per plan step by `levels`) and unit this entry serves now.
        std::uint64_t level = 0;
        int unit = -1;
    };

    const UnitMotions* motions = nullptr;
    std::unordered_map<UnitKey, UnitEntry, UnitKeyHash> units;
    std::vector<std::vector<UnitEntry*>> watchers;  // per part: the entries with it among their potential
    std::uint64_t levels = 0;
    std::size_t answers = 0;

    // The entry of `unit` under the rules whose rulesSignature() is `signature`, made (with its
    // potential blockers) on first use; the cache is emptied first if it was filled with other
    // motions.
    UnitEntry& entry(const UnitMotions& motions, const std::vector<std::uint32_t>& unit, const MotionRules& rules,
                     const std::vector<double>& signature);
    // Adds the entries made since the last call to `watchers`, growing each part's list once.
    void indexWatchers();

private:
    UnitKey m_probe;                      // reused for look-ups, so that finding an entry allocates nothing
    std::vector<UnitEntry*> m_unindexed;  // made by entry(), not yet in `watchers`
};

}  // namespace unbolt::model
