// What the CUDA sources share (cuda_rays.cu, cuda_trees.cu): device memory counted against the
// process's budget, and the per-thread context with its stream, its buffers and what is bound.
// Included by .cu files only.
#pragma once

#include "cuda_rays.h"

#include <cuda_runtime.h>

#include <algorithm>
#include <chrono>
#include <string>

namespace unbolt::gpu::cuda {

inline bool check(cudaError_t status, std::string& problem)
{
    if (status == cudaSuccess)
        return true;
    problem = cudaGetErrorString(status);
    cudaGetLastError();
    return false;
}

inline double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// `bytes` of device memory in the stream's order (cudaMallocAsync, so that one worker's
// allocation never waits for the other streams the way cudaFree does), counted against
// deviceMemoryBudget(); false (with `problem`) when the budget or the device refuses.
bool allocateDevice(void*& data, std::size_t bytes, cudaStream_t stream, std::string& problem);
void freeDevice(void* data, std::size_t bytes, cudaStream_t stream);

// Smallest allocation of a buffer: most BVHs and batches fit, so few buffers ever grow.
inline constexpr std::size_t kMinimumBufferBytes = std::size_t(16) << 20;

// A device buffer that grows (at least doubling).
struct DeviceBuffer {
    void* data = nullptr;
    std::size_t capacity = 0;

    bool reserve(std::size_t bytes, cudaStream_t stream, std::string& problem)
    {
        if (bytes <= capacity)
            return true;
        release(stream);
        const std::size_t wanted = std::max({bytes + bytes / 4, 2 * capacity, kMinimumBufferBytes});
        if (!allocateDevice(data, wanted, stream, problem))
            return false;
        capacity = wanted;
        return true;
    }
    void release(cudaStream_t stream)
    {
        if (data)
            freeDevice(data, capacity, stream);
        data = nullptr;
        capacity = 0;
    }
};

struct RayContext {
    cudaStream_t stream = nullptr;
    DeviceBuffer nodes, primitives, queries, answers;
    DeviceBuffer cones, coneWords, coneTangents, coneCounts;
    const double* tangentsOf = nullptr;  // the host arrays coneTangents holds a copy of
    std::uint32_t tangentSamples = 0;
    // The tree casts go through: this context's copy (nodes, primitives) or a device tree's.
    const PrimitiveBvhNode* boundNodes = nullptr;
    const PackedPrimitive* boundPrimitives = nullptr;
    bool empty = true;
    RayTimes times;
};

}  // namespace unbolt::gpu::cuda
