// What planning a preprocessed project needs, built once from its assembly and blocking data
// (a PlanningCore, planning_core.h). The CLI, the benchmarks and the editor's background
// planning all plan through one of these, so they give one answer.
#pragma once

#include "unbolt/model/planning_core.h"
#include "unbolt/model/project_data.h"

namespace unbolt::model {

class PlanningContext : public PlanningCore {
public:
    // Keeps a reference to `blocking` (its store and contacts), which must outlive the context;
    // the assembly is needed only while constructing.
    PlanningContext(const Assembly& assembly, const BlockingData& blocking, bool shareObstacles = true);
};

}  // namespace unbolt::model
