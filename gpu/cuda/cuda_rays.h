// The CUDA side of ray batches: one context per host thread (its own stream and device
// buffers), a BVH bound to it, batches of RayQuery answered by answerRay() on the device. Plain
// C++17 and no Eigen, so nvcc compiles it; ray_executor.cpp is its only caller.
#pragma once

#include "unbolt/gpu/bvh_traversal.h"
#include "unbolt/gpu/cone_sampling.h"
#include "unbolt/gpu/primitive_assembly.h"

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace unbolt::gpu::cuda {

struct RayContext;
struct DeviceTree;

struct RayTimes {
    double transferSeconds = 0;  // host ↔ device copies (BVHs, feature pairs, queries, answers)
    double kernelSeconds = 0;    // the traversal kernels
    std::size_t rays = 0;
    std::size_t coneSamples = 0;  // samples of the cones cast (inside and outside silhouettes)
    // Trees built on the device: their kernels and sorts (copies in transferSeconds).
    double generationSeconds = 0;
    std::size_t treesBuilt = 0, primitivesBuilt = 0;
};

// Device memory this process may hold at most: half of the card's.
std::size_t deviceMemoryBudget();

// nullptr with `problem` set when no context can be made.
RayContext* createRayContext(std::string& problem);
void destroyRayContext(RayContext* context);

// Copies the BVH's arrays to the device for the following casts. False (with `problem`) when
// the memory budget or the device refuses; the caller then answers on the CPU.
bool bindBvh(RayContext* context, const PrimitiveBvhNode* nodes, std::size_t nodeCount,
             const PackedPrimitive* primitives, std::size_t primitiveCount, std::string& problem);

// answers[i] = answerRay(bound BVH, queries[i]) for i < count.
bool castRays(RayContext* context, const RayQuery* queries, std::size_t count, double* answers, std::string& problem);

// Every sample of `jobCount` cones of `samples` samples each (tangent coordinates u[s], v[s]) by
// sampleCone() against the bound BVH: words[job.firstWord + s/64] bit s%64 set when blocked
// (`words` holds jobCount · wordsPerCone words), and what the samples counted.
bool castCones(RayContext* context, const ConeJob* jobs, std::size_t jobCount, const ConeShortcuts& shortcuts,
               const double* u, const double* v, std::uint32_t samples, std::uint32_t wordsPerCone,
               std::uint64_t* words, ConeCounts& counts, std::string& problem);

const RayTimes& rayTimes(const RayContext* context);

// Host memory of one array.
struct HostSpan {
    const void* data = nullptr;
    std::size_t bytes = 0;
};

// One catalog entry's feature pairs and geometry in host memory, in AssemblyArrays' and
// AssemblyInput's terms (primitive_assembly.h).
struct TreeSource {
    HostSpan aVertices, bVertices, aTriangles, bTriangles, aNormals, bNormals, aEdges, bEdges;
    std::vector<HostSpan> pairChunks;  // FV, then VF, then EE pairs, in generation order
    std::size_t faceVertexCount = 0, vertexFaceCount = 0, edgeEdgeCount = 0;
    HostSpan covers;  // PackedPrimitive
    std::size_t coverCount = 0;
};

// Builds on the context's stream the entry's primitives, in the Morton tree PrimitiveBvh builds
// of them (radix_tree.h: the same nodes, in another order), and keeps both on the device until
// destroyDeviceTree(). nullptr (with `problem`) when the budget or the device refuses.
DeviceTree* buildDeviceTree(RayContext* context, const TreeSource& source, std::string& problem);
void destroyDeviceTree(DeviceTree* tree);
// The root node (its box: what the ray planners' shortcuts test on the host).
PrimitiveBvhNode deviceTreeRoot(const DeviceTree* tree);
std::size_t deviceTreePrimitives(const DeviceTree* tree);

// The following casts go through `tree` (any context may bind it; nothing is copied).
void bindDeviceTree(RayContext* context, const DeviceTree* tree);

}  // namespace unbolt::gpu::cuda
