// A plan running off the caller's thread (DESIGN.md §5): started at construction on a
// std::thread (the model stays free of widgets; the GUI forwards the callbacks as queued
// signals), cancellable, with progress. For a re-plan after an edit, cancel the running job
// and start a new one with the same PlanCache: one job per cache at a time.
#pragma once

#include "unbolt/model/planner.h"

#include <atomic>
#include <exception>
#include <functional>
#include <thread>

namespace unbolt::model {

class PlanJob {
public:
    using ProgressCallback = gpu::TaskControl::ProgressCallback;  // on the worker thread
    using FinishedCallback = std::function<void()>;               // on the worker thread, result ready

    // `planner` (with what it refers to) and `options.cache` must outlive the job.
    PlanJob(const Planner& planner, PlanConstraints constraints, PlanOptions options = {},
            ProgressCallback progress = {}, FinishedCallback finished = {});
    ~PlanJob();  // cancels and waits
    PlanJob(const PlanJob&) = delete;
    PlanJob& operator=(const PlanJob&) = delete;

    void cancel() { m_control.requestCancel(); }
    bool isFinished() const { return m_finished.load(std::memory_order_acquire); }
    double progress() const { return m_progress.load(std::memory_order_relaxed); }
    // Waits for the end; returns the result or throws what plan() threw (gpu::Cancelled after
    // cancel(), PlanConstraintError for constraints that do not fit). Call it once.
    PlanResult wait();

private:
    gpu::TaskControl m_control;
    std::atomic<bool> m_finished{false};
    std::atomic<double> m_progress{0};
    PlanResult m_result;
    std::exception_ptr m_error;
    std::thread m_thread;  // last: starts once everything above exists
};

}  // namespace unbolt::model
