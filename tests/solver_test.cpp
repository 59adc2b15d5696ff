// Hand-solved games for the explicit solver (the broad check is differential_test).
#include <gtest/gtest.h>

#include "solver/solve.h"

namespace gr1x {
namespace {

// env a, sys b (Boolean), conjuncts added per test.
struct TinySpec {
    Gr1Spec spec;
    TinySpec() {
        spec.add_variable(Variable::boolean("a", Player::Env));
        spec.add_variable(Variable::boolean("b", Player::Sys));
        spec.init = InitSemantics::All;
    }
    static Formula a(bool next = false) { return Formula::atom({0, next}); }
    static Formula b(bool next = false) { return Formula::atom({1, next}); }
    TinySpec& add(Part p, Formula f) {
        Provenance prov;
        prov.part = p;
        spec.part(p).push_back(Conjunct{std::move(f), prov});
        return *this;
    }
};

SolveResult run(const Gr1Spec& spec, InitSemantics init) {
    SolveOptions o;
    o.init = init;
    o.strategy = true;
    o.counterstrategy = true;
    o.exact_counts = true;
    return solve(spec, o);
}

TEST(Solver, CopyingTheInputMeetsAGoalThatTheEnvironmentMustVisit) {
    TinySpec t;
    t.add(Part::SysTrans, Formula::iff(TinySpec::b(true), TinySpec::a(true)))
        .add(Part::EnvGoals, TinySpec::a())
        .add(Part::SysGoals, TinySpec::b());
    const auto r = run(t.spec, InitSemantics::All);
    EXPECT_TRUE(r.realizable);
    ASSERT_TRUE(r.strategy);
    EXPECT_EQ(r.counts.reachable, 4U);
    EXPECT_EQ(r.counts.winning, 4U);
    EXPECT_EQ(r.strategy->initial.size(), 4U);
}

TEST(Solver, AGoalTheEnvironmentCanBlockIsUnrealizable) {
    TinySpec t;  // b must copy a; the system wants b; the environment never has to give a.
    t.add(Part::SysTrans, Formula::iff(TinySpec::b(true), TinySpec::a(true))).add(Part::SysGoals, TinySpec::b());
    const auto r = run(t.spec, InitSemantics::All);
    EXPECT_FALSE(r.realizable);
    ASSERT_TRUE(r.counterstrategy);
    EXPECT_FALSE(r.counterstrategy->initial.empty());
    for (const auto& n : r.counterstrategy->nodes) {
        EXPECT_EQ(n.input[0], 0) << "the environment must keep a low";
        EXPECT_FALSE(n.deadlock);
        EXPECT_EQ(n.successors.size(), 1U) << "b' is forced to equal a'";
    }
}

TEST(Solver, AForcedSafetyViolationIsADeadlock) {
    TinySpec t;  // when a' holds, the system has no legal b'.
    t.add(Part::SysTrans, !TinySpec::a(true));
    const auto r = run(t.spec, InitSemantics::All);
    EXPECT_FALSE(r.realizable);
    ASSERT_TRUE(r.counterstrategy);
    bool deadlock = false;
    for (const auto& n : r.counterstrategy->nodes) deadlock = deadlock || (n.deadlock && n.input[0] == 1);
    EXPECT_TRUE(deadlock);
}

TEST(Solver, AnEnvironmentWithoutLegalMovesLoses) {
    TinySpec t;
    t.add(Part::EnvTrans, Formula::constant(false)).add(Part::SysTrans, Formula::constant(false));
    EXPECT_TRUE(run(t.spec, InitSemantics::All).realizable);
    EXPECT_TRUE(run(t.spec, InitSemantics::EnvAllSysExists).realizable);
}

TEST(Solver, UnsatisfiableSystemInitialConditionDependsOnTheSemantics) {
    TinySpec t;
    t.add(Part::SysInit, Formula::constant(false));
    EXPECT_TRUE(run(t.spec, InitSemantics::All).realizable);
    EXPECT_FALSE(run(t.spec, InitSemantics::EnvAllSysExists).realizable);
}

TEST(Solver, CurrentStateSafetyViolatedAtTheStartIsUnrealizable) {
    TinySpec t;  // SLUGS.md 2.4: SYS_INIT !b, SYS_TRANS !a | b.
    t.add(Part::SysInit, !TinySpec::b()).add(Part::SysTrans, Formula::disj({!TinySpec::a(), TinySpec::b()}));
    EXPECT_FALSE(run(t.spec, InitSemantics::All).realizable);
    EXPECT_FALSE(run(t.spec, InitSemantics::EnvAllSysExists).realizable);
}

// The verdict of the default path (no machine: SolveOptions::prune_lost_states applies).
SolveResult verdict(const Gr1Spec& spec, bool prune) {
    SolveOptions o;
    o.init = InitSemantics::EnvAllSysExists;
    o.prune_lost_states = prune;
    return solve(spec, o);
}

// G !b leaves the system no reply where b holds; there the environment (G !b too) has no move
// either, so a reply b' wins: the system wins by making the environment stuck.
TEST(Solver, AReplyIntoAStateWhereTheEnvironmentIsStuckWins) {
    TinySpec t;
    t.add(Part::SysInit, !TinySpec::b())
        .add(Part::EnvTrans, !TinySpec::b())
        .add(Part::SysTrans, !TinySpec::b())
        .add(Part::SysGoals, Formula::constant(false));
    const auto pruned = verdict(t.spec, true);
    EXPECT_TRUE(pruned.stats.lost_states_pruned);
    EXPECT_TRUE(pruned.realizable);
    EXPECT_TRUE(verdict(t.spec, false).realizable);
}

// The same, with the environment stuck by a conjunct over its next input: the environment is
// not always able to move, so no state is known lost and nothing is pruned.
TEST(Solver, NoPruningWhenTheEnvironmentCanBeStuckByItsNextInput) {
    TinySpec t;
    t.add(Part::SysInit, !TinySpec::b())
        .add(Part::EnvTrans, !(TinySpec::b() & TinySpec::a(true)))
        .add(Part::EnvTrans, !(TinySpec::b() & !TinySpec::a(true)))
        .add(Part::SysTrans, !TinySpec::b())
        .add(Part::SysGoals, Formula::constant(false));
    const auto r = verdict(t.spec, true);
    EXPECT_FALSE(r.stats.lost_states_pruned);
    EXPECT_TRUE(r.realizable);
}

// A goal that only a lost state meets: unrealizable with and without the pruning, which
// leaves the replies b' out (one state fewer; a, read by nothing, is left out of the state).
TEST(Solver, AGoalOnlyALostStateMeetsIsUnrealizable) {
    TinySpec t;
    t.add(Part::SysInit, !TinySpec::b()).add(Part::SysTrans, !TinySpec::b()).add(Part::SysGoals, TinySpec::b());
    const auto pruned = verdict(t.spec, true);
    const auto full = verdict(t.spec, false);
    EXPECT_TRUE(pruned.stats.lost_states_pruned);
    EXPECT_FALSE(pruned.realizable);
    EXPECT_FALSE(full.realizable);
    EXPECT_EQ(full.stats.states, 2U);    // b, !b
    EXPECT_EQ(pruned.stats.states, 1U);  // !b
}

TEST(Solver, FallingEdgeGoalNeedsTheTransitionReading) {
    TinySpec t;  // "b falls infinitely often": b & !b'. The system can toggle b freely.
    t.add(Part::SysGoals, TinySpec::b() & !TinySpec::b(true));
    const auto r = run(t.spec, InitSemantics::All);
    EXPECT_TRUE(r.realizable);
    t.add(Part::SysTrans, Formula::iff(TinySpec::b(true), TinySpec::b()));  // b frozen: it never falls
    EXPECT_FALSE(run(t.spec, InitSemantics::All).realizable);
}

// Found by fuzz_pipeline: a safety that is one atom (no junction node) was evaluated through
// an offset from an empty child array (undefined behaviour that UBSan reports).
TEST(Solver, ASafetyThatIsOneAtomOfTheEnvironmentsNextInput) {
    TinySpec t;  // SYS_TRANS a': the environment's next input is not the robot's to choose.
    t.add(Part::SysTrans, TinySpec::a(true));
    EXPECT_FALSE(run(t.spec, InitSemantics::All).realizable);
    t.add(Part::EnvTrans, TinySpec::a(true));
    EXPECT_TRUE(run(t.spec, InitSemantics::All).realizable);
}

}  // namespace
}  // namespace gr1x
