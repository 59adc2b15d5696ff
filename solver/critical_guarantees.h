// Guarantees an unrealizable specification cannot do without, proved on its own arena: a
// conjunct c is critical when the specification without c is realizable. Dropping
// guarantees never hurts the robot, so a critical conjunct belongs to every unrealizable
// subset of the guarantees: every core keeps it, and a minimization need not check it.
//
// The proofs read only the arena of the whole specification and its winning region W
// (no other arena is built), within a bounded multiple of the arena's size (a few goals,
// the safeties' searches capped in moves and look-ups). They are sound and incomplete:
// "not proved" says nothing.
// - A goal: the fixpoint on the same arena without that goal (exact); likewise without
//   any goal.
// - An initial condition (env-all-sys-exists only): for each initial input without a start
//   in W, a state of W that the other initial conditions allow as its start.
// - A safety: from every start (one per input under env-all-sys-exists) the robot can force
//   the play into states where, under every environment move, it has a reply into W that
//   only c forbids, and then win from W. Forcing is judged on classes of states that agree
//   on the system variables guarding the candidates (`region = 3 -> ...`: the robot's
//   region): from a class the robot surely reaches a next class when every state of the
//   class outside W, under every move, has an edge into it. Replies are enumerated under
//   the conjuncts that can fail at the state, less c, and looked up among W's states.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/arena.h"
#include "solver/labelled_arena.h"
#include "solver/resource_budget.h"
#include "spec/gr1_spec.h"

namespace gr1x {

// The conjuncts to try, by index within their part (the guarantees a minimization may drop).
using CriticalCandidates = DroppableConjuncts;

// Per candidate, in the same order: proved critical.
struct CriticalProofs {
    std::vector<bool> sys_trans;
    std::vector<bool> sys_init;
    std::vector<bool> sys_goals;
    // The specification without any system goal is realizable (the robot can stay safe):
    // every unrealizable subset of the guarantees keeps some goal.
    bool without_goals = false;
};

// Pre: `arena` is build_arena's for `spec` (complete; nothing is proved when it drops an
// environment variable that a system initial condition reads; with lost states pruned,
// safeties with a current-state part are not tried) and `spec` is unrealizable
// under `init` on it. Throws ResourceLimit when a limit of `budget` (if any) is reached;
// std::out_of_range on an unknown index.
CriticalProofs critical_guarantees(const Gr1Spec& spec, const Arena& arena, InitSemantics init,
                                   const CriticalCandidates& candidates, const ResourceBudget* budget = nullptr);

}  // namespace gr1x
