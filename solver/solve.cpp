#include "solver/solve.h"

#include <algorithm>
#include <chrono>
#include <string>

#include "solver/arena.h"
#include "solver/env_fixpoint.h"
#include "solver/partial_game.h"
#include "solver/strategy_builder.h"
#include "solver/sys_fixpoint.h"
#include "spec/invariant.h"

namespace gr1x {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The arena with the goals of what failed (SolveOptions::counterstrategy_for_failure).
Arena arena_of_failure(const Arena& arena, const Diagnosis& d) {
    Arena a = arena;
    if (d.failure == Failure::Deadlock) {
        a.env_goals.assign(1, Bitset(a.num_edges(), true));
        a.sys_goals.assign(1, Bitset(a.num_edges(), true));
    } else if (d.culprit_goal) {
        a.sys_goals.resize(*d.culprit_goal + 1);
    }
    return a;
}

SolveCounts count(const Arena& a, const Bitset& w, bool exact) {
    SolveCounts c;
    c.reachable = a.num_states();
    c.exact = exact;
    w.for_each([&](uint32_t s) {
        ++c.winning;
        const bool e = a.env_init.test(s);
        const bool y = a.sys_init.test(s);
        c.winning_env_init += e ? 1 : 0;
        c.winning_sys_init += y ? 1 : 0;
        c.winning_both += (e && y) ? 1 : 0;
    });
    return c;
}

// The arena's size and its initial facts.
void record_arena(SolveResult& result, const Arena& arena) {
    result.stats.states = arena.num_states();
    result.stats.dropped_variables = static_cast<uint32_t>(arena.dropped_vars.size());
    result.stats.lost_states_pruned = arena.pruned;
    result.stats.expanded_states = arena.expanded;
    result.stats.env_moves = arena.num_moves();
    result.stats.edges = arena.num_edges();
    result.stats.arena_bytes = arena.bytes();
    result.env_init_satisfiable = arena.num_init_groups() > 0;
    result.init_satisfiable = !arena.init_group_states.empty();
    result.env_without_sys_init = false;
    for (uint32_t g = 0; g < arena.num_init_groups(); ++g)
        result.env_without_sys_init |= arena.init_group_begin[g] == arena.init_group_begin[g + 1];
}

// The environment's winning strategy on `arena` (unrealizable), against what failed with
// SolveOptions::counterstrategy_for_failure. On a part (partial_game.h) it stays among the
// states expanded: the others are won by the system there.
void add_counterstrategy(const Arena& arena, InitSemantics init, const SolveOptions& options, ResourceBudget& budget,
                         SolveResult& result) {
    if (options.progress) options.progress(Progress{"counterstrategy", arena.num_states(), arena.num_edges(), 0});
    const auto counterstrategy_on = [&](const Arena& a) {
        const EnvFixpoint efp = solve_env_fixpoint(a, true, &budget);
        budget.hold(uint64_t{a.num_states()} * 4 * (2 + a.sys_goals.size() * a.env_goals.size()));
        return build_counterstrategy(a, efp, init, &budget);
    };
    if (options.counterstrategy_for_failure && result.diagnosis) {
        budget.hold(arena.bytes());  // the copy with fewer goals
        const Arena failed = arena_of_failure(arena, *result.diagnosis);
        result.counterstrategy = counterstrategy_on(failed);
    } else {
        result.counterstrategy = counterstrategy_on(arena);
    }
    result.counterstrategy->omits_lost_replies = arena.pruned;
    result.counterstrategy->dropped_vars = arena.dropped_vars;
}

// The verdict on a part of the arena (ArenaOptions::stop_at_states), into `result`, when
// the part decides it (partial_game.h); `result` then holds the whole answer, with the
// counterstrategy when asked.
bool decided_on_part(const Gr1Spec& spec, Arena& arena, InitSemantics init, const SolveOptions& options,
                     ResourceBudget& budget, SolveResult& result) {
    const auto t0 = std::chrono::steady_clock::now();
    const auto v = decide_on_part(spec, arena, init, options.diagnose, budget);
    if (!v) return false;
    result.stats.decided_on_part = true;
    result.realizable = v->realizable;
    result.diagnosis = v->diagnosis;
    result.stats.fixpoint_iterations = v->fixpoint_iterations;
    result.stats.attractor_passes = v->attractor_passes;
    result.stats.fixpoint_seconds = seconds_since(t0);
    result.counts.reachable = arena.num_states();
    const auto t1 = std::chrono::steady_clock::now();
    if (!result.realizable && options.counterstrategy) add_counterstrategy(arena, init, options, budget, result);
    result.stats.extraction_seconds = seconds_since(t1);
    if (options.keep_arena) result.arena = std::move(arena);
    return true;
}

// What a win where the system keeps one reply per move says (SolveOptions::one_reply_first).
Diagnosis one_reply_diagnosis() {
    Diagnosis d;
    d.realizable = true;
    d.vacuity_unknown = true;
    d.summary =
        "Realizable: a controller exists (found where the robot keeps one reply per move, which cannot tell "
        "whether it could also win by forcing the environment to break its assumptions).";
    return d;
}

// SolveOptions::one_reply_first: the system's win on the game where it keeps one reply
// per move, into `result` (the whole answer then); false when it does not win there.
bool decided_with_one_reply(const Gr1Spec& spec, ArenaOptions ao, InitSemantics init, const SolveOptions& options,
                            ResourceBudget& budget, SolveResult& result) {
    const auto t0 = std::chrono::steady_clock::now();
    ao.one_reply = true;
    ao.stop_at_forced_deadlock.reset();  // a deadlock there may be one of the choice alone
    ao.stop_at_states = budget.limits().max_states;
    Arena arena = build_arena(spec, ao, budget);
    ++result.stats.arena_builds;
    result.stats.arena_seconds = seconds_since(t0);
    const auto t1 = std::chrono::steady_clock::now();
    PartialVerdict v;
    const bool wins = system_wins_on_part(arena, init, budget, v);
    budget.release(arena.bytes());
    if (!wins) return false;
    record_arena(result, arena);
    result.stats.decided_with_one_reply = true;
    result.realizable = true;
    result.stats.fixpoint_iterations = v.fixpoint_iterations;
    result.stats.attractor_passes = v.attractor_passes;
    result.stats.fixpoint_seconds = seconds_since(t1);
    result.counts.reachable = arena.num_states();
    if (options.diagnose) result.diagnosis = one_reply_diagnosis();
    return true;
}

}  // namespace

