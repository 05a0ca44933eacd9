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
    void bind(const PrimitiveBvh& bvh) override { m_bvh = &bvh; }
    void cast(const RayPlan& plan, RayAnswers& answers) override { castOnCpu(*m_bvh, plan, answers); }

private:
    const PrimitiveBvh* m_bvh = nullptr;
};

#ifdef UNBOLT_HAVE_CUDA
// What a ray or cone sample costs on the CPU, in bytes copied to the device in the same time:
// about 0.8 µs a ray through an entry's tree on one host core, about 4 GB/s a stream for
// pageable copies while every stream copies (H100 and H200 hosts, the engine example).
constexpr double kBytesPerCpuRay = 3200;

class CudaRayExecutor : public RayExecutor {
public:
    explicit CudaRayExecutor(bool cpuBeforeCopying) : m_cpuBeforeCopying(cpuBeforeCopying)
    {
        m_context = cuda::createRayContext(m_problem);
    }
    ~CudaRayExecutor() override { cuda::destroyRayContext(m_context); }

    // The tree is copied when the first batch that should go to the device comes.
    void bind(const PrimitiveBvh& bvh) override
    {
        if (&bvh == m_bvh)
            return;  // the next chunk of the same entry: still bound, or still answered on the CPU
        m_bvh = &bvh;
        m_bound = false;
        m_failed = false;
        m_cpuRays = 0;
    }
    void cast(const RayPlan& plan, RayAnswers& answers) override
    {
        const double rays = double(plan.size()) + double(plan.coneSampleCount());
        if (!m_bound && !m_failed && m_cpuBeforeCopying && (m_cpuRays + rays) * kBytesPerCpuRay < treeBytes()) {
            m_cpuRays += rays;  // ski rental: the CPU until its rays would have paid for the copy
            ++m_batchesBeforeCopying;
            castOnCpu(*m_bvh, plan, answers);
            return;
        }
        std::string problem;
        if (!m_bound && !m_failed) {
            m_bound = m_context && cuda::bindBvh(m_context, m_bvh->nodes().data(), m_bvh->nodes().size(),
                                                 m_bvh->primitives().data(), m_bvh->primitives().size(), problem);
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
        castOnCpu(*m_bvh, plan, answers);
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
        return double(m_bvh->nodes().size() * sizeof(PrimitiveBvhNode) +
                      m_bvh->primitives().size() * sizeof(PackedPrimitive));
    }

    bool m_cpuBeforeCopying;
    cuda::RayContext* m_context = nullptr;
    const PrimitiveBvh* m_bvh = nullptr;
    bool m_bound = false;   // the tree is on the device
    bool m_failed = false;  // copying it failed: every batch goes to the CPU
    double m_cpuRays = 0;   // rays and cone samples of the tree answered on the CPU so far
    std::size_t m_batchesOnCpu = 0, m_batchesBeforeCopying = 0;
    std::string m_problem;
};
#endif

}  // namespace

GpuTimes& GpuTimes::operator+=(const GpuTimes& o)
{
    transferSeconds += o.transferSeconds;
    kernelSeconds += o.kernelSeconds;
    rays += o.rays;
    coneSamples += o.coneSamples;
    batchesOnCpu += o.batchesOnCpu;
    batchesBeforeCopying += o.batchesBeforeCopying;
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
