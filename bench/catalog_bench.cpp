// unbolt-bench catalog: the constellation catalog of one case built on one thread and on the
// shared pool (as preprocessing builds it), the best of a few repetitions, and whether the two
// catalogs are the same entry for entry and pair for pair.
#include "bench_table.h"
#include "example_scene.h"

#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/gpu/constellation_catalog.h"
#include "unbolt/gpu/erosion.h"
#include "unbolt/gpu/thread_pool.h"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <string>

namespace unbolt::bench {
namespace {

bool sameCatalog(const gpu::ConstellationCatalog& x, const gpu::ConstellationCatalog& y)
{
    if (x.entries().size() != y.entries().size())
        return false;
    for (std::size_t e = 0; e < x.entries().size(); ++e) {
        const gpu::CatalogEntry &p = x.entries()[e], &q = y.entries()[e];
        if (p.geometryA != q.geometryA || p.geometryB != q.geometryB || p.relativeRotation != q.relativeRotation ||
            p.pairCount != q.pairCount)
            return false;
    }
    const auto parts = std::uint32_t(x.partCount());
    for (std::uint32_t a = 0; a < parts; ++a)
        for (std::uint32_t b = a + 1; b < parts; ++b) {
            const gpu::PairConstellation p = x.constellationOf(a, b), q = y.constellationOf(a, b);
            if (p.entry != q.entry || p.reversed != q.reversed)
                return false;
        }
    return true;
}

int runCatalog(const std::vector<std::string>& arguments)
{
    std::string kind = "tower", parameters;
    int repetitions = 3;
    for (std::size_t i = 0; i < arguments.size(); ++i) {
        const std::string& a = arguments[i];
        const bool valued = i + 1 < arguments.size();
        if (a == "--case" && valued) {
            const std::string& v = arguments[++i];
            const std::size_t colon = v.find(':');
            kind = v.substr(0, colon);
            parameters = colon == std::string::npos ? std::string() : v.substr(colon + 1);
        } else if (a == "--repetitions" && valued) {
            repetitions = std::max(1, std::atoi(arguments[++i].c_str()));
        }
    }
    const gpu::Scene scene = sceneFromExample(examples::generate(kind, exampleParameters(parameters)));
    std::vector<const gpu::TriangleMesh*> meshes;
    for (const gpu::TriangleMesh& mesh : scene.geometries)
        meshes.push_back(&mesh);
    const double epsilon = gpu::defaultEpsilon(gpu::worldBoundingBox(scene).diagonal(), meshes);
    const gpu::CatalogOptions options{gpu::catalogTolerance(scene, epsilon)};

    gpu::ThreadPool& pool = gpu::ThreadPool::shared();
    gpu::ConstellationCatalog one, many;
    double oneSeconds = std::numeric_limits<double>::infinity(), manySeconds = oneSeconds;
    for (int r = 0; r < repetitions; ++r) {
        Stopwatch watch;
        one = gpu::ConstellationCatalog::build(scene, options);
        oneSeconds = std::min(oneSeconds, watch.seconds());
        watch = Stopwatch();
        many = gpu::ConstellationCatalog::build(scene, options, &pool);
        manySeconds = std::min(manySeconds, watch.seconds());
    }
    Table table({"case", "parts", "pairs", "entries", "1 thread", std::to_string(pool.size()) + " threads", "same"});
    table.addRow({kind + (parameters.empty() ? "" : ":" + parameters), std::to_string(scene.parts.size()),
                  formatCount(double(one.pairCount())), formatCount(double(one.entries().size())),
                  formatSeconds(oneSeconds), formatSeconds(manySeconds), sameCatalog(one, many) ? "yes" : "NO"});
    std::printf("%s", table.toString().c_str());
    return 0;
}

const bool registered = [] {
    benchmarks().push_back({"catalog",
                            "[--case KIND[:NAME=VALUE,...]] [--repetitions R]  the constellation catalog on one "
                            "thread and on the pool",
                            &runCatalog});
    return true;
}();

}  // namespace
}  // namespace unbolt::bench
