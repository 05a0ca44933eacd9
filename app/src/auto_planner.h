// Keeps the project's sequence up to date (DESIGN.md §5): every edit, undo and redo that
// changes the planner's input starts a re-plan in the background after a short debounce; a
// running plan is cancelled and the new one reuses its PlanCache, so a re-plan redoes only
// what the edit changed. The result is installed with Project::installComputedSequence: the
// sequence is derived data, never an undo step of its own (see project.h). After each plan a
// second, uncached plan fills the interference columns of the paper's Table 1.
#pragma once

#include "unbolt/model/project.h"
#include "unbolt/model/project_statistics.h"

#include <QObject>
#include <QTimer>

#include <memory>
#include <optional>

namespace unbolt::model {
class PlanJob;
}

namespace unbolt::app {

class AutoPlanner : public QObject {
    Q_OBJECT
public:
    explicit AutoPlanner(model::Project* project, QObject* parent = nullptr);
    ~AutoPlanner() override;

    void setDebounceInterval(int milliseconds) { m_debounce.setInterval(milliseconds); }
    // A plan is waiting for its debounce or running.
    bool isPlanning() const;
    // Waits for the pending plan (if any) and installs it: before saving, and for the tests.
    void settle();

    // The last plan's wall time; the interference columns once their plan finished.
    double lastPlanMilliseconds() const { return m_lastPlanMilliseconds; }
    const std::optional<model::InterferenceStatistics>& interference() const { return m_interference; }
    QString lastError() const { return m_lastError; }

signals:
    void planningStarted();
    void planned();  // the sequence was installed (or removed: no blocking data)
    void planFailed(const QString& reason);
    void interferenceChanged();

private:
    struct Inputs;
    void projectChanged(const model::ProjectChange& change);
    void start();
    void jobFinished(std::uint64_t generation);
    void statisticsFinished(std::uint64_t generation);
    void stopJobs();
    void install(std::optional<model::PlanResult> sequence);

    model::Project* m_project;
    QTimer m_debounce;
    std::shared_ptr<Inputs> m_inputs;  // for the project's blocking revision
    QString m_inputsRevision;
    std::unique_ptr<model::PlanJob> m_job, m_statisticsJob;
    std::uint64_t m_generation = 0;  // results of older jobs are dropped
    double m_lastPlanMilliseconds = 0;
    std::optional<model::InterferenceStatistics> m_interference;
    QString m_lastError;
};

}  // namespace unbolt::app
