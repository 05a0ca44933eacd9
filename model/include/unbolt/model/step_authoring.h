// The author's steps (issue 15): the computed sequence with the author's StepEdits applied —
// plan steps shown as one step ("6 × bolt"), split again, merged and reordered. A pure layer on
// top of the plan: what the Steps panel, the sequence views and print show is
// authoredSequence(plan, edits).
//
// Every edit is checked against the plan's own blocking: a plan step's motion stays what the
// planner chose, so it may only come out once every blocker of that motion (PlanStep::blockers,
// the planner's motion query in the step's level) has gone; a step of a sub-assembly only after
// the step that took the sub-assembly out; and its removal must not leave a piece of what
// remains of its level floating (no longer touching the rest through the contact graph). An
// edit that adds such a problem is refused with the problem, naming the parts.
#pragma once

#include "unbolt/model/project_data.h"

#include <QString>

#include <cstddef>
#include <optional>
#include <vector>

namespace unbolt::model {

// One step as the author arranged it.
struct AuthoredStep {
    std::vector<std::size_t> planSteps;  // indices into the computed PlanResult::steps, in the order they run
    StepKey key;                         // the parts of all of them, sorted: the key of its annotation
    // Its steps in AuthoredSequence::plan: one when its plan steps share one motion (they are
    // drawn moving together), else one each.
    std::size_t presented = 0;
    std::size_t presentedCount = 1;
    bool grouped() const { return planSteps.size() > 1; }
};

// Why a plan step cannot come out where the arrangement puts it.
struct OrderProblem {
    enum class Kind : std::uint8_t {
        Blocked,            // `parts` block its motion and are still there
        LeavesFloating,     // taking it out leaves `parts` touching nothing of the rest
        BeforeSubAssembly,  // `parts`, the sub-assembly it belongs to, has not been taken out yet
    };
    StepKey step;
    Kind kind = Kind::Blocked;
    std::vector<std::uint32_t> parts;  // the offending parts, sorted
    bool operator==(const OrderProblem&) const = default;
};

struct AuthoredSequence {
    std::vector<AuthoredStep> steps;
    // The computed plan in the authored order, each one-motion group merged into one step:
    // what StepPresentation and the views are built from.
    PlanResult plan;
    // Problems of the arrangement (none checked without edits: the computed order is the
    // planner's). Edits are refused when they add one, but a re-plan may change a motion
    // under a kept arrangement: the Steps panel then says so.
    std::vector<OrderProblem> problems;

    // The authored step that presented step `presented` belongs to.
    std::optional<std::size_t> stepOfPresented(std::size_t presented) const;
};

// `contacts` may be null (no floating check). Keys of `edits` that the plan no longer has are
// left out; plan steps that `edits` does not mention run, one step each, after the authored
// step holding the plan step computed before them.
AuthoredSequence authoredSequence(const PlanResult& plan, const StepEdits& edits,
                                  const gpu::ContactGraph* contacts = nullptr);
// Of data.sequence (empty without one), with the blocking data's contacts.
AuthoredSequence authoredSequence(const ProjectData& data);

// The problems of running the plan's steps in `order` (every index once).
std::vector<OrderProblem> orderProblems(const PlanResult& plan, const std::vector<std::size_t>& order,
                                        const gpu::ContactGraph* contacts);

// One sentence for the user: "Bolt 2 cannot come out yet: Cover blocks it."
QString describeProblem(const Assembly& assembly, const OrderProblem& problem);

// What an edit gives: the new edits, or the reason it was refused with the parts to show.
struct StepEditOutcome {
    std::optional<StepEdits> edits;
    QString refusal;
    std::vector<std::uint32_t> offending;
};

// Moves the authored steps `rows` (in their current order) to stand before row `before`
// (rows.size() .. steps: the end).
StepEditOutcome moveSteps(const ProjectData& data, std::vector<std::size_t> rows, std::size_t before);
// Shows the authored steps `rows` as one step, where the first of them stands.
StepEditOutcome mergeSteps(const ProjectData& data, std::vector<std::size_t> rows);
// Shows each plan step of the authored step `row` as a step of its own, in place.
StepEditOutcome splitStep(const ProjectData& data, std::size_t row);
// Auto-grouping: single steps whose parts are instances of one recurring constellation
// (recurrences.h) and whose motions agree (the same world motion, or the same motion in the
// parts' own frames) become one step where they can run together without a problem: gathered
// at the first of them, else at the last, else each run of consecutive ones. `groups` (if
// given) receives how many groups were made; no group: no edits.
StepEditOutcome groupIdenticalSteps(const ProjectData& data, int* groups = nullptr);

// What a page, a picture or an export needs of an authored step.
struct StepSheet {
    std::size_t number = 0;  // 1-based
    QString title;           // the author's, else a default ("6 × Bolt" or the parts' names)
    QString notes;
    std::vector<ToolUse> tools;  // the icons to show (step_tools.h)
    StepKey parts;
    std::size_t presented = 0;  // its first step in AuthoredSequence::plan
    std::size_t presentedCount = 1;
};
std::vector<StepSheet> stepSheets(const ProjectData& data, const AuthoredSequence& sequence);
// The default label of a step's parts: for a group of instances of one geometry their count
// and what their names begin with ("4 × washer" for washer.001, washer.front.002, …; else the
// geometry's name), else the names joined by ", ".
QString stepPartsLabel(const Assembly& assembly, const StepKey& parts, std::size_t planSteps);

}  // namespace unbolt::model
