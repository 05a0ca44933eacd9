// How a computed sequence is shown (see step_presentation.h).
#include "unbolt/model/step_presentation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace unbolt::model {
namespace {

constexpr double kMarginFraction = 0.05;
constexpr double kSmallFraction = 1.0 / 6.0;
// Segments whose directions lie within this angle count as one direction.
constexpr double kSameDirectionRadians = 10.0 * std::numbers::pi / 180.0;

gpu::BoundingBox translated(const gpu::BoundingBox& box, const Eigen::Vector3d& offset)
{
    if (box.isEmpty())
        return box;
    return {box.min + offset, box.max + offset};
}

gpu::BoundingBox partBounds(const Assembly& assembly, std::uint32_t part)
{
    const Part& p = assembly.parts[part];
    if (p.geometry < 0 || std::size_t(p.geometry) >= assembly.geometries.size())
        return {};
    return worldBoundingBox(assembly, p);
}

// The direction the path leaves in at its far end (the unit's last motion direction).
Eigen::Vector3d lastDirection(const std::vector<Eigen::Vector3d>& path)
{
    for (std::size_t i = path.size(); i-- > 1;) {
        const Eigen::Vector3d d = path[i] - path[i - 1];
        if (d.norm() > 0)
            return d.normalized();
    }
    return Eigen::Vector3d::Zero();
}

bool contains(const std::vector<std::uint32_t>& sorted, std::uint32_t part)
{
    return std::binary_search(sorted.begin(), sorted.end(), part);
}

}  // namespace

double separationDistance(const gpu::BoundingBox& moving, const Eigen::Vector3d& direction,
                          std::span<const gpu::BoundingBox> obstacles, double margin)
{
    if (moving.isEmpty())
        return 0;
    double required = 0;
    for (const gpu::BoundingBox& obstacle : obstacles) {
        if (obstacle.isEmpty())
            continue;
        // The translations s at which the boxes, the obstacle grown by the margin, overlap on
        // every axis form one interval (lo, hi): the unit is apart for good from hi on.
        double lo = -std::numeric_limits<double>::infinity();
        double hi = std::numeric_limits<double>::infinity();
        for (int axis = 0; axis < 3 && lo < hi; ++axis) {
            const double d = direction[axis];
            const double low = obstacle.min[axis] - margin - moving.max[axis];   // s·d must exceed this
            const double high = obstacle.max[axis] + margin - moving.min[axis];  // and stay below this
            if (std::abs(d) < 1e-12) {
                if (!(low < 0 && 0 < high))
                    hi = lo;  // apart on this axis whatever s is
                continue;
            }
            const double a = low / d;
            const double b = high / d;
            lo = std::max(lo, std::min(a, b));
            hi = std::min(hi, std::max(a, b));
        }
        if (lo < hi && hi > required)
            required = hi;
    }
    return required;
}

Eigen::Vector3d calloutAnchor(const Assembly& assembly, std::uint32_t part)
{
    const gpu::BoundingBox box = partBounds(assembly, part);
    return box.isEmpty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0.5 * (box.min + box.max));
}

double separationMargin(const Assembly& assembly)
{
    return kMarginFraction * worldBoundingBox(assembly).diagonal();
}

double PresentedStep::length() const
{
    double total = 0;
    for (std::size_t i = 1; i < path.size(); ++i)
        total += (path[i] - path[i - 1]).norm();
    return total;
}

Eigen::Vector3d PresentedStep::offsetAt(double t) const
{
    if (path.empty())
        return Eigen::Vector3d::Zero();
    double remaining = std::clamp(t, 0.0, 1.0) * length();
    for (std::size_t i = 1; i < path.size(); ++i) {
        const Eigen::Vector3d piece = path[i] - path[i - 1];
        const double pieceLength = piece.norm();
        if (remaining <= pieceLength && pieceLength > 0)
            return path[i - 1] + piece * (remaining / pieceLength);
        remaining -= pieceLength;
    }
    return path.back();
}

