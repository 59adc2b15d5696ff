// The reactive livelock unrolling (DESIGN.md section 4, the default method): can the robot,
// obeying the chosen safety groups, reach goal k or escape within d moves against the
// counterstrategy itself?
//
// Given a set S of counterstrategy nodes (the trap), start nodes S0 within S, goal k (or
// none) and depth d, the CNF has, for steps t = 0..d:
//   n[q,t]  (q in S; at step 0 only q in S0)  "the play is at node q at step t";
//   run[t]  (t < d)   "the play goes on from step t to t + 1" (the robot makes move t);
//   esc[t]  (t >= 1)  "the robot's move t - 1 left the counterstrategy's coverage at step t";
//   win[t]            "goal k holds at step t of the play".
// Hard clauses:
//   start      OR_{q in S0} n[q,0];
//   one node   at most one n[q,t] per step among nodes with the same state (nodes with
//              different states exclude each other through their state);
//   state      n[q,t] -> state(q) at step t (every variable);
//   prefix     run[t] -> run[t-1];   run[t] -> OR_q n[q,t];
//   delta_e    run[t] & n[q,t] -> input(q) at step t + 1 (the environment variables);
//   delta_s    run[t] & n[q,t] -> esc[t+1] | OR_{q' in succ(q), q' in S} n[q',t+1];
//   escape     esc[t+1] -> run[t];  esc[t+1] & n[q,t] -> state at t + 1 != state(q') for
//              every q' in succ(q) within S. A successor outside S is therefore an escape,
//              and so is a reply that is no successor at all: one the chosen groups allow
//              though some dropped safety forbids it (a deadlock node has no successor, so
//              any reply the chosen groups allow escapes);
//   goal       win[t] -> goal k at step t, and win[t] -> run[t-1] (t >= 1) for a state goal;
//              a transition goal (one reading primed variables) has win[t] -> run[t], t < d;
//              win[t] -> !n[q,t] for every deadlock node q (reaching the goal there does not
//              help: the environment's next input leaves no legal reply), so a trap of
//              deadlock nodes asks exactly whether some reply is legal (unroll_deadlock);
//   win        OR_t win[t] | OR_t esc[t] (only the esc[t] without a goal).
// Groups: every system safety conjunct c at every step t < d, as run[t] -> c at step t
// (the robot obeys the safety on every move it makes; after the play ends nothing is asked).
// The environment's safety and goals are not encoded: the counterstrategy's inputs are
// legal by construction.
// With every safety present the CNF is UNSAT when S is closed under delta_s (every successor
// of a node of S is in S) and goal k is false on S; its group-MUS names the sentences that
// keep the robot inside for d moves. Because any uncovered reply counts as an escape, the
// MUS also keeps sentences that only rule out replies the counterstrategy never meets
// (paper spec1: `Always camera`; fig4: `always not radio`); minimization by realizability
// removes them.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "encoder/sat.h"
#include "encoder/unroll.h"
#include "solver/strategy.h"
#include "spec/gr1_spec.h"

namespace gr1x::encoder {

struct ReactiveQuery {
    std::vector<uint32_t> trap;   // S: counterstrategy node ids
    std::vector<uint32_t> start;  // S0 within S (empty: all of S)
    // k; none: only an escape wins. Use none for a trap that ends in deadlocks (a multi-step
    // deadlock), where visiting a goal on the way does not help the robot.
    std::optional<uint32_t> goal = 0;
    uint32_t depth = 0;  // d
};

struct ReactiveUnrolling {
    Unrolling unrolling;
    std::vector<uint32_t> trap;              // S, in the order of the columns of node_lit
    std::vector<std::vector<Lit>> node_lit;  // [t][i]: n[trap[i], t], 0 when absent
    std::vector<Lit> run;                    // [t], t < d
    std::vector<Lit> escape;                 // [t], 0 at t = 0
    std::vector<Lit> win;                    // [t], 0 where the goal cannot be met or without a goal
};

// Throws std::invalid_argument on unknown node ids, a start node outside the trap or an
// empty start set; std::out_of_range on an unknown goal.
[[nodiscard]] ReactiveUnrolling unroll_reactive(const Gr1Spec& spec, const Counterstrategy& cs,
                                                const ReactiveQuery& query, const UnrollOptions& options = {},
                                                ResourceBudget* budget = nullptr);

// A play read from a model of the reactive unrolling: how the robot gets out.
struct ReactivePlay {
    std::vector<std::optional<uint32_t>> nodes;  // per step 0..end: the node, none at an escape
    std::vector<Valuation> states;               // per step 0..end
    uint32_t end = 0;      // the step where the robot wins (a transition goal: on the move end -> end + 1)
    bool escaped = false;  // at `end`: escaped (true) or reached the goal
};

// The play of the solver's last model (the solver must hold the unrolling's CNF and have
// found a model).
[[nodiscard]] ReactivePlay decode_play(const ReactiveUnrolling& u, const SatSolver& solver);

}  // namespace gr1x::encoder
