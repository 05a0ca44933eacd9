// unbolt-bench ldraw [--broad R] [--dense R] [--no-validate] FILE...: LDraw models through the whole
// pipeline: import (with the parts' closing), triangles before and after closing, catalog
// entries, preprocessing and plan time, whether the plan passes the test suite's validator
// (collision and stability, exact oracle), and the plan against the official building steps.
#include "bench_table.h"
#include "planned_example.h"

#include "unbolt/model/assembly_import.h"
#include "unbolt/model/assembly_info.h"
#include "unbolt/model/blocking_scene.h"
#include "unbolt/model/official_order.h"

#include <QString>

#include <memory>

#include <cstdio>
#include <cstdlib>

namespace unbolt::bench {
namespace {

int runLDraw(const std::vector<std::string>& arguments)
{
    gpu::BlockingSettings settings;
    bool validate = true;
    std::vector<std::string> files;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        if ((arguments[i] == "--broad" || arguments[i] == "--dense") && i + 1 < arguments.size()) {
            (arguments[i] == "--broad" ? settings.broadResolution : settings.denseResolution) =
                std::atoi(arguments[++i].c_str());
        } else if (arguments[i] == "--no-validate") {
            validate = false;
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
            const std::unique_ptr<planner_tests::PlannedExample> planned =
                planner_tests::planScene(model::blockingScene(assembly), assembly.up, settings);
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
            table.addRow({file.substr(file.find_last_of('/') + 1), std::to_string(assembly.parts.size()),
                          formatCount(double(soupTriangles)), formatCount(double(model::placedTriangleCount(assembly))),
                          std::to_string(assembly.geometries.size()), std::to_string(repaired),
                          formatSeconds(importSeconds), formatCount(double(s.catalogEntries)),
                          formatSeconds(s.secondsTotal), formatSeconds(planSeconds),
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

const bool registered = [] {
    benchmarks().push_back(
        {"ldraw", "[--broad R] [--dense R] [--no-validate] FILE...  LDraw models end to end", &runLDraw});
    return true;
}();

}  // namespace
}  // namespace unbolt::bench
