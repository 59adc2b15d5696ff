// build_arena and the two fixpoints, tested directly on random specifications: the arena
// against brute force over the domains (its states are distinct and reachable, each
// state's moves are exactly the legal inputs, each move's edges exactly the legal
// replies, the goal labels and initial groups are the formulas' values, the CSR arrays
// agree with each other), and the fixpoints' regions against the reference solver, with
// their own invariants (W is closed under the system's choice, E is its complement, the
// witnesses are moves of their states). Also: dropping the variables that nothing reads
// in the current state keeps the verdict. And the state graph's strong components
// (solver/state_components.h) against their definition.
#include "solver/arena.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <initializer_list>
#include <map>
#include <set>
#include <vector>

#include "solver/compiled_formula.h"
#include "solver/env_fixpoint.h"
#include "solver/state_components.h"
#include "solver/sys_fixpoint.h"
#include "spec/slugs/structured_reader.h"
#include "tests/support/random_spec.h"
#include "tests/support/reference_solver.h"

namespace gr1x {
namespace {

constexpr uint64_t kSeeds = 400;

bool all_hold(const Gr1Spec& spec, Part p, const std::vector<int32_t>& slots) {
    for (const auto& c : spec.part(p))
        if (!CompiledFormula(c.formula, static_cast<uint32_t>(spec.variables.size())).eval(slots.data())) return false;
    return true;
}

// Every valuation of the variables `vars` (others left as in `base`).
std::vector<Valuation> all_values(const Gr1Spec& spec, const std::vector<uint32_t>& vars, Valuation base) {
    std::vector<Valuation> out;
    std::vector<size_t> k(vars.size(), 0);
    for (;;) {
        Valuation v = base;
        for (size_t i = 0; i < vars.size(); ++i) v[vars[i]] = spec.variables[vars[i]].lo + static_cast<int32_t>(k[i]);
        out.push_back(v);
        size_t i = 0;
        while (i < vars.size() && ++k[i] == spec.variables[vars[i]].domain_size()) k[i++] = 0;
        if (i == vars.size()) return out;
    }
}

std::vector<int32_t> slots_of(const Valuation& cur, const Valuation& next) {
    std::vector<int32_t> s(cur);
    s.insert(s.end(), next.begin(), next.end());
    return s;
}

// The state a valuation becomes in the arena: dropped variables at their lowest value.
Valuation projected(const Arena& a, const Gr1Spec& spec, Valuation v) {
    for (const uint32_t d : a.dropped_vars) v[d] = spec.variables[d].lo;
    return v;
}

// The dropped variables that no formula of `parts` reads (current or next): the arena
// enumerates them on their lowest value only.
std::vector<uint32_t> collapsed(const Arena& a, const Gr1Spec& spec, std::initializer_list<Part> parts) {
    std::vector<uint32_t> out;
    for (const uint32_t d : a.dropped_vars) {
        bool read = false;
        for (const Part p : parts)
            for (const auto& c : spec.part(p))
                for (const VarRef r : c.formula.support()) read = read || r.var == d;
        if (!read) out.push_back(d);
    }
    return out;
}

Valuation lowered(const Gr1Spec& spec, const std::vector<uint32_t>& vars, Valuation v) {
    for (const uint32_t d : vars) v[d] = spec.variables[d].lo;
    return v;
}

void check_arena(const Gr1Spec& spec, const Arena& a, uint64_t seed) {
    const auto in_moves = collapsed(a, spec, {Part::EnvTrans, Part::SysTrans, Part::EnvGoals, Part::SysGoals});
    const auto in_init = collapsed(a, spec, {Part::EnvInit, Part::SysInit});
    const uint32_t n = a.num_states();
    std::map<Valuation, uint32_t> id;
    for (uint32_t s = 0; s < n; ++s) ASSERT_TRUE(id.emplace(a.state(s), s).second) << "seed " << seed << ": twice";
    // CSR agreement.
    ASSERT_EQ(a.move_begin.size(), size_t{n} + 1);
    ASSERT_EQ(a.edge_begin.size(), size_t{a.num_moves()} + 1);
    ASSERT_EQ(a.rev_begin[n], a.num_edges());
    for (uint32_t s = 0; s < n; ++s)
        for (uint32_t m = a.move_begin[s]; m < a.move_begin[s + 1]; ++m) {
            ASSERT_EQ(a.move_state[m], s);
            for (uint32_t e = a.edge_begin[m]; e < a.edge_begin[m + 1]; ++e) ASSERT_EQ(a.edge_move[e], m);
        }
    std::vector<bool> seen(a.num_edges(), false);
    for (uint32_t t = 0; t < n; ++t)
        for (uint32_t k = a.rev_begin[t]; k < a.rev_begin[t + 1]; ++k) {
            ASSERT_EQ(a.edge_target[a.rev_edge[k]], t);
            ASSERT_FALSE(seen[a.rev_edge[k]]);
            seen[a.rev_edge[k]] = true;
        }
    // Moves and edges against brute force.
    const std::vector<uint32_t> all_env = a.env_vars, all_sys = a.sys_vars;
    for (uint32_t s = 0; s < n; ++s) {
        const Valuation cur = a.state(s);
        std::set<Valuation> inputs;
        for (const Valuation& x : all_values(spec, all_env, Valuation(a.num_vars, 0)))
            if (all_hold(spec, Part::EnvTrans, slots_of(cur, x))) inputs.insert(lowered(spec, in_moves, x));
        std::set<Valuation> got_inputs;
        for (uint32_t m = a.move_begin[s]; m < a.move_begin[s + 1]; ++m) {
            const Valuation x = a.input(a.move_input[m]);
            EXPECT_TRUE(got_inputs.insert(x).second) << "seed " << seed << ": an input twice";
            std::multiset<Valuation> replies;
            for (const Valuation& xy : all_values(spec, all_sys, x))
                if (all_hold(spec, Part::SysTrans, slots_of(cur, xy)) && lowered(spec, in_moves, xy) == xy)
                    replies.insert(projected(a, spec, xy));
            std::multiset<Valuation> got;
            for (uint32_t e = a.edge_begin[m]; e < a.edge_begin[m + 1]; ++e) {
                const Valuation t = a.state(a.edge_target[e]);
                got.insert(t);
                // Goals reading only projected values agree with the full edge's.
                for (size_t g = 0; g < spec.part(Part::SysGoals).size(); ++g) {
                    bool some = false;
                    for (const Valuation& xy : all_values(spec, all_sys, x))
                        if (projected(a, spec, xy) == t && all_hold(spec, Part::SysTrans, slots_of(cur, xy))) {
                            const auto& f = spec.part(Part::SysGoals)[g].formula;
                            some = some || CompiledFormula(f, a.num_vars).eval(slots_of(cur, xy).data());
                        }
                    if (a.dropped_vars.empty()) {
                        EXPECT_EQ(a.sys_goals[g].test(e), some) << "seed " << seed;
                    }
                }
            }
            EXPECT_EQ(got, replies) << "seed " << seed << ": the replies of a move";
        }
        EXPECT_EQ(got_inputs, inputs) << "seed " << seed << ": the moves of a state";
    }
    // Initial groups: one per input with theta_e, holding its (x, y) with theta_s.
    std::vector<std::set<Valuation>> groups;
    for (const Valuation& x : all_values(spec, all_env, Valuation(a.num_vars, 0))) {
        if (!all_hold(spec, Part::EnvInit, slots_of(x, x)) || lowered(spec, in_init, x) != x) continue;
        std::set<Valuation> g;
        for (const Valuation& xy : all_values(spec, all_sys, x))
            if (all_hold(spec, Part::SysInit, slots_of(xy, xy)) && lowered(spec, in_init, xy) == xy)
                g.insert(projected(a, spec, xy));
        groups.push_back(g);
    }
    std::multiset<std::set<Valuation>> expected(groups.begin(), groups.end()), got;
    for (uint32_t g = 0; g < a.num_init_groups(); ++g) {
        std::set<Valuation> states;
        for (uint32_t k = a.init_group_begin[g]; k < a.init_group_begin[g + 1]; ++k)
            states.insert(a.state(a.init_group_states[k]));
        got.insert(states);
    }
    EXPECT_EQ(got, expected) << "seed " << seed << ": initial groups";
    // Reachability: every state from the initial ones.
    std::vector<bool> reached(n, false);
    std::vector<uint32_t> queue;
    for (const uint32_t s : a.init_group_states)
        if (!reached[s]) {
            reached[s] = true;
            queue.push_back(s);
        }
    for (size_t h = 0; h < queue.size(); ++h)
        for (uint32_t e = a.edge_begin[a.move_begin[queue[h]]]; e < a.edge_begin[a.move_begin[queue[h] + 1]]; ++e)
            if (!reached[a.edge_target[e]]) {
                reached[a.edge_target[e]] = true;
                queue.push_back(a.edge_target[e]);
            }
    EXPECT_EQ(queue.size(), n) << "seed " << seed << ": unreachable states";
}

// The random spec of `seed`, with goals on transitions for even seeds.
Gr1Spec random_spec_of(uint64_t seed) {
    test::RandomSpecOptions o;
    o.transition_goals = seed % 2 == 0;
    return test::random_spec(seed, o);
}

TEST(Arena, EqualsBruteForceOnRandomSpecs) {
    for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
        const Gr1Spec spec = random_spec_of(seed);
        check_arena(spec, build_arena(spec), seed);
        ArenaOptions drop;
        drop.drop_unread_variables = true;
        const Arena reduced = build_arena(spec, drop);
        EXPECT_EQ(reduced.dropped_vars, unread_variables(spec));
        check_arena(spec, reduced, seed);
    }
}

// A build stopped at a cap of states (ArenaOptions::stop_at_states) is the whole arena's
// beginning: the same states in the same order, the expanded ones with exactly their moves,
// edges and goal labels, the others without moves; no edge leads beyond the states listed.
void expect_prefix(const Arena& part, const Arena& whole, uint64_t seed) {
    ASSERT_TRUE(part.capped) << "seed " << seed;
    ASSERT_LT(part.expanded, part.num_states()) << "seed " << seed;
    ASSERT_LE(part.num_states(), whole.num_states()) << "seed " << seed;
    EXPECT_TRUE(std::equal(part.packed.begin(), part.packed.end(), whole.packed.begin())) << "seed " << seed;
    const uint32_t moves = whole.move_begin[part.expanded];
    const uint32_t edges = whole.edge_begin[moves];
    ASSERT_EQ(part.num_moves(), moves) << "seed " << seed;
    ASSERT_EQ(part.num_edges(), edges) << "seed " << seed;
    for (uint32_t s = 0; s <= part.num_states(); ++s)
        EXPECT_EQ(part.move_begin[s], whole.move_begin[std::min(s, part.expanded)]) << "seed " << seed;
    for (uint32_t e = 0; e < edges; ++e) {
        EXPECT_EQ(part.edge_target[e], whole.edge_target[e]) << "seed " << seed;
        for (size_t g = 0; g < whole.sys_goals.size(); ++g)
            EXPECT_EQ(part.sys_goals[g].test(e), whole.sys_goals[g].test(e)) << "seed " << seed;
    }
    EXPECT_EQ(part.init_group_states.size(), whole.init_group_states.size()) << "seed " << seed;
}

TEST(Arena, AStopAtACapOfStatesIsTheWholeArenasBeginning) {
    uint64_t stopped = 0;
    for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
        const Gr1Spec spec = random_spec_of(seed);
        const Arena whole = build_arena(spec);
        const uint64_t starts = whole.init_group_states.size();
        for (const uint64_t cap : {starts + 1, (starts + whole.num_states()) / 2}) {
            if (cap >= whole.num_states()) continue;
            ArenaOptions options;
            options.stop_at_states = cap;
            const Arena part = build_arena(spec, options);
            expect_prefix(part, whole, seed);
            EXPECT_LE(part.num_states(), whole.num_states());
            ++stopped;
        }
    }
    EXPECT_GT(stopped, kSeeds / 2);
}

