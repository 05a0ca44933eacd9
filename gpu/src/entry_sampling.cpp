// The sampling stage of preprocessing (see entry_sampling.h).
#include "entry_sampling.h"

#include "ray_executor.h"

#include "unbolt/gpu/large_buffer.h"
#include "unbolt/gpu/primitive_bvh.h"
#include "unbolt/gpu/thread_pool.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <tuple>

#if __has_include(<unistd.h>)
#include <unistd.h>
#endif

namespace unbolt::gpu {
namespace {

// Rays per batch: whole pairs are planned until a batch holds at least this many (≈ 60 MB of
// queries and answers per worker).
constexpr std::size_t kBatchRays = std::size_t(1) << 20;
// Cone samples per batch: a cone costs a few hundred bytes whatever its sample count, so batches
// of cones are larger (the words of 16M samples are 2 MB).
constexpr std::size_t kBatchConeSamples = std::size_t(1) << 24;
// Pairs per chunk of an entry: enough for several full batches, few enough that a tower of
// identical parts still spreads over every worker.
constexpr std::size_t kPairsPerChunk = 2048;
// An entry of several chunks is built by the first of them while the workers holding the others
// wait for its tree: above this many feature pairs it generates, and builds a tree above this
// many primitives, on threads of its own, onto the cores of those waiting workers (the same
// primitives, and trees that answer the same, as one thread builds).
constexpr double kSharedEntryParallelCandidates = 1e6;
constexpr std::size_t kSharedEntryParallelPrimitives = std::size_t(1) << 16;

double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

using PairList = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

// The broad samples inside the obstacle's silhouette, as coverage rays into broad mask `record`.
void planBroadRays(const Sphere& sphere, const PairFrame& frame, const CubeMapSampler& sampler,
                   std::vector<std::uint32_t>& candidates, std::uint32_t record, RayPlan& plan)
{
    const Eigen::Vector3d offset = sphere.centre - frame.origin;
    const double distance = offset.norm();
    const double radius = sphere.radius * (1 + 1e-9) + 1e-12 * distance;
    if (distance <= radius)
        sampler.samplesInCone(Eigen::Vector3d::UnitX(), 4.0, candidates);  // every sample
    else
        sampler.samplesInCone(frame.toEntry.transpose() * (offset / distance), std::asin(radius / distance) + 1e-9,
                              candidates);
    for (std::uint32_t s : candidates)
        plan.add(frame.origin, frame.toEntry * sampler.direction(s), RayMode::CoverageAny,
                 {RayTarget::Broad, 0, record, s});
}

SampleMask antipodalRemap(const SampleMask& mask, const CubeMapSampler& sampler)
{
    SampleMask out(mask.size());
    for (std::uint32_t s = 0; s < mask.size(); ++s)
        if (mask.test(s))
            out.set(sampler.antipode(s));
    return out;
}

// Entries whose primitives need more memory than this hold a share of a memory budget while
// they are built and sampled: two such entries side by side can exhaust a machine's memory,
// while several fit where there is plenty. Smaller entries are not counted (one per worker
// thread at most is built at a time).
constexpr double kLargeEntryBytes = 512e6;
// What building an entry holds per primitive at its peak: the primitive (128 bytes), its build
// item, Morton key and sorted copy (72), its share of the reserved nodes (56), the packed copy
// the tree keeps (128) and the kept feature pair it came from (8).
constexpr double kBytesPerPrimitive = 400;

// Half the machine's memory (16 GB where it cannot be told).
double halfTheMemory()
{
#ifdef _SC_PHYS_PAGES
    const long pages = sysconf(_SC_PHYS_PAGES), pageSize = sysconf(_SC_PAGE_SIZE);
    if (pages > 0 && pageSize > 0)
        return 0.5 * double(pages) * double(pageSize);
#endif
    return 16e9;
}

// Shares of a budget (bytes of memory, or slots), taken by the thread that builds an entry and
// given back by whichever thread is done with it (so not a mutex); a request bigger than the whole
// budget waits until it has it all. Once a chunk fails or is cancelled the budget is abandoned:
// waiting threads stop waiting, and the stage ends with the first error.
class SharedBudget {
public:
    explicit SharedBudget(double budget) : m_budget(budget) {}

    double size() const { return m_budget; }

