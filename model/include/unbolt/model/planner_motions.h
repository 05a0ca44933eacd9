// What the planner asks about motions (DESIGN.md §5): for a unit (a part, or a fused partition
// of parts moving as one) and the parts still present, which removal motions exist in
// preference order, which are free, and what blocks each. Two answers: the global blocking of
// the store (dense cones, world axes and other broad samples, dual translations, paths and
// fused groups on demand) and local blocking from contacts alone, as the older planners had.
#pragma once

#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/gpu/blocking_store.h"
#include "unbolt/gpu/contact_graph.h"
#include "unbolt/gpu/motion_sampling.h"
#include "unbolt/model/planner_note.h"

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace unbolt::model {

// Constraints that do not fit the assembly (an index out of range, overlapping partitions, a
// custom path without the geometry to test it).
class PlanConstraintError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// Where a motion comes from, in the planner's preference order.
enum class MotionSource : std::uint8_t {
    Designated,  // only used to tag a custom path the user drew (a sampled designated motion keeps its source)
    Principal,   // a dense cone sample around one of the unit's principal directions
    WorldAxis,   // the broad sample nearest to ±x, ±y or ±z
    Dual,        // a two-step translation (dual sample)
    Broad,       // any other broad sample
    Path,        // a custom cascaded path, tested on demand
};

const char* motionSourceName(MotionSource source);

// A removal motion: straight segments from the assembled pose, the last one usually to
// infinity. A translation is one infinite segment.
struct Motion {
    MotionSource source = MotionSource::Broad;
    std::vector<gpu::PathSegment> segments;
    // The sample it is: broad sample id (Broad, WorldAxis), axis·coneSampleCount + cone sample
    // (Principal), dual sample id j·N + i (Dual); −1 for a custom path.
    std::int64_t sample = -1;

    bool isTranslation() const { return segments.size() == 1 && std::isinf(segments.front().length); }
    bool operator==(const Motion& other) const;
};

Motion translationMotion(MotionSource source, std::int64_t sample, const Eigen::Vector3d& direction);

// A motion with its blockers among the present parts (empty: feasible).
struct CandidateMotion {
    Motion motion;
    std::vector<std::uint32_t> blockers;
    bool feasible() const { return blockers.empty(); }
};

// Motions whose direction (any segment's) lies within `tolerance` radians of `direction` are
// never used.
struct ExcludedDirection {
    Eigen::Vector3d direction = Eigen::Vector3d::UnitY();
    double tolerance = 0;
    bool enabled = true;  // as DesignatedMotion::enabled
    bool excludes(const Eigen::Vector3d& d) const;
};

// What a unit may do: exactly its designated motion if it has one, never an excluded direction.
struct MotionRules {
    const Motion* designated = nullptr;
    std::span<const ExcludedDirection> excluded;
    bool dual = true;  // false: straight translations only
    bool allows(const Motion& motion) const;
    bool allows(const Eigen::Vector3d& direction) const;
};

// `present[p]` says which parts remain (the unit's own members may be set; they never block
// the unit). Parts are indices into the assembly; `unit` is sorted.
class UnitMotions {
public:
    virtual ~UnitMotions() = default;
    virtual std::uint32_t partCount() const = 0;
    // The first allowed motion, in preference order, that no present part blocks.
    virtual std::optional<Motion> freeMotion(std::span<const std::uint32_t> unit, const std::vector<char>& present,
                                             const MotionRules& rules) const = 0;
    // One representative allowed motion per kind in preference order (designated; each
    // principal direction; each world axis; each dual pair; the least-blocked other broad
    // sample), each with its present blockers: what reports of stuck units are made of.
    virtual std::vector<CandidateMotion> candidates(std::span<const std::uint32_t> unit,
                                                    const std::vector<char>& present,
                                                    const MotionRules& rules) const = 0;
    // The present non-member parts that block `motion` (sorted).
    virtual std::vector<std::uint32_t> blockers(std::span<const std::uint32_t> unit, const Motion& motion,
                                                const std::vector<char>& present) const = 0;
    // Every non-member whose presence can change an answer above about `unit` under `rules`
    // (sorted): the planner asks about a unit again only after one of them has left.
    virtual std::vector<std::uint32_t> potentialBlockers(std::span<const std::uint32_t> unit,
                                                         const MotionRules& rules) const = 0;
    // A note when the answers about `unit` are weaker than they should be (a fused group
    // without prepared geometry has no samples of its own), else none.
    virtual std::optional<PlannerNote> limitation(std::span<const std::uint32_t> unit) const
    {
        (void)unit;
        return std::nullopt;
    }
};

// Geometry for on-demand queries: fused groups' own dense and dual samples, custom paths.
// Without it fused groups use their members' broad samples only and custom paths are refused.
struct OnDemandGeometry {
    const gpu::Scene* scene = nullptr;
    const std::vector<gpu::PreparedGeometry>* geometries = nullptr;
    gpu::PrimitiveOptions primitives;
    // Pairs within this tolerance share pair BVHs (gpu::SharedPairBvhs; preprocessing's
    // gpu::catalogTolerance when its catalog was on); 0: every pair builds its own.
    double sharingTolerance = 0;
};

// The prepared geometries on-demand queries need, for a project reopened from its file (the
// store keeps no geometry): each geometry of `scene` as its report says preprocessing prepared
// it (gpu::prepareAsReported); one without a report uneroded.
std::vector<gpu::PreparedGeometry> preparedGeometries(const gpu::Scene& scene,
                                                      const std::vector<gpu::GeometryReport>& reports);

// Global blocking from the preprocessed store. Principal directions are the dense cones when
// the store has them (else skipped: the world axes and broad samples remain); fused groups
// get dense and dual samples of their own on demand, cached per group. Per-part summaries of
// the records (potential blockers, cone coverage, depths and dual masks) are built on first
// use, so free-motion questions scan packed arrays. Not thread-safe: one plan at a time.
class StoreUnitMotions final : public UnitMotions {
public:
    StoreUnitMotions(const gpu::BlockingStore& store, const Eigen::Vector3d& up,
                     std::optional<OnDemandGeometry> onDemand = std::nullopt);

    std::uint32_t partCount() const override { return m_store->partCount(); }
    std::optional<Motion> freeMotion(std::span<const std::uint32_t> unit, const std::vector<char>& present,
                                     const MotionRules& rules) const override;
    std::vector<CandidateMotion> candidates(std::span<const std::uint32_t> unit, const std::vector<char>& present,
                                            const MotionRules& rules) const override;
    std::vector<std::uint32_t> blockers(std::span<const std::uint32_t> unit, const Motion& motion,
                                        const std::vector<char>& present) const override;
    std::vector<std::uint32_t> potentialBlockers(std::span<const std::uint32_t> unit,
                                                 const MotionRules& rules) const override;
    std::optional<PlannerNote> limitation(std::span<const std::uint32_t> unit) const override;

    // Broad sample ids of the world axes, the most upward first (−up last).
    const std::vector<std::uint32_t>& worldAxes() const { return m_worldAxes; }

    // What one record does to the principal cones, packed for fast scans: bit K of `full`
    // when it blocks every sample around direction K, of `partial` when it blocks some.
    struct ConeSummary {
        std::uint32_t blocker = 0;
        std::uint8_t full = 0, partial = 0;
    };
    // The records' first-hit depths and secondary masks (expanded, `words` per record), packed.
    struct DualSummary {
        std::vector<std::uint32_t> blockers;
        std::vector<std::array<double, 6>> depths;
        std::vector<char> full;
        std::vector<std::uint64_t> bits;
    };

private:
    // Dense and dual queries for a unit, if there are any.
    std::optional<gpu::MotionQueries> denseQueries(std::span<const std::uint32_t> unit) const;
    gpu::SharedPairBvhs& sharedBvhs() const;  // needs m_onDemand
    std::vector<int> principalOrder(const gpu::MotionAxes& axes) const;
    Motion coneMotion(const gpu::MotionQueries& q, int axis, std::uint32_t sample) const;
    Motion dualMotion(const gpu::MotionQueries& q, int axisA, int axisB, int midpoint) const;
    gpu::SampleMask freeBroad(std::span<const std::uint32_t> unit, const std::vector<char>& present) const;
    std::vector<std::uint32_t> storedPotential(std::span<const std::uint32_t> unit) const;
    std::span<const ConeSummary> coneSummary(std::span<const std::uint32_t> unit, const gpu::MotionQueries& q) const;
    const DualSummary& dualSummary(std::span<const std::uint32_t> unit, const gpu::MotionQueries& q) const;
    bool broadFree(std::span<const std::uint32_t> unit, std::uint32_t sample, const std::vector<char>& present) const;

    const gpu::BlockingStore* m_store;
    Eigen::Vector3d m_up;
    std::optional<OnDemandGeometry> m_onDemand;
    std::vector<std::uint32_t> m_worldAxes;                     // broad samples nearest to the world axes
    std::vector<std::uint32_t> m_broadOrder;                    // every broad sample, most upward first, ties by id
    std::vector<char> m_isWorldAxis;                            // per broad sample
    mutable std::unique_ptr<gpu::SharedPairBvhs> m_sharedBvhs;  // for on-demand queries
    mutable std::map<std::vector<std::uint32_t>, gpu::UnitBlocking> m_groups;        // fused groups sampled so far
    mutable std::vector<std::optional<std::vector<std::uint32_t>>> m_partPotential;  // per part, once asked
    mutable std::vector<std::optional<std::vector<ConeSummary>>> m_coneSummaries;    // per part, once asked
    mutable std::vector<ConeSummary> m_groupSummary;                                 // scratch for a group
    mutable std::vector<std::optional<DualSummary>> m_dualSummaries;                 // per part, once asked
    mutable DualSummary m_groupDual;                                                 // scratch for a group
    mutable std::map<std::pair<std::vector<std::uint32_t>, std::vector<double>>, std::vector<std::uint32_t>>
        m_paths;  // custom path blockers among all parts, by unit and path
};

// Local blocking from the contact graph alone: B blocks A along d iff they touch and d points
// into B at one of the contact normals. Directions: the parts' principal axes if given, the
// world axes, then the samples of a cube map of `broadResolution`. No dual motions.
class LocalUnitMotions final : public UnitMotions {
public:
    LocalUnitMotions(const gpu::ContactGraph& contacts, const Eigen::Vector3d& up, int broadResolution = 15,
                     std::vector<gpu::MotionAxes> partAxes = {});

    std::uint32_t partCount() const override { return std::uint32_t(m_contacts->partCount); }
    std::optional<Motion> freeMotion(std::span<const std::uint32_t> unit, const std::vector<char>& present,
                                     const MotionRules& rules) const override;
    std::vector<CandidateMotion> candidates(std::span<const std::uint32_t> unit, const std::vector<char>& present,
                                            const MotionRules& rules) const override;
    std::vector<std::uint32_t> blockers(std::span<const std::uint32_t> unit, const Motion& motion,
                                        const std::vector<char>& present) const override;
    std::vector<std::uint32_t> potentialBlockers(std::span<const std::uint32_t> unit,
                                                 const MotionRules& rules) const override;

private:
    std::vector<Motion> orderedMotions(std::span<const std::uint32_t> unit) const;

    const gpu::ContactGraph* m_contacts;
    gpu::CubeMapSampler m_sampler;
    std::vector<gpu::MotionAxes> m_axes;
    std::vector<std::uint32_t> m_worldAxes, m_broadOrder;
};

// Broad samples nearest to the six world axes, ordered by how far each points along `up`.
std::vector<std::uint32_t> worldAxisSamples(const gpu::CubeMapSampler& sampler, const Eigen::Vector3d& up);
// Every sample, most upward first, ties by id.
std::vector<std::uint32_t> upwardSampleOrder(const gpu::CubeMapSampler& sampler, const Eigen::Vector3d& up);

}  // namespace unbolt::model