// With ArenaOptions::one_reply every move of the whole arena that has a reply keeps exactly
// one of them, and nothing else changes: each state is a state of the whole arena with the
// same moves (inputs in the same order), and each kept edge is one of the whole arena's.
TEST(Arena, OneReplyKeepsOneOfEachMovesReplies) {
    uint64_t fewer = 0;
    for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
        const Gr1Spec spec = random_spec_of(seed);
        const Arena whole = build_arena(spec);
        ArenaOptions one;
        one.one_reply = true;
        const Arena a = build_arena(spec, one);
        ASSERT_TRUE(a.one_reply && a.complete()) << "seed " << seed;
        std::map<Valuation, uint32_t> index;
        for (uint32_t w = 0; w < whole.num_states(); ++w) index.emplace(whole.state(w), w);
        for (uint32_t s = 0; s < a.num_states(); ++s) {
            const auto it = index.find(a.state(s));
            ASSERT_NE(it, index.end()) << "seed " << seed;
            const uint32_t w = it->second;
            ASSERT_EQ(a.move_begin[s + 1] - a.move_begin[s], whole.move_begin[w + 1] - whole.move_begin[w]);
            for (uint32_t k = 0; k < a.move_begin[s + 1] - a.move_begin[s]; ++k) {
                const uint32_t m = a.move_begin[s] + k;
                const uint32_t mw = whole.move_begin[w] + k;
                EXPECT_EQ(a.input(a.move_input[m]), whole.input(whole.move_input[mw])) << "seed " << seed;
                const uint32_t replies = whole.edge_begin[mw + 1] - whole.edge_begin[mw];
                ASSERT_EQ(a.edge_begin[m + 1] - a.edge_begin[m], std::min(replies, 1U)) << "seed " << seed;
                if (replies == 0) continue;
                fewer += replies > 1 ? 1 : 0;
                bool among = false;
                for (uint32_t e = whole.edge_begin[mw]; e < whole.edge_begin[mw + 1]; ++e)
                    among = among || whole.state(whole.edge_target[e]) == a.state(a.edge_target[a.edge_begin[m]]);
                EXPECT_TRUE(among) << "seed " << seed << ": a reply the whole arena does not have";
            }
        }
    }
    EXPECT_GT(fewer, kSeeds) << "too few moves with a choice of replies for this test to say much";
}

