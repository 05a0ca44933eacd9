// Propagating a constraint (paper §4.3): the constraint the user set on a unit of a selection,
// carried to the counterpart unit of every recurrence of the selection's constellation.
// Fuses and designated removal actions belong to a unit and are propagated. Excluded
// directions and the base part are not: the planner keeps one list of excluded directions for
// every unit and one base for the whole plan (planner.h: PlanConstraints), so there is no
// per-instance copy of them to make.
#pragma once

#include "unbolt/gpu/blocking_store.h"
#include "unbolt/model/project.h"
#include "unbolt/model/recurrences.h"

#include <Eigen/Core>

#include <span>

namespace unbolt::model {

// `partition` (parts of the selection) on each instance, the selection's own first, named
// "<name>" for the selection and "<name> <k>" for the k-th instance. Instances the project
// cannot fuse (already fused, crossing a partition: Project::partitionProblem) are left out.
// Throws RecurrenceError when the partition's parts are not all selected.
std::vector<Partition> propagatedFuse(const Project& project, const Recurrences& recurrences,
                                      const Partition& partition);

// `designated` (a unit of the selection) on each instance's counterpart unit, its motion
// carried by the instance's rotation (carriedMotion). Instances whose counterpart is not a
// unit of the project (several parts that are not a partition: propagate the fuse first)
// are left out. Throws RecurrenceError when the unit's parts are not all selected.
std::vector<DesignatedMotion> propagatedMotion(const Project& project, const Recurrences& recurrences,
                                               const DesignatedMotion& designated);

// `motion` turned by `rotation` for `unit`, as a motion the planner can test: a sampled
// motion becomes the sample of `store` nearest to the turned one (broad: the world sample
// nearest to the turned direction; dense and dual, for a single part: the part's own sample
// nearest to it, so the same sample of a congruent part). Without such a sample (no store,
// no broad samples, a fused unit's dense motion) it becomes a cascaded path along the turned
// segments, which the planner tests on demand.
Motion carriedMotion(const Motion& motion, const Eigen::Matrix3d& rotation, std::span<const std::uint32_t> unit,
                     const gpu::BlockingStore* store);

}  // namespace unbolt::model
