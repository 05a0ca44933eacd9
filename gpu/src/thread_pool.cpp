// The std::thread pool (see thread_pool.h).
#include "unbolt/gpu/thread_pool.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <system_error>

namespace unbolt::gpu {

struct detail::ChunkJob {
    std::size_t count = 0;
    std::size_t grain = 1;
    const std::function<void(std::size_t, std::size_t)>* body = nullptr;
    TaskControl* control = nullptr;
    std::atomic<std::size_t> next{0};
    std::atomic<bool> failed{false};
    std::exception_ptr error;
    std::mutex errorMutex;
};

namespace {

thread_local bool t_insideParallelFor = false;

// Claims and runs the job's chunks until none is left, a chunk threw or the job is cancelled;
// a nested parallelFor inside a chunk runs inline.
void runChunks(detail::ChunkJob& job)
{
    const bool wasInside = t_insideParallelFor;
    t_insideParallelFor = true;
    while (!job.failed.load(std::memory_order_relaxed)) {
        if (job.control && job.control->cancelled())
            break;
        const std::size_t begin = job.next.fetch_add(job.grain);
        if (begin >= job.count)
            break;
        const std::size_t end = std::min(job.count, begin + job.grain);
        try {
            (*job.body)(begin, end);
        } catch (...) {
            std::lock_guard lock(job.errorMutex);
            if (!job.error)
                job.error = std::current_exception();
            job.failed = true;
        }
    }
    t_insideParallelFor = wasInside;
}

}  // namespace

ThreadPool::ThreadPool(unsigned threads)
{
    if (threads == 0)
        threads = std::max(1u, std::thread::hardware_concurrency());
    for (unsigned i = 1; i < threads; ++i)
        m_workers.emplace_back([this] { workerLoop(); });
}

ThreadPool::~ThreadPool()
{
    {
        std::lock_guard lock(m_mutex);
        m_stopping = true;
    }
    m_wake.notify_all();
    for (std::thread& worker : m_workers)
        worker.join();
}

ThreadPool& ThreadPool::shared()
{
    static ThreadPool pool;
    return pool;
}

void ThreadPool::workerLoop()
{
    std::size_t seen = 0;
    for (;;) {
        detail::ChunkJob* job = nullptr;
        {
            std::unique_lock lock(m_mutex);
            m_wake.wait(lock, [&] { return m_stopping || (m_job && m_generation != seen); });
            if (m_stopping)
                return;
            seen = m_generation;
            job = m_job;
            ++m_busy;
        }
        runChunks(*job);
        {
            std::lock_guard lock(m_mutex);
            --m_busy;
        }
        m_done.notify_all();
    }
}

void ThreadPool::parallelFor(std::size_t count, const std::function<void(std::size_t, std::size_t)>& body,
                             std::size_t grain, TaskControl* control)
{
    if (count == 0)
        return;
    grain = std::max<std::size_t>(grain, 1);
    detail::ChunkJob job;
    job.count = count;
    job.grain = grain;
    job.body = &body;
    job.control = control;
    // Nested calls, single chunks and single-threaded pools run on the calling thread.
    if (t_insideParallelFor || m_workers.empty() || count <= grain) {
        runChunks(job);
    } else {
        std::lock_guard call(m_callMutex);
        {
            std::lock_guard lock(m_mutex);
            m_job = &job;
            ++m_generation;
        }
        m_wake.notify_all();
        runChunks(job);
        std::unique_lock lock(m_mutex);
        m_job = nullptr;
        m_done.wait(lock, [&] { return m_busy == 0; });
    }
    if (job.error)
        std::rethrow_exception(job.error);
    if (control)
        control->throwIfCancelled();
}

void forEachChunkOnOwnThreads(std::size_t count, std::size_t grain, unsigned threads,
                              const std::function<void(std::size_t, std::size_t)>& body)
{
    detail::ChunkJob job;
    job.count = count;
    job.grain = std::max<std::size_t>(grain, 1);
    job.body = &body;
    const std::size_t chunks = (count + job.grain - 1) / job.grain;
    std::vector<std::thread> helpers;
    const std::size_t helperCount = chunks > 1 ? std::min<std::size_t>(threads, chunks) - 1 : 0;
    try {
        for (std::size_t i = 0; i < helperCount; ++i)
            helpers.emplace_back([&job] { runChunks(job); });
    } catch (const std::system_error&) {
        // No more threads to be had: the ones started and this one do the chunks.
    }
    runChunks(job);
    for (std::thread& helper : helpers)
        helper.join();
    if (job.error)
        std::rethrow_exception(job.error);
}

}  // namespace unbolt::gpu