TEST(Arena, DropsOnlyTheVariablesReadNowhereInTheCurrentState) {
    const Gr1Spec spec = slugs::parse_structuredslugs(
        "[INPUT]\nx:0...4\nk\n[OUTPUT]\ny:0...9\n[ENV_INIT]\nx = 0\n[ENV_TRANS]\nx' <= 4\n"
        "[SYS_INIT]\ny = 0\n[SYS_TRANS]\ny' = x'\n[SYS_LIVENESS]\nk\n",
        "drop.structuredslugs");
    EXPECT_EQ(unread_variables(spec), (std::vector<uint32_t>{0, 2}));  // x and y; k is read by the goal
    ArenaOptions drop;
    drop.drop_unread_variables = true;
    const Arena reduced = build_arena(spec, drop);
    const Arena full = build_arena(spec);
    EXPECT_EQ(reduced.num_states(), 2U);   // k only
    EXPECT_EQ(full.num_states(), 2U * 5);  // (x, k, y = x)
    EXPECT_EQ(full.num_edges(), 10U * 10);
    EXPECT_EQ(reduced.num_edges(), 2U * 10);
}

// The fixpoints on the arena alone (no solve()): W against the reference, E = not W, and
// their own invariants.
TEST(Fixpoints, RegionsEqualTheReferenceOnRandomSpecs) {
    for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
        test::RandomSpecOptions o;
        o.transition_goals = seed % 3 == 0;
        const Gr1Spec spec = test::random_spec(seed, o);
        const test::ReferenceResult ref = test::reference_solve(spec);
        std::map<Valuation, size_t> ref_id;
        for (size_t k = 0; k < ref.states.size(); ++k) ref_id[ref.states[k]] = k;
        const Arena a = build_arena(spec);
        SysFixpointOptions so;
        so.ranks = true;
        const SysFixpoint w = solve_sys_fixpoint(a, so);
        ASSERT_TRUE(w.complete);
        const EnvFixpoint e = solve_env_fixpoint(a, true);
        for (uint32_t s = 0; s < a.num_states(); ++s) {
            const bool in_w = w.winning.test(s);
            EXPECT_EQ(in_w, ref.winning[ref_id.at(a.state(s))] != 0) << "seed " << seed << " state " << s;
            EXPECT_NE(in_w, e.losing.test(s)) << "seed " << seed << ": E is not the complement of W";
            if (in_w) {
                // Closed: every move keeps some reply inside W; every goal ranked it.
                for (uint32_t m = a.move_begin[s]; m < a.move_begin[s + 1]; ++m) {
                    bool stays = false;
                    for (uint32_t x = a.edge_begin[m]; x < a.edge_begin[m + 1]; ++x)
                        stays = stays || w.winning.test(a.edge_target[x]);
                    EXPECT_TRUE(stays) << "seed " << seed;
                }
                for (uint32_t j = 0; j < w.rank.size(); ++j) EXPECT_GT(w.rank[j][s], 0U) << "seed " << seed;
            } else {
                EXPECT_GT(e.level[s], 0U);
                const uint32_t j = e.prevented[s];
                for (uint32_t i = 0; i < a.env_goals.size(); ++i) {
                    const uint32_t m = e.witness[j][i][s];
                    ASSERT_NE(m, EnvFixpoint::kNoMove) << "seed " << seed;
                    EXPECT_EQ(a.move_state[m], s) << "seed " << seed;
                }
            }
        }
    }
}

