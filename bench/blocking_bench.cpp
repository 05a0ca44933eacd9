// unbolt-bench blocking: preprocessing of every example (and given models) with and without the
// constellation catalog, as the table of issue 7 asks.
#include "bench_table.h"
#include "example_scene.h"

#include "unbolt/examples/generators.h"
#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/gpu/large_buffer.h"
#include "unbolt/gpu/thread_pool.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <optional>
#include <string>

#ifdef UNBOLT_BENCH_SCENE_FILES
#include "blocking_snapshot.h"
#endif
#ifdef UNBOLT_BENCH_MODEL
#include "unbolt/model/assembly_import.h"
#include "unbolt/model/blocking_scene.h"
#endif

namespace unbolt::bench {
namespace {

// A case's scene and the contact tolerance its model asks for (none: the engine's default).
struct CaseScene {
    gpu::Scene scene;
    std::optional<double> contactDelta;
};

struct Case {
    std::string label;
    std::function<CaseScene()> scene;
};

struct Options {
    gpu::BlockingSettings settings;
    std::vector<Case> cases;
    bool withoutCatalog = true;
    double withoutCatalogPartLimit = 1200;  // the uncatalogued run of bigger cases takes too long
    std::string sceneFolder;                // --write-scenes: write each case's scene there instead
    std::string snapshotFolder;             // --write-snapshots: also write each case's preprocessing there
    std::string storeFolder;                // --write-stores: each case's serialized store, to compare builds
};

void usage()
{
    std::fprintf(
        stderr,
        "unbolt-bench blocking [--backend auto|cpu|cuda] [--broad R|off] [--dense R] [--alpha DEG]\n"
        "                      [--dual N|off] [--no-grouping] [--no-cores] [--catalog-only] [--memory-budget GB]\n"
        "                      [--big-entries N]  (entries generating on threads of their own at once; 0: all)\n"
        "                      [--device-trees-above N]  (CUDA: Morton trees of N primitives or more built on the "
        "card)\n"
        "                      [--case KIND[:NAME=VALUE,...]]... [--model FILE]... [--scene FILE]...\n"
        "                      [--write-scenes DIR]  (write the cases' scenes for another machine)\n"
        "                      [--write-snapshots DIR]  (and their preprocessing, for planning elsewhere)\n"
        "                      [--write-stores DIR]  (each case's serialized store, to compare builds)\n"
        "Without --case or --model: every example at its defaults, studs and tower at several sizes.\n");
}

Case exampleCase(const std::string& kind, const examples::Parameters& parameters, const std::string& label)
{
    return {label, [kind, parameters] {
                return CaseScene{sceneFromExample(examples::generate(kind, parameters)), std::nullopt};
            }};
}

std::vector<Case> defaultCases()
{
    std::vector<Case> cases;
    for (const examples::GeneratorSpec& spec : examples::generatorSpecs())
        if (spec.kind != "studs" && spec.kind != "tower")
            cases.push_back(exampleCase(spec.kind, {}, spec.kind));
    for (double layers : {5.0, 25.0})
        cases.push_back(exampleCase("studs", {{"layers", layers}}, "studs layers=" + std::to_string(int(layers))));
    for (double levels : {1.0, 3.0, 10.0})
        cases.push_back(exampleCase("tower", {{"levels", levels}}, "tower levels=" + std::to_string(int(levels))));
    return cases;
}

// The store's serialized bytes, so that two builds' stores can be compared byte for byte.
void writeStore(const std::string& path, const gpu::BlockingStore& store)
{
    std::ofstream file(path, std::ios::binary);
    store.serialize([&](std::span<const std::uint8_t> piece) {
        file.write(reinterpret_cast<const char*>(piece.data()), std::streamsize(piece.size()));
    });
    if (!file)
        std::fprintf(stderr, "could not write %s\n", path.c_str());
}

int runBlocking(const std::vector<std::string>& arguments)
{
    Options options;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& a = arguments[i];
        auto value = [&]() -> std::string {
            if (i + 1 >= arguments.size()) {
                usage();
                std::exit(2);
            }
            return arguments[++i];
        };
        if (a == "--backend") {
            const auto request = gpu::parseBackendRequest(value());
            if (!request)
                return usage(), 2;
            options.settings.backend = *request;
        } else if (a == "--broad") {
            const std::string v = value();
            options.settings.broadResolution = v == "off" ? 0 : std::atoi(v.c_str());
        } else if (a == "--dense") {
            options.settings.denseResolution = std::atoi(value().c_str());
        } else if (a == "--alpha") {
            options.settings.coneAngle = std::atof(value().c_str()) * M_PI / 180.0;
        } else if (a == "--dual") {
            const std::string v = value();
            options.settings.dualMidpoints = v == "off" ? 0 : std::atoi(v.c_str());
        } else if (a == "--no-grouping") {
            options.settings.primitives.groupCoplanar = false;
        } else if (a == "--no-cores") {
            options.settings.solidCores = false;
        } else if (a == "--memory-budget") {
            options.settings.memoryBudget = std::atof(value().c_str()) * 1e9;
        } else if (a == "--big-entries") {
            options.settings.bigEntriesAtOnce = std::atoi(value().c_str());
        } else if (a == "--device-trees-above") {
            options.settings.deviceTreesAbove = std::size_t(std::atoll(value().c_str()));
        } else if (a == "--write-stores") {
            options.storeFolder = value();
        } else if (a == "--catalog-only") {
            options.withoutCatalog = false;
        } else if (a == "--case") {
            const std::string v = value();
            const std::size_t colon = v.find(':');
            const std::string kind = v.substr(0, colon);
            options.cases.push_back(exampleCase(
                kind, colon == std::string::npos ? examples::Parameters{} : exampleParameters(v.substr(colon + 1)), v));
#ifdef UNBOLT_BENCH_SCENE_FILES
        } else if (a == "--scene") {
            const std::string file = value();
            options.cases.push_back({file.substr(file.find_last_of('/') + 1), [file] {
                                         SceneFile read = readSceneFile(file);
                                         return CaseScene{std::move(read.scene), read.contactDelta};
                                     }});
        } else if (a == "--write-scenes") {
            options.sceneFolder = value();
        } else if (a == "--write-snapshots") {
            options.snapshotFolder = value();
#endif
#ifdef UNBOLT_BENCH_MODEL
        } else if (a == "--model") {
            const std::string file = value();
            options.cases.push_back(
                {file.substr(file.find_last_of('/') + 1), [file, &options] {
                     const model::Assembly assembly = model::importAssembly(QString::fromStdString(file));
                     return CaseScene{model::blockingScene(assembly),
                                      model::blockingSettings(assembly, options.settings).contactDelta};
                 }});
#endif
        } else {
            return usage(), 2;
        }
    }
    if (options.cases.empty())
        options.cases = defaultCases();

