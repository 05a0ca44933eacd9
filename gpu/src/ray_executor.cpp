// CPU and CUDA executors of ray batches (see ray_executor.h).
#include "ray_executor.h"

#ifdef UNBOLT_HAVE_CUDA
#include "../cuda/cuda_rays.h"
#endif

namespace unbolt::gpu {
namespace {

void castOnCpu(const PrimitiveBvh& bvh, const RayPlan& plan, RayAnswers& answers)
{
    answers.rays.resize(plan.size());
    bvh.answer(plan.queries.data(), plan.size(), answers.rays.data());
    answers.coneCounts = castConesOnCpu(bvh, plan, answers.coneWords);
}

class CpuRayExecutor : public RayExecutor {
public:
    void bind(const EntryTree& tree) override { m_tree = &tree; }
    void cast(const RayPlan& plan, RayAnswers& answers) override { castOnCpu(m_tree->hostTree(), plan, answers); }

private:
    const EntryTree* m_tree = nullptr;
};

#ifdef UNBOLT_HAVE_CUDA
// What a ray or cone sample costs on the CPU, in bytes copied to the device in the same time:
// about 0.8 µs a ray through an entry's tree on one host core, about 4 GB/s a stream for
// pageable copies while every stream copies (H100 and H200 hosts, the engine example).
constexpr double kBytesPerCpuRay = 3200;

// A tree built on the device by one executor, bound by any.
class CudaDeviceTree : public DeviceTree {
public:
    explicit CudaDeviceTree(cuda::DeviceTree* tree) : m_tree(tree), m_root(cuda::deviceTreeRoot(tree)) {}
    ~CudaDeviceTree() override { cuda::destroyDeviceTree(m_tree); }
    const PrimitiveBvhNode& root() const override { return m_root; }
    std::size_t size() const override { return cuda::deviceTreePrimitives(m_tree); }
    cuda::DeviceTree* tree() const { return m_tree; }

private:
    cuda::DeviceTree* m_tree;
    PrimitiveBvhNode m_root;
};

template <typename T>
cuda::HostSpan hostSpan(const std::vector<T>& values)
{
    return {values.data(), values.size() * sizeof(T)};
}

class CudaRayExecutor : public RayExecutor {
public:
    explicit CudaRayExecutor(bool cpuBeforeCopying) : m_cpuBeforeCopying(cpuBeforeCopying)
    {
        m_context = cuda::createRayContext(m_problem);
    }
    ~CudaRayExecutor() override { cuda::destroyRayContext(m_context); }

    std::unique_ptr<DeviceTree> buildTree(const PreparedGeometry& a, const PreparedGeometry& b,
                                          const EntryFeaturePairs& pairs, std::string& problem) override
    {
        if (!m_context) {
            problem = m_problem;
            return nullptr;
        }
        cuda::TreeSource source;
        source.aVertices = hostSpan(a.mesh.vertices);
        source.bVertices = hostSpan(pairs.bVertices);
        source.aTriangles = hostSpan(a.mesh.triangles);
        source.bTriangles = hostSpan(b.mesh.triangles);
        source.aNormals = hostSpan(a.faceNormals);
        source.bNormals = hostSpan(pairs.bNormals);
        source.aEdges = hostSpan(pairs.aEdges);
        source.bEdges = hostSpan(pairs.bEdges);
        for (const auto& chunks : pairs.pairs)
            for (const LargeVector<FeaturePair>& chunk : chunks)
                source.pairChunks.push_back({chunk.data(), chunk.size() * sizeof(FeaturePair)});
        source.faceVertexCount = pairs.pairCount(PrimitiveKind::FaceVertex);
        source.vertexFaceCount = pairs.pairCount(PrimitiveKind::VertexFace);
        source.edgeEdgeCount = pairs.pairCount(PrimitiveKind::EdgeEdge);
        LargeVector<PackedPrimitive> covers(pairs.covers.size());
        for (std::size_t i = 0; i < covers.size(); ++i)
            covers[i] = packedPrimitive(pairs.covers[i]);
        source.covers = {covers.data(), covers.size() * sizeof(PackedPrimitive)};
        source.coverCount = covers.size();
        cuda::DeviceTree* tree = cuda::buildDeviceTree(m_context, source, problem);
        return tree ? std::make_unique<CudaDeviceTree>(tree) : nullptr;
    }

