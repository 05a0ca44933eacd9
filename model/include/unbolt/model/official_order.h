// How a planned sequence compares with the model's official building order (LDraw "0 STEP",
// Part::officialStep): the planned assembly order is the disassembly read backwards, and every
// pair of parts from different official steps either agrees with it, disagrees, or is tied
// (the plan moves both in one step, or leaves both in place).
#pragma once

#include "unbolt/model/assembly.h"
#include "unbolt/model/planner.h"

#include <cstddef>
#include <optional>

namespace unbolt::model {

struct OfficialOrderAgreement {
    std::size_t parts = 0;  // parts with an official step
    std::size_t steps = 0;  // distinct official steps among them
    std::size_t agreeing = 0, disagreeing = 0, tied = 0;

    std::size_t pairs() const { return agreeing + disagreeing + tied; }
    // Agreeing among the pairs the plan orders (0 when it orders none).
    double agreement() const;
    // Kendall's τ-b-like score in [−1, 1]: (agreeing − disagreeing) / pairs.
    double tau() const;
};

// nullopt when no part has an official step.
std::optional<OfficialOrderAgreement> compareWithOfficialOrder(const Assembly& assembly, const PlanResult& plan);

}  // namespace unbolt::model