    if (const std::string problem = gpu::settingsProblem(options.settings); !problem.empty()) {
        std::fprintf(stderr, "%s\n", problem.c_str());
        return 2;
    }
    Table table({"case", "parts", "triangles", "entries", "exhaustion", "prims before", "prims after", "reduction",
                 "tied faces", "T_prep", "gen / rays (thread-s)", "rays cast / core / bounds",
                 "GPU generation / kernels / copies", "T_prep no catalog", "ratio", "store", "peak MiB"});
    for (const Case& c : options.cases) {
        CaseScene caseScene;
        try {
            caseScene = c.scene();
        } catch (const std::exception& error) {
            std::fprintf(stderr, "%s: %s\n", c.label.c_str(), error.what());
            continue;
        }
        const gpu::Scene& scene = caseScene.scene;
        gpu::BlockingSettings settings = options.settings;
        if (!settings.contactDelta)
            settings.contactDelta = caseScene.contactDelta;
#ifdef UNBOLT_BENCH_SCENE_FILES
        if (!options.sceneFolder.empty()) {
            const std::string path = options.sceneFolder + "/" + c.label + ".scene";
            const std::size_t parts = scene.parts.size();
            writeSceneFile(path, {std::move(caseScene.scene), caseScene.contactDelta});
            std::fprintf(stderr, "wrote %s (%zu parts)\n", path.c_str(), parts);
            continue;
        }
#endif
        resetPeakMemory();
        const gpu::BlockingModel model = gpu::preprocess(scene, settings);
        const double peak = peakMemoryMiB();
        if (!model.backendNotice.empty())
            std::fprintf(stderr, "%s\n", model.backendNotice.c_str());
#ifdef UNBOLT_BENCH_SCENE_FILES
        if (!options.snapshotFolder.empty()) {  // named as `unbolt-bench ldraw --snapshots` looks for it
            const std::string name = c.label.ends_with(".scene") ? c.label.substr(0, c.label.size() - 6) : c.label;
            writeBlockingSnapshot(options.snapshotFolder + "/" + name + ".snapshot", model);
        }
#endif
        const gpu::PreprocessStatistics& s = model.statistics;
        std::string without = "-", ratio = "-";
        if (options.withoutCatalog && double(s.parts) <= options.withoutCatalogPartLimit) {
            gpu::BlockingSettings off = settings;
            off.catalog = false;
            const gpu::BlockingModel uncatalogued = gpu::preprocess(scene, off);
            without = formatSeconds(uncatalogued.statistics.secondsTotal);
            char text[32];
            std::snprintf(text, sizeof text, "%.2fx", uncatalogued.statistics.secondsTotal / s.secondsTotal);
            ratio = text;
            if (!uncatalogued.store.equivalent(model.store))
                std::fprintf(stderr, "%s: catalog on and off disagree!\n", c.label.c_str());
        }
        char exhaustion[32], reduction[32], split[64], gpuSplit[96] = "-";
        if (s.backend == gpu::Backend::Cuda)
            std::snprintf(gpuSplit, sizeof gpuSplit, "%.2f / %.2f / %.2f s (%zu trees, %zu batches on CPU)",
                          s.gpuSecondsGeneration, s.gpuSecondsKernels, s.gpuSecondsTransfer, s.gpuTrees,
                          s.gpuBatchesBeforeCopying);
        std::snprintf(split, sizeof split, "%.1f / %.1f", s.threadSecondsGeneration, s.threadSecondsRays);
        std::snprintf(exhaustion, sizeof exhaustion, "%.3f%%", 100 * s.exhaustion);
        std::snprintf(
            reduction, sizeof reduction, "%.1fx",
            s.primitivesKept.total() ? double(s.primitivesCandidates.total()) / double(s.primitivesKept.total()) : 0.0);
        table.addRow({c.label, std::to_string(s.parts), formatCount(double(s.placedTriangles)),
                      formatCount(double(s.catalogEntries)), exhaustion,
                      formatCount(double(s.primitivesCandidates.total())),
                      formatCount(double(s.primitivesKept.total())), reduction, formatCount(double(s.tiedFacePairs)),
                      formatSeconds(s.secondsTotal), split,
                      formatCount(double(s.raysCast)) + " / " + formatCount(double(s.raysByCore)) + " / " +
                          formatCount(double(s.raysByBounds)),
                      gpuSplit, without, ratio, formatCount(double(model.store.byteSize())) + "B", formatCount(peak)});
        if (!options.storeFolder.empty())
            writeStore(options.storeFolder + "/" + c.label + ".store", model.store);
        const gpu::StoreSizes sizes = model.store.sizes();
        std::fprintf(
            stderr,
            "done: %s (%.2f s: preparation %.2f, catalog %.2f, contacts %.2f, sampling %.2f, longest entry "
            "%.2f (%s primitives), memory waits %.1f thread-s, %u cores, big buffers reused %zu times, %zu trees "
            "of %s primitives on the device; store: "
            "broad %sB in %zu pairs, dense %sB, depth %sB, dual %sB)\n",
            c.label.c_str(), s.secondsTotal, s.secondsPreparation, s.secondsCatalog, s.secondsContacts,
            s.secondsSampling, s.longestEntrySeconds, formatCount(double(s.longestEntryPrimitives)).c_str(),
            s.threadSecondsMemoryWait, gpu::usableCores(), gpu::reusedBlocks().reuses, s.gpuTrees,
            formatCount(double(s.gpuTreePrimitives)).c_str(), formatCount(double(sizes.broad)).c_str(),
            model.store.storedPairs(), formatCount(double(sizes.dense)).c_str(),
            formatCount(double(sizes.depth)).c_str(), formatCount(double(sizes.dual)).c_str());
    }
    std::printf("%s", table.toString().c_str());
    return 0;
}

const bool registered = [] {
    benchmarks().push_back({"blocking", "[options]  preprocessing table of every example (see --help)", &runBlocking});
    return true;
}();

}  // namespace
}  // namespace unbolt::bench
