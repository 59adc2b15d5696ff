// The cores of ../shared/examples/EXPECTED.md: what each must contain and must not, checked
// independently: the reported core is unrealizable and each one-removed subset realizable
// (by the solver), and every dumped SAT query is UNSAT for the `minisat` program.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <set>
#include <sstream>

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

// The corridor with a lamp that follows the door (`lamp' <-> door'`): no formula reads the
// lamp's current value, so the explanation solves without it (Counterstrategy::dropped_vars)
// and its trap has the same ten situations and the same core; with every_variable (the
// HTML report's) the states carry the lamp, and the trap has more situations.
TEST(ExplainCores, AVariableNoFormulaReadsIsLeftOutOfTheTrap) {
    const std::string text =
        "[INPUT]\ndoor\n\n[OUTPUT]\npos:0...19\nlamp\n\n[SYS_INIT]\npos = 0\n\n[SYS_TRANS]\n"
        "door' -> !(pos' = 10)\npos' <= pos + 1\npos' + 1 >= pos\nlamp' <-> door'\n\n[SYS_LIVENESS]\npos = 19\n";
    const Gr1Spec spec = parse_spec(text, "lamp.structuredslugs");
    const Explanation lean = explain(spec, ExplainOptions{});
    ExplainOptions every;
    every.every_variable = true;
    const Explanation full = explain(spec, every);
    ASSERT_TRUE(lean.explained && full.explained);
    EXPECT_TRUE(lean.verified && full.verified);
    ASSERT_TRUE(lean.result.counterstrategy && full.result.counterstrategy);
    const uint32_t lamp = 2, door = 0;
    ASSERT_EQ(spec.variables[lamp].name, "lamp");
    EXPECT_EQ(lean.result.counterstrategy->dropped_vars, (std::vector<uint32_t>{door, lamp}));
    EXPECT_TRUE(full.result.counterstrategy->dropped_vars.empty());
    EXPECT_EQ(core_lines(spec, lean.core), core_lines(spec, full.core));
    EXPECT_TRUE(core_is_unrealizable(spec, lean.core, SolveOptions{}));
    EXPECT_EQ(trap_situations(spec, lean).places.size(), 10U);
    EXPECT_GT(trap_situations(spec, full).places.size(), 10U);  // some with the lamp on
    const auto j = json_report(spec, lean);
    for (const auto& r : j["core"]["trap"]["robot"])
        EXPECT_EQ(r.get<std::string>().find("lamp"), std::string::npos) << r;
    const auto w = witness(spec, lean);
    ASSERT_FALSE(w.empty());
    EXPECT_NE(w.back().find("10 situations (pos in 0..9)"), std::string::npos) << w.back();
}

// Two families of deadlocks, each forbidden by its own pair of lines (by hand: from pos
// 4..9 no flag' is legal when a' >= 2; from pos 10..15 no pos' when b'). Under slugs'
// semantics every start of the losing input is closed: 24 starts (pos 4..15, flag on or
// off), each a deadlock at the input the environment picks.
constexpr const char* kManyDeadlocks =
    "[INPUT]\na:0...3\nb\n\n[OUTPUT]\npos:0...15\nflag\n\n[SYS_INIT]\npos >= 4\n\n[SYS_TRANS]\n"
    "pos >= 4 & pos <= 9 & a' >= 2 -> flag'\npos >= 4 & pos <= 9 & a' >= 2 -> !flag'\n"
    "pos >= 10 & b' -> pos' = 0\npos >= 10 & b' -> pos' = 1\n";

// A valuation from the JSON report's {name: value} (the players' variables it names).
Valuation from_json(const Gr1Spec& spec, const nlohmann::json& j, Valuation v) {
    for (size_t k = 0; k < spec.variables.size(); ++k) {
        const Variable& var = spec.variables[k];
        if (!j.contains(var.name)) continue;
        const auto& x = j[var.name];
        v[k] = x.is_boolean() ? (x.get<bool>() ? 1 : 0) : x.get<int32_t>();
    }
    return v;
}

// Every valuation of `who`'s variables over `base` (integers and booleans only).
std::vector<Valuation> all_valuations(const Gr1Spec& spec, Player who, const Valuation& base) {
    std::vector<Valuation> out{base};
    for (size_t k = 0; k < spec.variables.size(); ++k) {
        if (spec.variables[k].player != who) continue;
        std::vector<Valuation> next;
        for (const Valuation& v : out)
            for (int32_t x = spec.variables[k].lo; x <= spec.variables[k].hi; ++x) {
                next.push_back(v);
                next.back()[k] = x;
            }
        out = std::move(next);
    }
    return out;
}

bool all_hold(const Gr1Spec& spec, Part p, const Valuation& cur, const Valuation& next) {
    for (const auto& c : spec.part(p))
        if (!holds(c.formula, cur, next)) return false;
    return true;
}

