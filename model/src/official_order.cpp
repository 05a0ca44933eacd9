// Planned against official building order (official_order.h).
#include "unbolt/model/official_order.h"

#include <algorithm>
#include <set>

namespace unbolt::model {

double OfficialOrderAgreement::agreement() const
{
    const std::size_t ordered = agreeing + disagreeing;
    return ordered == 0 ? 0.0 : double(agreeing) / double(ordered);
}

double OfficialOrderAgreement::tau() const
{
    return pairs() == 0 ? 0.0 : (double(agreeing) - double(disagreeing)) / double(pairs());
}

std::optional<OfficialOrderAgreement> compareWithOfficialOrder(const Assembly& assembly, const PlanResult& plan)
{
    // The planned assembly rank: parts that stay in place come first (rank 0), the part
    // removed last next, the first one removed last.
    std::vector<std::size_t> rank(assembly.parts.size(), 0);
    std::vector<bool> ranked(assembly.parts.size(), false);
    for (std::size_t s = 0; s < plan.steps.size(); ++s)
        for (std::uint32_t p : plan.steps[s].parts)
            if (p < rank.size() && !ranked[p]) {
                ranked[p] = true;
                rank[p] = plan.steps.size() - s;
            }
    std::vector<std::size_t> withSteps;
    std::set<int> steps;
    for (std::size_t p = 0; p < assembly.parts.size(); ++p)
        if (assembly.parts[p].officialStep >= 0) {
            withSteps.push_back(p);
            steps.insert(assembly.parts[p].officialStep);
        }
    if (withSteps.empty())
        return std::nullopt;
    OfficialOrderAgreement result;
    result.parts = withSteps.size();
    result.steps = steps.size();
    for (std::size_t i = 0; i < withSteps.size(); ++i)
        for (std::size_t j = i + 1; j < withSteps.size(); ++j) {
            const std::size_t a = withSteps[i], b = withSteps[j];
            const int official = assembly.parts[a].officialStep - assembly.parts[b].officialStep;
            if (official == 0)
                continue;
            if (rank[a] == rank[b])
                ++result.tied;
            else if ((official < 0) == (rank[a] < rank[b]))
                ++result.agreeing;
            else
                ++result.disagreeing;
        }
    return result;
}

}  // namespace unbolt::model
