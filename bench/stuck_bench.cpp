// unbolt-bench stuck --snapshots DIR FILE: why a model's plan leaves parts stuck. Plans from
// DIR's scene and snapshot of FILE (`blocking --write-scenes` / `--write-snapshots`), then
// prints each stuck unit with its reason and blockers, and the pairs that block each other in
// every sampled direction, with how deep their surfaces interpenetrate in the scene the
// engine got (its closed copies): what tells a modelled overlap from a real interlock.
#include "bench_table.h"
#include "blocking_snapshot.h"
#include "planned_example.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/model/blocking_scene.h"

#include "unbolt/gpu/erosion.h"
#include "unbolt/gpu/mesh_preparation.h"
#include "unbolt/gpu/triangle_bvh.h"
#include "unbolt/gpu/triangle_geometry.h"

#include <QString>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <memory>

namespace unbolt::bench {
namespace {

struct Placed {
    gpu::TriangleMesh mesh;  // world frame
    gpu::TriangleBvh tree;
    bool closed = false;
};

// Every part's surface in the world: the scene's, or with `eroded` the one the engine sampled.
std::vector<std::unique_ptr<Placed>> placeAll(const gpu::Scene& scene, const gpu::BlockingModel& model, bool eroded)
{
    std::vector<std::unique_ptr<Placed>> placed;
    for (const gpu::ScenePart& part : scene.parts) {
        auto p = std::make_unique<Placed>();
        p->mesh = eroded ? model.geometries[part.geometry].mesh : scene.geometries[part.geometry];
        for (Eigen::Vector3d& v : p->mesh.vertices)
            v = part.toWorld(v);
        p->tree = gpu::TriangleBvh(p->mesh);
        p->closed = model.geometries[part.geometry].closed;
        placed.push_back(std::move(p));
    }
    return placed;
}

// How far `moving`'s vertices reach inside the closed `fixed` (0: none), and whether the
// surfaces cross at all.
struct Penetration {
    double depth = 0;
    std::size_t verticesInside = 0;
    bool crossing = false;
};

Penetration penetration(const Placed& moving, const Placed& fixed)
{
    Penetration result;
    for (const gpu::Triangle& t : moving.mesh.triangles) {
        const gpu::TriangleVertices v{moving.mesh.vertices[t[0]], moving.mesh.vertices[t[1]],
                                      moving.mesh.vertices[t[2]]};
        gpu::BoundingBox box;
        box.extend(v.a);
        box.extend(v.b);
        box.extend(v.c);
        fixed.tree.forEachOverlapping(box, [&](std::uint32_t o) {
            result.crossing = result.crossing || gpu::trianglesIntersect(v, fixed.tree.triangle(o));
        });
        if (result.crossing)
            break;
    }
    if (!fixed.closed)
        return result;
    const gpu::BoundingBox box = fixed.tree.bounds();
    for (const Eigen::Vector3d& x : moving.mesh.vertices) {
        if ((x.array() < box.min.array()).any() || (x.array() > box.max.array()).any() ||
            !gpu::isInsideClosedMesh(fixed.tree, x))
            continue;
        ++result.verticesInside;
        result.depth = std::max(result.depth, fixed.tree.distanceTo(x));
    }
    return result;
}

// Why the erosion of each failed geometry fails, at the assembly's ε and smaller ones.
void printErosionAttempts(const gpu::Scene& scene, const gpu::BlockingModel& model)
{
    Table table({"geometry", "epsilon", "cap", "infeasible", "below eps", "bent faces", "inverted", "self-x",
                 "min offset", "problem"});
    for (const gpu::GeometryReport& r : model.geometryReports) {
        if (r.status != gpu::ErosionStatus::Failed)
            continue;
        const gpu::TriangleMesh& mesh = scene.geometries[r.geometry];
        const double cap = gpu::epsilonCap(mesh, model.settings.erosion);
        for (const double e : {model.epsilon, model.epsilon / 8, model.epsilon / 64}) {
            const gpu::ErosionReport t = gpu::erodeMesh(mesh, true, {std::min(e, cap)}).report;
            char text[3][32];
            std::snprintf(text[0], sizeof text[0], "%.3g", std::min(e, cap));
            std::snprintf(text[1], sizeof text[1], "%.3g", cap);
            std::snprintf(text[2], sizeof text[2], "%.3g", t.minimumFaceOffset);
            table.addRow({std::to_string(r.geometry), text[0], text[1], std::to_string(t.infeasibleVertices),
                          std::to_string(t.facesBelowEpsilon), std::to_string(t.bentPlanarFaces),
                          std::to_string(t.invertedTriangles), std::to_string(t.selfIntersections), text[2],
                          t.problem});
        }
    }
    std::printf("erosion attempts of the failed geometries:\n%s", table.toString().c_str());
}

// Whether `blocker` blocks `moving` in every broad sample and along every principal cone.
bool blocksEverywhere(const gpu::BlockingStore& store, std::uint32_t moving, std::uint32_t blocker)
{
    if (store.broadMask(moving, blocker).count() != store.broadSampler().sampleCount())
        return false;
    const std::optional<gpu::DirectedRecord> record = store.directed(moving, blocker);
    if (!record)
        return false;
    for (int k = 0; k < 6; ++k)
        if (record->dense(k).count() != record->dense(k).size())
            return false;
    return true;
}

// "7 body_15": the index and the name's last path element (glTF names are long node paths).
std::string nameOf(const model::Assembly& assembly, std::uint32_t p)
{
    const std::string name = assembly.parts[p].name.toStdString();
    return std::to_string(p) + " " + name.substr(name.find_last_of('/') + 1);
}

int runStuck(const std::vector<std::string>& arguments)
{
    if (arguments.size() != 3 || arguments[0] != "--snapshots") {
        std::fprintf(stderr, "unbolt-bench stuck --snapshots DIR FILE\n");
        return 2;
    }
    const std::filesystem::path directory = arguments[1];
    const std::string file = arguments[2], name = file.substr(file.find_last_of('/') + 1);
    const model::Assembly assembly = model::importAssembly(QString::fromStdString(file));
    SceneFile sent = readSceneFile((directory / (name + ".scene")).string());
    gpu::BlockingModel model = readBlockingSnapshot((directory / (name + ".snapshot")).string());
    model.geometries = model::preparedGeometries(sent.scene, model.geometryReports);
    const std::unique_ptr<planner_tests::PlannedExample> planned =
        planner_tests::planPreprocessed(std::move(sent.scene), std::move(model), assembly.up);
    const gpu::BlockingStore& store = planned->model.store;
    const model::PlanResult result = planned->plan();
    std::printf("%zu parts, %zu steps, %zu stuck units, %zu added for stability, epsilon %.3g, delta %.3g\n",
                assembly.parts.size(), result.steps.size(), result.stuck.size(), result.addedForStability.size(),
                planned->model.epsilon, planned->model.contactDelta);
    Table erosion({"geometry", "parts", "triangles", "epsilon", "status", "problem"});
    for (const gpu::GeometryReport& r : planned->model.geometryReports) {
        if (r.status == gpu::ErosionStatus::Eroded && r.problem.empty())
            continue;
        std::size_t parts = 0;
        for (const gpu::ScenePart& part : planned->scene.parts)
            parts += part.geometry == r.geometry;
        char text[32];
        std::snprintf(text, sizeof text, "%.3g", r.epsilon);
        erosion.addRow({std::to_string(r.geometry), std::to_string(parts),
                        std::to_string(planned->scene.geometries[r.geometry].triangles.size()), text,
                        r.status == gpu::ErosionStatus::Failed   ? "failed"
                        : r.status == gpu::ErosionStatus::Eroded ? "eroded"
                                                                 : "open",
                        r.problem});
    }
    std::printf("geometries not eroded as asked:\n%s", erosion.toString().c_str());
    printErosionAttempts(planned->scene, planned->model);
    for (const model::PlanStep& step : result.steps)
        std::printf("step: %s\n", planner_tests::partList(step.parts).c_str());
    for (const model::PlannerNote& note : result.notes)
        std::printf("note: %s\n", note.text.c_str());

    Table stuck({"stuck unit", "reason", "blocked by (least-blocked motion)"});
    for (const model::StuckUnit& s : result.stuck) {
        std::string by;
        for (std::uint32_t b : s.blockedBy)
            by += (by.empty() ? "" : ", ") + nameOf(assembly, b);
        stuck.addRow({nameOf(assembly, s.parts.front()) + (s.parts.size() > 1 ? " …" : ""),
                      s.reason == model::StuckReason::Blocked ? "blocked" : "would leave floating", by});
    }
    std::printf("%s", stuck.toString().c_str());

    const std::vector<std::unique_ptr<Placed>> placed = placeAll(planned->scene, planned->model, false);
    const std::vector<std::unique_ptr<Placed>> eroded = placeAll(planned->scene, planned->model, true);
    auto erosionOf = [&](std::uint32_t p) {
        const gpu::ErosionReport& e = planned->model.geometries[planned->scene.parts[p].geometry].erosion;
        char text[48];
        std::snprintf(text, sizeof text, "%.3g%s", e.epsilon,
                      e.status == gpu::ErosionStatus::Eroded
                          ? ""
                          : (e.status == gpu::ErosionStatus::Failed ? " failed" : " open"));
        const model::Geometry& g = assembly.geometries[std::size_t(assembly.parts[p].geometry)];
        if (!g.blockingMesh.triangles.empty())
            std::snprintf(text + std::strlen(text), sizeof text - std::strlen(text), ", copy ±%.2g",
                          g.closingDeviation);
        return std::string(text);
    };
    Table everywhere({"part", "blocker", "A inside B (depth / vertices)", "B inside A", "surfaces cross",
                      "eroded A in B", "eroded B in A", "eroded cross", "eps A", "eps B"});
    std::map<std::uint32_t, int> countOf;
    std::size_t pairs = 0;
    for (const gpu::Contact& c : planned->model.contacts.contacts) {
        if (!blocksEverywhere(store, c.a, c.b) && !blocksEverywhere(store, c.b, c.a))
            continue;
        ++pairs;
        ++countOf[c.a];
        ++countOf[c.b];
        const Penetration ab = penetration(*placed[c.a], *placed[c.b]);
        const Penetration ba = penetration(*placed[c.b], *placed[c.a]);
        const Penetration erodedAb = penetration(*eroded[c.a], *eroded[c.b]);
        const Penetration erodedBa = penetration(*eroded[c.b], *eroded[c.a]);
        char text[4][64];
        std::snprintf(text[0], sizeof text[0], "%.4g / %zu", ab.depth, ab.verticesInside);
        std::snprintf(text[1], sizeof text[1], "%.4g / %zu", ba.depth, ba.verticesInside);
        std::snprintf(text[2], sizeof text[2], "%.4g / %zu", erodedAb.depth, erodedAb.verticesInside);
        std::snprintf(text[3], sizeof text[3], "%.4g / %zu", erodedBa.depth, erodedBa.verticesInside);
        everywhere.addRow({nameOf(assembly, c.a), nameOf(assembly, c.b), text[0], text[1],
                           ab.crossing || ba.crossing ? "yes" : "no", text[2], text[3],
                           erodedAb.crossing || erodedBa.crossing ? "yes" : "no", erosionOf(c.a), erosionOf(c.b)});
    }
    std::printf("pairs in contact blocking each other in every sampled direction: %zu (over %zu parts)\n%s", pairs,
                countOf.size(), everywhere.toString().c_str());
    return 0;
}

const bool registered = [] {
    benchmarks().push_back({"stuck", "--snapshots DIR FILE  why the plan of FILE leaves parts stuck", &runStuck});
    return true;
}();

}  // namespace
}  // namespace unbolt::bench
