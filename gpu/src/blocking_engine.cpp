// Preprocessing on the CPU backend (see blocking_engine.h).
#include "unbolt/gpu/blocking_engine.h"

#include "unbolt/gpu/mesh_preparation.h"
#include "unbolt/gpu/primitive_bvh.h"
#include "unbolt/gpu/thread_pool.h"
#include "unbolt/gpu/triangle_bvh.h"

#include <Eigen/Geometry>

#include <chrono>
#include <cmath>
#include <mutex>

namespace unbolt::gpu {
namespace {

double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// Rays of `moving` against `fixed` in the entry frame (the moving part's local frame): origin
// R_mᵀ(t_m − t_f), directions R_mᵀ d.
struct PairFrame {
    Eigen::Vector3d origin;
    Eigen::Matrix3d toEntry;
};

PairFrame pairFrame(const Scene& scene, std::uint32_t moving, std::uint32_t fixed)
{
    const ScenePart& m = scene.parts[moving];
    const ScenePart& f = scene.parts[fixed];
    return {m.rotation.transpose() * (m.translation - f.translation), m.rotation.transpose()};
}

// A sphere around C_K = K·G_B ⊖ G_A in the entry frame.
struct Sphere {
    Eigen::Vector3d centre;
    double radius;
};

Sphere obstacleSphere(const PreparedGeometry& a, const PreparedGeometry& b, const Eigen::Matrix3d& k)
{
    return {k * b.boundingCentre - a.boundingCentre, a.boundingRadius + b.boundingRadius};
}

// Broad samples of one ordered pair whose obstacle lies in `sphere`: only samples inside the
// sphere's silhouette are cast.
void sampleBroad(const PrimitiveBvh& bvh, const Sphere& sphere, const PairFrame& frame, const CubeMapSampler& sampler,
                 std::vector<std::uint32_t>& candidates, SampleMask& mask)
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
        if (bvh.anyHit(frame.origin, frame.toEntry * sampler.direction(s), Culling::Coverage))
            mask.set(s);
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
    const auto start = std::chrono::steady_clock::now();
    BlockingModel model;
    model.settings = settings;
    PreprocessStatistics& stats = model.statistics;
    stats.parts = scene.parts.size();
    for (const ScenePart& part : scene.parts)
        stats.placedTriangles += scene.geometries[part.geometry].triangles.size();
    const BackendChoice backend = chooseBackend(settings.backend);
    model.backendNotice = backend.notice;
    if (backend.backend == Backend::Cuda)
        model.backendNotice = "the CUDA backend does not sample yet; using the CPU backend";
    stats.backend = Backend::Cpu;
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

    // Broad sampling, grouped by catalog entry: an entry's primitives live only while its
    // pairs are sampled.
    stageStart = std::chrono::steady_clock::now();
    model.store = BlockingStore(std::uint32_t(scene.parts.size()), settings.broadResolution);
    const CubeMapSampler& sampler = model.store.broadSampler();
    if (sampler.sampleCount() > 0 && scene.parts.size() > 1) {
        const auto groups = model.catalog.pairsByEntry();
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
                    std::vector<std::tuple<std::uint32_t, std::uint32_t, SampleMask>> results;
                    std::size_t sampledPairs = 0;
                    for (const auto& [lower, higher] : groups[e]) {
                        const bool entryMovesHigher = model.catalog.constellationOf(lower, higher).reversed;
                        const std::uint32_t moving = entryMovesHigher ? higher : lower;
                        const std::uint32_t fixed = entryMovesHigher ? lower : higher;
                        const PairFrame frame = pairFrame(scene, moving, fixed);
                        // Skip the pair when no sample centre lies in the obstacle's silhouette.
                        const Eigen::Vector3d offset = sphere.centre - frame.origin;
                        const double distance = offset.norm();
                        const double radius = sphere.radius * (1 + 1e-9);
                        if (distance > radius) {
                            sampler.samplesInCone(frame.toEntry.transpose() * (offset / distance),
                                                  std::asin(radius / distance) + 1e-9, candidates);
                            if (candidates.empty())
                                continue;
                        }
                        if (!bvh) {
                            primitives = generatePrimitives(ga, gb, entry.relativeRotation, settings.primitives);
                            bvh.emplace(primitives->primitives);
                        }
                        ++sampledPairs;
                        SampleMask mask(sampler.sampleCount());
                        sampleBroad(*bvh, sphere, frame, sampler, candidates, mask);
                        if (mask.any())
                            results.emplace_back(lower, higher,
                                                 entryMovesHigher ? antipodalRemap(mask, sampler) : std::move(mask));
                    }
                    std::lock_guard lock(merge);
                    for (auto& [lower, higher, mask] : results)
                        model.store.setBroad(lower, higher, std::move(mask));
                    stats.pairsSampled += sampledPairs;
                    if (primitives) {
                        ++stats.entriesWithPrimitives;
                        stats.primitivesCandidates += primitives->candidates;
                        stats.primitivesKept += primitives->kept;
                    }
                    ++done;
                    if (control)
                        control->report(0.2 + 0.8 * double(done) / double(groups.size()), "sampling blocking");
                }
            },
            1, control);
    }
    model.store.finish();
    stats.secondsSampling = secondsSince(stageStart);
    stats.secondsTotal = secondsSince(start);
    if (control)
        control->report(1.0, "done");
    return model;
}

}  // namespace unbolt::gpu
