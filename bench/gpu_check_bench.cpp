// unbolt-bench gpu-check: the CUDA backend against the CPU backend, sample by sample (issue 8),
// on every small example, on randomized placements and on random clusters of the big examples
// (a full CPU run of the 4,193-part tower does not fit the device time). Prints one row per
// case and exits 1 when any sample differs.
#include "bench_table.h"
#include "example_scene.h"

#include "unbolt/examples/generators.h"
#include "unbolt/gpu/blocking_engine.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdio>
#include <random>

namespace unbolt::bench {
namespace {

struct CheckCase {
    std::string label;
    gpu::Scene scene;
};

// The `count` parts nearest to a random part (by centre): a random subset of a big model's pairs.
gpu::Scene cluster(const gpu::Scene& full, std::size_t count, std::mt19937& random)
{
    const std::uint32_t seed = std::uint32_t(random() % full.parts.size());
    std::vector<std::pair<double, std::uint32_t>> byDistance;
    const Eigen::Vector3d centre = gpu::worldBoundingBox(full, seed).min;
    for (std::uint32_t p = 0; p < full.parts.size(); ++p)
        byDistance.emplace_back((gpu::worldBoundingBox(full, p).min - centre).norm(), p);
    std::sort(byDistance.begin(), byDistance.end());
    gpu::Scene out;
    out.geometries = full.geometries;
    for (std::size_t i = 0; i < std::min(count, byDistance.size()); ++i)
        out.parts.push_back(full.parts[byDistance[i].second]);
    return out;
}

// Parts of an example's geometries at random positions and rotations, boxes kept apart.
gpu::Scene randomPlacements(const gpu::Scene& source, int parts, std::mt19937& random)
{
    gpu::Scene scene;
    scene.geometries = source.geometries;
    const double extent = gpu::worldBoundingBox(source).diagonal() * 0.3;
    std::uniform_real_distribution<double> position(-extent, extent);
    std::normal_distribution<double> gauss;
    for (int attempt = 0; attempt < 2000 && int(scene.parts.size()) < parts; ++attempt) {
        gpu::ScenePart part;
        part.geometry = std::uint32_t(random() % scene.geometries.size());
        part.rotation = Eigen::Quaterniond(gauss(random), gauss(random), gauss(random), gauss(random))
                            .normalized()
                            .toRotationMatrix();
        part.translation = {position(random), position(random), position(random)};
        scene.parts.push_back(part);
        const gpu::BoundingBox box = gpu::worldBoundingBox(scene, scene.parts.size() - 1);
        for (std::size_t other = 0; other + 1 < scene.parts.size(); ++other) {
            const gpu::BoundingBox o = gpu::worldBoundingBox(scene, other);
            if ((box.min.array() <= o.max.array()).all() && (o.min.array() <= box.max.array()).all()) {
                scene.parts.pop_back();
                break;
            }
        }
    }
    return scene;
}

std::vector<CheckCase> checkCases()
{
    std::vector<CheckCase> cases;
    for (const char* kind : {"container", "press", "valve", "wall", "interlock", "radial"})
        cases.push_back({kind, sceneFromExample(examples::generate(kind))});
    std::mt19937 random(2026);
    const gpu::Scene press = sceneFromExample(examples::generate("press"));
    for (int i = 0; i < 3; ++i)
        cases.push_back({"random press parts " + std::to_string(i), randomPlacements(press, 12, random)});
    for (const char* kind : {"studs", "tower", "engine"}) {
        const gpu::Scene full = sceneFromExample(examples::generate(kind));
        for (int i = 0; i < 2; ++i)
            cases.push_back({std::string(kind) + " cluster " + std::to_string(i), cluster(full, 40, random)});
    }
    return cases;
}

int runGpuCheck(const std::vector<std::string>& arguments)
{
    gpu::BlockingSettings settings;
    if (!arguments.empty()) {
        std::fprintf(stderr, "unbolt-bench gpu-check takes no arguments\n");
        return 2;
    }
    Table table({"case", "parts", "samples compared", "differing", "T_cpu", "T_cuda", "cpu/cuda", "GPU rays",
                 "trees built", "generation", "kernels", "transfers"});
    std::size_t differing = 0;
    for (const CheckCase& c : checkCases()) {
        gpu::BlockingSettings cpu = settings, cuda = settings;
        cpu.backend = gpu::BackendRequest::Cpu;
        cuda.backend = gpu::BackendRequest::Cuda;
        cuda.cpuBeforeCopying = false;  // every batch on the card
        cuda.deviceTreesAbove = 0;      // every Morton tree built there
        const gpu::BlockingModel a = gpu::preprocess(c.scene, cpu);
        const gpu::BlockingModel b = gpu::preprocess(c.scene, cuda);
        if (!b.backendNotice.empty())
            std::fprintf(stderr, "%s: %s\n", c.label.c_str(), b.backendNotice.c_str());
        if (b.statistics.backend != gpu::Backend::Cuda) {
            std::fprintf(stderr, "gpu-check: the CUDA backend is not available\n");
            return 2;
        }
        const gpu::StoreDifferences d = a.store.differences(b.store);
        differing += d.total();
        char ratio[32];
        std::snprintf(ratio, sizeof ratio, "%.1fx", a.statistics.secondsTotal / b.statistics.secondsTotal);
        table.addRow({c.label, std::to_string(c.scene.parts.size()), formatCount(double(d.compared)),
                      std::to_string(d.total()), formatSeconds(a.statistics.secondsTotal),
                      formatSeconds(b.statistics.secondsTotal), ratio, formatCount(double(b.statistics.gpuRays)),
                      std::to_string(b.statistics.gpuTrees), formatSeconds(b.statistics.gpuSecondsGeneration),
                      formatSeconds(b.statistics.gpuSecondsKernels), formatSeconds(b.statistics.gpuSecondsTransfer)});
        std::fprintf(stderr, "checked %s: %zu differing (broad %zu, dense %zu, depth %zu, dual %zu)\n", c.label.c_str(),
                     d.total(), d.broad, d.dense, d.depth, d.dual);
    }
    std::printf("%s", table.toString().c_str());
    std::printf("differing samples in all: %zu\n", differing);
    return differing == 0 ? 0 : 1;
}

const bool registered = [] {
    benchmarks().push_back(
        {"gpu-check", "CUDA against CPU, sample by sample, on examples and random cases", &runGpuCheck});
    return true;
}();

}  // namespace
}  // namespace unbolt::bench
