#include "explain/closure_core.h"

#include <algorithm>
#include <chrono>
#include <set>
#include <stdexcept>

#include "encoder/mus.h"
#include "encoder/sat.h"
#include "encoder/unroll.h"
#include "encoder/unroll_closure.h"
#include "explain/core_check.h"
#include "explain/deadlock_core.h"
#include "explain/query_dump.h"
#include "graph/preventing_cycles.h"
#include "graph/strategy_graph.h"
#include "solver/state_replies.h"

namespace gr1x {

namespace {

constexpr size_t kStartsCompared = 16;       // `all`: losing initial nodes whose reachable parts are compared
constexpr uint32_t kInputsTried = 1U << 12;  // inputs tried when looking for one with no allowed start

// `all`: the losing initial node with the fewest reachable nodes (fewer nodes to close,
// fewer sentences), among the first few.
std::vector<uint32_t> smallest_start(const Counterstrategy& cs, const NodeGraph& g) {
    std::vector<uint32_t> best;
    for (size_t k = 0; k < cs.initial.size() && k < kStartsCompared; ++k) {
        std::vector<uint32_t> r = reachable_nodes(g, {cs.initial[k]});
        if (best.empty() || r.size() < best.size()) best = std::move(r);
    }
    return best;
}

// The initial node's state with its input made real: the counterstrategy's states hold a
// placeholder in the inputs left out (Counterstrategy::dropped_vars), which an environment
// initial condition may read; they get values that satisfy theta_e with the rest, by SAT.
// Any such values do: no system initial condition reads them (SolveOptions::
// counterstrategy_without_unread), nor anything after the start.
Valuation real_initial_input(const Gr1Spec& spec, const Counterstrategy& cs, Valuation state, ResourceBudget* budget) {
    const std::vector<uint32_t> inputs = variables_of(spec.variables, Player::Env);
    if (std::all_of(inputs.begin(), inputs.end(), [&](uint32_t v) { return carries(cs, v); })) return state;
    encoder::Encoding env(spec.variables);
    env.cnf().charge_to(budget, "the initial input");
    for (const auto& c : spec.part(Part::EnvInit)) env.add(c.formula, 0);
    env.ensure_step(0);
    std::vector<encoder::Lit> fixed;
    for (const uint32_t v : inputs)
        if (carries(cs, v)) fixed.push_back(env.value_literal(v, state[v], 0));
    encoder::SatSolver solver = encoder::make_solver(env.cnf(), budget);
    if (!solver.solve(fixed)) throw std::logic_error("the counterstrategy's initial input satisfies no theta_e");
    const Valuation x = env.decode(solver, 0);
    for (const uint32_t v : inputs)
        if (!carries(cs, v)) state[v] = x[v];
    return state;
}

// An input x with theta_e(x) that theta_s allows no start for (env-all-sys-exists: the
// environment wins at once), by SAT over the initial conditions; none when not found
// among the first kInputsTried inputs.
std::optional<Valuation> input_without_start(const Gr1Spec& spec, ResourceBudget* budget) {
    encoder::Encoding env(spec.variables);
    encoder::Encoding both(spec.variables);
    env.cnf().charge_to(budget, "the initial inputs");
    both.cnf().charge_to(budget, "the initial states");
    for (const auto& c : spec.part(Part::EnvInit)) {
        env.add(c.formula, 0);
        both.add(c.formula, 0);
    }
    for (const auto& c : spec.part(Part::SysInit)) both.add(c.formula, 0);
    env.ensure_step(0);
    both.ensure_step(0);
    encoder::SatSolver inputs = encoder::make_solver(env.cnf(), budget);
    encoder::SatSolver starts = encoder::make_solver(both.cnf(), budget);
    const auto xs = variables_of(spec.variables, Player::Env);
    for (uint32_t k = 0; k < kInputsTried && inputs.solve(); ++k) {
        const Valuation x = env.decode(inputs, 0);
        std::vector<encoder::Lit> fixed, block;
        for (const uint32_t v : xs) {
            fixed.push_back(both.value_literal(v, x[v], 0));
            block.push_back(-env.value_literal(v, x[v], 0));
        }
        if (!starts.solve(fixed)) return x;
        inputs.add_clause(block);
    }
    return std::nullopt;
}

// The nodes on cycles (non-trivial strong components) of the subgraph induced by `nodes`.
std::vector<uint32_t> cycle_nodes(const Counterstrategy& cs, const NodeGraph& g, const std::vector<uint32_t>& nodes) {
    std::vector<uint32_t> out;
    for (const auto& c : strong_components_within(g, nodes)) {
        const auto& succ = cs.nodes[c.front()].successors;
        if (c.size() > 1 || std::find(succ.begin(), succ.end(), c.front()) != succ.end())
            out.insert(out.end(), c.begin(), c.end());
    }
    std::sort(out.begin(), out.end());
    return out;
}

// With cs.omits_lost_replies: per SysTrans conjunct, its lost-reply closure when the core
// keeps it (its `core` safeties and every conjunct not of the user's); none otherwise.
std::vector<std::optional<Formula>> kept_closures(const Gr1Spec& spec, const Counterstrategy& cs,
                                                  const std::vector<uint32_t>& core) {
    if (!cs.omits_lost_replies) return {};
    auto closures = encoder::lost_reply_closures(spec);
    const auto& trans = spec.part(Part::SysTrans);
    for (uint32_t c = 0; c < closures.size(); ++c)
        if (trans[c].provenance.origin == Origin::User && !std::binary_search(core.begin(), core.end(), c))
            closures[c].reset();
    return closures;
}

// Does the state `v` fail one of `closures` (the system has lost it at once)?
bool lost_at_once(const std::vector<std::optional<Formula>>& closures, const Valuation& v) {
    return std::any_of(closures.begin(), closures.end(), [&](const auto& f) { return f && !holds(*f, v, v); });
}

// Does the core's spec (`replies`: the safeties `core`) let the robot answer only as the
// counterstrategy does at the closed nodes, and (with an initial input) start only where
// it does? The same question as the closure query, answered by enumerating the replies the
// core allows at those states: replies and starts that the counterstrategy omits as lost
// count as answered.
// `unread`: variables whose value nothing in the core's game reads (no transition reads
// their current value, no goal any value): states that differ only there are alike, so
// replies and starts are compared without them, as without the variables the
// counterstrategy's states do not carry (Counterstrategy::dropped_vars).
// The replies' caches and the nodes seen are charged to `budget` while it runs.
bool answers_at_nodes(const Gr1Spec& spec, StateReplies& replies_of, const std::vector<uint32_t>& core,
                      const Counterstrategy& cs, const encoder::ClosureQuery& query, ResourceBudget* budget,
                      const std::vector<uint32_t>& unread = {}) {
    const auto closures = kept_closures(spec, cs, core);
    const auto alike = [&](Valuation v) {
        for (const uint32_t u : unread) v[u] = 0;
        for (const uint32_t u : cs.dropped_vars) v[u] = 0;
        return v;
    };
    std::set<std::pair<Valuation, Valuation>> seen;
    MemoryCharge held(budget);
    const uint64_t per_node = 2 * (sizeof(Valuation) + 4 * uint64_t{spec.variables.size()}) + 48;
    for (size_t k = 0; k < query.nodes.size(); ++k) {
        const uint32_t q = query.nodes[k];
        if ((k & 0xff) == 0)
            held.set(replies_of.bytes() + seen.size() * per_node, [&] {
                return "while checking the closure at its nodes, after " + std::to_string(k) + " of " +
                       std::to_string(query.nodes.size()) + " nodes";
            });
        const CounterNode& node = cs.nodes[q];
        // Per node exactly: two nodes alike modulo `unread` may differ in what the spec's own
        // arena let the robot answer (a formula outside the rest reads the difference).
        if (!seen.insert({node.state, node.input}).second) continue;
        const auto replies = replies_of.successors(node.state, node.input);
        if (!replies) return false;
        std::set<Valuation> answered;
        for (const uint32_t s : node.successors) answered.insert(alike(cs.nodes[s].state));
        for (const auto& r : *replies)
            if (answered.count(alike(r)) == 0 && !lost_at_once(closures, r)) return false;
    }
    if (!query.initial_input) return true;
    std::set<Valuation> answered;
    for (const uint32_t q : query.initial) answered.insert(alike(cs.nodes[q].state));
    for (const auto& s : replies_of.starts(*query.initial_input))
        if (answered.count(alike(s)) == 0 && !lost_at_once(closures, s)) return false;
    return true;
}

// The variables of `spec` whose value its game never reads: no transition reads the
// current value, no goal either value.
std::vector<uint32_t> unread_in_game(const Gr1Spec& spec) {
    std::vector<uint32_t> out = unread_variables(spec);
    for (const Part p : {Part::EnvGoals, Part::SysGoals})
        for (const auto& c : spec.part(p))
            for (const VarRef r : c.formula.support()) std::erase(out, r.var);
    return out;
}

constexpr uint32_t kClosureShrinks = 64;  // members tried for removal by the closure check

// Drops, in turn, the members of `core` that are not critical and without which the
// closure still holds modulo the variables the rest leaves unread (each such set is
// recorded unrealizable in `oracle`); at most kClosureShrinks tries.
CoreSet shrink_closed(const Gr1Spec& spec, const Counterstrategy& cs, const encoder::ClosureQuery& query,
                      RealizabilityOracle& oracle, CoreSet core, ResourceBudget* budget) {
    std::vector<bool> keep = keep_vector(oracle.groups(), core);
    uint32_t tries = 0;
    for (size_t g = 0; g < keep.size() && tries < kClosureShrinks; ++g) {
        if (!keep[g] || oracle.critical(g) || oracle.groups()[g].part == Part::SysGoals) continue;
        keep[g] = false;
        if (oracle.known(keep).value_or(false)) {
            keep[g] = true;
            continue;
        }
        ++tries;
        const Gr1Spec restricted = restrict_guarantees(spec, oracle.groups(), oracle.with_idle(keep));
        StateReplies replies(restricted);
        if (answers_at_nodes(spec, replies, core_of(oracle.groups(), keep).safety, cs, query, budget,
                             unread_in_game(restricted))) {
            oracle.record(keep, false);
        } else {
            keep[g] = true;
        }
    }
    const CoreSet kept = core_of(oracle.groups(), keep);
    core.safety = kept.safety;
    core.init = kept.init;
    return core;  // its goals as the closure found them
}

}  // namespace

ClosureOutcome explain_by_closure(const Gr1Spec& spec, const Counterstrategy& cs, InitSemantics init,
                                  const ExplainOptions& options, RealizabilityOracle& oracle, Explanation& e,
                                  ResourceBudget* budget) {
    const NodeGraph g = counterstrategy_graph(cs);
    MemoryCharge graph(budget);
    graph.set(graph_bytes(g), [&] {
        return "after building the graph of the counterstrategy's " + std::to_string(cs.nodes.size()) + " nodes";
    });
    encoder::ClosureQuery query;
    if (init == InitSemantics::All) {
        query.nodes = smallest_start(cs, g);
    } else {
        query.initial = cs.initial;
        query.nodes = reachable_nodes(g, cs.initial);
        if (!cs.initial.empty()) {
            query.initial_input = real_initial_input(spec, cs, cs.nodes[cs.initial.front()].state, budget);
        } else {
            query.initial_input = input_without_start(spec, budget);
        }
    }
    if (query.nodes.empty() && !query.initial_input) {
        e.notes.push_back("the counterstrategy has no start to close");
        return {};
    }
    // The map is fixed context: its conjuncts are hard here (the user part of the MUS is the
    // same, minimal given the whole map, without one SAT call per region of a large trap).
    // The deadlock witnesses below still name the adjacencies they rely on.
    encoder::UnrollOptions uo;
    uo.hard_origins = {Origin::Topology};
    uo.lost_replies_closed = cs.omits_lost_replies;
    const encoder::ClosureUnrolling u = encoder::unroll_closure(spec, cs, query, uo, budget);
    const encoder::Cnf& cnf = u.unrolling.encoding.cnf();
    count_query(e, cnf.clauses().size());
    encoder::MusOptions mo;  // the query is one case per node (and the initial world)
    mo.cases = encoder::case_literals(u);
    std::set<GuaranteeRef> critical;  // in every core: the MUS need not try them
    for (size_t k = 0; k < oracle.groups().size(); ++k)
        if (oracle.critical(k)) critical.insert(oracle.groups()[k]);
    for (encoder::GroupId id = 0; id < cnf.groups().size(); ++id)
        if (critical.count({cnf.group(id).provenance.part, cnf.group(id).conjunct}) != 0) mo.necessary.push_back(id);
    const encoder::MusResult mus = encoder::group_mus(cnf, mo, budget);
    e.sat_calls += mus.sat_calls;
    e.depth = 1;
    if (!mus.unsat) {
        e.notes.push_back("the counterstrategy does not cover a legal reply (internal inconsistency)");
        return {};
    }
    dump_query(options, cnf, "closure", mus.core);
    CoreSet core;
    for (const encoder::GroupId id : mus.core) {
        const encoder::Group& group = cnf.group(id);
        (group.provenance.part == Part::SysInit ? core.init : core.safety).push_back(group.conjunct);
    }
    // The goals the counterstrategy keeps false on the cycles its plays end in.
    e.trap_nodes = cycle_nodes(cs, g, query.nodes);
    std::set<uint32_t> goals;
    if (!spec.part(Part::SysGoals).empty())
        for (const uint32_t q : e.trap_nodes) goals.insert(cs.nodes[q].sys_goal);
    core.goals.assign(goals.begin(), goals.end());
    const auto& culprit = e.result.diagnosis ? e.result.diagnosis->culprit_goal : std::nullopt;
    if (!goals.empty()) e.goal = culprit && goals.count(*culprit) ? *culprit : *goals.begin();
    for (auto* list : {&core.safety, &core.init}) std::sort(list->begin(), list->end());
    std::vector<uint32_t> within = core.safety;
    for (uint32_t c = 0; c < spec.part(Part::SysTrans).size(); ++c)
        if (spec.part(Part::SysTrans)[c].provenance.origin == Origin::Topology) within.push_back(c);
    explain_deadlock_cases(spec, cs, query.nodes, within, options, e, budget);
    e.core = std::move(core);
    ClosureOutcome out{true, false, std::nullopt};
    const auto t0 = std::chrono::steady_clock::now();
    struct Timer {  // the check of the core counts as a check, not as the SAT core
        std::chrono::steady_clock::time_point t0;
        double& total;
        ~Timer() { total += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); }
    } timer{t0, e.stats.check_seconds};
    const std::vector<bool> keep = keep_vector(oracle.groups(), e.core);
    StateReplies replies(restrict_guarantees(spec, oracle.groups(), oracle.with_idle(keep)));
    if (answers_at_nodes(spec, replies, e.core.safety, cs, query, budget)) {
        oracle.record(keep, false);
        out.checked = true;
        out.closed = shrink_closed(spec, cs, query, oracle, e.core, budget);
    } else {
        e.notes.push_back("the arena allows a reply the counterstrategy does not answer (internal inconsistency)");
        e.verified = false;
        out.found = false;
    }
    return out;
}

}  // namespace gr1x
