// The planner (see planner.h): peel, prune, stabilise, order, then take separated partitions
// apart on their own. Every choice is made in a fixed order (unit index, then preference), so
// the same input always gives the same sequence. A unit's free motion is asked again only
// after one of its potential blockers has left (its answer cannot change before), and is
// looked up in the PlanCache first: a re-plan gives exactly the sequence of a full plan.
#include "unbolt/model/planner.h"

#include "planner_cache.h"
#include "planner_graph.h"
#include "planner_order.h"
#include "planner_stuck.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <deque>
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

namespace {

using PartList = std::vector<std::uint32_t>;

bool isSubset(const PartList& small, const PartList& large)
{
    return std::includes(large.begin(), large.end(), small.begin(), small.end());
}

// Watchers in compressed rows: for each part of the level (by its position in the level), the
// units to tell when it leaves.
struct Watchers {
    std::vector<int> offsets, units;
    std::span<const int> of(int local) const
    {
        return {units.data() + offsets[std::size_t(local)],
                std::size_t(offsets[std::size_t(local) + 1] - offsets[std::size_t(local)])};
    }
};

Watchers buildWatchers(std::size_t levelParts, const std::vector<const PartList*>& lists, const std::vector<int>& local)
{
    Watchers w;
    w.offsets.assign(levelParts + 1, 0);
    for (const PartList* list : lists)
        for (std::uint32_t p : *list)
            if (local[p] >= 0)
                ++w.offsets[std::size_t(local[p]) + 1];
    for (std::size_t i = 0; i < levelParts; ++i)
        w.offsets[i + 1] += w.offsets[i];
    w.units.resize(std::size_t(w.offsets[levelParts]));
    std::vector<int> fill(w.offsets.begin(), w.offsets.end() - 1);
    for (std::size_t u = 0; u < lists.size(); ++u)
        for (std::uint32_t p : *lists[u])
            if (local[p] >= 0)
                w.units[std::size_t(fill[std::size_t(local[p])]++)] = int(u);
    return w;
}

}  // namespace

// What one plan() call shares between its levels.
struct Planner::Context {
    const PlanConstraints& constraints;
    std::vector<PartList> partitions;  // the constraints' partitions, each sorted
    bool full = true;
    std::vector<char> targetParts;
    PlanResult& result;
    gpu::TaskControl* control = nullptr;
    const PlanOptions& options;
    PlanCache::Data& cache;
    std::vector<char> locallyFree, neededDual;      // per part, for PlanStatistics
    std::vector<std::uint64_t> zobristA, zobristB;  // per part
    // Arrays over every part that a level sets for its own parts and clears on the way out, one
    // set per depth: planning a small sub-assembly costs what it holds, not the assembly.
    struct Scratch {
        std::vector<int> unitOf, local;              // −1 outside the level
        std::vector<char> present, snapshot, whole;  // 0 outside the level
    };
    std::deque<Scratch> scratch;
};

Planner::Planner(const UnitMotions& motions, const gpu::ContactGraph& contacts, std::vector<PartMass> masses)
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
    for (const PartExclusion& x : c.partExcluded)
        checkParts(x.parts, "a part's excluded direction");
    checkParts(c.targets, "--targets");
    if (c.base && *c.base >= m_partCount)
        throw PlanConstraintError("the base part " + std::to_string(*c.base) + " is out of range (the assembly has " +
                                  std::to_string(m_partCount) + " parts)");
}

PlanResult Planner::plan(const PlanConstraints& constraints, gpu::TaskControl* control,
                         const PlanOptions& options) const
{
    checkConstraints(constraints);
    PlanResult result;
    PlanCache scratch;
    PlanCache& cache = options.cache ? *options.cache : scratch;
    Context context{constraints,
                    constraints.partitions,
                    constraints.targets.empty(),
                    std::vector<char>(m_partCount, 0),
                    result,
                    control,
                    options,
                    *cache.m_data,
                    std::vector<char>(m_partCount, 0),
                    std::vector<char>(m_partCount, 0),
                    {},
                    {},
                    {}};
    for (PartList& p : context.partitions)
        std::sort(p.begin(), p.end());
    for (std::uint32_t t : constraints.targets)
        context.targetParts[t] = 1;
    for (std::uint32_t p = 0; p < m_partCount; ++p) {
        context.zobristA.push_back(zobristA(p));
        context.zobristB.push_back(zobristB(p));
    }
    PartList all(m_partCount);
    std::iota(all.begin(), all.end(), 0u);
    planLevel(all, constraints.base, -1, 0, context);
    for (std::uint32_t p = 0; p < m_partCount; ++p) {
        if (context.locallyFree[p])
            result.statistics.locallyFreeGloballyBlocked.push_back(p);
        if (context.neededDual[p])
            result.statistics.neededDual.push_back(p);
    }
    return result;
}

