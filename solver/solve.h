// Solving a GR(1) game explicitly: the verdict, the controller or counterstrategy, and
// the exact counts that slugs' --analyzeInitialPositions reports.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <string>

#include "solver/arena.h"
#include "solver/diagnosis.h"
#include "solver/progress.h"
#include "solver/resource_budget.h"
#include "solver/strategy.h"
#include "spec/gr1_spec.h"

namespace gr1x {

struct SolveOptions {
    std::optional<InitSemantics> init;  // default: the spec's own
    uint64_t max_states = 20'000'000;   // ResourceLimit beyond
    // ResourceLimit beyond: the arena, the fixpoints' ranks and witnesses, the strategy or
    // counterstrategy under construction, the diagnosis' copies (estimates, checked as they grow).
    uint64_t max_memory_bytes = 16ULL << 30;
    std::optional<Deadline> deadline;  // ResourceLimit after (--timeout)
    bool strategy = false;             // extract a controller when realizable
    bool counterstrategy = false;      // extract a counterstrategy when unrealizable
    bool exact_counts = false;         // no early exit: compute the whole winning region
    bool diagnose = false;             // classify the result (see diagnosis.h)
    // With counterstrategy and diagnose: the counterstrategy against what failed, on the
    // same arena: for a deadlock the safety game (no goal on either side: every play ends
    // in a deadlock), for a livelock the system goals up to the culprit (fewer goals, a
    // smaller fixpoint). The explanation needs no more.
    bool counterstrategy_for_failure = false;
    // Leave out of the state the variables whose current value no transition or goal reads
    // (ArenaOptions::drop_unread_variables) when neither a machine nor exact counts are asked for.
    bool drop_unread_variables = true;
    // Likewise, leave out the replies into states the system has lost for sure
    // (ArenaOptions::prune_lost_states).
    bool prune_lost_states = true;
    // With counterstrategy (and no strategy or exact counts): prune the lost states all the
    // same; the counterstrategy then omits the replies into them (Counterstrategy::
    // omits_lost_replies). For readers that count those replies as answered (the explanation).
    bool counterstrategy_without_lost_replies = false;
    // Likewise, with counterstrategy: leave out of the state the variables whose current value
    // no transition or goal reads, but the environment's that a system initial condition
    // reads (ArenaOptions::keep_initial_inputs); the counterstrategy's states then hold a
    // placeholder there (Counterstrategy::dropped_vars). For readers that compare states
    // without those variables (the explanation's closure).
    bool counterstrategy_without_unread = false;
    // Likewise, stop building the arena once the environment can force a deadlock from the
    // initial condition on the states built so far (ArenaOptions::stop_at_forced_deadlock):
    // the verdict and its kind (a deadlock) are known; the counts then cover the part built.
    // Off by default: watching costs about as much again per edge as building it.
    bool stop_at_forced_deadlock = false;
    // Verdict only: when max_states is reached while the states are expanded, decide the
    // game on the part built (partial_game.h) before giving up; so within a nested budget's
    // cap of states.
    bool decide_on_part = true;
    // Likewise with counterstrategy (and no strategy or exact counts): the counterstrategy is
    // then the part's, among the states expanded (SolveResult::arena a part with keep_arena).
    bool counterstrategy_on_part = false;
    // Verdict only (or counterstrategy_on_part): build the arena to at most this many states
    // first and, while the part built does not decide the game, again to four times as
    // many, up to max_states (0:
    // the whole arena at once). Where no part decides, the earlier builds cost a third to 1.3
    // times the last.
    uint64_t grow_from_states = 0;
    // Verdict only: first solve the game where the system keeps one reply per move
    // (ArenaOptions::one_reply), up to max_states states with the others counted as lost;
    // a win there is the answer (its vacuity unknown), otherwise the usual solve follows.
    bool one_reply_first = false;
    std::function<void(const Progress&)> progress;  // called about once a second, may be empty
    // Hand the arena back in SolveResult::arena (for analyses on the same game graph).
    bool keep_arena = false;
};

// Counted over the states reachable from the initial states (theta_e & theta_s) under
// rho_e & rho_s, as slugs --analyzeInitialPositions --restrictToReachableStates does.
struct SolveCounts {
    uint64_t reachable = 0;
    uint64_t winning = 0;           // |W|
    uint64_t winning_env_init = 0;  // |W & theta_e|
    uint64_t winning_sys_init = 0;  // |W & theta_s|
    uint64_t winning_both = 0;      // |W & theta_e & theta_s|
    bool exact = false;             // false when the fixpoint stopped early or variables were dropped
};

struct SolveStats {
    uint64_t states = 0;
    uint32_t dropped_variables = 0;       // left out of the state (SolveOptions::drop_unread_variables)
    bool lost_states_pruned = false;      // SolveOptions::prune_lost_states applied
    uint64_t expanded_states = 0;         // < states: stopped at a forced deadlock, or decided on a part
    bool decided_on_part = false;         // by partial_game.h, on the states expanded
    uint32_t arena_builds = 0;            // more than 1 with grow_from_states or one_reply_first
    bool decided_with_one_reply = false;  // by SolveOptions::one_reply_first
    uint64_t env_moves = 0;
    uint64_t edges = 0;
    uint64_t arena_bytes = 0;
    uint32_t fixpoint_iterations = 0;
    uint64_t attractor_passes = 0;
    double arena_seconds = 0;
    double fixpoint_seconds = 0;
    double extraction_seconds = 0;
};

struct SolveResult {
    bool realizable = false;
    // Facts the diagnosis needs.
    bool env_init_satisfiable = true;   // some x with theta_e
    bool init_satisfiable = true;       // some state with theta_e & theta_s
    bool env_without_sys_init = false;  // some x with theta_e has no y with theta_s
    std::optional<Strategy> strategy;
    std::optional<Counterstrategy> counterstrategy;
    std::optional<Diagnosis> diagnosis;
    std::optional<Arena> arena;  // with SolveOptions::keep_arena; the caller's to charge
    SolveCounts counts;
    SolveStats stats;
};

// The limits of `options`.
ResourceLimits limits_of(const SolveOptions& options);

// Throws ResourceLimit when a limit of `options` is reached.
SolveResult solve(const Gr1Spec& spec, const SolveOptions& options = {});
// The same within `budget` (its limits replace those of `options`): what the caller holds
// there counts, and nothing stays held when it returns (the result is the caller's to charge).
SolveResult solve(const Gr1Spec& spec, const SolveOptions& options, const ResourceBudget& budget);

}  // namespace gr1x
