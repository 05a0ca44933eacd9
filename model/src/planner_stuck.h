// The planner's report on targets it could not reach: the least-blocked motion of each stuck
// unit, and the smallest interlocking group among what blocks them (for the user to fuse).
#pragma once

#include "unbolt/model/planner.h"

#include <span>
#include <vector>

namespace unbolt::model {

// `present`: the parts that remained when the peel stopped; `stuckTargets`: unit indices.
void reportStuck(const UnitMotions& motions, const std::vector<std::vector<std::uint32_t>>& units,
                 const std::vector<int>& unitOf, const std::vector<char>& present,
                 const std::vector<const Motion*>& designated, std::span<const ExcludedDirection> excluded,
                 const std::vector<int>& stuckTargets, bool dual, int parent, PlanResult& result);

}  // namespace unbolt::model
