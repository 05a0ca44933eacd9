// The steps' views in the project file: two settings of the document section, JSON text. No
// key (files written before there were step views): no views, the default display.
#pragma once

#include "unbolt/model/project_data.h"

#include <QString>

#include <map>

namespace unbolt::model::sections {

// [{"parts": [..], "camera": {...}, "callouts": [{...}], "display": {...}}, ..]
QString stepViewsText(const std::map<StepKey, StepView>& views);
// Throws DamagedSection.
std::map<StepKey, StepView> stepViewsFrom(const QString& text, std::size_t partCount);

// {"highlight": bool, "context": n, "opacity": x, "removed": n}; the default: empty.
QString stepDisplayText(const StepDisplay& display);
StepDisplay stepDisplayFrom(const QString& text);

}  // namespace unbolt::model::sections
