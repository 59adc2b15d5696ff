#include "explain/livelock_core.h"

#include <algorithm>
#include <set>

#include "encoder/mus.h"
#include "encoder/unroll_paper.h"
#include "encoder/unroll_reactive.h"
#include "explain/core_check.h"
#include "explain/query_dump.h"
#include "graph/preventing_cycles.h"
#include "graph/strategy_graph.h"
#include "graph/workspace_graph.h"

namespace gr1x {

namespace {

// Where deepening starts: the workspace's diameter (a goal farther than the unrolling
// proves nothing but the topology), or 1 without a map.
uint32_t start_depth(const Gr1Spec& spec) {
    if (!spec.workspace || spec.workspace->pieces.empty()) return 1;
    const WorkspaceGraph w(*spec.workspace);
    const uint32_t d = w.diameter();
    return d == kUnreachable ? static_cast<uint32_t>(spec.workspace->pieces.size()) : std::max(1U, d);
}

struct TrapComponent {
    uint32_t goal;
    std::vector<uint32_t> nodes;       // the component
    std::vector<uint32_t> with_exits;  // plus the deadlock nodes it can fall into
    Cycle walk;
};

// The bytes of the traps' node lists and walks.
uint64_t traps_bytes(const std::vector<TrapComponent>& traps) {
    uint64_t b = heap_bytes(traps);
    for (const auto& t : traps) b += heap_bytes(t.nodes) + heap_bytes(t.with_exits) + heap_bytes(t.walk);
    return b;
}

// The bytes of the components' node lists, walks and enumerated cycles.
uint64_t cycles_bytes(const PreventingCycles& pc) {
    uint64_t b = heap_bytes(pc.components);
    for (const auto& c : pc.components) {
        b += heap_bytes(c.nodes) + heap_bytes(c.walk) + heap_bytes(c.cycles) + heap_bytes(c.exits) +
             heap_bytes(c.deadlock_exits);
        for (const auto& cycle : c.cycles) b += heap_bytes(cycle);
    }
    return b;
}

std::vector<TrapComponent> find_traps(const Counterstrategy& cs, std::optional<uint32_t> culprit,
                                      ResourceBudget* budget) {
    std::vector<uint32_t> goals = prevented_goals(cs);
    if (culprit) {
        goals.erase(std::remove(goals.begin(), goals.end(), *culprit), goals.end());
        goals.insert(goals.begin(), *culprit);
    }
    const NodeGraph g = counterstrategy_graph(cs);
    MemoryCharge graph(budget);
    graph.set(graph_bytes(g), [&] {
        return "after building the graph of the counterstrategy's " + std::to_string(cs.nodes.size()) + " nodes";
    });
    for (const uint32_t k : goals) {
        const PreventingCycles pc = preventing_cycles(cs, g, k);
        MemoryCharge cycles(budget);
        cycles.set(cycles_bytes(pc), [&] { return "after finding the cycles that prevent goal " + std::to_string(k); });
        std::vector<TrapComponent> traps;
        for (const size_t t : pc.traps()) {
            const auto& c = pc.components[t];
            TrapComponent trap{k, c.nodes, c.nodes, c.walk};
            trap.with_exits.insert(trap.with_exits.end(), c.deadlock_exits.begin(), c.deadlock_exits.end());
            std::sort(trap.with_exits.begin(), trap.with_exits.end());
            traps.push_back(std::move(trap));
        }
        if (!traps.empty()) return traps;
    }
    return {};
}

// The union of the MUS of every trap at depth d; false when some query was satisfiable.
bool cores_at(const Gr1Spec& spec, const ExplainOptions& o, const Counterstrategy& cs,
              const std::vector<TrapComponent>& traps, uint32_t d, std::set<uint32_t>& safety, Explanation& e,
              ResourceBudget* budget) {
    for (size_t t = 0; t < traps.size(); ++t) {
        const TrapComponent& trap = traps[t];
        encoder::Unrolling u =
            o.unroll == UnrollMethod::Reactive
                ? encoder::unroll_reactive(spec, cs, {trap.with_exits, trap.nodes, trap.goal, d}, {}, budget).unrolling
                : encoder::unroll_paper(spec, cs, trap.walk, trap.goal, d, {}, budget);
        dump_query(o, u.encoding.cnf(), "livelock_trap" + std::to_string(t) + "_depth" + std::to_string(d));
        count_query(e, u.encoding.cnf().clauses().size());
        const encoder::MusResult mus = encoder::group_mus(u.encoding.cnf(), {}, budget);
        e.sat_calls += mus.sat_calls;
        if (!mus.unsat) return false;
        for (const uint32_t c : encoder::conjuncts_of(u.encoding.cnf(), mus.core)) safety.insert(c);
    }
    return true;
}

}  // namespace

bool explain_livelock(const Gr1Spec& spec, const ExplainOptions& options, Explanation& e, ResourceBudget* budget) {
    const Counterstrategy& cs = *e.result.counterstrategy;
    const auto& diag = *e.result.diagnosis;
    const std::vector<TrapComponent> traps = find_traps(cs, diag.culprit_goal, budget);
    MemoryCharge traps_charge(budget);
    traps_charge.set(traps_bytes(traps), [] { return std::string("after finding the traps"); });
    if (traps.empty()) {
        e.notes.push_back("the counterstrategy has no trap (a component of Q_k it never leaves)");
        return false;
    }
    e.goal = traps.front().goal;
    for (const auto& t : traps) e.trap_nodes.insert(e.trap_nodes.end(), t.nodes.begin(), t.nodes.end());
    const uint32_t bound =
        std::min<uint32_t>(options.max_depth, std::max<uint32_t>(1, static_cast<uint32_t>(cs.nodes.size())));
    uint32_t d = options.depth.value_or(std::min(start_depth(spec), bound));
    // Under env-all-sys-exists the initial conditions start in the core (trimmed later).
    const std::vector<uint32_t> initial = options.solve.init.value_or(spec.init) == InitSemantics::EnvAllSysExists
                                              ? user_initial_conditions(spec)
                                              : std::vector<uint32_t>{};
    for (;;) {
        if (options.solve.progress)  // the core search, on the progress line of long runs
            options.solve.progress(Progress{"core depth " + std::to_string(d), cs.nodes.size(), 0, 0});
        std::set<uint32_t> safety;
        const bool unsat = in_phase(
            [&] {
                return "the livelock unrolling at depth " + std::to_string(d) + ", " + std::to_string(e.sat_calls) +
                       " SAT calls before it";
            },
            [&] { return cores_at(spec, options, cs, traps, d, safety, e, budget); });
        if (!unsat) {
            e.notes.push_back("depth " + std::to_string(d) + ": the unrolling is satisfiable (the robot escapes it)");
        } else {
            CoreSet core{{safety.begin(), safety.end()}, {*e.goal}, initial};
            ++e.verify_checks;
            const bool unrealizable =
                in_phase([&] { return "the check of the livelock core found at depth " + std::to_string(d); },
                         [&] { return core_is_unrealizable(spec, core, options.solve, budget); });
            if (unrealizable) {
                e.core = std::move(core);
                e.depth = d;
                e.verified = true;
                return true;
            }
            e.notes.push_back("depth " + std::to_string(d) + ": the core found is realizable without the rest");
            if (!e.verified && e.core.safety.empty())
                e.core = CoreSet{{safety.begin(), safety.end()}, {*e.goal}, initial};
        }
        if (options.depth || d >= bound) return false;
        d = std::min(bound, d + std::max(1U, d / 2));
    }
}

}  // namespace gr1x
