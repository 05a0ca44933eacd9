// A fixed pool of std::thread workers with a parallel-for over index ranges (no TBB: gpu/
// builds with the standard library alone).
#pragma once

#include "unbolt/gpu/task_control.h"

#include <condition_variable>
#include <cstddef>
#include <functional>
#include <optional>
#include <string_view>
#include <thread>
#include <vector>

namespace unbolt::gpu {

namespace detail {
struct ChunkJob;  // chunks claimed by the threads that run them
}

// The cores this process may use: the hardware threads, fewer where the CPU affinity mask or a
// cgroup CPU quota (a container's `--cpus`) allows fewer. A pool with more threads than its quota
// is throttled in bursts, which stalls every chunk in flight.
unsigned usableCores();

// The whole cores a cgroup quota allows, rounded up, from a cgroup v2 `cpu.max` line ("quota
// period", or "max period" for none); nothing for no quota or a line it cannot read.
std::optional<unsigned> coresAllowedByQuota(std::string_view cpuMax);

class ThreadPool {
public:
    // threads = 0: one per usable core (usableCores()).
    explicit ThreadPool(unsigned threads = 0);
    ~ThreadPool();
    ThreadPool(const ThreadPool&) = delete;
    ThreadPool& operator=(const ThreadPool&) = delete;

    unsigned size() const { return unsigned(m_workers.size()) + 1; }

    // Calls body(begin, end) on disjoint chunks covering [0, count), on the workers and the
    // calling thread, and returns when all are done. The first exception thrown by a chunk is
    // rethrown here; remaining chunks are skipped, as they are once `control` is cancelled
    // (then Cancelled is thrown).
    void parallelFor(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body,
                     std::size_t grain = 1, TaskControl* control = nullptr);

    // The process-wide pool (usable cores), created on first use.
    static ThreadPool& shared();

private:
    void workerLoop();

    std::vector<std::thread> m_workers;
    std::mutex m_mutex;
    std::condition_variable m_wake;
    std::condition_variable m_done;
    detail::ChunkJob* m_job = nullptr;
    std::size_t m_generation = 0;
    std::size_t m_busy = 0;
    bool m_stopping = false;
    std::mutex m_callMutex;  // one parallelFor at a time; nested calls run inline
};

// body(begin, end) on the chunks [i·grain, min(count, (i + 1)·grain)), on the calling thread and
// on up to threads − 1 threads started for this call: for big pieces of work inside a pool's
// chunk, where a nested parallelFor runs inline, the operating system shares the cores out among
// such callers. The chunks depend on `grain` alone, so a caller that keeps its results by chunk
// gets the same results with any number of threads. The first exception a chunk throws is
// rethrown once every thread is done (the chunks not yet started are skipped).
void forEachChunkOnOwnThreads(std::size_t count, std::size_t grain, unsigned threads,
                              const std::function<void(std::size_t, std::size_t)>& body);

}  // namespace unbolt::gpu
