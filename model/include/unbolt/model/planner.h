// The disassembly planner of DESIGN.md §5 (paper §4.1): GSD peel on units (parts or fused
// partitions), pruning to what the targets need, a contact-graph stability fixed point, and
// reverse-assembly ordering; a separated partition is then planned on its own, so the
// sequence is hierarchical. Plain C++ on UnitMotions and the contact graph: it runs on any
// thread (see plan_job.h), is cancellable and deterministic, and re-plans incrementally
// through a PlanCache.
#pragma once

#include "unbolt/gpu/contact_graph.h"
#include "unbolt/gpu/scene.h"
#include "unbolt/gpu/task_control.h"
#include "unbolt/model/planner_motions.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace unbolt::model {

// The unit whose sorted members are `parts` (one part, or a partition) is removed by `motion`.
struct DesignatedMotion {
    std::vector<std::uint32_t> parts;
    Motion motion;
    // false: the user switched it off; the project keeps it, ProjectData::planConstraints()
    // leaves it out (the planner itself is only ever given enabled constraints).
    bool enabled = true;
};

// Directions only some parts may not use: every unit holding one of `parts` never moves
// within the tolerance of `direction` (e.g. the screwing motion of screws when no screwdriver
// is at hand, see step_tools.h).
struct PartExclusion {
    std::vector<std::uint32_t> parts;
    ExcludedDirection direction;
};

struct PlanConstraints {
    // Fused partitions: each moves as one until separated, then is planned on its own.
    // Partitions are disjoint or nested (a partition inside another is a sub-assembly of it).
    std::vector<std::vector<std::uint32_t>> partitions;
    std::vector<DesignatedMotion> designated;
    std::vector<ExcludedDirection> excluded;
    std::vector<PartExclusion> partExcluded;  // besides `excluded`, for the units holding those parts
    std::vector<std::uint32_t> targets;       // empty: full disassembly
    std::optional<std::uint32_t> base;        // never moves; the reference of the stability test
    bool dualMotions = true;                  // false: straight translations only (paper Table 1, "Dual")
};

// What the planner needs to know of each part's mass.
struct PartMass {
    double volume = 0;  // ≤ 0: unknown (open mesh); the planner then weighs parts by count
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
};

// Volumes and centroids of the scene's parts in the world frame (closed meshes by the
// divergence theorem; open ones get volume 0 and their bounding-box centre).
std::vector<PartMass> partMasses(const gpu::Scene& scene);

struct PlanStep {
    std::vector<std::uint32_t> parts;  // moved together, sorted
    Motion motion;
    std::vector<std::uint32_t> blockers;  // the motion's blockers in the (sub-)assembly it leaves
    int parent = -1;                      // the step that removed the partition this step takes apart; −1: top level
    int depth = 0;                        // nesting of sub-assemblies
};

enum class StuckReason : std::uint8_t {
    Blocked,             // every allowed motion is blocked by parts that cannot be removed first
    WouldLeaveFloating,  // free, but its removal would split what remains
};

struct StuckUnit {
    std::vector<std::uint32_t> parts;
    std::vector<std::uint32_t> blockedBy;  // blockers of its least-blocked allowed motion
    StuckReason reason = StuckReason::Blocked;
    std::optional<CandidateMotion> best;  // that motion
    int parent = -1;                      // as PlanStep::parent
};

// A group of units that cannot be taken apart by the sampled motions even on its own: fuse it.
struct InterlockingGroup {
    std::vector<std::uint32_t> parts;
    bool verified = false;  // checked with only the group present; false: a blocking cycle only
};

// Parts of a separated fused partition that no sampled motion takes further apart in a full
// disassembly (an interlocking group the user fused): they leave together and stay so.
struct KeptTogether {
    std::vector<std::uint32_t> parts;
    int parent = -1;  // the step that removed the partition
};

// Counts of the paper's Table 1 gathered while planning.
struct PlanStatistics {
    // "Global": parts that at some round were free under local blocking (PlanOptions::
    // localComparison) but had no free motion under global blocking.
    std::vector<std::uint32_t> locallyFreeGloballyBlocked;
    // "Dual": parts removed by a dual motion because no straight motion was free then
    // (PlanOptions::tableStatistics).
    std::vector<std::uint32_t> neededDual;
    std::size_t motionQueries = 0;  // free-motion questions the peel asked
    std::size_t cachedAnswers = 0;  // of those, answered from the PlanCache
};

struct PlanResult {
    std::vector<PlanStep> steps;                    // disassembly order
    std::vector<std::uint32_t> remaining;           // top-level parts never moved
    std::vector<StuckUnit> stuck;                   // targets that could not be reached
    std::vector<KeptTogether> keptTogether;         // sub-assemblies that stay whole
    std::optional<InterlockingGroup> interlocking;  // the smallest found among the stuck
    std::vector<std::uint32_t> addedForStability;   // parts the stability fixed point made targets
    std::vector<PlannerNote> notes;                 // constraints that were ignored, and why; pairs that never separate
    int peelRounds = 0;
    PlanStatistics statistics;

    bool reachedTargets() const { return stuck.empty(); }
};

// What one plan can hand to the next, so that a re-plan after an edit redoes only what the
// edit changed: per unit and rules, the free motion for each set of absent potential
// blockers (keyed by two independent 64-bit Zobrist hashes of that set), and each unit's
// potential blockers. Valid for the UnitMotions it was filled with (another clears it; clear()
// it too when that object's blocking data changes). Not thread-safe: one plan at a time.
class PlanCache {
public:
    PlanCache();
    ~PlanCache();
    PlanCache(const PlanCache&) = delete;
    PlanCache& operator=(const PlanCache&) = delete;

    void clear();
    std::size_t answers() const;  // free-motion answers held

private:
    friend class Planner;
    struct Data;
    std::unique_ptr<Data> m_data;
};

struct PlanOptions {
    PlanCache* cache = nullptr;
    // Fills PlanStatistics::locallyFreeGloballyBlocked: typically a LocalUnitMotions.
    const UnitMotions* localComparison = nullptr;
    // Fills PlanStatistics::neededDual (one more question per dual step).
    bool tableStatistics = false;
};

class Planner {
public:
    // Keeps references: `motions` and `contacts` must outlive the planner. `masses` may be
    // empty (every part then weighs the same and sits at the origin).
    Planner(const UnitMotions& motions, const gpu::ContactGraph& contacts, std::vector<PartMass> masses);

    // Throws PlanConstraintError for constraints that do not fit, gpu::Cancelled when
    // `control` is cancelled.
    PlanResult plan(const PlanConstraints& constraints, gpu::TaskControl* control = nullptr,
                    const PlanOptions& options = {}) const;

    std::uint32_t partCount() const { return m_partCount; }

private:
    struct Level;
    struct Context;
    void planLevel(const std::vector<std::uint32_t>& parts, std::optional<std::uint32_t> base, int parent, int depth,
                   Context& context) const;
    void checkConstraints(const PlanConstraints& constraints) const;

    const UnitMotions* m_motions;
    const gpu::ContactGraph* m_contacts;
    std::vector<PartMass> m_masses;
    std::uint32_t m_partCount;
};

}  // namespace unbolt::model