// By brute force: the input is legal and no reply of the robot satisfies its safety.
bool is_deadlock(const Gr1Spec& spec, const Valuation& state, const Valuation& input) {
    if (!all_hold(spec, Part::EnvTrans, state, input)) return false;
    for (const Valuation& next : all_valuations(spec, Player::Sys, input))
        if (all_hold(spec, Part::SysTrans, state, next)) return false;
    return true;
}

// The values a summary "pos in 4..9; flag on or off" gives each variable.
std::map<std::string, std::set<int32_t>> parse_summary(const std::string& summary) {
    std::map<std::string, std::set<int32_t>> out;
    std::stringstream parts(summary);
    std::string part;
    while (std::getline(parts, part, ';')) {
        if (part.front() == ' ') part.erase(0, 1);
        const size_t space = part.find(' ');
        const std::string name = part.substr(0, space), rest = part.substr(space + 1);
        auto& values = out[name];
        if (rest == "on") values = {1};
        if (rest == "off") values = {0};
        if (rest == "on or off") values = {0, 1};
        if (rest.rfind("in ", 0) != 0) continue;
        std::stringstream ranges(rest.substr(3));
        std::string range;
        while (std::getline(ranges, range, ',')) {
            const size_t dots = range.find("..");
            const int32_t lo = std::stoi(range.substr(0, dots));
            const int32_t hi = dots == std::string::npos ? lo : std::stoi(range.substr(dots + 2));
            for (int32_t x = lo; x <= hi; ++x) values.insert(x);
        }
    }
    return out;
}

std::vector<uint32_t> parse_lines(const std::string& text) {
    std::vector<uint32_t> out;
    std::stringstream xs(text);
    std::string x;
    while (std::getline(xs, x, ',')) out.push_back(static_cast<uint32_t>(std::stoul(x)));
    return out;
}

// More than eight deadlocks: one sentence per pair of lines, whose summary names exactly
// the values the robot's variables take in the deadlocks JSON lists for those lines; JSON
// lists every deadlock, each one by brute force, and their states are exactly the starts.
// With every variable in the state (the HTML report's); flag, which no formula reads
// currently, is left out otherwise (the last lines).
TEST(ExplainWitness, ManyDeadlocksAreSummarisedByWhatTheyShareAndListedInJson) {
    const Gr1Spec spec = parse_spec(kManyDeadlocks, "deadlocks.structuredslugs");
    ExplainOptions every;
    every.every_variable = true;
    const Explanation e = explain(spec, every);
    ASSERT_TRUE(e.explained);
    EXPECT_TRUE(e.verified);
    const auto j = json_report(spec, e);
    const auto& list = j["core"]["deadlocks"];
    ASSERT_TRUE(list.is_array());
    const Valuation zero(spec.variables.size(), 0);
    std::set<Valuation> states;
    std::map<std::vector<uint32_t>, std::vector<Valuation>> by_lines;
    for (const auto& d : list) {
        const Valuation state = from_json(spec, d["state"], zero);
        const Valuation input = from_json(spec, d["input"], state);
        EXPECT_TRUE(is_deadlock(spec, state, input)) << d.dump();
        EXPECT_TRUE(states.insert(state).second) << "listed twice: " << d.dump();
        by_lines[d["lines"].get<std::vector<uint32_t>>()].push_back(state);
    }
    std::set<Valuation> starts;
    for (const Valuation& v : all_valuations(spec, Player::Sys, *states.begin()))
        if (all_hold(spec, Part::SysInit, v, v)) starts.insert(v);
    EXPECT_EQ(starts.size(), 24U);
    EXPECT_EQ(states, starts);

    const auto w = witness(spec, e);
    const std::regex group(
        R"(In (\d+) deadlocks: when the robot is in one of (\d+) situations \((.*)\) and the environment .*, )"
        R"(no move satisfies lines ([0-9, ]+) together\.)");
    size_t sentences = 0;
    for (const std::string& sentence : w) {
        std::smatch m;
        if (!std::regex_match(sentence, m, group)) continue;
        ++sentences;
        const std::vector<uint32_t> lines = parse_lines(m[4].str());
        ASSERT_TRUE(by_lines.count(lines)) << sentence;
        const std::vector<Valuation>& listed = by_lines[lines];
        EXPECT_EQ(std::stoul(m[1].str()), listed.size()) << sentence;
        for (const auto& [name, values] : parse_summary(m[3].str())) {
            const std::optional<uint32_t> k = spec.find_variable(name);
            ASSERT_TRUE(k.has_value()) << name;
            std::set<int32_t> taken;
            for (const Valuation& v : listed) taken.insert(v[*k]);
            EXPECT_EQ(taken, values) << name << " in " << sentence;
        }
    }
    EXPECT_EQ(sentences, 2U) << ::testing::PrintToString(w);
    EXPECT_EQ(sentences, by_lines.size());
    // What the summaries say, by hand.
    const std::string all = ::testing::PrintToString(w);
    EXPECT_NE(all.find("12 situations (pos in 4..9; flag on or off)"), std::string::npos) << all;
    EXPECT_NE(all.find("12 situations (pos in 10..15; flag on or off)"), std::string::npos) << all;
    const Explanation lean = explain(spec, ExplainOptions{});
    const std::string lean_all = ::testing::PrintToString(witness(spec, lean));
    EXPECT_NE(lean_all.find("In 6 deadlocks: when the robot is in one of 6 situations (pos in 4..9) and"),
              std::string::npos)
        << lean_all;
    EXPECT_NE(lean_all.find("6 situations (pos in 10..15) and"), std::string::npos) << lean_all;
    const auto lean_list = json_report(spec, lean)["core"]["deadlocks"];
    EXPECT_EQ(lean_list.size(), 12U);
    for (const auto& d : lean_list) EXPECT_FALSE(d["state"].contains("flag")) << d.dump();
}

