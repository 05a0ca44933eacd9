// Dense, depth and dual sampling of one ordered pair against one BVH of C-space primitives,
// with the silhouette tests that skip samples outside the obstacle's bounding sphere. Shared by
// preprocessing (grouped by catalog entry) and on-demand sampling of fused groups.
#pragma once

#include "unbolt/gpu/cone_sampling.h"
#include "unbolt/gpu/motion_queries.h"
#include "unbolt/gpu/prepared_geometry.h"
#include "unbolt/gpu/primitive_bvh.h"
#include "unbolt/gpu/scene.h"
#include "unbolt/gpu/solid_core.h"

#include <limits>
#include <optional>

namespace unbolt::gpu {

// Rays of a moving part against a static one in a catalog entry's frame (the local frame of
// the part the entry was built moving). A world displacement p + t·d of the moving part is the
// entry ray origin + toEntry·p + t·toEntry·d; toEntry = R_mᵀ, or −R_mᵀ when the moving part is
// the entry's static one (C_BA = −C_AB).
struct PairFrame {
    Eigen::Vector3d origin;
    Eigen::Matrix3d toEntry;
};

// entryMoving/entryFixed: the parts in the roles the entry was built for; asFixed: the part
// that actually moves is entryFixed.
PairFrame pairFrame(const Scene& scene, std::uint32_t entryMoving, std::uint32_t entryFixed, bool asFixed = false);

// A sphere around C_K = K·G_B ⊖ G_A in the entry frame.
struct Sphere {
    Eigen::Vector3d centre;
    double radius;
};

Sphere obstacleSphere(const PreparedGeometry& a, const PreparedGeometry& b, const Eigen::Matrix3d& k);

// Conservative silhouette tests (unit directions): false only when nothing can meet the sphere.
bool coneMeetsSphere(const Sphere& sphere, const Eigen::Vector3d& origin, const Eigen::Vector3d& axis,
                     double halfAngle);
bool rayMeetsSphere(const Sphere& sphere, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction,
                    double maxT = std::numeric_limits<double>::infinity());
// The half-strip {origin + s·a + t·b : s ∈ [s0, s1], t ≥ 0} (a ⊥ b).
bool stripMeetsSphere(const Sphere& sphere, const Eigen::Vector3d& origin, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b, double s0, double s1);

// Uncompressed dense, depth and dual results of one moving unit against one blocker.
struct MotionMasks {
    std::array<SampleMask, 6> dense;
    std::array<double, 6> depth;
    SampleMask dual;

    explicit MotionMasks(const MotionLayout& layout);
    void merge(const MotionMasks& other);  // OR the masks, min the depths
    DirectedBlocking compact(std::uint32_t blocker) const;
};

// Whether any dense, depth or dual sample of a unit with `axes` can meet the sphere.
bool motionCandidates(const Sphere& sphere, const PairFrame& frame, const MotionLayout& layout, const MotionAxes& axes);

// The rays of one catalog entry's pairs, cast in batches by either backend (both run
// answerRay() of bvh_traversal.h) and then applied to the masks they were planned for.
struct RayTarget {
    enum Kind : std::uint8_t { Broad, Dense, DepthFirst, DepthAny, Dual };
    Kind kind;
    std::uint8_t axis;     // Dense, DepthFirst, DepthAny
    std::uint32_t record;  // index of the broad mask or of the MotionMasks
    std::uint32_t sample;  // Broad, Dense: the sample; Dual: the dual sample id
};

// What settles a coverage sample while it is planned, so that it is never cast: a ray that
// misses the BVH's root box hits nothing (the traversal's own first test, so the answer is the
// same), and a ray through the obstacle's solid core is blocked (solid_core.h). Depth rays are
// always cast.
struct RayShortcuts {
    const PrimitiveBvhNode* root = nullptr;  // null: the BVH is empty and every ray misses
    std::optional<CoreBox> core;
};

// The shortcuts in the plain form the cone samplers of both backends read.
ConeShortcuts coneShortcuts(const RayShortcuts* shortcuts);

// Single rays (broad, depth, dual) planned on the host one query each, and dense cones planned
// as one ConeJob each whose samples the executor generates (cone_sampling.h).
struct RayPlan {
    std::vector<RayQuery> queries;
    std::vector<RayTarget> targets;
    const RayShortcuts* shortcuts = nullptr;  // none: every ray is cast
    std::vector<RayTarget> blocked;           // settled by the core
    std::size_t missedBounds = 0;             // settled free by the root box

    // Cones: coneTargets[i] (kind Dense, its record and axis) receives the mask words
    // [cones[i].firstWord, + coneWords) of the cone answers.
    std::vector<ConeJob> cones;
    std::vector<RayTarget> coneTargets;
    const double* coneU = nullptr;  // the layout's (u, v) per sample
    const double* coneV = nullptr;
    std::uint32_t coneSamples = 0, coneWords = 0;

    void add(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, RayMode mode, RayTarget target);
    void addCone(const ConeJob& job, RayTarget target);
    std::size_t size() const { return queries.size(); }
    // Samples the cones stand for (an upper bound of the rays they cast).
    std::size_t coneSampleCount() const { return cones.size() * coneSamples; }
    void clear();  // keeps `shortcuts`, the cone layout and the count of missed bounds
};

// What an executor answers for a plan: one value per query (answerRay) and the cones' mask words.
struct RayAnswers {
    std::vector<double> rays;
    std::vector<std::uint64_t> coneWords;
    ConeCounts coneCounts;
};

// Every sample of the plan's cones on the CPU: words[cones[i].firstWord + s/64] bit s%64 is
// set when sample s of cone i is blocked (the CPU executor; the CUDA one runs the same code).
ConeCounts castConesOnCpu(const PrimitiveBvh& bvh, const RayPlan& plan, std::vector<std::uint64_t>& words);

// Plans the dense, depth and dual rays of one moving unit into masks `record`: dense samples and
// dual rays with Coverage culling from their own origins; the depth along the exact axis is
// the first Entering hit (0 when the ray only leaves M: the origin lies inside it). With a
// sphere, rays that cannot meet it are skipped.
void planMotionRays(const Sphere* sphere, const PairFrame& frame, const MotionLayout& layout, const MotionAxes& axes,
                    std::uint32_t record, RayPlan& plan);

// ORs the answers, the cones' mask words and the samples the core settled into the masks they
// were planned for and mins the depths.
void applyRays(const RayPlan& plan, const RayAnswers& answers, std::vector<SampleMask>& broad,
               std::vector<MotionMasks>& motions);

// planMotionRays, cast on the CPU and applied, for one pair (on-demand queries and tests).
void sampleMotions(const PrimitiveBvh& bvh, const Sphere* sphere, const PairFrame& frame, const MotionLayout& layout,
                   const MotionAxes& axes, MotionMasks& masks);

}  // namespace unbolt::gpu
