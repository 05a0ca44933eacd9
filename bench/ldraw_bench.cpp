// unbolt-bench ldraw [--broad R] [--dense R] [--no-validate] [--snapshots DIR] FILE...: LDraw models
// through the whole pipeline: import (with the parts' closing), triangles before and after closing,
// catalog entries, preprocessing and plan time, whether the plan passes the test suite's validator
// (collision and stability, exact oracle), and the plan against the official building steps.
// With --snapshots, a model whose preprocessing another machine did is planned from it: DIR holds
// NAME.scene (the scene sent there, `blocking --write-scenes`) and NAME.snapshot (`blocking
// --write-snapshots`), used only when NAME.scene is byte for byte the scene this import gives.
#include "bench_table.h"
#include "blocking_snapshot.h"
#include "planned_example.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/model/assembly_info.h"
#include "unbolt/model/blocking_scene.h"
#include "unbolt/model/official_order.h"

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

// The model planned from DIR's snapshot of exactly this scene, or null (with the reason on
// stderr) when there is none.
std::unique_ptr<planner_tests::PlannedExample> plannedFromSnapshot(const std::filesystem::path& directory,
                                                                   const std::string& name, gpu::Scene scene,
                                                                   const Eigen::Vector3d& up)
{
    const std::filesystem::path sent = directory / (name + ".scene"), snapshot = directory / (name + ".snapshot");
    if (!std::filesystem::exists(sent) || !std::filesystem::exists(snapshot)) {
        std::fprintf(stderr, "%s: no scene and snapshot in %s, preprocessing here\n", name.c_str(), directory.c_str());
        return nullptr;
    }
    const std::filesystem::path mine = std::filesystem::temp_directory_path() / (name + ".this-import.scene");
    writeSceneFile(mine.string(), scene);
    const bool same = fileBytes(mine) == fileBytes(sent);
    std::filesystem::remove(mine);
    if (!same) {
        std::fprintf(stderr, "%s: the snapshot is of another scene (an older import?), preprocessing here\n",
                     name.c_str());
        return nullptr;
    }
    gpu::BlockingModel model = readBlockingSnapshot(snapshot.string());
    model.geometries = preparedGeometries(scene, model.geometryReports);
    return planner_tests::planPreprocessed(std::move(scene), std::move(model), up);
}

int runLDraw(const std::vector<std::string>& arguments)
{
    gpu::BlockingSettings settings;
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
        } else {
            files.push_back(arguments[i]);
        }
    }
    Table table({"file", "parts", "tris (soup)", "tris (closed)", "geometries", "repaired", "import", "catalog",
                 "T_prep", "T_plan", "steps", "stuck", "valid", "order agrees", "peak MiB"});
    for (const std::string& file : files) {
        const QString path = QString::fromStdString(file);
        try {
            model::ImportOptions soupOptions;
            soupOptions.volumetricRepair = false;
            const model::Assembly soup = model::importAssembly(path, soupOptions);
            const std::size_t soupTriangles = model::placedTriangleCount(soup);
            // The geometries welding leaves open or in several shells: those the import repairs.
            int repaired = 0;
            for (const model::Geometry& g : soup.geometries)
                repaired += !(g.preparation.closed && g.preparation.shells == 1);
            Stopwatch watch;
            const model::Assembly assembly = model::importAssembly(path);
            const double importSeconds = watch.seconds();
            std::fprintf(stderr, "%s: imported in %.1f s, preprocessing…\n", file.c_str(), importSeconds);
            const std::string name = file.substr(file.find_last_of('/') + 1);
            std::unique_ptr<planner_tests::PlannedExample> planned;
            if (!snapshots.empty())
                planned = plannedFromSnapshot(snapshots, name, model::blockingScene(assembly), assembly.up);
            const bool fromSnapshot = planned != nullptr;
            if (!planned)
                planned = planner_tests::planScene(model::blockingScene(assembly), assembly.up, settings);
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
            table.addRow({name, std::to_string(assembly.parts.size()), formatCount(double(soupTriangles)),
                          formatCount(double(model::placedTriangleCount(assembly))),
                          std::to_string(assembly.geometries.size()), std::to_string(repaired),
                          formatSeconds(importSeconds),
                          fromSnapshot ? std::string("-") : formatCount(double(s.catalogEntries)),
                          formatSeconds(s.secondsTotal) + (fromSnapshot ? " (snapshot)" : ""),
                          formatSeconds(planSeconds), std::to_string(result.steps.size()),
                          std::to_string(result.stuck.size()), valid, agrees, formatCount(peakMemoryMiB())});
            std::printf("%s", table.toString().c_str());  // after every model: long runs may be cut off
            std::fflush(stdout);
        } catch (const model::ImportError& error) {
            std::fprintf(stderr, "%s\n", error.what());
        }
    }
    return 0;
}

const bool registered = [] {
    benchmarks().push_back(
        {"ldraw", "[--broad R] [--dense R] [--no-validate] [--snapshots DIR] FILE...  LDraw models end to end",
         &runLDraw});
    return true;
}();

}  // namespace
}  // namespace unbolt::bench