    // Waits for `amount` of the budget; a cancelled run stops waiting (the chunks that would have
    // given theirs back are then skipped).
    void take(double amount, const TaskControl* control)
    {
        std::unique_lock lock(m_mutex);
        while (m_taken + amount > m_budget && m_taken > 0 && !m_abandoned) {
            m_free.wait_for(lock, std::chrono::milliseconds(50));
            if (control)
                control->throwIfCancelled();
        }
        if (m_abandoned)
            throw std::runtime_error("sampling was abandoned");
        m_taken += amount;
    }
    void give(double amount)
    {
        update([&] { m_taken -= amount; });
    }
    void abandon()
    {
        update([&] { m_abandoned = true; });
    }

private:
    template <typename Change>
    void update(Change change)
    {
        {
            std::lock_guard lock(m_mutex);
            change();
        }
        m_free.notify_all();
    }

    const double m_budget;
    std::mutex m_mutex;
    std::condition_variable m_free;
    double m_taken = 0;
    bool m_abandoned = false;
};

// What building a tree on the device holds of its memory, per primitive at most (cuda_trees.cu:
// feature pair 8 bytes, box 24, codes and order twice 24, radix node 12, five words a node 20,
// up to 1.5 nodes 84, the primitive 128, and some) and per tree (uploads, sort space).
constexpr double kDeviceBytesPerPrimitive = 320;
constexpr double kDeviceBytesPerTree = 64e6;

// The device memory trees being built and sampled may hold at once: what is left of the
// process's half of the card (cuda_rays.h) once the ray batches of every worker have theirs.
double deviceTreeBudget(Backend backend)
{
    if (backend != Backend::Cuda)
        return 0;
    const double half = 0.5 * double(queryCudaDevice().totalMemory);
    return std::max(0.5 * half, half - 8e9);
}

// The memory an entry of `primitives` holds of `budget` while it is built and sampled (none for
// a small entry).
double memoryShare(std::size_t primitives, const SharedBudget& budget)
{
    const double bytes = double(primitives) * kBytesPerPrimitive;
    return bytes > kLargeEntryBytes ? std::min(budget.size(), bytes) : 0.0;
}

// One catalog entry while its chunks are sampled: its tree on the host, or on the device with
// the feature pairs it was built from (for a host copy, should a batch need one after all).
struct EntryWork : EntryTree {
    std::once_flag built;
    double memoryShare = 0;        // of Stage::largeEntries, held until its last chunk is done
    double deviceMemoryShare = 0;  // of Stage::deviceTrees, likewise
    std::optional<PrimitiveBvh> bvh;
    std::unique_ptr<DeviceTree> device;
    std::optional<EntryFeaturePairs> pairs;  // while `device` has no host copy
    const PreparedGeometry* a = nullptr;
    const PreparedGeometry* b = nullptr;
    PrimitiveOptions options;
    mutable std::once_flag hostBuilt;
    mutable std::optional<PrimitiveBvh> hostCopy;
    RayShortcuts shortcuts;
    std::optional<EntryCounts> counts;  // what generation kept
    double generationSeconds = 0;       // with the wait for memory
    double memoryWaitSeconds = 0;
    std::atomic<std::size_t> chunksLeft{0};

    const PrimitiveBvh& hostTree() const override
    {
        if (bvh)
            return *bvh;
        std::call_once(hostBuilt, [&] {
            hostCopy.emplace(assemblePrimitives(*a, *b, *pairs, options).primitives, BvhBuild::Morton);
        });
        return *hostCopy;
    }
    const DeviceTree* deviceTree() const override { return device.get(); }
    void release()
    {
        bvh.reset();
        device.reset();
        hostCopy.reset();
        pairs.reset();
    }
};

struct PairChunk {
    std::uint32_t entry;
    std::size_t begin, end;  // into the entry's pair list
};

// Everything chunks share: the inputs, the entries and the results they merge.
struct Stage {
    Stage(const SamplingInputs& inputs, const TaskControl* task, std::size_t entryCount, Backend backend,
          BlockingStore& results, PreprocessStatistics& statistics)
        : in(inputs), control(task), sampler(results.broadSampler()),
          entries(std::make_unique<EntryWork[]>(entryCount)), executors(backend, inputs.settings.cpuBeforeCopying),
          deviceTrees(deviceTreeBudget(backend)), store(results), stats(statistics)
    {
    }

    void noteTreeRefused(const std::string& problem)
    {
        std::lock_guard lock(merge);
        ++treesRefused;
        if (treeProblem.empty())
            treeProblem = problem;
    }

