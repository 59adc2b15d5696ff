// Guarantees proved critical on the spec's own arena, against the brute-force reference
// solver: on random map-like specs (a region variable with one guarded adjacency sentence
// per region, doors that block regions, goals over regions) and on the random specs of the
// differential tests, every proof is of a conjunct whose removal makes the spec realizable,
// under both initial-condition semantics, with and without the lost-state pruning and the
// variables no formula reads currently (ArenaOptions::drop_unread_variables). The
// replies StateReplies enumerates are the arena's edges.
#include "solver/critical_guarantees.h"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <stdexcept>

#include "explain/minimize.h"
#include "solver/state_replies.h"
#include "tests/support/random_spec.h"
#include "tests/support/reference_solver.h"

namespace gr1x {
namespace {

Conjunct conjunct(Formula f, Part part) {
    Conjunct c{std::move(f), {}};
    c.provenance.part = part;
    return c;
}

// env d0, d1; sys r in 0..R-1, b. Adjacency sentences `r = k -> r' in N(k)`, doors
// `d' -> !(r' = j)`, `d1 = 1 -> !(r' = j)` (and `d1 = 0 -> ...`), sometimes `b' <-> d0'`, goals over regions.
Gr1Spec map_spec(uint64_t seed, InitSemantics init) {
    std::mt19937 rng(static_cast<uint32_t>(seed));
    auto coin = [&](int percent) { return static_cast<int>(rng() % 100) < percent; };
    Gr1Spec s;
    s.init = init;
    const auto regions = static_cast<int32_t>(3 + rng() % 3);
    const auto variable = [](std::string name, Player p, int32_t hi) {
        Variable v;
        v.name = std::move(name);
        v.player = p;
        v.type = hi == 1 ? VarType::Boolean : VarType::Integer;
        v.hi = hi;
        return v;
    };
    s.variables = {variable("d0", Player::Env, 1), variable("d1", Player::Env, 1),
                   variable("r", Player::Sys, regions - 1), variable("b", Player::Sys, 1)};
    const VarRef d0{0}, d1{1}, r{2}, b{3}, d0n{0, true}, d1n{1, true}, rn{2, true}, bn{3, true};
    for (const VarRef d : {d0, d1})
        if (coin(60)) s.part(Part::EnvInit).push_back(conjunct(!Formula::atom(d), Part::EnvInit));
    if (coin(30))
        s.part(Part::EnvTrans)
            .push_back(conjunct(Formula::implies(Formula::atom(d0), Formula::atom(d0n)), Part::EnvTrans));
    if (coin(30)) s.part(Part::EnvGoals).push_back(conjunct(!Formula::atom(d1), Part::EnvGoals));
    s.part(Part::SysInit).push_back(conjunct(Formula::equals(r, 0), Part::SysInit));
    if (coin(50)) s.part(Part::SysInit).push_back(conjunct(!Formula::atom(b), Part::SysInit));
    for (int32_t k = 0; k < regions; ++k) {
        std::vector<Formula> next{Formula::equals(rn, k)};
        for (int32_t j = 0; j < regions; ++j)
            if (j != k && (std::abs(j - k) == 1 ? coin(80) : coin(15))) next.push_back(Formula::equals(rn, j));
        if (coin(90))
            s.part(Part::SysTrans)
                .push_back(
                    conjunct(Formula::implies(Formula::equals(r, k), Formula::disj(std::move(next))), Part::SysTrans));
    }
    for (const VarRef d : {d0n, d1n})
        if (coin(60)) {
            const auto j = static_cast<int32_t>(1 + rng() % static_cast<uint32_t>(regions - 1));
            s.part(Part::SysTrans)
                .push_back(conjunct(Formula::implies(Formula::atom(d), !Formula::equals(rn, j)), Part::SysTrans));
        }
    if (coin(40))
        s.part(Part::SysTrans).push_back(conjunct(Formula::iff(Formula::atom(bn), Formula::atom(d0n)), Part::SysTrans));
    if (coin(40)) {  // guarded by an environment value: it applies at part of each class
        const auto j = static_cast<int32_t>(rng() % static_cast<uint32_t>(regions));
        s.part(Part::SysTrans)
            .push_back(conjunct(Formula::implies(Formula::equals(d1, 1), !Formula::equals(rn, j)), Part::SysTrans));
        if (coin(50))  // and the other half: region j is closed either way, by two sentences
            s.part(Part::SysTrans)
                .push_back(conjunct(Formula::implies(Formula::equals(d1, 0), !Formula::equals(rn, j)), Part::SysTrans));
    }
    if (coin(20))
        s.part(Part::SysTrans)
            .push_back(conjunct((!Formula::equals(r, regions - 1)) | Formula::atom(b), Part::SysTrans));
    s.part(Part::SysGoals).push_back(conjunct(Formula::equals(r, regions - 1), Part::SysGoals));
    if (coin(50))
        s.part(Part::SysGoals)
            .push_back(conjunct(Formula::equals(r, static_cast<int32_t>(rng() % static_cast<uint32_t>(regions))),
                                Part::SysGoals));
    return s;
}

Gr1Spec without_conjunct(const Gr1Spec& spec, Part part, uint32_t k) {
    Gr1Spec out = spec;
    auto& list = out.part(part);
    list.erase(list.begin() + k);
    return out;
}

struct Tally {
    size_t specs = 0, proofs = 0, unproved_critical = 0, goal_free = 0;
    size_t projected = 0;  // specs whose arena left a variable out
};

// How the arena of the proofs treats the variables no formula reads currently.
enum class Drop { None, AllButInitialInputs, All };

// Proves on `spec`'s arena (without the variables no formula reads currently, as the
// explanation's closure builds it, or as check does) and checks every proof against the
// reference solver.
void check_proofs(const Gr1Spec& spec, InitSemantics init, bool prune, Drop drop, uint64_t seed, Tally& t) {
    if (test::reference_solve(spec).realizable(init)) return;
    ArenaOptions ao;
    ao.prune_lost_states = prune;
    ao.drop_unread_variables = drop != Drop::None;
    ao.keep_initial_inputs = drop == Drop::AllButInitialInputs;
    const Arena arena = build_arena(spec, ao);
    t.projected += arena.dropped_vars.empty() ? 0 : 1;
    CriticalCandidates c;
    for (uint32_t k = 0; k < spec.part(Part::SysTrans).size(); ++k) c.sys_trans.push_back(k);
    for (uint32_t k = 0; k < spec.part(Part::SysInit).size(); ++k) c.sys_init.push_back(k);
    for (uint32_t k = 0; k < spec.part(Part::SysGoals).size(); ++k) c.sys_goals.push_back(k);
    const CriticalProofs p = critical_guarantees(spec, arena, init, c);
    ++t.specs;
    const auto verify = [&](Part part, const std::vector<uint32_t>& list, const std::vector<bool>& proved) {
        for (size_t i = 0; i < list.size(); ++i) {
            const bool realizable = test::reference_solve(without_conjunct(spec, part, list[i])).realizable(init);
            if (proved[i]) {
                ++t.proofs;
                EXPECT_TRUE(realizable) << "seed " << seed << " part " << static_cast<int>(part) << " conjunct "
                                        << list[i] << " " << init_semantics_name(init) << (prune ? " pruned" : "")
                                        << " drop " << static_cast<int>(drop);
            } else if (realizable) {
                ++t.unproved_critical;
            }
        }
    };
    verify(Part::SysTrans, c.sys_trans, p.sys_trans);
    verify(Part::SysInit, c.sys_init, p.sys_init);
    verify(Part::SysGoals, c.sys_goals, p.sys_goals);
    if (p.without_goals) {
        ++t.goal_free;
        Gr1Spec no_goals = spec;
        no_goals.part(Part::SysGoals).clear();
        EXPECT_TRUE(test::reference_solve(no_goals).realizable(init)) << "seed " << seed << " without goals";
    }
}

TEST(CriticalGuarantees, ProofsOnMapSpecsHoldForTheReferenceSolver) {
    Tally t;
    for (uint64_t seed = 1; seed <= 700; ++seed)
        for (const InitSemantics init : {InitSemantics::All, InitSemantics::EnvAllSysExists})
            for (const bool prune : {false, true})
                for (const Drop drop : {Drop::None, Drop::AllButInitialInputs, Drop::All})
                    check_proofs(map_spec(seed, init), init, prune, drop, seed, t);
    std::cout << t.specs << " unrealizable specs, " << t.proofs << " proofs, " << t.unproved_critical
              << " critical not proved, " << t.goal_free << " realizable without goals, " << t.projected
              << " projected\n";
    // The proofs must be frequent for the test to mean anything (and are incomplete by design).
    EXPECT_GT(t.specs, 4500U);
    EXPECT_GT(t.proofs, 4500U);
    EXPECT_GT(t.goal_free, 300U);
    EXPECT_GT(t.projected, 1000U);
}

TEST(CriticalGuarantees, ProofsOnRandomSpecsHoldForTheReferenceSolver) {
    Tally t;
    for (uint64_t seed = 1; seed <= 700; ++seed) {
        const Gr1Spec spec = test::random_spec(seed, {});
        for (const InitSemantics init : {InitSemantics::All, InitSemantics::EnvAllSysExists})
            for (const bool prune : {false, true})
                for (const Drop drop : {Drop::None, Drop::AllButInitialInputs, Drop::All})
                    check_proofs(spec, init, prune, drop, seed, t);
    }
    std::cout << t.specs << " unrealizable specs, " << t.proofs << " proofs, " << t.unproved_critical
              << " critical not proved, " << t.projected << " projected\n";
    EXPECT_GT(t.specs, 1800U);
    EXPECT_GT(t.proofs, 300U);
    EXPECT_GT(t.projected, 200U);
}

TEST(CriticalGuarantees, UnknownConjunctsAreRefused) {
    const Gr1Spec spec = map_spec(3, InitSemantics::All);
    const Arena arena = build_arena(spec, ArenaOptions{});
    const auto too_far = [](size_t n) { return static_cast<uint32_t>(n + 5); };
    CriticalCandidates trans, init, goals;
    trans.sys_trans = {too_far(spec.part(Part::SysTrans).size())};
    init.sys_init = {too_far(spec.part(Part::SysInit).size())};
    goals.sys_goals = {too_far(spec.part(Part::SysGoals).size())};
    EXPECT_THROW((void)critical_guarantees(spec, arena, InitSemantics::EnvAllSysExists, trans), std::out_of_range);
    EXPECT_THROW((void)critical_guarantees(spec, arena, InitSemantics::EnvAllSysExists, init), std::out_of_range);
    EXPECT_THROW((void)critical_guarantees(spec, arena, InitSemantics::EnvAllSysExists, goals), std::out_of_range);
}

// StateReplies gives, at every state and move of the (unpruned) arena, exactly its edges,
// and per initial input exactly its initial states.
TEST(StateReplies, AreTheArenasEdgesAndStarts) {
    size_t moves = 0, grew = 0;
    for (uint64_t seed = 1; seed <= 400; ++seed) {
        const Gr1Spec spec = seed % 2 == 0 ? test::random_spec(seed, {}) : map_spec(seed, InitSemantics::All);
        const Arena a = build_arena(spec, ArenaOptions{});
        StateReplies replies(spec);
        const uint64_t before = replies.bytes();  // what the closure check charges grows with the states asked
        for (uint32_t s = 0; s < a.num_states(); ++s)
            for (uint32_t m = a.move_begin[s]; m < a.move_begin[s + 1]; ++m) {
                std::set<Valuation> expected;
                for (uint32_t e = a.edge_begin[m]; e < a.edge_begin[m + 1]; ++e)
                    expected.insert(a.state(a.edge_target[e]));
                const auto got = replies.successors(a.state(s), a.input(a.move_input[m]));
                ASSERT_TRUE(got.has_value()) << "seed " << seed;
                EXPECT_EQ(std::set<Valuation>(got->begin(), got->end()), expected) << "seed " << seed << " state " << s;
                ++moves;
            }
        for (uint32_t g = 0; g < a.num_init_groups(); ++g) {
            if (a.init_group_begin[g] == a.init_group_begin[g + 1]) continue;
            std::set<Valuation> expected;
            for (uint32_t k = a.init_group_begin[g]; k < a.init_group_begin[g + 1]; ++k)
                expected.insert(a.state(a.init_group_states[k]));
            const auto got = replies.starts(a.state(a.init_group_states[a.init_group_begin[g]]));
            EXPECT_EQ(std::set<Valuation>(got.begin(), got.end()), expected) << "seed " << seed << " group " << g;
        }
        EXPECT_GE(replies.bytes(), before);
        grew += replies.bytes() > before ? 1 : 0;
    }
    EXPECT_GT(moves, 10000U);
    EXPECT_GT(grew, 300U);
}

}  // namespace
}  // namespace gr1x
