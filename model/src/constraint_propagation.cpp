// Propagating constraints to recurrences (see constraint_propagation.h).
#include "unbolt/model/constraint_propagation.h"

#include <algorithm>
#include <limits>

namespace unbolt::model {
namespace {

void requireSelected(const Recurrences& recurrences, const std::vector<std::uint32_t>& parts)
{
    if (parts.empty() ||
        !std::includes(recurrences.selection.begin(), recurrences.selection.end(), parts.begin(), parts.end()))
        throw RecurrenceError("the constraint's parts must all lie in the selection whose recurrences were found");
}

Motion pathMotion(const Motion& motion, const Eigen::Matrix3d& rotation)
{
    Motion path;
    path.source = MotionSource::Path;
    for (const gpu::PathSegment& s : motion.segments)
        path.segments.push_back({(rotation * s.direction).normalized(), s.length});
    return path;
}

// The broad sample nearest to the turned direction; a world axis stays one where it lands on
// the sample nearest to a world axis.
Motion broadMotion(const Motion& motion, const Eigen::Matrix3d& rotation, const gpu::CubeMapSampler& sampler)
{
    const std::uint32_t sample = sampler.nearest(rotation * motion.segments.front().direction);
    bool worldAxis = false;
    for (int k = 0; k < 6; ++k)
        worldAxis = worldAxis || sampler.nearest((k % 2 ? -1.0 : 1.0) * Eigen::Vector3d::Unit(k / 2)) == sample;
    return translationMotion(worldAxis ? MotionSource::WorldAxis : MotionSource::Broad, sample,
                             sampler.direction(sample));
}

Motion principalMotion(const Eigen::Vector3d& direction, const gpu::MotionQueries& q, std::uint32_t coneSamples)
{
    gpu::ConeMotion best;
    double bestDot = -2;
    for (int axis = 0; axis < 6; ++axis)
        for (std::uint32_t s = 0; s < coneSamples; ++s) {
            const gpu::ConeMotion m = q.coneSample(axis, s);
            if (const double dot = m.direction.dot(direction); dot > bestDot) {
                bestDot = dot;
                best = m;
            }
        }
    return translationMotion(MotionSource::Principal, std::int64_t(best.axis) * coneSamples + best.sample,
                             best.direction);
}

Motion dualMotion(const Eigen::Vector3d& first, const Eigen::Vector3d& second, int midpoint, int midpoints,
                  const gpu::MotionQueries& q)
{
    gpu::DualMotion best;
    double bestScore = -3;
    for (int a = 0; a < 6; ++a)
        for (int b = 0; b < 6; ++b)
            if (gpu::perpendicularAxes(a, b)) {
                const gpu::DualMotion d = q.dualSample(a, b, midpoint);
                if (const double score = d.first.dot(first) + d.second.dot(second); score > bestScore) {
                    bestScore = score;
                    best = d;
                }
            }
    Motion m;
    m.source = MotionSource::Dual;
    m.sample = std::int64_t(gpu::dualPairIndex(best.axisA, best.axisB)) * midpoints + midpoint;
    m.segments.push_back({best.first, best.length});
    m.segments.push_back({best.second, std::numeric_limits<double>::infinity()});
    return m;
}

}  // namespace

Motion carriedMotion(const Motion& motion, const Eigen::Matrix3d& rotation, std::span<const std::uint32_t> unit,
                     const gpu::BlockingStore* store)
{
    switch (motion.source) {
    case MotionSource::Broad:
    case MotionSource::WorldAxis:
        if (store && store->broadSampler().sampleCount() > 0 && motion.isTranslation())
            return broadMotion(motion, rotation, store->broadSampler());
        break;
    case MotionSource::Principal:
        if (store && store->hasMotionSamples() && unit.size() == 1 && motion.isTranslation())
            return principalMotion(rotation * motion.segments.front().direction, store->motions(unit.front()),
                                   store->motionLayout().cone.sampleCount());
        break;
    case MotionSource::Dual:
        if (store && store->hasMotionSamples() && store->motionLayout().dualMidpoints > 0 && unit.size() == 1 &&
            motion.segments.size() == 2 && motion.sample >= 0) {
            const int midpoints = store->motionLayout().dualMidpoints;
            return dualMotion(rotation * motion.segments[0].direction, rotation * motion.segments[1].direction,
                              int(motion.sample % midpoints), midpoints, store->motions(unit.front()));
        }
        break;
    case MotionSource::Designated:
    case MotionSource::Path:
        break;
    }
    return pathMotion(motion, rotation);
}

std::vector<Partition> propagatedFuse(const Project& project, const Recurrences& recurrences,
                                      const Partition& partition)
{
    requireSelected(recurrences, partition.parts);
    std::vector<Partition> result;
    for (std::size_t k = 0; k < recurrences.instances.size(); ++k) {
        Partition p{k == 0 ? partition.name : QStringLiteral("%1 %2").arg(partition.name).arg(k + 1),
                    mappedParts(recurrences, recurrences.instances[k], partition.parts)};
        if (project.partitionProblem(p.parts).isEmpty())
            result.push_back(std::move(p));
    }
    return result;
}

std::vector<DesignatedMotion> propagatedMotion(const Project& project, const Recurrences& recurrences,
                                               const DesignatedMotion& designated)
{
    requireSelected(recurrences, designated.parts);
    const ProjectData& data = project.data();
    const gpu::BlockingStore* store = data.blocking ? &data.blocking->store : nullptr;
    std::vector<DesignatedMotion> result;
    for (const Recurrence& instance : recurrences.instances) {
        std::vector<std::uint32_t> unit = mappedParts(recurrences, instance, designated.parts);
        const bool isUnit = unit.size() == 1 || std::any_of(data.partitions.begin(), data.partitions.end(),
                                                            [&](const Partition& p) { return p.parts == unit; });
        if (!isUnit)
            continue;
        Motion motion = &instance == &recurrences.instances.front()
                            ? designated.motion
                            : carriedMotion(designated.motion, instance.motion.rotation, unit, store);
        result.push_back({std::move(unit), std::move(motion)});
    }
    return result;
}

}  // namespace unbolt::model
