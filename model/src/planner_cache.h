// The inside of PlanCache (planner.h): per unit and rules, its potential blockers and its free
// motion for each set of absent potential blockers seen so far.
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
    struct UnitEntry {
        std::vector<std::uint32_t> potential;  // UnitMotions::potentialBlockers
        std::unordered_map<AbsentKey, std::optional<Motion>, AbsentKeyHash> free;
    };

    const UnitMotions* motions = nullptr;
    std::unordered_map<UnitKey, UnitEntry, UnitKeyHash> units;
    std::size_t answers = 0;

    // The entry of `unit` under `rules`, made (with its potential blockers) on first use; the
    // cache is emptied first if it was filled with other motions.
    UnitEntry& entry(const UnitMotions& motions, const std::vector<std::uint32_t>& unit, const MotionRules& rules);
};

}  // namespace unbolt::model
