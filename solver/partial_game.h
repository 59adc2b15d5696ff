// Deciding a GR(1) game on a part of its arena (ArenaOptions::stop_at_states).
//
// The states not expanded are counted twice: once as won by the system (they have no
// move: the environment is stuck there), once as lost (one move without reply). The first
// game is easier for the system than the whole one, the second harder, so the
// environment's win on the first and the system's on the second are wins on the whole
// game. A diagnosis is given only when both games agree on it, and the classification
// is monotone between them (deadlock or livelock, the culprit goal, satisfiability,
// vacuity), so it is the whole game's too; but the vacuity of a realizable game may stay
// unknown (Diagnosis::vacuity_unknown): where the part ends, the environment is stuck.
#pragma once

#include <optional>

#include "solver/arena.h"
#include "solver/diagnosis.h"
#include "solver/resource_budget.h"
#include "solver/sys_fixpoint.h"
#include "spec/gr1_spec.h"

namespace gr1x {

struct PartialVerdict {
    bool realizable = false;
    std::optional<Diagnosis> diagnosis;  // with `diagnose`
    uint32_t fixpoint_iterations = 0;    // of the fixpoints solved, summed
    uint64_t attractor_passes = 0;
};

// The verdict on `a` (a part: !a.complete(), unexpanded states without moves) when the
// part decides the game, with the diagnosis when `diagnose` and the part decides that too;
// nullopt otherwise. `a` is the same when it returns (not when a limit of `budget` throws).
std::optional<PartialVerdict> decide_on_part(const Gr1Spec& spec, Arena& a, InitSemantics init, bool diagnose,
                                             const ResourceBudget& budget);

// Does the system win on `a` (a part, or a whole arena) with the states not expanded
// counted as lost? Then it wins the whole game. The fixpoints' figures are added to `v`;
// `a` is the same when it returns (not when a limit of `budget` throws).
bool system_wins_on_part(Arena& a, InitSemantics init, const ResourceBudget& budget, PartialVerdict& v);

}  // namespace gr1x
