// Test fixtures of the planner: a generated example preprocessed at coarse settings, with the
// motion queries, planner and validator built over it.
#pragma once

#include "sequence_validator.h"

#include "unbolt/examples/assembly.h"
#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/model/planner.h"

#include <memory>
#include <string>

namespace unbolt::planner_tests {

// Coarse enough for the tests' time budget: broad r = 15 (odd: the world axes are samples),
// dense cones of 3 × 3 at 2°, and `dualMidpoints` dual midpoints (0: off).
gpu::BlockingSettings coarseSettings(int dualMidpoints = 0);

struct PlannedExample {
    examples::Assembly example;
    gpu::Scene scene;
    gpu::BlockingModel model;
    std::unique_ptr<model::StoreUnitMotions> global;
    std::unique_ptr<model::LocalUnitMotions> local;
    std::unique_ptr<model::Planner> planner, localPlanner;
    std::unique_ptr<SequenceValidator> validator;

    model::PlanResult plan(const model::PlanConstraints& constraints = {}) const { return planner->plan(constraints); }
    model::PlanResult planLocally(const model::PlanConstraints& constraints = {}) const
    {
        return localPlanner->plan(constraints);
    }
    int partNamed(const std::string& name) const;
};

std::unique_ptr<PlannedExample> planExample(examples::Assembly example,
                                            const gpu::BlockingSettings& settings = coarseSettings());

// The same for a scene that comes from elsewhere (an imported file); `example` stays empty.
std::unique_ptr<PlannedExample> planScene(gpu::Scene scene, const Eigen::Vector3d& up,
                                          const gpu::BlockingSettings& settings = coarseSettings());

// The same for a scene preprocessed elsewhere: `model` holds its store, contacts and prepared
// geometries (a blocking snapshot with its geometries prepared again).
std::unique_ptr<PlannedExample> planPreprocessed(gpu::Scene scene, gpu::BlockingModel model, const Eigen::Vector3d& up);

// " 3 5 7": part indices, each after a space.
std::string partList(const std::vector<std::uint32_t>& parts);

// Human-readable sequence for failure messages.
std::string describe(const model::PlanResult& result);

}  // namespace unbolt::planner_tests
