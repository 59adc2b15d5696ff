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

bool wins(const Arena& a, const GoalSets& goals, InitSemantics init, const ResourceBudget* budget) {
    SysFixpointOptions o;
    o.budget = budget;
    o.keep_going = [&](const Bitset& upper) { return initial_condition_holds(a, upper, init); };
    const SysFixpoint fp = solve_sys_fixpoint(a, goals, o);
    return fp.complete && initial_condition_holds(a, fp.winning, init);
}

GoalSets goals_of(const Arena& a) { return GoalSets{a.env_goals, a.sys_goals}; }

// States from which some path (both players cooperating: any move, any reply) meets every
// goal of `goals` infinitely often: backward reachability from the fair strongly connected
// components (those with an internal edge in each goal), and from the states not expanded
// when `unexpanded_too`. Linear in the arena.
Bitset fair_reachable(const Arena& a, const std::vector<const Bitset*>& goals, bool unexpanded_too) {
    const uint32_t n = a.num_states();
    const StateComponents sc = state_components(a);
    const std::vector<uint32_t>& comp = sc.component;
    const uint32_t comps = sc.count;
    std::vector<std::vector<bool>> covered(comps, std::vector<bool>(goals.size(), false));
    for (uint32_t e = 0; e < a.num_edges(); ++e) {
        const uint32_t s = a.move_state[a.edge_move[e]];
        const uint32_t t = a.edge_target[e];
        if (comp[s] != comp[t]) continue;
        for (size_t i = 0; i < goals.size(); ++i)
            if (goals[i]->test(e)) covered[comp[s]][i] = true;
    }
    Bitset good(n);
    std::vector<uint32_t> queue;
    for (uint32_t s = 0; s < n; ++s) {
        const auto& c = covered[comp[s]];
        const bool fair = std::all_of(c.begin(), c.end(), [](bool b) { return b; }) && !c.empty();
        if (fair || (unexpanded_too && s >= a.expanded)) {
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

}  // namespace

std::optional<bool> cooperatively_satisfiable(const Arena& a, InitSemantics init) {
    std::vector<const Bitset*> goals;
    for (const auto& g : a.env_goals) goals.push_back(&g);
    for (const auto& g : a.sys_goals) goals.push_back(&g);
    const auto holds = [&](bool unexpanded_too) {
        const Bitset z = fair_reachable(a, goals, unexpanded_too);
        const auto& starts = a.init_group_states;
        auto in_z = [&](uint32_t s) { return z.test(s); };
        return init == InitSemantics::All ? std::all_of(starts.begin(), starts.end(), in_z)
                                          : std::any_of(starts.begin(), starts.end(), in_z);
    };
    // A fair cycle among expanded states is one of the whole arena; with the states not
    // expanded counted as fair, a "no" is one of the whole arena too.
    if (holds(false)) return true;
    if (a.complete() || !holds(true)) return false;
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
                      const ResourceBudget* budget) {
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
    if (!wins(a, g, init, budget)) return;
    d.vacuous = true;
    std::vector<const Bitset*> env_goals;
    for (const auto& goal : a.env_goals) env_goals.push_back(&goal);
    const Bitset keepable = fair_reachable(a, env_goals, false);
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
                      const ResourceBudget* budget) {
    GoalSets safety{{Bitset(a.num_edges(), true)}, {Bitset(a.num_edges(), true)}};
    d.failure = wins(a, safety, init, budget) ? Failure::Livelock : Failure::Deadlock;
    const std::optional<bool> satisfiable = cooperatively_satisfiable(a, init);
    GR1X_ASSERT(satisfiable.has_value());  // solve() builds the whole arena otherwise
    d.unsatisfiable = !*satisfiable;
    for (uint32_t j = 0; j < spec.part(Part::SysGoals).size() && a.complete(); ++j)
        if (a.sys_goals[j].none()) d.unreachable_goals.push_back(j);
    if (d.failure == Failure::Livelock) {
        GoalSets g = goals_of(a);
        for (uint32_t i = 1; i <= a.sys_goals.size(); ++i) {
            g.sys.assign(a.sys_goals.begin(), a.sys_goals.begin() + i);
            if (!wins(a, g, init, budget)) {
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
                   const ResourceBudget* budget) {
    if (budget != nullptr) {
        // Copies of the goal sets (edges), the strongly connected components (states).
        const uint64_t goals = arena.env_goals.size() + arena.sys_goals.size() + 2;
        const uint64_t bytes = goals * (arena.num_edges() / 8 + 8) + uint64_t{arena.num_states()} * 32;
        budget->need(0, bytes, [] { return std::string("before the diagnosis"); });
    }
    Diagnosis d;
    d.realizable = realizable;
    if (realizable) {
        diagnose_vacuity(spec, arena, init, d, budget);
        if (!d.vacuous) d.summary = "Realizable: a controller exists.";
    } else {
        diagnose_failure(spec, arena, init, d, budget);
    }
    return d;
}

}  // namespace gr1x
