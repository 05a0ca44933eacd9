// Questions of the constraint tools about one unit's removal (see motion_inspection.h).
#include "unbolt/model/motion_inspection.h"

#include <algorithm>
#include <limits>

namespace unbolt::model {

std::vector<std::uint32_t> selectedUnit(const ProjectData& data, std::span<const std::uint32_t> selection)
{
    std::vector<std::uint32_t> parts(selection.begin(), selection.end());
    std::sort(parts.begin(), parts.end());
    parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
    if (parts.size() == 1 && parts.front() < data.assembly.parts.size())
        return parts;
    for (const Partition& partition : data.partitions)
        if (partition.enabled && partition.parts == parts)
            return parts;
    return {};
}

std::vector<char> presentWhenRemoved(const ProjectData& data, std::span<const std::uint32_t> unit)
{
    std::vector<char> present(data.assembly.parts.size(), 1);
    if (!data.sequence)
        return present;
    for (const PlanStep& step : data.sequence->steps) {
        const bool movesUnit = std::any_of(unit.begin(), unit.end(), [&](std::uint32_t p) {
            return std::binary_search(step.parts.begin(), step.parts.end(), p);
        });
        if (movesUnit)
            break;
        for (std::uint32_t p : step.parts)
            if (p < present.size())
                present[p] = 0;
    }
    return present;
}

MotionInspector::MotionInspector(const ProjectData& data)
    : m_revision(data.blockingRevision), m_blocking(*data.blocking)
{
    m_context = std::make_unique<PlanningContext>(data.assembly, m_blocking);
}

MotionInspector::~MotionInspector() = default;

UnitInspection MotionInspector::inspect(const ProjectData& data, std::span<const std::uint32_t> unit) const
{
    UnitInspection result;
    result.unit.assign(unit.begin(), unit.end());
    result.present = presentWhenRemoved(data, unit);
    gpu::BoundingBox box;
    for (std::uint32_t p : unit)
        box.extend(worldBoundingBox(data.assembly, data.assembly.parts[p]));
    if (!box.isEmpty()) {
        result.centre = 0.5 * (box.min + box.max);
        result.radius = 0.5 * (box.max - box.min).norm();
    }
    result.axes = axes(unit);
    MotionRules rules;  // everything: the tools mark what the constraints exclude
    rules.dual = data.planning.dualMotions;
    result.candidates = m_context->motions().candidates(unit, result.present, rules);
    return result;
}

gpu::MotionAxes MotionInspector::axes(std::span<const std::uint32_t> unit) const
{
    return gpu::unitAxes(m_context->scene(), m_context->geometries(), unit);
}

std::vector<std::uint32_t> MotionInspector::blockers(std::span<const std::uint32_t> unit, const Motion& motion,
                                                     const std::vector<char>& present) const
{
    return m_context->motions().blockers(unit, motion, present);
}

std::vector<std::vector<std::uint32_t>> MotionInspector::pathCollisions(std::span<const std::uint32_t> unit,
                                                                        std::span<const gpu::PathSegment> path,
                                                                        const std::vector<char>& present) const
{
    gpu::PrimitiveOptions primitives;
    primitives.filter = m_blocking.filter;  // as preprocessing and the planner's own path tests
    std::vector<std::vector<std::uint32_t>> hits =
        gpu::pathBlockers(m_context->scene(), m_context->geometries(), unit, path, present, primitives);
    for (std::vector<std::uint32_t>& segment : hits)
        std::erase_if(segment, [&](std::uint32_t p) { return std::binary_search(unit.begin(), unit.end(), p); });
    return hits;
}

Motion customTranslation(const Eigen::Vector3d& direction)
{
    return customPath({{direction.normalized(), std::numeric_limits<double>::infinity()}});
}

Motion customPath(std::vector<gpu::PathSegment> segments)
{
    Motion motion;
    motion.source = MotionSource::Path;
    motion.segments = std::move(segments);
    for (gpu::PathSegment& segment : motion.segments)
        segment.direction.normalize();
    return motion;
}

}  // namespace unbolt::model
