// Tools and actions of the steps (issue 15, the paper's Figure 3): a small set, each with an
// icon (resources/tools/<id>.svg), set per step and saved with the project.
//
// Unavailable tools become excluded motions. A step's tools serve the motion the step had when
// they were set (StepTools::directions: every segment direction of its plan steps). When one
// of the step's hand tools is marked unavailable, the planner may not move the units holding
// the step's parts within 5° of those directions (PlanConstraints::partExcluded): "no
// screwdriver" keeps the screws marked with a screwdriver from their screwing motion, and they
// come out some other way or are reported stuck. Actions (unscrew, screw, lift, push, pull)
// describe the motion and are never unavailable.
#pragma once

#include "unbolt/model/project_data.h"

#include <QString>

#include <array>
#include <optional>

namespace unbolt::model {

struct AuthoredStep;

inline constexpr std::array kStepTools = {StepTool::Unscrew,     StepTool::Screw,  StepTool::Lift,
                                          StepTool::Push,        StepTool::Pull,   StepTool::HexKey,
                                          StepTool::Screwdriver, StepTool::Hammer, StepTool::Wrench};

// A hand tool (can be unavailable), not an action.
bool isHandTool(StepTool tool);
// Hex keys and wrenches come in sizes.
bool takesSize(StepTool tool);
// "hex_key": the file's name for it and its icon's.
QString stepToolId(StepTool tool);
std::optional<StepTool> stepToolFromId(const QString& id);
// "Hex key", translated.
QString stepToolName(StepTool tool);
// "Hex key 4 mm, Unscrew".
QString toolUsesText(const std::vector<ToolUse>& uses);

// The tools of `step` set to `uses`, with the directions of its motion now.
StepTools stepTools(const PlanResult& plan, const AuthoredStep& step, std::vector<ToolUse> uses);
// `uses` with `tool` switched on (with `size`) or off.
std::vector<ToolUse> toggledTool(std::vector<ToolUse> uses, StepTool tool, bool on, const QString& size = {});

}  // namespace unbolt::model
