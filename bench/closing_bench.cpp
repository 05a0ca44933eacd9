// unbolt-bench closing FILE [--entries N] [--generate N]: the closed copies of a model's open
// parts (bench/SAW_NOTES.md): per open geometry its triangles before and after, voxel and
// deviation; then the catalog entries with the most candidate feature pairs, and the primitives
// of the first few of them (generation is memory-hungry on big copies, so it is opt-in).
#include "bench_table.h"

#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/gpu/cspace_primitives.h"
#include "unbolt/model/assembly_import.h"
#include "unbolt/model/blocking_scene.h"

#include <QString>

#include <algorithm>
#include <cstdio>
#include <numeric>

namespace unbolt::bench {
namespace {

void printClosings(const model::Assembly& assembly, double importSeconds)
{
    std::vector<int> instances(assembly.geometries.size(), 0);
    for (const model::Part& part : assembly.parts)
        ++instances[std::size_t(part.geometry)];
    Table table({"geometry", "parts", "diagonal", "original tris", "closed tris", "voxel", "deviation", "% of diag"});
    double placedOriginal = 0, placedClosed = 0, placedAll = 0;
    for (std::size_t g = 0; g < assembly.geometries.size(); ++g) {
        const model::Geometry& geometry = assembly.geometries[g];
        const double original = double(geometry.mesh.triangles.size());
        placedAll += instances[g] * double(model::blockingMesh(geometry).triangles.size());
        if (geometry.preparation.closed)
            continue;
        const double closed = double(geometry.blockingMesh.triangles.size());
        const double diagonal = gpu::boundingBox(geometry.mesh).diagonal();
        char voxel[32], deviation[32], share[32];
        std::snprintf(voxel, sizeof voxel, "%.3f", geometry.closingVoxel);
        std::snprintf(deviation, sizeof deviation, "%.3f", geometry.closingDeviation);
        std::snprintf(share, sizeof share, "%.2f", 100 * geometry.closingDeviation / diagonal);
        table.addRow({geometry.name.toStdString(), std::to_string(instances[g]), formatCount(diagonal),
                      formatCount(original), closed > 0 ? formatCount(closed) : "open", voxel, deviation, share});
        placedOriginal += instances[g] * original;
        placedClosed += instances[g] * (closed > 0 ? closed : original);
    }
    std::printf("%s", table.toString().c_str());
    std::printf("open parts, placed triangles: %s original, %s as the engine sees them; all parts %s; import %s\n\n",
                formatCount(placedOriginal).c_str(), formatCount(placedClosed).c_str(), formatCount(placedAll).c_str(),
                formatSeconds(importSeconds).c_str());
}

void printBiggestEntries(const model::Assembly& assembly, std::size_t entryCount, std::size_t generateCount)
{
    gpu::BlockingSettings settings;
    settings.backend = gpu::BackendRequest::Cpu;
    settings.broadResolution = 0;  // prepares the geometries and the catalog only
    settings.dualMidpoints = 0;
    const gpu::BlockingModel model = gpu::preprocess(model::blockingScene(assembly), settings);
    const std::vector<gpu::CatalogEntry>& entries = model.catalog.entries();
    const auto candidates = [&](std::size_t e) {
        return gpu::featurePairCount(model.geometries[entries[e].geometryA], model.geometries[entries[e].geometryB]);
    };
    std::vector<std::size_t> order(entries.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t x, std::size_t y) { return candidates(x) > candidates(y); });
    double total = 0;
    for (std::size_t e = 0; e < entries.size(); ++e)
        total += candidates(e) * entries[e].pairCount;
    Table table({"entry", "moving", "static", "pairs", "candidates", "primitives"});
    for (std::size_t k = 0; k < std::min(entryCount, order.size()); ++k) {
        const gpu::CatalogEntry& entry = entries[order[k]];
        std::string primitives = "-";
        if (k < generateCount)
            primitives = formatCount(
                double(gpu::generatePrimitives(model.geometries[entry.geometryA], model.geometries[entry.geometryB],
                                               entry.relativeRotation, settings.primitives)
                           .primitives.size()));
        table.addRow({std::to_string(order[k]), assembly.geometries[entry.geometryA].name.toStdString(),
                      assembly.geometries[entry.geometryB].name.toStdString(), std::to_string(entry.pairCount),
                      formatCount(candidates(order[k])), primitives});
    }
    std::printf("%s", table.toString().c_str());
    std::printf("candidate feature pairs over all pairs: %s\n", formatCount(total).c_str());
}

int runClosing(const std::vector<std::string>& arguments)
{
    std::string file;
    std::size_t entryCount = 0, generateCount = 0;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const bool hasValue = i + 1 < arguments.size();
        if (arguments[i] == "--entries" && hasValue)
            entryCount = std::size_t(std::atoi(arguments[++i].c_str()));
        else if (arguments[i] == "--generate" && hasValue)
            generateCount = std::size_t(std::atoi(arguments[++i].c_str()));
        else
            file = arguments[i];
    }
    if (file.empty()) {
        std::fprintf(stderr, "unbolt-bench closing FILE [--entries N] [--generate N]\n");
        return 2;
    }
    try {
        const Stopwatch watch;
        const model::Assembly assembly = model::importAssembly(QString::fromStdString(file));
        printClosings(assembly, watch.seconds());
        if (entryCount > 0)
            printBiggestEntries(assembly, entryCount, generateCount);
    } catch (const model::ImportError& error) {
        std::fprintf(stderr, "%s\n", error.what());
        return 1;
    }
    return 0;
}

const bool registered = [] {
    benchmarks().push_back(
        {"closing", "FILE [--entries N] [--generate N]  closed copies of open parts, biggest entries", &runClosing});
    return true;
}();

}  // namespace
}  // namespace unbolt::bench
