// The explanation of a specification: the verdict and, for an unrealizable one, the
// unrealizable core (the few sentences that make it impossible), verified by the solver.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "explain/all_cores.h"
#include "explain/minimize.h"
#include "solver/solve.h"
#include "spec/gr1_spec.h"

namespace gr1x {

// How a core is found: the closure of the counterstrategy (one step, the default), or a
// livelock unrolling deepened until the core verifies (the reactive one or the paper's).
enum class UnrollMethod : uint8_t { Closure, Reactive, Paper };

struct ExplainOptions {
    SolveOptions solve;  // limits and progress
    UnrollMethod unroll = UnrollMethod::Closure;
    std::optional<uint32_t> depth;  // reactive, paper: fixed unrolling depth (default: deepen until verified)
    uint32_t max_depth = 64;        // deepening stops here (and at the counterstrategy's size)
    bool minimize = false;          // realizability-minimal core, seeded by the SAT core
    MinimizeMethod minimize_method = MinimizeMethod::Deletion;
    uint32_t all_cores = 0;       // when > 0: enumerate up to this many minimal cores
    bool coarse = false;          // also the earlier method's highlighting
    std::string dump_cnf_dir;     // write every SAT query as DIMACS here when not empty
    uint32_t max_deadlocks = 64;  // distinct deadlocks explained at most (the rest are only listed)
    // Keep every variable in the counterstrategy's states (the HTML report draws them all).
    // Otherwise the closure method solves on the arena without the variables whose current
    // value no formula reads (Counterstrategy::dropped_vars), as check does, and the
    // witnesses leave them out.
    bool every_variable = false;
    // The solve of the spec and those of the realizability checks grow their arenas from
    // this many states (SolveOptions::grow_from_states).
    uint64_t grow_from_states = 0;
    // The realizability checks first solve the game where the robot keeps one reply per
    // move (SolveOptions::one_reply_first): where they are realizable that game often
    // decides them at a fraction of the arena.
    bool one_reply_first = true;
};

// The guarantees an explanation names: system safety conjuncts, initial conditions and
// goals, by index. Under `all` every initial condition is fixed context and `init` is not
// read; under env-all-sys-exists `init` lists the system initial conditions the core needs.
struct CoreSet {
    std::vector<uint32_t> safety;  // indices in SysTrans (user sentences and topology)
    std::vector<uint32_t> goals;   // indices in SysGoals
    std::vector<uint32_t> init;    // indices in SysInit
};

// One deadlock (state, input) and the safety conjuncts that forbid every reply there.
struct DeadlockCase {
    Valuation state;
    Valuation input;
    std::vector<uint32_t> safety;
};

// Where an explanation's time went (the --stats line of explain).
struct ExplainStats {
    double core_seconds = 0;           // finding the SAT core (queries built and their group-MUS)
    double check_seconds = 0;          // realizability checks: verification, trimming, minimization
    uint64_t clauses = 0;              // clauses of every SAT query built, summed
    uint64_t largest_query = 0;        // clauses of the largest one
    uint32_t arena_builds = 0;         // arenas the checks built (a labelled arena counts once)
    uint32_t attraction_proofs = 0;    // checks answered by attraction to a known winning region
    uint32_t one_reply_wins = 0;       // checks decided keeping one reply per move (one_reply_first)
    uint32_t critical_guarantees = 0;  // groups proved critical on the spec's arena (no check needed)
    uint32_t critical_answers = 0;     // questions answered by them instead of a check
    double critical_seconds = 0;       // proving them
};

struct Explanation {
    SolveResult result;      // verdict, diagnosis, counterstrategy
    bool explained = false;  // an unrealizable spec with a core
    std::string method;      // "deadlock", "closure", "reactive", "paper" or "realizability"
    CoreSet core;            // verified, then trimmed by realizability
    CoreSet sat_core;        // what the group-MUS of the unrolling named
    uint32_t depth = 0;      // the unrolling depth that verified (1 for a closure)
    bool verified = false;   // phi_e -> (core + fixed context) is unrealizable
    // Every line of the core was shown needed (the rest without it realizable); false when
    // a check of the deletion reached its own arena's cap (or the run's limit of states or
    // memory) and kept its line.
    bool core_minimal = false;
    uint64_t sat_calls = 0;
    uint32_t verify_checks = 0;                       // realizability checks spent verifying
    std::vector<DeadlockCase> deadlocks;              // each with the safeties that forbid every reply
    std::vector<DeadlockCase> unexplained_deadlocks;  // beyond max_deadlocks: state and input, no safety
    std::vector<uint32_t> trap_nodes;                 // livelock: counterstrategy nodes of the trap explained
    std::optional<uint32_t> goal;                     // the goal that cannot be reached (livelock)
    std::optional<MinimalCore> minimal;               // --minimize
    std::optional<CoreEnumeration> all_cores;         // --all-cores
    std::optional<CoreSet> coarse;                    // --coarse
    std::vector<std::string> notes;                   // what was tried and did not work
    ExplainStats stats;
};

// Counts a SAT query of `clauses` clauses in e.stats.
void count_query(Explanation& e, uint64_t clauses);

// Everything it builds (the solve, the counterstrategy's graph, the SAT queries and their
// solvers, the labelled arena and the realizability checks) is charged to `budget`, a fresh
// one from options.solve's limits when none is given; when it returns, the explanation's
// counterstrategy stays held there (what later phases, repair and the reports, run beside).
// Throws ResourceLimit saying in which phase and how far it got.
Explanation explain(const Gr1Spec& spec, const ExplainOptions& options, ResourceBudget* budget = nullptr);

// The solve an explanation (and `gr1x play`) starts from: `options` with the diagnosis and,
// when unrealizable, the counterstrategy against what failed
// (SolveOptions::counterstrategy_for_failure): for a deadlock the safety game's, every play
// of which ends in a deadlock. With `budget`, solved within it, and the counterstrategy stays
// held there.
SolveResult solve_for_explanation(const Gr1Spec& spec, SolveOptions options, ResourceBudget* budget = nullptr);

// Is phi_e -> (the core's guarantees + topology + the initial conditions: all of them
// under `all`, the core's under env-all-sys-exists) unrealizable? Solved within `budget` if any.
bool core_is_unrealizable(const Gr1Spec& spec, const CoreSet& core, const SolveOptions& options,
                          const ResourceBudget* budget = nullptr);

}  // namespace gr1x
