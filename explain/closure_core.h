// Closure cores (the default method, for deadlocks and livelocks alike): the group-MUS of
// the closure query (encoder/unroll_closure.h) over every counterstrategy node reachable
// from the start, with the system goals the counterstrategy keeps false on its cycles.
// Under those sentences the environment's plays from the start are exactly the
// counterstrategy's, so the core is unrealizable by construction (the pipeline still
// verifies it by realizability); the cost follows the counterstrategy's nodes, not a depth.
// The path by which the environment forces the robot into a trap or a deadlock is part of
// what is closed, so the sentences that keep the robot on it are in the core.
#pragma once

#include <optional>

#include "explain/explanation.h"
#include "explain/minimize.h"

namespace gr1x {

struct ClosureOutcome {
    bool found = false;    // a core came out (false: the query was satisfiable, an internal error, noted)
    bool checked = false;  // the oracle's arena confirmed it: recorded there as unrealizable
    // With `checked`: the core less the members without which the closure still holds
    // (compared modulo the variables the rest leaves unread), each such set recorded
    // unrealizable in the oracle.
    std::optional<CoreSet> closed;
};

// The start closed: under `all` the losing initial node with the fewest reachable nodes;
// under env-all-sys-exists every initial node (one input x0), and then the system's
// initial conditions take part in the core. Fills e.core (safety, init, goals), e.depth
// (1), e.sat_calls, e.goal and e.trap_nodes (the nodes on cycles), e.deadlocks (each
// reachable deadlock with the core's safeties that forbid every reply there, at most
// options.max_deadlocks) and e.unexplained_deadlocks (the rest).
// The group-MUS does not try the groups that `oracle` knows to be critical. The core is
// then checked without SAT: every reply (and start) the core allows at the closed nodes,
// enumerated from its formulas, must be one the counterstrategy answers. That, with the
// solver's counterstrategy, makes the core unrealizable; the oracle records it so (no
// arena, no fixpoint needed).
// Everything it builds is charged to `budget` (if any).
ClosureOutcome explain_by_closure(const Gr1Spec& spec, const Counterstrategy& cs, InitSemantics init,
                                  const ExplainOptions& options, RealizabilityOracle& oracle, Explanation& e,
                                  ResourceBudget* budget = nullptr);

}  // namespace gr1x
