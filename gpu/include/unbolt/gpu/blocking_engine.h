// Preprocessing (DESIGN.md §2–§4): prepare and erode the geometries, build the catalog and the
// contact graph, generate each entry's C-space primitives and sample every pair's blocking.
#pragma once

#include "unbolt/gpu/backend.h"
#include "unbolt/gpu/blocking_store.h"
#include "unbolt/gpu/constellation_catalog.h"
#include "unbolt/gpu/contact_graph.h"
#include "unbolt/gpu/cspace_primitives.h"
#include "unbolt/gpu/prepared_geometry.h"
#include "unbolt/gpu/scene.h"
#include "unbolt/gpu/task_control.h"

#include <cmath>
#include <optional>
#include <string>
#include <vector>

namespace unbolt::gpu {

struct BlockingSettings {
    std::optional<double> epsilon;  // absolute; default from ErosionDefaults
    ErosionDefaults erosion;
    int broadResolution = 45;               // 0: broad sampling off
    int denseResolution = 33;               // r_d, odd ≥ 1: the centre sample is the principal axis
    double coneAngle = 2.0 * M_PI / 180.0;  // α in radians, in (0, π/2)
    int dualMidpoints = 64;                 // N; 0: dual sampling off
    bool catalog = true;
    PrimitiveOptions primitives;
    // Settle coverage samples through the obstacle's solid core or outside its bounds without
    // casting them (pair_sampling.h); off only to check that nothing changes.
    bool solidCores = true;
    std::optional<double> contactDelta;    // absolute; default 2ε + 1e-4·diagonal
    double catalogToleranceFactor = 1e-3;  // catalog tolerance = factor · ε
    BackendRequest backend = BackendRequest::Auto;
    // CUDA backend: an entry's rays are answered on the CPU until what they cost there would
    // reach what copying the entry's tree to the card costs (the answers are the same either
    // way: one entry of a hundred million primitives and a few thousand rays is not worth its
    // gigabytes of copies). Off, every batch goes to the card (the agreement check).
    bool cpuBeforeCopying = true;
    // Bytes the sampling stage lets large entries hold at once while they are built and sampled
    // (one still runs alone when it needs more); default half the machine's memory.
    std::optional<double> memoryBudget;
    // How many entries generate on threads of their own at once (PrimitiveOptions::
    // parallelCandidates); 0: no limit.
    int bigEntriesAtOnce = 4;
    // CUDA backend: entries whose trees are built in Morton order (few rays for their
    // primitives) and that have at least this many primitives get their primitives and tree
    // built on the card from the feature pairs the CPU finds, the same tree the CPU builds.
    std::size_t deviceTreesAbove = std::size_t(1) << 17;
};

// Why `settings` cannot be used (one sentence), or empty when they can. preprocess() throws
// std::invalid_argument with this sentence.
std::string settingsProblem(const BlockingSettings& settings);

// The dense and dual layout for `scene` (diameter: its world bounding-box diagonal).
MotionLayout motionLayout(const BlockingSettings& settings, const Scene& scene);

// Part `part`'s principal directions in the world frame: R·(its geometry's frame).
MotionAxes partAxes(const Scene& scene, const std::vector<PreparedGeometry>& geometries, std::uint32_t part);

// Two parts that overlap by more than the erosion: every direction reads blocked.
struct OverlapReport {
    std::uint32_t a = 0, b = 0;
    double depth = 0;  // estimated interpenetration of the original surfaces
};

struct GeometryReport {
    std::uint32_t geometry = 0;
    double epsilon = 0;  // the ε it was eroded by (after its cap and any retries)
    ErosionStatus status = ErosionStatus::Eroded;
    bool thin = false;  // thinner than 2ε at the assembly's ε
    std::string problem;
    // > 0: the per-vertex offset folded on the geometry itself, so it was eroded after an inward
    // simplification within this bound (simplifiedWithoutNewCrossings): the eroded mesh lies at
    // least `epsilon` inside the part and within about `epsilon + simplification` of it.
    double simplification = 0;
};

struct PreprocessStatistics {
    std::size_t parts = 0;
    std::size_t placedTriangles = 0;
    std::size_t catalogEntries = 0;
    std::size_t pairs = 0;
    double exhaustion = 0;
    std::size_t entriesWithPrimitives = 0;  // entries whose pairs needed their primitives
    std::size_t pairsSampled = 0;           // pairs with at least one candidate sample
    PrimitiveCounts primitivesCandidates;   // all feature pairs, over generated entries
    PrimitiveCounts primitivesKept;         // after the conservative filter and coplanar grouping
    std::size_t tiedFacePairs = 0;          // coplanar grouping: tied planar face pairs
    std::size_t coverPrimitives = 0;        // their cover primitives (in primitivesKept)
    // Summed over worker threads: primitive generation with its BVH, and ray casting.
    double threadSecondsGeneration = 0, threadSecondsRays = 0;
    // The longest generation of one entry's primitives with its BVH (wall time): what the
    // sampling stage cannot take less than.
    double longestEntrySeconds = 0;
    std::size_t longestEntryPrimitives = 0;
    // Summed over worker threads: waiting for memory before building a large entry.
    double threadSecondsMemoryWait = 0;
    // CUDA backend: copies and kernels summed over its streams, rays it answered, and the
    // entries' trees it built (their kernels and sorts in gpuSecondsGeneration).
    double gpuSecondsTransfer = 0, gpuSecondsKernels = 0, gpuSecondsGeneration = 0;
    std::size_t gpuRays = 0;
    std::size_t gpuTrees = 0, gpuTreePrimitives = 0;
    std::size_t gpuBatchesBeforeCopying = 0;  // answered on the CPU (BlockingSettings::cpuBeforeCopying)
    // Coverage and depth rays cast, and coverage samples settled without a cast: blocked by a
    // solid core, free outside the primitives' bounds.
    std::size_t raysCast = 0, raysByCore = 0, raysByBounds = 0;
    double secondsPreparation = 0, secondsCatalog = 0, secondsContacts = 0, secondsSampling = 0, secondsTotal = 0;
    Backend backend = Backend::Cpu;
};

struct BlockingModel {
    BlockingSettings settings;
    double epsilon = 0;
    double contactDelta = 0;
    std::vector<PreparedGeometry> geometries;
    std::vector<GeometryReport> geometryReports;
    ConstellationCatalog catalog;
    ContactGraph contacts;
    BlockingStore store;
    std::vector<OverlapReport> overlaps;
    PreprocessStatistics statistics;
    std::string backendNotice;
};

BlockingModel preprocess(const Scene& scene, const BlockingSettings& settings, TaskControl* control = nullptr);

// Preprocessing's preparation of geometry `geometry` of `scene` (DESIGN.md §2): a closed one is
// eroded per vertex by the largest ε that works of ε (capped per part by epsilonCap), halved up
// to three times, and the part's own need (ownEpsilon) where that is smaller still; where the
// offset folds at all of them, its inward simplification is eroded at the same steps; where that
// fails too it is left uneroded. One the scene says is already eroded is taken as it is, with
// that erosion recorded and no attempt; an open one is not eroded.
GeometryReport erodeGeometry(const Scene& scene, std::uint32_t geometry, double epsilon,
                             const ErosionDefaults& defaults, PreparedGeometry& prepared);

// The prepared geometry that `report` (from erodeGeometry) stands for, rebuilt without erosion
// attempts: how snapshots and reopened projects get exactly what preprocessing had.
PreparedGeometry prepareAsReported(const Scene& scene, const GeometryReport& report);

// The absolute tolerance within which pairs share a catalog entry: factor · ε (at least
// 1e-12 of the scene's diagonal). On-demand sampling shares pair BVHs by the same rule.
double catalogTolerance(const Scene& scene, double epsilon, double factor = BlockingSettings{}.catalogToleranceFactor);

// The broad blocking mask of `moving` against `blocker` computed directly from the prepared
// geometries, without catalog or store (for tests and on-demand checks).
SampleMask sampleBroadPair(const Scene& scene, const std::vector<PreparedGeometry>& geometries,
                           const CubeMapSampler& sampler, std::uint32_t moving, std::uint32_t blocker,
                           const PrimitiveOptions& options = {});

}  // namespace unbolt::gpu
