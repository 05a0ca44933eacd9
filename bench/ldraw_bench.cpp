// unbolt-bench ldraw [--broad R] [--dense R] [--no-validate] [--snapshots DIR] [--simplify V] FILE...: LDraw models
// through the whole pipeline: import (with the parts' closing), triangles before and after closing,
// catalog entries, preprocessing and plan time, whether the plan passes the test suite's validator
// (collision and stability, exact oracle), and the plan against the official building steps.
// With --snapshots, a model whose preprocessing another machine did is planned from it: DIR holds
// NAME.scene (the scene sent there, `blocking --write-scenes`) and NAME.snapshot (`blocking
// --write-snapshots`), used only when NAME.scene is byte for byte the scene this import gives.
// --simplify V: the closed copies simplified inward by V voxels (0: not at all) instead of the
// importer's default. `unbolt-bench ldraw-closing [--simplify V] [--write-scenes DIR] FILE...`
// only imports: the closed copies' triangles, placed and unique, and the import time; with
// --write-scenes also each model's scene as `blocking --write-scenes --model FILE` writes it.
#include "bench_table.h"
#include "blocking_snapshot.h"
#include "planned_example.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/model/assembly_info.h"
#include "unbolt/model/blocking_scene.h"
#include "unbolt/model/official_order.h"
#include "unbolt/model/planner_motions.h"

#include "unbolt/gpu/mesh_preparation.h"
#include "unbolt/gpu/triangle_bvh.h"

#include <QString>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <memory>

#include <cstdio>
#include <cstdlib>

