// Background re-planning after every edit (see auto_planner.h).
#include "auto_planner.h"

#include "unbolt/model/plan_job.h"
#include "unbolt/model/planning_context.h"

#include <atomic>
#include <chrono>

namespace unbolt::app {

// What the planner reads while it runs, owned here rather than borrowed from the project: an
// undo may swap the project's blocking data on the GUI thread while a plan runs.
struct AutoPlanner::Inputs {
    explicit Inputs(const model::ProjectData& data)
        : blocking(*data.blocking), global(data.assembly, blocking),
          local(model::localUnitMotions(blocking, data.assembly.up)), planner(global.planner())
    {
    }
    model::BlockingData blocking;
    model::PlanningContext global;  // fused groups get their own samples on demand
    std::unique_ptr<model::LocalUnitMotions> local;
    const model::Planner& planner;
    model::PlanCache cache;
    // Set on the worker when a plan finishes; read on the GUI thread after PlanJob::wait().
    std::atomic<double> lastSeconds{0};
};

AutoPlanner::AutoPlanner(model::Project* project, QObject* parent) : QObject(parent), m_project(project)
{
    m_debounce.setSingleShot(true);
    m_debounce.setInterval(100);
    connect(&m_debounce, &QTimer::timeout, this, &AutoPlanner::start);
    connect(project, &model::Project::changed, this, &AutoPlanner::projectChanged);
}

AutoPlanner::~AutoPlanner()
{
    stopJobs();
}

bool AutoPlanner::isPlanning() const
{
    return m_debounce.isActive() || m_job;
}

void AutoPlanner::projectChanged(const model::ProjectChange& change)
{
    using namespace model;
    const ProjectChanges input = ModelChanged | PartitionsChanged | ConstraintsChanged | TargetsChanged |
                                 PlanningSettingsChanged | BlockingChanged;
    if (!(change.what & input))
        return;
    const bool wasPlanning = isPlanning();
    stopJobs();
    m_debounce.start();
    if (!wasPlanning)
        emit planningStarted();  // after the debounce started, so isPlanning() says so
}

void AutoPlanner::stopJobs()
{
    // Each job's destructor cancels and waits: one plan per cache (and per motions) at a time.
    ++m_generation;
    m_statisticsJob.reset();
    m_job.reset();
}

void AutoPlanner::start()
{
    const model::ProjectData& data = m_project->data();
    if (!data.blocking) {
        m_inputs.reset();
        m_inputsRevision.clear();
        install(std::nullopt);
        return;
    }
    if (!m_inputs || m_inputsRevision != data.blockingRevision) {
        m_inputs = std::make_shared<Inputs>(data);
        m_inputsRevision = data.blockingRevision;
    }
    model::PlanOptions options;
    options.cache = &m_inputs->cache;
    const std::uint64_t generation = ++m_generation;
    const auto started = std::chrono::steady_clock::now();
    Inputs* inputs = m_inputs.get();
    m_job = std::make_unique<model::PlanJob>(
        inputs->planner, data.planConstraints(), options, model::PlanJob::ProgressCallback{},
        [this, inputs, started, generation] {
            inputs->lastSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
            QMetaObject::invokeMethod(
                this, [this, generation] { jobFinished(generation); }, Qt::QueuedConnection);
        });
}

void AutoPlanner::jobFinished(std::uint64_t generation)
{
    if (generation != m_generation || !m_job)
        return;  // a newer edit cancelled it
    std::unique_ptr<model::PlanJob> job = std::move(m_job);
    try {
        model::PlanResult result = job->wait();
        m_lastPlanMilliseconds = m_inputs->lastSeconds * 1e3;
        m_lastError.clear();
        install(std::move(result));
    } catch (const gpu::Cancelled&) {
        return;
    } catch (const std::exception& error) {
        m_lastError = QString::fromUtf8(error.what());
        install(std::nullopt);
        emit planFailed(m_lastError);
        return;
    }
    // The interference columns: one uncached plan comparing with local blocking, after the
    // plan the user waits for (the motions answer one plan at a time).
    const std::uint64_t statisticsGeneration = m_generation;
    m_statisticsJob = std::make_unique<model::PlanJob>(
        m_inputs->planner, m_project->data().planConstraints(), model::tableStatisticsOptions(*m_inputs->local),
        model::PlanJob::ProgressCallback{}, [this, statisticsGeneration] {
            QMetaObject::invokeMethod(
                this, [this, statisticsGeneration] { statisticsFinished(statisticsGeneration); }, Qt::QueuedConnection);
        });
}

void AutoPlanner::statisticsFinished(std::uint64_t generation)
{
    if (generation != m_generation || !m_statisticsJob)
        return;
    std::unique_ptr<model::PlanJob> job = std::move(m_statisticsJob);
    try {
        const model::PlanResult result = job->wait();
        model::InterferenceStatistics s;
        s.global = result.statistics.locallyFreeGloballyBlocked.size();
        s.dual = result.statistics.neededDual.size();
        s.planSeconds = m_lastPlanMilliseconds * 1e-3;
        s.steps = result.steps.size();
        s.stuck = result.stuck.size();
        m_interference = s;
        emit interferenceChanged();
    } catch (const std::exception&) {
        // Cancelled, or the constraints no longer fit: the columns stay as they were.
    }
}

void AutoPlanner::install(std::optional<model::PlanResult> sequence)
{
    if (sequence || m_project->data().sequence)
        m_project->installComputedSequence(std::move(sequence));
    if (!m_project->data().blocking && m_interference) {
        m_interference.reset();
        emit interferenceChanged();
    }
    emit planned();
}

void AutoPlanner::settle()
{
    if (m_debounce.isActive()) {
        m_debounce.stop();
        start();
    }
    if (m_job) {
        // Installs now what the queued call would install later (it is then ignored);
        // PlanJob::wait() joins the worker.
        jobFinished(m_generation);
    }
}

}  // namespace unbolt::app
