// gr1x::solve against the brute-force reference solver on random specs (verdict and the
// five counts, under both initial-condition semantics), with every controller and
// counterstrategy model-checked by solver/verify.h; and both solvers against slugs'
// verdicts on the shared oracle corpus.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "solver/diagnosis.h"
#include "solver/solve.h"
#include "solver/verify.h"
#include "spec/load.h"
#include "tests/support/paths.h"
#include "tests/support/random_spec.h"
#include "tests/support/reference_solver.h"

namespace gr1x::test {
namespace {

constexpr size_t kShownFailures = 8;

// The spec as text, so that a failing seed can be read without rerunning.
std::string spec_text(const Gr1Spec& spec) {
    std::ostringstream s;
    s << "  variables:";
    for (const Variable& v : spec.variables)
        s << ' ' << (v.player == Player::Env ? "env " : "sys ") << v.name
          << (v.type == VarType::Boolean ? "" : ":" + std::to_string(v.lo) + ".." + std::to_string(v.hi));
    s << '\n';
    for (Part p : kAllParts)
        for (const Conjunct& c : spec.part(p))
            s << "  " << part_name(p) << ": " << to_string(c.formula, spec.variables) << '\n';
    return s.str();
}

std::string counts_text(const SolveCounts& c) {
    std::ostringstream s;
    s << "reachable " << c.reachable << ", W " << c.winning << ", W&th_e " << c.winning_env_init << ", W&th_s "
      << c.winning_sys_init << ", W&th_e&th_s " << c.winning_both << (c.exact ? "" : " (not exact)");
    return s.str();
}

bool same_counts(const SolveCounts& a, const SolveCounts& b) {
    return a.reachable == b.reachable && a.winning == b.winning && a.winning_env_init == b.winning_env_init &&
           a.winning_sys_init == b.winning_sys_init && a.winning_both == b.winning_both && a.exact == b.exact;
}

// The default path (early exit, no machines) must give the same verdict, and the same
// counts whenever it says they are exact.
std::string early_exit_disagreement(const Gr1Spec& spec, const ReferenceResult& ref, InitSemantics init) {
    SolveOptions options;
    options.init = init;
    SolveResult r;
    try {
        r = solve(spec, options);
    } catch (const std::exception& e) {
        return std::string("solve() with early exit threw: ") + e.what();
    }
    if (r.realizable != ref.realizable(init))
        return std::string("with early exit, verdict ") + (r.realizable ? "realizable" : "unrealizable");
    if (r.counts.exact && !same_counts(r.counts, ref.counts))
        return "with early exit, counts said to be exact: " + counts_text(r.counts) +
               "; reference: " + counts_text(ref.counts);
    return {};
}

// What is wrong with solve()'s answer, or "" when it agrees with the reference and its
// machine passes the checker.
std::string disagreement(const Gr1Spec& spec, const ReferenceResult& ref, InitSemantics init) {
    SolveOptions options;
    options.init = init;
    options.strategy = true;
    options.counterstrategy = true;
    options.exact_counts = true;
    SolveResult r;
    try {
        r = solve(spec, options);
    } catch (const std::exception& e) {
        return std::string("solve() threw: ") + e.what();
    }
    const bool expected = ref.realizable(init);
    if (r.realizable != expected)
        return std::string("verdict ") + (r.realizable ? "realizable" : "unrealizable") + ", reference says " +
               (expected ? "realizable" : "unrealizable");
    if (!same_counts(r.counts, ref.counts))
        return "counts: " + counts_text(r.counts) + "; reference: " + counts_text(ref.counts);
    if (r.env_init_satisfiable != ref.env_init_satisfiable || r.init_satisfiable != ref.init_satisfiable ||
        r.env_without_sys_init != ref.env_without_sys_init)
        return "initial-condition facts (env_init_satisfiable, init_satisfiable, env_without_sys_init) differ from "
               "the reference";
    if (const std::string early = early_exit_disagreement(spec, ref, init); !early.empty()) return early;
    if (expected) {
        if (!r.strategy) return "realizable but no strategy";
        const VerifyResult v = verify_strategy(spec, *r.strategy, init);
        if (!v.ok) return "strategy rejected: " + v.reason;
    } else {
        if (!r.counterstrategy) return "unrealizable but no counterstrategy";
        const VerifyResult v = verify_counterstrategy(spec, *r.counterstrategy, init);
        if (!v.ok) return "counterstrategy rejected: " + v.reason;
    }
    return {};
}

// Runs `count` seeds from `first`, each under both semantics; reports the first failures.
void run_random(uint64_t first, uint64_t count, bool transition_goals) {
    size_t failures = 0;
    for (uint64_t seed = first; seed < first + count; ++seed) {
        RandomSpecOptions opt;
        opt.transition_goals = transition_goals;
        const Gr1Spec spec = random_spec(seed, opt);
        const ReferenceResult ref = reference_solve(spec);
        for (InitSemantics init : {InitSemantics::EnvAllSysExists, InitSemantics::All}) {
            const std::string what = disagreement(spec, ref, init);
            if (what.empty()) continue;
            if (++failures <= kShownFailures)
                ADD_FAILURE() << "random_spec(seed " << seed << ", transition_goals " << transition_goals << "), init "
                              << init_semantics_name(init) << ": " << what << '\n'
                              << spec_text(spec);
        }
    }
    EXPECT_EQ(failures, 0U) << failures << " disagreements over " << 2 * count << " (spec, semantics) pairs";
}

TEST(DifferentialRandom, StateGoals) { run_random(100'000, 1500, false); }
TEST(DifferentialRandom, TransitionGoals) { run_random(200'000, 1500, true); }

// What differs between the verdict and diagnosis of solve() with and without
// SolveOptions::prune_lost_states, or with the reference's verdict; "" when nothing.
std::string pruning_disagreement(const Gr1Spec& spec, const ReferenceResult& ref, InitSemantics init, bool& applied) {
    SolveOptions options;
    options.init = init;
    options.diagnose = true;
    const SolveResult pruned = solve(spec, options);
    options.prune_lost_states = false;
    const SolveResult full = solve(spec, options);
    applied = pruned.stats.lost_states_pruned;
    if (full.stats.lost_states_pruned) return "pruned although prune_lost_states is off";
    if (pruned.realizable != ref.realizable(init)) return "pruned verdict differs from the reference";
    if (pruned.env_init_satisfiable != full.env_init_satisfiable || pruned.init_satisfiable != full.init_satisfiable ||
        pruned.env_without_sys_init != full.env_without_sys_init)
        return "initial-condition facts differ";
    const Diagnosis& a = *pruned.diagnosis;
    const Diagnosis& b = *full.diagnosis;
    if (a.vacuous != b.vacuous || a.unsatisfiable != b.unsatisfiable || a.failure != b.failure ||
        a.culprit_goal != b.culprit_goal || a.summary != b.summary || a.findings != b.findings)
        return "diagnosis differs: " + a.summary + " / " + b.summary;
    if (!a.unreachable_goals.empty() && a.unreachable_goals != b.unreachable_goals) return "unreachable goals differ";
    return {};
}

// A check of one random spec under one semantics: what differs ("" when nothing), and
// whether the option under test applied.
using Disagreement = std::string (*)(const Gr1Spec&, const ReferenceResult&, InitSemantics, bool&);

// `disagreement` over 1,500 random specs from `first_seed`, under both semantics: none may
// differ, and the option must apply more than `min_applied` times.
void expect_agreement(uint64_t first_seed, Disagreement disagreement, size_t min_applied) {
    size_t failures = 0;
    size_t applied = 0;
    for (uint64_t seed = first_seed; seed < first_seed + 1'500; ++seed) {
        RandomSpecOptions opt;
        opt.transition_goals = seed % 2 == 0;
        const Gr1Spec spec = random_spec(seed, opt);
        const ReferenceResult ref = reference_solve(spec);
        for (InitSemantics init : {InitSemantics::EnvAllSysExists, InitSemantics::All}) {
            bool on = false;
            const std::string what = disagreement(spec, ref, init, on);
            applied += on ? 1 : 0;
            if (!what.empty() && ++failures <= kShownFailures)
                ADD_FAILURE() << "seed " << seed << ", init " << init_semantics_name(init) << ": " << what << '\n'
                              << spec_text(spec);
        }
    }
    EXPECT_EQ(failures, 0U);
    EXPECT_GT(applied, min_applied) << "the option applied too rarely for this test to say much";
}

// Leaving out the replies into lost states keeps the verdict (the reference's) and the
// diagnosis (without the pruning's), on specs where it applies.
TEST(DifferentialRandom, LostStatePruningKeepsVerdictAndDiagnosis) {
    expect_agreement(300'000, pruning_disagreement, 150);
}

// Seed 330308 with transition goals, under env-all-sys-exists: a move with a reply into a
// state where the environment is stuck once kept that reply alone, which cut the paths
// both players take together, and the pruned solve called the spec unsatisfiable.
TEST(DifferentialRandom, PruningKeepsThePathsBothPlayersTakeTogether) {
    RandomSpecOptions opt;
    opt.transition_goals = true;
    const Gr1Spec spec = random_spec(330'308, opt);
    bool applied = false;
    EXPECT_EQ(pruning_disagreement(spec, reference_solve(spec), InitSemantics::EnvAllSysExists, applied), "");
    EXPECT_TRUE(applied);
}

// The spec with a variable of a hundred million values held at 0 by its owner (env for odd
// seeds): the same game, but a state space too large for the array of states, so the
// arena interns its states by hash.
Gr1Spec with_wide_fixed_variable(const Gr1Spec& spec, bool env) {
    Gr1Spec wide = spec;
    const Player p = env ? Player::Env : Player::Sys;
    const uint32_t w = wide.add_variable(Variable::integer("wide", p, 0, 100'000'000));
    const Formula now = Formula::equals(VarRef{w, false}, 0);
    const Formula next = Formula::equals(VarRef{w, true}, 0);
    wide.part(env ? Part::EnvInit : Part::SysInit).push_back(Conjunct{now, {}});
    wide.part(env ? Part::EnvTrans : Part::SysTrans).push_back(Conjunct{Formula::implies(now, next), {}});
    return wide;
}

// What differs between solve() on the spec with a wide fixed variable and the reference on
// the spec itself (the verdict, and the exact counts: the same states reached and won); ""
// when nothing. (The machine checker enumerates the wide domain, so it is not run here.)
std::string hashed_disagreement(const Gr1Spec& spec, const ReferenceResult& ref, InitSemantics init, bool& applied) {
    const Gr1Spec wide = with_wide_fixed_variable(spec, ref.counts.reachable % 2 == 1);
    SolveOptions options;
    options.init = init;
    options.exact_counts = true;
    const SolveResult r = solve(wide, options);
    applied = true;
    if (r.realizable != ref.realizable(init)) return "verdict differs from the reference";
    if (!same_counts(r.counts, ref.counts))
        return "counts: " + counts_text(r.counts) + "; reference: " + counts_text(ref.counts);
    SolveOptions verdict;
    verdict.init = init;
    if (solve(wide, verdict).realizable != r.realizable) return "the verdict-only solve differs";
    return {};
}

// States interned by hash (a domain product beyond the array) give the same game.
TEST(DifferentialRandom, StatesInternedByHashGiveTheSameGame) { expect_agreement(320'000, hashed_disagreement, 0); }

// What differs between solve() stopping at a forced deadlock and solve() building the
// whole arena, or with the reference's verdict; "" when nothing. `stopped`: the build
// stopped early.
std::string early_stop_disagreement(const Gr1Spec& spec, const ReferenceResult& ref, InitSemantics init,
                                    bool& stopped) {
    SolveOptions options;
    options.init = init;
    options.diagnose = true;
    options.stop_at_forced_deadlock = true;
    const SolveResult early = solve(spec, options);
    options.stop_at_forced_deadlock = false;
    const SolveResult whole = solve(spec, options);
    stopped = early.stats.expanded_states < early.stats.states;
    if (whole.stats.expanded_states != whole.stats.states) return "stopped although the option is off";
    if (early.realizable != ref.realizable(init)) return "verdict differs from the reference";
    if (stopped && early.diagnosis->failure != Failure::Deadlock) return "stopped early but not at a deadlock";
    const Diagnosis& a = *early.diagnosis;
    const Diagnosis& b = *whole.diagnosis;
    if (a.vacuous != b.vacuous || a.unsatisfiable != b.unsatisfiable || a.failure != b.failure)
        return "diagnosis differs: " + a.summary + " / " + b.summary;
    return {};
}

// Stopping the arena at a deadlock the environment forces keeps the verdict (the
// reference's) and the kind of failure (the whole arena's).
TEST(DifferentialRandom, StopAtForcedDeadlockKeepsVerdictAndKind) {
    expect_agreement(310'000, early_stop_disagreement, 100);
}

// What differs between solve() deciding on parts of the arena and the whole arena's answer
// (the verdict the reference's, the diagnosis the whole solve's); "" when nothing. Two ways
// to a part: growing from one state (1, 4, 16, ... states), and the state limit at half
// the reachable states; and the counterstrategy of a part, model-checked. `decided`: some
// part decided.
std::string partial_disagreement(const Gr1Spec& spec, const ReferenceResult& ref, InitSemantics init, bool& decided) {
    SolveOptions options;
    options.init = init;
    options.diagnose = true;
    const SolveResult whole = solve(spec, options);
    if (whole.stats.arena_builds != 1 || whole.stats.expanded_states != whole.stats.states)
        return "the whole solve stopped on a part";
    // A part's diagnosis is compared with the whole arena's under the same options.
    const auto differs = [&](const SolveResult& r, const std::string& how,
                             const SolveResult& same = SolveResult{}) -> std::string {
        if (r.realizable != ref.realizable(init)) return how + ": verdict differs from the reference";
        if (!r.diagnosis) return {};
        const Diagnosis& a = *r.diagnosis;
        const Diagnosis& b = same.diagnosis ? *same.diagnosis : *whole.diagnosis;
        decided = decided || r.stats.expanded_states < r.stats.states;
        if (a.vacuity_unknown) return r.realizable && !a.vacuous ? "" : how + ": vacuity unknown but said";
        if (a.vacuous != b.vacuous || a.unsatisfiable != b.unsatisfiable || a.failure != b.failure ||
            a.culprit_goal != b.culprit_goal || a.summary != b.summary || a.findings != b.findings)
            return how + ": diagnosis differs: " + a.summary + " / " + b.summary;
        return {};
    };
    options.grow_from_states = 1;
    if (auto what = differs(solve(spec, options), "growing from 1 state"); !what.empty()) return what;
    options.diagnose = false;  // the verdict alone: no diagnosis to agree on
    if (auto what = differs(solve(spec, options), "the verdict alone"); !what.empty()) return what;
    options.diagnose = true;
    // The counterstrategy of a part (as explain takes it) must pass the model checker.
    SolveOptions cs = options;
    cs.counterstrategy = true;
    cs.counterstrategy_on_part = true;
    const SolveResult c = solve(spec, cs);
    cs.grow_from_states = 0;
    if (auto what = differs(c, "a counterstrategy on a part", solve(spec, cs)); !what.empty()) return what;
    if (!c.realizable && !verify_counterstrategy(spec, *c.counterstrategy, init).ok)
        return "the counterstrategy of a part fails the checker";
    options.grow_from_states = 0;
    options.max_states = std::max<uint64_t>(ref.counts.reachable / 2, 1);
    try {
        const SolveResult r = solve(spec, options);
        if (r.stats.states > options.max_states && r.stats.expanded_states == r.stats.states)
            return "beyond the state limit with every state expanded";
        return differs(r, "at the state limit");
    } catch (const ResourceLimit&) {
        return {};  // the part did not decide
    }
}

// A part of the arena decides only what the whole arena says: the verdict (the
// reference's) and the diagnosis (the whole solve's), on specs where a part decides.
TEST(DifferentialRandom, APartOfTheArenaDecidesOnlyWhatTheWholeSays) {
    expect_agreement(330'000, partial_disagreement, 20);
}

// What differs between solve() with SolveOptions::one_reply_first and the reference; ""
// when nothing. Decided with one reply, the spec must be realizable, said so with its
// vacuity unknown; otherwise the usual solve's answer follows. Also with the state limit
// at half the reachable states (the states not expanded then count as lost). `decided`:
// some solve was decided with one reply.
std::string one_reply_disagreement(const Gr1Spec& spec, const ReferenceResult& ref, InitSemantics init, bool& decided) {
    SolveOptions options;
    options.init = init;
    options.diagnose = true;
    options.one_reply_first = true;
    for (const uint64_t cap : {uint64_t{0}, std::max<uint64_t>(ref.counts.reachable / 2, 1)}) {
        if (cap > 0) options.max_states = cap;
        const std::string how = cap > 0 ? "at the state limit: " : "";
        try {
            const SolveResult r = solve(spec, options);
            if (r.realizable != ref.realizable(init)) return how + "verdict differs from the reference";
            if (!r.stats.decided_with_one_reply) continue;
            decided = true;
            if (!r.diagnosis->vacuity_unknown || r.diagnosis->vacuous) return how + "vacuity said";
        } catch (const ResourceLimit&) {
            if (cap == 0) return "a limit without a state limit";
        }
    }
    return {};
}

// A win of the robot keeping one reply per move is a win of the whole game.
TEST(DifferentialRandom, OneReplyWinsOnlyWhereTheWholeGameIsWon) {
    expect_agreement(340'000, one_reply_disagreement, 500);
}

// docs/SLUGS.md 2.4's edge-case table, through solve().
TEST(DifferentialEdgeCases, SlugsTable) {
    const auto ab = [] {
        Gr1Spec s;
        s.add_variable(Variable::boolean("a", Player::Env));
        s.add_variable(Variable::boolean("b", Player::Sys));
        return s;
    };
    const auto add = [](Gr1Spec& s, Part p, Formula f) {
        Provenance prov;
        prov.part = p;
        s.part(p).push_back(Conjunct{std::move(f), prov});
    };
    const Formula a = Formula::atom({0, false});
    const Formula b = Formula::atom({1, false});
    const Formula no = Formula::constant(false);
    struct Row {
        std::string name;
        Gr1Spec spec;
        bool standard, robotics;
    };
    std::vector<Row> rows;
    rows.push_back({"ENV_TRANS 0, SYS_TRANS 0", ab(), true, true});
    add(rows.back().spec, Part::EnvTrans, no), add(rows.back().spec, Part::SysTrans, no);
    rows.push_back({"ENV_INIT 0", ab(), true, true});
    add(rows.back().spec, Part::EnvInit, no);
    rows.push_back({"SYS_TRANS 0", ab(), false, false});
    add(rows.back().spec, Part::SysTrans, no);
    rows.push_back({"SYS_INIT 0", ab(), false, true});
    add(rows.back().spec, Part::SysInit, no);
    rows.push_back({"SYS_INIT !b, SYS_TRANS a -> b", ab(), false, false});
    add(rows.back().spec, Part::SysInit, !b), add(rows.back().spec, Part::SysTrans, Formula::implies(a, b));
    for (const Row& row : rows) {
        const ReferenceResult ref = reference_solve(row.spec);
        ASSERT_EQ(ref.realizable_standard, row.standard) << row.name;
        ASSERT_EQ(ref.realizable_robotics, row.robotics) << row.name;
        for (InitSemantics init : {InitSemantics::EnvAllSysExists, InitSemantics::All}) {
            const std::string what = disagreement(row.spec, ref, init);
            EXPECT_TRUE(what.empty()) << row.name << ", init " << init_semantics_name(init) << ": " << what;
        }
    }
}

// ---------------------------------------------------------------------------------------
// The shared oracle corpus: slugs' verdicts (standard = env-all-sys-exists, robotics = all).

struct OracleRow {
    std::string file;
    bool standard = false;
    bool robotics = false;
};

std::vector<OracleRow> oracle_rows() {
    std::vector<OracleRow> rows;
    std::ifstream in(shared_path("oracle/random/VERDICTS.csv"));
    std::string line;
    std::getline(in, line);  // header: file,standard,robotics
    while (std::getline(in, line)) {
        std::istringstream s(line);
        OracleRow row;
        std::string standard, robotics;
        if (!std::getline(s, row.file, ',') || !std::getline(s, standard, ',') || !std::getline(s, robotics)) continue;
        row.standard = standard.rfind("realizable", 0) == 0;
        row.robotics = robotics.rfind("realizable", 0) == 0;
        rows.push_back(row);
    }
    return rows;
}

// Loads each corpus file and hands it to check(spec, row); returns the failures' text.
template <class Check>
void over_oracle(Check&& check) {
    const auto rows = oracle_rows();
    ASSERT_EQ(rows.size(), 300U) << "VERDICTS.csv";
    size_t failures = 0;
    for (const OracleRow& row : rows) {
        std::string what;
        try {
            what = check(load_spec(shared_path("oracle/random/" + row.file)), row);
        } catch (const std::exception& e) {
            what = std::string("threw: ") + e.what();
        }
        if (!what.empty() && ++failures <= kShownFailures) ADD_FAILURE() << row.file << ": " << what;
    }
    EXPECT_EQ(failures, 0U) << failures << " of " << rows.size() << " corpus files disagree with slugs";
}

std::string verdict_mismatch(bool standard, bool robotics, const OracleRow& row) {
    if (standard == row.standard && robotics == row.robotics) return {};
    const auto word = [](bool r) { return r ? "realizable" : "unrealizable"; };
    return std::string("standard ") + word(standard) + " (slugs " + word(row.standard) + "), robotics " +
           word(robotics) + " (slugs " + word(row.robotics) + ")";
}

TEST(DifferentialOracle, ReferenceAgreesWithSlugs) {
    GR1X_REQUIRE_SHARED();
    over_oracle([](const Gr1Spec& spec, const OracleRow& row) {
        const ReferenceResult ref = reference_solve(spec);
        return verdict_mismatch(ref.realizable_standard, ref.realizable_robotics, row);
    });
}

TEST(DifferentialOracle, SolverAgreesWithSlugsAndTheReference) {
    GR1X_REQUIRE_SHARED();
    over_oracle([](const Gr1Spec& spec, const OracleRow& row) {
        const ReferenceResult ref = reference_solve(spec);
        for (InitSemantics init : {InitSemantics::EnvAllSysExists, InitSemantics::All}) {
            const std::string what = disagreement(spec, ref, init);
            if (!what.empty()) return std::string("init ") + std::string(init_semantics_name(init)) + ": " + what;
        }
        return verdict_mismatch(ref.realizable_standard, ref.realizable_robotics, row);
    });
}

}  // namespace
}  // namespace gr1x::test
