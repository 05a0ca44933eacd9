// PlanJob (see plan_job.h).
#include "unbolt/model/plan_job.h"

namespace unbolt::model {

PlanJob::PlanJob(const Planner& planner, PlanConstraints constraints, PlanOptions options, ProgressCallback progress,
                 FinishedCallback finished)
{
    m_control.setProgressCallback([this, progress = std::move(progress)](double fraction, std::string_view stage) {
        m_progress.store(fraction, std::memory_order_relaxed);
        if (progress)
            progress(fraction, stage);
    });
    m_thread =
        std::thread([this, &planner, constraints = std::move(constraints), options, finished = std::move(finished)] {
            try {
                m_result = planner.plan(constraints, &m_control, options);
                m_progress.store(1.0, std::memory_order_relaxed);
            } catch (...) {
                m_error = std::current_exception();
            }
            m_finished.store(true, std::memory_order_release);
            if (finished)
                finished();
        });
}

PlanJob::~PlanJob()
{
    cancel();
    if (m_thread.joinable())
        m_thread.join();
}

PlanResult PlanJob::wait()
{
    if (m_thread.joinable())
        m_thread.join();
    if (m_error)
        std::rethrow_exception(m_error);
    return std::move(m_result);
}

}  // namespace unbolt::model
