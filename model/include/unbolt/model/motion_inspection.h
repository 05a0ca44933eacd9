// What the editor's constraint tools ask about one unit's removal, on the GUI thread: each
// candidate motion with its blockers ("Why can't this part come out?"), the blockers of a
// typed direction, and a drawn cascaded path tested segment by segment (where it collides).
// Answers come from the project's own blocking data, as the planner's do, but through a
// PlanningContext of the inspector's own: the background planner's is busy with its plans.
#pragma once

#include "unbolt/model/planning_context.h"
#include "unbolt/model/project_data.h"

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace unbolt::model {

// The unit the tools act on for `selection`: one part, or exactly the parts of a partition
// (sorted); empty when the selection is neither.
std::vector<std::uint32_t> selectedUnit(const ProjectData& data, std::span<const std::uint32_t> selection);

// The parts still present when the plan comes to remove `unit`: every part but those moved by
// steps before the first step that moves one of its members (all moved parts when no step
// moves it: a stuck unit is asked about what remains).
std::vector<char> presentWhenRemoved(const ProjectData& data, std::span<const std::uint32_t> unit);

// A unit's candidates with their blockers, as the tools show them.
struct UnitInspection {
    std::vector<std::uint32_t> unit;
    std::vector<char> present;
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();  // of the unit's world bounding box
    double radius = 0;                                 // half that box's diagonal
    gpu::MotionAxes axes;                              // the unit's principal directions
    // Principal directions, world axes, dual pairs (when the project plans with them) and the
    // least-blocked other broad sample; excluded directions included (the tools mark them).
    std::vector<CandidateMotion> candidates;
};

class MotionInspector {
public:
    // Copies what it needs of `data` (which must have blocking data).
    explicit MotionInspector(const ProjectData& data);
    ~MotionInspector();
    MotionInspector(const MotionInspector&) = delete;
    MotionInspector& operator=(const MotionInspector&) = delete;

    // The blocking data this inspector answers for (ProjectData::blockingRevision).
    const QString& blockingRevision() const { return m_revision; }

    UnitInspection inspect(const ProjectData& data, std::span<const std::uint32_t> unit) const;
    // The unit's principal directions (a part's own frame, a group's of its members' union).
    gpu::MotionAxes axes(std::span<const std::uint32_t> unit) const;
    // The present non-members blocking `motion` of `unit` (a typed direction: a Path motion).
    std::vector<std::uint32_t> blockers(std::span<const std::uint32_t> unit, const Motion& motion,
                                        const std::vector<char>& present) const;
    // Per segment of `path` (the first from the assembled pose), the present non-members it
    // runs into; the first non-empty entry is where the unit would collide.
    std::vector<std::vector<std::uint32_t>> pathCollisions(std::span<const std::uint32_t> unit,
                                                           std::span<const gpu::PathSegment> path,
                                                           const std::vector<char>& present) const;

private:
    QString m_revision;
    BlockingData m_blocking;  // the context keeps a reference
    std::unique_ptr<PlanningContext> m_context;
};

// A straight removal along `direction` that the planner tests on demand (a typed vector).
Motion customTranslation(const Eigen::Vector3d& direction);
// A cascaded path the user drew (the last segment usually infinite).
Motion customPath(std::vector<gpu::PathSegment> segments);

}  // namespace unbolt::model