namespace unbolt::bench {
namespace {

std::string fileBytes(const std::filesystem::path& path)
{
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// The model planned from DIR's snapshot of exactly this scene, preprocessed with the contact
// tolerance this import asks for, or null (with the reason on stderr) when there is none.
std::unique_ptr<planner_tests::PlannedExample> plannedFromSnapshot(const std::filesystem::path& directory,
                                                                   const std::string& name,
                                                                   const model::Assembly& assembly,
                                                                   const gpu::BlockingSettings& settings)
{
    const std::filesystem::path sent = directory / (name + ".scene"), snapshot = directory / (name + ".snapshot");
    if (!std::filesystem::exists(sent) || !std::filesystem::exists(snapshot)) {
        std::fprintf(stderr, "%s: no scene and snapshot in %s, preprocessing here\n", name.c_str(), directory.c_str());
        return nullptr;
    }
    SceneFile mine{model::blockingScene(assembly), model::blockingSettings(assembly, settings).contactDelta};
    const std::filesystem::path minePath = std::filesystem::temp_directory_path() / (name + ".this-import.scene");
    writeSceneFile(minePath.string(), mine);
    const bool same = fileBytes(minePath) == fileBytes(sent);
    std::filesystem::remove(minePath);
    if (!same) {
        std::fprintf(stderr, "%s: the snapshot is of another scene (an older import?), preprocessing here\n",
                     name.c_str());
        return nullptr;
    }
    gpu::BlockingModel model = readBlockingSnapshot(snapshot.string());
    // `blocking --scene` preprocesses with the tolerance the scene file carries.
    if (model.contactDelta != model::contactDelta(assembly, model.epsilon)) {
        std::fprintf(stderr, "%s: the snapshot was preprocessed with another contact tolerance, preprocessing here\n",
                     name.c_str());
        return nullptr;
    }
    model.geometries = model::preparedGeometries(mine.scene, model.geometryReports);
    return planner_tests::planPreprocessed(std::move(mine.scene), std::move(model), assembly.up);
}

std::size_t placedBlockingTriangles(const model::Assembly& assembly)
{
    std::size_t count = 0;
    for (const model::Part& part : assembly.parts)
        count += model::blockingMesh(assembly.geometries[std::size_t(part.geometry)]).triangles.size();
    return count;
}

std::size_t uniqueBlockingTriangles(const model::Assembly& assembly)
{
    std::size_t count = 0;
    for (const model::Geometry& geometry : assembly.geometries)
        count += model::blockingMesh(geometry).triangles.size();
    return count;
}

// The geometries welding leaves open or in several shells get closed copies.
int repairedGeometries(const model::Assembly& assembly)
{
    int repaired = 0;
    for (const model::Geometry& g : assembly.geometries)
        repaired += !g.blockingMesh.triangles.empty();
    return repaired;
}

// Takes "--simplify V" at arguments[i] into `options`.
bool readSimplification(const std::vector<std::string>& arguments, std::size_t& i, model::ImportOptions& options)
{
    if (arguments[i] != "--simplify" || i + 1 >= arguments.size())
        return false;
    options.repairSimplificationVoxels = std::atof(arguments[++i].c_str());
    return true;
}

int runLDrawClosing(const std::vector<std::string>& arguments)
{
    model::ImportOptions options;
    std::string sceneFolder;  // empty: no scene files
    std::vector<std::string> files;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        if (arguments[i] == "--write-scenes" && i + 1 < arguments.size())
            sceneFolder = arguments[++i];
        else if (!readSimplification(arguments, i, options))
            files.push_back(arguments[i]);
    }
    Table table({"file", "parts", "geometries", "repaired", "tris (soup)", "closed placed", "closed unique", "import",
                 "peak MiB"});
    for (const std::string& file : files) {
        try {
            resetPeakMemory();
            Stopwatch watch;
            const model::Assembly assembly = model::importAssembly(QString::fromStdString(file), options);
            const double seconds = watch.seconds();
            const std::string name = file.substr(file.find_last_of('/') + 1);
            if (!sceneFolder.empty())
                writeSceneFile(sceneFolder + "/" + name + ".scene",
                               {model::blockingScene(assembly), model::blockingSettings(assembly, {}).contactDelta});
            table.addRow({name, std::to_string(assembly.parts.size()), std::to_string(assembly.geometries.size()),
                          std::to_string(repairedGeometries(assembly)),
                          formatCount(double(model::placedTriangleCount(assembly))),
                          formatCount(double(placedBlockingTriangles(assembly))),
                          formatCount(double(uniqueBlockingTriangles(assembly))), formatSeconds(seconds),
                          formatCount(peakMemoryMiB())});
            std::printf("%s", table.toString().c_str());  // after every model
            std::fflush(stdout);
        } catch (const model::ImportError& error) {
            std::fprintf(stderr, "%s\n", error.what());
        }
    }
    return 0;
}

int runLDraw(const std::vector<std::string>& arguments)
{
    gpu::BlockingSettings settings;
    model::ImportOptions importOptions;
    bool validate = true;
    std::filesystem::path snapshots;  // empty: preprocess every model here
    std::vector<std::string> files;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        if ((arguments[i] == "--broad" || arguments[i] == "--dense") && i + 1 < arguments.size()) {
            (arguments[i] == "--broad" ? settings.broadResolution : settings.denseResolution) =
                std::atoi(arguments[++i].c_str());
        } else if (arguments[i] == "--no-validate") {
            validate = false;
        } else if (arguments[i] == "--snapshots" && i + 1 < arguments.size()) {
            snapshots = arguments[++i];
        } else if (!readSimplification(arguments, i, importOptions)) {
            files.push_back(arguments[i]);
        }
    }
    Table table({"file", "parts", "tris (soup)", "tris (closed)", "geometries", "repaired", "import", "catalog",
                 "T_prep", "T_plan", "steps", "stuck", "valid", "order agrees", "peak MiB"});
    for (const std::string& file : files) {
        const QString path = QString::fromStdString(file);
        try {
            Stopwatch watch;
            const model::Assembly assembly = model::importAssembly(path, importOptions);
            const double importSeconds = watch.seconds();
            std::fprintf(stderr, "%s: imported in %.1f s, preprocessing…\n", file.c_str(), importSeconds);
            const std::string name = file.substr(file.find_last_of('/') + 1);
            std::unique_ptr<planner_tests::PlannedExample> planned;
            if (!snapshots.empty())
                planned = plannedFromSnapshot(snapshots, name, assembly, settings);
            const bool fromSnapshot = planned != nullptr;
            if (!planned)
                planned = planner_tests::planScene(model::blockingScene(assembly), assembly.up,
                                                   model::blockingSettings(assembly, settings));
            Stopwatch planWatch;
            const model::PlanResult result = planned->plan();
            const double planSeconds = planWatch.seconds();
            std::string valid = "–";
            if (validate) {
                const planner_tests::ValidationReport report = planned->validator->validate(result);
                valid = report.ok() ? "yes"
                                    : "no: " + std::to_string(report.collisions.size()) + " coll., " +
                                          std::to_string(report.floating.size()) + " float.";
            }
            std::string agrees = "no steps";
            if (const auto order = model::compareWithOfficialOrder(assembly, result)) {
                char text[64];
                std::snprintf(text, sizeof text, "%.1f %% (τ %.2f)", 100 * order->agreement(), order->tau());
                agrees = text;
            }
            const gpu::PreprocessStatistics& s = planned->model.statistics;
            table.addRow(
                {name, std::to_string(assembly.parts.size()), formatCount(double(model::placedTriangleCount(assembly))),
                 formatCount(double(placedBlockingTriangles(assembly))), std::to_string(assembly.geometries.size()),
                 std::to_string(repairedGeometries(assembly)), formatSeconds(importSeconds),
                 fromSnapshot ? std::string("-") : formatCount(double(s.catalogEntries)),
                 formatSeconds(s.secondsTotal) + (fromSnapshot ? " (snapshot)" : ""), formatSeconds(planSeconds),
                 std::to_string(result.steps.size()), std::to_string(result.stuck.size()), valid, agrees,
                 formatCount(peakMemoryMiB())});
            std::printf("%s", table.toString().c_str());  // after every model: long runs may be cut off
            std::fflush(stdout);
        } catch (const model::ImportError& error) {
            std::fprintf(stderr, "%s\n", error.what());
        }
    }
    return 0;
}

// A part's blocking geometry (its closed copy where it has one) placed in the world, with a tree over it.
struct PlacedClosed {
    gpu::TriangleMesh mesh;
    gpu::TriangleBvh tree;
};

std::vector<std::unique_ptr<PlacedClosed>> placeAll(const model::Assembly& assembly)
{
    std::vector<std::unique_ptr<PlacedClosed>> placed;
    for (const model::Part& part : assembly.parts) {
        auto p = std::make_unique<PlacedClosed>();
        p->mesh = model::blockingMesh(assembly.geometries[std::size_t(part.geometry)]);
        for (Eigen::Vector3d& v : p->mesh.vertices)
            v = part.transform.apply(v);
        p->tree = gpu::TriangleBvh(p->mesh);
        placed.push_back(std::move(p));
    }
    return placed;
}

// The deepest vertex of `moving` inside the closed `fixed`: its depth (0 for none) and position.
std::pair<double, Eigen::Vector3d> deepestInside(const PlacedClosed& moving, const PlacedClosed& fixed)
{
    std::pair<double, Eigen::Vector3d> deepest{0.0, Eigen::Vector3d::Zero()};
    const gpu::BoundingBox box = fixed.tree.bounds();
    for (const Eigen::Vector3d& v : moving.mesh.vertices) {
        if ((v.array() < box.min.array()).any() || (v.array() > box.max.array()).any())
            continue;
        if (!gpu::isInsideClosedMesh(fixed.tree, v))
            continue;
        const double depth = fixed.tree.distanceTo(v);
        if (depth > deepest.first)
            deepest = {depth, v};
    }
    return deepest;
}

// The winding number of the soup around p (about 1 inside a closed, consistently oriented
// surface, 0 outside; LDraw's gaps and T-junctions only blur it near the surface).
double windingNumber(const gpu::TriangleMesh& soup, const Eigen::Vector3d& p)
{
    double solidAngle = 0;
    for (const gpu::Triangle& t : soup.triangles) {
        const Eigen::Vector3d a = soup.vertices[t[0]] - p, b = soup.vertices[t[1]] - p, c = soup.vertices[t[2]] - p;
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        const double numerator = a.dot(b.cross(c));
        const double denominator = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
        solidAngle += 2 * std::atan2(numerator, denominator);
    }
    return solidAngle / (4 * M_PI);
}

// Per geometry: the closed surface's vertices that lie outside the part's own faces, and how far.
void printOutwardDeviation(const model::Assembly& soup, const model::Assembly& closed)
{
    Table table({"geometry", "soup tris", "closed tris", "shells", "volume", "vertices outside", "max outside", "at"});
    for (std::size_t g = 0; g < closed.geometries.size(); ++g) {
        const gpu::TriangleMesh& faces = soup.geometries[g].mesh;
        const gpu::TriangleMesh& shell = model::blockingMesh(closed.geometries[g]);
        const gpu::TriangleBvh tree(faces);
        int outside = 0;
        double farthest = 0;
        Eigen::Vector3d at = Eigen::Vector3d::Zero();
        for (const Eigen::Vector3d& v : shell.vertices) {
            if (std::abs(windingNumber(faces, v)) > 0.5)
                continue;
            ++outside;
            const double d = tree.distanceTo(v);
            if (d > farthest) {
                farthest = d;
                at = v;
            }
        }
        char text[3][64];
        std::snprintf(text[2], sizeof text[2], "%.0f", gpu::signedVolume(shell));
        std::snprintf(text[0], sizeof text[0], "%.3f", farthest);
        std::snprintf(text[1], sizeof text[1], "%.2f %.2f %.2f", at.x(), at.y(), at.z());
        table.addRow({closed.geometries[g].name.toStdString(), std::to_string(faces.triangles.size()),
                      std::to_string(shell.triangles.size()), std::to_string(gpu::prepareMesh(shell).report.shells),
                      text[2], std::to_string(outside), text[0], text[1]});
    }
    std::printf("%s", table.toString().c_str());
}

// unbolt-bench ldraw-fit [--voxel V] [--erosion E] [--adaptivity A] FILE: how the closed parts
// fit together before the engine's erosion: every pair whose closed surfaces interpenetrate,
// by how much, and how far the deepest point lies from either part's own faces (a point far
// from the receiving part's faces means its closing filled or moved out there).
int runLDrawFit(const std::vector<std::string>& arguments)
{
    model::ImportOptions options;
    std::vector<std::string> files;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        if (arguments[i] == "--voxel" && i + 1 < arguments.size())
            options.repairVoxelSize = std::atof(arguments[++i].c_str());
        else if (arguments[i] == "--erosion" && i + 1 < arguments.size())
            options.repairErosion = std::atof(arguments[++i].c_str());
        else if (arguments[i] == "--adaptivity" && i + 1 < arguments.size())
            options.repairAdaptivity = std::atof(arguments[++i].c_str());
        else
            files.push_back(arguments[i]);
    }
    for (const std::string& file : files) {
        const QString path = QString::fromStdString(file);
        model::ImportOptions soupOptions = options;
        soupOptions.volumetricRepair = false;
        const model::Assembly soup = model::importAssembly(path, soupOptions);
        const model::Assembly closed = model::importAssembly(path, options);
        if (soup.parts.size() != closed.parts.size()) {
            std::fprintf(stderr, "%s: the closing dropped parts\n", file.c_str());
            continue;
        }
        const auto soups = placeAll(soup);
        const auto shells = placeAll(closed);
        Table table({"moving", "fixed", "depth", "from own faces", "from fixed's faces", "at (fixed's frame)"});
        int pairs = 0;
        for (std::size_t a = 0; a < shells.size(); ++a)
            for (std::size_t b = 0; b < shells.size(); ++b) {
                if (a == b || !gpu::TriangleBvh::overlaps(shells[a]->tree.bounds(), shells[b]->tree.bounds()))
                    continue;
                const auto [depth, at] = deepestInside(*shells[a], *shells[b]);
                if (depth <= 0)
                    continue;
                ++pairs;
                char d[3][32];
                std::snprintf(d[0], sizeof d[0], "%.3f", depth);
                std::snprintf(d[1], sizeof d[1], "%.3f", soups[a]->tree.distanceTo(at));
                std::snprintf(d[2], sizeof d[2], "%.3f", soups[b]->tree.distanceTo(at));
                const model::RigidTransform& tb = closed.parts[b].transform;
                const Eigen::Vector3d local = tb.rotation.transpose() * (at - tb.translation);
                char where[64];
                std::snprintf(where, sizeof where, "%.2f %.2f %.2f", local.x(), local.y(), local.z());
                table.addRow({closed.parts[a].name.toStdString().substr(0, 24) + " #" + std::to_string(a),
                              closed.parts[b].name.toStdString().substr(0, 24) + " #" + std::to_string(b), d[0], d[1],
                              d[2], where});
            }
        std::printf("%s: %zu closed triangles, %d interpenetrating ordered pairs\n%s", file.c_str(),
                    model::placedTriangleCount(closed), pairs, table.toString().c_str());
        printOutwardDeviation(soup, closed);
    }
    return 0;
}

const bool registered = [] {
    benchmarks().push_back(
        {"ldraw",
         "[--broad R] [--dense R] [--no-validate] [--snapshots DIR] [--simplify V] FILE...  LDraw models end to end",
         &runLDraw});
    benchmarks().push_back({"ldraw-closing",
                            "[--simplify V] [--write-scenes DIR] FILE...  LDraw import: the closed copies' triangles",
                            &runLDrawClosing});
    benchmarks().push_back({"ldraw-fit",
                            "[--voxel V] [--erosion E] [--adaptivity A] FILE...  closed LDraw parts that "
                            "interpenetrate, before the engine's erosion",
                            &runLDrawFit});
    return true;
}();

}  // namespace
}  // namespace unbolt::bench
