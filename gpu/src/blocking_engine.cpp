// Preprocessing (see blocking_engine.h); rays are answered by the chosen backend's executors.
#include "unbolt/gpu/blocking_engine.h"

#include "pair_sampling.h"
#include "ray_executor.h"

#include "unbolt/gpu/mesh_preparation.h"
#include "unbolt/gpu/primitive_bvh.h"
#include "unbolt/gpu/thread_pool.h"
#include "unbolt/gpu/triangle_bvh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <mutex>
#include <stdexcept>

namespace unbolt::gpu {
namespace {

// Rays per batch: whole pairs are planned until a batch holds at least this many (≈ 60 MB of
// queries and answers per worker).
constexpr std::size_t kBatchRays = std::size_t(1) << 20;

double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Broad samples of one ordered pair whose obstacle lies in `sphere`: only samples inside the
// sphere's silhouette are cast.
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

GeometryReport erodeGeometry(const TriangleMesh& mesh, std::uint32_t index, double epsilon,
                             const ErosionDefaults& defaults, PreparedGeometry& prepared)
{
    GeometryReport report;
    report.geometry = index;
    const bool closed = isClosedManifold(mesh);
    if (!closed || epsilon <= 0) {
        prepared = prepareGeometry(mesh, closed, 0);
        prepared.erosion.status = closed ? ErosionStatus::Eroded : ErosionStatus::NeedsVolumetricRepair;
        report.status = prepared.erosion.status;
        if (!closed)
            report.problem = "open or non-manifold: not eroded (volumetric repair needed)";
        return report;
    }
    double e = std::min(epsilon, epsilonCap(mesh, defaults));
    for (int attempt = 0; attempt < 4; ++attempt, e *= 0.5) {
        prepared = prepareGeometry(mesh, true, e);
        if (prepared.erosion.status == ErosionStatus::Eroded)
            break;
        report.thin = report.thin || prepared.erosion.thinnerThanTwoEpsilon;
        report.problem = prepared.erosion.problem;
    }
    report.epsilon = e;
    report.status = prepared.erosion.status;
    if (report.status != ErosionStatus::Eroded) {
        // Never let a folded offset into the engine: fall back to the uneroded geometry.
        prepared = prepareGeometry(mesh, true, 0);
        prepared.erosion.status = ErosionStatus::Failed;
        report.epsilon = 0;
    } else if (report.thin) {
        report.problem = "thinner than 2ε: eroded by " + std::to_string(e) + " instead";
    }
    return report;
}

// Eroded surfaces that still cross (or one inside the other) overlap by more than the erosion.
std::optional<double> overlapDepth(const Scene& scene, const std::vector<PreparedGeometry>& geometries,
                                   const std::vector<TriangleBvh>& trees, std::uint32_t a, std::uint32_t b,
                                   double epsilon)
{
    const ScenePart& pa = scene.parts[a];
    const ScenePart& pb = scene.parts[b];
    const Eigen::Matrix3d aInB = pb.rotation.transpose() * pa.rotation;
    const Eigen::Vector3d aInBt = pb.rotation.transpose() * (pa.translation - pb.translation);
    const TriangleMesh& meshA = geometries[pa.geometry].mesh;
    const TriangleBvh& treeB = trees[pb.geometry];
    bool crossing = false;
    for (const Triangle& t : meshA.triangles) {
        const TriangleVertices v{aInB * meshA.vertices[t[0]] + aInBt, aInB * meshA.vertices[t[1]] + aInBt,
                                 aInB * meshA.vertices[t[2]] + aInBt};
        BoundingBox box;
        box.extend(v.a);
        box.extend(v.b);
        box.extend(v.c);
        treeB.forEachOverlapping(
            box, [&](std::uint32_t o) { crossing = crossing || trianglesIntersect(v, treeB.triangle(o)); });
        if (crossing)
            break;
    }
    const bool closedB = geometries[pb.geometry].closed;
    double depth = 0;
    bool inside = false;
    for (const Eigen::Vector3d& x : meshA.vertices) {
        const Eigen::Vector3d p = aInB * x + aInBt;
        if (closedB && isInsideClosedMesh(treeB.mesh(), p)) {
            inside = true;
            depth = std::max(depth, treeB.distanceTo(p));
        }
    }
    if (!crossing && !inside)
        return std::nullopt;
    return depth + 2 * epsilon;
}

}  // namespace

std::string settingsProblem(const BlockingSettings& settings)
{
    if (settings.broadResolution < 0 || settings.broadResolution > 4096)
        return "the broad resolution must be from 0 (off) to 4096";
    if (settings.denseResolution < 1 || settings.denseResolution > 4095 || settings.denseResolution % 2 == 0)
        return "the dense resolution must be odd, from 1 to 4095 (the centre sample is the axis)";
    if (!(settings.coneAngle > 0 && settings.coneAngle < M_PI / 2))
        return "the cone angle must lie strictly between 0 and 90 degrees";
    if (settings.dualMidpoints < 0 || settings.dualMidpoints > 65536)
        return "the number of dual midpoints must be from 0 (off) to 65536";
    if (settings.epsilon && !(*settings.epsilon >= 0 && std::isfinite(*settings.epsilon)))
        return "the erosion must be a finite number ≥ 0";
    return {};
}

MotionLayout motionLayout(const BlockingSettings& settings, const Scene& scene)
{
    return {ConeSampler(settings.denseResolution, settings.coneAngle), settings.dualMidpoints,
            scene.parts.empty() ? 0.0 : worldBoundingBox(scene).diagonal()};
}

MotionAxes partAxes(const Scene& scene, const std::vector<PreparedGeometry>& geometries, std::uint32_t part)
{
    const ScenePart& p = scene.parts[part];
    const PrincipalFrame& frame = geometries[p.geometry].frame;
    return {p.rotation * frame.axes, frame.extent()};
}

SampleMask sampleBroadPair(const Scene& scene, const std::vector<PreparedGeometry>& geometries,
                           const CubeMapSampler& sampler, std::uint32_t moving, std::uint32_t blocker,
                           const PrimitiveOptions& options)
{
    const ScenePart& m = scene.parts[moving];
    const ScenePart& b = scene.parts[blocker];
    const Eigen::Matrix3d k = m.rotation.transpose() * b.rotation;
    const EntryPrimitives primitives = generatePrimitives(geometries[m.geometry], geometries[b.geometry], k, options);
    const PrimitiveBvh bvh(primitives.primitives);
    const PairFrame frame = pairFrame(scene, moving, blocker);
    SampleMask mask(sampler.sampleCount());
    for (std::uint32_t s = 0; s < sampler.sampleCount(); ++s)
        if (bvh.anyHit(frame.origin, frame.toEntry * sampler.direction(s), Culling::Coverage))
            mask.set(s);
    return mask;
}

BlockingModel preprocess(const Scene& scene, const BlockingSettings& settings, TaskControl* control)
{
    if (const std::string problem = settingsProblem(settings); !problem.empty())
        throw std::invalid_argument(problem);
    const auto start = std::chrono::steady_clock::now();
    BlockingModel model;
    model.settings = settings;
    PreprocessStatistics& stats = model.statistics;
    stats.parts = scene.parts.size();
    for (const ScenePart& part : scene.parts)
        stats.placedTriangles += scene.geometries[part.geometry].triangles.size();
    const BackendChoice backend = chooseBackend(settings.backend);
    model.backendNotice = backend.notice;
    stats.backend = backend.backend;
    ThreadPool& pool = ThreadPool::shared();

    // Geometries: erode by ε (capped per part), derive features.
    const double diagonal = worldBoundingBox(scene).diagonal();
    std::vector<const TriangleMesh*> meshes;
    for (const TriangleMesh& mesh : scene.geometries)
        meshes.push_back(&mesh);
    model.epsilon = settings.epsilon ? *settings.epsilon : defaultEpsilon(diagonal, meshes, settings.erosion);
    model.geometries.resize(scene.geometries.size());
    model.geometryReports.resize(scene.geometries.size());
    if (control)
        control->report(0.0, "preparing geometries");
    pool.parallelFor(
        scene.geometries.size(),
        [&](std::size_t begin, std::size_t end) {
            for (std::size_t g = begin; g < end; ++g)
                model.geometryReports[g] = erodeGeometry(scene.geometries[g], std::uint32_t(g), model.epsilon,
                                                         settings.erosion, model.geometries[g]);
        },
        1, control);
    stats.secondsPreparation = secondsSince(start);

    // The catalog.
    auto stageStart = std::chrono::steady_clock::now();
    if (control)
        control->report(0.05, "building the constellation catalog");
    model.catalog = ConstellationCatalog::build(
        scene, {settings.catalogToleranceFactor * std::max(model.epsilon, 1e-12 * diagonal), settings.catalog});
    stats.catalogEntries = model.catalog.entries().size();
    stats.pairs = model.catalog.pairCount();
    stats.exhaustion = model.catalog.exhaustion();
    stats.secondsCatalog = secondsSince(stageStart);
    control ? control->throwIfCancelled() : void();

    // Contacts on the original surfaces; overlaps on the eroded ones.
    stageStart = std::chrono::steady_clock::now();
    if (control)
        control->report(0.1, "finding contacts");
    model.contactDelta = settings.contactDelta ? *settings.contactDelta : defaultContactDelta(model.epsilon, diagonal);
    model.contacts = buildContactGraph(scene, {model.contactDelta}, control);
    {
        std::vector<TriangleBvh> erodedTrees;
        erodedTrees.reserve(model.geometries.size());
        for (const PreparedGeometry& g : model.geometries)
            erodedTrees.emplace_back(g.mesh);
        std::vector<std::optional<double>> depths(model.contacts.contacts.size());
        pool.parallelFor(
            depths.size(),
            [&](std::size_t begin, std::size_t end) {
                for (std::size_t i = begin; i < end; ++i) {
                    const Contact& c = model.contacts.contacts[i];
                    const auto ab = overlapDepth(scene, model.geometries, erodedTrees, c.a, c.b, model.epsilon);
                    const auto ba = overlapDepth(scene, model.geometries, erodedTrees, c.b, c.a, model.epsilon);
                    if (ab || ba)
                        depths[i] = std::max(ab.value_or(0.0), ba.value_or(0.0));
                }
            },
            16, control);
        for (std::size_t i = 0; i < depths.size(); ++i)
            if (depths[i])
                model.overlaps.push_back({model.contacts.contacts[i].a, model.contacts.contacts[i].b, *depths[i]});
    }
    stats.secondsContacts = secondsSince(stageStart);

    // Sampling, grouped by catalog entry: an entry's primitives live only while its pairs are
    // sampled. Broad masks per unordered pair; dense, depth and dual per ordered pair (they
    // follow the moving part's own frame). Results are merged in any order and sorted by
    // finish(), so every run gives the same store.
    stageStart = std::chrono::steady_clock::now();
    model.store = BlockingStore(std::uint32_t(scene.parts.size()), settings.broadResolution);
    const MotionLayout layout = motionLayout(settings, scene);
    std::vector<MotionAxes> axes(scene.parts.size());
    for (std::uint32_t p = 0; p < scene.parts.size(); ++p)
        axes[p] = partAxes(scene, model.geometries, p);
    model.store.setMotionLayout(layout, axes);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> overlapping;
    for (const OverlapReport& o : model.overlaps)
        overlapping.emplace_back(std::min(o.a, o.b), std::max(o.a, o.b));
    std::sort(overlapping.begin(), overlapping.end());
    const CubeMapSampler& sampler = model.store.broadSampler();
    if (scene.parts.size() > 1) {
        const auto groups = model.catalog.pairsByEntry();
        RayExecutorPool executors(backend.backend);
        std::mutex merge;
        std::size_t done = 0;
        pool.parallelFor(
            groups.size(),
            [&](std::size_t begin, std::size_t end) {
                std::vector<std::uint32_t> candidates;
                for (std::size_t e = begin; e < end; ++e) {
                    const CatalogEntry& entry = model.catalog.entries()[e];
                    const PreparedGeometry& ga = model.geometries[entry.geometryA];
                    const PreparedGeometry& gb = model.geometries[entry.geometryB];
                    const Sphere sphere = obstacleSphere(ga, gb, entry.relativeRotation);
                    std::optional<EntryPrimitives> primitives;
                    std::optional<PrimitiveBvh> bvh;
                    std::unique_ptr<RayExecutor> executor;
                    std::vector<std::tuple<std::uint32_t, std::uint32_t, SampleMask>> broad;
                    std::vector<std::pair<std::uint32_t, DirectedBlocking>> directed;
                    std::size_t sampledPairs = 0;
                    double generationSeconds = 0;
                    const auto entryStart = std::chrono::steady_clock::now();

                    // The rays of whole pairs, cast in batches of about kBatchRays.
                    RayPlan plan;
                    RayShortcuts shortcuts;
                    std::size_t raysCast = 0, raysByCore = 0;
                    std::vector<double> answers;
                    std::vector<SampleMask> broadMasks;
                    std::vector<MotionMasks> motionMasks;
                    struct BroadPair {
                        std::uint32_t lower, higher;
                        bool remap;
                    };
                    struct MotionPair {
                        std::uint32_t moving, blocker;
                        bool overlap;
                    };
                    std::vector<BroadPair> broadPairs;
                    std::vector<MotionPair> motionPairs;
                    const auto flush = [&] {
                        raysCast += plan.size();
                        raysByCore += plan.blocked.size();
                        if (plan.size() > 0)
                            executor->cast(plan, answers);
                        applyRays(plan, answers, broadMasks, motionMasks);
                        for (std::size_t i = 0; i < broadPairs.size(); ++i)
                            if (broadMasks[i].any())
                                broad.emplace_back(broadPairs[i].lower, broadPairs[i].higher,
                                                   broadPairs[i].remap ? antipodalRemap(broadMasks[i], sampler)
                                                                       : std::move(broadMasks[i]));
                        for (std::size_t i = 0; i < motionPairs.size(); ++i) {
                            if (motionPairs[i].overlap)
                                motionMasks[i].depth.fill(0.0);  // the origin lies inside M
                            DirectedBlocking record = motionMasks[i].compact(motionPairs[i].blocker);
                            if (!record.empty())
                                directed.emplace_back(motionPairs[i].moving, std::move(record));
                        }
                        plan.clear();
                        broadMasks.clear();
                        motionMasks.clear();
                        broadPairs.clear();
                        motionPairs.clear();
                    };

                    for (const auto& [lower, higher] : groups[e]) {
                        const bool entryMovesHigher = model.catalog.constellationOf(lower, higher).reversed;
                        const std::uint32_t moving = entryMovesHigher ? higher : lower;
                        const std::uint32_t fixed = entryMovesHigher ? lower : higher;
                        const PairFrame frame = pairFrame(scene, moving, fixed);
                        const PairFrame reverse = pairFrame(scene, moving, fixed, true);
                        // Skip the pair when no sample of any kind lies in the obstacle's silhouette.
                        bool broadCandidates = false;
                        if (sampler.sampleCount() > 0) {
                            const Eigen::Vector3d offset = sphere.centre - frame.origin;
                            const double distance = offset.norm();
                            const double radius = sphere.radius * (1 + 1e-9);
                            broadCandidates = distance <= radius;
                            if (!broadCandidates) {
                                sampler.samplesInCone(frame.toEntry.transpose() * (offset / distance),
                                                      std::asin(radius / distance) + 1e-9, candidates);
                                broadCandidates = !candidates.empty();
                            }
                        }
                        const bool forwardCandidates = motionCandidates(sphere, frame, layout, axes[moving]);
                        const bool reverseCandidates = motionCandidates(sphere, reverse, layout, axes[fixed]);
                        if (!broadCandidates && !forwardCandidates && !reverseCandidates)
                            continue;
                        if (!bvh) {
                            const auto generationStart = std::chrono::steady_clock::now();
                            primitives = generatePrimitives(ga, gb, entry.relativeRotation, settings.primitives);
                            bvh.emplace(primitives->primitives);
                            primitives->primitives = {};  // the BVH holds its own packed copy
                            generationSeconds += secondsSince(generationStart);
                            executor = executors.take();
                            executor->bind(*bvh);
                            if (settings.solidCores) {
                                shortcuts.root = bvh->empty() ? nullptr : &bvh->nodes().front();
                                shortcuts.core = obstacleCore(ga.core, gb.core, entry.relativeRotation);
                                plan.shortcuts = &shortcuts;
                            }
                        }
                        ++sampledPairs;
                        if (broadCandidates) {
                            broadMasks.emplace_back(sampler.sampleCount());
                            broadPairs.push_back({lower, higher, entryMovesHigher});
                            planBroadRays(sphere, frame, sampler, candidates, std::uint32_t(broadMasks.size() - 1),
                                          plan);
                        }
                        const bool overlap =
                            std::binary_search(overlapping.begin(), overlapping.end(), std::make_pair(lower, higher));
                        for (const bool forward : {true, false}) {
                            if (!(forward ? forwardCandidates : reverseCandidates) && !overlap)
                                continue;
                            const std::uint32_t a = forward ? moving : fixed, b = forward ? fixed : moving;
                            motionMasks.emplace_back(layout);
                            motionPairs.push_back({a, b, overlap});
                            planMotionRays(&sphere, forward ? frame : reverse, layout, axes[a],
                                           std::uint32_t(motionMasks.size() - 1), plan);
                        }
                        if (plan.size() + plan.blocked.size() >= kBatchRays)
                            flush();
                    }
                    if (executor) {
                        flush();
                        executors.give(std::move(executor));
                    }
                    const double entrySeconds = secondsSince(entryStart);
                    std::lock_guard lock(merge);
                    stats.threadSecondsGeneration += generationSeconds;
                    stats.threadSecondsRays += entrySeconds - generationSeconds;
                    for (auto& [lower, higher, mask] : broad)
                        model.store.setBroad(lower, higher, std::move(mask));
                    for (auto& [a, record] : directed)
                        model.store.setDirected(a, std::move(record));
                    stats.pairsSampled += sampledPairs;
                    stats.raysCast += raysCast;
                    stats.raysByCore += raysByCore;
                    stats.raysByBounds += plan.missedBounds;
                    if (primitives) {
                        ++stats.entriesWithPrimitives;
                        stats.primitivesCandidates += primitives->candidates;
                        stats.primitivesKept += primitives->kept;
                        stats.tiedFacePairs += primitives->tiedFacePairs;
                        stats.coverPrimitives += primitives->coverPrimitives;
                    }
                    ++done;
                    if (control)
                        control->report(0.2 + 0.8 * double(done) / double(groups.size()), "sampling blocking");
                }
            },
            1, control);
        const GpuTimes gpuTimes = executors.times();
        stats.gpuSecondsTransfer = gpuTimes.transferSeconds;
        stats.gpuSecondsKernels = gpuTimes.kernelSeconds;
        stats.gpuRays = gpuTimes.rays;
        if (gpuTimes.batchesOnCpu > 0) {
            const std::string why = executors.problem();
            model.backendNotice += (model.backendNotice.empty() ? "" : "; ") + std::to_string(gpuTimes.batchesOnCpu) +
                                   " ray batches answered on the CPU (" + why + ")";
        }
    }
    model.store.finish();
    stats.secondsSampling = secondsSince(stageStart);
    stats.secondsTotal = secondsSince(start);
    if (control)
        control->report(1.0, "done");
    return model;
}

}  // namespace unbolt::gpu