// The state graph's components against their definition: s and t share a component iff each
// reaches the other (by breadth-first search from every state), the numbers are 0 .. count-1,
// and an edge between two components goes from the later-numbered to the earlier one
// (Tarjan's reverse topological order).
// With one TRUE environment goal the environment's fixpoint takes a one-pass safety game per
// nu Y; the general iteration (forced here by a second, identical TRUE goal) gives the same
// region, levels, prevented goals and witness moves.
TEST(Fixpoints, OneTrueEnvironmentGoalGivesWhatTheGeneralIterationGives) {
    size_t compared = 0;
    for (uint64_t seed = 1; seed <= 2000; ++seed) {
        const Gr1Spec spec = test::random_spec(seed, {});
        if (!spec.part(Part::EnvGoals).empty()) continue;
        const Arena a = build_arena(spec);
        Arena twice = a;
        twice.env_goals.push_back(twice.env_goals.front());
        const EnvFixpoint one = solve_env_fixpoint(a, true);
        const EnvFixpoint general = solve_env_fixpoint(twice, true);
        ASSERT_EQ(one.losing, general.losing) << "seed " << seed;
        EXPECT_EQ(one.level, general.level) << "seed " << seed;
        EXPECT_EQ(one.prevented, general.prevented) << "seed " << seed;
        for (size_t j = 0; j < one.witness.size(); ++j)
            EXPECT_EQ(one.witness[j][0], general.witness[j][0]) << "seed " << seed;
        compared += one.losing.count() > 0 ? 1 : 0;
    }
    EXPECT_GT(compared, 200U);
}

