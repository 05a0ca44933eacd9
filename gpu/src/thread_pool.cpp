// The std::thread pool (see thread_pool.h).
#include "unbolt/gpu/thread_pool.h"

#include <algorithm>
#include <atomic>
#include <charconv>
#include <exception>
#include <fstream>
#include <mutex>
#include <string>
#include <system_error>

#ifdef __linux__
#include <sched.h>
#endif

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

std::optional<unsigned long long> parsedNumber(std::string_view text)
{
    unsigned long long value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (error != std::errc() || end != text.data() + text.size())
        return std::nullopt;
    return value;
}

std::string firstLineOf(const std::string& path)
{
    std::ifstream file(path);
    std::string line;
    std::getline(file, line);
    return line;
}

#ifdef __linux__
// The cgroup v2 quota of this process's own group, else of the root the container sees, else the
// cgroup v1 CFS quota.
std::optional<unsigned> coresAllowedByCgroup()
{
    std::ifstream groups("/proc/self/cgroup");
    for (std::string line; std::getline(groups, line);) {
        if (line.rfind("0::", 0) == 0) {
            if (const auto cores = coresAllowedByQuota(firstLineOf("/sys/fs/cgroup" + line.substr(3) + "/cpu.max")))
                return cores;
        }
    }
    if (const auto cores = coresAllowedByQuota(firstLineOf("/sys/fs/cgroup/cpu.max")))
        return cores;
    const std::string quota = firstLineOf("/sys/fs/cgroup/cpu/cpu.cfs_quota_us");
    const std::string period = firstLineOf("/sys/fs/cgroup/cpu/cpu.cfs_period_us");
    if (quota.empty() || quota[0] == '-')  // -1: no quota
        return std::nullopt;
    return coresAllowedByQuota(quota + " " + period);
}
#endif

}  // namespace

std::optional<unsigned> coresAllowedByQuota(std::string_view cpuMax)
{
    const std::size_t space = cpuMax.find(' ');
    if (space == std::string_view::npos)
        return std::nullopt;
    const auto quota = parsedNumber(cpuMax.substr(0, space));
    const auto period = parsedNumber(cpuMax.substr(space + 1));
    if (!quota || !period || *quota == 0 || *period == 0)
        return std::nullopt;  // "max": no quota
    return unsigned(std::min<unsigned long long>((*quota + *period - 1) / *period, 1u << 16));
}

unsigned usableCores()
{
    static const unsigned cores = [] {
        unsigned count = std::max(1u, std::thread::hardware_concurrency());
#ifdef __linux__
        cpu_set_t mask;
        if (sched_getaffinity(0, sizeof mask, &mask) == 0)
            count = std::min(count, unsigned(std::max(1, CPU_COUNT(&mask))));
        if (const auto quota = coresAllowedByCgroup())
            count = std::min(count, std::max(1u, *quota));
#endif
        return count;
    }();
    return cores;
}

ThreadPool::ThreadPool(unsigned threads)
{
    if (threads == 0)
        threads = usableCores();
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