    const SamplingInputs& in;
    const TaskControl* control;
    const CubeMapSampler& sampler;
    std::unique_ptr<EntryWork[]> entries;
    RayExecutorPool executors;
    SharedBudget largeEntries{in.settings.memoryBudget ? *in.settings.memoryBudget : halfTheMemory()};
    SharedBudget bigGenerations{double(in.settings.bigEntriesAtOnce)};
    SharedBudget deviceTrees;
    std::mutex merge;
    BlockingStore& store;
    PreprocessStatistics& stats;
    std::size_t treesRefused = 0;  // by the device, built on the host instead
    std::string treeProblem;
};

// The pairs of one chunk: planned into batches of rays, cast, applied and merged.
class ChunkSampler {
public:
    ChunkSampler(Stage& stage, const PairChunk& chunk)
        : m_stage(stage), m_in(stage.in), m_entry(m_in.catalog.entries()[chunk.entry]),
          m_work(stage.entries[chunk.entry]), m_ga(m_in.geometries[m_entry.geometryA]),
          m_gb(m_in.geometries[m_entry.geometryB]), m_sphere(obstacleSphere(m_ga, m_gb, m_entry.relativeRotation))
    {
    }

    void run(const PairList& pairs, const PairChunk& chunk)
    {
        const auto start = std::chrono::steady_clock::now();
        m_pairCount = pairs.size();
        double generationSeconds = 0;
        for (std::size_t i = chunk.begin; i < chunk.end; ++i)
            if (samplePair(pairs[i].first, pairs[i].second, generationSeconds) &&
                (m_plan.size() + m_plan.blocked.size() >= kBatchRays || m_plan.coneSampleCount() >= kBatchConeSamples))
                flush();
        if (m_executor) {
            flush();
            m_stage.executors.give(std::move(m_executor));
        }
        merge(secondsSince(start) - generationSeconds, generationSeconds);
    }

private:
    struct BroadPair {
        std::uint32_t lower, higher;
        bool remap;
    };
    struct MotionPair {
        std::uint32_t moving, blocker;
        bool overlap;
    };

    // Plans the rays of one pair; false when no sample of any kind lies in its silhouette.
    bool samplePair(std::uint32_t lower, std::uint32_t higher, double& generationSeconds)
    {
        const CubeMapSampler& sampler = m_stage.sampler;
        const bool entryMovesHigher = m_in.catalog.constellationOf(lower, higher).reversed;
        const std::uint32_t moving = entryMovesHigher ? higher : lower;
        const std::uint32_t fixed = entryMovesHigher ? lower : higher;
        const PairFrame frame = pairFrame(m_in.scene, moving, fixed);
        const PairFrame reverse = pairFrame(m_in.scene, moving, fixed, true);
        bool broadCandidates = false;
        if (sampler.sampleCount() > 0) {
            const Eigen::Vector3d offset = m_sphere.centre - frame.origin;
            const double distance = offset.norm();
            const double radius = m_sphere.radius * (1 + 1e-9);
            broadCandidates = distance <= radius;
            if (!broadCandidates) {
                sampler.samplesInCone(frame.toEntry.transpose() * (offset / distance),
                                      std::asin(radius / distance) + 1e-9, m_candidates);
                broadCandidates = !m_candidates.empty();
            }
        }
        const bool forwardCandidates = motionCandidates(m_sphere, frame, m_in.layout, m_in.axes[moving]);
        const bool reverseCandidates = motionCandidates(m_sphere, reverse, m_in.layout, m_in.axes[fixed]);
        if (!broadCandidates && !forwardCandidates && !reverseCandidates)
            return false;
        if (!m_executor)
            prepare(generationSeconds);
        ++m_sampledPairs;
        if (broadCandidates) {
            m_broadMasks.emplace_back(sampler.sampleCount());
            m_broadPairs.push_back({lower, higher, entryMovesHigher});
            planBroadRays(m_sphere, frame, sampler, m_candidates, std::uint32_t(m_broadMasks.size() - 1), m_plan);
        }
        const bool overlap =
            std::binary_search(m_in.overlapping.begin(), m_in.overlapping.end(), std::make_pair(lower, higher));
        for (const bool forward : {true, false}) {
            if (!(forward ? forwardCandidates : reverseCandidates) && !overlap)
                continue;
            const std::uint32_t a = forward ? moving : fixed, b = forward ? fixed : moving;
            m_motionMasks.emplace_back(m_in.layout);
            m_motionPairs.push_back({a, b, overlap});
            planMotionRays(&m_sphere, forward ? frame : reverse, m_in.layout, m_in.axes[a],
                           std::uint32_t(m_motionMasks.size() - 1), m_plan);
        }
        return true;
    }

