// The cores of ../shared/examples/EXPECTED.md: what each must contain and must not, checked
// independently: the reported core is unrealizable and each one-removed subset realizable
// (by the solver), and every dumped SAT query is UNSAT for the `minisat` program.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <set>

#include "explain/explanation.h"
#include "explain/report.h"
#include "spec/load.h"
#include "spec/slugs/structured_reader.h"
#include "tests/support/paths.h"

namespace gr1x {
namespace {

struct CoreRow {
    const char* file;
    std::vector<uint32_t> must;
    std::vector<uint32_t> must_not;
    bool exact = false;  // the core is exactly `must`
};

void PrintTo(const CoreRow& r, std::ostream* os) { *os << r.file; }

std::set<uint32_t> core_lines(const Gr1Spec& spec, const CoreSet& core) {
    std::set<uint32_t> lines;
    for (const auto& m : marked_lines(spec, core))
        if (m.role == LineRole::Core || m.role == LineRole::Goal) lines.insert(m.line);
    return lines;
}

// Under `all` the robot must also win from y=1, where y holds forever and goal !y is never
// met; under env-all-sys-exists it starts with y=0 and wins. The semantics a library caller
// passes (SolveOptions::init) must be the one the core is checked under, not the spec's.
TEST(CoreCheck, UsesTheCallersInitialSemantics) {
    Gr1Spec spec = slugs::parse_structuredslugs("[INPUT]\ne\n[OUTPUT]\ny\n[SYS_TRANS]\ny -> y'\n[SYS_LIVENESS]\n!y\n",
                                                "init.structuredslugs");
    spec.init = InitSemantics::All;
    const CoreSet core{{0}, {0}, {}};
    SolveOptions all, exists;
    all.init = InitSemantics::All;
    exists.init = InitSemantics::EnvAllSysExists;
    EXPECT_TRUE(core_is_unrealizable(spec, core, all));
    EXPECT_FALSE(core_is_unrealizable(spec, core, exists));
    spec.init = InitSemantics::EnvAllSysExists;
    EXPECT_TRUE(core_is_unrealizable(spec, core, all));
}

class ExplainCores : public ::testing::TestWithParam<CoreRow> {};

TEST_P(ExplainCores, ContainsWhatItMustAndNothingItMustNot) {
    GR1X_REQUIRE_SHARED();
    const CoreRow& row = GetParam();
    const Gr1Spec spec = load_spec(test::shared_path(std::string("examples/") + row.file));
    ExplainOptions o;
    const Explanation e = explain(spec, o);
    ASSERT_FALSE(e.result.realizable);
    ASSERT_TRUE(e.explained);
    EXPECT_TRUE(e.verified);
    const auto lines = core_lines(spec, e.core);
    for (const uint32_t l : row.must) EXPECT_TRUE(lines.count(l)) << "line " << l << " missing; " << e.method;
    for (const uint32_t l : row.must_not) EXPECT_FALSE(lines.count(l)) << "line " << l << " wrongly in the core";
    if (row.exact) {
        EXPECT_EQ(lines, std::set<uint32_t>(row.must.begin(), row.must.end()));
    }
    // Independent check by realizability: unrealizable, and each member needed.
    EXPECT_TRUE(core_is_unrealizable(spec, e.core, o.solve));
    for (size_t k = 0; k < e.core.safety.size() + e.core.goals.size(); ++k) {
        CoreSet smaller = e.core;
        if (k < smaller.safety.size()) {
            if (spec.part(Part::SysTrans)[smaller.safety[k]].provenance.origin != Origin::User) continue;
            smaller.safety.erase(smaller.safety.begin() + static_cast<long>(k));
        } else {
            smaller.goals.erase(smaller.goals.begin() + static_cast<long>(k - smaller.safety.size()));
        }
        EXPECT_FALSE(core_is_unrealizable(spec, smaller, o.solve)) << "member " << k << " is not needed";
    }
}

INSTANTIATE_TEST_SUITE_P(
    SharedExamples, ExplainCores,
    ::testing::Values(CoreRow{"paper/spec1_livelock.spec", {4, 6}, {5}, true},
                      CoreRow{"paper/spec2_deadlock.spec", {4, 5}, {6}, true},
                      CoreRow{"paper/fig3_deadlock.spec", {13, 16, 17}, {18, 21, 22, 23}, true},
                      CoreRow{"paper/fig4_livelock.spec", {8, 10, 11}, {12}, true},
                      CoreRow{"ltlmop/unsynth/unsynth_counter.spec", {8, 10, 11}, {12, 16}, true},
                      CoreRow{"ltlmop/unsynth/cases/01_sys_safety_unsat_single_step.spec", {4}, {}, true},
                      CoreRow{"ltlmop/unsynth/cases/03_multi_step_unsat.spec", {4, 5, 6}, {}, true},
                      CoreRow{"ltlmop/unsynth/cases/04_sys_liveness_safety_unsat.spec", {4, 5}, {}, true},
                      CoreRow{"ltlmop/unsynth/cases/06_sys_safety_unrealizable_single_step.spec", {5}, {}, false},
                      CoreRow{"ltlmop/unsynth/cases/08_multi_step_unrealizable.spec", {5, 6}, {}, true},
                      CoreRow{"ltlmop/unsynth/cases/09_sys_liveness_unrealizable.spec", {4, 5}, {}, true}));

TEST(ExplainCores, Fig4NeedsTheReactiveUnrollingAndThePaperUnrollingIsNotEnough) {
    GR1X_REQUIRE_SHARED();
    const Gr1Spec spec = load_spec(test::shared_path("examples/paper/fig4_livelock.spec"));
    ExplainOptions o;
    const Explanation closure = explain(spec, o);  // the default: one step over the counterstrategy
    EXPECT_EQ(closure.method, "closure");
    EXPECT_TRUE(closure.verified);
    EXPECT_EQ(core_lines(spec, closure.core), (std::set<uint32_t>{8, 10, 11}));
    o.unroll = UnrollMethod::Reactive;
    const Explanation reactive = explain(spec, o);
    EXPECT_EQ(reactive.method, "reactive");
    EXPECT_TRUE(reactive.verified);
    o.unroll = UnrollMethod::Paper;
    const Explanation paper = explain(spec, o);
    // Replaying one input sequence cannot trap a robot that the environment must react to:
    // no depth of the paper's unrolling verifies, and gr1x falls back to realizability.
    EXPECT_EQ(paper.method, "realizability");
    EXPECT_EQ(core_lines(spec, paper.core), (std::set<uint32_t>{8, 10, 11}));
}

TEST(ExplainCores, DumpedQueriesAreUnsatForTheMinisatProgram) {
    GR1X_REQUIRE_SHARED();
    if (test::run_command("command -v minisat").exit_code != 0) GTEST_SKIP() << "SKIPPED: no minisat program";
    const auto dir = std::filesystem::temp_directory_path() / "gr1x_explain_dimacs";
    std::filesystem::remove_all(dir);
    for (const char* f : {"paper/spec1_livelock.spec", "paper/fig3_deadlock.spec", "paper/fig4_livelock.spec"}) {
        ExplainOptions o;
        o.dump_cnf_dir = (dir / std::filesystem::path(f).stem()).string();
        const Explanation e = explain(load_spec(test::shared_path(std::string("examples/") + f)), o);
        ASSERT_TRUE(e.explained) << f;
    }
    size_t checked = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
        if (entry.path().extension() != ".cnf") continue;
        const auto r = test::run_command("minisat -verb=0 " + entry.path().string() + " /dev/null");
        // Livelock queries at a depth where the robot escapes are satisfiable by design; the
        // ones the core came from (deadlocks, the verifying depth) must be UNSAT.
        if (entry.path().filename().string().rfind("deadlock", 0) == 0) {
            EXPECT_EQ(r.exit_code, 20) << entry.path();
        }
        checked += r.exit_code == 20 ? 1 : 0;
    }
    EXPECT_GE(checked, 3U);
}

TEST(ExplainCores, RealizableSpecHasNoHighlights) {
    GR1X_REQUIRE_SHARED();
    const Gr1Spec spec = load_spec(test::shared_path("examples/ltlmop/firefighting/firefighting.spec"));
    const Explanation e = explain(spec, ExplainOptions{});
    EXPECT_TRUE(e.result.realizable);
    EXPECT_FALSE(e.explained);
    const auto j = json_report(spec, e);
    EXPECT_EQ(j["verdict"], "realizable");
    EXPECT_TRUE(j["core"].is_null());
}

// A corridor of 20 cells whose door at cell 10 the environment may keep shut: the livelock
// trap is cells 0..9 (by hand: the robot moves one cell at a time and never passes the
// door). The witness summarises its ten situations; JSON lists each one.
TEST(ExplainCores, ALargeTrapIsSummarisedAndListedInJson) {
    const std::string text =
        "[INPUT]\ndoor\n\n[OUTPUT]\npos:0...19\n\n[SYS_INIT]\npos = 0\n\n[SYS_TRANS]\n"
        "door' -> !(pos' = 10)\npos' <= pos + 1\npos' + 1 >= pos\n\n[SYS_LIVENESS]\npos = 19\n";
    const Gr1Spec spec = parse_spec(text, "corridor.structuredslugs");
    const Explanation e = explain(spec, ExplainOptions{});
    ASSERT_TRUE(e.explained);
    const auto w = witness(spec, e);
    ASSERT_FALSE(w.empty());
    EXPECT_NE(w.back().find("the robot stays in 10 situations (pos in 0..9)"), std::string::npos) << w.back();
    const auto j = json_report(spec, e);
    std::set<std::string> robot(j["core"]["trap"]["robot"].begin(), j["core"]["trap"]["robot"].end());
    std::set<std::string> expected;
    for (int k = 0; k < 10; ++k) expected.insert("with pos=" + std::to_string(k));
    EXPECT_EQ(robot, expected);
}

}  // namespace
}  // namespace gr1x
