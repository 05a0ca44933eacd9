// Preprocessing (see blocking_engine.h); rays are answered by the chosen backend's executors.
#include "unbolt/gpu/blocking_engine.h"

#include "entry_sampling.h"
#include "pair_sampling.h"

#include "unbolt/gpu/contact_graph.h"
#include "unbolt/gpu/inward_simplification.h"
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

double secondsSince(std::chrono::steady_clock::time_point start)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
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
        treeB.forEachOverlapping(box, [&](std::uint32_t o) {
            if (crossing)
                return;
            const TriangleVertices u = treeB.triangle(o);
            crossing = !fartherApartThan(v, u, 0) && trianglesIntersect(v, u);
        });
        if (crossing)
            break;
    }
    const bool closedB = geometries[pb.geometry].closed;
    double depth = 0;
    bool inside = false;
    for (const Eigen::Vector3d& x : meshA.vertices) {
        const Eigen::Vector3d p = aInB * x + aInBt;
        if (closedB && isInsideClosedMesh(treeB, p)) {
            inside = true;
            depth = std::max(depth, treeB.distanceTo(p));
        }
    }
    if (!crossing && !inside)
        return std::nullopt;
    return depth + 2 * epsilon;
}

// The ε steps erodeGeometry tries, largest first.
std::vector<double> erosionSteps(const TriangleMesh& mesh, double epsilon, const ErosionDefaults& defaults)
{
    std::vector<double> steps;
    for (double e = std::min(epsilon, epsilonCap(mesh, defaults)); steps.size() < 4; e *= 0.5)
        steps.push_back(e);
    const double own = ownEpsilon(mesh, defaults);
    if (own > 0 && own < steps.back())
        steps.push_back(own);
    return steps;
}

// The mesh the per-vertex offset is applied to: the geometry, or its inward simplification.
std::optional<TriangleMesh> erosionInput(const TriangleMesh& mesh, double simplification)
{
    if (simplification <= 0)
        return mesh;
    return simplifiedWithoutNewCrossings(mesh, simplification);
}

PreparedGeometry prepareEroded(const TriangleMesh& mesh, const TriangleMesh& input, double epsilon)
{
    PreparedGeometry prepared = prepareGeometry(input, true, epsilon);
    prepared.frame = principalFrame(mesh);  // the part's axes, not its simplification's
    return prepared;
}

}  // namespace

PreparedGeometry prepareAsReported(const Scene& scene, const GeometryReport& report)
{
    const TriangleMesh& mesh = scene.geometries[report.geometry];
    const double alreadyEroded = scene.alreadyErodedBy(report.geometry);
    PreparedGeometry prepared;
    switch (report.status) {
    case ErosionStatus::Eroded:
        if (alreadyEroded > 0) {
            prepared = prepareGeometry(mesh, true, 0.0);
            prepared.erosion.epsilon = alreadyEroded;
        } else if (const std::optional<TriangleMesh> input = erosionInput(mesh, report.simplification)) {
            prepared = prepareEroded(mesh, *input, report.epsilon);
        } else {  // a report from elsewhere: what it stands for cannot be rebuilt
            prepared = prepareGeometry(mesh, true, 0.0);
        }
        break;
    case ErosionStatus::NeedsVolumetricRepair:
        prepared = prepareGeometry(mesh, false, 0);
        break;
    case ErosionStatus::Failed:  // never a folded offset: the uneroded geometry
        prepared = prepareGeometry(mesh, true, 0);
        break;
    }
    prepared.erosion.status = report.status;
    return prepared;
}

GeometryReport erodeGeometry(const Scene& scene, std::uint32_t geometry, double epsilon,
                             const ErosionDefaults& defaults, PreparedGeometry& prepared)
{
    const TriangleMesh& mesh = scene.geometries[geometry];
    GeometryReport report;
    report.geometry = geometry;
    const bool closed = isClosedManifold(mesh);
    const double alreadyEroded = scene.alreadyErodedBy(geometry);
    if (!closed || epsilon <= 0 || alreadyEroded > 0) {
        report.status = closed ? ErosionStatus::Eroded : ErosionStatus::NeedsVolumetricRepair;
        report.epsilon = closed ? alreadyEroded : 0.0;
        if (!closed)
            report.problem = "open or non-manifold: not eroded (volumetric repair needed)";
        prepared = prepareAsReported(scene, report);
        return report;
    }
    const std::vector<double> steps = erosionSteps(mesh, epsilon, defaults);
    // The offset folds where fillets and tessellation are finer than ε: at each ε, largest first
    // (it absorbs the most modelling overlap), the part itself, then its inward simplification by
    // the largest step, which removes that detail and adds at most its bound to the deviation.
    const double simplification = steps.front();
    // The simplification, made the first time the part's own offset folds (none when it cannot
    // be made).
    bool simplifiedTried = false;
    std::optional<TriangleMesh> simplified;
    for (const double e : steps) {
        prepared = prepareEroded(mesh, mesh, e);
        if (prepared.erosion.status == ErosionStatus::Eroded) {
            report.epsilon = e;
            if (report.thin)
                report.problem = "thinner than 2ε: eroded by " + std::to_string(e) + " instead";
            if (const std::size_t kept = prepared.erosion.infeasibleVertices; kept > 0)
                report.problem = std::to_string(kept) + " vertices with no inward offset kept in place (eroded by " +
                                 std::to_string(e) + " elsewhere)";
            return report;
        }
        report.thin = report.thin || prepared.erosion.thinnerThanTwoEpsilon;
        report.problem = prepared.erosion.problem;
        if (!simplifiedTried) {
            simplified = erosionInput(mesh, simplification);
            simplifiedTried = true;
        }
        if (!simplified)
            continue;
        PreparedGeometry fallback = prepareEroded(mesh, *simplified, e);
        if (fallback.erosion.status == ErosionStatus::Eroded) {
            prepared = std::move(fallback);
            report.epsilon = e;
            report.simplification = simplification;
            report.problem = "the offset folds on the part itself: eroded by " + std::to_string(e) +
                             " after an inward simplification by " + std::to_string(simplification);
            return report;
        }
    }
    report.status = ErosionStatus::Failed;
    report.epsilon = 0;
    prepared = prepareAsReported(scene, report);
    return report;
}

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

double catalogTolerance(const Scene& scene, double epsilon, double factor)
{
    return factor * std::max(epsilon, 1e-12 * worldBoundingBox(scene).diagonal());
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
                model.geometryReports[g] =
                    erodeGeometry(scene, std::uint32_t(g), model.epsilon, settings.erosion, model.geometries[g]);
        },
        1, control);
    stats.secondsPreparation = secondsSince(start);

    // The catalog.
    auto stageStart = std::chrono::steady_clock::now();
    if (control)
        control->report(0.05, "building the constellation catalog");
    model.catalog = ConstellationCatalog::build(
        scene, {catalogTolerance(scene, model.epsilon, settings.catalogToleranceFactor), settings.catalog}, &pool);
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
    if (scene.parts.size() > 1) {
        const SamplingInputs inputs{scene, settings, model.geometries, model.catalog, layout, axes, overlapping};
        const std::string notice = sampleAllPairs(inputs, backend.backend, model.store, stats, control);
        if (!notice.empty())
            model.backendNotice += (model.backendNotice.empty() ? "" : "; ") + notice;
    }
    model.store.finish();
    stats.secondsSampling = secondsSince(stageStart);
    stats.secondsTotal = secondsSince(start);
    if (control)
        control->report(1.0, "done");
    return model;
}

}  // namespace unbolt::gpu
