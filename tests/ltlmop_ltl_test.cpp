// `parser: ltl`, LTLMoP's raw LTL (docs/LTLMOP.md 2.9 and 3.5): every operator and its
// precedence, the names and their prefixes, the section layout, LTLMoP's macros, errors at
// their exact positions, and the verdicts of tiny specs against the brute-force reference.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "solver/solve.h"
#include "spec/formula.h"
#include "spec/ltlmop/ltlmop_reader.h"
#include "tests/support/paths.h"
#include "tests/support/reference_solver.h"

namespace gr1x {
namespace {

// Sensors fire, person (alarm disabled); actions radio, pick_up (camera disabled); custom
// carrying; regions porch, hall, kitchen, garden of tests/data/ltlmop/house.regions (porch -
// hall - kitchen in a row, garden below porch and kitchen), or a, b, c of three_rooms.regions.
std::string settings(const std::string& regions, const std::string& sensors = "fire, 1\nperson, 1\nalarm, 0\n") {
    return "# A spec for the ltl parser's tests.\n"                // line 1
           "======== SETTINGS ========\n\n"                        // 2, 3
           "Actions: # List of action propositions\n"              // 4
           "radio, 1\npick_up, 1\ncamera, 0\n\n"                   // 5-8
           "CompileOptions:\ndecompose: False\nparser: ltl\n\n"    // 9-12
           "Customs: # List of custom propositions\ncarrying\n\n"  // 13-15
           "RegionFile: # Relative path of region description file\n" +
           regions + "\n\nSensors: # List of sensor propositions\n" + sensors +
           "\n======== SPECIFICATION ========\n\nSpec: # Specification in LTL\n";
}

std::optional<std::string> maps(const std::string& path) {
    for (const char* name : {"house.regions", "three_rooms.regions"})
        if (path == std::string("mem/") + name) return test::read_text(test::source_path("tests/data/ltlmop/") + name);
    return std::nullopt;
}

Gr1Spec read(const std::string& block, const std::string& regions = "house.regions") {
    return ltlmop::parse_ltlmop(settings(regions) + block + "\n", "mem/test.spec", maps);
}

std::vector<std::string> user(const Gr1Spec& s, Part p) {
    std::vector<std::string> out;
    for (const auto& c : s.part(p))
        if (c.provenance.origin == Origin::User) out.push_back(to_string(c.formula, s.variables));
    return out;
}

using V = std::vector<std::string>;

// Only `part` has user conjuncts, and they are `expected`.
void expect_only(const std::string& block, Part part, const V& expected, const std::string& regions = "house.regions") {
    SCOPED_TRACE(block);
    const Gr1Spec s = read(block, regions);
    for (const Part p : kAllParts) EXPECT_EQ(user(s, p), p == part ? expected : V{}) << part_name(p);
}

// A robot safety (below the dashes): `[](formula)`, whose formula is not split at its `&`.
void expect_sys(const std::string& formula, const std::string& expected) {
    expect_only("--\n[](" + formula + ")", Part::SysTrans, {expected});
}

// The error: a substring of its message, its Spec line and its column.
void expect_error(const std::string& block, const std::string& message, uint32_t line, uint32_t column,
                  const std::string& regions = "house.regions") {
    SCOPED_TRACE(block);
    try {
        (void)read(block, regions);
        FAIL() << "accepted";
    } catch (const SourceError& e) {
        EXPECT_NE(e.message().find(message), std::string::npos) << e.what();
        EXPECT_EQ(e.pos().file, "mem/test.spec") << e.what();
        EXPECT_EQ(e.pos().line, line) << e.what();
        EXPECT_EQ(e.pos().column, column) << e.what();
    }
}

// ---- operators and precedence ----------------------------------------------------------

TEST(LtlmopLtlSyntax, EveryOperator) {
    expect_sys("!s.radio", "!radio");
    expect_sys("~s.radio", "!radio");
    for (const char* op : {"&", "&&", "/\\", "*"})
        expect_sys(std::string("s.radio ") + op + " s.carrying", "radio & carrying");
    for (const char* op : {"|", "||", "\\/", "+"})
        expect_sys(std::string("s.radio ") + op + " s.carrying", "radio | carrying");
    expect_sys("s.radio ^ s.carrying", "radio ^ carrying");
    for (const char* op : {"->", "-->"}) expect_sys(std::string("s.radio ") + op + " s.carrying", "radio -> carrying");
    for (const char* op : {"<->", "<-->", "="})
        expect_sys(std::string("s.radio ") + op + " s.carrying", "radio <-> carrying");
    expect_sys("s.radio -> FALSE", "!radio");  // constants fold
    expect_sys("TRUE", "TRUE");
    expect_sys("false | s.radio", "radio");  // any case
    expect_sys("((s.radio))", "radio");
}

TEST(LtlmopLtlSyntax, PrecedenceFromTightestToLoosest) {
    // unary, &, |, ^, ->, <-> (LTLParser/grammar.wi)
    expect_sys("!s.radio & s.carrying", "!radio & carrying");
    expect_sys("!(s.radio & s.carrying)", "!(radio & carrying)");
    expect_sys("s.radio | s.carrying & s.pick_up", "radio | carrying & pick_up");
    expect_sys("(s.radio | s.carrying) & s.pick_up", "(radio | carrying) & pick_up");
    // the printer leaves out the parentheses that this same precedence makes redundant
    expect_sys("s.radio ^ s.carrying | s.pick_up", "radio ^ carrying | pick_up");
    expect_sys("(s.radio ^ s.carrying) | s.pick_up", "(radio ^ carrying) | pick_up");
    expect_sys("s.radio -> s.carrying ^ s.pick_up", "radio -> carrying ^ pick_up");
    expect_sys("(s.radio -> s.carrying) ^ s.pick_up", "(radio -> carrying) ^ pick_up");
    expect_sys("s.radio <-> s.carrying -> s.pick_up", "radio <-> carrying -> pick_up");
    expect_sys("(s.radio <-> s.carrying) -> s.pick_up", "(radio <-> carrying) -> pick_up");
    expect_sys("s.radio = s.carrying & s.pick_up", "radio <-> carrying & pick_up");
    expect_sys("s.radio & s.carrying <-> s.pick_up | s.radio", "radio & carrying <-> pick_up | radio");
}

TEST(LtlmopLtlSyntax, BinaryOperatorsAssociateToTheLeftAndAChainOfImplicationsWarns) {
    const Gr1Spec s = read("--\ns.radio -> s.carrying -> s.pick_up");
    EXPECT_EQ(user(s, Part::SysInit), V{"(radio -> carrying) -> pick_up"});
    bool warned = false;
    for (const auto& w : s.warnings)
        warned = warned || w == "mem/test.spec:2:23: warning: 'a -> b -> c' is read as (a -> b) -> c, as LTLMoP's "
                                "grammar reads it; add parentheses if you mean a -> (b -> c)";
    EXPECT_TRUE(warned);
    expect_sys("s.radio -> (s.carrying -> s.pick_up)", "radio -> (carrying -> pick_up)");
    expect_sys("s.radio <-> s.carrying <-> s.pick_up", "(radio <-> carrying) <-> pick_up");
    expect_sys("s.radio ^ s.carrying ^ s.pick_up", "(radio ^ carrying) ^ pick_up");
}

// ---- names ------------------------------------------------------------------------------

TEST(LtlmopLtlNames, PrefixesAndRegions) {
    expect_only("e.fire | !e.person\n--", Part::EnvInit, {"fire | !person"});
    expect_sys("s.radio & s.pick_up & s.carrying", "radio & pick_up & carrying");
    expect_only("--\nporch", Part::SysInit, {"region = porch"});
    expect_sys("s.kitchen | next(garden)", "region = kitchen | region' = garden");
    expect_only("[]<>(s.hall)\n--", Part::EnvGoals, {"region = hall"});  // an assumption may read the robot's now
}

// LTLMoP's region encoding: porch 00, hall 01, kitchen 10, garden 11 (bit0 most significant).
TEST(LtlmopLtlNames, RegionBits) {
    expect_sys("s.bit0", "region = kitchen | region = garden");
    expect_sys("s.bit1", "region = hall | region = garden");
    // a code reads as its region
    expect_sys("!s.bit0 & s.bit1", "region = hall");
    expect_sys("next(s.bit0 & s.bit1) -> s.carrying & s.bit0",
               "region' = garden -> carrying & (region = kitchen | region = garden)");
    expect_sys("!(s.bit0 | s.bit1)", "!(region = kitchen | region = garden | region = hall | region = garden)");
    expect_only("--\n[](next(s.bit0))", Part::SysTrans, {"region' = kitchen | region' = garden"});
    // three rooms a 00, b 01, c 10: the code 11 is no region
    expect_only("--\n!(s.bit0 & s.bit1)", Part::SysInit, {"TRUE"}, "three_rooms.regions");
    expect_only("--\n[]<>(s.bit0 & !s.bit1)", Part::SysGoals, {"region = c"}, "three_rooms.regions");
    expect_error("--\ns.bit2", "unknown proposition 's.bit2'", 2, 1);
    expect_error("--\nbit0", "the region bit 'bit0' must be written s.bit0", 2, 1);
}

TEST(LtlmopLtlNames, WrongPrefixesAndUnknownNames) {
    expect_error("--\nfire", "'fire' is a sensor", 2, 1);
    expect_error("--\nradio", "'radio' is an action: write s.radio", 2, 1);
    expect_error("--\ncarrying", "'carrying' is a custom proposition: write s.carrying", 2, 1);
    expect_error("--\ns.fire", "'fire' is a sensor", 2, 1);
    expect_error("--\ne.radio", "'radio' is the robot's action, not a sensor", 2, 1);
    expect_error("--\ne.porch", "'porch' is a region, not a sensor", 2, 1);
    expect_error("--\ne.alarm", "'alarm' is a disabled sensor", 2, 1);
    expect_error("--\ns.camera", "'camera' is a disabled action", 2, 1);
    expect_error("--\ns.pillar", "'pillar' is an obstacle", 2, 1);
    expect_error("--\nx.porch", "'x.porch' is not a proposition", 2, 1);
    expect_error("--\ns.a.b", "'s.a.b' is not a proposition", 2, 1);
    expect_error("--\ns.radio & e.fier", "unknown proposition 'e.fier'", 2, 11);
    try {
        (void)read("--\ns.radio & e.fier");
    } catch (const SourceError& e) {
        EXPECT_EQ(e.hint().rfind("did you mean 'e.fire'?", 0), 0U) << e.hint();
    }
    expect_error("--\n[](X(s.radio))", "'X' is not an operator of LTLMoP's LTL", 2, 4);
    expect_error("--\n[](s.radio -> F s.carrying)", "'F' is not an operator of LTLMoP's LTL", 2, 15);
}

// ---- layout: sections, lines, conjuncts, provenance ------------------------------------

TEST(LtlmopLtlLayout, ConjunctsGoToTheirPartsAboveAndBelowTheDashes) {
    const Gr1Spec s = read(
        "# assumptions\n"
        "e.fire   # starts with fire\n"
        "[](e.fire -> next(!e.person))\n"
        "[]<>(!e.fire)\n"
        "\n"
        "  ---  \n"
        "kitchen & !s.radio\n"
        "[](next(e.fire) -> next(s.radio)) & []<>(porch) & s.carrying\n"
        "[]<>garden\n"
        "[](<>(hall))\n");
    EXPECT_EQ(user(s, Part::EnvInit), V{"fire"});
    EXPECT_EQ(user(s, Part::EnvTrans), V{"fire -> !person'"});
    EXPECT_EQ(user(s, Part::EnvGoals), V{"!fire"});
    EXPECT_EQ(user(s, Part::SysInit), (V{"region = kitchen", "!radio", "carrying"}));
    EXPECT_EQ(user(s, Part::SysTrans), V{"fire' -> radio'"});
    EXPECT_EQ(user(s, Part::SysGoals), (V{"region = porch", "region = garden", "region = hall"}));

    const Provenance& init = s.part(Part::EnvInit)[0].provenance;
    EXPECT_EQ(init.pos.line, 2u);
    EXPECT_EQ(init.pos.column, 1u);
    EXPECT_EQ(init.sentence, "e.fire");  // without the comment
    EXPECT_EQ(init.origin, Origin::User);
    // one line, three conjuncts: their columns and indices
    const Provenance& trans = s.part(Part::SysTrans)[0].provenance;
    const Provenance& goal = s.part(Part::SysGoals)[0].provenance;
    const Provenance& custom = s.part(Part::SysInit)[2].provenance;
    for (const Provenance* p : {&trans, &goal, &custom}) {
        EXPECT_EQ(p->pos.line, 8u);
        EXPECT_EQ(p->sentence, "[](next(e.fire) -> next(s.radio)) & []<>(porch) & s.carrying");
    }
    EXPECT_EQ(trans.pos.column, 1u);
    EXPECT_EQ(goal.pos.column, 37u);
    EXPECT_EQ(custom.pos.column, 51u);
    EXPECT_EQ(trans.index, 0u);
    EXPECT_EQ(goal.index, 1u);
    EXPECT_EQ(custom.index, 2u);
    // the topology is added as for structured English
    size_t topology = 0;
    for (const auto& c : s.part(Part::SysTrans)) topology += c.provenance.origin == Origin::Topology ? 1 : 0;
    EXPECT_EQ(topology, 4u);
}

TEST(LtlmopLtlLayout, EitherPartMayBeEmpty) {
    expect_only("--\n[]<>(porch)", Part::SysGoals, {"region = porch"});
    expect_only("[]<>(e.fire)\n-", Part::EnvGoals, {"fire"});
}

TEST(LtlmopLtlLayout, UnusedPropositionsWarn) {
    const Gr1Spec s = read("--\n[]<>(porch)");
    size_t never = 0;
    for (const auto& w : s.warnings) never += w.find("is never used") != std::string::npos ? 1 : 0;
    EXPECT_EQ(never, 5u);  // fire, person, radio, pick_up, carrying
}

TEST(LtlmopLtlLayout, SectionErrors) {
    expect_error("[]<>(porch)", "no line of dashes ('--') separates", 1, 1);
    expect_error("# only a comment\n   []<>(porch)", "no line of dashes", 2, 4);
    expect_error("--\n[]<>(porch)\n--", "a second line of dashes", 3, 1);
}

// ---- GR(1) shapes -------------------------------------------------------------------------

TEST(LtlmopLtlShapes, NextOnlyInsideSafeties) {
    expect_only("--\n[](s.radio -> next(s.radio & !e.fire))", Part::SysTrans, {"radio -> radio' & !fire'"});
    expect_error("--\nnext(s.radio)", "'next' cannot be used in an initial condition", 2, 1);
    expect_error("--\n[]<>(next(porch))", "'next' cannot be used in a goal ([]<>)", 2, 6);
    expect_error("--\n[](next(s.radio & next(s.radio)))", "'next' inside 'next'", 2, 19);
    expect_error("[](next(s.radio))\n--", "'s.radio' is the robot's, so an environment assumption cannot read its next",
                 1, 9);
    expect_error("[](s.radio -> next(hall))\n--", "'hall' is the robot's", 1, 20);
}

TEST(LtlmopLtlShapes, TemporalOperatorsOnlyAtTheTopOfAConjunct) {
    expect_error("--\n<>(porch)", "'<>' alone is not GR(1)", 2, 1);
    expect_error("--\n[](s.radio -> [](s.radio))", "'[]' inside a formula is not GR(1)", 2, 15);
    expect_error("--\n!([](s.radio))", "'[]' inside a formula is not GR(1)", 2, 3);
    expect_error("--\n[](<>(porch) | hall)", "'<>' inside a formula is not GR(1)", 2, 4);
    expect_error("--\n[](s.radio U s.carrying)", "'U' (until) is not a GR(1) operator", 2, 12);
    expect_error("--\n[]<>([]<>(porch))", "'[]' inside a formula is not GR(1)", 2, 6);
}

TEST(LtlmopLtlShapes, SyntaxErrorsAtTheirColumn) {
    expect_error("--\n  [](s.radio')", "a prime (') is not LTLMoP's syntax", 2, 13);
    expect_error("--\ns.radio ; s.carrying", "unexpected character ';'", 2, 9);
    expect_error("--\n[s.radio]", "unexpected '['", 2, 1);
    expect_error("--\n(s.radio & porch", "unbalanced parenthesis: '(' is never closed", 2, 1);
    expect_error("--\ns.radio)", "unbalanced parenthesis: ')' has no matching '('", 2, 8);
    expect_error("--\ns.radio s.carrying", "expected an operator before 's.carrying'", 2, 9);
    expect_error("--\ns.radio &", "expected a formula at the end of the line", 2, 10);
    expect_error("--\n& s.radio", "expected a formula before '&'", 2, 1);
    expect_error("--\n" + std::string(70, '(') + "porch" + std::string(70, ')'), "nested too deeply", 2, 65);
}

// ---- LTLMoP's macros ----------------------------------------------------------------------

// Rooms a 00, b 01, c 10 in a row: the target (sensors sbit0, sbit1) moves like the robot
// and its bits always encode a room.
TEST(LtlmopLtlMacros, FollowSensorConstraintsCopiesTheTopologyOntoTheSensorBits) {
    const Gr1Spec s = read("FOLLOW_SENSOR_CONSTRAINTS\n--", "three_rooms.regions");
    EXPECT_EQ(user(s, Part::EnvTrans), (V{"!sbit0 & !sbit1 -> !sbit0' & !sbit1' | !sbit0' & sbit1'",
                                          "!sbit0 & sbit1 -> !sbit0' & sbit1' | !sbit0' & !sbit1' | sbit0' & !sbit1'",
                                          "sbit0 & !sbit1 -> sbit0' & !sbit1' | !sbit0' & sbit1'",
                                          "!sbit0 & !sbit1 | !sbit0 & sbit1 | sbit0 & !sbit1"}));
    EXPECT_EQ(user(s, Part::EnvInit), V{"!sbit0 & !sbit1 | !sbit0 & sbit1 | sbit0 & !sbit1"});
    ASSERT_TRUE(s.find_variable("sbit0") && s.find_variable("sbit1"));
    EXPECT_EQ(s.variables[*s.find_variable("sbit0")].player, Player::Env);
    bool warned = false;
    for (const auto& w : s.warnings)
        warned = warned ||
                 w.find("the sensors sbit0, sbit1 (the followed target's region bits) are added") != std::string::npos;
    EXPECT_TRUE(warned);
    // LTLMoP's earlier name of the macro, with any spacing
    EXPECT_EQ(user(read("ENVIRONMENT TOPOLOGY\n--", "three_rooms.regions"), Part::EnvTrans), user(s, Part::EnvTrans));
    EXPECT_EQ(user(read("ENVIRONMENT \t TOPOLOGY\n--", "three_rooms.regions"), Part::EnvTrans),
              user(s, Part::EnvTrans));
}

TEST(LtlmopLtlMacros, DeclaredSensorBitsAreUsedAndAFullEncodingNeedsNoValidityConjunct) {
    const std::string block = "FOLLOW_SENSOR_CONSTRAINTS\n--\n[](TARGET_IS_STATIONARY -> STAY_THERE)";
    const Gr1Spec s =
        ltlmop::parse_ltlmop(settings("house.regions", "sbit0, 1\nsbit1, 0\n") + block + "\n", "mem/test.spec", maps);
    EXPECT_EQ(user(s, Part::EnvTrans).size(), 4u);  // 4 regions, 2 bits: every code is a region
    EXPECT_TRUE(user(s, Part::EnvInit).empty());
    EXPECT_EQ(user(s, Part::SysTrans), V{"(sbit0' <-> sbit0) & (sbit1' <-> sbit1) -> region' = region"});
    EXPECT_EQ(s.variables[*s.find_variable("sbit0")].declared_at.line, 20u);  // the declared sensor
}

TEST(LtlmopLtlMacros, MisplacedMacros) {
    expect_error("[](STAY_THERE)\n--", "STAY_THERE is the robot's next move", 1, 4);
    expect_error("--\nSTAY_THERE", "STAY_THERE refers to the next step", 2, 1);
    expect_error("--\n[](next(STAY_THERE))", "STAY_THERE refers to the next step", 2, 9);
    expect_error("[](FOLLOW_SENSOR_CONSTRAINTS)\n--", "'FOLLOW_SENSOR_CONSTRAINTS' must be a conjunct of its own", 1,
                 4);
}

// ---- verdicts against the brute-force reference solver ----------------------------------

bool realizable(const Gr1Spec& spec) {
    SolveOptions o;
    return solve(spec, o).realizable;
}

void expect_verdict(const std::string& block, bool expected, const std::string& regions = "house.regions") {
    SCOPED_TRACE(block);
    const Gr1Spec s = read(block, regions);
    EXPECT_EQ(test::reference_solve(s).realizable(InitSemantics::All), expected);
    EXPECT_EQ(realizable(s), expected);
}

TEST(LtlmopLtlVerdicts, TinySpecsAgreeWithTheReference) {
    expect_verdict("--\n[]<>(porch)\n[]<>(kitchen)", true);
    expect_verdict("--\n[]<>(porch)\n[]<>(kitchen)\n[](!next(hall) & !next(garden))", false);  // no way round
    expect_verdict("[]<>(!e.fire)\n--\n[]<>(porch & !e.fire)\n[](next(e.fire) -> next(s.radio))", true);
    expect_verdict("--\n[]<>(porch & !e.fire)", false);  // the environment may keep the fire on
    // following a target that moves like the robot: catch it whenever it stops
    expect_verdict(
        "FOLLOW_SENSOR_CONSTRAINTS\n--\n"
        "[](next(s.carrying) = TARGET_IS_STATIONARY)\n"
        "[]<>(s.carrying -> (s.bit0 = e.sbit0) & (s.bit1 = e.sbit1))",
        true, "three_rooms.regions");
    // ... but not when room c is closed to the robot
    expect_verdict(
        "FOLLOW_SENSOR_CONSTRAINTS\n--\n"
        "[](next(s.carrying) = TARGET_IS_STATIONARY)\n"
        "[]<>(s.carrying -> (s.bit0 = e.sbit0) & (s.bit1 = e.sbit1))\n"
        "[](!next(c))",
        false, "three_rooms.regions");
}

// ---- LTLMoP's two ltl examples --------------------------------------------------------------

TEST(LtlmopLtlCorpus, BothExamplesAreRealizable) {
    GR1X_REQUIRE_SHARED();
    for (const char* name : {"FollowInLTL/followtest.spec", "ltlworkshop/patrol.spec"}) {
        SCOPED_TRACE(name);
        const Gr1Spec s = ltlmop::read_ltlmop(test::shared_path(std::string("corpora/ltlmop-examples/") + name));
        EXPECT_TRUE(realizable(s));  // EXPECTED.csv: realizable
    }
}

}  // namespace
}  // namespace gr1x