StepPresentation::StepPresentation(const Assembly& assembly, const PlanResult& plan, PresentationOrder order)
    : m_order(order), m_partCount(assembly.parts.size()), m_margin(separationMargin(assembly))
{
    const double diagonal = worldBoundingBox(assembly).diagonal();
    const std::size_t n = plan.steps.size();
    std::vector<gpu::BoundingBox> bounds(m_partCount);
    for (std::uint32_t p = 0; p < m_partCount; ++p)
        bounds[p] = partBounds(assembly, p);
    std::vector<std::uint32_t> everything(m_partCount);
    for (std::uint32_t p = 0; p < m_partCount; ++p)
        everything[p] = p;

    // In disassembly order: what is present when each step starts, and its finite path.
    std::vector<PresentedStep> steps(n);
    m_scopes.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
        const PlanStep& planStep = plan.steps[k];
        PresentedStep& step = steps[k];
        step.planStep = k;
        step.parts = planStep.parts;
        std::sort(step.parts.begin(), step.parts.end());
        step.depth = planStep.depth;
        if (planStep.parent >= 0 && std::size_t(planStep.parent) < k)
            step.parent = std::size_t(planStep.parent);
        // A sub-assembly is taken apart on its own: its scope is the partition's members.
        std::vector<std::uint32_t> scope = step.parent ? steps[*step.parent].parts : everything;
        for (std::size_t j = 0; j < k; ++j)
            if (steps[j].parent == step.parent)
                std::erase_if(scope, [&](std::uint32_t p) { return contains(steps[j].parts, p); });
        for (std::uint32_t p : step.parts)
            if (p < m_partCount)
                step.bounds.extend(bounds[p]);
        step.small = step.bounds.diagonal() < kSmallFraction * diagonal;
        if (!step.bounds.isEmpty())
            step.anchor = 0.5 * (step.bounds.min + step.bounds.max);
        std::vector<gpu::BoundingBox> obstacles;
        for (std::uint32_t p : scope)
            if (!contains(step.parts, p))
                obstacles.push_back(bounds[p]);
        step.path.push_back(Eigen::Vector3d::Zero());
        for (const gpu::PathSegment& segment : planStep.motion.segments) {
            const Eigen::Vector3d direction = segment.direction.normalized();
            double length = segment.length;
            if (!std::isfinite(length)) {
                const gpu::BoundingBox start = translated(step.bounds, step.path.back());
                length = std::max(separationDistance(start, direction, obstacles, m_margin), m_margin);
            }
            step.path.push_back(step.path.back() + length * direction);
            if (!std::isfinite(segment.length))
                break;  // "to infinity" is the last segment
        }
        step.separated = step.path.back();
        m_scopes[k] = std::move(scope);
    }

    // Exploded offsets, from the last step removed outward: each unit clears the exploded boxes
    // of the units of its scope that leave after it.
    m_explodedStep.assign(n, Eigen::Vector3d::Zero());
    for (std::size_t k = n; k-- > 0;) {
        const Eigen::Vector3d separated = steps[k].path.back();
        std::vector<gpu::BoundingBox> later;
        for (std::size_t j = k + 1; j < n; ++j)
            if (steps[j].parent == steps[k].parent)
                later.push_back(translated(steps[j].bounds, m_explodedStep[j]));
        const Eigen::Vector3d direction = lastDirection(steps[k].path);
        const double extra =
            separationDistance(translated(steps[k].bounds, separated), direction, later, 0.5 * m_margin);
        m_explodedStep[k] = separated + extra * direction;
    }

    // Presentation order: assembly reverses the steps and every path.
    if (order == PresentationOrder::Assembly) {
        std::reverse(steps.begin(), steps.end());
        for (PresentedStep& step : steps) {
            std::reverse(step.path.begin(), step.path.end());
            if (step.parent)
                step.parent = n - 1 - *step.parent;
        }
    }
    m_steps = std::move(steps);
}

std::size_t StepPresentation::disassemblyIndex(std::size_t index) const
{
    return m_order == PresentationOrder::Assembly ? m_steps.size() - 1 - index : index;
}

std::optional<std::size_t> StepPresentation::stepOfPlanStep(std::size_t planStep) const
{
    if (planStep >= m_steps.size())
        return std::nullopt;
    return disassemblyIndex(planStep);  // the map is its own inverse
}

std::optional<std::size_t> StepPresentation::stepMoving(std::uint32_t part) const
{
    std::optional<std::size_t> found;
    for (std::size_t i = 0; i < m_steps.size(); ++i)
        if (contains(m_steps[i].parts, part) && (!found || m_steps[i].depth > m_steps[*found].depth))
            found = i;
    return found;
}

