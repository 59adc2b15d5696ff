#include "solver/diagnosis.h"

#include <algorithm>

#include "solver/state_components.h"
#include "solver/sys_fixpoint.h"
#include "spec/invariant.h"

namespace gr1x {

std::string_view failure_name(Failure f) {
    switch (f) {
        case Failure::None: return "none";
        case Failure::Deadlock: return "deadlock";
        case Failure::Livelock: return "livelock";
    }
    return "?";
}

namespace {

// `safe`: the arena's safety region when known (SysFixpoint::safe), else null.
bool wins(const Arena& a, const GoalSets& goals, InitSemantics init, const ResourceBudget* budget, const Bitset* safe) {
    SysFixpointOptions o;
    o.budget = budget;
    o.safe_region = safe;
    o.keep_going = [&](const Bitset& upper) { return initial_condition_holds(a, upper, init); };
    const SysFixpoint fp = solve_sys_fixpoint(a, goals, o);
    return fp.complete && initial_condition_holds(a, fp.winning, init);
}

GoalSets goals_of(const Arena& a) { return GoalSets{a.env_goals, a.sys_goals}; }

// Per component of `sc`: does some cycle inside it meet every goal of `goals` (an internal
// edge in each)? Linear in the arena; a component stops being looked at once it is fair.
std::vector<bool> fair_components(const Arena& a, const StateComponents& sc, const std::vector<const Bitset*>& goals) {
    const auto k = static_cast<uint32_t>(goals.size());
    std::vector<uint32_t> missing(sc.count, k);  // per component: the goals no internal edge met yet
    std::vector<bool> met(size_t{sc.count} * k, false);
    std::vector<bool> internal(sc.count, false);
    for (uint32_t s = 0; s < a.num_states(); ++s) {
        const uint32_t c = sc.component[s];
        if (internal[c] && missing[c] == 0) continue;
        for (uint32_t e = a.edge_begin[a.move_begin[s]]; e < a.edge_begin[a.move_begin[s + 1]]; ++e) {
            if (sc.component[a.edge_target[e]] != c) continue;
            internal[c] = true;
            for (uint32_t i = 0; i < k && missing[c] > 0; ++i)
                if (!met[size_t{c} * k + i] && goals[i]->test(e)) {
                    met[size_t{c} * k + i] = true;
                    --missing[c];
                }
            if (missing[c] == 0) break;
        }
    }
    std::vector<bool> fair(sc.count);
    for (uint32_t c = 0; c < sc.count; ++c) fair[c] = internal[c] && missing[c] == 0 && k > 0;
    return fair;
}

// States from which some path (both players cooperating: any move, any reply) meets every
// goal infinitely often: backward reachability from the fair components, and from the
// states not expanded when `unexpanded_too`. Linear in the arena.
Bitset fair_reachable(const Arena& a, const StateComponents& sc, const std::vector<bool>& fair, bool unexpanded_too) {
    const uint32_t n = a.num_states();
    Bitset good(n);
    std::vector<uint32_t> queue;
    for (uint32_t s = 0; s < n; ++s) {
        if (fair[sc.component[s]] || (unexpanded_too && s >= a.expanded)) {
            good.set(s);
            queue.push_back(s);
        }
    }
    for (size_t h = 0; h < queue.size(); ++h) {
        const uint32_t t = queue[h];
        for (uint32_t k = a.rev_begin[t]; k < a.rev_begin[t + 1]; ++k) {
            const uint32_t s = a.move_state[a.edge_move[a.rev_edge[k]]];
            if (!good.test(s)) {
                good.set(s);
                queue.push_back(s);
            }
        }
    }
    return good;
}

// States from which some infinite path (any move, any reply) leaves: the greatest set in
// which every state has an edge into the set; the states not expanded belong to it when
// `unexpanded_too`. Where every goal is TRUE it is fair_reachable, without the components.
Bitset infinite_paths(const Arena& a, bool unexpanded_too) {
    const uint32_t n = a.num_states();
    Bitset x(n, true);
    std::vector<uint32_t> count(n);
    std::vector<uint32_t> queue;
    for (uint32_t s = 0; s < n; ++s) {
        count[s] = a.edge_begin[a.move_begin[s + 1]] - a.edge_begin[a.move_begin[s]];
        if (count[s] == 0 && !(unexpanded_too && s >= a.expanded)) {
            x.reset(s);
            queue.push_back(s);
        }
    }
    for (size_t h = 0; h < queue.size(); ++h) {
        const uint32_t t = queue[h];
        for (uint32_t k = a.rev_begin[t]; k < a.rev_begin[t + 1]; ++k) {
            const uint32_t s = a.move_state[a.edge_move[a.rev_edge[k]]];
            if (--count[s] == 0 && x.test(s)) {
                x.reset(s);
                queue.push_back(s);
            }
        }
    }
    return x;
}

bool all_true(const std::vector<const Bitset*>& goals) {
    return std::all_of(goals.begin(), goals.end(), [](const Bitset* g) { return g->count() == g->size(); });
}

Bitset fair_reachable(const Arena& a, const std::vector<const Bitset*>& goals) {
    if (all_true(goals)) return infinite_paths(a, false);
    const StateComponents sc = state_components(a);
    return fair_reachable(a, sc, fair_components(a, sc, goals), false);
}

}  // namespace

std::optional<bool> cooperatively_satisfiable(const Arena& a, InitSemantics init) {
    std::vector<const Bitset*> goals;
    for (const auto& g : a.env_goals) goals.push_back(&g);
    for (const auto& g : a.sys_goals) goals.push_back(&g);
    const auto& starts = a.init_group_states;
    const auto holds = [&](auto&& in) {
        return init == InitSemantics::All ? std::all_of(starts.begin(), starts.end(), in)
                                          : std::any_of(starts.begin(), starts.end(), in);
    };
    // Every goal TRUE: a fair cycle is any cycle, and no components are needed.
    const bool any_cycle = all_true(goals);
    StateComponents sc;
    std::vector<bool> fair;
    if (!any_cycle) {
        sc = state_components(a);
        fair = fair_components(a, sc, goals);
        // Starts inside fair components need no search (the usual case).
        if (holds([&](uint32_t s) { return static_cast<bool>(fair[sc.component[s]]); })) return true;
    }
    const auto reach = [&](bool unexpanded_too) {
        const Bitset z = any_cycle ? infinite_paths(a, unexpanded_too) : fair_reachable(a, sc, fair, unexpanded_too);
        return holds([&](uint32_t s) { return z.test(s); });
    };
    // A fair cycle among expanded states is one of the whole arena; with the states not
    // expanded counted as fair, a "no" is one of the whole arena too.
    if (reach(false)) return true;
    if (a.complete() || !reach(true)) return false;
    return std::nullopt;
}

namespace {

std::string goal_words(const Gr1Spec& spec, uint32_t j) {
    const auto& goals = spec.part(Part::SysGoals);
    if (j >= goals.size()) return "goal " + std::to_string(j);
    const auto& p = goals[j].provenance;
    return "goal '" + p.sentence + "'" + (p.pos.line > 0 ? " (line " + std::to_string(p.pos.line) + ")" : "");
}

void diagnose_vacuity(const Gr1Spec& spec, const Arena& a, InitSemantics init, Diagnosis& d,
                      const ResourceBudget* budget, const Bitset* safe) {
    if (a.num_init_groups() == 0) {
        d.vacuous = true;
        d.findings.emplace_back("Environment initial condition is unsatisfiable.");
        d.summary = "Realizable only vacuously: no start satisfies the environment's initial condition.";
        return;
    }
    if (a.init_group_states.empty()) {
        d.vacuous = true;
        d.findings.emplace_back("System initial condition is unsatisfiable together with the environment's.");
        d.summary = "Realizable only vacuously: no start satisfies both initial conditions.";
        return;
    }
    bool env_stuck = true;
    for (const uint32_t s : a.init_group_states) env_stuck = env_stuck && a.move_begin[s] == a.move_begin[s + 1];
    if (env_stuck) {
        d.vacuous = true;
        d.findings.emplace_back("Environment transition relation is unsatisfiable.");
        d.summary = "Realizable only vacuously: the environment's safety assumptions allow it no move at all.";
        return;
    }
    GoalSets g = goals_of(a);
    g.sys.assign(1, Bitset(a.num_edges()));  // the robot aims only at breaking the assumptions
    if (!wins(a, g, init, budget, safe)) return;
    d.vacuous = true;
    std::vector<const Bitset*> env_goals;
    for (const auto& goal : a.env_goals) env_goals.push_back(&goal);
    const Bitset keepable = fair_reachable(a, env_goals);
    bool from_start = true;
    for (const uint32_t s : a.init_group_states) from_start = from_start && keepable.test(s);
    (void)spec;
    if (!from_start) {
        d.findings.emplace_back("Environment highlighted goal(s) inconsistent with transition relation.");
        d.summary =
            "Realizable only vacuously: the environment's goals cannot be met together with its safety assumptions.";
    } else {
        d.findings.emplace_back(
            "Environment is unrealizable because the system can force it to break its assumptions.");
        d.summary =
            "Realizable only vacuously: the robot can force the environment to break its assumptions, so the "
            "controller wins without meeting its goals. Check the assumptions about the environment.";
    }
}

void diagnose_failure(const Gr1Spec& spec, const Arena& a, InitSemantics init, Diagnosis& d,
                      const ResourceBudget* budget, const Bitset* safe) {
    // Every goal TRUE: the robot wins exactly on the safety region.
    bool safety_wins = false;
    if (safe != nullptr) {
        safety_wins = initial_condition_holds(a, *safe, init);
    } else {
        GoalSets safety{{Bitset(a.num_edges(), true)}, {Bitset(a.num_edges(), true)}};
        safety_wins = wins(a, safety, init, budget, nullptr);
    }
    d.failure = safety_wins ? Failure::Livelock : Failure::Deadlock;
    const std::optional<bool> satisfiable = cooperatively_satisfiable(a, init);
    GR1X_ASSERT(satisfiable.has_value());  // solve() builds the whole arena otherwise
    d.unsatisfiable = !*satisfiable;
    // A pruned arena leaves out moves into lost and won states, on which a goal may hold.
    for (uint32_t j = 0; j < spec.part(Part::SysGoals).size() && a.complete() && !a.pruned; ++j)
        if (a.sys_goals[j].none()) d.unreachable_goals.push_back(j);
    if (d.failure == Failure::Livelock) {
        GoalSets g = goals_of(a);
        for (uint32_t i = 1; i <= a.sys_goals.size(); ++i) {
            g.sys.assign(a.sys_goals.begin(), a.sys_goals.begin() + i);
            if (!wins(a, g, init, budget, safe)) {
                d.culprit_goal = i - 1;
                break;
            }
        }
    }
    if (d.failure == Failure::Deadlock) {
        d.findings.emplace_back(d.unsatisfiable
                                    ? "System initial condition inconsistent with transition relation."
                                    : "System is unrealizable because the environment can force a safety violation.");
        d.summary = d.unsatisfiable
                        ? "Unsatisfiable (deadlock): whatever the environment does, the robot reaches a state where "
                          "its safety conditions allow it no move."
                        : "Unrealizable (deadlock): the environment can drive the robot into a state where its next "
                          "input leaves the robot no move allowed by its safety conditions.";
        return;
    }
    const std::string goal = d.culprit_goal ? goal_words(spec, *d.culprit_goal) : std::string("one of its goals");
    const std::string k = d.culprit_goal ? std::to_string(*d.culprit_goal) : "?";
    d.findings.emplace_back(d.unsatisfiable ? "System highlighted goal(s) inconsistent with transition relation: " + k
                                            : "System highlighted goal(s) unrealizable: " + k);
    d.summary = d.unsatisfiable
                    ? "Unsatisfiable (livelock): the robot can never reach " + goal + ", whatever the environment does."
                    : "Unrealizable (livelock): the environment can keep the robot from ever reaching " + goal +
                          ", although the robot can keep moving.";
}

}  // namespace

Diagnosis diagnose(const Gr1Spec& spec, const Arena& arena, InitSemantics init, bool realizable,
                   const ResourceBudget* budget, const Bitset* safe_region) {
    if (budget != nullptr) {
        // Copies of the goal sets (edges), the strongly connected components (states).
        const uint64_t goals = arena.env_goals.size() + arena.sys_goals.size() + 2;
        const uint64_t bytes = goals * (arena.num_edges() / 8 + 8) + uint64_t{arena.num_states()} * 32;
        budget->need(0, bytes, [] { return std::string("before the diagnosis"); });
    }
    Diagnosis d;
    d.realizable = realizable;
    if (realizable) {
        diagnose_vacuity(spec, arena, init, d, budget, safe_region);
        if (!d.vacuous) d.summary = "Realizable: a controller exists.";
    } else {
        diagnose_failure(spec, arena, init, d, budget, safe_region);
    }
    return d;
}

}  // namespace gr1x