    // Morton order for an entry whose primitives outnumber kPrimitivesPerRay times the rays its
    // pairs could cast at most (every broad sample, both orders' cones and dual midpoints): its
    // tree costs more to build than its rays to answer. Far fewer rays are cast than could be
    // (silhouettes), hence a quarter: at 4 the engine spent a fifth more CPU time, while the
    // studs tower and the defaults tower, whose rays dominate, kept theirs (at 0 studs lost 3 %).
    BvhBuild treeFor(std::size_t primitives, std::size_t pairs) const
    {
        constexpr double kPrimitivesPerRay = 0.25;
        const MotionLayout& layout = m_in.layout;
        const double raysPerPair = double(m_stage.sampler.sampleCount()) +
                                   2.0 * (6.0 * double(layout.cone.sampleCount()) + double(layout.dualSampleCount()));
        return double(primitives) > kPrimitivesPerRay * raysPerPair * double(pairs) ? BvhBuild::Morton
                                                                                    : BvhBuild::SurfaceArea;
    }

    // The entry's tree (built here if no chunk has yet) and an executor bound to it.
    void prepare(double& generationSeconds)
    {
        m_executor = m_stage.executors.take();
        EntryWork& work = m_work;
        std::call_once(work.built, [&] {
            const auto start = std::chrono::steady_clock::now();
            build(work);
            work.generationSeconds = secondsSince(start);
            generationSeconds += work.generationSeconds;
        });
        m_executor->bind(work);
        if (m_in.settings.solidCores)
            m_plan.shortcuts = &work.shortcuts;
    }

    // Chunks are taken in order, an entry's together, so every chunk of an entry holding a share
    // of a budget is already on a worker that needs nothing more: the waits always end.
    void build(EntryWork& work)
    {
        // The memory share is taken once generation knows how many primitives it will build.
        const auto takeShare = [&](std::size_t bound) {
            const double share = memoryShare(bound, m_stage.largeEntries);
            if (share > 0) {
                const auto waitStart = std::chrono::steady_clock::now();
                m_stage.largeEntries.take(share, m_stage.control);
                work.memoryShare = share;
                work.memoryWaitSeconds += secondsSince(waitStart);
            }
        };
        // Entries that generate on threads of their own take a slot while they do: the cores go
        // to the few biggest first (they come first), and none trails at the end the way it does
        // sharing the cores with every other big entry in flight.
        const bool big = m_in.settings.bigEntriesAtOnce > 0 && generatesOnThreads(m_ga, m_gb, m_in.settings.primitives);
        if (big)
            m_stage.bigGenerations.take(1, m_stage.control);
        const bool othersWait = m_pairCount > kPairsPerChunk;
        PrimitiveOptions options = m_in.settings.primitives;
        if (othersWait)
            options.parallelCandidates = std::min(options.parallelCandidates, kSharedEntryParallelCandidates);
        const std::size_t parallelAbove = othersWait ? kSharedEntryParallelPrimitives : PrimitiveBvh::kParallelAbove;
        try {
            std::optional<EntryFeaturePairs> pairs = findFeaturePairs(m_ga, m_gb, m_entry.relativeRotation, options);
            if (!pairs) {
                EntryPrimitives primitives =
                    generatePrimitives(m_ga, m_gb, m_entry.relativeRotation, options, takeShare);
                work.counts = primitives;
                const BvhBuild tree = treeFor(primitives.primitives.size(), m_pairCount);
                work.bvh.emplace(std::move(primitives.primitives), tree, parallelAbove);
            } else {
                work.counts = *pairs;
                const BvhBuild tree = treeFor(pairs->size(), m_pairCount);
                if (!(tree == BvhBuild::Morton && pairs->size() >= m_in.settings.deviceTreesAbove &&
                      buildOnDevice(work, *pairs, options))) {
                    takeShare(pairs->size());
                    work.bvh.emplace(assemblePrimitives(m_ga, m_gb, std::move(*pairs), options).primitives, tree,
                                     parallelAbove);
                }
            }
        } catch (...) {
            if (work.memoryShare > 0)
                m_stage.largeEntries.give(work.memoryShare);
            if (work.deviceMemoryShare > 0)
                m_stage.deviceTrees.give(work.deviceMemoryShare);
            if (big)
                m_stage.bigGenerations.give(1);
            throw;
        }
        if (big)
            m_stage.bigGenerations.give(1);
        if (m_in.settings.solidCores) {
            work.shortcuts.root = work.device         ? &work.device->root()
                                  : work.bvh->empty() ? nullptr
                                                      : &work.bvh->nodes().front();
            work.shortcuts.core = obstacleCore(m_ga.core, m_gb.core, m_entry.relativeRotation);
        }
    }