std::vector<PartPose> StepPresentation::disassemblyPoses(std::size_t k, double t) const
{
    std::vector<PartPose> poses(m_partCount, PartPose{Eigen::Vector3d::Zero(), false});
    for (std::uint32_t p : m_scopes[k])
        poses[p].present = true;
    const PresentedStep& step = m_steps[disassemblyIndex(k)];
    // The presented step's path runs backwards in assembly order.
    const Eigen::Vector3d offset = step.offsetAt(m_order == PresentationOrder::Assembly ? 1.0 - t : t);
    for (std::uint32_t p : step.parts)
        if (p < m_partCount)
            poses[p] = {offset, true};
    return poses;
}

std::vector<PartPose> StepPresentation::posesAt(std::size_t index, double t) const
{
    if (index >= m_steps.size())
        return std::vector<PartPose>(m_partCount);
    const double disassemblyTime = m_order == PresentationOrder::Assembly ? 1.0 - t : t;
    return disassemblyPoses(disassemblyIndex(index), disassemblyTime);
}

std::vector<PartPose> StepPresentation::groupPoses(std::size_t first, std::size_t count) const
{
    if (first >= m_steps.size() || count == 0)
        return std::vector<PartPose>(m_partCount);
    const std::size_t last = std::min(first + count, m_steps.size()) - 1;
    const std::size_t start = std::min(disassemblyIndex(first), disassemblyIndex(last));
    std::vector<PartPose> poses(m_partCount, PartPose{Eigen::Vector3d::Zero(), false});
    for (std::uint32_t p : m_scopes[start])
        poses[p].present = true;
    for (std::size_t i = first; i <= last; ++i)
        for (std::uint32_t p : m_steps[i].parts)
            if (p < m_partCount)
                poses[p] = {poses[p].offset + m_steps[i].separated, true};
    return poses;
}

std::vector<PresentationGuide> StepPresentation::groupGuides(std::size_t first, std::size_t count) const
{
    std::vector<PresentationGuide> guides;
    const std::size_t end = std::min(first + count, m_steps.size());
    for (std::size_t i = first; i < end; ++i) {
        const PresentedStep& step = m_steps[i];
        // A sub-assembly's part starts where the group put its sub-assembly.
        Eigen::Vector3d base = step.anchor;
        for (std::optional<std::size_t> a = step.parent; a; a = m_steps[*a].parent)
            if (*a >= first && *a < end)
                base += m_steps[*a].separated;
        PresentationGuide guide{i, {}};
        for (const Eigen::Vector3d& point : step.path)
            guide.points.push_back(base + point);
        guides.push_back(std::move(guide));
    }
    return guides;
}

std::vector<std::uint32_t> StepPresentation::groupParts(std::size_t first, std::size_t count) const
{
    std::vector<std::uint32_t> parts;
    for (std::size_t i = first; i < std::min(first + count, m_steps.size()); ++i)
        parts.insert(parts.end(), m_steps[i].parts.begin(), m_steps[i].parts.end());
    std::sort(parts.begin(), parts.end());
    parts.erase(std::unique(parts.begin(), parts.end()), parts.end());
    return parts;
}

std::vector<Eigen::Vector3d> StepPresentation::explodedOffsets(double amount) const
{
    std::vector<Eigen::Vector3d> offsets(m_partCount, Eigen::Vector3d::Zero());
    const double a = std::clamp(amount, 0.0, 1.0);
    for (std::size_t k = 0; k < m_steps.size(); ++k) {
        // Along the path (a dual or cascaded motion bends), then straight on by the spacing.
        const PresentedStep& step = m_steps[disassemblyIndex(k)];
        const Eigen::Vector3d offset = step.offsetAt(m_order == PresentationOrder::Assembly ? 1.0 - a : a) +
                                       a * (m_explodedStep[k] - step.separated);
        for (std::uint32_t p : step.parts)
            if (p < m_partCount)
                offsets[p] += offset;
    }
    return offsets;
}

int StepPresentation::directionCount() const
{
    std::vector<Eigen::Vector3d> directions;
    const double cosine = std::cos(kSameDirectionRadians);
    for (const PresentedStep& step : m_steps)
        for (std::size_t i = 1; i < step.path.size(); ++i) {
            const Eigen::Vector3d d = step.path[i] - step.path[i - 1];
            if (d.norm() == 0)
                continue;
            const Eigen::Vector3d u = d.normalized();
            if (std::none_of(directions.begin(), directions.end(),
                             [&](const Eigen::Vector3d& e) { return e.dot(u) >= cosine; }))
                directions.push_back(u);
        }
    return int(directions.size());
}

}  // namespace unbolt::model
