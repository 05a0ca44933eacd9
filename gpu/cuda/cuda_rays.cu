// Ray batches on the device (see cuda_rays.h): one thread per ray runs the very traversal the
// CPU runs (bvh_traversal.h), built with --fmad=false, so answers agree bit for bit.
#include "cuda_context.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>

namespace unbolt::gpu::cuda {
namespace {

std::atomic<std::size_t> g_deviceBytes{0};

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

// One thread per sample of a cone, blocksPerCone blocks per cone. The 32 lanes of a warp hold 32
// consecutive samples (blockDim is a multiple of 32), so one atomicOr per warp sets their bits
// and one atomicAdd per warp and count adds up what they settled.
__global__ void sampleCones(const PrimitiveBvhNode* nodes, const PackedPrimitive* primitives, bool empty,
                            ConeShortcuts shortcuts, const ConeJob* jobs, const double* u, const double* v,
                            std::uint32_t samples, std::uint32_t blocksPerCone, unsigned long long* words,
                            unsigned long long* counts)
{
    const std::size_t cone = blockIdx.x / blocksPerCone;
    const std::uint32_t s = (blockIdx.x % blocksPerCone) * blockDim.x + threadIdx.x;
    ConeOutcome outcome = ConeOutcome::Outside;
    bool blocked = false;
    if (s < samples)
        blocked = sampleCone(nodes, primitives, empty, shortcuts, jobs[cone], u[s], v[s], outcome);
    const unsigned full = 0xffffffffu;
    const unsigned bits = __ballot_sync(full, blocked);
    const unsigned cast = __ballot_sync(full, outcome == ConeOutcome::Cast);
    const unsigned core = __ballot_sync(full, outcome == ConeOutcome::Core);
    const unsigned bounds = __ballot_sync(full, outcome == ConeOutcome::MissedBounds);
    if ((threadIdx.x & 31) != 0)
        return;
    if (bits)
        atomicOr(&words[jobs[cone].firstWord + (s >> 6)], (unsigned long long)bits << (s & 32));
    if (cast)
        atomicAdd(&counts[0], (unsigned long long)__popc(cast));
    if (core)
        atomicAdd(&counts[1], (unsigned long long)__popc(core));
    if (bounds)
        atomicAdd(&counts[2], (unsigned long long)__popc(bounds));
}

}  // namespace

bool allocateDevice(void*& data, std::size_t bytes, cudaStream_t stream, std::string& problem)
{
    if (g_deviceBytes.fetch_add(bytes) + bytes > deviceMemoryBudget()) {
        g_deviceBytes.fetch_sub(bytes);
        problem = "the work would exceed half of the GPU's memory";
        data = nullptr;
        return false;
    }
    if (!check(cudaMallocAsync(&data, bytes, stream), problem)) {
        g_deviceBytes.fetch_sub(bytes);
        data = nullptr;
        return false;
    }
    return true;
}

void freeDevice(void* data, std::size_t bytes, cudaStream_t stream)
{
    cudaFreeAsync(data, stream);
    g_deviceBytes.fetch_sub(bytes);
}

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
    for (DeviceBuffer* buffer : {&context->queries, &context->answers, &context->cones, &context->coneWords,
                                 &context->coneTangents, &context->coneCounts})
        buffer->release(context->stream);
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
    context->boundNodes = static_cast<const PrimitiveBvhNode*>(context->nodes.data);
    context->boundPrimitives = static_cast<const PackedPrimitive*>(context->primitives.data);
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
    answerRays<<<blocks, threads, 0, context->stream>>>(context->boundNodes, context->boundPrimitives, context->empty,
                                                        static_cast<const RayQuery*>(context->queries.data), count,
                                                        static_cast<double*>(context->answers.data));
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

bool castCones(RayContext* context, const ConeJob* jobs, std::size_t jobCount, const ConeShortcuts& shortcuts,
               const double* u, const double* v, std::uint32_t samples, std::uint32_t wordsPerCone,
               std::uint64_t* words, ConeCounts& counts, std::string& problem)
{
    counts = {};
    if (jobCount == 0 || samples == 0)
        return true;
    auto start = std::chrono::steady_clock::now();
    const std::size_t wordBytes = jobCount * wordsPerCone * sizeof(std::uint64_t);
    const std::size_t tangentBytes = 2 * std::size_t(samples) * sizeof(double);
    if (!context->cones.reserve(jobCount * sizeof(ConeJob), context->stream, problem) ||
        !context->coneWords.reserve(wordBytes, context->stream, problem) ||
        !context->coneTangents.reserve(tangentBytes, context->stream, problem) ||
        !context->coneCounts.reserve(3 * sizeof(unsigned long long), context->stream, problem))
        return false;
    auto* tangents = static_cast<double*>(context->coneTangents.data);
    if (context->tangentsOf != u || context->tangentSamples != samples) {
        // The layout's (u, v) stay the same for a whole run: copied once per context.
        if (!check(cudaMemcpyAsync(tangents, u, samples * sizeof(double), cudaMemcpyHostToDevice, context->stream),
                   problem) ||
            !check(cudaMemcpyAsync(tangents + samples, v, samples * sizeof(double), cudaMemcpyHostToDevice,
                                   context->stream),
                   problem))
            return false;
        context->tangentsOf = u;
        context->tangentSamples = samples;
    }
    if (!check(cudaMemcpyAsync(context->cones.data, jobs, jobCount * sizeof(ConeJob), cudaMemcpyHostToDevice,
                               context->stream),
               problem) ||
        !check(cudaMemsetAsync(context->coneWords.data, 0, wordBytes, context->stream), problem) ||
        !check(cudaMemsetAsync(context->coneCounts.data, 0, 3 * sizeof(unsigned long long), context->stream),
               problem) ||
        !check(cudaStreamSynchronize(context->stream), problem))
        return false;
    context->times.transferSeconds += secondsSince(start);

    start = std::chrono::steady_clock::now();
    const unsigned threads = 128;
    const std::uint32_t blocksPerCone = (samples + threads - 1) / threads;
    const std::size_t blocks = jobCount * blocksPerCone;
    if (blocks > 0x7fffffffu) {
        problem = "too many cone samples in one batch";
        return false;
    }
    sampleCones<<<unsigned(blocks), threads, 0, context->stream>>>(
        context->boundNodes, context->boundPrimitives, context->empty, shortcuts,
        static_cast<const ConeJob*>(context->cones.data), tangents, tangents + samples, samples, blocksPerCone,
        static_cast<unsigned long long*>(context->coneWords.data),
        static_cast<unsigned long long*>(context->coneCounts.data));
    if (!check(cudaGetLastError(), problem) || !check(cudaStreamSynchronize(context->stream), problem))
        return false;
    context->times.kernelSeconds += secondsSince(start);

    start = std::chrono::steady_clock::now();
    unsigned long long counted[3];
    if (!check(cudaMemcpyAsync(words, context->coneWords.data, wordBytes, cudaMemcpyDeviceToHost, context->stream),
               problem) ||
        !check(cudaMemcpyAsync(counted, context->coneCounts.data, sizeof(counted), cudaMemcpyDeviceToHost,
                               context->stream),
               problem) ||
        !check(cudaStreamSynchronize(context->stream), problem))
        return false;
    context->times.transferSeconds += secondsSince(start);
    counts.cast = counted[0];
    counts.byCore = counted[1];
    counts.byBounds = counted[2];
    context->times.rays += counted[0];
    context->times.coneSamples += jobCount * samples;
    return true;
}

const RayTimes& rayTimes(const RayContext* context)
{
    return context->times;
}

}  // namespace unbolt::gpu::cuda
