// The plain data of a project document (DESIGN.md §6): the assembly with its edits, the
// user's constraints and settings, the blocking data, the computed sequence and the author's
// notes on its steps. No signals and no undo here: the Project (project.h) owns one of these
// and is the only place that changes it, through commands.
#pragma once

#include "unbolt/gpu/blocking_engine.h"
#include "unbolt/model/assembly.h"
#include "unbolt/model/planner.h"

#include <QString>

#include <map>
#include <optional>
#include <vector>

namespace unbolt::model {

// What preprocessing produced, as far as planning and queries need it.
struct BlockingData {
    double epsilon = 0;
    double contactDelta = 0;
    int broadResolution = 0;
    int denseResolution = 0;  // r_d of the dense cones
    double coneAngle = 0;     // α in radians
    int dualMidpoints = 0;    // N; 0: dual sampling off
    bool catalog = true;
    bool filter = true;
    gpu::PreprocessStatistics statistics;
    gpu::BlockingStore store;
    gpu::ContactGraph contacts;
    std::vector<gpu::OverlapReport> overlaps;
    std::vector<gpu::GeometryReport> geometryReports;
};

BlockingData blockingData(const gpu::BlockingModel& model);

// A fused group of parts (paper §4.3 "partitioning"): it moves as one until separated, then is
// taken apart on its own. Partitions are disjoint or nested; collapsing one removes it again.
struct Partition {
    QString name;
    std::vector<std::uint32_t> parts;  // sorted
    bool enabled = true;               // false: switched off, kept but not planned with
    bool operator==(const Partition&) const = default;
};

// The constraints the user adds besides partitions.
struct PlanningConstraints {
    std::vector<DesignatedMotion> designated;  // one per unit; a cascaded path is a Path motion
    std::vector<ExcludedDirection> excluded;   // never used by any unit
    std::vector<std::uint32_t> targets;        // sorted; empty: full disassembly
    bool targetsEnabled = true;                // false: switched off, a full disassembly is planned
};

// The preprocessing settings the editor offers (the rest of gpu::BlockingSettings stays at
// its defaults).
struct PreprocessingSettings {
    std::optional<double> epsilon;  // absolute; empty: relative to the model
    int broadResolution = 45;       // 0: off
    int denseResolution = 33;
    double coneAngle = 2.0 * M_PI / 180.0;
    int dualMidpoints = 64;
    bool catalog = true;
    bool filter = true;
    std::optional<double> contactDelta;

