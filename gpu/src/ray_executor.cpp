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
class CudaRayExecutor : public RayExecutor {
public:
    CudaRayExecutor() { m_context = cuda::createRayContext(m_problem); }
    ~CudaRayExecutor() override { cuda::destroyRayContext(m_context); }

    void bind(const PrimitiveBvh& bvh) override
    {
        if (&bvh == m_bvh && m_bound)
            return;  // still on the device from the last chunk of the same entry
        m_bvh = &bvh;
        std::string problem;
        m_bound = m_context && cuda::bindBvh(m_context, bvh.nodes().data(), bvh.nodes().size(), bvh.primitives().data(),
                                             bvh.primitives().size(), problem);
        note(problem);
    }
    void cast(const RayPlan& plan, RayAnswers& answers) override
    {
        answers.rays.resize(plan.size());
        answers.coneWords.assign(plan.cones.size() * plan.coneWords, 0);
        answers.coneCounts = {};
        std::string problem;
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
        return t;
    }
    std::string problem() const override { return m_problem; }

private:
    void note(const std::string& problem)
    {
        if (m_problem.empty())
            m_problem = problem;
    }

    cuda::RayContext* m_context = nullptr;
    const PrimitiveBvh* m_bvh = nullptr;
    bool m_bound = false;
    std::size_t m_batchesOnCpu = 0;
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
    return *this;
}

std::unique_ptr<RayExecutor> makeRayExecutor(Backend backend)
{
#ifdef UNBOLT_HAVE_CUDA
    if (backend == Backend::Cuda)
        return std::make_unique<CudaRayExecutor>();
#else
    (void)backend;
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
    return makeRayExecutor(m_backend);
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
