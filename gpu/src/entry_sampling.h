// The sampling stage of preprocessing (DESIGN.md §3–4): every pair of parts, grouped by
// catalog entry. An entry's pairs are split into chunks that the workers take in order; the
// first chunk that needs the entry's primitives builds their BVH, the last one done drops it,
// so only the entries being sampled hold primitives, and one entry with most of the pairs (a
// tower of identical bricks) still keeps every worker busy.
#pragma once

#include "pair_sampling.h"

#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/gpu/constellation_catalog.h"

#include <string>
#include <utility>
#include <vector>

namespace unbolt::gpu {

struct SamplingInputs {
    const Scene& scene;
    const BlockingSettings& settings;
    const std::vector<PreparedGeometry>& geometries;
    const ConstellationCatalog& catalog;
    const MotionLayout& layout;
    const std::vector<MotionAxes>& axes;                                      // per part
    const std::vector<std::pair<std::uint32_t, std::uint32_t>>& overlapping;  // sorted (lower, higher)
};

// Samples every pair into `store` (whose broad sampler and motion layout are set) and adds the
// counts and times of the stage to `stats`. Returns a notice when some ray batches had to be
// answered on the CPU instead of the chosen backend, else an empty string.
std::string sampleAllPairs(const SamplingInputs& inputs, Backend backend, BlockingStore& store,
                           PreprocessStatistics& stats, TaskControl* control);

}  // namespace unbolt::gpu