    gpu::BlockingSettings blockingSettings() const;
    bool operator==(const PreprocessingSettings&) const = default;
};

struct PlanningSettings {
    std::optional<std::uint32_t> base;  // never moves; empty: the largest component
    bool baseEnabled = true;            // false: switched off, planned as without a base
    bool dualMotions = true;
    bool operator==(const PlanningSettings&) const = default;
};

// The author's words on one step of the sequence, kept by the parts the step moves so that a
// re-plan that keeps the step keeps its title and notes.
struct StepAnnotation {
    QString title;
    QString notes;
    bool empty() const { return title.isEmpty() && notes.isEmpty(); }
    bool operator==(const StepAnnotation&) const = default;
};
using StepKey = std::vector<std::uint32_t>;  // the sorted parts of a step

// The author's arrangement of the computed steps (step_authoring.h applies it): the steps as
// the reader sees them, in order, each the keys of the plan steps it shows as one. Kept by
// parts, as the annotations are, so that it survives a re-plan that keeps those steps. Empty:
// the computed order, one step per plan step.
struct StepEdits {
    std::vector<std::vector<StepKey>> steps;
    bool empty() const { return steps.empty(); }
    bool operator==(const StepEdits&) const = default;
};

// The tools and actions a step's icons show (step_tools.h); the hand tools (hex key,
// screwdriver, hammer, wrench) can be marked unavailable. The values are saved: append only.
enum class StepTool : std::uint8_t { Unscrew, Screw, Lift, Push, Pull, HexKey, Screwdriver, Hammer, Wrench };

struct ToolUse {
    StepTool tool = StepTool::Lift;
    QString size;  // "4 mm" for a hex key or a wrench; free text, may be empty
    bool operator==(const ToolUse&) const = default;
};

// How far from a step's motion an unavailable tool's exclusion reaches: 5°.
constexpr double kToolExclusionTolerance = 5.0 * M_PI / 180.0;

// The tools of one step, kept by its parts like its annotation, with the directions of the
// step's motion when they were set: the motion the tools serve.
struct StepTools {
    std::vector<ToolUse> uses;
    std::vector<Eigen::Vector3d> directions;
    bool operator==(const StepTools&) const = default;
};

// A step's saved camera as plain numbers (the views build their camera from it): the point
// looked at, the direction from it toward the eye, screen up, the distance to the eye, the
// vertical field of view in radians and the projection.
struct StepCamera {
    Eigen::Vector3d pivot = Eigen::Vector3d::Zero();
    Eigen::Vector3d back = Eigen::Vector3d::UnitZ();
    Eigen::Vector3d up = Eigen::Vector3d::UnitY();
    double distance = 1.0;
    double fieldOfView = 30.0 * M_PI / 180.0;
    bool orthographic = false;
    bool operator==(const StepCamera&) const = default;
};

// A label of a step pointing at a part: its text in a box, a leader line to the part. The
// label's offset from the part's anchor is in fractions of the picture's height (x right, y
// down), so it sits alike in the viewport, a step picture and a page.
struct Callout {
    std::uint32_t part = 0;
    QString text;
    double offsetX = 0.14;
    double offsetY = -0.14;
    bool operator==(const Callout&) const = default;
};

// How a step's picture shows the parts besides the ones it moves. The values are saved:
// append only.
enum class ContextDisplay : std::uint8_t { Normal, Faded, Hidden };  // parts that stay
enum class RemovedDisplay : std::uint8_t { Hidden, Ghosted };        // parts already taken out

struct StepDisplay {
    bool highlightMoving = false;  // tint the parts the step moves
    ContextDisplay context = ContextDisplay::Faded;
    double fadedOpacity = 0.22;  // of faded and ghosted parts, kMinFadedOpacity … kMaxFadedOpacity
    RemovedDisplay removed = RemovedDisplay::Hidden;
    bool operator==(const StepDisplay&) const = default;
};
constexpr double kMinFadedOpacity = 0.05;
constexpr double kMaxFadedOpacity = 0.9;

// What the author set for one step's picture, kept by its parts like its annotation.
struct StepView {
    std::optional<StepCamera> camera;  // none: frame the moving parts (views/step_camera.h)
    std::vector<Callout> callouts;
    std::optional<StepDisplay> display;  // none: the project's default
    bool empty() const { return !camera && callouts.empty() && !display; }
    bool operator==(const StepView&) const = default;
};

struct ProjectData {
    Assembly assembly;
    QString modelRevision;  // new for every import; the file rewrites meshes only when it changes
    std::vector<Partition> partitions;
    PlanningConstraints constraints;
    PreprocessingSettings preprocessing;
    PlanningSettings planning;
    std::optional<BlockingData> blocking;
    QString blockingRevision;  // new for every preprocessing; the file writes the store once per revision
    std::optional<PlanResult> sequence;
    std::map<StepKey, StepAnnotation> annotations;
    StepEdits stepEdits;
    std::map<StepKey, StepTools> stepTools;
    std::vector<StepTool> unavailableTools;  // sorted; their steps' motions become excluded (step_tools.h)
    std::map<StepKey, StepView> stepViews;   // cameras, callouts and display of the steps
    StepDisplay stepDisplay;                 // the display of steps that set none of their own

    // The planner's view of the constraints and settings: only those switched on, and for
    // every step that needs an unavailable tool its motion's directions excluded for its parts.
    PlanConstraints planConstraints() const;
};

// A fresh revision id for modelRevision and blockingRevision.
QString newRevision();

// Exact equality of everything a project saves (meshes, blocking store, sequence included);
// used by the tests and to detect that a recovery file holds no edits.
bool sameProject(const ProjectData& a, const ProjectData& b);
bool sameAssembly(const Assembly& a, const Assembly& b);
bool samePlan(const PlanResult& a, const PlanResult& b);
bool sameBlocking(const BlockingData& a, const BlockingData& b);
bool operator==(const DesignatedMotion& a, const DesignatedMotion& b);
bool operator==(const ExcludedDirection& a, const ExcludedDirection& b);

}  // namespace unbolt::model