    // A host tree is copied when the first batch that should go to the device comes; a device
    // tree is bound as it is.
    void bind(const EntryTree& tree) override
    {
        if (&tree == m_tree)
            return;  // the next chunk of the same entry: still bound, or still answered on the CPU
        m_tree = &tree;
        m_bound = false;
        m_failed = false;
        m_cpuRays = 0;
        const auto* device = static_cast<const CudaDeviceTree*>(tree.deviceTree());
        if (device && m_context) {
            cuda::bindDeviceTree(m_context, device->tree());
            m_bound = true;
        }
    }
    void cast(const RayPlan& plan, RayAnswers& answers) override
    {
        const double rays = double(plan.size()) + double(plan.coneSampleCount());
        if (!m_bound && !m_failed && m_cpuBeforeCopying && (m_cpuRays + rays) * kBytesPerCpuRay < treeBytes()) {
            m_cpuRays += rays;  // ski rental: the CPU until its rays would have paid for the copy
            ++m_batchesBeforeCopying;
            castOnCpu(m_tree->hostTree(), plan, answers);
            return;
        }
        std::string problem;
        if (!m_bound && !m_failed) {
            const PrimitiveBvh& bvh = m_tree->hostTree();
            m_bound = m_context && cuda::bindBvh(m_context, bvh.nodes().data(), bvh.nodes().size(),
                                                 bvh.primitives().data(), bvh.primitives().size(), problem);
            m_failed = !m_bound;
        }
        answers.rays.resize(plan.size());
        answers.coneWords.assign(plan.cones.size() * plan.coneWords, 0);
        answers.coneCounts = {};
        if (m_bound && cuda::castRays(m_context, plan.queries.data(), plan.size(), answers.rays.data(), problem) &&
            cuda::castCones(m_context, plan.cones.data(), plan.cones.size(), coneShortcuts(plan.shortcuts), plan.coneU,
                            plan.coneV, plan.coneSamples, plan.coneWords, answers.coneWords.data(), answers.coneCounts,
                            problem))
            return;
        note(problem);
        ++m_batchesOnCpu;
        castOnCpu(m_tree->hostTree(), plan, answers);
    }
    GpuTimes times() const override
    {
        GpuTimes t;
        if (m_context) {
            const cuda::RayTimes& r = cuda::rayTimes(m_context);
            t.transferSeconds = r.transferSeconds;
            t.kernelSeconds = r.kernelSeconds;
            t.rays = r.rays;
            t.coneSamples = r.coneSamples;
            t.generationSeconds = r.generationSeconds;
            t.treesBuilt = r.treesBuilt;
            t.primitivesBuilt = r.primitivesBuilt;
        }
        t.batchesOnCpu = m_batchesOnCpu;
        t.batchesBeforeCopying = m_batchesBeforeCopying;
        return t;
    }
    std::string problem() const override { return m_problem; }

private:
    void note(const std::string& problem)
    {
        if (m_problem.empty())
            m_problem = problem;
    }

    double treeBytes() const
    {
        const PrimitiveBvh& bvh = m_tree->hostTree();
        return double(bvh.nodes().size() * sizeof(PrimitiveBvhNode) +
                      bvh.primitives().size() * sizeof(PackedPrimitive));
    }

    bool m_cpuBeforeCopying;
    cuda::RayContext* m_context = nullptr;
    const EntryTree* m_tree = nullptr;
    bool m_bound = false;   // the tree is on the device
    bool m_failed = false;  // copying it failed: every batch goes to the CPU
    double m_cpuRays = 0;   // rays and cone samples of the tree answered on the CPU so far
    std::size_t m_batchesOnCpu = 0, m_batchesBeforeCopying = 0;
    std::string m_problem;
};
#endif

}  // namespace

std::unique_ptr<DeviceTree> RayExecutor::buildTree(const PreparedGeometry&, const PreparedGeometry&,
                                                   const EntryFeaturePairs&, std::string& problem)
{
    problem = "trees are built on the host";
    return nullptr;
}

GpuTimes& GpuTimes::operator+=(const GpuTimes& o)
{
    transferSeconds += o.transferSeconds;
    kernelSeconds += o.kernelSeconds;
    rays += o.rays;
    coneSamples += o.coneSamples;
    batchesOnCpu += o.batchesOnCpu;
    batchesBeforeCopying += o.batchesBeforeCopying;
    generationSeconds += o.generationSeconds;
    treesBuilt += o.treesBuilt;
    primitivesBuilt += o.primitivesBuilt;
    return *this;
}

std::unique_ptr<RayExecutor> makeRayExecutor(Backend backend, bool cpuBeforeCopying)
{
#ifdef UNBOLT_HAVE_CUDA
    if (backend == Backend::Cuda)
        return std::make_unique<CudaRayExecutor>(cpuBeforeCopying);
#else
    (void)backend;
    (void)cpuBeforeCopying;
#endif
    return std::make_unique<CpuRayExecutor>();
}

std::unique_ptr<RayExecutor> RayExecutorPool::take()
{
    {
        std::lock_guard lock(m_mutex);
        if (!m_idle.empty()) {
            std::unique_ptr<RayExecutor> executor = std::move(m_idle.back());
            m_idle.pop_back();
            return executor;
        }
    }
    return makeRayExecutor(m_backend, m_cpuBeforeCopying);
}

void RayExecutorPool::give(std::unique_ptr<RayExecutor> executor)
{
    std::lock_guard lock(m_mutex);
    m_idle.push_back(std::move(executor));
}

GpuTimes RayExecutorPool::times() const
{
    std::lock_guard lock(m_mutex);
    GpuTimes total;
    for (const auto& executor : m_idle)
        total += executor->times();
    return total;
}

std::string RayExecutorPool::problem() const
{
    std::lock_guard lock(m_mutex);
    for (const auto& executor : m_idle)
        if (!executor->problem().empty())
            return executor->problem();
    return {};
}

}  // namespace unbolt::gpu
