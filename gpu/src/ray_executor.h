// Who answers the ray batches of preprocessing: the CPU (PrimitiveBvh::answer) or the CUDA
// device (cuda_rays.h). Both run answerRay(), so the choice never changes a result. A CUDA
// executor that cannot take a batch (memory budget, device error) answers it on the CPU.
#pragma once

#include "pair_sampling.h"

#include "unbolt/gpu/backend.h"

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace unbolt::gpu {

struct GpuTimes {
    double transferSeconds = 0, kernelSeconds = 0;
    std::size_t rays = 0, coneSamples = 0, batchesOnCpu = 0;
    std::size_t batchesBeforeCopying = 0;  // answered on the CPU since copying cost more
    // Entries' trees built on the device (DeviceTree).
    double generationSeconds = 0;
    std::size_t treesBuilt = 0, primitivesBuilt = 0;
    GpuTimes& operator+=(const GpuTimes& o);
};

// An entry's primitives and tree built on the device from its feature pairs (CUDA backend): the
// tree PrimitiveBvh's Morton build makes of the same primitives. Its root stays on the host for
// the ray planners' shortcuts.
class DeviceTree {
public:
    virtual ~DeviceTree() = default;
    virtual const PrimitiveBvhNode& root() const = 0;
    virtual std::size_t size() const = 0;
};

// The tree one entry's rays go through: one built on the host, or one on the device, whose host
// copy is built only if a batch must be answered on the CPU after all.
class EntryTree {
public:
    virtual ~EntryTree() = default;
    virtual const PrimitiveBvh& hostTree() const = 0;
    virtual const DeviceTree* deviceTree() const = 0;
};

class RayExecutor {
public:
    virtual ~RayExecutor() = default;
    // Builds an entry's tree on the device, or returns nullptr (a CPU executor, or the device
    // refused: `problem` says why); `a` and `b` are the entry's geometries.
    virtual std::unique_ptr<DeviceTree> buildTree(const PreparedGeometry& a, const PreparedGeometry& b,
                                                  const EntryFeaturePairs& pairs, std::string& problem);
    // The tree the following casts use; it must outlive them. Binding the same object again
    // (the next chunk of the same catalog entry) may reuse what is already bound.
    virtual void bind(const EntryTree& tree) = 0;
    // The plan's single rays and cones.
    virtual void cast(const RayPlan& plan, RayAnswers& answers) = 0;
    virtual GpuTimes times() const { return {}; }
    // The first problem that sent a batch back to the CPU, if any.
    virtual std::string problem() const { return {}; }
};

// cpuBeforeCopying (CUDA): a bound tree's batches are answered on the CPU while their summed
// cost there stays below that of copying the tree to the device (BlockingSettings).
std::unique_ptr<RayExecutor> makeRayExecutor(Backend backend, bool cpuBeforeCopying = false);

// Executors lent to worker threads for one preprocessing run (one CUDA stream each).
class RayExecutorPool {
public:
    RayExecutorPool(Backend backend, bool cpuBeforeCopying) : m_backend(backend), m_cpuBeforeCopying(cpuBeforeCopying)
    {
    }
    std::unique_ptr<RayExecutor> take();
    void give(std::unique_ptr<RayExecutor> executor);
    GpuTimes times() const;
    std::string problem() const;

private:
    Backend m_backend;
    bool m_cpuBeforeCopying;
    mutable std::mutex m_mutex;
    std::vector<std::unique_ptr<RayExecutor>> m_idle;
};

}  // namespace unbolt::gpu
