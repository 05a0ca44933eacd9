// Preprocessing (DESIGN.md §2–§4) off the GUI thread in a modal dialog: the stage, progress,
// the time spent and an estimate of the time left, and Cancel. The dialog runs its own event
// loop while the engine works on a worker thread, so the window repaints and timers fire.
#pragma once

#include "unbolt/model/project_data.h"

#include <QDialog>
#include <QElapsedTimer>

#include <memory>
#include <optional>

class QLabel;
class QProgressBar;
class QPushButton;
class QTimer;
template <typename T>
class QFutureWatcher;

namespace unbolt::app {

class PreprocessDialog : public QDialog {
    Q_OBJECT
public:
    PreprocessDialog(const model::Assembly& assembly, const model::PreprocessingSettings& settings,
                     QWidget* parent = nullptr);
    ~PreprocessDialog() override;  // cancels a running preprocessing and waits for it

    // Shows the dialog until preprocessing ends: its result, or nullopt when it was cancelled
    // or failed (then error() says why; empty when cancelled).
    std::optional<model::BlockingData> run();
    QString error() const { return m_error; }

protected:
    void reject() override;  // Esc and the close button cancel, as the Cancel button does

private:
    struct Work;
    void updateProgress();
    void finished();

    std::shared_ptr<Work> m_work;  // shared with the worker thread
    QFutureWatcher<void>* m_watcher = nullptr;
    QLabel* m_stage = nullptr;
    QLabel* m_time = nullptr;
    QProgressBar* m_bar = nullptr;
    QPushButton* m_cancel = nullptr;
    QTimer* m_ticker = nullptr;
    QElapsedTimer m_clock;
    std::optional<model::BlockingData> m_result;
    QString m_error;
};

}  // namespace unbolt::app
