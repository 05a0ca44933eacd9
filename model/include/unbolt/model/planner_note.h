// A note the planner leaves on its result (PlanResult::notes): what it could not do, with the
// parts it concerns, so that a UI can name them and select them. The planner is Qt-free and
// knows parts by index only: `text` is its sentence for logs; plannerNoteText()
// (planner_note_text.h) words the note with the parts' names for the user.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace unbolt::model {

enum class NoteKind : std::uint8_t {
    Other,             // only `text` (the notes of projects saved before notes had kinds)
    FusedOnlyBroad,    // a fused group without samples of its own moves on its members' broad samples
    FusedCannotMove,   // the same, and the store has no broad samples: it cannot move
    TargetIsBase,      // a target is (in the unit of) the base part: it stays in place
    InseparablePairs,  // stuck units that no sampled motion separates from a blocker, even alone
};

// Two units (their sorted parts) that no sampled motion separates even with only the two present.
struct InseparablePair {
    std::vector<std::uint32_t> first, second;

    bool operator==(const InseparablePair&) const = default;
};

struct PlannerNote {
    NoteKind kind = NoteKind::Other;
    std::string text;                    // the sentence for logs, parts by index
    std::vector<std::uint32_t> parts;    // every part it concerns, sorted: what "Select" selects
    std::vector<InseparablePair> pairs;  // InseparablePairs: all of them (the texts name the first few)

    bool operator==(const PlannerNote&) const = default;
};

}  // namespace unbolt::model