    // The entry's primitives and tree built on the device (CUDA backend) within its share of
    // the device's memory; false where this executor or the device cannot (the host builds them).
    bool buildOnDevice(EntryWork& work, EntryFeaturePairs& pairs, const PrimitiveOptions& options)
    {
        const double share = double(pairs.size()) * kDeviceBytesPerPrimitive + kDeviceBytesPerTree;
        if (!(share <= m_stage.deviceTrees.size()))
            return false;
        const auto waitStart = std::chrono::steady_clock::now();
        m_stage.deviceTrees.take(share, m_stage.control);
        work.memoryWaitSeconds += secondsSince(waitStart);
        std::string problem;
        work.device = m_executor->buildTree(m_ga, m_gb, pairs, problem);
        if (!work.device) {
            m_stage.deviceTrees.give(share);
            m_stage.noteTreeRefused(problem);
            return false;
        }
        work.deviceMemoryShare = share;
        work.a = &m_ga;
        work.b = &m_gb;
        work.options = options;
        work.pairs = std::move(pairs);
        return true;
    }

    void flush()
    {
        if (m_plan.size() > 0 || !m_plan.cones.empty())
            m_executor->cast(m_plan, m_answers);
        m_raysCast += m_plan.size() + m_answers.coneCounts.cast;
        m_raysByCore += m_plan.blocked.size() + m_answers.coneCounts.byCore;
        m_raysByBounds += m_answers.coneCounts.byBounds;
        applyRays(m_plan, m_answers, m_broadMasks, m_motionMasks);
        m_answers.coneCounts = {};
        for (std::size_t i = 0; i < m_broadPairs.size(); ++i)
            if (m_broadMasks[i].any())
                m_broad.emplace_back(m_broadPairs[i].lower, m_broadPairs[i].higher,
                                     m_broadPairs[i].remap ? antipodalRemap(m_broadMasks[i], m_stage.sampler)
                                                           : std::move(m_broadMasks[i]));
        for (std::size_t i = 0; i < m_motionPairs.size(); ++i) {
            if (m_motionPairs[i].overlap)
                m_motionMasks[i].depth.fill(0.0);  // the origin lies inside M
            DirectedBlocking record = m_motionMasks[i].compact(m_motionPairs[i].blocker);
            if (!record.empty())
                m_directed.emplace_back(m_motionPairs[i].moving, std::move(record));
        }
        m_plan.clear();
        m_broadMasks.clear();
        m_motionMasks.clear();
        m_broadPairs.clear();
        m_motionPairs.clear();
    }

    // Results into the store; the entry's BVH goes when its last chunk is done.
    void merge(double raySeconds, double generationSeconds)
    {
        const bool lastChunk = m_work.chunksLeft.fetch_sub(1) == 1;
        std::lock_guard lock(m_stage.merge);
        PreprocessStatistics& stats = m_stage.stats;
        stats.threadSecondsGeneration += generationSeconds;
        stats.threadSecondsRays += raySeconds;
        for (auto& [lower, higher, mask] : m_broad)
            m_stage.store.setBroad(lower, higher, std::move(mask));
        for (auto& [a, record] : m_directed)
            m_stage.store.setDirected(a, std::move(record));
        stats.pairsSampled += m_sampledPairs;
        stats.raysCast += m_raysCast;
        stats.raysByCore += m_raysByCore;
        stats.raysByBounds += m_plan.missedBounds + m_raysByBounds;
        if (lastChunk && m_work.counts) {
            const EntryCounts& counts = *m_work.counts;
            if (m_work.generationSeconds > stats.longestEntrySeconds) {
                stats.longestEntrySeconds = m_work.generationSeconds;
                stats.longestEntryPrimitives = counts.kept.total();
            }
            stats.threadSecondsMemoryWait += m_work.memoryWaitSeconds;
            ++stats.entriesWithPrimitives;
            stats.primitivesCandidates += counts.candidates;
            stats.primitivesKept += counts.kept;
            stats.tiedFacePairs += counts.tiedFacePairs;
            stats.coverPrimitives += counts.coverPrimitives;
            m_work.release();
            if (m_work.memoryShare > 0)
                m_stage.largeEntries.give(m_work.memoryShare);
            if (m_work.deviceMemoryShare > 0)
                m_stage.deviceTrees.give(m_work.deviceMemoryShare);
        }
    }

