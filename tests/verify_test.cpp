// The independent checkers on hand-made controllers and counterstrategies: each correct
// one is accepted, each broken one rejected with a reason that names the problem.
#include "solver/verify.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <random>
#include <string>

#include "tests/support/random_spec.h"
#include "tests/support/reference_solver.h"

namespace gr1x {
namespace {

// Specs over an environment variable `a`, system variables `b` (and `c` when asked).
struct Spec {
    Gr1Spec spec;
    explicit Spec(bool with_c = false) {
        spec.add_variable(Variable::boolean("a", Player::Env));
        spec.add_variable(Variable::boolean("b", Player::Sys));
        if (with_c) spec.add_variable(Variable::boolean("c", Player::Sys));
    }
    Spec& add(Part p, Formula f) {
        Provenance prov;
        prov.part = p;
        prov.sentence = to_string(f, spec.variables);
        spec.part(p).push_back(Conjunct{std::move(f), prov});
        return *this;
    }
};
Formula a(bool next = false) { return Formula::atom({0, next}); }
Formula b(bool next = false) { return Formula::atom({1, next}); }
Formula c(bool next = false) { return Formula::atom({2, next}); }

constexpr InitSemantics kAll = InitSemantics::All;
constexpr InitSemantics kStd = InitSemantics::EnvAllSysExists;

// A controller over the four states (a, b): node 2a + b, whose successor for input a' is
// the node of (a', reply(a, b, a')).
template <class Reply>
Strategy four_state_strategy(Reply&& reply, std::vector<uint32_t> initial) {
    Strategy st;
    for (int32_t s = 0; s < 4; ++s) {
        StrategyNode n;
        n.state = {s / 2, s % 2};
        for (int32_t x = 0; x < 2; ++x) n.successors.push_back(static_cast<uint32_t>(2 * x + reply(s / 2, s % 2, x)));
        st.nodes.push_back(n);
    }
    st.initial = std::move(initial);
    return st;
}

void expect_ok(const VerifyResult& r) { EXPECT_TRUE(r.ok) << r.reason; }
void expect_rejected(const VerifyResult& r, const std::string& words) {
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.reason.find(words), std::string::npos) << "reason: " << r.reason;
}

// b' = !b, []<>b, !b initially.
Spec toggle() {
    Spec s;
    s.add(Part::SysInit, !b()).add(Part::SysTrans, Formula::iff(b(true), !b())).add(Part::SysGoals, b());
    return s;
}
Strategy toggling() {
    return four_state_strategy([](int, int y, int) { return 1 - y; }, {0, 2});
}

TEST(VerifyStrategy, AcceptsACorrectController) {
    expect_ok(verify_strategy(toggle().spec, toggling(), kAll));
    expect_ok(verify_strategy(toggle().spec, toggling(), kStd));
}

TEST(VerifyStrategy, RejectsAMissingInput) {
    Strategy st = toggling();
    st.nodes[0].successors.pop_back();
    expect_rejected(verify_strategy(toggle().spec, st, kAll),
                    "node 0 (a=0, b=0) does not answer the legal input (a=1)");
}

TEST(VerifyStrategy, RejectsAnInputAnsweredTwice) {
    Strategy st = toggling();
    st.nodes[0].successors.push_back(st.nodes[0].successors.front());
    expect_rejected(verify_strategy(toggle().spec, st, kAll), "answers the input (a=0) twice");
}

TEST(VerifyStrategy, RejectsAnIllegalSystemMove) {
    Strategy st = toggling();
    st.nodes[0].successors[0] = 0;  // (0,0) -> (0,0): b stays 0
    expect_rejected(verify_strategy(toggle().spec, st, kAll),
                    "the move to node 0 (a=0, b=0) violates the system's safety");
}

TEST(VerifyStrategy, RejectsAnInputTheEnvironmentMayNotChoose) {
    Spec s = toggle();
    s.add(Part::EnvTrans, Formula::implies(a(), a(true)));  // once a, always a
    expect_rejected(verify_strategy(s.spec, toggling(), kAll), "which the environment's safety does not allow");
    Strategy st = toggling();
    for (uint32_t n : {2U, 3U}) st.nodes[n].successors.erase(st.nodes[n].successors.begin());
    expect_ok(verify_strategy(s.spec, st, kAll));
}

TEST(VerifyStrategy, RejectsAnUnfairCycle) {
    // No safety: the system could toggle, but this controller keeps b low.
    Spec s;
    s.add(Part::SysGoals, b());
    const Strategy lazy = four_state_strategy([](int, int, int) { return 0; }, {0, 1, 2, 3});
    expect_rejected(verify_strategy(s.spec, lazy, kAll), "never system goal 0 'b'");
}

TEST(VerifyStrategy, EnvironmentGoalsExcuseCyclesThatBreakThem) {
    // []<>a -> []<>b with b' = a': only cycles through a=1 must visit b=1.
    Spec s;
    s.add(Part::EnvGoals, a()).add(Part::SysGoals, b());
    const Strategy copy = four_state_strategy([](int, int, int x) { return x; }, {0, 1, 2, 3});
    expect_ok(verify_strategy(s.spec, copy, kAll));
    const Strategy lazy = four_state_strategy([](int, int, int) { return 0; }, {0, 1, 2, 3});
    expect_rejected(verify_strategy(s.spec, lazy, kAll), "satisfies every environment goal but never system goal 0");
}

TEST(VerifyStrategy, ReadsGoalsOnTransitions) {
    // []<>(b & !b'): toggling makes b fall; keeping b high never does.
    Spec s;
    s.add(Part::SysGoals, b() & !b(true));
    expect_ok(verify_strategy(s.spec, four_state_strategy([](int, int y, int) { return 1 - y; }, {0, 1, 2, 3}), kAll));
    const Strategy high = four_state_strategy([](int, int, int) { return 1; }, {0, 1, 2, 3});
    expect_rejected(verify_strategy(s.spec, high, kAll), "never system goal 0");
}

TEST(VerifyStrategy, ChecksInitialNodes) {
    Strategy st = toggling();
    st.initial = {0};
    expect_rejected(verify_strategy(toggle().spec, st, kAll),
                    "no initial node for the allowed initial state (a=1, b=0)");
    expect_rejected(verify_strategy(toggle().spec, st, kStd), "no initial node for the allowed initial input (a=1)");
    st.initial = {0, 2, 3};
    expect_rejected(verify_strategy(toggle().spec, st, kAll),
                    "initial node 3 (a=1, b=1) violates the initial conditions");
    st.initial = {0, 2, 0};
    expect_rejected(verify_strategy(toggle().spec, st, kAll), "initial nodes 0 and 0 have the same state");
    st.initial = {0, 7};
    expect_rejected(verify_strategy(toggle().spec, st, kAll), "initial node 7 does not exist");
}

TEST(VerifyStrategy, StandardSemanticsLetsTheSystemChooseItsStart) {
    // No SYS_INIT: under `all` all four states need a node, otherwise one per input.
    Spec s;
    s.add(Part::SysTrans, Formula::iff(b(true), !b())).add(Part::SysGoals, b());
    Strategy st = toggling();
    st.initial = {1, 2};
    expect_ok(verify_strategy(s.spec, st, kStd));
    expect_rejected(verify_strategy(s.spec, st, kAll), "no initial node for the allowed initial state (a=0, b=0)");
    st.initial = {0, 1, 2};
    expect_rejected(verify_strategy(s.spec, st, kStd), "start from the same input (a=0)");
}

TEST(VerifyStrategy, RejectsBadValuationsAndIds) {
    Strategy st = toggling();
    st.nodes[3].state = {1, 2};
    expect_rejected(verify_strategy(toggle().spec, st, kAll), "the state of node 3 gives b the value 2, outside 0..1");
    st = toggling();
    st.nodes[1].state = {1};
    expect_rejected(verify_strategy(toggle().spec, st, kAll), "the state of node 1 has 1 values for 2 variables");
    st = toggling();
    st.nodes[1].successors[0] = 9;
    expect_rejected(verify_strategy(toggle().spec, st, kAll), "node 1 has successor 9");
    st = toggling();
    st.nodes[1].goal = 1;
    expect_rejected(verify_strategy(toggle().spec, st, kAll), "pursues system goal 1 but there are 1");
}

TEST(VerifyStrategy, AStateWithoutInputsNeedsNoSuccessor) {
    Spec s;
    s.add(Part::EnvTrans, Formula::constant(false)).add(Part::SysTrans, Formula::constant(false));
    Strategy st;
    st.nodes.push_back(StrategyNode{{0, 0}, 0, {}});
    st.nodes.push_back(StrategyNode{{1, 0}, 0, {}});
    st.initial = {0, 1};
    expect_ok(verify_strategy(s.spec, st, kStd));
}

TEST(VerifyStrategy, NamesEnumValues) {
    Gr1Spec spec;
    spec.add_variable(Variable::boolean("a", Player::Env));
    spec.add_variable(Variable::enumeration("room", Player::Sys, {"hall", "lab"}));
    spec.part(Part::EnvInit).push_back(Conjunct{!a(), Provenance{}});
    Strategy st;
    st.nodes.push_back(StrategyNode{{0, 1}, 0, {0}});
    st.initial = {0};
    expect_rejected(verify_strategy(spec, st, kStd), "node 0 (a=0, room=lab) does not answer the legal input (a=1)");
}

// ---------------------------------------------------------------------------------------

// b' -> a' with a free second output c, []<>b: the environment keeps a low.
Spec follow() {
    Spec s(true);
    s.add(Part::SysTrans, Formula::implies(b(true), a(true))).add(Part::SysGoals, b());
    return s;
}

// Nodes for the states (a, b, c) = (0, 0, c) (ids c) with input a' = 0 and both replies.
Counterstrategy low_forever() {
    Counterstrategy cs;
    for (int32_t y = 0; y < 2; ++y) {
        CounterNode n;
        n.state = {0, 0, y};
        n.input = {0, 0, 0};
        n.successors = {0, 1};
        cs.nodes.push_back(n);
    }
    cs.initial = {0};
    return cs;
}

TEST(VerifyCounterstrategy, AcceptsACorrectCounterstrategy) {
    expect_ok(verify_counterstrategy(follow().spec, low_forever(), kAll));
}

TEST(VerifyCounterstrategy, RejectsAMissingReply) {
    Counterstrategy cs = low_forever();
    cs.nodes[1].successors = {0};
    expect_rejected(verify_counterstrategy(follow().spec, cs, kAll),
                    "node 1 (a=0, b=0, c=1) misses the system's legal reply (b=0, c=1) to the input (a=0)");
}

TEST(VerifyCounterstrategy, RejectsAnIllegalOrRepeatedReply) {
    Counterstrategy cs = low_forever();
    cs.nodes.push_back(CounterNode{{0, 1, 0}, 0, 0, {0, 0, 0}, false, {0, 1}});
    cs.nodes[0].successors.push_back(2);
    expect_rejected(verify_counterstrategy(follow().spec, cs, kAll), "is not a legal reply of the system");
    cs = low_forever();
    cs.nodes[0].successors.push_back(1);
    expect_rejected(verify_counterstrategy(follow().spec, cs, kAll), "has the reply (b=0, c=1) twice");
}

TEST(VerifyCounterstrategy, RejectsASuccessorThatIgnoresTheInput) {
    Counterstrategy cs = low_forever();
    cs.nodes.push_back(CounterNode{{1, 0, 0}, 0, 0, {0, 0, 0}, false, {0, 1}});
    cs.nodes[0].successors = {2, 1};
    expect_rejected(verify_counterstrategy(follow().spec, cs, kAll), "does not follow the node's input (a=0)");
}

TEST(VerifyCounterstrategy, RejectsAnIllegalInput) {
    Spec s = follow();
    s.add(Part::EnvTrans, a(true) | a());  // a may only stay low once it is high
    expect_rejected(verify_counterstrategy(s.spec, low_forever(), kAll),
                    "node 0 (a=0, b=0, c=0): the input (a=0) violates the environment's safety");
}

TEST(VerifyCounterstrategy, RejectsACycleThatMeetsEverySystemGoal) {
    // Input a' = 1 lets the system raise b: the cycle through b=1 satisfies []<>b.
    Counterstrategy cs;
    for (int32_t s = 0; s < 4; ++s) {
        CounterNode n;
        n.state = {1, s / 2, s % 2};
        n.input = {1, 0, 0};
        n.successors = {0, 1, 2, 3};
        cs.nodes.push_back(n);
    }
    cs.initial = {0};
    expect_rejected(verify_counterstrategy(follow().spec, cs, kAll), "satisfies every system goal");
}

TEST(VerifyCounterstrategy, RejectsACycleThatBreaksAnEnvironmentGoal) {
    Spec s = follow();
    s.add(Part::EnvGoals, a());
    expect_rejected(verify_counterstrategy(s.spec, low_forever(), kAll), "never satisfies environment goal 0 'a'");
}

TEST(VerifyCounterstrategy, AcceptsAFairWinningCycle) {
    // b' -> !a (current): while a stays high, b stays low; []<>a holds, []<>b fails.
    Spec s;
    s.add(Part::SysTrans, Formula::implies(b(true), !a())).add(Part::EnvGoals, a()).add(Part::SysGoals, b());
    Counterstrategy cs;
    cs.nodes.push_back(CounterNode{{1, 0}, 0, 0, {1, 0}, false, {0}});
    cs.nodes.push_back(CounterNode{{1, 1}, 0, 0, {1, 0}, false, {0}});
    cs.initial = {0};
    expect_ok(verify_counterstrategy(s.spec, cs, kAll));
    cs.initial = {0, 1};
    expect_ok(verify_counterstrategy(s.spec, cs, kStd));
    cs.initial = {0};
    expect_rejected(verify_counterstrategy(s.spec, cs, kStd),
                    "no initial node for the system's allowed start (a=1, b=1)");
}

TEST(VerifyCounterstrategy, ChecksDeadlocks) {
    // The system cannot answer a' = 1.
    Spec s;
    s.add(Part::SysTrans, !a(true)).add(Part::SysGoals, b());
    Counterstrategy cs;
    cs.nodes.push_back(CounterNode{{0, 0}, 0, 0, {1, 0}, true, {}});
    cs.initial = {0};
    expect_ok(verify_counterstrategy(s.spec, cs, kAll));
    cs.nodes[0].deadlock = false;
    expect_rejected(verify_counterstrategy(s.spec, cs, kAll),
                    "leaves the system no legal reply, but the node is not marked");
    cs.nodes[0] = CounterNode{{0, 0}, 0, 0, {0, 0}, true, {}};
    expect_rejected(verify_counterstrategy(s.spec, cs, kAll),
                    "is marked as a deadlock, but the system can reply (b=0)");
    cs.nodes[0] = CounterNode{{0, 0}, 0, 0, {1, 0}, true, {0}};
    expect_rejected(verify_counterstrategy(s.spec, cs, kAll), "is marked as a deadlock but has successors");
}

TEST(VerifyCounterstrategy, ReadsGoalsOnTransitions) {
    // b' <-> a', []<>(b & !b'): holding a low keeps b from falling; alternating lets it fall.
    Spec s;
    s.add(Part::SysTrans, Formula::iff(b(true), a(true))).add(Part::SysGoals, b() & !b(true));
    Counterstrategy low;
    low.nodes.push_back(CounterNode{{0, 0}, 0, 0, {0, 0}, false, {0}});
    low.initial = {0};
    expect_ok(verify_counterstrategy(s.spec, low, kAll));
    Counterstrategy alternate;
    alternate.nodes.push_back(CounterNode{{0, 0}, 0, 0, {1, 0}, false, {1}});
    alternate.nodes.push_back(CounterNode{{1, 1}, 0, 0, {0, 0}, false, {0}});
    alternate.initial = {0};
    expect_rejected(verify_counterstrategy(s.spec, alternate, kAll), "satisfies every system goal");
}

TEST(VerifyCounterstrategy, ChecksInitialNodes) {
    Counterstrategy cs = low_forever();
    cs.initial = {};
    expect_rejected(verify_counterstrategy(follow().spec, cs, kAll), "has no initial node");
    expect_rejected(verify_counterstrategy(follow().spec, cs, kStd), "every allowed initial input leaves the system");
    cs.initial = {0, 1};
    expect_rejected(verify_counterstrategy(follow().spec, cs, kStd),
                    "no initial node for the system's allowed start (a=0, b=1, c=0)");
    Spec s = follow();
    s.add(Part::SysInit, !b());
    expect_ok(verify_counterstrategy(s.spec, cs, kStd));
    cs.initial = {0, 1, 0};
    expect_rejected(verify_counterstrategy(s.spec, cs, kStd), "initial nodes 0 and 0 have the same state");
    s.add(Part::SysInit, !c());
    cs.initial = {0, 1};
    expect_rejected(verify_counterstrategy(s.spec, cs, kAll),
                    "initial node 1 (a=0, b=0, c=1) violates the initial conditions");
}

TEST(VerifyCounterstrategy, EmptyInitialMeansNoAllowedSystemStart) {
    // SYS_INIT b & !b: under env-all-sys-exists the environment wins before the first move.
    Spec s;
    s.add(Part::SysInit, b()).add(Part::SysInit, !b());
    expect_ok(verify_counterstrategy(s.spec, Counterstrategy{}, kStd));
    expect_rejected(verify_counterstrategy(s.spec, Counterstrategy{}, kAll), "has no initial node");
}

TEST(VerifyCounterstrategy, RejectsBadMemoryAndInputs) {
    Counterstrategy cs = low_forever();
    cs.nodes[1].sys_goal = 1;
    expect_rejected(verify_counterstrategy(follow().spec, cs, kAll), "has goal memory (env 0, sys 1)");
    cs = low_forever();
    cs.nodes[1].input = {0};
    expect_rejected(verify_counterstrategy(follow().spec, cs, kAll),
                    "the input of node 1 (a=0, b=0, c=1) has 1 values");
    cs = low_forever();
    cs.nodes[1].input = {3, 0, 0};
    expect_rejected(verify_counterstrategy(follow().spec, cs, kAll), "gives a the value 3");
}

// ---------------------------------------------------------------------------------------
// Mutations of the reference solver's machines on random specs: dropping a successor of a
// node that has one always breaks "every input answered" or "every reply present".

TEST(VerifyMutations, DroppedSuccessorsAreAlwaysFound) {
    int strategies = 0;
    int counterstrategies = 0;
    for (uint64_t seed = 0; seed < 300; ++seed) {
        test::RandomSpecOptions opt;
        opt.transition_goals = seed % 2 == 0;
        const Gr1Spec spec = test::random_spec(7000 + seed, opt);
        const InitSemantics init = seed % 3 == 0 ? kAll : kStd;
        if (auto st = test::reference_strategy(spec, init)) {
            for (auto& n : st->nodes) {
                if (n.successors.empty()) continue;
                n.successors.pop_back();
                ++strategies;
                EXPECT_FALSE(verify_strategy(spec, *st, init).ok) << "seed " << 7000 + seed;
                break;
            }
        } else if (auto cs = test::reference_counterstrategy(spec, init)) {
            for (auto& n : cs->nodes) {
                if (n.successors.empty()) continue;
                n.successors.pop_back();
                ++counterstrategies;
                EXPECT_FALSE(verify_counterstrategy(spec, *cs, init).ok) << "seed " << 7000 + seed;
                break;
            }
        }
    }
    EXPECT_GT(strategies, 50);
    EXPECT_GT(counterstrategies, 30);
}

// ---------------------------------------------------------------------------------------
// Random memoryless machines on random specs: every local condition holds by construction,
// so the checkers' verdict is decided by fairness alone, here recomputed by Emerson-Lei
// fixpoints over the explicit graph (no strongly connected components).

// The game on every valuation: per state, per legal input, its legal replies (state ids).
struct Explicit {
    std::vector<Valuation> states;
    std::vector<std::vector<std::vector<uint32_t>>> moves;
    std::vector<uint32_t> initial;  // every state with th_e & th_s
};

bool step_holds(const Formula& f, const Valuation& cur, const Valuation& nxt) {
    return evaluate(f, [&](VarRef r) { return r.next ? nxt[r.var] : cur[r.var]; });
}

Explicit explicit_game(const Gr1Spec& spec) {
    Explicit g{test::reference_solve(spec).states, {}, {}};
    std::vector<uint32_t> env;
    for (uint32_t v = 0; v < spec.variables.size(); ++v)
        if (spec.variables[v].player == Player::Env) env.push_back(v);
    const auto env_part = [&](const Valuation& v) {
        std::vector<int32_t> out;
        for (uint32_t i : env) out.push_back(v[i]);
        return out;
    };
    const Formula init = spec.conjunction(Part::EnvInit) & spec.conjunction(Part::SysInit);
    const Formula rho_e = spec.conjunction(Part::EnvTrans);
    const Formula rho_s = spec.conjunction(Part::SysTrans);
    for (uint32_t s = 0; s < g.states.size(); ++s) {
        if (step_holds(init, g.states[s], g.states[s])) g.initial.push_back(s);
        std::map<std::vector<int32_t>, std::vector<uint32_t>> by_input;
        for (uint32_t t = 0; t < g.states.size(); ++t) {
            if (!step_holds(rho_e, g.states[s], g.states[t])) continue;
            auto& replies = by_input[env_part(g.states[t])];
            if (step_holds(rho_s, g.states[s], g.states[t])) replies.push_back(t);
        }
        g.moves.emplace_back();
        for (auto& [x, replies] : by_input) g.moves.back().push_back(replies);
    }
    return g;
}

// An edge u -> v with its goal flags.
struct LabelledEdge {
    uint32_t u, v;
    std::vector<char> env, sys;
};

template <class Nodes>
std::vector<LabelledEdge> labelled(const Gr1Spec& spec, const Nodes& nodes) {
    std::vector<LabelledEdge> out;
    for (uint32_t u = 0; u < nodes.size(); ++u)
        for (uint32_t v : nodes[u].successors) {
            LabelledEdge e{u, v, {}, {}};
            for (const auto& c : spec.part(Part::EnvGoals))
                e.env.push_back(step_holds(c.formula, nodes[u].state, nodes[v].state));
            for (const auto& c : spec.part(Part::SysGoals))
                e.sys.push_back(step_holds(c.formula, nodes[u].state, nodes[v].state));
            if (e.env.empty()) e.env.push_back(1);
            if (e.sys.empty()) e.sys.push_back(1);
            out.push_back(std::move(e));
        }
    return out;
}

// Nodes with an infinite path over `allowed` edges that takes an edge of every class in
// `classes` infinitely often (generalized Buchi on edges, Emerson-Lei).
template <class Allowed, class InClass>
bool fair_path_exists(size_t n, const std::vector<LabelledEdge>& edges, size_t classes, Allowed&& allowed,
                      InClass&& in_class) {
    std::vector<char> z(n, 1);
    for (bool changed = true; changed;) {
        changed = false;
        for (size_t k = 0; k < classes; ++k) {
            std::vector<char> reach(n, 0);  // can reach, inside z, a class-k edge into z
            for (bool grew = true; grew;) {
                grew = false;
                for (const auto& e : edges)
                    if (allowed(e) && z[e.u] && z[e.v] && !reach[e.u] && (in_class(e, k) || reach[e.v]))
                        reach[e.u] = 1, grew = true;
            }
            for (size_t s = 0; s < n; ++s)
                if (z[s] && !reach[s]) z[s] = 0, changed = true;
        }
    }
    return std::find(z.begin(), z.end(), 1) != z.end();
}

// Memoryless machines reach every node from the initial ones by construction below.
Strategy random_strategy(const Explicit& g, std::mt19937& rng, bool& ok) {
    Strategy st;
    std::map<uint32_t, uint32_t> id;
    std::vector<uint32_t> todo;
    auto node = [&](uint32_t s) {
        auto [it, fresh] = id.emplace(s, static_cast<uint32_t>(st.nodes.size()));
        if (fresh) st.nodes.push_back(StrategyNode{g.states[s], 0, {}}), todo.push_back(s);
        return it->second;
    };
    for (uint32_t s : g.initial) st.initial.push_back(node(s));
    while (!todo.empty() && ok) {
        const uint32_t s = todo.back();
        todo.pop_back();
        std::vector<uint32_t> succ;
        for (const auto& replies : g.moves[s]) {
            if (replies.empty())
                ok = false;
            else
                succ.push_back(node(replies[rng() % replies.size()]));
        }
        st.nodes[id[s]].successors = std::move(succ);
    }
    return st;
}

Counterstrategy random_counterstrategy(const Explicit& g, std::mt19937& rng, bool& ok) {
    Counterstrategy cs;
    std::map<uint32_t, uint32_t> id;
    std::vector<uint32_t> todo;
    auto node = [&](uint32_t s) {
        auto [it, fresh] = id.emplace(s, static_cast<uint32_t>(cs.nodes.size()));
        if (fresh) cs.nodes.push_back(CounterNode{g.states[s], 0, 0, {}, false, {}}), todo.push_back(s);
        return it->second;
    };
    for (uint32_t s : g.initial) cs.initial.push_back(node(s));
    while (!todo.empty() && ok) {
        const uint32_t s = todo.back();
        todo.pop_back();
        if (g.moves[s].empty()) {
            ok = false;
            break;
        }
        const auto& replies = g.moves[s][rng() % g.moves[s].size()];
        std::vector<uint32_t> succ;
        for (uint32_t t : replies) succ.push_back(node(t));
        CounterNode& n = cs.nodes[id[s]];
        n.input = replies.empty() ? Valuation{} : g.states[replies.front()];
        n.deadlock = replies.empty();
        n.successors = std::move(succ);
    }
    return cs;
}

// A deadlock node's input: any legal input without replies (found by brute force).
void fill_deadlock_inputs(const Gr1Spec& spec, const Explicit& g, Counterstrategy& cs) {
    const Formula rho_e = spec.conjunction(Part::EnvTrans);
    const Formula rho_s = spec.conjunction(Part::SysTrans);
    for (auto& n : cs.nodes) {
        if (!n.deadlock) continue;
        for (const Valuation& t : g.states) {
            if (!step_holds(rho_e, n.state, t)) continue;
            bool reply = false;
            for (const Valuation& u : g.states) {
                bool same_input = true;
                for (uint32_t v = 0; v < spec.variables.size(); ++v)
                    if (spec.variables[v].player == Player::Env && u[v] != t[v]) same_input = false;
                reply = reply || (same_input && step_holds(rho_s, n.state, u));
            }
            if (!reply) {
                n.input = t;
                break;
            }
        }
    }
}

// Some fair cycle of the controller misses a system goal.
bool strategy_has_bad_cycle(const Gr1Spec& spec, const Strategy& st, size_t ne, size_t ns) {
    const auto edges = labelled(spec, st.nodes);
    bool bad = false;
    for (size_t j = 0; j < ns; ++j)
        bad = bad || fair_path_exists(
                         st.nodes.size(), edges, ne, [&](const LabelledEdge& e) { return !e.sys[j]; },
                         [](const LabelledEdge& e, size_t i) { return e.env[i] != 0; });
    return bad;
}

// Some cycle of the counterstrategy meets every system goal or misses an environment goal.
bool counterstrategy_has_bad_cycle(const Gr1Spec& spec, const Counterstrategy& cs, size_t ne, size_t ns) {
    const auto edges = labelled(spec, cs.nodes);
    bool bad = fair_path_exists(
        cs.nodes.size(), edges, ns, [](const LabelledEdge&) { return true; },
        [](const LabelledEdge& e, size_t j) { return e.sys[j] != 0; });
    for (size_t i = 0; i < ne; ++i)
        bad = bad || fair_path_exists(
                         cs.nodes.size(), edges, 1, [&](const LabelledEdge& e) { return !e.env[i]; },
                         [](const LabelledEdge&, size_t) { return true; });
    return bad;
}

TEST(VerifyRandom, FairnessVerdictsAgreeWithEmersonLei) {
    std::mt19937 rng(12345);
    int checked[2][2] = {{0, 0}, {0, 0}};  // [strategy?][accepted?]
    for (uint64_t seed = 9000; seed < 9400; ++seed) {
        test::RandomSpecOptions opt;
        opt.transition_goals = seed % 2 == 1;
        const Gr1Spec spec = test::random_spec(seed, opt);
        const Explicit g = explicit_game(spec);
        if (g.states.size() > 200 || g.initial.empty()) continue;
        const size_t ne = std::max<size_t>(1, spec.part(Part::EnvGoals).size());
        const size_t ns = std::max<size_t>(1, spec.part(Part::SysGoals).size());
        bool ok = true;
        const Strategy st = random_strategy(g, rng, ok);
        if (ok) {
            const VerifyResult r = verify_strategy(spec, st, kAll);
            EXPECT_EQ(r.ok, !strategy_has_bad_cycle(spec, st, ne, ns)) << "seed " << seed << ": " << r.reason;
            ++checked[1][r.ok ? 1 : 0];
        }
        ok = true;
        Counterstrategy cs = random_counterstrategy(g, rng, ok);
        if (!ok) continue;
        fill_deadlock_inputs(spec, g, cs);
        const VerifyResult r = verify_counterstrategy(spec, cs, kAll);
        EXPECT_EQ(r.ok, !counterstrategy_has_bad_cycle(spec, cs, ne, ns)) << "seed " << seed << ": " << r.reason;
        ++checked[0][r.ok ? 1 : 0];
    }
    // Both verdicts occur often enough for the comparison to mean something.
    for (auto& kind : checked)
        for (int n : kind) EXPECT_GT(n, 15);
    std::cout << "strategies rejected/accepted " << checked[1][0] << "/" << checked[1][1] << ", counterstrategies "
              << checked[0][0] << "/" << checked[0][1] << "\n";
}

}  // namespace
}  // namespace gr1x
