// The planner (see planner.h): peel, prune, stabilise, order, then take separated partitions
// apart on their own. Every choice is made in a fixed order (unit index, then preference), so
// the same input always gives the same sequence.
#include "unbolt/model/planner.h"

#include "planner_stuck.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <map>
#include <numeric>

namespace unbolt::model {

std::vector<PartMass> partMasses(const gpu::Scene& scene)
{
    std::vector<PartMass> masses(scene.parts.size());
    for (std::size_t i = 0; i < scene.parts.size(); ++i) {
        const gpu::ScenePart& part = scene.parts[i];
        const gpu::TriangleMesh& mesh = scene.geometries[part.geometry];
        double volume = 0;
        Eigen::Vector3d moment = Eigen::Vector3d::Zero();
        for (const gpu::Triangle& t : mesh.triangles) {
            const Eigen::Vector3d& a = mesh.vertices[t[0]];
            const Eigen::Vector3d& b = mesh.vertices[t[1]];
            const Eigen::Vector3d& c = mesh.vertices[t[2]];
            const double v = a.dot(b.cross(c)) / 6.0;
            volume += v;
            moment += v * (a + b + c) / 4.0;
        }
        const gpu::BoundingBox box = gpu::worldBoundingBox(scene, i);
        const double scale = box.isEmpty() ? 0.0 : (box.max - box.min).prod();
        if (volume > 1e-9 * scale && volume > 0) {
            masses[i].volume = volume;
            masses[i].centroid = part.toWorld(moment / volume);
        } else {
            masses[i].centroid = box.isEmpty() ? part.translation : Eigen::Vector3d(0.5 * (box.min + box.max));
        }
    }
    return masses;
}

// One (sub-)assembly being planned: its units, what remains, what was removed and how.
struct Planner::Level {
    std::vector<std::uint32_t> parts;                      // sorted
    std::vector<std::vector<std::uint32_t>> units;         // sorted members; units ordered by first member
    std::vector<int> unitOf;                               // per assembly part; −1 outside the level
    std::vector<char> present;                             // per assembly part
    std::vector<char> removed, target;                     // per unit
    std::vector<std::optional<Motion>> motion;             // per unit, once removed
    std::vector<std::vector<std::uint32_t>> blockerParts;  // per removed unit, in the whole level
    std::vector<std::vector<int>> blockerUnits;
    std::vector<const Motion*> designated;  // per unit
    std::vector<int> component;             // initial contact component per assembly part; −1 outside
    int baseUnit = -1;
    // Scratch for the searches.
    mutable std::vector<int> stamp;
    mutable int generation = 0;
};

namespace {

using PartList = std::vector<std::uint32_t>;

bool isSubset(const PartList& small, const PartList& large)
{
    return std::includes(large.begin(), large.end(), small.begin(), small.end());
}

}  // namespace

Planner::Planner(const MotionQueries& motions, const gpu::ContactGraph& contacts, std::vector<PartMass> masses)
    : m_motions(&motions), m_contacts(&contacts), m_masses(std::move(masses)), m_partCount(motions.partCount())
{
    if (m_masses.size() != m_partCount)
        m_masses.assign(m_partCount, PartMass{});
}

void Planner::checkConstraints(const PlanConstraints& c) const
{
    auto checkParts = [&](const PartList& list, const char* what) {
        for (std::uint32_t p : list)
            if (p >= m_partCount)
                throw PlanConstraintError(std::string(what) + " names part " + std::to_string(p) +
                                          ", but the assembly has " + std::to_string(m_partCount) + " parts");
    };
    std::vector<PartList> partitions;
    for (PartList p : c.partitions) {
        checkParts(p, "a partition");
        std::sort(p.begin(), p.end());
        if (std::adjacent_find(p.begin(), p.end()) != p.end())
            throw PlanConstraintError("a partition names a part twice");
        partitions.push_back(std::move(p));
    }
    for (std::size_t i = 0; i < partitions.size(); ++i)
        for (std::size_t j = i + 1; j < partitions.size(); ++j) {
            PartList common;
            std::set_intersection(partitions[i].begin(), partitions[i].end(), partitions[j].begin(),
                                  partitions[j].end(), std::back_inserter(common));
            if (!common.empty() && !isSubset(partitions[i], partitions[j]) && !isSubset(partitions[j], partitions[i]))
                throw PlanConstraintError("two partitions overlap without one containing the other (part " +
                                          std::to_string(common.front()) + ")");
        }
    for (const DesignatedMotion& d : c.designated) {
        checkParts(d.parts, "a designated motion");
        if (d.motion.segments.empty())
            throw PlanConstraintError("a designated motion has no segments");
    }
    checkParts(c.targets, "--targets");
    if (c.base && *c.base >= m_partCount)
        throw PlanConstraintError("the base part " + std::to_string(*c.base) + " is out of range (the assembly has " +
                                  std::to_string(m_partCount) + " parts)");
}

PlanResult Planner::plan(const PlanConstraints& constraints, gpu::TaskControl* control) const
{
    checkConstraints(constraints);
    PlanResult result;
    PartList all(m_partCount);
    std::iota(all.begin(), all.end(), 0u);
    std::vector<char> targetParts(m_partCount, 0);
    for (std::uint32_t t : constraints.targets)
        targetParts[t] = 1;
    planLevel(all, constraints, constraints.targets.empty(), targetParts, constraints.base, -1, 0, result, control);
    return result;
}

namespace {

// Components of the contact graph restricted to `inside` (per part; −1 outside).
std::vector<int> contactComponents(const gpu::ContactGraph& contacts, const PartList& parts,
                                   const std::vector<char>& inside)
{
    std::vector<int> component(inside.size(), -1);
    int next = 0;
    std::vector<std::uint32_t> stack;
    for (std::uint32_t seed : parts) {
        if (component[seed] >= 0)
            continue;
        component[seed] = next;
        stack.assign(1, seed);
        while (!stack.empty()) {
            const std::uint32_t p = stack.back();
            stack.pop_back();
            if (p >= contacts.neighbours.size())
                continue;
            for (std::uint32_t q : contacts.neighbours[p])
                if (inside[q] && component[q] < 0) {
                    component[q] = next;
                    stack.push_back(q);
                }
        }
        ++next;
    }
    return component;
}

}  // namespace

void Planner::planLevel(const PartList& parts, const PlanConstraints& constraints, bool full,
                        const std::vector<char>& targetParts, std::optional<std::uint32_t> base, int parent, int depth,
                        PlanResult& result, gpu::TaskControl* control) const
{
    Level L;
    L.parts = parts;
    L.unitOf.assign(m_partCount, -1);
    L.present.assign(m_partCount, 0);
    for (std::uint32_t p : parts)
        L.present[p] = 1;

    // Units: the maximal partitions strictly inside this level, then single parts.
    std::vector<PartList> partitions;
    for (PartList p : constraints.partitions) {
        std::sort(p.begin(), p.end());
        // A sub-assembly's own partition is what it is planned without.
        if (p.size() >= 2 && (parent < 0 || p.size() < parts.size()) && isSubset(p, parts))
            partitions.push_back(std::move(p));
    }
    std::stable_sort(partitions.begin(), partitions.end(),
                     [](const PartList& a, const PartList& b) { return a.size() > b.size(); });
    for (const PartList& p : partitions) {
        if (std::any_of(p.begin(), p.end(), [&](std::uint32_t q) { return L.unitOf[q] >= 0; }))
            continue;  // nested in a larger one (or a repeat)
        for (std::uint32_t q : p)
            L.unitOf[q] = int(L.units.size());
        L.units.push_back(p);
    }
    for (std::uint32_t p : parts)
        if (L.unitOf[p] < 0) {
            L.unitOf[p] = int(L.units.size());
            L.units.push_back({p});
        }
    std::vector<int> order(L.units.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return L.units[a].front() < L.units[b].front(); });
    {
        std::vector<PartList> sorted;
        for (int u : order)
            sorted.push_back(std::move(L.units[u]));
        L.units = std::move(sorted);
        for (int u = 0; u < int(L.units.size()); ++u)
            for (std::uint32_t q : L.units[u])
                L.unitOf[q] = u;
    }
    const int unitCount = int(L.units.size());
    L.removed.assign(unitCount, 0);
    L.target.assign(unitCount, 0);
    L.motion.assign(unitCount, std::nullopt);
    L.blockerParts.assign(unitCount, {});
    L.blockerUnits.assign(unitCount, {});
    L.designated.assign(unitCount, nullptr);
    for (const DesignatedMotion& d : constraints.designated) {
        PartList key = d.parts;
        std::sort(key.begin(), key.end());
        if (key.empty() || L.unitOf[key.front()] < 0)
            continue;
        const int u = L.unitOf[key.front()];
        if (L.units[u] == key)
            L.designated[u] = &d.motion;
    }
    L.component = contactComponents(*m_contacts, parts, L.present);
    L.stamp.assign(m_partCount, 0);

