// The paper's Table 1 columns for a project, shared by `unbolt-cli stats` and the editor's
// Statistics panel: figures of the preprocessing (from the blocking data), the count of user
// interactions, and the interference columns ("Global", "Dual") and T_plan, which need plans.
#pragma once

#include "unbolt/model/official_order.h"
#include "unbolt/model/planner.h"
#include "unbolt/model/project_data.h"

#include <memory>

namespace unbolt::model {

// Geometries the erosion had trouble with.
struct GeometryProblemCounts {
    int thin = 0;      // thinner than 2ε
    int unEroded = 0;  // not eroded by the mitered offset (volumetric fallback or failed)
};
GeometryProblemCounts geometryProblems(const BlockingData& blocking);

// How many times fewer primitives the filter and coplanar grouping left (0 without any).
double primitiveReduction(const gpu::PreprocessStatistics& statistics);

// "Interaction": the constraints the planner is given (partitions, designated motions,
// excluded directions, targets, the base part).
int interactionCount(const PlanConstraints& constraints);

// Local (contact-only) blocking of a preprocessed project, with the parts' principal axes
// when the store has them: the comparison of the "Global" column. Keeps a reference to
// `blocking.contacts`.
std::unique_ptr<LocalUnitMotions> localUnitMotions(const BlockingData& blocking, const Eigen::Vector3d& up);

// The options of the plan that fills PlanStatistics for the "Global" and "Dual" columns.
PlanOptions tableStatisticsOptions(const UnitMotions& local);

struct InterferenceStatistics {
    std::size_t global = 0;  // parts locally free but globally blocked at some stage
    std::size_t dual = 0;    // parts removed by a dual motion with no straight one free
    double planSeconds = 0;  // T_plan: one full plan, one thread, no cache
    std::size_t steps = 0, stuck = 0;
    // The plan against the model's official building steps, where it has them (LDraw).
    std::optional<OfficialOrderAgreement> officialOrder;
};

// Plans the project twice (once comparing with local blocking, once timed); needs blocking
// data. Throws gpu::Cancelled when `control` is cancelled.
InterferenceStatistics interferenceStatistics(const ProjectData& data, gpu::TaskControl* control = nullptr);

}  // namespace unbolt::model
