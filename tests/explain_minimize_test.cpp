// Minimal cores by realizability, checked against brute force: on small random specs every
// subset of the guarantee groups is solved directly (no memo, no oracle), which gives the
// set of all minimal unrealizable subsets. Deletion and QuickXplain must each return one of
// them, --all-cores must return exactly them, and the pipeline's SAT core must be verified
// (or replaced by the realizability fallback) and pass both checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <set>

#include "explain/all_cores.h"
#include "explain/explanation.h"
#include "explain/minimize.h"
#include "solver/arena.h"
#include "spec/load.h"
#include "tests/support/paths.h"
#include "tests/support/random_spec.h"
#include "tests/support/reference_solver.h"

namespace gr1x {
namespace {

using Subset = uint32_t;  // bit g: group g kept

bool realizable_direct(const Gr1Spec& spec, const std::vector<GuaranteeRef>& groups, Subset s) {
    std::vector<bool> keep(groups.size());
    for (size_t g = 0; g < groups.size(); ++g) keep[g] = ((s >> g) & 1U) != 0;
    return solve(restrict_guarantees(spec, groups, keep), SolveOptions{}).realizable;
}

// Every minimal unrealizable subset, by solving all 2^n subsets.
std::set<Subset> brute_force_cores(const Gr1Spec& spec, const std::vector<GuaranteeRef>& groups) {
    const Subset all = (Subset{1} << groups.size()) - 1;
    std::vector<char> unreal(all + 1);
    for (Subset s = 0; s <= all; ++s) unreal[s] = realizable_direct(spec, groups, s) ? 0 : 1;
    std::set<Subset> cores;
    for (Subset s = 0; s <= all; ++s) {
        if (unreal[s] == 0) continue;
        bool minimal = true;
        for (size_t g = 0; g < groups.size(); ++g)
            if (((s >> g) & 1U) != 0 && unreal[s & ~(Subset{1} << g)] != 0) minimal = false;
        if (minimal) cores.insert(s);
    }
    return cores;
}

Subset subset_of(const std::vector<GuaranteeRef>& groups, const std::vector<GuaranteeRef>& core) {
    Subset s = 0;
    for (size_t g = 0; g < groups.size(); ++g)
        if (std::find(core.begin(), core.end(), groups[g]) != core.end()) s |= Subset{1} << g;
    return s;
}

struct Case {
    Gr1Spec spec;
    std::vector<GuaranteeRef> groups;
};

// Unrealizable random specs with 1 to 8 guarantee groups.
std::vector<Case> unrealizable_cases(uint32_t wanted) {
    std::vector<Case> out;
    for (uint64_t seed = 1; out.size() < wanted && seed < 20000; ++seed) {
        test::RandomSpecOptions o;
        o.init = seed % 2 == 0 ? InitSemantics::All : InitSemantics::EnvAllSysExists;
        Gr1Spec spec = test::random_spec(seed, o);
        auto groups = guarantee_groups(spec, spec.init);
        if (groups.empty() || groups.size() > 8) continue;
        if (solve(spec, SolveOptions{}).realizable) continue;
        out.push_back({std::move(spec), std::move(groups)});
    }
    return out;
}

TEST(MinimalCores, DeletionAndQuickXplainReturnMinimalUnrealizableSubsets) {
    const auto cases = unrealizable_cases(150);
    ASSERT_EQ(cases.size(), 150U);
    size_t nonempty = 0, several = 0;
    for (const auto& c : cases) {
        const auto cores = brute_force_cores(c.spec, c.groups);
        nonempty += cores.count(0) == 0 ? 1 : 0;
        several += cores.size() > 1 ? 1 : 0;
        for (const auto method : {MinimizeMethod::Deletion, MinimizeMethod::QuickXplain}) {
            RealizabilityOracle oracle(c.spec, c.groups, SolveOptions{});
            const MinimalCore m = minimize_core(oracle, {}, method);
            EXPECT_TRUE(cores.count(subset_of(c.groups, m.core)))
                << "not a minimal core: " << c.spec.part(Part::SysTrans).size() << " safety conjuncts";
            EXPECT_EQ(m.plain_deletion_checks, c.groups.size() + 1);
        }
    }
    // The sample must exercise the interesting cases, not only empty cores.
    EXPECT_GT(nonempty, 50U);
    EXPECT_GT(several, 3U);
}

// Checks that first solve the game where the robot keeps one reply per move
// (SolveOptions::one_reply_first) still give minimal cores, those of the brute force; many
// of their realizable answers come from that game.
TEST(MinimalCores, ChecksKeepingOneReplyFirstGiveMinimalCores) {
    uint32_t wins = 0;
    SolveOptions one;
    one.one_reply_first = true;
    for (const auto& c : unrealizable_cases(150)) {
        const auto cores = brute_force_cores(c.spec, c.groups);
        for (const auto method : {MinimizeMethod::Deletion, MinimizeMethod::QuickXplain}) {
            RealizabilityOracle oracle(c.spec, c.groups, one);
            const MinimalCore m = minimize_core(oracle, {}, method);
            EXPECT_TRUE(cores.count(subset_of(c.groups, m.core))) << "not a minimal core";
            wins += oracle.one_reply_wins();
        }
    }
    EXPECT_GT(wins, 300U) << "too few checks decided keeping one reply for this test to say much";
}

// Deletion asks nothing about a member known critical (it is in every core): with every
// member of a minimal core set critical, the same core comes back, each member answered by
// the critical groups and no check spent on it.
TEST(MinimalCores, DeletionAsksNoCheckForACriticalMember) {
    size_t answered = 0;
    for (const auto& c : unrealizable_cases(60)) {
        RealizabilityOracle plain(c.spec, c.groups, SolveOptions{});
        const MinimalCore first = minimize_core(plain, {}, MinimizeMethod::Deletion);
        const Subset core = subset_of(c.groups, first.core);
        std::vector<bool> critical(c.groups.size(), false);
        for (size_t g = 0; g < c.groups.size(); ++g) critical[g] = ((core >> g) & 1U) != 0;
        RealizabilityOracle oracle(c.spec, c.groups, SolveOptions{});
        oracle.set_critical(critical);
        const MinimalCore again = minimize_core(oracle, critical, MinimizeMethod::Deletion);
        EXPECT_EQ(subset_of(c.groups, again.core), core);
        const auto members = static_cast<uint32_t>(std::count(critical.begin(), critical.end(), true));
        EXPECT_EQ(oracle.critical_answers(), members);
        EXPECT_LE(oracle.checks(), 2U);  // the whole set's and the seed's, no member's
        answered += members;
    }
    EXPECT_GT(answered, 60U);
}

TEST(MinimalCores, EnumerationFindsExactlyTheMinimalCores) {
    for (const auto& c : unrealizable_cases(120)) {
        const auto expected = brute_force_cores(c.spec, c.groups);
        RealizabilityOracle oracle(c.spec, c.groups, SolveOptions{});
        const CoreEnumeration all = enumerate_cores(oracle, 100);
        EXPECT_TRUE(all.complete);
        std::set<Subset> found;
        for (const auto& core : all.cores) EXPECT_TRUE(found.insert(subset_of(c.groups, core)).second) << "twice";
        EXPECT_EQ(found, expected);
    }
}

TEST(MinimalCores, EnumerationStopsAtTheBoundAndSaysSo) {
    for (const auto& c : unrealizable_cases(120)) {
        const auto expected = brute_force_cores(c.spec, c.groups);
        if (expected.size() < 2) continue;
        RealizabilityOracle oracle(c.spec, c.groups, SolveOptions{});
        const CoreEnumeration one = enumerate_cores(oracle, 1, MinimizeMethod::Deletion);
        ASSERT_EQ(one.cores.size(), 1U);
        EXPECT_FALSE(one.complete);
        EXPECT_TRUE(expected.count(subset_of(c.groups, one.cores[0])));
        return;
    }
    FAIL() << "no random spec with two minimal cores";
}

TEST(MinimalCores, QuickXplainNeedsFewerChecksOnALargeGuaranteeSet) {
    // 1 needed guarantee among 16: deletion checks all 16, QuickXplain about 2 log2(16).
    Gr1Spec spec;
    spec.init = InitSemantics::All;
    spec.variables.push_back(Variable::boolean("x", Player::Env));
    spec.variables.push_back(Variable::boolean("y", Player::Sys));
    const VarRef x{0, false}, y{1, false}, yn{1, true};
    auto add = [&](Part part, Formula f) { spec.part(part).push_back(Conjunct{std::move(f), Provenance{}}); };
    for (int k = 0; k < 15; ++k) add(Part::SysTrans, Formula::disj({Formula::atom(yn), !Formula::atom(yn)}));
    add(Part::SysTrans, !Formula::atom(yn));
    add(Part::SysGoals, Formula::atom(y));
    add(Part::EnvGoals, Formula::atom(x));
    const auto groups = guarantee_groups(spec, spec.init);
    ASSERT_EQ(groups.size(), 17U);
    RealizabilityOracle by_deletion(spec, groups, SolveOptions{});
    RealizabilityOracle by_qx(spec, groups, SolveOptions{});
    const MinimalCore d = minimize_core(by_deletion, {}, MinimizeMethod::Deletion);
    const MinimalCore q = minimize_core(by_qx, {}, MinimizeMethod::QuickXplain);
    const std::vector<GuaranteeRef> expected{{Part::SysTrans, 15}, {Part::SysGoals, 0}};
    EXPECT_EQ(d.core, expected);
    EXPECT_EQ(q.core, expected);
    EXPECT_LT(q.realizability_checks, d.realizability_checks);
}

// Many interchangeable cores: six copies of `always not y` each defeat the goal `y`, among
// six harmless guarantees. The cores are exactly {copy i, the goal}, all six of them.
TEST(MinimalCores, EnumerationFindsEveryInterchangeableCore) {
    Gr1Spec spec;
    spec.init = InitSemantics::All;
    spec.variables.push_back(Variable::boolean("x", Player::Env));
    spec.variables.push_back(Variable::boolean("y", Player::Sys));
    const VarRef yn{1, true};
    auto add = [&](Part part, Formula f) { spec.part(part).push_back(Conjunct{std::move(f), Provenance{}}); };
    for (int k = 0; k < 6; ++k) {
        add(Part::SysTrans, !Formula::atom(yn));
        add(Part::SysTrans, Formula::disj({Formula::atom(yn), !Formula::atom(yn)}));
    }
    add(Part::SysGoals, Formula::atom(VarRef{1, false}));
    const auto groups = guarantee_groups(spec, spec.init);
    ASSERT_EQ(groups.size(), 13U);
    std::set<Subset> expected;
    for (uint32_t k = 0; k < 6; ++k) expected.insert((Subset{1} << (2 * k)) | (Subset{1} << 12));
    for (const auto method : {MinimizeMethod::Deletion, MinimizeMethod::QuickXplain}) {
        RealizabilityOracle oracle(spec, groups, SolveOptions{});
        const CoreEnumeration all = enumerate_cores(oracle, 50, method);
        EXPECT_TRUE(all.complete);
        std::set<Subset> found;
        for (const auto& core : all.cores) found.insert(subset_of(groups, core));
        EXPECT_EQ(found, expected);
        EXPECT_EQ(all.cores.size(), 6U);
    }
}

// Deletion whose checks reach the oracle's check cap keeps those members and counts them:
// with a cap of one state most checks are undecided, and the result stays unrealizable.
// Without the cap the result is a minimal core. The run's own --max-states below the cap
// makes such checks undecided as well; only its deadline stops the deletion.
TEST(MinimalCores, ChecksBeyondTheirCapKeepTheirMembersAndSaySo) {
    size_t undecided_cases = 0;
    size_t undecided_by_run_limit = 0;
    size_t stopped = 0;
    for (const auto& c : unrealizable_cases(40)) {
        const auto cores = brute_force_cores(c.spec, c.groups);
        RealizabilityOracle capped(c.spec, c.groups, SolveOptions{});
        capped.set_check_cap({1, uint64_t{1} << 40});
        const MinimalCore m = minimize_core(capped, {});
        EXPECT_LE(m.undecided, m.core.size());
        EXPECT_FALSE(realizable_direct(c.spec, c.groups, subset_of(c.groups, m.core)));
        undecided_cases += m.undecided > 0 ? 1 : 0;
        RealizabilityOracle free(c.spec, c.groups, SolveOptions{});
        const MinimalCore f = minimize_core(free, {});
        EXPECT_EQ(f.undecided, 0U);
        EXPECT_TRUE(cores.count(subset_of(c.groups, f.core)));
        SolveOptions small;  // the run's own limit below the cap: the checks are undecided
        small.max_states = 1;
        RealizabilityOracle limited(c.spec, c.groups, small);
        limited.set_check_cap({1000, uint64_t{1} << 40});
        limited.record(std::vector<bool>(c.groups.size(), true), false);
        const MinimalCore l = minimize_core(limited, {});
        EXPECT_FALSE(realizable_direct(c.spec, c.groups, subset_of(c.groups, l.core)));
        undecided_by_run_limit += l.undecided > 0 ? 1 : 0;
        SolveOptions late;  // a deadline already passed stops the deletion
        late.deadline = Deadline::after(0);
        RealizabilityOracle timed(c.spec, c.groups, late);
        timed.set_check_cap({1000, uint64_t{1} << 40});
        timed.record(std::vector<bool>(c.groups.size(), true), false);
        bool threw = false;
        try {
            (void)minimize_core(timed, {});
        } catch (const OwnCapReached&) {
            ADD_FAILURE() << "the run's deadline was taken for the check's cap";
        } catch (const ResourceLimit&) {
            threw = true;
        }
        stopped += threw ? 1 : 0;
    }
    EXPECT_GT(undecided_cases, 20U);
    EXPECT_GT(undecided_by_run_limit, 20U);
    EXPECT_GT(stopped, 20U);
}

// The pipeline on random unrealizable specs: the SAT core is verified (or the pipeline fell
// back to realizability and says so), and the core and the minimal core pass both checks
// done here directly: unrealizable, each one-removed subset realizable.
TEST(MinimalCores, PipelineCoresOnRandomSpecsPassBothChecks) {
    size_t by_sat = 0;
    for (const auto& c : unrealizable_cases(80)) {
        ExplainOptions o;
        o.minimize = true;
        const Explanation e = explain(c.spec, o);
        ASSERT_TRUE(e.explained);
        EXPECT_TRUE(e.verified);
        by_sat += e.method != "realizability" ? 1 : 0;
        const auto cores = brute_force_cores(c.spec, c.groups);
        ASSERT_TRUE(e.minimal.has_value());
        EXPECT_TRUE(cores.count(subset_of(c.groups, e.minimal->core))) << e.method;
        // The reported core: its groups (with every SysInit group, kept as context) are
        // unrealizable, so it contains a minimal core.
        Subset reported = 0;
        for (size_t g = 0; g < c.groups.size(); ++g) {
            const GuaranteeRef r = c.groups[g];
            const auto& list = r.part == Part::SysGoals ? e.core.goals : e.core.safety;
            if (r.part == Part::SysInit || std::find(list.begin(), list.end(), r.index) != list.end())
                reported |= Subset{1} << g;
        }
        EXPECT_FALSE(realizable_direct(c.spec, c.groups, reported)) << e.method;
    }
    EXPECT_GT(by_sat, 20U);  // the SAT route, not only the fallback, is exercised
}

// The closure solves on the arena without the variables no formula reads currently (but
// the inputs a system initial condition reads); with every_variable on the whole one. Both
// give verified cores whose minimal cores are among the brute force's, and the projection
// is exercised.
TEST(MinimalCores, TheArenaWithoutUnreadVariablesGivesMinimalCoresToo) {
    size_t projected = 0;
    size_t by_sat[2] = {0, 0};  // explained by the SAT route, without and with every variable
    for (const auto& c : unrealizable_cases(80)) {
        const auto cores = brute_force_cores(c.spec, c.groups);
        const std::vector<uint32_t> droppable = unread_but_initial_inputs(c.spec);
        for (const bool every : {false, true}) {
            ExplainOptions o;
            o.minimize = true;
            o.every_variable = every;
            const Explanation e = explain(c.spec, o);
            ASSERT_TRUE(e.explained);
            EXPECT_TRUE(e.verified) << "every_variable " << every;
            ASSERT_TRUE(e.minimal.has_value());
            EXPECT_TRUE(cores.count(subset_of(c.groups, e.minimal->core))) << e.method << " every_variable " << every;
            by_sat[every ? 1 : 0] += e.method != "realizability" ? 1 : 0;
            if (!e.result.counterstrategy) continue;
            const auto& dropped = e.result.counterstrategy->dropped_vars;
            if (every) {
                EXPECT_TRUE(dropped.empty());
            }
            EXPECT_TRUE(std::includes(droppable.begin(), droppable.end(), dropped.begin(), dropped.end()));
            projected += !every && !dropped.empty() ? 1 : 0;
        }
    }
    EXPECT_GT(projected, 10U);
    // The quotient's closure verifies as often (a reply that differs only in a dropped
    // variable leads to the same state, not to an escape).
    EXPECT_GE(by_sat[0], by_sat[1]);
    std::cout << by_sat[0] << " and " << by_sat[1] << " of 80 by the SAT route, " << projected << " projected\n";
}

// The groups of a CoreSet: its safeties, goals and (under env-all-sys-exists) initial lines.
std::vector<bool> groups_of(const std::vector<GuaranteeRef>& groups, const CoreSet& core) {
    std::vector<bool> keep(groups.size(), false);
    for (size_t g = 0; g < groups.size(); ++g) {
        const auto& list = groups[g].part == Part::SysGoals  ? core.goals
                           : groups[g].part == Part::SysInit ? core.init
                                                             : core.safety;
        keep[g] = std::find(list.begin(), list.end(), groups[g].index) != list.end();
    }
    return keep;
}

bool reference_realizable(const Gr1Spec& spec, const std::vector<GuaranteeRef>& groups, const std::vector<bool>& keep) {
    return test::reference_solve(restrict_guarantees(spec, groups, keep)).realizable(spec.init);
}

// `keep` is unrealizable for the reference solver and, when `minimal`, needs every member.
void expect_core_for_reference(const Gr1Spec& spec, const std::vector<GuaranteeRef>& groups, std::vector<bool> keep,
                               bool minimal, const std::string& what) {
    EXPECT_FALSE(reference_realizable(spec, groups, keep)) << what;
    for (size_t g = 0; g < keep.size() && minimal; ++g) {
        if (!keep[g]) continue;
        keep[g] = false;
        EXPECT_TRUE(reference_realizable(spec, groups, keep)) << what << ": group " << g << " not needed";
        keep[g] = true;
    }
}

// fn(name, spec, groups) for each spec of the shared oracle corpus under both semantics
// (spec.init set) that has guarantee groups and that the reference solver finds unrealizable.
template <class Fn>
void for_each_unrealizable_oracle_spec(Fn&& fn) {
    for (int k = 0; k < 300; ++k) {
        char name[32];
        std::snprintf(name, sizeof name, "random_%04d.structuredslugs", k);
        const Gr1Spec base = load_spec(test::shared_path(std::string("oracle/random/") + name));
        for (const InitSemantics init : {InitSemantics::All, InitSemantics::EnvAllSysExists}) {
            Gr1Spec spec = base;
            spec.init = init;
            const auto groups = guarantee_groups(spec, init);
            if (!groups.empty() && !test::reference_solve(spec).realizable(init))
                fn(std::string(name) + " " + std::string(init_semantics_name(init)), spec, groups);
        }
    }
}

// Under both semantics, the reported core with the context it names (every initial line
// under `all`, the core's own under env-all-sys-exists) is unrealizable for the brute-force
// reference solver, and removing any one of its lines, initial lines included under
// env-all-sys-exists, makes it realizable.
TEST(MinimalCores, ReportedCoresAreMinimalForTheReferenceSolverUnderBothSemantics) {
    size_t with_init = 0;
    size_t per_semantics[2] = {0, 0};
    for (const auto& c : unrealizable_cases(80)) {
        ExplainOptions o;
        o.minimize = true;
        const Explanation e = explain(c.spec, o);
        ASSERT_TRUE(e.explained);
        ++per_semantics[c.spec.init == InitSemantics::All ? 0 : 1];
        if (c.spec.init == InitSemantics::All) {
            EXPECT_TRUE(e.core.init.empty());
        }
        with_init += e.core.init.empty() ? 0 : 1;
        std::vector<bool> keep = groups_of(c.groups, e.core);
        EXPECT_FALSE(reference_realizable(c.spec, c.groups, keep)) << e.method;
        for (size_t g = 0; g < keep.size(); ++g) {
            if (!keep[g]) continue;
            keep[g] = false;
            EXPECT_TRUE(reference_realizable(c.spec, c.groups, keep)) << e.method << ": group " << g << " not needed";
            keep[g] = true;
        }
    }
    EXPECT_GT(per_semantics[0], 20U);
    EXPECT_GT(per_semantics[1], 20U);
    EXPECT_GT(with_init, 0U);  // some core needs a system initial line under env-all-sys-exists
}

// The same on many more specs, and under the other semantics of each (the shortcuts that
// spare checks: critical guarantees, the closure checked at its nodes and shrunk modulo
// unread variables, must not lose a line the core needs): 1,600 explanations.
TEST(MinimalCores, ReportedCoresStayMinimalOnManyRandomSpecs) {
    size_t explained = 0;
    for (const auto& base : unrealizable_cases(800)) {
        for (const InitSemantics init : {InitSemantics::All, InitSemantics::EnvAllSysExists}) {
            Gr1Spec spec = base.spec;
            spec.init = init;
            const auto groups = guarantee_groups(spec, init);
            if (groups.empty() || test::reference_solve(spec).realizable(init)) continue;
            const Explanation e = explain(spec, ExplainOptions{});
            ASSERT_TRUE(e.explained);
            ++explained;
            std::vector<bool> keep = groups_of(groups, e.core);
            EXPECT_FALSE(reference_realizable(spec, groups, keep)) << e.method << " " << init_semantics_name(init);
            for (size_t g = 0; g < keep.size(); ++g) {
                if (!keep[g]) continue;
                keep[g] = false;
                EXPECT_TRUE(reference_realizable(spec, groups, keep))
                    << e.method << " " << init_semantics_name(init) << ": group " << g << " not needed";
                keep[g] = true;
            }
        }
    }
    EXPECT_GT(explained, 1200U);
}

// The shared oracle corpus (300 specs, slugs' verdicts), under both semantics: the reported
// core with the context it names, and the minimal core, are unrealizable for the reference
// solver and each one-removed subset realizable. Its specs read some inputs only in their
// initial conditions and primed, which the explanation's arena must keep (a placeholder
// there is not a real input).
TEST(MinimalCores, OracleCorpusCoresAreMinimalForTheReferenceSolver) {
    GR1X_REQUIRE_SHARED();
    size_t explained = 0;
    for_each_unrealizable_oracle_spec([&](const std::string& name, const Gr1Spec& spec, const auto& groups) {
        ExplainOptions o;
        o.minimize = true;
        const Explanation e = explain(spec, o);
        ASSERT_TRUE(e.explained) << name;
        ++explained;
        const std::string what = name + " " + e.method;
        expect_core_for_reference(spec, groups, groups_of(groups, e.core), true, what + " (core)");
        ASSERT_TRUE(e.minimal.has_value()) << what;
        std::vector<bool> keep(groups.size(), false);
        for (size_t g = 0; g < groups.size(); ++g)
            keep[g] = std::find(e.minimal->core.begin(), e.minimal->core.end(), groups[g]) != e.minimal->core.end();
        expect_core_for_reference(spec, groups, keep, true, what + " (minimal core)");
    });
    EXPECT_GT(explained, 300U);
}

// At a --max-states below the reachable states, or growing its arenas from one state,
// explain decides on the part built and explains from the part's counterstrategy (it stays
// among the states expanded): every core it gives is unrealizable for the reference
// solver, and minimal when it says so. The realizability checks share the limit, so some
// give up (their lines kept); growing without a limit, none does.
TEST(MinimalCores, ExplanationsFromAPartOfTheArenaAreCoresForTheReferenceSolver) {
    GR1X_REQUIRE_SHARED();
    size_t on_part = 0;
    size_t minimal = 0;
    for_each_unrealizable_oracle_spec([&](const std::string& name, const Gr1Spec& spec, const auto& groups) {
        const uint64_t r = test::reference_solve(spec).counts.reachable;
        if (r < 4) return;
        // Three state limits, and growing from 1 state (4, 16, ...) without a limit.
        for (const uint64_t cap : {r / 2, r * 3 / 4, r - 1, uint64_t{0}}) {
            ExplainOptions o;
            if (cap > 0) o.solve.max_states = cap;
            o.grow_from_states = cap > 0 ? 0 : 1;
            Explanation e;
            try {
                e = explain(spec, o);
            } catch (const ResourceLimit&) {
                continue;  // the part did not decide
            }
            const std::string what = name + " at " + std::to_string(cap) + " states, " + e.method;
            ASSERT_FALSE(e.result.realizable) << what;
            EXPECT_TRUE(cap > 0 || (e.explained && e.core_minimal)) << what << ": growing has no limit";
            if (!e.result.stats.decided_on_part || !e.explained || !e.verified) continue;
            ++on_part;
            minimal += e.core_minimal ? 1 : 0;
            expect_core_for_reference(spec, groups, groups_of(groups, e.core), e.core_minimal, what);
        }
    });
    std::cout << on_part << " explained on a part of the arena, " << minimal << " of them shown minimal\n";
    EXPECT_GT(on_part, 30U);
    EXPECT_GT(minimal, 25U);
}

// Explanations from a counterstrategy without the replies into lost states (the default
// when the spec has current-state guarantees: Counterstrategy::omits_lost_replies): the SAT
// core is found and verified without falling back, and the minimal core passes both checks
// of the reference solver, on random specs where the pruning applies, under both semantics.
TEST(MinimalCores, CoresWithoutLostRepliesAreMinimalForTheReferenceSolver) {
    size_t cases = 0;
    size_t per_semantics[2] = {0, 0};
    for (uint64_t seed = 300'000; cases < 60 && seed < 320'000; ++seed) {
        test::RandomSpecOptions opt;
        opt.init = seed % 2 == 0 ? InitSemantics::All : InitSemantics::EnvAllSysExists;
        opt.transition_goals = seed % 3 == 0;
        const Gr1Spec spec = test::random_spec(seed, opt);
        const auto groups = guarantee_groups(spec, spec.init);
        if (groups.empty()) continue;
        ExplainOptions o;
        o.minimize = true;
        const Explanation e = explain(spec, o);
        if (e.result.realizable || !e.result.counterstrategy || !e.result.counterstrategy->omits_lost_replies) continue;
        ++cases;
        ++per_semantics[spec.init == InitSemantics::All ? 0 : 1];
        ASSERT_TRUE(e.explained) << "seed " << seed;
        EXPECT_TRUE(e.verified) << "seed " << seed;
        EXPECT_NE(e.method, "realizability") << "seed " << seed << ": fell back";
        for (const auto& note : e.notes) EXPECT_EQ(note.find("internal inconsistency"), std::string::npos) << note;
        ASSERT_TRUE(e.minimal.has_value());
        std::vector<bool> keep(groups.size(), false);
        for (size_t g = 0; g < groups.size(); ++g)
            keep[g] = std::find(e.minimal->core.begin(), e.minimal->core.end(), groups[g]) != e.minimal->core.end();
        EXPECT_FALSE(reference_realizable(spec, groups, keep)) << "seed " << seed;
        for (size_t g = 0; g < keep.size(); ++g) {
            if (!keep[g]) continue;
            keep[g] = false;
            EXPECT_TRUE(reference_realizable(spec, groups, keep))
                << "seed " << seed << ": group " << g << " not needed";
            keep[g] = true;
        }
    }
    EXPECT_EQ(cases, 60U) << "too few random specs where the counterstrategy omits lost replies";
    EXPECT_GT(per_semantics[0], 10U);
    EXPECT_GT(per_semantics[1], 10U);
}

}  // namespace
}  // namespace gr1x