    auto unitVolume = [&](int u) {
        double v = 0;
        for (std::uint32_t p : L.units[u])
            v += m_masses[p].volume;
        return v;
    };
    const bool volumesKnown =
        std::all_of(parts.begin(), parts.end(), [&](std::uint32_t p) { return m_masses[p].volume > 0; });

    // The base: the user's (if in this level), else for a full disassembly the heaviest unit.
    if (base && L.present[*base])
        L.baseUnit = L.unitOf[*base];
    if (L.baseUnit < 0 && full && unitCount > 0) {
        int best = 0;
        for (int u = 1; u < unitCount; ++u) {
            const double a = volumesKnown ? unitVolume(u) : double(L.units[u].size());
            const double b = volumesKnown ? unitVolume(best) : double(L.units[best].size());
            if (a > b)
                best = u;
        }
        L.baseUnit = best;
    }
    for (int u = 0; u < unitCount; ++u) {
        if (full)
            L.target[u] = u != L.baseUnit;
        else
            L.target[u] =
                std::any_of(L.units[u].begin(), L.units[u].end(), [&](std::uint32_t p) { return targetParts[p]; });
    }
    if (L.baseUnit >= 0 && L.target[L.baseUnit]) {
        L.target[L.baseUnit] = 0;
        result.notes.push_back("target part " + std::to_string(L.units[L.baseUnit].front()) +
                               " is (in the unit of) the base part and stays in place");
    }

