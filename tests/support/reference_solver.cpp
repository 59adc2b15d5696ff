#include "tests/support/reference_solver.h"

#include <deque>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>

namespace gr1x::test {
namespace {

using Set = std::vector<char>;
constexpr uint32_t kNever = ~0U;

// A legal system reply: the state it leads to and the goals the transition satisfies.
struct Reply {
    uint32_t target = 0;
    uint64_t env_goals = 0;  // bit i: J^e_i(s, target)
    uint64_t sys_goals = 0;  // bit j: J^s_j(s, target)
    [[nodiscard]] bool env(uint32_t i) const { return ((env_goals >> i) & 1U) != 0; }
    [[nodiscard]] bool sys(uint32_t j) const { return ((sys_goals >> j) & 1U) != 0; }
};

// A legal environment move x' and every legal reply to it (possibly none: a deadlock).
struct Move {
    uint32_t input = 0;  // index of x' among the environment valuations
    std::vector<Reply> replies;
};

// The whole game over every valuation. State id = x * ny + y, where x (y) numbers the
// valuations of the environment (system) variables in mixed radix, first variable fastest.
struct Game {
    std::vector<uint32_t> env_vars, sys_vars;
    uint32_t nx = 1, ny = 1;
    uint32_t ne = 1, ns = 1;  // goals per side; an empty list is one TRUE goal
    std::vector<Valuation> states;
    std::vector<char> env_init, sys_init;
    std::vector<std::vector<Move>> moves;
    [[nodiscard]] uint32_t size() const { return static_cast<uint32_t>(states.size()); }
};

bool step_holds(const Formula& f, const Valuation& cur, const Valuation& nxt) {
    return evaluate(f, [&](VarRef r) { return r.next ? nxt[r.var] : cur[r.var]; });
}

std::vector<Formula> goals_of(const Gr1Spec& spec, Part p) {
    std::vector<Formula> goals;
    for (const auto& c : spec.part(p)) goals.push_back(c.formula);
    if (goals.empty()) goals.push_back(Formula::constant(true));
    if (goals.size() > 64) throw std::invalid_argument("reference solver: more than 64 goals on one side");
    return goals;
}

// Writes the index-th valuation of `vars` into v.
void decode(const Gr1Spec& spec, const std::vector<uint32_t>& vars, uint32_t index, Valuation& v) {
    for (uint32_t i : vars) {
        const uint32_t size = spec.variables[i].domain_size();
        v[i] = spec.variables[i].lo + static_cast<int32_t>(index % size);
        index /= size;
    }
}

uint64_t domain_product(const Gr1Spec& spec, const std::vector<uint32_t>& vars) {
    uint64_t n = 1;
    for (uint32_t i : vars) n *= spec.variables[i].domain_size();
    return n;
}

void enumerate_states(const Gr1Spec& spec, uint64_t max_states, Game& g) {
    for (uint32_t v = 0; v < spec.variables.size(); ++v)
        (spec.variables[v].player == Player::Env ? g.env_vars : g.sys_vars).push_back(v);
    const uint64_t nx = domain_product(spec, g.env_vars);
    const uint64_t ny = domain_product(spec, g.sys_vars);
    if (nx * ny > max_states)
        throw std::invalid_argument("reference solver: " + std::to_string(nx * ny) + " valuations, limit " +
                                    std::to_string(max_states));
    g.nx = static_cast<uint32_t>(nx);
    g.ny = static_cast<uint32_t>(ny);
    g.states.assign(nx * ny, Valuation(spec.variables.size(), 0));
    for (uint32_t id = 0; id < g.size(); ++id) {
        decode(spec, g.env_vars, id / g.ny, g.states[id]);
        decode(spec, g.sys_vars, id % g.ny, g.states[id]);
    }
}

Reply make_reply(const std::vector<Formula>& env_goals, const std::vector<Formula>& sys_goals, const Valuation& cur,
                 uint32_t target, const Valuation& nxt) {
    Reply r{target, 0, 0};
    for (size_t i = 0; i < env_goals.size(); ++i)
        if (step_holds(env_goals[i], cur, nxt)) r.env_goals |= uint64_t{1} << i;
    for (size_t j = 0; j < sys_goals.size(); ++j)
        if (step_holds(sys_goals[j], cur, nxt)) r.sys_goals |= uint64_t{1} << j;
    return r;
}

void enumerate_moves(const Gr1Spec& spec, Game& g) {
    const Formula env_trans = spec.conjunction(Part::EnvTrans);
    const Formula sys_trans = spec.conjunction(Part::SysTrans);
    const auto env_goals = goals_of(spec, Part::EnvGoals);
    const auto sys_goals = goals_of(spec, Part::SysGoals);
    g.ne = static_cast<uint32_t>(env_goals.size());
    g.ns = static_cast<uint32_t>(sys_goals.size());
    g.moves.resize(g.size());
    for (uint32_t s = 0; s < g.size(); ++s) {
        for (uint32_t x = 0; x < g.nx; ++x) {
            // rho_e reads no next system variable (validate()), so any y' will do here.
            if (!step_holds(env_trans, g.states[s], g.states[x * g.ny])) continue;
            Move m{x, {}};
            for (uint32_t t = x * g.ny; t < (x + 1) * g.ny; ++t)
                if (step_holds(sys_trans, g.states[s], g.states[t]))
                    m.replies.push_back(make_reply(env_goals, sys_goals, g.states[s], t, g.states[t]));
            g.moves[s].push_back(std::move(m));
        }
    }
}

Game make_game(const Gr1Spec& spec, uint64_t max_states) {
    Game g;
    enumerate_states(spec, max_states, g);
    const Formula env_init = spec.conjunction(Part::EnvInit);
    const Formula sys_init = spec.conjunction(Part::SysInit);
    for (const Valuation& s : g.states) {
        g.env_init.push_back(step_holds(env_init, s, s) ? 1 : 0);
        g.sys_init.push_back(step_holds(sys_init, s, s) ? 1 : 0);
    }
    enumerate_moves(spec, g);
    return g;
}

// ---------------------------------------------------------------------------------------
// Set operations and the two predecessor operators.

void intersect(Set& a, const Set& b) {
    for (size_t k = 0; k < a.size(); ++k) a[k] = static_cast<char>(a[k] && b[k]);
}
void unite(Set& a, const Set& b) {
    for (size_t k = 0; k < a.size(); ++k) a[k] = static_cast<char>(a[k] || b[k]);
}

// cox(T): every legal x' has a legal reply in T.
template <class T>
Set cox(const Game& g, T&& target) {
    Set out(g.size(), 0);
    for (uint32_t s = 0; s < g.size(); ++s) {
        bool all = true;
        for (const Move& m : g.moves[s]) {
            bool some = false;
            for (const Reply& r : m.replies) some = some || target(r);
            all = all && some;
        }
        out[s] = all ? 1 : 0;
    }
    return out;
}

// ecox(T): some legal x' has all its legal replies in T.
template <class T>
Set ecox(const Game& g, T&& target) {
    Set out(g.size(), 0);
    for (uint32_t s = 0; s < g.size(); ++s) {
        bool some = false;
        for (const Move& m : g.moves[s]) {
            bool all = true;
            for (const Reply& r : m.replies) all = all && target(r);
            some = some || all;
        }
        out[s] = some ? 1 : 0;
    }
    return out;
}

// ---------------------------------------------------------------------------------------
// The system's fixpoint.

// nu X. cox((J^s_j & Z') | Y' | (!J^e_i & X')).
Set nu_x(const Game& g, uint32_t j, uint32_t i, const Set& z, const Set& y) {
    Set x(g.size(), 1);
    for (;;) {
        Set next = cox(
            g, [&](const Reply& r) { return (r.sys(j) && z[r.target]) || y[r.target] || (!r.env(i) && x[r.target]); });
        if (next == x) return x;
        x = std::move(next);
    }
}

// The iterates of mu Y. OR_i nu X(...) for goal j: x[r][i] is the X of round r+1 for
// env goal i (computed from Y_r, Y_0 empty); y is the fixpoint.
struct SysRounds {
    std::vector<std::vector<Set>> x;
    Set y;
};

SysRounds sys_rounds(const Game& g, uint32_t j, const Set& z) {
    SysRounds out{{}, Set(g.size(), 0)};
    for (;;) {
        std::vector<Set> round;
        Set next(g.size(), 0);
        for (uint32_t i = 0; i < g.ne; ++i) {
            round.push_back(nu_x(g, j, i, z, out.y));
            unite(next, round.back());
        }
        if (next == out.y) return out;
        out.x.push_back(std::move(round));
        out.y = std::move(next);
    }
}

Set system_region(const Game& g) {
    Set z(g.size(), 1);
    for (;;) {
        Set next(g.size(), 1);
        for (uint32_t j = 0; j < g.ns; ++j) intersect(next, sys_rounds(g, j, z).y);
        if (next == z) return z;
        z = std::move(next);
    }
}

// ---------------------------------------------------------------------------------------
// The environment's fixpoint: E = mu Z. OR_j nu Y. AND_i mu X. ecox((Z' | !J^s_j) & Y' & (X' | J^e_i)).

// mu X for (j, i): per state the first iterate that holds it (1, 2, ...), or kNever.
std::vector<uint32_t> mu_x_ranks(const Game& g, uint32_t j, uint32_t i, const Set& z, const Set& y) {
    std::vector<uint32_t> rank(g.size(), kNever);
    for (uint32_t round = 1;; ++round) {
        const Set next = ecox(g, [&](const Reply& r) {
            return (z[r.target] || !r.sys(j)) && y[r.target] && (rank[r.target] < round || r.env(i));
        });
        bool grew = false;
        for (uint32_t s = 0; s < g.size(); ++s)
            if (next[s] && rank[s] == kNever) rank[s] = round, grew = true;
        if (!grew) return rank;
    }
}

// nu Y for goal j given Z, with the X ranks (per env goal) of its last iteration.
struct EnvRound {
    Set y;
    std::vector<std::vector<uint32_t>> x_rank;
};

EnvRound env_round(const Game& g, uint32_t j, const Set& z) {
    EnvRound out{Set(g.size(), 1), {}};
    for (;;) {
        out.x_rank.clear();
        Set next(g.size(), 1);
        for (uint32_t i = 0; i < g.ne; ++i) {
            out.x_rank.push_back(mu_x_ranks(g, j, i, z, out.y));
            for (uint32_t s = 0; s < g.size(); ++s)
                if (out.x_rank.back()[s] == kNever) next[s] = 0;
        }
        if (next == out.y) return out;
        out.y = std::move(next);
    }
}

// One Z level: the Z it starts from and, per system goal j, the nu Y computed from it.
struct EnvLevel {
    Set z;
    std::vector<EnvRound> rounds;
};

std::vector<EnvLevel> env_levels(const Game& g, Set& region) {
    std::vector<EnvLevel> levels;
    Set z(g.size(), 0);
    for (;;) {
        EnvLevel level{z, {}};
        Set next(g.size(), 0);
        for (uint32_t j = 0; j < g.ns; ++j) {
            level.rounds.push_back(env_round(g, j, z));
            unite(next, level.rounds.back().y);
        }
        if (next == z) break;
        levels.push_back(std::move(level));
        z = std::move(next);
    }
    region = z;
    return levels;
}

// ---------------------------------------------------------------------------------------
// Verdicts and counts.

bool realizable_standard(const Game& g, const Set& w) {
    for (uint32_t x = 0; x < g.nx; ++x) {
        if (!g.env_init[x * g.ny]) continue;
        bool some = false;
        for (uint32_t s = x * g.ny; s < (x + 1) * g.ny; ++s) some = some || (g.sys_init[s] && w[s]);
        if (!some) return false;
    }
    return true;
}

bool realizable_robotics(const Game& g, const Set& w) {
    for (uint32_t s = 0; s < g.size(); ++s)
        if (g.env_init[s] && g.sys_init[s] && !w[s]) return false;
    return true;
}

Set reachable_states(const Game& g) {
    Set seen(g.size(), 0);
    std::vector<uint32_t> stack;
    for (uint32_t s = 0; s < g.size(); ++s)
        if (g.env_init[s] && g.sys_init[s]) seen[s] = 1, stack.push_back(s);
    while (!stack.empty()) {
        const uint32_t s = stack.back();
        stack.pop_back();
        for (const Move& m : g.moves[s])
            for (const Reply& r : m.replies)
                if (!seen[r.target]) seen[r.target] = 1, stack.push_back(r.target);
    }
    return seen;
}

SolveCounts count(const Game& g, const Set& w) {
    SolveCounts c;
    c.exact = true;
    const Set reach = reachable_states(g);
    for (uint32_t s = 0; s < g.size(); ++s) {
        if (!reach[s]) continue;
        ++c.reachable;
        if (!w[s]) continue;
        ++c.winning;
        c.winning_env_init += g.env_init[s] ? 1 : 0;
        c.winning_sys_init += g.sys_init[s] ? 1 : 0;
        c.winning_both += (g.env_init[s] && g.sys_init[s]) ? 1 : 0;
    }
    return c;
}

void initial_facts(const Game& g, ReferenceResult& out) {
    for (uint32_t x = 0; x < g.nx; ++x) {
        if (!g.env_init[x * g.ny]) continue;
        out.env_init_satisfiable = true;
        bool some = false;
        for (uint32_t s = x * g.ny; s < (x + 1) * g.ny; ++s) some = some || g.sys_init[s];
        out.init_satisfiable = out.init_satisfiable || some;
        out.env_without_sys_init = out.env_without_sys_init || !some;
    }
}

// ---------------------------------------------------------------------------------------
// Building explicit machines breadth-first over (state, memory).

template <class Memory, class Node>
class MachineBuilder {
public:
    // The node for (state, memory), created (and queued) when new.
    uint32_t node(const Game& g, uint32_t state, const Memory& memory) {
        auto [it, fresh] = ids_.try_emplace(std::make_pair(state, memory), static_cast<uint32_t>(nodes_.size()));
        if (fresh) {
            nodes_.emplace_back();
            nodes_.back().state = g.states[state];
            queue_.push_back({it->second, state, memory});
        }
        return it->second;
    }
    // Expands every queued node with expand(node&, state, memory).
    template <class Expand>
    std::vector<Node> build(Expand&& expand) {
        while (!queue_.empty()) {
            const auto [id, state, memory] = queue_.front();
            queue_.pop_front();
            expand(id, state, memory);
        }
        return std::move(nodes_);
    }
    Node& at(uint32_t id) { return nodes_[id]; }

private:
    std::map<std::pair<uint32_t, Memory>, uint32_t> ids_;
    std::vector<Node> nodes_;
    std::deque<std::tuple<uint32_t, uint32_t, Memory>> queue_;
};

// The controller's data: per goal j the rounds computed from W, and each state's cell.
struct StrategyData {
    Set w;
    std::vector<SysRounds> rounds;
    std::vector<std::vector<std::pair<uint32_t, uint32_t>>> cell;  // [j][s] = (r, i), r = kNever outside
};

StrategyData strategy_data(const Game& g, const Set& w) {
    StrategyData d{w, {}, {}};
    for (uint32_t j = 0; j < g.ns; ++j) {
        d.rounds.push_back(sys_rounds(g, j, w));
        std::vector<std::pair<uint32_t, uint32_t>> cell(g.size(), {kNever, 0});
        const auto& x = d.rounds.back().x;
        for (uint32_t r = 0; r < x.size(); ++r)
            for (uint32_t i = 0; i < g.ne; ++i)
                for (uint32_t s = 0; s < g.size(); ++s)
                    if (x[r][i][s] && cell[s].first == kNever) cell[s] = {r, i};
        d.cell.push_back(std::move(cell));
    }
    return d;
}

// The reply to move m at (s, j): (target, next goal), by priority rho1, rho2, rho3.
std::pair<uint32_t, uint32_t> strategy_reply(const Game& g, const StrategyData& d, uint32_t s, uint32_t j,
                                             const Move& m) {
    const auto [r, i] = d.cell[j][s];
    if (r == kNever) throw std::logic_error("reference_strategy: a node outside its goal's attractor");
    for (const Reply& rep : m.replies)
        if (rep.sys(j) && d.w[rep.target]) return {rep.target, (j + 1) % g.ns};
    for (const Reply& rep : m.replies)
        if (d.cell[j][rep.target].first < r) return {rep.target, j};
    for (const Reply& rep : m.replies)
        if (!rep.env(i) && d.rounds[j].x[r][i][rep.target]) return {rep.target, j};
    throw std::logic_error("reference_strategy: no reply from a winning cell");
}

std::vector<uint32_t> strategy_initial_states(const Game& g, const Set& w, InitSemantics init) {
    std::vector<uint32_t> out;
    for (uint32_t x = 0; x < g.nx; ++x) {
        for (uint32_t s = x * g.ny; s < (x + 1) * g.ny; ++s) {
            if (!g.env_init[s] || !g.sys_init[s]) continue;
            if (init == InitSemantics::All) {
                out.push_back(s);
            } else if (w[s]) {
                out.push_back(s);
                break;
            }
        }
    }
    return out;
}

// The counterstrategy's data: the levels, and each state's level.
struct CounterData {
    std::vector<EnvLevel> levels;
    std::vector<uint32_t> level;  // kNever outside E
};

CounterData counter_data(const Game& g) {
    Set e;
    CounterData d{env_levels(g, e), std::vector<uint32_t>(g.size(), kNever)};
    for (uint32_t k = 0; k < d.levels.size(); ++k)
        for (const EnvRound& round : d.levels[k].rounds)
            for (uint32_t s = 0; s < g.size(); ++s)
                if (round.y[s] && d.level[s] == kNever) d.level[s] = k;
    return d;
}

// Memory (j, i) for a state entering its level.
std::pair<uint32_t, uint32_t> entry_memory(const CounterData& d, uint32_t s) {
    const auto& rounds = d.levels[d.level[s]].rounds;
    for (uint32_t j = 0; j < rounds.size(); ++j)
        if (rounds[j].y[s]) return {j, 0};
    throw std::logic_error("reference_counterstrategy: state outside E");
}

// The environment's move at (s, j, i): every reply reaches a lower level, or avoids J^s_j
// inside Y and satisfies J^e_i or lowers the X rank.
const Move& counter_move(const Game& g, const CounterData& d, uint32_t s, uint32_t j, uint32_t i) {
    const EnvLevel& lv = d.levels[d.level[s]];
    const EnvRound& round = lv.rounds[j];
    const uint32_t rank = round.x_rank[i][s];
    for (const Move& m : g.moves[s]) {
        bool ok = true;
        for (const Reply& r : m.replies)
            ok = ok && (lv.z[r.target] || !r.sys(j)) && round.y[r.target] &&
                 (round.x_rank[i][r.target] < rank || r.env(i));
        if (ok) return m;
    }
    throw std::logic_error("reference_counterstrategy: no move from a losing cell");
}

std::vector<uint32_t> counter_initial_states(const Game& g, const Set& e, InitSemantics init) {
    std::vector<uint32_t> out;
    for (uint32_t x = 0; x < g.nx; ++x) {
        if (!g.env_init[x * g.ny]) continue;
        bool lost = true;
        for (uint32_t s = x * g.ny; s < (x + 1) * g.ny; ++s) {
            if (!g.sys_init[s]) continue;
            if (init == InitSemantics::All && e[s]) out.push_back(s);
            lost = lost && e[s];
        }
        if (init == InitSemantics::EnvAllSysExists && lost) {
            for (uint32_t s = x * g.ny; s < (x + 1) * g.ny; ++s)
                if (g.sys_init[s]) out.push_back(s);
            return out;
        }
    }
    return out;
}

}  // namespace

ReferenceResult reference_solve(const Gr1Spec& spec, uint64_t max_states) {
    const Game g = make_game(spec, max_states);
    ReferenceResult out;
    out.states = g.states;
    out.winning = system_region(g);
    env_levels(g, out.env_winning);
    out.realizable_standard = realizable_standard(g, out.winning);
    out.realizable_robotics = realizable_robotics(g, out.winning);
    initial_facts(g, out);
    out.counts = count(g, out.winning);
    return out;
}

std::optional<Strategy> reference_strategy(const Gr1Spec& spec, InitSemantics init) {
    const Game g = make_game(spec, 1U << 14);
    const Set w = system_region(g);
    const bool ok = init == InitSemantics::All ? realizable_robotics(g, w) : realizable_standard(g, w);
    if (!ok) return std::nullopt;
    const StrategyData d = strategy_data(g, w);
    MachineBuilder<uint32_t, StrategyNode> b;
    Strategy st;
    for (uint32_t s : strategy_initial_states(g, w, init)) st.initial.push_back(b.node(g, s, 0));
    st.nodes = b.build([&](uint32_t id, uint32_t s, uint32_t j) {
        std::vector<uint32_t> succ;
        for (const Move& m : g.moves[s]) {
            const auto [t, next_goal] = strategy_reply(g, d, s, j, m);
            succ.push_back(b.node(g, t, next_goal));
        }
        b.at(id).goal = j;
        b.at(id).successors = std::move(succ);
    });
    return st;
}

std::optional<Counterstrategy> reference_counterstrategy(const Gr1Spec& spec, InitSemantics init) {
    const Game g = make_game(spec, 1U << 14);
    const Set w = system_region(g);
    const bool realizable = init == InitSemantics::All ? realizable_robotics(g, w) : realizable_standard(g, w);
    if (realizable) return std::nullopt;
    const CounterData d = counter_data(g);
    Set e(g.size(), 0);
    for (uint32_t s = 0; s < g.size(); ++s) e[s] = d.level[s] != kNever ? 1 : 0;
    using Memory = std::pair<uint32_t, uint32_t>;  // (j, i)
    MachineBuilder<Memory, CounterNode> b;
    Counterstrategy cs;
    for (uint32_t s : counter_initial_states(g, e, init)) cs.initial.push_back(b.node(g, s, entry_memory(d, s)));
    cs.nodes = b.build([&](uint32_t id, uint32_t s, const Memory& mem) {
        const auto [j, i] = mem;
        const Move& m = counter_move(g, d, s, j, i);
        std::vector<uint32_t> succ;
        for (const Reply& r : m.replies) {
            const Memory next = d.levels[d.level[s]].z[r.target] ? entry_memory(d, r.target)
                                : r.env(i)                       ? Memory{j, (i + 1) % g.ne}
                                                                 : mem;
            succ.push_back(b.node(g, r.target, next));
        }
        CounterNode& node = b.at(id);
        node.sys_goal = j;
        node.env_goal = i;
        node.input = g.states[m.input * g.ny];
        node.deadlock = m.replies.empty();
        node.successors = std::move(succ);
    });
    return cs;
}

}  // namespace gr1x::test