ResourceLimits limits_of(const SolveOptions& options) {
    return ResourceLimits{options.max_states, options.max_memory_bytes, options.deadline};
}

SolveResult solve(const Gr1Spec& spec, const SolveOptions& options) {
    return solve(spec, options, ResourceBudget(limits_of(options)));
}

SolveResult solve(const Gr1Spec& spec, const SolveOptions& options, const ResourceBudget& outer) {
    const InitSemantics init = options.init.value_or(spec.init);
    SolveResult result;
    auto t0 = std::chrono::steady_clock::now();
    ArenaOptions ao;
    ResourceBudget budget = outer;  // what the caller holds; what this solve holds goes with the copy
    ao.limits = budget.limits();
    ao.progress = options.progress;
    const bool verdict_only = !options.strategy && !options.counterstrategy && !options.exact_counts;
    const bool counterstrategy_only = options.counterstrategy && !options.strategy && !options.exact_counts;
    ao.drop_unread_variables = options.drop_unread_variables &&
                               (verdict_only || (options.counterstrategy_without_unread && counterstrategy_only));
    ao.keep_initial_inputs = !verdict_only;
    const bool lost_replies_omissible = options.counterstrategy_without_lost_replies && counterstrategy_only;
    ao.prune_lost_states = options.prune_lost_states && (verdict_only || lost_replies_omissible);
    if (options.stop_at_forced_deadlock && verdict_only) ao.stop_at_forced_deadlock = init;
    const uint64_t max_states = budget.limits().max_states;
    const bool on_part = verdict_only || (counterstrategy_only && options.counterstrategy_on_part);
    uint64_t cap = on_part && options.decide_on_part ? max_states : 0;
    if (on_part && options.grow_from_states > 0) cap = std::min(options.grow_from_states, max_states);
    // A part is also tried where the build passes 45 % of the memory left (finishing and
    // solving it takes most of the rest); when it decides nothing, the build goes on.
    ao.stop_at_bytes = cap > 0 ? budget.room(0) / 20 * 9 : 0;
    if (options.one_reply_first && verdict_only && decided_with_one_reply(spec, ao, init, options, budget, result))
        return result;
    Arena arena;
    for (;;) {
        ao.stop_at_states = cap;
        arena = build_arena(spec, ao, budget);
        ++result.stats.arena_builds;
        if (!arena.capped) break;
        result.stats.arena_seconds = seconds_since(t0);
        record_arena(result, arena);
        if (decided_on_part(spec, arena, init, options, budget, result)) return result;
        budget.release(arena.bytes());
        if (arena.capped_by_memory) {  // on to --max-memory, whose message says where it stops
            ao.stop_at_bytes = 0;
            arena = Arena{};
            continue;
        }
        if (cap >= max_states) {
            budget.check_states(arena.num_states(), [&] {
                return "while building the arena, after " + std::to_string(arena.expanded) + " of " +
                       std::to_string(arena.num_states()) + " states were expanded (" +
                       std::to_string(arena.num_edges()) + " edges), where the part built does not decide the game";
            });
            GR1X_ASSERT(false);  // the cap was passed, so the limit is
        }
        // Initial states beyond the cap come along whatever it is.
        cap = std::min(std::max<uint64_t>(cap, arena.num_states()) * 4, max_states);
        arena = Arena{};
    }
    if (!arena.complete() && options.diagnose && !cooperatively_satisfiable(arena, init)) {
        // The part built cannot tell an unsatisfiable spec from an unrealizable one.
        budget.release(arena.bytes());
        arena = Arena{};
        ao.stop_at_forced_deadlock.reset();
        ao.stop_at_states = 0;
        arena = build_arena(spec, ao, budget);
    }
    result.stats.arena_seconds = seconds_since(t0);
    record_arena(result, arena);

    t0 = std::chrono::steady_clock::now();
    SysFixpointOptions fo;
    fo.ranks = options.strategy;
    fo.progress = options.progress;
    fo.budget = &budget;
    if (!options.exact_counts)
        fo.keep_going = [&](const Bitset& upper) { return initial_condition_holds(arena, upper, init); };
    const SysFixpoint fp = solve_sys_fixpoint(arena, fo);
    result.stats.fixpoint_seconds = seconds_since(t0);
    result.stats.fixpoint_iterations = fp.iterations;
    result.stats.attractor_passes = fp.attractor_passes;
    result.realizable = fp.complete && initial_condition_holds(arena, fp.winning, init);
    result.counts =
        count(arena, fp.winning, fp.complete && arena.dropped_vars.empty() && !arena.pruned && arena.complete());
    budget.hold(fp.rank.size() * uint64_t{arena.num_states()} * 8);  // rank and cell, while the strategy is built

    t0 = std::chrono::steady_clock::now();
    if (result.realizable && options.strategy) {
        if (options.progress) options.progress(Progress{"strategy", arena.num_states(), arena.num_edges(), 0});
        result.strategy = build_strategy(arena, fp, init, &budget);
    }
    if (options.diagnose) result.diagnosis = diagnose(spec, arena, init, result.realizable, &budget, &fp.safe);
    if (!result.realizable && options.counterstrategy) add_counterstrategy(arena, init, options, budget, result);
    result.stats.extraction_seconds = seconds_since(t0);
    if (options.keep_arena) result.arena = std::move(arena);
    return result;
}

}  // namespace gr1x