    auto rulesFor = [&](int u) { return MotionRules{L.designated[u], constraints.excluded, constraints.dualMotions}; };

    // Would removing unit u split a component of what remains?
    auto splits = [&](int u) {
        const PartList& members = L.units[u];
        std::vector<std::uint32_t> neighbours;
        const int mark = ++L.generation;
        for (std::uint32_t m : members) {
            if (m >= m_contacts->neighbours.size())
                continue;
            for (std::uint32_t q : m_contacts->neighbours[m])
                if (L.present[q] && L.unitOf[q] != u && L.stamp[q] != mark) {
                    L.stamp[q] = mark;
                    neighbours.push_back(q);
                }
        }
        if (neighbours.size() <= 1)
            return false;
        // Components touching u, before (with u) and after (without it).
        auto count = [&](bool withUnit, bool stopWhenAllReached) {
            const int seen = ++L.generation;
            int components = 0;
            std::size_t reached = 0;
            std::vector<std::uint32_t> stack;
            for (std::uint32_t seed : neighbours) {
                if (L.stamp[seed] == seen)
                    continue;
                ++components;
                L.stamp[seed] = seen;
                stack.assign(1, seed);
                while (!stack.empty()) {
                    const std::uint32_t p = stack.back();
                    stack.pop_back();
                    if (std::binary_search(neighbours.begin(), neighbours.end(), p))
                        ++reached;
                    if (stopWhenAllReached && reached == neighbours.size())
                        return components;
                    for (std::uint32_t q : m_contacts->neighbours[p])
                        if (L.present[q] && L.stamp[q] != seen && (withUnit || L.unitOf[q] != u)) {
                            L.stamp[q] = seen;
                            stack.push_back(q);
                        }
                }
            }
            return components;
        };
        std::sort(neighbours.begin(), neighbours.end());
        const int before = members.size() == 1 ? 1 : count(true, false);
        const int after = count(false, before == 1);
        return after > before;
    };

