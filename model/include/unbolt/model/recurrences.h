// Recurring constellations (paper §4.3): every other group of parts that repeats a connected
// selection — the same geometries, the same contacts among them and the same placements
// relative to each other — so that a constraint set on the selection can be carried to all.
#pragma once

#include "unbolt/gpu/contact_graph.h"
#include "unbolt/model/assembly.h"

#include <cstdint>
#include <span>
#include <stdexcept>
#include <vector>

namespace unbolt::model {

// A selection the search cannot start from: empty, a part out of range, not connected.
class RecurrenceError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

// One instance of the selection's constellation.
struct Recurrence {
    std::vector<std::uint32_t> parts;    // sorted
    std::vector<std::uint32_t> mapping;  // mapping[i]: the part that selection[i] corresponds to
    // The world motion x → R x + t that carries the selection's anchor part onto its instance
    // (and, within the tolerance, every selected part onto its counterpart).
    RigidTransform motion;
};

struct Recurrences {
    std::vector<std::uint32_t> selection;  // sorted
    std::uint32_t anchor = 0;              // the selected part the search seeds from
    std::vector<Recurrence> instances;     // the selection itself first, then by seed index
};

// Placement errors are measured as the largest displacement of a corner of the part's local
// bounding box, relative to that box's diagonal.
constexpr double kDefaultRecurrenceTolerance = 1e-3;

// Finds every instance of the constellation of `selection` (sorted or not; duplicates are
// ignored). An instance maps each selected part to a part of the same geometry, every contact
// among the selection to a contact of `contacts`, and places each mapped part where the
// selection's relative placement puts it, seen from the anchor's counterpart: with
// T_i = (R_i, t_i) the world placements, part p maps to p′ iff T_a′ · T_a⁻¹ · T_p ≈ T_p′ up to
// a symmetry of p's geometry (T_a′ likewise up to one of the anchor's: files whose instances
// were detected may turn congruent parts' frames by one). Seeds are the parts with the
// anchor's geometry (the selected geometry with the fewest parts, then vertices), grown along
// contacts in breadth-first order with (bounded) backtracking. Instances are disjoint: the
// selection comes first, then instances are accepted greedily by ascending seed index, each
// the first complete mapping found. Throws RecurrenceError for a bad selection (a selection
// of two or more parts must be connected in `contacts`).
Recurrences findRecurrences(const Assembly& assembly, const gpu::ContactGraph& contacts,
                            std::span<const std::uint32_t> selection, double tolerance = kDefaultRecurrenceTolerance);

// The parts `parts` (a subset of the selection) become in `instance`, sorted. Parts outside
// the selection are left out.
std::vector<std::uint32_t> mappedParts(const Recurrences& recurrences, const Recurrence& instance,
                                       std::span<const std::uint32_t> parts);

}  // namespace unbolt::model
