// The closure query (the default method for deadlocks and livelocks): is a set of
// counterstrategy nodes closed under the robot's moves? One step, whatever the depth of
// the trap or the size of the workspace.
//
// For a set N of counterstrategy nodes, closed under successors (every successor of a node
// of N is in N), the CNF has one step, whose variables are the reply y' in the move world
// and the start (x0, y) in the initial world:
//   n[q] (q in N, one per distinct state and input)  "the robot answers at node q";
//   hard   OR_q n[q] (or the initial world);
//   groups n[q] -> c read at q, for every system safety conjunct c: c with the state and the
//          input of q in place (constants folded), so that only the reply stays free; a
//          conjunct TRUE at q gives no clause, one FALSE at q the clause !n[q]. Conjuncts
//          guarded by a known value (`region = r -> ...`) are looked at only where the guard
//          holds, so the CNF follows the nodes, not nodes x conjuncts;
//   hard   n[q] -> the reply is that of no successor of q (a deadlock node has none, so
//          any legal reply there is an escape), compared on the variables the states carry
//          (not on Counterstrategy::dropped_vars).
// With UnrollOptions::lost_replies_closed (the counterstrategy omits the replies into lost
// states), also, in c's group, n[q] -> c's lost-reply closure (encoder/unroll.h) at the
// state the reply leads to, and init -> the closure at the start: such replies and starts
// lose at once and are no escape.
// With an initial input x0 and the initial nodes I (env-all-sys-exists: the counterstrategy
// answers every start (x0, y); I may be empty when no y is allowed), a second world,
// selected by the literal `init`:
//   hard   init -> the environment part is x0; init -> the start is no node of I's;
//   groups init -> c for every SysInit conjunct c of origin User (the others hard).
// UNSAT with every group iff every reply the safeties allow at a node of N is one of its
// successors (so deadlocks stay deadlocks) and, with I, every start the initial conditions
// allow for x0 is a node of I. A group-MUS therefore names sentences under which the
// counterstrategy's plays from I (or from any node of N) are exactly its plays under the
// whole specification: with the system goals the counterstrategy prevents on its cycles,
// the sentences are unrealizable. The environment's safety and goals are not encoded: the
// counterstrategy's inputs are legal by construction.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "encoder/unroll.h"
#include "solver/strategy.h"
#include "spec/gr1_spec.h"

namespace gr1x::encoder {

struct ClosureQuery {
    std::vector<uint32_t> nodes;             // N: counterstrategy node ids, closed under successors
    std::optional<Valuation> initial_input;  // x0 (full length; the environment part is read); none: no initial world
    std::vector<uint32_t> initial;           // I: nodes whose states are the starts (x0, y) answered
    // The initial nodes' states agree with x0 on the environment variables, but on the
    // counterstrategy's dropped ones (a placeholder there; x0 holds real values).
};

struct ClosureUnrolling {
    Unrolling unrolling;              // group_of_conjunct: the SysTrans groups; depth 1, one step of variables
    std::vector<GroupId> init_group;  // per SysInit conjunct: its group, or kHard
    std::vector<Lit> node_lit;        // per entry of query.nodes: n[q]
    Lit init_world = 0;               // 0 without initial nodes
};

// The literals of the query's cases, each once (MusOptions::cases): the distinct n[q], then
// the initial world if there is one.
[[nodiscard]] std::vector<Lit> case_literals(const ClosureUnrolling& u);

// Throws std::invalid_argument on unknown node ids, a set N that is not closed under
// successors, an empty N without an initial world, or an initial node whose input is not x0.
[[nodiscard]] ClosureUnrolling unroll_closure(const Gr1Spec& spec, const Counterstrategy& cs, const ClosureQuery& query,
                                              const UnrollOptions& options = {}, ResourceBudget* budget = nullptr);

}  // namespace gr1x::encoder
