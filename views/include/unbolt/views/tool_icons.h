// The icons of the steps' tools and actions (model/step_tools.h), drawn from the SVGs in
// resources/tools: for the Steps panel and for pages and pictures that show a step's tools.
#pragma once

#include "unbolt/model/project_data.h"

#include <QPixmap>
#include <QRect>

class QPainter;

namespace unbolt::views {

// The icon of `tool`, `size` pixels square (device pixels: multiply by the device pixel ratio).
QPixmap toolIcon(model::StepTool tool, int size);
// The icons of `uses` in a row from the left of `rect`, each followed by its size ("4 mm")
// when it has one; as many as fit. Returns the width used.
int paintToolUses(QPainter& painter, const QRect& rect, const std::vector<model::ToolUse>& uses);

}  // namespace unbolt::views