void Planner::planLevel(const PartList& parts, std::optional<std::uint32_t> base, int parent, int depth,
                        Context& context) const
{
    const PlanConstraints& constraints = context.constraints;
    PlanResult& result = context.result;
    const bool full = context.full;
    const std::vector<char>& targetParts = context.targetParts;
    gpu::TaskControl* control = context.control;

    if (context.scratch.size() <= std::size_t(depth))
        context.scratch.emplace_back();
    Context::Scratch& scratch = context.scratch[std::size_t(depth)];
    if (scratch.unitOf.empty()) {
        scratch.unitOf.assign(m_partCount, -1);
        scratch.local.assign(m_partCount, -1);
        scratch.present.assign(m_partCount, 0);
        scratch.snapshot.assign(m_partCount, 0);
        scratch.whole.assign(m_partCount, 0);
    }
    struct Clear {
        Context::Scratch& s;
        const PartList& parts;
        ~Clear()
        {
            for (std::uint32_t p : parts) {
                s.unitOf[p] = s.local[p] = -1;
                s.present[p] = s.snapshot[p] = s.whole[p] = 0;
            }
        }
    } clear{scratch, parts};
    std::vector<int>& unitOf = scratch.unitOf;
    std::vector<char>& present = scratch.present;    // what remains now
    std::vector<char>& snapshot = scratch.snapshot;  // GSD layer: free given the round's start
    std::vector<char>& whole = scratch.whole;        // blockers are recorded against the whole level
    for (std::size_t i = 0; i < parts.size(); ++i) {
        present[parts[i]] = snapshot[parts[i]] = whole[parts[i]] = 1;
        scratch.local[parts[i]] = int(i);
    }

    // Units: the maximal partitions strictly inside this level, then single parts.
    std::vector<PartList> units;
    {
        std::vector<const PartList*> partitions;
        for (const PartList& p : context.partitions)
            // A sub-assembly's own partition is what it is planned without.
            if (p.size() >= 2 && (parent < 0 || p.size() < parts.size()) &&
                std::all_of(p.begin(), p.end(), [&](std::uint32_t q) { return scratch.local[q] >= 0; }))
                partitions.push_back(&p);
        std::stable_sort(partitions.begin(), partitions.end(),
                         [](const PartList* a, const PartList* b) { return a->size() > b->size(); });
        for (const PartList* p : partitions) {
            if (std::any_of(p->begin(), p->end(), [&](std::uint32_t q) { return unitOf[q] >= 0; }))
                continue;  // nested in a larger one (or a repeat)
            for (std::uint32_t q : *p)
                unitOf[q] = 0;
            units.push_back(*p);
        }
        for (std::uint32_t p : parts)
            if (unitOf[p] < 0) {
                unitOf[p] = 0;
                units.push_back({p});
            }
        std::sort(units.begin(), units.end(),
                  [](const PartList& a, const PartList& b) { return a.front() < b.front(); });
        for (int u = 0; u < int(units.size()); ++u)
            for (std::uint32_t q : units[std::size_t(u)])
                unitOf[q] = u;
    }
    const int unitCount = int(units.size());
    std::vector<const Motion*> designated(units.size(), nullptr);
    for (const DesignatedMotion& d : constraints.designated) {
        PartList key = d.parts;
        std::sort(key.begin(), key.end());
        if (key.empty() || unitOf[key.front()] < 0)
            continue;
        const int u = unitOf[key.front()];
        if (units[std::size_t(u)] == key)
            designated[std::size_t(u)] = &d.motion;
    }
    for (const PartList& members : units)
        if (members.size() >= 2)
            if (std::optional<PlannerNote> notice = m_motions->limitation(members))
                result.notes.push_back(std::move(*notice));
    // Units with directions of their own to avoid: the common ones and theirs.
    std::vector<std::vector<ExcludedDirection>> ownExcluded(units.size());
    for (const PartExclusion& x : constraints.partExcluded) {
        std::vector<int> holders;
        for (std::uint32_t p : x.parts)
            if (p < unitOf.size() && unitOf[p] >= 0)
                holders.push_back(unitOf[p]);
        std::sort(holders.begin(), holders.end());
        holders.erase(std::unique(holders.begin(), holders.end()), holders.end());
        for (int u : holders) {
            std::vector<ExcludedDirection>& own = ownExcluded[std::size_t(u)];
            if (own.empty())
                own = constraints.excluded;
            own.push_back(x.direction);
        }
    }
    auto rulesFor = [&](int u) {  // u = −1: the rules of a unit with no designated motion
        const bool own = u >= 0 && !ownExcluded[std::size_t(u)].empty();
        return MotionRules{u < 0 ? nullptr : designated[std::size_t(u)],
                           own ? std::span<const ExcludedDirection>(ownExcluded[std::size_t(u)])
                               : std::span<const ExcludedDirection>(constraints.excluded),
                           constraints.dualMotions};
    };
    const UnitGraph graph(*m_contacts, units, unitOf);
    const std::vector<int> component = graph.components(std::vector<char>(units.size(), 1));

    const bool volumesKnown =
        std::all_of(parts.begin(), parts.end(), [&](std::uint32_t p) { return m_masses[p].volume > 0; });
    std::vector<double> weight(units.size(), 0);  // volume, else part count
    std::vector<Eigen::Vector3d> centroid(units.size(), Eigen::Vector3d::Zero());
    for (int u = 0; u < unitCount; ++u) {
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        double w = 0;
        for (std::uint32_t p : units[std::size_t(u)]) {
            const double wp = volumesKnown ? m_masses[p].volume : 1.0;
            sum += wp * m_masses[p].centroid;
            w += wp;
        }
        weight[std::size_t(u)] = w;
        centroid[std::size_t(u)] = w > 0 ? Eigen::Vector3d(sum / w) : sum;
    }

    // The base: the user's (if in this level), else for a full disassembly the heaviest unit.
    int baseUnit = -1;
    if (base && present[*base])
        baseUnit = unitOf[*base];
    if (baseUnit < 0 && full && unitCount > 0) {
        baseUnit = 0;
        for (int u = 1; u < unitCount; ++u)
            if (weight[std::size_t(u)] > weight[std::size_t(baseUnit)])
                baseUnit = u;
    }
    std::vector<char> target(units.size(), 0), removed(units.size(), 0);
    for (int u = 0; u < unitCount; ++u) {
        const PartList& members = units[std::size_t(u)];
        target[std::size_t(u)] =
            full ? u != baseUnit
                 : std::any_of(members.begin(), members.end(), [&](std::uint32_t p) { return targetParts[p]; });
    }
    if (baseUnit >= 0 && target[std::size_t(baseUnit)]) {
        target[std::size_t(baseUnit)] = 0;
        const PartList& members = units[std::size_t(baseUnit)];
        result.notes.push_back(
            {NoteKind::TargetIsBase,
             "target part " + std::to_string(members.front()) + " is (in the unit of) the base part and stays in place",
             members,
             {}});
    }

    // Potential blockers: who must leave before a unit's answer can change. The cache keeps,
    // per part, the entries that watch it; this level's units mark theirs with the level.
    std::vector<PlanCache::Data::UnitEntry*> entries(units.size());
    std::vector<const PartList*> localLists;
    std::vector<PartList> localPotential;
    std::vector<PlanCache::Data::AbsentKey> absent(units.size());
    const UnitMotions* local = context.options.localComparison;
    const std::uint64_t level = ++context.cache.levels;
    const std::vector<double> plainSignature = rulesSignature(rulesFor(-1));
    PlanCache::Data::AbsentKey levelKey;  // names the parts of this level
    for (std::uint32_t p : parts) {
        levelKey.a ^= context.zobristA[p];
        levelKey.b ^= context.zobristB[p];
    }
    for (int u = 0; u < unitCount; ++u) {
        const MotionRules rules = rulesFor(u);
        const bool plain = !rules.designated && ownExcluded[std::size_t(u)].empty();
        PlanCache::Data::UnitEntry& e = context.cache.entry(*m_motions, units[std::size_t(u)], rules,
                                                            plain ? plainSignature : rulesSignature(rules));
        entries[std::size_t(u)] = &e;
        e.level = level;
        e.unit = u;
        if (parts.size() < m_partCount)  // at the top level every part is present
            for (std::uint32_t p : e.potential)
                if (!present[p]) {
                    absent[std::size_t(u)].a ^= context.zobristA[p];
                    absent[std::size_t(u)].b ^= context.zobristB[p];
                }
    }
    context.cache.indexWatchers();
    if (local) {
        for (int u = 0; u < unitCount; ++u)
            localPotential.push_back(local->potentialBlockers(units[std::size_t(u)], rulesFor(u)));
        for (const PartList& list : localPotential)
            localLists.push_back(&list);
    }
    const Watchers localWatchers = buildWatchers(parts.size(), localLists, scratch.local);

    // 1. Peel, then prune and stabilise, resuming the peel until nothing new becomes a target.
    std::vector<std::optional<Motion>> motion(units.size());
    std::vector<PartList> blockerParts(units.size());  // per removed unit, in the whole level
    std::vector<std::vector<int>> blockerUnits(units.size());
    std::vector<char> alive(units.size(), 1), dirty(units.size(), 1);
    std::vector<const std::optional<Motion>*> freeMotion(units.size(), nullptr);
    SplitCheck splitCheck(unitCount);
    std::vector<std::uint32_t> leaving;
    std::vector<char> needed(units.size(), 0);
    int removedCount = 0;
    auto ask = [&](int u) {
        PlanCache::Data::UnitEntry& e = *entries[std::size_t(u)];
        ++result.statistics.motionQueries;
        auto it = e.free.find(absent[std::size_t(u)]);
        if (it != e.free.end()) {
            ++result.statistics.cachedAnswers;
            return &it->second;
        }
        it = e.free.emplace(absent[std::size_t(u)], m_motions->freeMotion(units[std::size_t(u)], snapshot, rulesFor(u)))
                 .first;
        ++context.cache.answers;
        return &it->second;
    };
    // The blockers of a removal in the whole level, remembered per unit, motion and level.
    auto blockersInLevel = [&](int u, const Motion& m) {
        const PlanCache::Data::BlockersKey key{levelKey.a, levelKey.b, m.sample, std::uint8_t(m.source)};
        auto& known = entries[std::size_t(u)]->blockers;
        auto it = known.find(key);
        if (it == known.end())
            it = known.emplace(key, m_motions->blockers(units[std::size_t(u)], m, whole)).first;
        return it->second;
    };
    for (int fixedPoint = 0; fixedPoint <= unitCount; ++fixedPoint) {
        for (;;) {
            if (control)
                control->throwIfCancelled();
            bool pending = false;
            for (int u = 0; u < unitCount && !pending; ++u)
                pending = target[std::size_t(u)] && !removed[std::size_t(u)];
            if (!pending)
                break;
            bool progress = false;
            leaving.clear();
            for (int u = 0; u < unitCount; ++u) {
                if (removed[std::size_t(u)] || u == baseUnit)
                    continue;
                if (dirty[std::size_t(u)]) {
                    dirty[std::size_t(u)] = 0;
                    freeMotion[std::size_t(u)] = ask(u);
                    if (local && !*freeMotion[std::size_t(u)] && !context.locallyFree[units[std::size_t(u)].front()] &&
                        local->freeMotion(units[std::size_t(u)], snapshot, rulesFor(u)))
                        for (std::uint32_t p : units[std::size_t(u)])
                            context.locallyFree[p] = 1;
                }
                const std::optional<Motion>& m = *freeMotion[std::size_t(u)];
                if (!m || splitCheck.splits(graph, u, alive))
                    continue;
                removed[std::size_t(u)] = 1;
                alive[std::size_t(u)] = 0;
                ++removedCount;
                for (std::uint32_t p : units[std::size_t(u)]) {
                    present[p] = 0;
                    leaving.push_back(p);
                }
                blockerParts[std::size_t(u)] = blockersInLevel(u, *m);
                std::vector<int>& by = blockerUnits[std::size_t(u)];
                for (std::uint32_t b : blockerParts[std::size_t(u)])
                    if (unitOf[b] >= 0 && unitOf[b] != u)
                        by.push_back(unitOf[b]);
                std::sort(by.begin(), by.end());
                by.erase(std::unique(by.begin(), by.end()), by.end());
                if (m->source == MotionSource::Dual && context.options.tableStatistics) {
                    MotionRules straight = rulesFor(u);
                    straight.dual = false;
                    if (!m_motions->freeMotion(units[std::size_t(u)], snapshot, straight))
                        for (std::uint32_t p : units[std::size_t(u)])
                            context.neededDual[p] = 1;
                }
                motion[std::size_t(u)] = m;
                progress = true;
            }
            ++result.peelRounds;
            for (std::uint32_t p : leaving) {
                snapshot[p] = 0;
                for (const PlanCache::Data::UnitEntry* e : context.cache.watchers[p]) {
                    if (e->level != level)
                        continue;  // an entry of another level or plan
                    const std::size_t w = std::size_t(e->unit);
                    dirty[w] = 1;
                    absent[w].a ^= context.zobristA[p];
                    absent[w].b ^= context.zobristB[p];
                }
                for (int w : localWatchers.of(scratch.local[p]))
                    dirty[std::size_t(w)] = 1;
            }
            if (control && parent < 0)
                control->report(double(removedCount) / double(std::max(unitCount, 1)), "peeling");
            if (!progress)
                break;
        }
        // 2. Prune: the removed targets and, transitively, whatever blocked their motions.
        std::fill(needed.begin(), needed.end(), 0);
        std::vector<int> stack;
        for (int u = 0; u < unitCount; ++u)
            if (target[std::size_t(u)] && removed[std::size_t(u)]) {
                needed[std::size_t(u)] = 1;
                stack.push_back(u);
            }
        while (!stack.empty()) {
            const int u = stack.back();
            stack.pop_back();
            for (int b : blockerUnits[std::size_t(u)])
                if (!needed[std::size_t(b)] && removed[std::size_t(b)]) {
                    needed[std::size_t(b)] = 1;
                    stack.push_back(b);
                }
        }
        // Stabilise: within each initial component, what stays must hang together; the
        // smaller pieces float and become targets.
        std::vector<char> stays(units.size(), 0);
        for (int u = 0; u < unitCount; ++u)
            stays[std::size_t(u)] = !needed[std::size_t(u)];
        const std::vector<int> pieces = graph.components(stays);
        const int pieceCount = pieces.empty() ? 0 : 1 + *std::max_element(pieces.begin(), pieces.end());
        std::vector<double> pieceWeight(std::size_t(std::max(pieceCount, 0)), 0);
        std::vector<char> pieceHasBase(std::size_t(std::max(pieceCount, 0)), 0);
        std::vector<std::vector<int>> piecesOf(units.size());  // per initial component
        std::vector<int> pieceComponent(std::size_t(std::max(pieceCount, 0)), -1);
        for (int u = 0; u < unitCount; ++u) {
            const int piece = pieces[std::size_t(u)];
            if (piece < 0)
                continue;
            if (pieceComponent[std::size_t(piece)] < 0) {
                pieceComponent[std::size_t(piece)] = component[std::size_t(u)];
                piecesOf[std::size_t(component[std::size_t(u)])].push_back(piece);
            }
            pieceWeight[std::size_t(piece)] += weight[std::size_t(u)];
            pieceHasBase[std::size_t(piece)] |= u == baseUnit;
        }
        bool added = false;
        std::vector<int> keep(units.size(), -1);  // per initial component split in pieces
        for (std::size_t c = 0; c < piecesOf.size(); ++c) {
            const std::vector<int>& list = piecesOf[c];
            if (list.size() < 2)
                continue;
            int kept = list.front();
            for (int piece : list) {
                if (pieceHasBase[std::size_t(piece)]) {
                    kept = piece;
                    break;
                }
                if (pieceWeight[std::size_t(piece)] > pieceWeight[std::size_t(kept)])
                    kept = piece;
            }
            keep[c] = kept;
        }
        for (int u = 0; u < unitCount; ++u) {
            const int c = component[std::size_t(u)];
            if (!stays[std::size_t(u)] || keep[std::size_t(c)] < 0 || pieces[std::size_t(u)] == keep[std::size_t(c)] ||
                target[std::size_t(u)])
                continue;
            target[std::size_t(u)] = 1;
            for (std::uint32_t q : units[std::size_t(u)])
                result.addedForStability.push_back(q);
            added = true;
        }
        if (!added)
            break;
    }
    std::sort(result.addedForStability.begin(), result.addedForStability.end());
    result.addedForStability.erase(std::unique(result.addedForStability.begin(), result.addedForStability.end()),
                                   result.addedForStability.end());

    // 3. Order by reverse assembly: attach to the foundation, nearest to its running centroid.
    auto takenOut = [&](int u) { return needed[std::size_t(u)] && removed[std::size_t(u)]; };
    Eigen::Vector3d centroidSum = Eigen::Vector3d::Zero();
    std::size_t foundationParts = 0;
    std::vector<int> pendingCount(units.size(), 0);
    std::vector<char> touches(units.size(), 0), attached(units.size(), 0);
    int toAttach = 0;
    for (int u = 0; u < unitCount; ++u)
        if (takenOut(u)) {
            ++toAttach;
            for (int b : blockerUnits[std::size_t(u)])
                ++pendingCount[std::size_t(b)];
        }
    NearestCandidate candidates(centroid);
    auto addToFoundation = [&](int u) {
        for (std::uint32_t p : units[std::size_t(u)]) {
            centroidSum += m_masses[p].centroid;
            ++foundationParts;
        }
        for (int v : graph.neighbours(u)) {
            touches[std::size_t(v)] = 1;
            candidates.setTouching(v);
        }
    };
    for (int u = 0; u < unitCount; ++u)
        if (!takenOut(u))
            addToFoundation(u);
    for (int u = 0; u < unitCount; ++u)
        if (takenOut(u) && pendingCount[std::size_t(u)] == 0)
            candidates.insert(u, touches[std::size_t(u)] != 0);
    std::vector<int> assembly;
    while (int(assembly.size()) < toAttach && !candidates.empty()) {
        if (control && assembly.size() % 256 == 0)
            control->throwIfCancelled();
        const Eigen::Vector3d mean =
            foundationParts ? Eigen::Vector3d(centroidSum / double(foundationParts)) : Eigen::Vector3d::Zero();
        const int best = candidates.best(mean);
        candidates.erase(best);
        attached[std::size_t(best)] = 1;
        assembly.push_back(best);
        addToFoundation(best);
        for (int b : blockerUnits[std::size_t(best)])
            if (--pendingCount[std::size_t(b)] == 0 && takenOut(b) && !attached[std::size_t(b)])
                candidates.insert(b, touches[std::size_t(b)] != 0);
    }

    // The sequence: the attachments reversed; a separated partition is then taken apart.
    if (parent < 0)
        for (std::uint32_t p : parts)
            if (!takenOut(unitOf[p]))
                result.remaining.push_back(p);
    for (auto it = assembly.rbegin(); it != assembly.rend(); ++it) {
        const int u = *it;
        PlanStep step;
        step.parts = units[std::size_t(u)];
        step.motion = *motion[std::size_t(u)];
        step.blockers = blockerParts[std::size_t(u)];
        step.parent = parent;
        step.depth = depth;
        result.steps.push_back(std::move(step));
        const PartList& members = units[std::size_t(u)];
        if (members.size() < 2)
            continue;
        const bool anyTarget =
            std::any_of(members.begin(), members.end(), [&](std::uint32_t p) { return targetParts[p]; });
        if (full || anyTarget)
            planLevel(members, std::nullopt, int(result.steps.size()) - 1, depth + 1, context);
    }

    // Targets out of reach: what blocks them, and the smallest interlocking group.
    std::vector<int> stuckTargets;
    for (int u = 0; u < unitCount; ++u)
        if (target[std::size_t(u)] && !removed[std::size_t(u)])
            stuckTargets.push_back(u);
    if (!stuckTargets.empty() && parent >= 0 && full) {
        // A separated fused group that no sampled motion takes further apart stays together:
        // the user fused it, typically because it interlocks.
        PartList together;
        for (int u = 0; u < unitCount; ++u)
            if (!removed[std::size_t(u)])
                together.insert(together.end(), units[std::size_t(u)].begin(), units[std::size_t(u)].end());
        std::sort(together.begin(), together.end());
        result.keptTogether.push_back({std::move(together), parent});
    } else if (!stuckTargets.empty()) {
        reportStuck(*m_motions, units, unitOf, present, designated, constraints.excluded, stuckTargets,
                    constraints.dualMotions, parent, result);
    }
}

}  // namespace unbolt::model
