// Catalog entries' primitives and trees built on the device (see cuda_rays.h): the feature pairs
// become primitives (primitive_assembly.h), their boxes Morton codes, the sorted codes the radix
// tree PrimitiveBvh's Morton build makes (radix_tree.h), one kernel per step, every node found
// on its own thread. Built with --fmad=false, so primitives and boxes agree with the CPU's bit
// for bit, and the tree is the CPU's node for node (in another order of the node array).
#include "cuda_context.h"

#include "unbolt/gpu/radix_tree.h"

#include <cub/device/device_radix_sort.cuh>
#include <cub/device/device_scan.cuh>

#include <climits>
#include <utility>

namespace unbolt::gpu::cuda {
namespace {

constexpr unsigned kThreads = 256;
constexpr unsigned kBoundsBlocks = 1024;

// What the boxes pass gathers: the bounds of the boxes' centres and the largest coordinate.
struct Bounds {
    FloatBox centres;
    double scale;

    __host__ __device__ void merge(const Bounds& o)
    {
        centres.grow(o.centres);
        scale = larger(scale, o.scale);
    }
};

unsigned blocksFor(std::size_t count)
{
    return unsigned((count + kThreads - 1) / kThreads);
}

__global__ void boxPrimitives(AssemblyInput in, FloatBox* boxes, Bounds* partial)
{
    __shared__ Bounds shared[kThreads];
    Bounds mine{FloatBox::empty(), 0.0};
    const std::size_t n = in.size();
    for (std::size_t i = std::size_t(blockIdx.x) * blockDim.x + threadIdx.x; i < n;
         i += std::size_t(gridDim.x) * blockDim.x) {
        PackedPrimitive p;
        assemblePrimitive(in, i, p);
        const FloatBox box = primitiveBox(p, mine.scale);
        boxes[i] = box;
        const float centre[3] = {box.centre(0), box.centre(1), box.centre(2)};
        mine.centres.grow(centre);
    }
    shared[threadIdx.x] = mine;
    __syncthreads();
    for (unsigned stride = blockDim.x / 2; stride > 0; stride /= 2) {
        if (threadIdx.x < stride)
            shared[threadIdx.x].merge(shared[threadIdx.x + stride]);
        __syncthreads();
    }
    if (threadIdx.x == 0)
        partial[blockIdx.x] = shared[0];
}

__global__ void mortonCodes(const FloatBox* boxes, std::uint32_t n, FloatBox centres, std::uint64_t* codes,
                            std::uint32_t* order)
{
    const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i >= n)
        return;
    codes[i] = mortonCode(boxes[i], centres);
    order[i] = i;
}

// Inner node i of the radix tree; which pairs of children slots the inner nodes of more than a
// leaf's keys need (one pair per split).
__global__ void radixNodes(const std::uint64_t* codes, std::uint32_t n, RadixNode* nodes, std::uint32_t* pairUsed)
{
    const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i + 1 >= n)
        return;
    const RadixNode node = radixNode(codes, n, i);
    nodes[i] = node;
    pairUsed[node.split] = node.size() > kBvhLeafSize ? 1 : 0;
}

__global__ void placeAllChildren(RadixLayout layout, std::uint32_t n, const FloatBox* boxes, const std::uint32_t* order,
                                 double pad)
{
    const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i + 1 < n)
        placeChildren(layout, i, boxes, order, pad);
}

__global__ void innerBoxes(RadixLayout layout, std::uint32_t n, unsigned* arrivals)
{
    const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i + 1 >= n)
        return;
    const auto arrive = [arrivals](std::uint32_t at, std::uint32_t done) {
        __threadfence();  // the boxes written before count as done
        return atomicAdd(&arrivals[at], done);
    };
    const auto loadBox = [](const PrimitiveBvhNode* node, PrimitiveBvhNode& out) {
        for (int k = 0; k < 3; ++k) {
            out.lo[k] = __ldcg(&node->lo[k]);  // written by another thread of this kernel: not from L1
            out.hi[k] = __ldcg(&node->hi[k]);
        }
    };
    completeUpwards(layout, i, arrive, loadBox);
}

__global__ void rootLeaf(const FloatBox* boxes, const std::uint32_t* order, std::uint32_t n, double pad,
                         PrimitiveBvhNode* nodes)
{
    nodes[0] = leafNode(boxes, order, 0, n, pad);
}

