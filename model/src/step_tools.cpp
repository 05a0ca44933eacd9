// Tools and actions of the steps (see step_tools.h).
#include "unbolt/model/step_tools.h"

#include "unbolt/model/step_authoring.h"

#include <QCoreApplication>

#include <algorithm>

namespace unbolt::model {

bool isHandTool(StepTool tool)
{
    return tool == StepTool::HexKey || tool == StepTool::Screwdriver || tool == StepTool::Hammer ||
           tool == StepTool::Wrench;
}

bool takesSize(StepTool tool)
{
    return tool == StepTool::HexKey || tool == StepTool::Wrench;
}

QString stepToolId(StepTool tool)
{
    switch (tool) {
    case StepTool::Unscrew:
        return QStringLiteral("unscrew");
    case StepTool::Screw:
        return QStringLiteral("screw");
    case StepTool::Lift:
        return QStringLiteral("lift");
    case StepTool::Push:
        return QStringLiteral("push");
    case StepTool::Pull:
        return QStringLiteral("pull");
    case StepTool::HexKey:
        return QStringLiteral("hex_key");
    case StepTool::Screwdriver:
        return QStringLiteral("screwdriver");
    case StepTool::Hammer:
        return QStringLiteral("hammer");
    case StepTool::Wrench:
        return QStringLiteral("wrench");
    }
    return {};
}

std::optional<StepTool> stepToolFromId(const QString& id)
{
    for (StepTool t : kStepTools)
        if (stepToolId(t) == id)
            return t;
    return std::nullopt;
}

QString stepToolName(StepTool tool)
{
    auto tr = [](const char* text) { return QCoreApplication::translate("unbolt::model::StepTools", text); };
    switch (tool) {
    case StepTool::Unscrew:
        return tr("Unscrew");
    case StepTool::Screw:
        return tr("Screw in");
    case StepTool::Lift:
        return tr("Lift");
    case StepTool::Push:
        return tr("Push");
    case StepTool::Pull:
        return tr("Pull");
    case StepTool::HexKey:
        return tr("Hex key");
    case StepTool::Screwdriver:
        return tr("Screwdriver");
    case StepTool::Hammer:
        return tr("Hammer");
    case StepTool::Wrench:
        return tr("Wrench");
    }
    return {};
}

QString toolUsesText(const std::vector<ToolUse>& uses)
{
    QStringList texts;
    for (const ToolUse& use : uses)
        texts << (use.size.isEmpty() ? stepToolName(use.tool)
                                     : QStringLiteral("%1 %2").arg(stepToolName(use.tool), use.size));
    return texts.join(QStringLiteral(", "));
}

StepTools stepTools(const PlanResult& plan, const AuthoredStep& step, std::vector<ToolUse> uses)
{
    StepTools tools;
    tools.uses = std::move(uses);
    for (std::size_t i : step.planSteps)
        for (const gpu::PathSegment& segment : plan.steps[i].motion.segments) {
            const Eigen::Vector3d d = segment.direction.normalized();
            const bool known = std::any_of(tools.directions.begin(), tools.directions.end(),
                                           [&](const Eigen::Vector3d& e) { return e.dot(d) > 1.0 - 1e-9; });
            if (!known)
                tools.directions.push_back(d);
        }
    return tools;
}

std::vector<ToolUse> toggledTool(std::vector<ToolUse> uses, StepTool tool, bool on, const QString& size)
{
    uses.erase(std::remove_if(uses.begin(), uses.end(), [&](const ToolUse& u) { return u.tool == tool; }), uses.end());
    if (on) {
        uses.push_back({tool, size});
        std::stable_sort(uses.begin(), uses.end(),
                         [](const ToolUse& a, const ToolUse& b) { return int(a.tool) < int(b.tool); });
    }
    return uses;
}

}  // namespace unbolt::model
