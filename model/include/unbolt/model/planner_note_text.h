// The planner's notes (planner_note.h) worded for the user, the parts by their names: one
// sentence per note, which the CLI prints, the Diagnostics panel shows and the sequence JSON
// carries. Translated in the context unbolt::model::PlannerNote.
#pragma once

#include "unbolt/model/assembly.h"
#include "unbolt/model/planner_note.h"

#include <QString>

namespace unbolt::model {

// A note of kind Other is its text as it is.
QString plannerNoteText(const PlannerNote& note, const Assembly& assembly);

// One unit of a pair by name: its parts' names joined by " + ".
QString unitNames(const std::vector<std::uint32_t>& parts, const Assembly& assembly);

// "bolt – nut", the way the note names a pair.
QString pairNames(const InseparablePair& pair, const Assembly& assembly);

}  // namespace unbolt::model
