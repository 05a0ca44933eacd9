// Stuck targets and interlocking groups (see planner_stuck.h). The blocking graph has an edge
// from each unit to the units blocking its least-blocked motion; its strongly connected sets,
// smallest first, are checked with only the set present: one in which no unit can move even
// then is an interlocking group.
#include "planner_stuck.h"

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <set>

namespace unbolt::model {
namespace {

constexpr std::size_t kPairsNamed = 12;  // the note's text names this many pairs, then counts the rest

// The note on stuck units that no sampled motion separates from one of their blockers even with
// only the two present: they interlock, or their surfaces overlap or touch where a part could
// not be eroded, so every direction reads blocked (the motions cannot tell these apart; the
// preprocessing's overlap and erosion reports can). Designated motions and excluded directions
// do not count: a pair kept together only by them is the user's doing. None when there are none.
std::optional<PlannerNote> inseparablePairsNote(const UnitMotions& motions,
                                                const std::vector<std::vector<std::uint32_t>>& units,
                                                const std::vector<int>& stuckTargets,
                                                const std::map<int, std::vector<int>>& edges, bool dual,
                                                std::size_t partCount)
{
    const MotionRules anyMotion{nullptr, {}, dual};  // the geometry's verdict, not the constraints'

    std::set<std::pair<int, int>> checked, pairs;  // unit pairs, lower first
    std::vector<char> onlyTheTwo(partCount, 0);
    auto mark = [&](int u, int v, char value) {
        for (int w : {u, v})
            for (std::uint32_t p : units[std::size_t(w)])
                onlyTheTwo[p] = value;
    };
    for (int u : stuckTargets) {
        const auto out = edges.find(u);
        if (out == edges.end())
            continue;
        for (int v : out->second) {
            const std::pair<int, int> key{std::min(u, v), std::max(u, v)};
            if (!checked.insert(key).second)
                continue;
            mark(u, v, 1);
            if (!motions.freeMotion(units[std::size_t(u)], onlyTheTwo, anyMotion) &&
                !motions.freeMotion(units[std::size_t(v)], onlyTheTwo, anyMotion))
                pairs.insert(key);
            mark(u, v, 0);
        }
    }
    if (pairs.empty())
        return std::nullopt;
    PlannerNote note;
    note.kind = NoteKind::InseparablePairs;
    note.text = std::to_string(pairs.size()) +
                " pair(s) of parts cannot be separated by any sampled motion even with only the two present: "
                "they interlock, overlap, or touch where a part could not be eroded (see the overlapping "
                "pairs and the un-eroded parts); fuse them or correct the geometry:";
    for (const auto& [u, v] : pairs) {
        const std::vector<std::uint32_t>&first = units[std::size_t(u)], &second = units[std::size_t(v)];
        if (note.pairs.size() < kPairsNamed)
            note.text += " " + std::to_string(first.front()) + "–" + std::to_string(second.front());
        note.pairs.push_back({first, second});
        note.parts.insert(note.parts.end(), first.begin(), first.end());
        note.parts.insert(note.parts.end(), second.begin(), second.end());
    }
    if (pairs.size() > kPairsNamed)
        note.text += " and " + std::to_string(pairs.size() - kPairsNamed) + " more";
    std::sort(note.parts.begin(), note.parts.end());
    note.parts.erase(std::unique(note.parts.begin(), note.parts.end()), note.parts.end());
    return note;
}

}  // namespace

void reportStuck(const UnitMotions& motions, const std::vector<std::vector<std::uint32_t>>& units,
                 const std::vector<int>& unitOf, const std::vector<char>& present,
                 const std::vector<const Motion*>& designated, std::span<const ExcludedDirection> excluded,
                 const std::vector<int>& stuckTargets, bool dual, int parent, PlanResult& result)
{
    auto rulesFor = [&](int u) { return MotionRules{designated[std::size_t(u)], excluded, dual}; };
    // The least-blocked allowed motion of each unit reachable from the stuck targets.
    std::map<int, std::optional<CandidateMotion>> best;
    std::map<int, std::vector<int>> edges;
    std::vector<int> queue(stuckTargets.begin(), stuckTargets.end());
    for (int u : queue)
        best[u];
    for (std::size_t next = 0; next < queue.size(); ++next) {
        const int u = queue[next];
        std::optional<CandidateMotion>& chosen = best[u];
        for (CandidateMotion& c : motions.candidates(units[std::size_t(u)], present, rulesFor(u)))
            if (!chosen || c.blockers.size() < chosen->blockers.size())
                chosen = std::move(c);
        if (!chosen)
            continue;
        std::vector<int>& out = edges[u];
        for (std::uint32_t b : chosen->blockers) {
            const int v = unitOf[b];
            if (v < 0 || std::find(out.begin(), out.end(), v) != out.end())
                continue;
            out.push_back(v);
            if (best.try_emplace(v).second)
                queue.push_back(v);
        }
    }
    for (int u : stuckTargets) {
        StuckUnit s;
        s.parts = units[std::size_t(u)];
        s.best = best[u];
        if (s.best)
            s.blockedBy = s.best->blockers;
        s.reason = s.best && s.best->blockers.empty() ? StuckReason::WouldLeaveFloating : StuckReason::Blocked;
        s.parent = parent;
        result.stuck.push_back(std::move(s));
    }
    if (std::optional<PlannerNote> note =
            inseparablePairsNote(motions, units, stuckTargets, edges, dual, present.size()))
        result.notes.push_back(std::move(*note));

    // Tarjan's strongly connected components over the explored units.
    std::map<int, int> index, low;
    std::vector<int> stack;
    std::map<int, bool> onStack;
    std::vector<std::vector<int>> components;
    int counter = 0;
    std::function<void(int)> visit = [&](int u) {
        index[u] = low[u] = counter++;
        stack.push_back(u);
        onStack[u] = true;
        for (int v : edges[u]) {
            if (!index.count(v)) {
                visit(v);
                low[u] = std::min(low[u], low[v]);
            } else if (onStack[v]) {
                low[u] = std::min(low[u], index[v]);
            }
        }
        if (low[u] == index[u]) {
            std::vector<int> component;
            int v = -1;
            do {
                v = stack.back();
                stack.pop_back();
                onStack[v] = false;
                component.push_back(v);
            } while (v != u);
            if (component.size() >= 2)
                components.push_back(std::move(component));
        }
    };
    for (const auto& [u, motion] : best)
        if (!index.count(u))
            visit(u);
    auto partsOf = [&](const std::vector<int>& component) {
        std::vector<std::uint32_t> parts;
        for (int u : component)
            parts.insert(parts.end(), units[std::size_t(u)].begin(), units[std::size_t(u)].end());
        std::sort(parts.begin(), parts.end());
        return parts;
    };
    std::vector<std::vector<std::uint32_t>> groups;
    for (const std::vector<int>& c : components)
        groups.push_back(partsOf(c));
    std::vector<std::size_t> order(groups.size());
    for (std::size_t i = 0; i < order.size(); ++i)
        order[i] = i;
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        return groups[a].size() != groups[b].size() ? groups[a].size() < groups[b].size() : groups[a] < groups[b];
    });
    std::optional<InterlockingGroup> found;
    for (std::size_t i : order) {
        std::vector<char> alone(present.size(), 0);
        for (std::uint32_t p : groups[i])
            alone[p] = 1;
        bool interlocked = true;
        for (int u : components[i])
            if (motions.freeMotion(units[std::size_t(u)], alone, rulesFor(u))) {
                interlocked = false;
                break;
            }
        if (interlocked) {
            found = InterlockingGroup{groups[i], true};
            break;
        }
        if (!found)
            found = InterlockingGroup{groups[i], false};
    }
    if (found) {
        const std::optional<InterlockingGroup>& old = result.interlocking;
        const bool better = !old || (found->verified && !old->verified) ||
                            (found->verified == old->verified && found->parts.size() < old->parts.size());
        if (better)
            result.interlocking = found;
    }
}

}  // namespace unbolt::model
