// Independent checkers for controllers and counterstrategies.
//
// Nothing here shares code with the solver: every move is found by brute force over the
// variables' domains and every condition is evaluated with gr1x::holds (spec/formula.h) on
// full valuations. Fairness is checked on the strongly connected components (iterative Tarjan)
// of the graph reachable from the initial nodes.
#include "solver/verify.h"

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>
#include <utility>

namespace gr1x {
namespace {

// Why a check rejects the machine (nullopt: accepted); the reason travels up as the result.
using Rejection = std::optional<std::string>;

VerifyResult result_of(const Rejection& f) { return f ? VerifyResult{false, *f} : VerifyResult{}; }

// The specification's formulas, ready to evaluate. Empty goal lists are one TRUE goal.
struct Game {
    const Gr1Spec& spec;
    Formula env_init, sys_init, env_trans, sys_trans;
    std::vector<Formula> env_goals, sys_goals;
    std::vector<uint32_t> env_vars, sys_vars;
};

std::vector<Formula> goals_of(const Gr1Spec& spec, Part p) {
    std::vector<Formula> goals;
    for (const auto& c : spec.part(p)) goals.push_back(c.formula);
    if (goals.empty()) goals.push_back(Formula::constant(true));
    return goals;
}

Game make_game(const Gr1Spec& spec) {
    Game g{spec,
           spec.conjunction(Part::EnvInit),
           spec.conjunction(Part::SysInit),
           spec.conjunction(Part::EnvTrans),
           spec.conjunction(Part::SysTrans),
           goals_of(spec, Part::EnvGoals),
           goals_of(spec, Part::SysGoals),
           variables_of(spec.variables, Player::Env),
           variables_of(spec.variables, Player::Sys)};
    return g;
}

bool holds_now(const Formula& f, const Valuation& cur) { return holds(f, cur, cur); }

// Odometer over the domains of `vars` inside a full valuation: first_assignment sets each
// to its lower bound, next_assignment steps on and returns false after the last one.
void first_assignment(const Gr1Spec& spec, const std::vector<uint32_t>& vars, Valuation& v) {
    for (uint32_t i : vars) v[i] = spec.variables[i].lo;
}
bool next_assignment(const Gr1Spec& spec, const std::vector<uint32_t>& vars, Valuation& v) {
    for (uint32_t i : vars) {
        if (v[i] < spec.variables[i].hi) {
            ++v[i];
            return true;
        }
        v[i] = spec.variables[i].lo;
    }
    return false;
}

// Every assignment of `vars` (the others as in `base`) that satisfies keep(v).
template <class Keep>
std::vector<Valuation> assignments(const Gr1Spec& spec, const std::vector<uint32_t>& vars, Valuation base,
                                   Keep&& keep) {
    std::vector<Valuation> out;
    first_assignment(spec, vars, base);
    do {
        if (keep(base)) out.push_back(base);
    } while (next_assignment(spec, vars, base));
    return out;
}

// The values of `vars` only (an input x' or a reply y').
std::vector<int32_t> project(const Valuation& v, const std::vector<uint32_t>& vars) {
    std::vector<int32_t> out;
    out.reserve(vars.size());
    for (uint32_t i : vars) out.push_back(v[i]);
    return out;
}

// "a=1, region=porch" over `vars`.
std::string describe(const Gr1Spec& spec, const Valuation& v, const std::vector<uint32_t>& vars) {
    std::ostringstream s;
    for (size_t k = 0; k < vars.size(); ++k) {
        const Variable& var = spec.variables[vars[k]];
        s << (k ? ", " : "") << var.name << '=' << var.value_name(v[vars[k]]);
    }
    return s.str();
}
std::vector<uint32_t> all_vars(const Game& g) {
    std::vector<uint32_t> all(g.spec.variables.size());
    for (uint32_t i = 0; i < all.size(); ++i) all[i] = i;
    return all;
}
std::string describe(const Game& g, const Valuation& v) { return describe(g.spec, v, all_vars(g)); }
std::string node_name(const Game& g, uint32_t id, const Valuation& state) {
    return "node " + std::to_string(id) + " (" + describe(g, state) + ")";
}
std::string text(const Game& g, const Formula& f) { return "'" + to_string(f, g.spec.variables) + "'"; }

// A valuation has one value per variable, each inside its domain.
Rejection check_valuation(const Game& g, const Valuation& v, const std::vector<uint32_t>& vars,
                          const std::string& what) {
    if (v.size() != g.spec.variables.size())
        return what + " has " + std::to_string(v.size()) + " values for " + std::to_string(g.spec.variables.size()) +
               " variables";
    for (uint32_t i : vars) {
        const Variable& var = g.spec.variables[i];
        if (!var.contains(v[i]))
            return what + " gives " + var.name + " the value " + std::to_string(v[i]) + ", outside " +
                   std::to_string(var.lo) + ".." + std::to_string(var.hi);
    }
    return {};
}
Rejection check_successor_ids(uint32_t id, const std::vector<uint32_t>& successors, size_t node_count) {
    for (uint32_t v : successors)
        if (v >= node_count)
            return "node " + std::to_string(id) + " has successor " + std::to_string(v) + " but there are only " +
                   std::to_string(node_count) + " nodes";
    return {};
}

Rejection check_initial_ids(const std::vector<uint32_t>& initial, size_t node_count) {
    for (uint32_t v : initial)
        if (v >= node_count)
            return "initial node " + std::to_string(v) + " does not exist (there are " + std::to_string(node_count) +
                   " nodes)";
    return {};
}

// ---------------------------------------------------------------------------------------
// Strongly connected components and fairness.

// One transition of the checked graph, with the goals it satisfies.
struct Edge {
    uint32_t from = 0;
    uint32_t to = 0;
    std::vector<char> env_goal;  // per environment goal: satisfied by (state(from), state(to))
    std::vector<char> sys_goal;
};

// The nodes reachable from `initial` along `succ(node)`.
template <class Succ>
std::vector<char> reachable_from(size_t n, const std::vector<uint32_t>& initial, Succ&& succ) {
    std::vector<char> seen(n, 0);
    std::vector<uint32_t> stack;
    for (uint32_t s : initial)
        if (!seen[s]) seen[s] = 1, stack.push_back(s);
    while (!stack.empty()) {
        const uint32_t u = stack.back();
        stack.pop_back();
        for (uint32_t v : succ(u))
            if (!seen[v]) seen[v] = 1, stack.push_back(v);
    }
    return seen;
}

// Adjacency lists of the edges that `keep` accepts.
template <class Keep>
std::vector<std::vector<uint32_t>> adjacency(size_t n, const std::vector<Edge>& edges, Keep&& keep) {
    std::vector<std::vector<uint32_t>> adj(n);
    for (const Edge& e : edges)
        if (keep(e)) adj[e.from].push_back(e.to);
    return adj;
}

// Tarjan's algorithm without recursion: the component index of every node. The checker's
// own copy, on purpose (the solver's diagnosis has solver/state_components.h).
class Tarjan {
public:
    explicit Tarjan(const std::vector<std::vector<uint32_t>>& adj)
        : adj_(adj),
          index_(adj.size(), kNone),
          low_(adj.size(), 0),
          on_stack_(adj.size(), 0),
          component_(adj.size(), kNone) {
        for (uint32_t v = 0; v < adj_.size(); ++v)
            if (index_[v] == kNone) run(v);
    }
    [[nodiscard]] const std::vector<uint32_t>& components() const { return component_; }

private:
    static constexpr uint32_t kNone = ~0U;

