// unbolt-bench bvh: the generation stage alone (convolution primitives and the entry's BVH) on
// the biggest catalog entries of one case, on one thread (with --threads, as preprocessing runs
// it: big entries on threads of their own), the best of a few repetitions: what a busy machine
// still measures steadily. Each tree's checksum tells two builds' trees apart.
#include "bench_table.h"
#include "example_scene.h"

#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/gpu/cspace_primitives.h"
#include "unbolt/gpu/primitive_bvh.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <limits>
#include <string>

namespace unbolt::bench {
namespace {

// FNV-1a over the fields (not the padding) of the tree's nodes and primitives.
class Checksum {
public:
    template <typename T>
    void add(const T& value)
    {
        unsigned char bytes[sizeof(T)];
        std::memcpy(bytes, &value, sizeof(T));
        for (unsigned char b : bytes)
            m_hash = (m_hash ^ b) * 1099511628211ULL;
    }
    std::uint64_t value() const { return m_hash; }

private:
    std::uint64_t m_hash = 14695981039346656037ULL;
};

std::uint64_t treeChecksum(const gpu::PrimitiveBvh& bvh)
{
    Checksum sum;
    for (const gpu::PrimitiveBvhNode& node : bvh.nodes()) {
        sum.add(node.lo);
        sum.add(node.hi);
        sum.add(node.first);
        sum.add(node.count);
    }
    for (const gpu::PackedPrimitive& p : bvh.primitives()) {
        sum.add(p.corners);
        sum.add(p.normal);
        sum.add(p.cornerCount);
        sum.add(p.twoSided);
    }
    return sum.value();
}

// The best time of `repetitions` runs of `work`.
template <typename Work>
double bestOf(int repetitions, Work work)
{
    double best = std::numeric_limits<double>::infinity();
    for (int r = 0; r < repetitions; ++r) {
        const Stopwatch watch;
        work();
        best = std::min(best, watch.seconds());
    }
    return best;
}

struct BuildTimes {
    double seconds;
    std::uint64_t checksum;
};

BuildTimes timedBuild(const gpu::EntryPrimitives& generated, gpu::BvhBuild build, std::size_t parallelAbove,
                      int repetitions)
{
    std::uint64_t checksum = 0;
    double seconds = std::numeric_limits<double>::infinity();
    for (int r = 0; r < repetitions; ++r) {
        gpu::LargeVector<gpu::CSpacePrimitive> copy = generated.primitives;
        const Stopwatch watch;
        const gpu::PrimitiveBvh bvh(std::move(copy), build, parallelAbove);
        seconds = std::min(seconds, watch.seconds());
        checksum = treeChecksum(bvh);
    }
    return {seconds, checksum};
}

std::string hex(std::uint64_t value)
{
    char text[24];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(value));
    return text;
}

int runBvh(const std::vector<std::string>& arguments)
{
    std::string kind = "engine", parameters = "cylinders=1";
    std::size_t entryCount = 16;
    int repetitions = 3;
    bool onThreads = false;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& a = arguments[i];
        const bool valued = i + 1 < arguments.size();
        if (a == "--threads") {
            onThreads = true;
        } else if (a == "--case" && valued) {
            const std::string& v = arguments[++i];
            const std::size_t colon = v.find(':');
            kind = v.substr(0, colon);
            parameters = colon == std::string::npos ? std::string() : v.substr(colon + 1);
        } else if (a == "--entries" && valued) {
            entryCount = std::size_t(std::atoi(arguments[++i].c_str()));
        } else if (a == "--repetitions" && valued) {
            repetitions = std::max(1, std::atoi(arguments[++i].c_str()));
        }
    }
    // Preprocessing without samples prepares the geometries and the catalog.
    gpu::BlockingSettings settings;
    settings.backend = gpu::BackendRequest::Cpu;
    settings.broadResolution = 0;
    settings.dualMidpoints = 0;
    const gpu::Scene scene = sceneFromExample(examples::generate(kind, exampleParameters(parameters)));
    const gpu::BlockingModel model = gpu::preprocess(scene, settings);
    gpu::PrimitiveOptions options = settings.primitives;
    std::size_t parallelAbove = gpu::PrimitiveBvh::kParallelAbove;
    if (!onThreads) {
        options.parallelCandidates = std::numeric_limits<double>::infinity();
        parallelAbove = std::numeric_limits<std::size_t>::max();
    }
    const std::vector<gpu::CatalogEntry>& entries = model.catalog.entries();
    const auto candidates = [&](const gpu::CatalogEntry& e) {
        return gpu::featurePairCount(model.geometries[e.geometryA], model.geometries[e.geometryB]);
    };
    std::vector<std::size_t> order(entries.size());
    for (std::size_t e = 0; e < order.size(); ++e)
        order[e] = e;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t x, std::size_t y) { return candidates(entries[x]) > candidates(entries[y]); });
    order.resize(std::min(order.size(), entryCount));

    Table table({"entry", "primitives", "generation", "surface-area tree", "Morton tree", "checksums"});
    double generationTotal = 0, surfaceAreaTotal = 0, mortonTotal = 0;
    std::size_t primitiveTotal = 0;
    for (const std::size_t e : order) {
        const gpu::CatalogEntry& entry = entries[e];
        const gpu::PreparedGeometry &a = model.geometries[entry.geometryA], &b = model.geometries[entry.geometryB];
        gpu::EntryPrimitives generated;
        const double generation =
            bestOf(repetitions, [&] { generated = gpu::generatePrimitives(a, b, entry.relativeRotation, options); });
        const BuildTimes surfaceArea = timedBuild(generated, gpu::BvhBuild::SurfaceArea, parallelAbove, repetitions);
        const BuildTimes morton = timedBuild(generated, gpu::BvhBuild::Morton, parallelAbove, repetitions);
        generationTotal += generation;
        surfaceAreaTotal += surfaceArea.seconds;
        mortonTotal += morton.seconds;
        primitiveTotal += generated.primitives.size();
        table.addRow({std::to_string(e), formatCount(double(generated.primitives.size())), formatSeconds(generation),
                      formatSeconds(surfaceArea.seconds), formatSeconds(morton.seconds),
                      hex(surfaceArea.checksum) + " " + hex(morton.checksum)});
    }
    table.addRow({"all", formatCount(double(primitiveTotal)), formatSeconds(generationTotal),
                  formatSeconds(surfaceAreaTotal), formatSeconds(mortonTotal), ""});
    std::printf("%s", table.toString().c_str());
    return 0;
}

const bool registered = [] {
    benchmarks().push_back({"bvh",
                            "[--case KIND[:NAME=VALUE,...]] [--entries N] [--repetitions R] [--threads]  "
                            "generation and BVH build of the biggest entries, one thread (or as preprocessing does)",
                            &runBvh});
    return true;
}();

}  // namespace
}  // namespace unbolt::bench
