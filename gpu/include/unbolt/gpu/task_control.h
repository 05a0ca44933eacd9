// Progress reporting and cancellation shared by every long stage of the blocking engine.
#pragma once

#include <atomic>
#include <functional>
#include <mutex>
#include <stdexcept>
#include <string>
#include <string_view>

namespace unbolt::gpu {

// Thrown out of a stage whose TaskControl was cancelled.
class Cancelled : public std::runtime_error {
public:
    Cancelled() : std::runtime_error("cancelled") {}
};

// Owned by the caller, shared with a running stage. report() may be called from any thread;
// the callback is serialized and should be quick.
class TaskControl {
public:
    using ProgressCallback = std::function<void(double fraction, std::string_view stage)>;

    void setProgressCallback(ProgressCallback callback) { m_callback = std::move(callback); }
    void requestCancel() { m_cancelled.store(true, std::memory_order_relaxed); }
    bool cancelled() const { return m_cancelled.load(std::memory_order_relaxed); }
    void throwIfCancelled() const
    {
        if (cancelled())
            throw Cancelled();
    }
    void report(double fraction, std::string_view stage)
    {
        if (!m_callback)
            return;
        std::lock_guard lock(m_mutex);
        m_callback(fraction, stage);
    }

private:
    ProgressCallback m_callback;
    std::atomic<bool> m_cancelled{false};
    std::mutex m_mutex;
};

}  // namespace unbolt::gpu