__global__ void placePrimitives(AssemblyInput in, const std::uint32_t* order, std::uint32_t n,
                                PackedPrimitive* primitives)
{
    const std::uint32_t i = blockIdx.x * blockDim.x + threadIdx.x;
    if (i < n)
        assemblePrimitive(in, order[i], primitives[i]);
}

// Device memory of one build, freed when it goes out of scope unless kept.
class Scratch {
public:
    Scratch(cudaStream_t stream, std::string& problem) : m_stream(stream), m_problem(problem) {}
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;
    ~Scratch()
    {
        for (auto& [data, bytes] : m_blocks)
            freeDevice(data, bytes, m_stream);
    }

    // count Ts (nullptr when refused; the build then stops).
    template <typename T>
    T* take(std::size_t count)
    {
        void* data = nullptr;
        const std::size_t bytes = std::max<std::size_t>(count * sizeof(T), 1);
        if (!allocateDevice(data, bytes, m_stream, m_problem))
            return nullptr;
        m_blocks.push_back({data, bytes});
        return static_cast<T*>(data);
    }
    // Frees one block now.
    void give(const void* data)
    {
        for (std::size_t b = 0; b < m_blocks.size(); ++b)
            if (m_blocks[b].first == data) {
                freeDevice(m_blocks[b].first, m_blocks[b].second, m_stream);
                m_blocks.erase(m_blocks.begin() + std::ptrdiff_t(b));
                return;
            }
    }
    // Hands one block over to the caller, who frees it with freeDevice().
    void keep(const void* data)
    {
        for (std::size_t b = 0; b < m_blocks.size(); ++b)
            if (m_blocks[b].first == data) {
                m_blocks.erase(m_blocks.begin() + std::ptrdiff_t(b));
                return;
            }
    }
    // A copy of host memory.
    template <typename T>
    const T* upload(const HostSpan& span, double& seconds)
    {
        const auto start = std::chrono::steady_clock::now();
        auto* data = take<unsigned char>(span.bytes);
        if (!data || !check(cudaMemcpyAsync(data, span.data, span.bytes, cudaMemcpyHostToDevice, m_stream), m_problem))
            return nullptr;
        seconds += secondsSince(start);
        return reinterpret_cast<const T*>(data);
    }

private:
    cudaStream_t m_stream;
    std::string& m_problem;
    std::vector<std::pair<void*, std::size_t>> m_blocks;
};

// The nodes of the radix tree over n > kBvhLeafSize sorted codes (their count in `nodeCount`),
// or nullptr.
PrimitiveBvhNode* innerTree(Scratch& scratch, cudaStream_t stream, const std::uint64_t* codes, const FloatBox* boxes,
                            const std::uint32_t* order, std::uint32_t n, double pad, std::size_t& nodeCount,
                            std::string& problem)
{
    const std::uint32_t inner = n - 1;
    auto* radix = scratch.take<RadixNode>(inner);
    auto* pairUsed = scratch.take<std::uint32_t>(inner);
    auto* pairSlot = scratch.take<std::uint32_t>(inner);
    RadixLayout layout{radix,
                       pairSlot,
                       scratch.take<std::uint32_t>(inner),
                       scratch.take<std::uint32_t>(inner),
                       scratch.take<std::uint32_t>(inner),
                       nullptr};
    auto* arrivals = scratch.take<unsigned>(inner);
    if (!radix || !pairUsed || !pairSlot || !layout.slotOf || !layout.parentOf || !layout.leafChildren || !arrivals)
        return nullptr;
    radixNodes<<<blocksFor(inner), kThreads, 0, stream>>>(codes, n, radix, pairUsed);
    std::size_t scanBytes = 0;
    if (!check(cudaGetLastError(), problem) ||
        !check(cub::DeviceScan::ExclusiveSum(nullptr, scanBytes, pairUsed, pairSlot, int(inner), stream), problem))
        return nullptr;
    void* scanSpace = scratch.take<unsigned char>(scanBytes);
    std::uint32_t last[2] = {0, 0};  // the last pair's slot, and whether it is used
    if (!scanSpace ||
        !check(cub::DeviceScan::ExclusiveSum(scanSpace, scanBytes, pairUsed, pairSlot, int(inner), stream), problem) ||
        !check(cudaMemcpyAsync(&last[0], pairSlot + (inner - 1), sizeof(std::uint32_t), cudaMemcpyDeviceToHost, stream),
               problem) ||
        !check(cudaMemcpyAsync(&last[1], pairUsed + (inner - 1), sizeof(std::uint32_t), cudaMemcpyDeviceToHost, stream),
               problem) ||
        !check(cudaStreamSynchronize(stream), problem))
        return nullptr;
    nodeCount = 1 + 2 * (std::size_t(last[0]) + last[1]);
    layout.nodes = scratch.take<PrimitiveBvhNode>(nodeCount);
    if (!layout.nodes || !check(cudaMemsetAsync(layout.slotOf, 0, sizeof(std::uint32_t), stream), problem) ||
        !check(cudaMemsetAsync(arrivals, 0, inner * sizeof(unsigned), stream), problem))
        return nullptr;
    placeAllChildren<<<blocksFor(inner), kThreads, 0, stream>>>(layout, n, boxes, order, pad);
    innerBoxes<<<blocksFor(inner), kThreads, 0, stream>>>(layout, n, arrivals);
    return layout.nodes;
}

}  // namespace