TEST(StateComponents, AreTheMutualReachabilityClassesInReverseTopologicalOrder) {
    for (uint64_t seed = 1; seed <= kSeeds; ++seed) {
        const Gr1Spec spec = test::random_spec(seed);
        const Arena a = build_arena(spec);
        const StateComponents sc = state_components(a);
        const uint32_t n = a.num_states();
        ASSERT_EQ(sc.component.size(), n);
        std::vector<std::vector<bool>> reaches(n, std::vector<bool>(n, false));
        for (uint32_t s = 0; s < n; ++s) {
            std::vector<uint32_t> queue{s};
            reaches[s][s] = true;
            for (size_t h = 0; h < queue.size(); ++h)
                for (uint32_t e = a.edge_begin[a.move_begin[queue[h]]]; e < a.edge_begin[a.move_begin[queue[h] + 1]];
                     ++e)
                    if (!reaches[s][a.edge_target[e]]) {
                        reaches[s][a.edge_target[e]] = true;
                        queue.push_back(a.edge_target[e]);
                    }
        }
        std::set<uint32_t> numbers(sc.component.begin(), sc.component.end());
        EXPECT_EQ(numbers.size(), sc.count) << "seed " << seed;
        if (n > 0) {
            EXPECT_EQ(*numbers.rbegin(), sc.count - 1) << "seed " << seed;
        }
        for (uint32_t s = 0; s < n; ++s) {
            for (uint32_t t = 0; t < n; ++t)
                ASSERT_EQ(sc.component[s] == sc.component[t], reaches[s][t] && reaches[t][s])
                    << "seed " << seed << ": states " << s << ", " << t;
            for (uint32_t e = a.edge_begin[a.move_begin[s]]; e < a.edge_begin[a.move_begin[s + 1]]; ++e)
                EXPECT_GE(sc.component[s], sc.component[a.edge_target[e]]) << "seed " << seed;
        }
    }
}

}  // namespace
}  // namespace gr1x
