// Dense cone samples generated where they are cast (DESIGN.md §3–4): a ConeJob of a few hundred
// bytes stands for every sample of one principal direction of one pair, instead of one RayQuery
// per sample planned on the host and copied to the device. Both backends run sampleCone() for
// each sample: the direction, the silhouette test, the root-box and solid-core shortcuts and the
// traversal, the same double operations in the same order (no FMA), so the CPU and the CUDA
// backend set the same bits. Free of Eigen so that nvcc compiles it for the device.
#pragma once

#include "unbolt/gpu/bvh_traversal.h"

#include <cmath>
#include <cstdint>
#include <math.h>

namespace unbolt::gpu {

// The coverage shortcuts of a catalog entry (see RayShortcuts in pair_sampling.h) in plain
// arrays: rays that miss the BVH's root box are free, rays through the obstacle's solid core
// are blocked.
struct ConeShortcuts {
    bool enabled = false;  // off: every sample inside the silhouette is cast
    bool hasRoot = false;  // enabled without a root: the BVH is empty and every ray misses
    PrimitiveBvhNode root{};
    bool hasCore = false;
    double coreCentre[3] = {0, 0, 0};
    double coreToBox[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};  // rows: the box axes
    double coreHalf[3] = {0, 0, 0};
};

// The samples of one cone in the entry frame: direction = normalize(axis + u·tangentU +
// v·tangentV) for the layout's (u, v) cells, the axis itself for u = v = 0.
struct ConeJob {
    double origin[3];
    double axis[3], tangentU[3], tangentV[3];
    bool hasSphere;  // false: no silhouette test
    double sphereCentre[3];
    double sphereRadius;
    std::uint32_t firstWord;  // where the cone's mask words start in its batch
};

// What a batch of cones counted: samples cast, settled by the solid core, settled free by the
// root box (samples outside the silhouette are not counted).
struct ConeCounts {
    unsigned long long cast = 0, byCore = 0, byBounds = 0;
};

enum class ConeOutcome : std::uint8_t { Outside, MissedBounds, Core, Cast };

UNBOLT_HOST_DEVICE inline void coneDirection(const ConeJob& job, double u, double v, double d[3])
{
    if (u == 0 && v == 0) {
        for (int k = 0; k < 3; ++k)
            d[k] = job.axis[k];
        return;
    }
    double x[3];
    for (int k = 0; k < 3; ++k)
        x[k] = job.axis[k] + u * job.tangentU[k] + v * job.tangentV[k];
    const double norm = sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]);
    for (int k = 0; k < 3; ++k)
        d[k] = x[k] / norm;
}

// rayMeetsSphere of pair_sampling.h on plain arrays (the padded radius included).
UNBOLT_HOST_DEVICE inline bool coneRayMeetsSphere(const ConeJob& job, const double d[3])
{
    const double offset[3] = {job.sphereCentre[0] - job.origin[0], job.sphereCentre[1] - job.origin[1],
                              job.sphereCentre[2] - job.origin[2]};
    const double distance = sqrt(offset[0] * offset[0] + offset[1] * offset[1] + offset[2] * offset[2]);
    const double radius = job.sphereRadius * (1 + 1e-9) + 1e-12 * distance;
    double t = offset[0] * d[0] + offset[1] * d[1] + offset[2] * d[2];
    t = t > 0 ? t : 0;
    double squared = 0;
    for (int k = 0; k < 3; ++k) {
        const double r = offset[k] - t * d[k];
        squared += r * r;
    }
    return squared <= radius * radius;
}

// rayCrossesCore of solid_core.h on plain arrays.
UNBOLT_HOST_DEVICE inline bool coneRayCrossesCore(const ConeShortcuts& s, const double origin[3], const double d[3])
{
    const double rel[3] = {origin[0] - s.coreCentre[0], origin[1] - s.coreCentre[1], origin[2] - s.coreCentre[2]};
    double enter = 0, leave = HUGE_VAL;
    for (int k = 0; k < 3; ++k) {
        const double* row = s.coreToBox[k];
        const double o = row[0] * rel[0] + row[1] * rel[1] + row[2] * rel[2];
        const double dk = row[0] * d[0] + row[1] * d[1] + row[2] * d[2];
        const double half = s.coreHalf[k];
        if (dk == 0) {
            if ((o < 0 ? -o : o) >= half)
                return false;
            continue;
        }
        double a = (-half - o) / dk, b = (half - o) / dk;
        if (a > b) {
            const double swap = a;
            a = b;
            b = swap;
        }
        enter = enter < a ? a : enter;
        leave = b < leave ? b : leave;
    }
    return leave > enter;
}

// One dense sample: whether it is blocked, and how it was settled.
UNBOLT_HOST_DEVICE inline bool sampleCone(const PrimitiveBvhNode* nodes, const PackedPrimitive* primitives,
                                          bool emptyBvh, const ConeShortcuts& shortcuts, const ConeJob& job, double u,
                                          double v, ConeOutcome& outcome)
{
    double d[3];
    coneDirection(job, u, v, d);
    if (job.hasSphere && !coneRayMeetsSphere(job, d)) {
        outcome = ConeOutcome::Outside;
        return false;
    }
    if (shortcuts.enabled) {
        double inverse[3];
        for (int k = 0; k < 3; ++k)
            inverse[k] = 1.0 / d[k];
        if (!shortcuts.hasRoot || !rayMeetsNode(shortcuts.root, job.origin, d, inverse, HUGE_VAL)) {
            outcome = ConeOutcome::MissedBounds;
            return false;
        }
        if (shortcuts.hasCore && coneRayCrossesCore(shortcuts, job.origin, d)) {
            outcome = ConeOutcome::Core;
            return true;
        }
    }
    outcome = ConeOutcome::Cast;
    if (emptyBvh)
        return false;
    return traverseBvh(nodes, primitives, job.origin, d, HUGE_VAL, Culling::Coverage, false, HUGE_VAL) < HUGE_VAL;
}

}  // namespace unbolt::gpu
