// The thread pool: covers every index once, propagates exceptions, honours cancellation.
#include "unbolt/gpu/thread_pool.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <vector>

namespace unbolt::gpu {
namespace {

TEST(ThreadPool, CoversEveryIndexExactlyOnce)
{
    ThreadPool pool(4);
    std::vector<std::atomic<int>> hits(10007);
    pool.parallelFor(
        hits.size(),
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t i = begin; i < end; ++i)
                ++hits[i];
        },
        13);
    for (const auto& h : hits)
        EXPECT_EQ(h.load(), 1);
}

TEST(ThreadPool, NestedCallsRunInline)
{
    ThreadPool pool(3);
    std::atomic<int> total{0};
    pool.parallelFor(8, [&](std::size_t, std::size_t) {
        pool.parallelFor(5, [&](std::size_t b, std::size_t e) { total += int(e - b); });
    });
    EXPECT_EQ(total.load(), 40);
}

TEST(ThreadPool, OwnThreadsCoverEveryChunkOnceAndRethrow)
{
    for (const unsigned threads : {1u, 3u, 64u}) {
        std::vector<std::atomic<int>> hits(1001);
        std::atomic<int> wrongChunks{0};
        forEachChunkOnOwnThreads(hits.size(), 100, threads, [&](std::size_t begin, std::size_t end) {
            wrongChunks += begin % 100 != 0 || end != std::min<std::size_t>(begin + 100, hits.size()) ? 1 : 0;
            for (std::size_t i = begin; i < end; ++i)
                ++hits[i];
        });
        EXPECT_EQ(wrongChunks.load(), 0) << threads << " threads";
        for (const auto& h : hits)
            EXPECT_EQ(h.load(), 1) << threads << " threads";
    }
    EXPECT_THROW(forEachChunkOnOwnThreads(50, 1, 4,
                                          [](std::size_t begin, std::size_t) {
                                              if (begin == 17)
                                                  throw std::runtime_error("boom");
                                          }),
                 std::runtime_error);
    forEachChunkOnOwnThreads(0, 1, 4, [](std::size_t, std::size_t) { FAIL() << "no chunks"; });
}

TEST(ThreadPool, RethrowsTheFirstException)
{
    ThreadPool pool(4);
    EXPECT_THROW(pool.parallelFor(100,
                                  [](std::size_t begin, std::size_t) {
                                      if (begin == 42)
                                          throw std::runtime_error("boom");
                                  }),
                 std::runtime_error);
    // The pool stays usable.
    std::atomic<int> count{0};
    pool.parallelFor(10, [&](std::size_t b, std::size_t e) { count += int(e - b); });
    EXPECT_EQ(count.load(), 10);
}

TEST(ThreadPool, CancellationStopsAndThrows)
{
    ThreadPool pool(2);
    TaskControl control;
    std::atomic<int> done{0};
    EXPECT_THROW(pool.parallelFor(
                     100000,
                     [&](std::size_t, std::size_t) {
                         if (++done == 10)
                             control.requestCancel();
                     },
                     1, &control),
                 Cancelled);
    EXPECT_LT(done.load(), 100000);
}

TEST(UsableCores, ReadsTheCgroupQuota)
{
    EXPECT_EQ(coresAllowedByQuota("max 100000"), std::nullopt);
    EXPECT_EQ(coresAllowedByQuota("1000000 100000"), 10u);
    EXPECT_EQ(coresAllowedByQuota("150000 100000"), 2u);  // a part of a core counts as one
    EXPECT_EQ(coresAllowedByQuota("50000 100000"), 1u);
    EXPECT_EQ(coresAllowedByQuota(""), std::nullopt);
    EXPECT_EQ(coresAllowedByQuota("12x 100000"), std::nullopt);
    EXPECT_EQ(coresAllowedByQuota("100000 0"), std::nullopt);
    EXPECT_GE(usableCores(), 1u);
    EXPECT_LE(usableCores(), std::max(1u, std::thread::hardware_concurrency()));
    EXPECT_EQ(ThreadPool().size(), usableCores());
}

TEST(TaskControl, ReportsProgress)
{
    TaskControl control;
    double last = -1;
    std::string stage;
    control.setProgressCallback([&](double f, std::string_view s) {
        last = f;
        stage = s;
    });
    control.report(0.5, "catalog");
    EXPECT_EQ(last, 0.5);
    EXPECT_EQ(stage, "catalog");
}

}  // namespace
}  // namespace unbolt::gpu