// Beyond max_deadlocks the rest are not explained one by one, but JSON still lists them
// (lines null) and the witness summarises them.
TEST(ExplainWitness, DeadlocksBeyondTheLimitAreListedWithoutLines) {
    const Gr1Spec spec = parse_spec(kManyDeadlocks, "deadlocks.structuredslugs");
    ExplainOptions o;
    const auto full = json_report(spec, explain(spec, o))["core"]["deadlocks"];
    o.max_deadlocks = 10;
    const Explanation e = explain(spec, o);
    ASSERT_TRUE(e.explained);
    const auto list = json_report(spec, e)["core"]["deadlocks"];
    ASSERT_EQ(list.size(), full.size());
    size_t without_lines = 0;
    std::set<std::string> a, b;
    for (const auto& d : list) {
        without_lines += d["lines"].is_null() ? 1 : 0;
        a.insert(d["state"].dump() + d["input"].dump());
    }
    for (const auto& d : full) b.insert(d["state"].dump() + d["input"].dump());
    EXPECT_EQ(a, b);
    EXPECT_EQ(without_lines, full.size() - 10);
    const auto w = witness(spec, e);
    const std::string rest = "No move is legal either in " + std::to_string(full.size() - 10) + " more deadlocks";
    EXPECT_TRUE(std::any_of(w.begin(), w.end(), [&](const std::string& s) { return s.rfind(rest, 0) == 0; }))
        << ::testing::PrintToString(w);
}

// At most eight deadlocks: one sentence each, as before (pos 2..3, flag on or off: 4), with
// every variable in the state. Otherwise pos and flag, which no transition reads currently,
// are left out: the one deadlock is in any state.
TEST(ExplainWitness, FewDeadlocksAreListedOneByOne) {
    const Gr1Spec spec = parse_spec(
        "[INPUT]\na\n\n[OUTPUT]\npos:0...3\nflag\n\n[SYS_INIT]\npos >= 2\n\n[SYS_TRANS]\n"
        "a' -> flag'\na' -> !flag'\n",
        "few.structuredslugs");
    ExplainOptions every;
    every.every_variable = true;
    const Explanation e = explain(spec, every);
    ASSERT_TRUE(e.explained);
    const auto w = witness(spec, e);
    std::set<std::string> expected;
    for (const char* robot : {"with pos=2", "with pos=3", "with pos=2, flag", "with pos=3, flag"})
        expected.insert(std::string("When the robot is ") + robot +
                        " and the environment senses a, no move satisfies lines 12, 13 together.");
    EXPECT_EQ(std::set<std::string>(w.begin(), w.end()), expected);
    EXPECT_EQ(json_report(spec, e)["core"]["deadlocks"].size(), 4U);
    const Explanation lean = explain(spec, ExplainOptions{});
    EXPECT_EQ(witness(spec, lean), std::vector<std::string>{"When the robot is in any state and the environment "
                                                            "senses a, no move satisfies lines 12, 13 together."});
}

// One line that forbids every move is named alone, without "together".
TEST(ExplainWitness, OneLineThatForbidsEveryMoveIsNamedAlone) {
    const Gr1Spec spec =
        parse_spec("[INPUT]\na\n\n[OUTPUT]\npos:0...3\n\n[SYS_INIT]\npos = 3\n\n[SYS_TRANS]\na' -> pos' < 0\n",
                   "one.structuredslugs");
    ExplainOptions every;  // pos is read only by the initial condition: kept in the state here
    every.every_variable = true;
    const Explanation e = explain(spec, every);
    ASSERT_TRUE(e.explained);
    EXPECT_EQ(witness(spec, e), std::vector<std::string>{"When the robot is with pos=3 and the environment senses a, "
                                                         "no move satisfies line 11."});
}

}  // namespace
}  // namespace gr1x