struct DeviceTree {
    PrimitiveBvhNode* nodes = nullptr;
    PackedPrimitive* primitives = nullptr;
    std::size_t nodeCount = 0, primitiveCount = 0;
    PrimitiveBvhNode root{};
};

DeviceTree* buildDeviceTree(RayContext* context, const TreeSource& source, std::string& problem)
{
    const cudaStream_t stream = context->stream;
    const std::size_t total =
        source.faceVertexCount + source.vertexFaceCount + source.edgeEdgeCount + source.coverCount;
    if (total == 0 || total >= std::size_t(INT_MAX)) {
        problem = total == 0 ? "no primitives" : "too many primitives for one tree on the device";
        return nullptr;
    }
    const std::uint32_t n = std::uint32_t(total);
    Scratch scratch(stream, problem);
    double& copies = context->times.transferSeconds;

    AssemblyInput in;
    in.arrays.aVertices = scratch.upload<double>(source.aVertices, copies);
    in.arrays.bVertices = scratch.upload<double>(source.bVertices, copies);
    in.arrays.aTriangles = scratch.upload<std::uint32_t>(source.aTriangles, copies);
    in.arrays.bTriangles = scratch.upload<std::uint32_t>(source.bTriangles, copies);
    in.arrays.aNormals = scratch.upload<double>(source.aNormals, copies);
    in.arrays.bNormals = scratch.upload<double>(source.bNormals, copies);
    in.arrays.aEdges = scratch.upload<std::uint32_t>(source.aEdges, copies);
    in.arrays.bEdges = scratch.upload<std::uint32_t>(source.bEdges, copies);
    in.faceVertexCount = source.faceVertexCount;
    in.vertexFaceCount = source.vertexFaceCount;
    in.edgeEdgeCount = source.edgeEdgeCount;
    in.coverCount = source.coverCount;
    const std::size_t pairCount = in.faceVertexCount + in.vertexFaceCount + in.edgeEdgeCount;
    auto* pairs = scratch.take<FeaturePair>(pairCount);
    in.pairs = pairs;
    in.covers = scratch.upload<PackedPrimitive>(source.covers, copies);
    if (!in.arrays.aVertices || !in.arrays.bVertices || !in.arrays.aTriangles || !in.arrays.bTriangles ||
        !in.arrays.aNormals || !in.arrays.bNormals || !in.arrays.aEdges || !in.arrays.bEdges || !pairs || !in.covers)
        return nullptr;
    {
        const auto start = std::chrono::steady_clock::now();
        unsigned char* to = reinterpret_cast<unsigned char*>(pairs);
        for (const HostSpan& chunk : source.pairChunks) {
            if (!check(cudaMemcpyAsync(to, chunk.data, chunk.bytes, cudaMemcpyHostToDevice, stream), problem))
                return nullptr;
            to += chunk.bytes;
        }
        if (!check(cudaStreamSynchronize(stream), problem))
            return nullptr;
        copies += secondsSince(start);
    }

    const auto start = std::chrono::steady_clock::now();
    auto* boxes = scratch.take<FloatBox>(n);
    auto* partial = scratch.take<Bounds>(kBoundsBlocks);
    auto* codes = scratch.take<std::uint64_t>(n);
    auto* sortedCodes = scratch.take<std::uint64_t>(n);
    auto* unsorted = scratch.take<std::uint32_t>(n);
    auto* order = scratch.take<std::uint32_t>(n);
    if (!boxes || !partial || !codes || !sortedCodes || !unsorted || !order)
        return nullptr;
    const unsigned boundsBlocks = std::min(kBoundsBlocks, blocksFor(n));
    boxPrimitives<<<boundsBlocks, kThreads, 0, stream>>>(in, boxes, partial);
    std::vector<Bounds> partials(boundsBlocks);
    if (!check(cudaGetLastError(), problem) ||
        !check(cudaMemcpyAsync(partials.data(), partial, boundsBlocks * sizeof(Bounds), cudaMemcpyDeviceToHost, stream),
               problem) ||
        !check(cudaStreamSynchronize(stream), problem))
        return nullptr;
    Bounds all{FloatBox::empty(), 0.0};
    for (const Bounds& b : partials)
        all.merge(b);
    const double pad = boxPad(all.scale);

    mortonCodes<<<blocksFor(n), kThreads, 0, stream>>>(boxes, n, all.centres, codes, unsorted);
    std::size_t sortBytes = 0;
    if (!check(cub::DeviceRadixSort::SortPairs(nullptr, sortBytes, codes, sortedCodes, unsorted, order, int(n), 0, 63,
                                               stream),
               problem))
        return nullptr;
    void* sortSpace = scratch.take<unsigned char>(sortBytes);
    if (!sortSpace || !check(cub::DeviceRadixSort::SortPairs(sortSpace, sortBytes, codes, sortedCodes, unsorted, order,
                                                             int(n), 0, 63, stream),
                             problem))
        return nullptr;
    scratch.give(sortSpace);
    scratch.give(unsorted);
    scratch.give(codes);

    auto* tree = new DeviceTree;
    tree->primitiveCount = n;
    if (n <= kBvhLeafSize) {
        tree->nodeCount = 1;
        tree->nodes = scratch.take<PrimitiveBvhNode>(1);
        if (tree->nodes)
            rootLeaf<<<1, 1, 0, stream>>>(boxes, order, n, pad, tree->nodes);
    } else {
        tree->nodes = innerTree(scratch, stream, sortedCodes, boxes, order, n, pad, tree->nodeCount, problem);
    }
    if (!tree->nodes || !check(cudaGetLastError(), problem) || !check(cudaStreamSynchronize(stream), problem)) {
        delete tree;
        return nullptr;
    }
    // Everything but the primitives' inputs and their order goes before the primitives come.
    for (const void* block : {static_cast<const void*>(boxes), static_cast<const void*>(sortedCodes)})
        scratch.give(block);
    tree->primitives = scratch.take<PackedPrimitive>(n);
    if (tree->primitives)
        placePrimitives<<<blocksFor(n), kThreads, 0, stream>>>(in, order, n, tree->primitives);
    if (!tree->primitives || !check(cudaGetLastError(), problem) ||
        !check(cudaMemcpyAsync(&tree->root, tree->nodes, sizeof(PrimitiveBvhNode), cudaMemcpyDeviceToHost, stream),
               problem) ||
        !check(cudaStreamSynchronize(stream), problem)) {
        delete tree;
        return nullptr;
    }
    scratch.keep(tree->nodes);
    scratch.keep(tree->primitives);
    context->times.generationSeconds += secondsSince(start);
    ++context->times.treesBuilt;
    context->times.primitivesBuilt += n;
    return tree;
}

void destroyDeviceTree(DeviceTree* tree)
{
    if (!tree)
        return;
    // Every cast through it has been waited for: any stream may free it.
    freeDevice(tree->nodes, tree->nodeCount * sizeof(PrimitiveBvhNode), cudaStreamPerThread);
    freeDevice(tree->primitives, tree->primitiveCount * sizeof(PackedPrimitive), cudaStreamPerThread);
    delete tree;
}

PrimitiveBvhNode deviceTreeRoot(const DeviceTree* tree)
{
    return tree->root;
}

std::size_t deviceTreePrimitives(const DeviceTree* tree)
{
    return tree->primitiveCount;
}

void bindDeviceTree(RayContext* context, const DeviceTree* tree)
{
    context->boundNodes = tree->nodes;
    context->boundPrimitives = tree->primitives;
    context->empty = tree->primitiveCount == 0;
}

}  // namespace unbolt::gpu::cuda
