// How a computed sequence is shown (paper §4.2), computed once here so that every view, print and
// export agree: each step's motion made finite (a segment "to infinity" ends once the moving
// unit's bounding box clears every part that remains by a margin, the paper's "until visibly
// separated"), the pose of every part at a time of a step, action-diagram groups with their
// guide paths, exploded offsets, and the disassembly/assembly switch, which reverses the order of
// the steps and the direction of every path.
#pragma once

#include "unbolt/gpu/mesh.h"
#include "unbolt/model/assembly.h"
#include "unbolt/model/planner.h"

#include <Eigen/Core>

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

namespace unbolt::model {

enum class PresentationOrder : std::uint8_t { Disassembly, Assembly };

// The smallest s ≥ 0 from which on `moving`, translated by s·`direction` (a unit vector), stays
// more than `margin` apart from every box of `obstacles` along some axis.
double separationDistance(const gpu::BoundingBox& moving, const Eigen::Vector3d& direction,
                          std::span<const gpu::BoundingBox> obstacles, double margin);

// The margin of the separation rule for an assembly: a twentieth of its bounding box diagonal.
double separationMargin(const Assembly& assembly);

// Where a callout on `part` points with the part assembled: the centre of its world box (the
// origin for a part without geometry). Pictures, pages and the web manual add the part's offset.
Eigen::Vector3d calloutAnchor(const Assembly& assembly, std::uint32_t part);

// One step as presented.
struct PresentedStep {
    std::size_t planStep = 0;          // index into PlanResult::steps
    std::vector<std::uint32_t> parts;  // moved together, sorted
    // The motion as offsets from the assembled pose, in presentation order: a disassembly step
    // runs from zero to the separated pose, an assembly step back from it to zero.
    std::vector<Eigen::Vector3d> path;
    Eigen::Vector3d separated = Eigen::Vector3d::Zero();  // the far end of the path: apart from the rest
    Eigen::Vector3d anchor = Eigen::Vector3d::Zero();     // centre of the unit's box, assembled
    gpu::BoundingBox bounds;                              // of the unit, assembled
    // Small next to the assembly (box diagonal under a sixth of the assembly's): the views give
    // it a halo and a close-up, so a screw is never lost in a big model.
    bool small = false;
    int depth = 0;
    std::optional<std::size_t> parent;  // the presented step that removed the sub-assembly it takes apart

    double length() const;
    // The offset at `t` ∈ [0, 1] of the step, by arc length along the path.
    Eigen::Vector3d offsetAt(double t) const;
};

struct PartPose {
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();
    bool present = true;  // false: not part of the picture at this time (removed, or not yet assembled)
};

// A guide of an action diagram: where a unit's anchor travels, in presentation order (arrows
// point from points[i] to points[i + 1]).
struct PresentationGuide {
    std::size_t step = 0;
    std::vector<Eigen::Vector3d> points;  // world coordinates
};

class StepPresentation {
public:
    StepPresentation() = default;
    StepPresentation(const Assembly& assembly, const PlanResult& plan, PresentationOrder order);

    PresentationOrder order() const { return m_order; }
    std::size_t size() const { return m_steps.size(); }
    bool empty() const { return m_steps.empty(); }
    const PresentedStep& step(std::size_t index) const { return m_steps[index]; }
    const std::vector<PresentedStep>& steps() const { return m_steps; }
    double margin() const { return m_margin; }
    std::size_t partCount() const { return m_partCount; }

    std::optional<std::size_t> stepOfPlanStep(std::size_t planStep) const;
    // The step that moves `part` on its own terms: the innermost one (a part of a separated
    // sub-assembly is moved first with it, then by its own step).
    std::optional<std::size_t> stepMoving(std::uint32_t part) const;

    // Every part at time `t` ∈ [0, 1] of step `index`: the step's parts along its path, the parts
    // present with it at rest, the others (removed, or not yet assembled) absent. A sub-assembly
    // is taken apart on its own, in place.
    std::vector<PartPose> posesAt(std::size_t index, double t) const;
    // An action diagram of steps [first, first + count): what is present when the group starts (in
    // disassembly order), the group's parts at their separated offsets.
    std::vector<PartPose> groupPoses(std::size_t first, std::size_t count) const;
    std::vector<PresentationGuide> groupGuides(std::size_t first, std::size_t count) const;
    // The parts the steps [first, first + count) move, sorted.
    std::vector<std::uint32_t> groupParts(std::size_t first, std::size_t count) const;

    // The exploded view at `amount` ∈ [0, 1] (0 assembled): each part offset along its removal
    // path to the separated pose, further out along the last direction until it clears the
    // exploded boxes of the units removed after it, so spacing grows with sequence depth.
    std::vector<Eigen::Vector3d> explodedOffsets(double amount) const;
    // Distinct motion directions of the sequence (segments within 10° count as one).
    int directionCount() const;

private:
    std::size_t disassemblyIndex(std::size_t index) const;
    std::vector<PartPose> disassemblyPoses(std::size_t k, double t) const;

    PresentationOrder m_order = PresentationOrder::Disassembly;
    std::vector<PresentedStep> m_steps;                // in presentation order
    std::vector<std::vector<std::uint32_t>> m_scopes;  // per disassembly step: parts present at its start
    std::vector<Eigen::Vector3d> m_explodedStep;       // per disassembly step: its own exploded offset
    std::size_t m_partCount = 0;
    double m_margin = 0;
};

}  // namespace unbolt::model