    // 1. Peel, then prune and stabilise, resuming the peel until nothing new becomes a target.
    std::vector<char> needed(unitCount, 0);
    std::vector<char> whole(m_partCount, 0);  // blockers are recorded against the whole level
    for (std::uint32_t p : L.parts)
        whole[p] = 1;
    for (int fixedPoint = 0; fixedPoint <= unitCount; ++fixedPoint) {
        for (;;) {
            if (control)
                control->throwIfCancelled();
            bool pending = false;
            for (int u = 0; u < unitCount && !pending; ++u)
                pending = L.target[u] && !L.removed[u];
            if (!pending)
                break;
            const std::vector<char> snapshot = L.present;  // GSD layer: free given the round's start
            bool progress = false;
            for (int u = 0; u < unitCount; ++u) {
                if (L.removed[u] || u == L.baseUnit)
                    continue;
                std::optional<Motion> m = m_motions->freeMotion(L.units[u], snapshot, rulesFor(u));
                if (!m || splits(u))
                    continue;
                L.removed[u] = 1;
                for (std::uint32_t p : L.units[u])
                    L.present[p] = 0;
                L.blockerParts[u] = m_motions->blockers(L.units[u], *m, whole);
                for (std::uint32_t b : L.blockerParts[u])
                    if (L.unitOf[b] >= 0 && L.unitOf[b] != u)
                        L.blockerUnits[u].push_back(L.unitOf[b]);
                std::sort(L.blockerUnits[u].begin(), L.blockerUnits[u].end());
                L.blockerUnits[u].erase(std::unique(L.blockerUnits[u].begin(), L.blockerUnits[u].end()),
                                        L.blockerUnits[u].end());
                L.motion[u] = std::move(m);
                progress = true;
            }
            ++result.peelRounds;
            if (!progress)
                break;
        }
        // 2. Prune: the removed targets and, transitively, whatever blocked their motions.
        std::fill(needed.begin(), needed.end(), 0);
        std::vector<int> stack;
        for (int u = 0; u < unitCount; ++u)
            if (L.target[u] && L.removed[u]) {
                needed[u] = 1;
                stack.push_back(u);
            }
        while (!stack.empty()) {
            const int u = stack.back();
            stack.pop_back();
            for (int b : L.blockerUnits[u])
                if (!needed[b] && L.removed[b]) {
                    needed[b] = 1;
                    stack.push_back(b);
                }
        }
        // Stabilise: within each initial component, what stays must hang together; the
        // smaller pieces float and become targets.
        std::vector<char> stays(m_partCount, 0);
        for (std::uint32_t p : L.parts)
            stays[p] = !needed[L.unitOf[p]];
        const std::vector<int> pieces = contactComponents(*m_contacts, L.parts, stays);
        std::map<int, std::vector<int>> piecesOfComponent;
        std::map<int, double> pieceWeight;
        std::map<int, std::uint32_t> pieceFirst;
        std::map<int, bool> pieceHasBase;
        for (std::uint32_t p : L.parts) {
            if (!stays[p])
                continue;
            const int piece = pieces[p];
            auto& list = piecesOfComponent[L.component[p]];
            if (std::find(list.begin(), list.end(), piece) == list.end())
                list.push_back(piece);
            pieceWeight[piece] += volumesKnown ? m_masses[p].volume : 1.0;
            pieceFirst.try_emplace(piece, p);
            if (L.unitOf[p] == L.baseUnit)
                pieceHasBase[piece] = true;
        }
        bool added = false;
        for (auto& [component, list] : piecesOfComponent) {
            if (list.size() < 2)
                continue;
            int keep = list.front();
            for (int piece : list) {
                if (pieceHasBase[piece]) {
                    keep = piece;
                    break;
                }
                if (pieceWeight[piece] > pieceWeight[keep])
                    keep = piece;
            }
            for (std::uint32_t p : L.parts)
                if (stays[p] && L.component[p] == component && pieces[p] != keep && !L.target[L.unitOf[p]]) {
                    L.target[L.unitOf[p]] = 1;
                    for (std::uint32_t q : L.units[L.unitOf[p]])
                        result.addedForStability.push_back(q);
                    added = true;
                }
        }
        if (!added)
            break;
    }
    std::sort(result.addedForStability.begin(), result.addedForStability.end());
    result.addedForStability.erase(std::unique(result.addedForStability.begin(), result.addedForStability.end()),
                                   result.addedForStability.end());