    Stage& m_stage;
    const SamplingInputs& m_in;
    const CatalogEntry& m_entry;
    EntryWork& m_work;
    const PreparedGeometry& m_ga;
    const PreparedGeometry& m_gb;
    const Sphere m_sphere;
    std::unique_ptr<RayExecutor> m_executor;
    std::vector<std::uint32_t> m_candidates;
    RayPlan m_plan;
    RayAnswers m_answers;
    std::vector<SampleMask> m_broadMasks;
    std::vector<MotionMasks> m_motionMasks;
    std::vector<BroadPair> m_broadPairs;
    std::vector<MotionPair> m_motionPairs;
    std::vector<std::tuple<std::uint32_t, std::uint32_t, SampleMask>> m_broad;
    std::vector<std::pair<std::uint32_t, DirectedBlocking>> m_directed;
    std::size_t m_pairCount = 0;  // of the whole entry
    std::size_t m_sampledPairs = 0, m_raysCast = 0, m_raysByCore = 0, m_raysByBounds = 0;
};

}  // namespace

std::string sampleAllPairs(const SamplingInputs& inputs, Backend backend, BlockingStore& store,
                           PreprocessStatistics& stats, TaskControl* control)
{
    const std::vector<PairList> groups = inputs.catalog.pairsByEntry();
    // The entries' big buffers are handed from one entry to the next, and go when sampling ends.
    struct ReleaseBlocksAtEnd {
        ~ReleaseBlocksAtEnd() { releaseReusedBlocks(); }
    } releaseBlocksAtEnd;
    Stage stage(inputs, control, groups.size(), backend, store, stats);
    // The entries that take longest to generate first, so that they do not trail at the end.
    std::vector<std::uint32_t> order(groups.size());
    std::vector<double> candidates(groups.size());
    for (std::uint32_t e = 0; e < groups.size(); ++e) {
        const CatalogEntry& entry = inputs.catalog.entries()[e];
        order[e] = e;
        candidates[e] = featurePairCount(inputs.geometries[entry.geometryA], inputs.geometries[entry.geometryB]);
    }
    std::stable_sort(order.begin(), order.end(),
                     [&](std::uint32_t x, std::uint32_t y) { return candidates[x] > candidates[y]; });
    std::vector<PairChunk> chunks;
    for (const std::uint32_t e : order) {
        for (std::size_t begin = 0; begin < groups[e].size(); begin += kPairsPerChunk)
            chunks.push_back({e, begin, std::min(groups[e].size(), begin + kPairsPerChunk)});
        stage.entries[e].chunksLeft = (groups[e].size() + kPairsPerChunk - 1) / kPairsPerChunk;
    }
    std::atomic<std::size_t> done{0};
    ThreadPool::shared().parallelFor(
        chunks.size(),
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t c = begin; c < end; ++c) {
                try {
                    ChunkSampler(stage, chunks[c]).run(groups[chunks[c].entry], chunks[c]);
                } catch (...) {
                    stage.largeEntries.abandon();  // an entry this chunk held may never finish now
                    stage.bigGenerations.abandon();
                    stage.deviceTrees.abandon();
                    throw;
                }
                const std::size_t finished = ++done;
                if (control)
                    control->report(0.2 + 0.8 * double(finished) / double(chunks.size()), "sampling blocking");
            }
        },
        1, control);
    const GpuTimes gpuTimes = stage.executors.times();
    stats.gpuSecondsTransfer = gpuTimes.transferSeconds;
    stats.gpuSecondsKernels = gpuTimes.kernelSeconds;
    stats.gpuSecondsGeneration = gpuTimes.generationSeconds;
    stats.gpuTrees = gpuTimes.treesBuilt;
    stats.gpuTreePrimitives = gpuTimes.primitivesBuilt;
    stats.gpuRays = gpuTimes.rays;
    stats.gpuBatchesBeforeCopying = gpuTimes.batchesBeforeCopying;
    std::string notice;
    if (stage.treesRefused > 0)
        notice = std::to_string(stage.treesRefused) + " trees built on the CPU (" + stage.treeProblem + ")";
    if (gpuTimes.batchesOnCpu > 0)
        notice += (notice.empty() ? "" : "; ") + std::to_string(gpuTimes.batchesOnCpu) +
                  " ray batches answered on the CPU (" + stage.executors.problem() + ")";
    return notice;
}

}  // namespace unbolt::gpu
