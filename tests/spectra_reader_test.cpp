// The Spectra reader: each construct on a tiny spec of tests/data/spectra/ (its verdict known by
// hand and checked by gr1x's solver and by the brute-force reference solver), the formulas it
// translates to, its provenance, its exports to slugs' formats, and its errors with positions.
#include "spec/spectra/spectra_reader.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "solver/solve.h"
#include "spec/load.h"
#include "spec/slugs/slugsin_reader.h"
#include "spec/slugs/structured_reader.h"
#include "spec/slugs/writer.h"
#include "tests/support/paths.h"
#include "tests/support/reference_solver.h"

namespace gr1x::spectra {
namespace {

std::string data(const std::string& name) { return test::source_path("tests/data/spectra/" + name); }

// Parses a module written inline (imports are read relative to tests/data/spectra/).
Gr1Spec parse(const std::string& text) { return parse_spectra(text, data("inline.spectra")); }

// The SourceError of reading `text`, which must fail.
SourceError error_of(const std::string& text) {
    try {
        const Gr1Spec spec = parse(text);
        validate(spec, true);
    } catch (const SourceError& e) {
        return e;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return SourceError(SourcePos{}, "none");
}

std::vector<std::string> formulas(const Gr1Spec& spec, Part p) {
    std::vector<std::string> out;
    for (const auto& c : spec.part(p)) out.push_back(to_string(c.formula, spec.variables));
    return out;
}

bool realizable_by_both(const Gr1Spec& spec) {
    const bool gr1x = solve(spec).realizable;
    const test::ReferenceResult ref = test::reference_solve(spec);
    EXPECT_EQ(gr1x, ref.realizable(spec.init)) << spec.source << ": gr1x and the reference solver disagree";
    return gr1x;
}

// Each construct's spec, with the verdict derived by hand in its comment.
struct Known {
    const char* file;
    bool realizable;
};
constexpr Known kKnown[] = {
    {"basic.spectra", true},
    {"unrealizable.spectra", false},
    {"enums_ints.spectra", true},
    {"prev.spectra", true},
    {"pattern.spectra", true},
    {"predicate.spectra", true},
    {"monitor.spectra", true},
    {"counter.spectra", true},
    {"state_invariant.spectra", false},
    {"past.spectra", true},
    {"parameters.spectra", true},
    {"justice_next.spectra", true},
    {"door_deadlock.spectra", false},
    {"monitor_conflict.spectra", false},
    {"monitor_or_guarantees.spectra", false},
    {"monitor_and_guarantees.spectra", false},
};

TEST(SpectraReader, EveryConstructSpecHasItsKnownVerdict) {
    for (const Known& k : kKnown) {
        SCOPED_TRACE(k.file);
        const Gr1Spec spec = load_spec(data(k.file));
        EXPECT_EQ(spec.format, InputFormat::Spectra);
        EXPECT_EQ(spec.init, InitSemantics::EnvAllSysExists);
        EXPECT_EQ(realizable_by_both(spec), k.realizable);
    }
}

TEST(SpectraReader, EveryDataFileIsInTheTable) {
    size_t n = 0;
    for (const auto& e : std::filesystem::directory_iterator(data("")))
        if (e.path().extension() == ".spectra") ++n;
    EXPECT_EQ(n, std::size(kKnown));
}

// The exports to both slugs formats read back with the same verdict (names slugs cannot read,
// such as calls[0] or PREV(x), renamed).
TEST(SpectraReader, ExportsReadBackWithTheSameVerdict) {
    for (const Known& k : kKnown) {
        SCOPED_TRACE(k.file);
        const Gr1Spec spec = load_spec(data(k.file));
        const Gr1Spec structured =
            slugs::parse_structuredslugs(slugs::write_structuredslugs(spec), "x.structuredslugs");
        const Gr1Spec slugsin = slugs::parse_slugsin(slugs::write_slugsin(spec), "x.slugsin");
        EXPECT_EQ(structured.init, InitSemantics::EnvAllSysExists);
        EXPECT_EQ(solve(structured).realizable, k.realizable);
        EXPECT_EQ(solve(slugsin).realizable, k.realizable);
    }
}

TEST(SpectraReader, VariablesAndPlayers) {
    const Gr1Spec spec = parse(
        "module M\n type T = {A, B};\n env boolean e;\n sys T t;\n aux Int(2..5) a;\n env boolean[2][3] m;\n"
        " gar t = A;\n");
    ASSERT_EQ(spec.variables.size(), 9u);
    EXPECT_EQ(spec.variables[0].player, Player::Env);
    EXPECT_EQ(spec.variables[1].type, VarType::Enum);
    EXPECT_EQ(spec.variables[1].labels, (std::vector<std::string>{"A", "B"}));
    EXPECT_EQ(spec.variables[2].player, Player::Sys);  // aux variables are the system's, as in Spectra
    EXPECT_EQ(spec.variables[2].lo, 2);
    EXPECT_EQ(spec.variables[2].hi, 5);
    EXPECT_EQ(spec.variables[3].name, "m[0][0]");
    EXPECT_EQ(spec.variables[8].name, "m[1][2]");
    EXPECT_EQ(spec.variables[8].declared_at.line, 6u);
    EXPECT_EQ(formulas(spec, Part::SysInit), (std::vector<std::string>{"t = A"}));
}

TEST(SpectraReader, TemporalOperatorsChooseTheParts) {
    const Gr1Spec spec = parse(
        "module M\n env boolean e;\n sys boolean s;\n asm e;\n asm G e -> next(!e);\n asm GF e;\n"
        " gar ini s;\n gar trans s -> next(s);\n gar alwEv s;\n gar always !s | e;\n gar alw next(s) -> s;\n");
    EXPECT_EQ(formulas(spec, Part::EnvInit), (std::vector<std::string>{"e"}));
    EXPECT_EQ(formulas(spec, Part::EnvTrans), (std::vector<std::string>{"e -> !e'"}));
    EXPECT_EQ(formulas(spec, Part::EnvGoals), (std::vector<std::string>{"e"}));
    // alw p without next: initially p and always next(p); with next: G p.
    EXPECT_EQ(formulas(spec, Part::SysInit), (std::vector<std::string>{"s", "!s | e"}));
    EXPECT_EQ(formulas(spec, Part::SysTrans), (std::vector<std::string>{"s -> s'", "!s' | e'", "s' -> s"}));
    EXPECT_EQ(formulas(spec, Part::SysGoals), (std::vector<std::string>{"s"}));
}

TEST(SpectraReader, PrecedenceFollowsSpectrasGrammar) {
    const auto one = [](const std::string& body) {
        const Gr1Spec spec = parse(
            "module M\n env boolean a;\n env boolean b;\n env Int(0..3) x;\n sys boolean c;\n"
            " gar G " +
            body + ";\n");
        return formulas(spec, Part::SysTrans).at(0);
    };
    EXPECT_EQ(one("a -> b -> c"), "a -> (b -> c)");  // right associative
    EXPECT_EQ(one("(a -> b) -> c"), "(a -> b) -> c");
    EXPECT_EQ(one("a | b & c"), "a | b & c");
    EXPECT_EQ(one("a <-> b | c"), "a <-> b | c");
    EXPECT_EQ(one("a xor b"), "a ^ b");
    EXPECT_EQ(one("a implies b iff c"), "a -> (b <-> c)");
    EXPECT_EQ(one("x + 1 = 2 | c"), "x = 1 | c");
    EXPECT_EQ(one("!a = b"), "!a <-> b");  // ! binds to the primary
    EXPECT_EQ(one("next(x) = x - 1"), "x' + 1 = x");
    EXPECT_EQ(one("x in {0, 2-3}"), "x = 0 | x >= 2 & x <= 3");
    EXPECT_EQ(one("x not in {1}"), "!(x = 1)");
}

TEST(SpectraReader, EnumerationsCompareByLabel) {
    const Gr1Spec spec = parse(
        "module M\n env {RED, GREEN} a;\n env {RED, GREEN} b;\n env {GREEN, RED, BLUE} c;\n env {0, 1, 2} n;\n"
        " sys boolean s;\n gar G a = b;\n gar G a != c;\n gar G a <= b;\n gar G n = 2;\n gar G GREEN = a;\n");
    const auto f = formulas(spec, Part::SysTrans);
    EXPECT_EQ(f[0], "a = b");                                         // the same labels in the same order: by index
    EXPECT_EQ(f[1], "!(a = RED & c = RED | a = GREEN & c = GREEN)");  // different enumerations: by name
    EXPECT_EQ(f[2], "a <= b");
    EXPECT_EQ(f[3], "n = 2");  // the label "2"
    EXPECT_EQ(f[4], "a = GREEN");
}

TEST(SpectraReader, ArithmeticOverFiniteDomains) {
    const Gr1Spec spec = parse(
        "module M\n env Int(0..3) x;\n env Int(1..2) y;\n sys Int(0..6) z;\n"
        " gar G z = x * y;\n gar G z = x / y;\n gar G z = x mod 2;\n gar G z = -x + 6;\n");
    for (const auto& c : spec.part(Part::SysTrans)) {
        // Exact: compare with integer arithmetic on every valuation.
        for (int32_t x = 0; x <= 3; ++x)
            for (int32_t y = 1; y <= 2; ++y)
                for (int32_t z = 0; z <= 6; ++z) {
                    const int32_t v[3] = {x, y, z};
                    const bool got = evaluate(c.formula, [&](VarRef r) { return v[r.var]; });
                    const int64_t want = c.provenance.pos.line == 5   ? x * y
                                         : c.provenance.pos.line == 6 ? x / y
                                         : c.provenance.pos.line == 7 ? x % 2
                                                                      : 6 - x;
                    EXPECT_EQ(got, z == want) << c.provenance.sentence << " at x=" << x << " y=" << y << " z=" << z;
                }
    }
}

TEST(SpectraReader, DefinesPredicatesQuantifiersAndArrays) {
    const Gr1Spec spec = parse(
        "module M\n env boolean[3] b;\n sys Int(0..2) i;\n define\n any := exists k in Int(0..2). b[k];\n"
        " pair[2] := {b[0], b[1] & b[2]};\n"
        " predicate at(boolean[3] arr, Int(0..2) j): arr[j];\n"
        " gar G any -> at(b, i);\n gar G pair[1] -> b[i];\n gar G b.all -> forall k in {A, B}. k = k;\n");
    const auto f = formulas(spec, Part::SysTrans);
    EXPECT_EQ(f[0], "b[0] | b[1] | b[2] -> i = 0 & b[0] | i = 1 & b[1] | i = 2 & b[2]");
    EXPECT_EQ(f[1], "b[1] & b[2] -> i = 0 & b[0] | i = 1 & b[1] | i = 2 & b[2]");
    EXPECT_EQ(f[2], "TRUE");
}

TEST(SpectraReader, PrevIsOneSharedAuxiliaryVariable) {
    const Gr1Spec spec = load_spec(data("prev.spectra"));
    ASSERT_EQ(spec.variables.size(), 3u);
    EXPECT_EQ(spec.variables[2].name, "PREV(button)");
    EXPECT_EQ(spec.variables[2].player, Player::Sys);
    EXPECT_EQ(formulas(spec, Part::SysInit), (std::vector<std::string>{"!PREV(button)"}));
    const auto& trans = spec.part(Part::SysTrans);
    ASSERT_EQ(trans.size(), 3u);
    EXPECT_EQ(to_string(trans[0].formula, spec.variables), "PREV(button)' <-> button");
    EXPECT_EQ(trans[0].provenance.origin, Origin::Generated);
    EXPECT_EQ(trans[0].provenance.name, "risingEdge");  // created for the first gar that uses it
    EXPECT_EQ(trans[1].provenance.origin, Origin::User);
}

TEST(SpectraReader, PrevMayReadNextValues) {
    // PREV(next(x) = 1) is (x = 1): next(aux) <-> next(x) = 1.
    const Gr1Spec spec = parse("module M\n env Int(0..2) x;\n sys boolean s;\n gar G s <-> PREV(next(x) = 1);\n");
    EXPECT_EQ(formulas(spec, Part::SysTrans).at(0), "PREV(x' = 1)' <-> x' = 1");
}

TEST(SpectraReader, PastOperators) {
    const Gr1Spec spec = load_spec(data("past.spectra"));
    const auto ini = formulas(spec, Part::SysInit);
    const auto trans = formulas(spec, Part::SysTrans);
    EXPECT_EQ(ini[0], "ONCE(start) <-> start");
    EXPECT_EQ(trans[0], "ONCE(start)' <-> ONCE(start) | start'");
    EXPECT_EQ(ini[1], "HISTORICALLY(!start) <-> !start");
    EXPECT_EQ(trans[2], "HISTORICALLY(!start)' <-> HISTORICALLY(!start) & !start'");
    EXPECT_EQ(ini[2], "(!stop SINCE start) <-> start");
    EXPECT_EQ(trans[4], "(!stop SINCE start)' <-> start' | (!stop SINCE start) & !stop'");
    EXPECT_EQ(ini[3], "(!stop TRIGGERED start) <-> !stop | start");
}

TEST(SpectraReader, PatternInstancesHaveFreshVariablesAndTheirUseSite) {
    const Gr1Spec spec = load_spec(data("pattern.spectra"));
    ASSERT_TRUE(spec.find_variable("respondsTo@11.pending"));
    ASSERT_TRUE(spec.find_variable("respondsTo@14.pending"));
    // The pattern's initial and safety clauses are the system's (Spectra's AUX module), its
    // justice goes to the side that uses it.
    ASSERT_EQ(spec.part(Part::SysInit).size(), 2u);
    ASSERT_EQ(spec.part(Part::EnvGoals).size(), 1u);
    ASSERT_EQ(spec.part(Part::SysGoals).size(), 1u);
    const Provenance& asm_goal = spec.part(Part::EnvGoals)[0].provenance;
    EXPECT_EQ(asm_goal.origin, Origin::User);
    EXPECT_EQ(asm_goal.name, "doorObeys");
    EXPECT_EQ(asm_goal.pos.line, 11u);
    EXPECT_EQ(asm_goal.sentence, "asm doorObeys: respondsTo(openDoor, opened);");
    EXPECT_NE(asm_goal.via.find("pattern respondsTo ("), std::string::npos);
    EXPECT_NE(asm_goal.via.find("Responds.spectra:8"), std::string::npos);
    EXPECT_EQ(spec.part(Part::SysTrans)[0].provenance.origin, Origin::Generated);
    EXPECT_EQ(to_string(spec.part(Part::SysTrans)[1].formula, spec.variables),
              "respondsTo@14.pending' <-> (visitor | respondsTo@14.pending) & !opened");
}

TEST(SpectraReader, TemporalOperatorBeforeAPatternIsIgnoredWithAWarning) {
    const Gr1Spec spec = parse(
        "import \"patterns/Responds.spectra\"\nmodule M\n env boolean a;\n sys boolean b;\n"
        " gar G respondsTo(a, b);\n");
    ASSERT_EQ(spec.warnings.size(), 1u);
    EXPECT_NE(spec.warnings[0].find("inline.spectra:5:2"), std::string::npos);
    EXPECT_EQ(spec.part(Part::SysGoals).size(), 1u);
}

TEST(SpectraReader, MonitorsAndCountersAreGeneratedSystemConstraints) {
    const Gr1Spec mon = load_spec(data("monitor.spectra"));
    const auto raised = mon.find_variable("raised");
    ASSERT_TRUE(raised);
    EXPECT_EQ(mon.variables[*raised].player, Player::Sys);
    ASSERT_EQ(mon.part(Part::SysInit).size(), 1u);
    EXPECT_EQ(mon.part(Part::SysInit)[0].provenance.origin, Origin::Generated);
    EXPECT_EQ(mon.part(Part::SysInit)[0].provenance.via, "monitor raised");

    const Gr1Spec cnt = load_spec(data("counter.spectra"));
    const auto trans = formulas(cnt, Part::SysTrans);
    ASSERT_GE(trans.size(), 3u);
    EXPECT_EQ(trans[0], "press -> presses' = presses + 1 | presses = 2 & presses' = 2");  // overflow: keep
    EXPECT_EQ(trans[1], "clear -> presses' = 0");
    EXPECT_EQ(trans[2], "!press & !clear -> presses' = presses");
}

TEST(SpectraReader, ParameterisedConstraintsExpand) {
    const Gr1Spec spec = load_spec(data("parameters.spectra"));
    const auto& trans = spec.part(Part::SysTrans);
    ASSERT_GE(trans.size(), 4u);
    EXPECT_EQ(trans[2].provenance.name, "lampOn {i = 2}");
    EXPECT_EQ(to_string(trans[2].formula, spec.variables), "lamp[2] <-> level >= 2");
}

TEST(SpectraReader, ProvenanceNamesEachConstraint) {
    const Gr1Spec spec = load_spec(data("basic.spectra"));
    const auto& p = spec.part(Part::SysTrans).at(0).provenance;
    EXPECT_EQ(p.name, "answer");
    EXPECT_EQ(p.sentence, "gar answer: G request -> next(grant);");
    EXPECT_EQ(p.pos.line, 13u);
    EXPECT_EQ(p.pos.column, 1u);
    EXPECT_EQ(p.origin, Origin::User);
    EXPECT_EQ(spec.part(Part::SysGoals).at(0).provenance.name, "");
}

TEST(SpectraReader, WeightsAreIgnoredWithAWarning) {
    const Gr1Spec spec =
        parse("module M\n env boolean a;\n sys boolean b;\n weight w: -3\n a & next(b);\n gar GF b;\n");
    ASSERT_EQ(spec.warnings.size(), 1u);
    EXPECT_NE(spec.warnings[0].find("inline.spectra:4:2: warning: weight 'w' ignored"), std::string::npos);
}

TEST(SpectraReader, CommentsOfBothStylesAndRepeatedTypes) {
    const Gr1Spec spec = parse(
        "module M // a\n -- b\n /* c\n d */ type T = {A, B};\n type T = {A, B};\n"
        " env T t; sys boolean s;\n gar G s -- e\n ;\n");
    EXPECT_EQ(spec.variables.size(), 2u);
    EXPECT_EQ(spec.part(Part::SysTrans).at(0).provenance.pos.line, 7u);
}

TEST(SpectraReader, ExistsIsAlsoAPredicateName) {
    // Older SYNTECH specs name a predicate `exists`; it is a quantifier only before `x in`.
    const Gr1Spec spec = parse(
        "module M\n env Int(0..1) i;\n sys boolean s;\n predicate exists(Int(0..1) k): k = 1;\n"
        " gar G s <-> exists(i);\n");
    EXPECT_EQ(formulas(spec, Part::SysTrans).at(0), "s <-> i = 1");
}

// ---- errors, each with its position ----

struct Bad {
    const char* text;
    const char* where;    // "line:column"
    const char* message;  // a part of the message
};

constexpr Bad kBad[] = {
    {"module M\n env boolean a\n sys boolean b;\n", "3:2", "expected ';' after the variable's name"},
    {"module M\n env boolean a;\n gar G b;\n", "3:8", "unknown name 'b'"},
    {"module M\n env boolean abc;\n gar G abd;\n", "3:8", "did you mean 'abc'"},
    {"module M\n env boolean a;\n gar G next(next(a));\n", "3:13", "'next' inside 'next'"},
    {"module M\n env boolean a;\n sys boolean b;\n asm G next(b);\n", "4:2", "the environment's safety may not"},
    {"module M\n env boolean a;\n sys boolean b;\n asm b;\n", "4:2", "the environment's initial condition"},
    {"module M\n env boolean a;\n gar ini next(a);\n", "3:2", "'next' (a primed variable) is not allowed"},
    {"module M\n env boolean a;\n regexp r := [a];\n", "3:2", "Spectra's 'regexp'"},
    {"module M\n env boolean a;\n gar trig [a] |=> [a];\n", "3:6", "'trig' (trigger constraints)"},
    {"module M\n env boolean a;\n gar GE a;\n", "3:6", "existential guarantees"},
    {"module M\n env boolean a;\n regtest [a];\n", "3:2", "'regtest'"},
    {"module M\n env boolean a;\n gar G regexp([a]);\n", "3:8", "'regexp'"},
    {"module M\n env boolean[2] a;\n gar G a[2];\n", "3:10", "the index 2 is outside the array (0..1)"},
    {"module M\n env {A, B} a;\n gar G a = C;\n", "3:12", "unknown name 'C'"},
    {"module M\n env {A, B} a;\n env {C, D} c;\n gar G a = C;\n", "4:8", "'C' is not a value of {A, B}"},
    {"module M\n env {A, B} a;\n env boolean b;\n gar G a = b;\n", "4:8",
     "cannot compare a value of {A, B} with a Boolean"},
    {"module M\n env boolean a;\n gar G a + 1 = 2;\n", "3:8", "expected an integer expression, found a Boolean"},
    {"module M\n env Int(0..3) x;\n gar G x;\n", "3:8", "expected a Boolean expression, found an integer"},
    {"module M\n env Color c;\n", "2:6", "unknown type 'Color'"},
    {"module M\n env Int(3..1) x;\n", "2:6", "the range Int(3..1) is empty"},
    {"module M\n env boolean a;\n sys boolean a;\n", "3:14", "'a' is declared twice"},
    {"module M\n env boolean a;\n define d := e;\n e := d;\n gar G d;\n", "4:7", "the define 'd' refers to itself"},
    {"module M\n env boolean a;\n predicate p(boolean x): x;\n gar G p(a, a);\n", "4:8", "takes 1 argument, found 2"},
    {"module M\n env boolean a;\n gar G p(a);\n", "3:8", "unknown predicate 'p'"},
    {"module M\n env boolean a;\n gar G p;\n predicate p(boolean x): x;\n", "3:8", "used without its arguments"},
    {"import \"patterns/Responds.spectra\"\nmodule M\n env boolean a;\n gar G a & respondsTo(a, a);\n", "4:12",
     "the pattern 'respondsTo' can only be a whole asm or gar"},
    {"import \"patterns/Responds.spectra\"\nmodule M\n env boolean a;\n gar respondsTo(a);\n", "4:6",
     "takes 2 arguments, found 1"},
    {"import \"missing.spectra\"\nmodule M\n env boolean a;\n", "1:1", "no such file"},
    {"import \"basic.spectra\"\nmodule M\n env boolean a;\n", "5:13", "gr1x reads only patterns"},
    {"module M\n env Int(0..3) x;\n env Int(0..3) y;\n gar G x / y = 1;\n", "4:8", "can divide by zero"},
    {"module M\n env boolean a;\n gar G a;\n /* open\n", "4:2", "this comment is not closed"},
    {"module M\n env boolean a;\n gar G a $ a;\n", "3:10", "expected ';'"},
    {"module M\n env boolean a;\n gar G a ` a;\n", "3:10", "unexpected character '`'"},
    {"module M\n env Int(0..3) x;\n gar G x < 1 < 2;\n", "3:14", "comparisons do not chain"},
    {"module M\n env boolean a;\n gar G a;\n d := a;\n", "4:2", "a define outside a 'define' block"},
    {"module M\n env boolean a;\n gar G ONCE(next(a));\n", "3:13", "'next' inside ONCE"},
    {"module M\n env Int(0..1) x;\n gar G x.min = 0;\n", "3:8", ".min applies to an array, found an integer"},
    {"module M\n env Int(0..1)[2] x;\n gar G x.min = 0;\n", "3:8", "Spectra's .min is not supported"},
    {"module M\n", "2:1", "the module declares nothing"},
    {"env boolean a;\n", "1:1", "expected 'module'"},
    {"module M\n env boolean a;\n predicate p(boolean x): p(x);\n gar G p(a);\n", "3:26",
     "the predicate 'p' calls itself"},
    {"module M\n env boolean a;\n predicate p(boolean x): q(x);\n predicate q(boolean x): !p(x);\n gar G p(a);\n",
     "4:26", "calls itself"},
    {"module M\n env boolean[65537] a;\n", "2:6", "an array of more than 65536 elements"},
    {"module M\n env boolean[100000][100000] a;\n", "2:6", "an array of more than 65536 elements"},
};

TEST(SpectraReader, ErrorsNameTheProblemAndItsPosition) {
    for (const Bad& b : kBad) {
        SCOPED_TRACE(b.text);
        const SourceError e = error_of(b.text);
        EXPECT_NE(std::string(e.what()).find(b.message), std::string::npos) << e.what();
        const std::string where = std::to_string(e.pos().line) + ":" + std::to_string(e.pos().column);
        EXPECT_EQ(where, b.where) << e.what();
    }
}

// Input nested beyond what the recursive parser and translator take is an error at its
// position, not a stack overflow; a long chain of & or | is one level.
TEST(SpectraReader, DeepNestingIsAnErrorAndLongChainsAreRead) {
    const auto repeated = [](const std::string& s, int n) {
        std::string out;
        for (int k = 0; k < n; ++k) out += s;
        return out;
    };
    const std::string head = "module M\n sys boolean a;\n gar G ";
    const std::vector<std::string> deep = {
        repeated("(", 20'000) + "a" + repeated(")", 20'000),     repeated("!", 20'000) + "a",
        repeated("PREV(", 10'000) + "a" + repeated(")", 10'000), repeated("a -> ", 20'000) + "a",
        repeated("next(", 10'000) + "a" + repeated(")", 10'000), repeated("a <-> ", 20'000) + "a"};
    for (const std::string& d : deep) {
        const SourceError e = error_of(head + d + ";\n");
        EXPECT_NE(std::string(e.what()).find("nested too deeply"), std::string::npos) << e.what();
        EXPECT_EQ(e.pos().line, 3u);
    }
    const Gr1Spec chains = parse(head + repeated("a & ", 5'000) + "a;\n gar G " + repeated("a | ", 5'000) + "!a;\n");
    EXPECT_EQ(chains.part(Part::SysTrans).size(), 2u);
    EXPECT_TRUE(solve(chains).realizable);
}

TEST(SpectraReader, ErrorsInImportedFilesNameThatFile) {
    const SourceError e = error_of("import \"basic.spectra\"\nmodule M\n env boolean a;\n");
    EXPECT_NE(e.pos().file.find("basic.spectra"), std::string::npos);
}

TEST(SpectraReader, MissingFileIsAnInputError) {
    EXPECT_THROW((void)load_spec(data("no_such_file.spectra")), SourceError);
}

}  // namespace
}  // namespace gr1x::spectra