    // 3. Order by reverse assembly: attach to the foundation, nearest to its running centroid.
    auto unitCentroid = [&](int u) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        double weight = 0;
        for (std::uint32_t p : L.units[u]) {
            const double w = volumesKnown ? m_masses[p].volume : 1.0;
            sum += w * m_masses[p].centroid;
            weight += w;
        }
        return Eigen::Vector3d(weight > 0 ? Eigen::Vector3d(sum / weight) : sum);
    };
    std::vector<char> inFoundation(m_partCount, 0);
    Eigen::Vector3d centroidSum = Eigen::Vector3d::Zero();
    std::size_t foundationParts = 0;
    std::vector<int> pendingCount(unitCount, 0);
    std::vector<char> touches(unitCount, 0), candidate(unitCount, 0), attached(unitCount, 0);
    int toAttach = 0;
    for (int u = 0; u < unitCount; ++u) {
        if (needed[u] && L.removed[u]) {
            ++toAttach;
            for (int b : L.blockerUnits[u])
                ++pendingCount[b];
        }
    }
    auto addToFoundation = [&](int u) {
        for (std::uint32_t p : L.units[u]) {
            inFoundation[p] = 1;
            centroidSum += m_masses[p].centroid;
            ++foundationParts;
            if (p < m_contacts->neighbours.size())
                for (std::uint32_t q : m_contacts->neighbours[p])
                    if (L.unitOf[q] >= 0)
                        touches[L.unitOf[q]] = 1;
        }
    };
    for (int u = 0; u < unitCount; ++u)
        if (!(needed[u] && L.removed[u]))
            addToFoundation(u);
    std::vector<int> candidates;
    for (int u = 0; u < unitCount; ++u)
        if (needed[u] && L.removed[u] && pendingCount[u] == 0)
            candidates.push_back(u);
    std::vector<int> assembly;
    while (int(assembly.size()) < toAttach && !candidates.empty()) {
        if (control && assembly.size() % 256 == 0)
            control->throwIfCancelled();
        const Eigen::Vector3d mean =
            foundationParts ? Eigen::Vector3d(centroidSum / double(foundationParts)) : Eigen::Vector3d::Zero();
        int best = -1;
        double bestKey = 0;
        bool bestTouches = false;
        for (int x : candidates) {
            const double key = (unitCentroid(x) - mean).squaredNorm();
            const bool t = touches[x] != 0;
            if (best < 0 || (t && !bestTouches) ||
                (t == bestTouches && (key < bestKey || (key == bestKey && x < best)))) {
                best = x;
                bestKey = key;
                bestTouches = t;
            }
        }
        candidates.erase(std::find(candidates.begin(), candidates.end(), best));
        attached[best] = 1;
        assembly.push_back(best);
        addToFoundation(best);
        for (int b : L.blockerUnits[best])
            if (--pendingCount[b] == 0 && needed[b] && L.removed[b] && !attached[b])
                candidates.push_back(b);
    }

    // The sequence: the attachments reversed; a separated partition is then taken apart.
    if (parent < 0)
        for (std::uint32_t p : L.parts)
            if (!(needed[L.unitOf[p]] && L.removed[L.unitOf[p]]))
                result.remaining.push_back(p);
    for (auto it = assembly.rbegin(); it != assembly.rend(); ++it) {
        const int u = *it;
        PlanStep step;
        step.parts = L.units[u];
        step.motion = *L.motion[u];
        step.blockers = L.blockerParts[u];
        step.parent = parent;
        step.depth = depth;
        result.steps.push_back(std::move(step));
        if (L.units[u].size() < 2)
            continue;
        const bool anyTarget =
            std::any_of(L.units[u].begin(), L.units[u].end(), [&](std::uint32_t p) { return targetParts[p]; });
        if (full || anyTarget)
            planLevel(L.units[u], constraints, full, targetParts, std::nullopt, int(result.steps.size()) - 1, depth + 1,
                      result, control);
    }

    // Targets out of reach: what blocks them, and the smallest interlocking group.
    std::vector<int> stuckTargets;
    for (int u = 0; u < unitCount; ++u)
        if (L.target[u] && !L.removed[u])
            stuckTargets.push_back(u);
    if (!stuckTargets.empty())
        reportStuck(*m_motions, L.units, L.unitOf, L.present, L.designated, constraints.excluded, stuckTargets,
                    constraints.dualMotions, parent, result);
}

}  // namespace unbolt::model
