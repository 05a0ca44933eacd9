// The disassembly planner of DESIGN.md §5 (paper §4.1): GSD peel on units (parts or fused
// partitions), pruning to what the targets need, a contact-graph stability fixed point, and
// reverse-assembly ordering; a separated partition is then planned on its own, so the
// sequence is hierarchical. Plain C++ on MotionQueries and the contact graph: it runs on any
// thread, is cancellable and deterministic.
#pragma once

#include "unbolt/gpu/contact_graph.h"
#include "unbolt/gpu/scene.h"
#include "unbolt/gpu/task_control.h"
#include "unbolt/model/planner_motions.h"

#include <Eigen/Core>

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace unbolt::model {

// Constraints that do not fit the assembly (an index out of range, overlapping partitions).
class PlanConstraintError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// The unit whose sorted members are `parts` (one part, or a partition) is removed by `motion`.
struct DesignatedMotion {
    std::vector<std::uint32_t> parts;
    Motion motion;
};

struct PlanConstraints {
    // Fused partitions: each moves as one until separated, then is planned on its own.
    // Partitions are disjoint or nested (a partition inside another is a sub-assembly of it).
    std::vector<std::vector<std::uint32_t>> partitions;
    std::vector<DesignatedMotion> designated;
    std::vector<ExcludedDirection> excluded;
    std::vector<std::uint32_t> targets;  // empty: full disassembly
    std::optional<std::uint32_t> base;   // never moves; the reference of the stability test
    bool dualMotions = true;             // false: straight translations only (paper Table 1, "Dual")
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

struct PlanResult {
    std::vector<PlanStep> steps;                    // disassembly order
    std::vector<std::uint32_t> remaining;           // top-level parts never moved
    std::vector<StuckUnit> stuck;                   // targets that could not be reached
    std::optional<InterlockingGroup> interlocking;  // the smallest found among the stuck
    std::vector<std::uint32_t> addedForStability;   // parts the stability fixed point made targets
    std::vector<std::string> notes;                 // constraints that were ignored, and why
    int peelRounds = 0;

    bool reachedTargets() const { return stuck.empty(); }
};

class Planner {
public:
    // Keeps references: `motions` and `contacts` must outlive the planner. `masses` may be
    // empty (every part then weighs the same and sits at the origin).
    Planner(const MotionQueries& motions, const gpu::ContactGraph& contacts, std::vector<PartMass> masses);

    // Throws PlanConstraintError for constraints that do not fit, gpu::Cancelled when
    // `control` is cancelled.
    PlanResult plan(const PlanConstraints& constraints, gpu::TaskControl* control = nullptr) const;

    std::uint32_t partCount() const { return m_partCount; }

private:
    struct Level;
    void planLevel(const std::vector<std::uint32_t>& parts, const PlanConstraints& constraints, bool full,
                   const std::vector<char>& targetParts, std::optional<std::uint32_t> base, int parent, int depth,
                   PlanResult& result, gpu::TaskControl* control) const;
    void checkConstraints(const PlanConstraints& constraints) const;

    const MotionQueries* m_motions;
    const gpu::ContactGraph* m_contacts;
    std::vector<PartMass> m_masses;
    std::uint32_t m_partCount;
};

}  // namespace unbolt::model
