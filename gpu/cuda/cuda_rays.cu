// Ray batches on the device (see cuda_rays.h): one thread per ray runs the very traversal the
// CPU runs (bvh_traversal.h), built with --fmad=false, so answers agree bit for bit.
#include "cuda_rays.h"

#include <cuda_runtime.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

namespace unbolt::gpu::cuda {
namespace {

std::atomic<std::size_t> g_deviceBytes{0};

// Smallest allocation of a buffer: most BVHs and batches fit, so few buffers ever grow.
constexpr std::size_t kMinimumBufferBytes = std::size_t(16) << 20;

// A device buffer that grows (at least doubling), counted against the process's budget.
// Allocated and freed in its stream's order (cudaMallocAsync), so that growing one worker's
// buffer never waits for the other streams the way cudaFree does.
struct DeviceBuffer {
    void* data = nullptr;
    std::size_t capacity = 0;

    bool reserve(std::size_t bytes, cudaStream_t stream, std::string& problem)
    {
        if (bytes <= capacity)
            return true;
        release(stream);
        const std::size_t wanted = std::max({bytes + bytes / 4, 2 * capacity, kMinimumBufferBytes});
        if (g_deviceBytes.fetch_add(wanted) + wanted > deviceMemoryBudget()) {
            g_deviceBytes.fetch_sub(wanted);
            problem = "the batch would exceed half of the GPU's memory";
            return false;
        }
        const cudaError_t status = cudaMallocAsync(&data, wanted, stream);
        if (status != cudaSuccess) {
            g_deviceBytes.fetch_sub(wanted);
            data = nullptr;
            problem = cudaGetErrorString(status);
            cudaGetLastError();
            return false;
        }
        capacity = wanted;
        return true;
    }
    void release(cudaStream_t stream)
    {
        if (data) {
            cudaFreeAsync(data, stream);
            g_deviceBytes.fetch_sub(capacity);
        }
        data = nullptr;
        capacity = 0;
    }
};

bool check(cudaError_t status, std::string& problem)
{
    if (status == cudaSuccess)
        return true;
    problem = cudaGetErrorString(status);
    cudaGetLastError();
    return false;
}

double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

__global__ void answerRays(const PrimitiveBvhNode* nodes, const PackedPrimitive* primitives, bool empty,
                           const RayQuery* queries, std::size_t count, double* answers)
{
    const std::size_t i = std::size_t(blockIdx.x) * blockDim.x + threadIdx.x;
    if (i >= count)
        return;
    const double infinity = HUGE_VAL;
    const RayQuery q = queries[i];
    if (empty)
        answers[i] = q.mode == RayMode::CoverageAny ? 0.0 : infinity;
    else
        answers[i] = answerRay(nodes, primitives, q, infinity);
}

}  // namespace

struct RayContext {
    cudaStream_t stream = nullptr;
    DeviceBuffer nodes, primitives, queries, answers;
    bool empty = true;
    RayTimes times;
};

std::size_t deviceMemoryBudget()
{
    static const std::size_t budget = [] {
        std::size_t free = 0, total = 0;
        if (cudaMemGetInfo(&free, &total) != cudaSuccess) {
            cudaGetLastError();
            return std::size_t(0);
        }
        return total / 2;
    }();
    return budget;
}

RayContext* createRayContext(std::string& problem)
{
    auto* context = new RayContext;
    if (!check(cudaStreamCreateWithFlags(&context->stream, cudaStreamNonBlocking), problem)) {
        delete context;
        return nullptr;
    }
    return context;
}

void destroyRayContext(RayContext* context)
{
    if (!context)
        return;
    context->nodes.release(context->stream);
    context->primitives.release(context->stream);
    context->queries.release(context->stream);
    context->answers.release(context->stream);
    cudaStreamSynchronize(context->stream);
    cudaStreamDestroy(context->stream);
    delete context;
}

bool bindBvh(RayContext* context, const PrimitiveBvhNode* nodes, std::size_t nodeCount,
             const PackedPrimitive* primitives, std::size_t primitiveCount, std::string& problem)
{
    const auto start = std::chrono::steady_clock::now();
    context->empty = primitiveCount == 0;
    if (context->empty)
        return true;
    const std::size_t nodeBytes = nodeCount * sizeof(PrimitiveBvhNode);
    const std::size_t primitiveBytes = primitiveCount * sizeof(PackedPrimitive);
    if (!context->nodes.reserve(nodeBytes, context->stream, problem) ||
        !context->primitives.reserve(primitiveBytes, context->stream, problem))
        return false;
    const bool ok =
        check(cudaMemcpyAsync(context->nodes.data, nodes, nodeBytes, cudaMemcpyHostToDevice, context->stream),
              problem) &&
        check(cudaMemcpyAsync(context->primitives.data, primitives, primitiveBytes, cudaMemcpyHostToDevice,
                              context->stream),
              problem) &&
        check(cudaStreamSynchronize(context->stream), problem);
    context->times.transferSeconds += secondsSince(start);
    return ok;
}

bool castRays(RayContext* context, const RayQuery* queries, std::size_t count, double* answers, std::string& problem)
{
    if (count == 0)
        return true;
    auto start = std::chrono::steady_clock::now();
    if (!context->queries.reserve(count * sizeof(RayQuery), context->stream, problem) ||
        !context->answers.reserve(count * sizeof(double), context->stream, problem))
        return false;
    if (!check(cudaMemcpyAsync(context->queries.data, queries, count * sizeof(RayQuery), cudaMemcpyHostToDevice,
                               context->stream),
               problem) ||
        !check(cudaStreamSynchronize(context->stream), problem))
        return false;
    context->times.transferSeconds += secondsSince(start);

    start = std::chrono::steady_clock::now();
    const unsigned threads = 128;
    const unsigned blocks = unsigned((count + threads - 1) / threads);
    answerRays<<<blocks, threads, 0, context->stream>>>(
        static_cast<const PrimitiveBvhNode*>(context->nodes.data),
        static_cast<const PackedPrimitive*>(context->primitives.data), context->empty,
        static_cast<const RayQuery*>(context->queries.data), count, static_cast<double*>(context->answers.data));
    if (!check(cudaGetLastError(), problem) || !check(cudaStreamSynchronize(context->stream), problem))
        return false;
    context->times.kernelSeconds += secondsSince(start);

    start = std::chrono::steady_clock::now();
    if (!check(cudaMemcpyAsync(answers, context->answers.data, count * sizeof(double), cudaMemcpyDeviceToHost,
                               context->stream),
               problem) ||
        !check(cudaStreamSynchronize(context->stream), problem))
        return false;
    context->times.transferSeconds += secondsSince(start);
    context->times.rays += count;
    return true;
}

const RayTimes& rayTimes(const RayContext* context)
{
    return context->times;
}

}  // namespace unbolt::gpu::cuda