    void open(uint32_t v) {
        index_[v] = low_[v] = next_index_++;
        stack_.push_back(v);
        on_stack_[v] = 1;
        calls_.emplace_back(v, 0);
    }
    void close(uint32_t v) {
        if (low_[v] != index_[v]) return;
        uint32_t w = kNone;
        do {
            w = stack_.back();
            stack_.pop_back();
            on_stack_[w] = 0;
            component_[w] = next_component_;
        } while (w != v);
        ++next_component_;
    }
    void run(uint32_t root) {
        open(root);
        while (!calls_.empty()) {
            auto& [v, k] = calls_.back();
            if (k < adj_[v].size()) {
                const uint32_t w = adj_[v][k++];
                if (index_[w] == kNone)
                    open(w);
                else if (on_stack_[w])
                    low_[v] = std::min(low_[v], index_[w]);
                continue;
            }
            const uint32_t done = v;
            calls_.pop_back();
            close(done);
            if (!calls_.empty()) low_[calls_.back().first] = std::min(low_[calls_.back().first], low_[done]);
        }
    }

    const std::vector<std::vector<uint32_t>>& adj_;
    std::vector<uint32_t> index_, low_;
    std::vector<char> on_stack_;
    std::vector<uint32_t> component_;
    std::vector<uint32_t> stack_;
    std::vector<std::pair<uint32_t, size_t>> calls_;
    uint32_t next_index_ = 0;
    uint32_t next_component_ = 0;
};

// A strongly connected part of the kept edges: one of its nodes, and which goals its
// internal edges satisfy (a component has at least one internal edge, so a cycle).
struct CyclicPart {
    uint32_t node = 0;
    std::vector<char> env_goal;
    std::vector<char> sys_goal;
};

template <class Keep>
std::vector<CyclicPart> cyclic_parts(size_t n, const std::vector<Edge>& edges, Keep&& keep) {
    const Tarjan tarjan(adjacency(n, edges, keep));
    const auto& comp = tarjan.components();
    std::map<uint32_t, CyclicPart> parts;
    for (const Edge& e : edges) {
        if (!keep(e) || comp[e.from] != comp[e.to]) continue;
        auto [it, fresh] = parts.try_emplace(comp[e.from]);
        CyclicPart& p = it->second;
        if (fresh)
            p = CyclicPart{e.from, std::vector<char>(e.env_goal.size(), 0), std::vector<char>(e.sys_goal.size(), 0)};
        for (size_t i = 0; i < e.env_goal.size(); ++i) p.env_goal[i] |= e.env_goal[i];
        for (size_t j = 0; j < e.sys_goal.size(); ++j) p.sys_goal[j] |= e.sys_goal[j];
    }
    std::vector<CyclicPart> out;
    for (auto& [c, p] : parts) out.push_back(std::move(p));
    return out;
}

bool all_set(const std::vector<char>& flags) {
    return std::all_of(flags.begin(), flags.end(), [](char c) { return c != 0; });
}

// The edges among reachable nodes, labelled with the goals they satisfy.
template <class Nodes>
std::vector<Edge> labelled_edges(const Game& g, const Nodes& nodes, const std::vector<char>& reachable) {
    std::vector<Edge> edges;
    for (uint32_t u = 0; u < nodes.size(); ++u) {
        if (!reachable[u]) continue;
        for (uint32_t v : nodes[u].successors) {
            Edge e{u, v, {}, {}};
            for (const Formula& f : g.env_goals) e.env_goal.push_back(holds(f, nodes[u].state, nodes[v].state) ? 1 : 0);
            for (const Formula& f : g.sys_goals) e.sys_goal.push_back(holds(f, nodes[u].state, nodes[v].state) ? 1 : 0);
            edges.push_back(std::move(e));
        }
    }
    return edges;
}

// The allowed initial inputs x (theta_e), and the allowed starts (x, y) of one (theta_s).
std::vector<Valuation> initial_inputs(const Game& g) {
    Valuation base(g.spec.variables.size(), 0);
    first_assignment(g.spec, g.sys_vars, base);
    return assignments(g.spec, g.env_vars, base, [&](const Valuation& v) { return holds_now(g.env_init, v); });
}
std::vector<Valuation> initial_starts(const Game& g, const Valuation& x) {
    return assignments(g.spec, g.sys_vars, x, [&](const Valuation& v) { return holds_now(g.sys_init, v); });
}

// ---------------------------------------------------------------------------------------
// Controllers.

Rejection check_strategy_node(const Game& g, const Strategy& st, uint32_t id) {
    const StrategyNode& node = st.nodes[id];
    if (auto f = check_successor_ids(id, node.successors, st.nodes.size())) return f;
    if (node.goal >= g.sys_goals.size())
        return node_name(g, id, node.state) + " pursues system goal " + std::to_string(node.goal) + " but there are " +
               std::to_string(g.sys_goals.size());
    const auto inputs = assignments(g.spec, g.env_vars, node.state,
                                    [&](const Valuation& nxt) { return holds(g.env_trans, node.state, nxt); });
    std::map<std::vector<int32_t>, uint32_t> answered;
    for (uint32_t v : node.successors) {
        const Valuation& next = st.nodes[v].state;
        const std::string move = node_name(g, id, node.state) + ": the move to " + node_name(g, v, next);
        if (!holds(g.env_trans, node.state, next))
            return move + " answers the input (" + describe(g.spec, next, g.env_vars) +
                   "), which the environment's safety does not allow";
        if (auto [it, fresh] = answered.emplace(project(next, g.env_vars), v); !fresh)
            return node_name(g, id, node.state) + " answers the input (" + describe(g.spec, next, g.env_vars) +
                   ") twice: nodes " + std::to_string(it->second) + " and " + std::to_string(v);
        if (!holds(g.sys_trans, node.state, next)) return move + " violates the system's safety";
    }
    for (const Valuation& x : inputs)
        if (!answered.count(project(x, g.env_vars)))
            return node_name(g, id, node.state) + " does not answer the legal input (" +
                   describe(g.spec, x, g.env_vars) + ")";
    return {};
}

// Each initial node satisfies both initial conditions; `all`: each state allowed by
// both has exactly one initial node; otherwise each allowed input has exactly one.
Rejection check_strategy_initial(const Game& g, const Strategy& st, InitSemantics init) {
    if (auto f = check_initial_ids(st.initial, st.nodes.size())) return f;
    const bool all = init == InitSemantics::All;
    std::map<std::vector<int32_t>, uint32_t> covered;
    for (uint32_t id : st.initial) {
        const Valuation& s = st.nodes[id].state;
        if (!holds_now(g.env_init, s) || !holds_now(g.sys_init, s))
            return "initial " + node_name(g, id, s) + " violates the initial conditions";
        const auto key = all ? s : project(s, g.env_vars);
        if (auto [it, fresh] = covered.emplace(key, id); !fresh)
            return "initial nodes " + std::to_string(it->second) + " and " + std::to_string(id) +
                   (all ? " have the same state (" + describe(g, s) + ")"
                        : " start from the same input (" + describe(g.spec, s, g.env_vars) + ")");
    }
    for (const Valuation& x : initial_inputs(g)) {
        if (!all) {
            if (!covered.count(project(x, g.env_vars)))
                return "no initial node for the allowed initial input (" + describe(g.spec, x, g.env_vars) + ")";
            continue;
        }
        for (const Valuation& s : initial_starts(g, x))
            if (!covered.count(s)) return "no initial node for the allowed initial state (" + describe(g, s) + ")";
    }
    return {};
}

// No reachable cycle satisfies every environment goal while missing system goal j.
Rejection check_strategy_fairness(const Game& g, const Strategy& st) {
    const auto reachable = reachable_from(
        st.nodes.size(), st.initial, [&](uint32_t u) -> const auto& { return st.nodes[u].successors; });
    const auto edges = labelled_edges(g, st.nodes, reachable);
    for (size_t j = 0; j < g.sys_goals.size(); ++j) {
        for (const CyclicPart& p :
             cyclic_parts(st.nodes.size(), edges, [&](const Edge& e) { return !e.sys_goal[j]; })) {
            if (!all_set(p.env_goal)) continue;
            return "a reachable cycle through " + node_name(g, p.node, st.nodes[p.node].state) +
                   " satisfies every environment goal but never system goal " + std::to_string(j) + " " +
                   text(g, g.sys_goals[j]);
        }
    }
    return {};
}

Rejection check_strategy(const Game& g, const Strategy& st, InitSemantics init) {
    const auto vars = all_vars(g);
    for (uint32_t id = 0; id < st.nodes.size(); ++id)
        if (auto f = check_valuation(g, st.nodes[id].state, vars, "the state of node " + std::to_string(id))) return f;
    if (auto f = check_strategy_initial(g, st, init)) return f;
    for (uint32_t id = 0; id < st.nodes.size(); ++id)
        if (auto f = check_strategy_node(g, st, id)) return f;
    return check_strategy_fairness(g, st);
}

// ---------------------------------------------------------------------------------------
// Counterstrategies.

// The system's legal replies y' to `input` from `state`, as full next states (input, y').
std::vector<Valuation> replies(const Game& g, const Valuation& state, const Valuation& input) {
    return assignments(g.spec, g.sys_vars, input, [&](const Valuation& nxt) { return holds(g.sys_trans, state, nxt); });
}

Rejection check_counter_successors(const Game& g, const Counterstrategy& cs, uint32_t id) {
    const CounterNode& node = cs.nodes[id];
    const std::string name = node_name(g, id, node.state);
    const auto legal = replies(g, node.state, node.input);
    if (node.deadlock) {
        if (!legal.empty())
            return name + " is marked as a deadlock, but the system can reply (" +
                   describe(g.spec, legal.front(), g.sys_vars) + ") to the input (" +
                   describe(g.spec, node.input, g.env_vars) + ")";
        if (!node.successors.empty()) return name + " is marked as a deadlock but has successors";
        return {};
    }
    if (legal.empty())
        return name + ": the input (" + describe(g.spec, node.input, g.env_vars) +
               ") leaves the system no legal reply, but the node is not marked as a deadlock";
    std::map<std::vector<int32_t>, uint32_t> seen;
    for (uint32_t v : node.successors) {
        const Valuation& next = cs.nodes[v].state;
        const std::string move = name + ": the successor " + node_name(g, v, next);
        if (project(next, g.env_vars) != project(node.input, g.env_vars))
            return move + " does not follow the node's input (" + describe(g.spec, node.input, g.env_vars) + ")";
        if (!holds(g.sys_trans, node.state, next)) return move + " is not a legal reply of the system";
        if (auto [it, fresh] = seen.emplace(project(next, g.sys_vars), v); !fresh)
            return name + " has the reply (" + describe(g.spec, next, g.sys_vars) + ") twice: nodes " +
                   std::to_string(it->second) + " and " + std::to_string(v);
    }
    for (const Valuation& y : legal)
        if (!seen.count(project(y, g.sys_vars)))
            return name + " misses the system's legal reply (" + describe(g.spec, y, g.sys_vars) + ") to the input (" +
                   describe(g.spec, node.input, g.env_vars) + ")";
    return {};
}

Rejection check_counter_node(const Game& g, const Counterstrategy& cs, uint32_t id) {
    const CounterNode& node = cs.nodes[id];
    const std::string name = node_name(g, id, node.state);
    if (auto f = check_successor_ids(id, node.successors, cs.nodes.size())) return f;
    if (auto f = check_valuation(g, node.input, g.env_vars, "the input of " + name)) return f;
    if (node.env_goal >= g.env_goals.size() || node.sys_goal >= g.sys_goals.size())
        return name + " has goal memory (env " + std::to_string(node.env_goal) + ", sys " +
               std::to_string(node.sys_goal) + ") outside the " + std::to_string(g.env_goals.size()) +
               " environment and " + std::to_string(g.sys_goals.size()) + " system goals";
    if (!holds(g.env_trans, node.state, node.input))
        return name + ": the input (" + describe(g.spec, node.input, g.env_vars) +
               ") violates the environment's safety";
    return check_counter_successors(g, cs, id);
}

// `all`: at least one initial node, each allowed by both initial conditions.
// Otherwise: one allowed input x, and the initial states are exactly (x, y) for every y
// allowed by the system's initial condition (none at all: no initial node, and x must
// really leave the system no allowed start).
// Empty initial list: the environment must win before the first move.
Rejection check_counter_no_initial(const Game& g, InitSemantics init) {
    if (init == InitSemantics::All) return std::string("the counterstrategy has no initial node");
    for (const Valuation& x : initial_inputs(g))
        if (initial_starts(g, x).empty()) return {};
    return std::string(
        "the counterstrategy has no initial node, but every allowed initial input leaves the system an allowed "
        "initial state");
}

Rejection check_counter_initial(const Game& g, const Counterstrategy& cs, InitSemantics init) {
    if (auto f = check_initial_ids(cs.initial, cs.nodes.size())) return f;
    std::map<Valuation, uint32_t> states;
    for (uint32_t id : cs.initial) {
        const Valuation& s = cs.nodes[id].state;
        if (!holds_now(g.env_init, s) || !holds_now(g.sys_init, s))
            return "initial " + node_name(g, id, s) + " violates the initial conditions";
        if (auto [it, fresh] = states.emplace(s, id); !fresh)
            return "initial nodes " + std::to_string(it->second) + " and " + std::to_string(id) +
                   " have the same state (" + describe(g, s) + ")";
    }
    if (cs.initial.empty()) return check_counter_no_initial(g, init);
    if (init == InitSemantics::All) return {};
    const Valuation& x = cs.nodes[cs.initial.front()].state;
    for (uint32_t id : cs.initial)
        if (project(cs.nodes[id].state, g.env_vars) != project(x, g.env_vars))
            return "initial nodes " + std::to_string(cs.initial.front()) + " and " + std::to_string(id) +
                   " start from different inputs";
    for (const Valuation& s : initial_starts(g, x))
        if (!states.count(s)) return "no initial node for the system's allowed start (" + describe(g, s) + ")";
    return {};
}

// Every infinite path satisfies each environment goal infinitely often and misses some
// system goal from some point on.
Rejection check_counter_fairness(const Game& g, const Counterstrategy& cs) {
    const auto reachable = reachable_from(
        cs.nodes.size(), cs.initial, [&](uint32_t u) -> const auto& { return cs.nodes[u].successors; });
    const auto edges = labelled_edges(g, cs.nodes, reachable);
    for (size_t i = 0; i < g.env_goals.size(); ++i) {
        const auto parts = cyclic_parts(cs.nodes.size(), edges, [&](const Edge& e) { return !e.env_goal[i]; });
        if (!parts.empty())
            return "a reachable cycle through " + node_name(g, parts.front().node, cs.nodes[parts.front().node].state) +
                   " never satisfies environment goal " + std::to_string(i) + " " + text(g, g.env_goals[i]);
    }
    for (const CyclicPart& p : cyclic_parts(cs.nodes.size(), edges, [](const Edge&) { return true; }))
        if (all_set(p.sys_goal))
            return "a reachable cycle through " + node_name(g, p.node, cs.nodes[p.node].state) +
                   " satisfies every system goal";
    return {};
}

Rejection check_counterstrategy(const Game& g, const Counterstrategy& cs, InitSemantics init) {
    const auto vars = all_vars(g);
    for (uint32_t id = 0; id < cs.nodes.size(); ++id)
        if (auto f = check_valuation(g, cs.nodes[id].state, vars, "the state of node " + std::to_string(id))) return f;
    if (auto f = check_counter_initial(g, cs, init)) return f;
    for (uint32_t id = 0; id < cs.nodes.size(); ++id)
        if (auto f = check_counter_node(g, cs, id)) return f;
    return check_counter_fairness(g, cs);
}

}  // namespace

VerifyResult verify_strategy(const Gr1Spec& spec, const Strategy& strategy, InitSemantics init) {
    return result_of(check_strategy(make_game(spec), strategy, init));
}

VerifyResult verify_counterstrategy(const Gr1Spec& spec, const Counterstrategy& cs, InitSemantics init) {
    return result_of(check_counterstrategy(make_game(spec), cs, init));
}

}  // namespace gr1x
