// Dense, depth and dual sampling of one ordered pair (see pair_sampling.h).
#include "pair_sampling.h"

#include <algorithm>
#include <cmath>

namespace unbolt::gpu {
namespace {

// The sphere grows by a hair so that rounding never culls a sample that hits.
double paddedRadius(const Sphere& sphere, double distance)
{
    return sphere.radius * (1 + 1e-9) + 1e-12 * distance;
}

}  // namespace

PairFrame pairFrame(const Scene& scene, std::uint32_t entryMoving, std::uint32_t entryFixed, bool asFixed)
{
    const ScenePart& m = scene.parts[entryMoving];
    const ScenePart& f = scene.parts[entryFixed];
    const Eigen::Matrix3d toEntry = m.rotation.transpose();
    return {toEntry * (m.translation - f.translation), asFixed ? Eigen::Matrix3d(-toEntry) : toEntry};
}

Sphere obstacleSphere(const PreparedGeometry& a, const PreparedGeometry& b, const Eigen::Matrix3d& k)
{
    return {k * b.boundingCentre - a.boundingCentre, a.boundingRadius + b.boundingRadius};
}

bool coneMeetsSphere(const Sphere& sphere, const Eigen::Vector3d& origin, const Eigen::Vector3d& axis, double halfAngle)
{
    const Eigen::Vector3d offset = sphere.centre - origin;
    const double distance = offset.norm();
    const double radius = paddedRadius(sphere, distance);
    if (distance <= radius)
        return true;
    const double angle = std::acos(std::clamp(axis.dot(offset) / distance, -1.0, 1.0));
    return angle <= halfAngle + std::asin(radius / distance) + 1e-9;
}

bool rayMeetsSphere(const Sphere& sphere, const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, double maxT)
{
    const Eigen::Vector3d offset = sphere.centre - origin;
    const double radius = paddedRadius(sphere, offset.norm());
    const double t = std::clamp(offset.dot(direction), 0.0, maxT);
    return (offset - t * direction).squaredNorm() <= radius * radius;
}

bool stripMeetsSphere(const Sphere& sphere, const Eigen::Vector3d& origin, const Eigen::Vector3d& a,
                      const Eigen::Vector3d& b, double s0, double s1)
{
    const Eigen::Vector3d offset = sphere.centre - origin;
    const double radius = paddedRadius(sphere, offset.norm());
    const double sa = offset.dot(a), tb = offset.dot(b);
    const double s = std::clamp(sa, s0, s1), t = std::max(tb, 0.0);
    return (offset - s * a - t * b).squaredNorm() <= radius * radius;
}

MotionMasks::MotionMasks(const MotionLayout& layout) : dual(layout.dualSampleCount())
{
    for (SampleMask& m : dense)
        m = SampleMask(layout.cone.sampleCount());
    depth.fill(DirectedBlocking::infinity());
}

void MotionMasks::merge(const MotionMasks& other)
{
    for (std::size_t k = 0; k < 6; ++k) {
        dense[k] |= other.dense[k];
        depth[k] = std::min(depth[k], other.depth[k]);
    }
    dual |= other.dual;
}

DirectedBlocking MotionMasks::compact(std::uint32_t blocker) const
{
    DirectedBlocking r;
    r.blocker = blocker;
    for (std::size_t k = 0; k < 6; ++k)
        r.dense[k] = CompactMask(dense[k]);
    r.depth = depth;
    r.dual = CompactMask(dual);
    return r;
}

bool motionCandidates(const Sphere& sphere, const PairFrame& frame, const MotionLayout& layout, const MotionAxes& axes)
{
    for (int k = 0; k < 6; ++k)
        if (coneMeetsSphere(sphere, frame.origin, frame.toEntry * axes.direction(k), layout.cone.halfAngle()))
            return true;
    const int n = layout.dualMidpoints;
    for (int j = 0; j < kDualPairs && n > 0; ++j) {
        const auto [ka, kb] = dualPairAxes(j);
        if (stripMeetsSphere(sphere, frame.origin, frame.toEntry * axes.direction(ka),
                             frame.toEntry * axes.direction(kb), layout.midpoint(axes, ka, 0),
                             layout.midpoint(axes, ka, n - 1)))
            return true;
    }
    return false;
}

void RayPlan::add(const Eigen::Vector3d& origin, const Eigen::Vector3d& direction, RayMode mode, RayTarget target)
{
    RayQuery q;
    for (int k = 0; k < 3; ++k) {
        q.origin[k] = origin[k];
        q.direction[k] = direction[k];
    }
    q.mode = mode;
    if (shortcuts && mode == RayMode::CoverageAny && target.kind != RayTarget::DepthAny) {
        double inverse[3];
        for (int k = 0; k < 3; ++k)
            inverse[k] = 1.0 / q.direction[k];
        if (!shortcuts->root ||
            !rayMeetsNode(*shortcuts->root, q.origin, q.direction, inverse, std::numeric_limits<double>::infinity())) {
            ++missedBounds;
            return;
        }
        if (shortcuts->core && rayCrossesCore(*shortcuts->core, origin, direction)) {
            blocked.push_back(target);
            return;
        }
    }
    queries.push_back(q);
    targets.push_back(target);
}

void RayPlan::addCone(const ConeJob& job, RayTarget target)
{
    cones.push_back(job);
    cones.back().firstWord = std::uint32_t(coneTargets.size()) * coneWords;
    coneTargets.push_back(target);
}

void RayPlan::clear()
{
    queries.clear();
    targets.clear();
    blocked.clear();
    cones.clear();
    coneTargets.clear();
}

ConeShortcuts coneShortcuts(const RayShortcuts* shortcuts)
{
    ConeShortcuts s;
    if (!shortcuts)
        return s;
    s.enabled = true;
    s.hasRoot = shortcuts->root != nullptr;
    if (s.hasRoot)
        s.root = *shortcuts->root;
    if (shortcuts->core) {
        const CoreBox& core = *shortcuts->core;
        s.hasCore = true;
        for (int k = 0; k < 3; ++k) {
            s.coreCentre[k] = core.centre[k];
            s.coreHalf[k] = core.half[k];
            for (int c = 0; c < 3; ++c)
                s.coreToBox[k][c] = core.axes(c, k);
        }
    }
    return s;
}

ConeCounts castConesOnCpu(const PrimitiveBvh& bvh, const RayPlan& plan, std::vector<std::uint64_t>& words)
{
    words.assign(plan.cones.size() * plan.coneWords, 0);
    const ConeShortcuts shortcuts = coneShortcuts(plan.shortcuts);
    ConeCounts counts;
    for (const ConeJob& job : plan.cones)
        for (std::uint32_t s = 0; s < plan.coneSamples; ++s) {
            ConeOutcome outcome;
            if (sampleCone(bvh.nodes().data(), bvh.primitives().data(), bvh.empty(), shortcuts, job, plan.coneU[s],
                           plan.coneV[s], outcome))
                words[job.firstWord + (s >> 6)] |= std::uint64_t(1) << (s & 63);
            counts.cast += outcome == ConeOutcome::Cast;
            counts.byCore += outcome == ConeOutcome::Core;
            counts.byBounds += outcome == ConeOutcome::MissedBounds;
        }
    return counts;
}

void planMotionRays(const Sphere* sphere, const PairFrame& frame, const MotionLayout& layout, const MotionAxes& axes,
                    std::uint32_t record, RayPlan& plan)
{
    const ConeSampler& cone = layout.cone;
    plan.coneU = cone.uValues().data();
    plan.coneV = cone.vValues().data();
    plan.coneSamples = cone.sampleCount();
    plan.coneWords = (cone.sampleCount() + 63) / 64;
    for (int k = 0; k < 6; ++k) {
        const Eigen::Vector3d axis = frame.toEntry * axes.direction(k);
        if (sphere && !coneMeetsSphere(*sphere, frame.origin, axis, cone.halfAngle()))
            continue;
        const auto axisIndex = std::uint8_t(k);
        ConeJob job{};
        const Eigen::Vector3d u = frame.toEntry * axes.tangentU(k), v = frame.toEntry * axes.tangentV(k);
        for (int c = 0; c < 3; ++c) {
            job.origin[c] = frame.origin[c];
            job.axis[c] = axis[c];
            job.tangentU[c] = u[c];
            job.tangentV[c] = v[c];
        }
        job.hasSphere = sphere != nullptr;
        if (sphere) {
            for (int c = 0; c < 3; ++c)
                job.sphereCentre[c] = sphere->centre[c];
            job.sphereRadius = sphere->radius;
        }
        plan.addCone(job, {RayTarget::Dense, axisIndex, record, 0});
        if (sphere && !rayMeetsSphere(*sphere, frame.origin, axis))
            continue;
        // A ray from outside M enters it first through a primitive facing the origin; with no
        // such hit but a hit leaving M, the origin lies inside (depth 0). Always planned as a pair.
        plan.add(frame.origin, axis, RayMode::EnteringFirst, {RayTarget::DepthFirst, axisIndex, record, 0});
        plan.add(frame.origin, axis, RayMode::CoverageAny, {RayTarget::DepthAny, axisIndex, record, 0});
    }
    const int n = layout.dualMidpoints;
    for (int j = 0; j < kDualPairs && n > 0; ++j) {
        const auto [ka, kb] = dualPairAxes(j);
        const Eigen::Vector3d a = frame.toEntry * axes.direction(ka), b = frame.toEntry * axes.direction(kb);
        if (sphere && !stripMeetsSphere(*sphere, frame.origin, a, b, layout.midpoint(axes, ka, 0),
                                        layout.midpoint(axes, ka, n - 1)))
            continue;
        for (int i = 0; i < n; ++i) {
            const Eigen::Vector3d origin = frame.origin + layout.midpoint(axes, ka, i) * a;
            if (!sphere || rayMeetsSphere(*sphere, origin, b))
                plan.add(origin, b, RayMode::CoverageAny, {RayTarget::Dual, 0, record, std::uint32_t(j * n + i)});
        }
    }
}

void applyRays(const RayPlan& plan, const RayAnswers& answers, std::vector<SampleMask>& broad,
               std::vector<MotionMasks>& motions)
{
    for (std::size_t i = 0; i < plan.coneTargets.size(); ++i) {
        const RayTarget& t = plan.coneTargets[i];
        std::vector<std::uint64_t>& words = motions[t.record].dense[t.axis].words();
        const std::uint64_t* answer = answers.coneWords.data() + plan.cones[i].firstWord;
        for (std::uint32_t w = 0; w < plan.coneWords; ++w)
            words[w] |= answer[w];
    }
    const auto setBlocked = [&](const RayTarget& t) {
        switch (t.kind) {
        case RayTarget::Broad:
            broad[t.record].set(t.sample);
            break;
        case RayTarget::Dense:
            motions[t.record].dense[t.axis].set(t.sample);
            break;
        case RayTarget::Dual:
            motions[t.record].dual.set(t.sample);
            break;
        case RayTarget::DepthFirst:
        case RayTarget::DepthAny:
            break;  // depths are read below
        }
    };
    for (const RayTarget& t : plan.blocked)
        setBlocked(t);
    for (std::size_t i = 0; i < plan.targets.size(); ++i) {
        const RayTarget& t = plan.targets[i];
        const bool hit = answers.rays[i] != 0;
        if (t.kind == RayTarget::DepthAny) {
            // Read with its DepthFirst partner, which precedes it.
            double depth = answers.rays[i - 1];
            if (!(depth < DirectedBlocking::infinity()) && hit)
                depth = 0;
            double& stored = motions[t.record].depth[t.axis];
            stored = std::min(stored, depth);
        } else if (hit) {
            setBlocked(t);
        }
    }
}

void sampleMotions(const PrimitiveBvh& bvh, const Sphere* sphere, const PairFrame& frame, const MotionLayout& layout,
                   const MotionAxes& axes, MotionMasks& masks)
{
    RayPlan plan;
    planMotionRays(sphere, frame, layout, axes, 0, plan);
    RayAnswers answers;
    answers.rays.resize(plan.size());
    bvh.answer(plan.queries.data(), plan.size(), answers.rays.data());
    answers.coneCounts = castConesOnCpu(bvh, plan, answers.coneWords);
    std::vector<SampleMask> noBroad;
    std::vector<MotionMasks> motions{masks};
    applyRays(plan, answers, noBroad, motions);
    masks = std::move(motions.front());
}

}  // namespace unbolt::gpu
