// The structured-English translator: one test per sentence form, condition phrase and tense
// rule of docs/LTLMOP.md section 2, checking the exact formulas produced.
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
// carrying; regions porch, hall, kitchen, garden of tests/data/ltlmop/house.regions.
const char* const kSettings = R"(# A spec for the translator's tests.
======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
radio, 1
pick_up, 1
camera, 0

CompileOptions:
decompose: False

Customs: # List of custom propositions
carrying

RegionFile: # Relative path of region description file
house.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
fire, 1
person, 1
alarm, 0

======== SPECIFICATION ========

Spec: # Specification in structured English
)";

std::optional<std::string> house(const std::string& path) {
    if (path == "mem/house.regions") return test::read_text(test::source_path("tests/data/ltlmop/house.regions"));
    return std::nullopt;
}

Gr1Spec translate(const std::string& block) {
    return ltlmop::parse_ltlmop(std::string(kSettings) + block + "\n", "mem/test.spec", house);
}

std::vector<std::string> user(const Gr1Spec& s, Part p) {
    std::vector<std::string> out;
    for (const auto& c : s.part(p))
        if (c.provenance.origin == Origin::User) out.push_back(to_string(c.formula, s.variables));
    return out;
}

using V = std::vector<std::string>;

// Only `part` has user conjuncts, and they are `expected`.
void expect_only(const std::string& sentence, Part part, const V& expected) {
    SCOPED_TRACE(sentence);
    const Gr1Spec s = translate(sentence);
    for (const Part p : kAllParts) EXPECT_EQ(user(s, p), p == part ? expected : V{}) << part_name(p);
}

// ---- initial conditions -------------------------------------------------------------

TEST(LtlmopSentences, EnvStartsWithFormula) {
    expect_only("Env starts with fire", Part::EnvInit, {"fire"});
    expect_only("Environment starts with not fire and person", Part::EnvInit, {"!fire & person"});
}

TEST(LtlmopSentences, EnvStartsWithFalseAndTrueGiveOneConjunctPerEnabledSensor) {
    expect_only("Env starts with false", Part::EnvInit, {"!fire", "!person"});
    expect_only("env starts with TRUE", Part::EnvInit, {"fire", "person"});
}

TEST(LtlmopSentences, RobotStartsInRegion) {
    expect_only("Robot starts in porch", Part::SysInit, {"region = porch"});
    expect_only("You start in hall or kitchen", Part::SysInit, {"region = hall | region = kitchen"});
    expect_only("Start in garden", Part::SysInit, {"region = garden"});
}

TEST(LtlmopSentences, RobotStartsWithActions) {
    expect_only("Robot starts with radio and not carrying", Part::SysInit, {"radio & !carrying"});
    expect_only("Robot starts with false", Part::SysInit, {"!radio", "!pick_up", "!carrying"});
    expect_only("Robot starts with true", Part::SysInit, {"radio", "pick_up", "carrying"});
}

TEST(LtlmopSentences, RobotStartsInRegionWithActions) {
    expect_only("Robot starts in porch with false", Part::SysInit,
                {"region = porch", "!radio", "!pick_up", "!carrying"});
    expect_only("Robot starts in kitchen with pick_up", Part::SysInit, {"region = kitchen", "pick_up"});
}

// ---- safety and liveness ------------------------------------------------------------

TEST(LtlmopSentences, AlwaysWrapsEveryPropositionInNext) {
    expect_only("Always not (fire and person)", Part::EnvTrans, {"!(fire' & person')"});
    expect_only("Always porch or hall", Part::SysTrans, {"region' = porch | region' = hall"});
    expect_only("always radio implies pick_up", Part::SysTrans, {"radio' -> pick_up'"});
    expect_only("Always radio iff not carrying", Part::SysTrans, {"radio' <-> !carrying'"});
}

TEST(LtlmopSentences, DoAndSenseAreSafetiesDecidedByTheFirstProposition) {
    expect_only("Do radio", Part::SysTrans, {"radio'"});
    expect_only("Sense fire", Part::EnvTrans, {"fire'"});
    expect_only("Do not kitchen", Part::SysTrans, {"!(region' = kitchen)"});
}

TEST(LtlmopSentences, AlwaysDoAndAlwaysSenseReadAsAlways) {  // LTLMoP rejects these (divergence)
    expect_only("Always do radio", Part::SysTrans, {"radio'"});
    expect_only("Always sense person", Part::EnvTrans, {"person'"});
}

TEST(LtlmopSentences, SymbolOperatorsAreAccepted) {
    expect_only("Always !radio | (pick_up & carrying)", Part::SysTrans, {"!radio' | pick_up' & carrying'"});
    expect_only("Always radio -> pick_up <-> carrying", Part::SysTrans, {"radio' -> pick_up' <-> carrying'"});
}

TEST(LtlmopSentences, LivenessKeywords) {
    expect_only("Visit porch", Part::SysGoals, {"region = porch"});
    expect_only("Go to kitchen", Part::SysGoals, {"region = kitchen"});
    expect_only("Infinitely often do radio", Part::SysGoals, {"radio"});
    expect_only("Infinitely often sense fire", Part::EnvGoals, {"fire"});
    expect_only("infinitely often not person", Part::EnvGoals, {"!person"});
}

TEST(LtlmopSentences, LivenessMayMixAndTakesThePartOfTheFirstProposition) {
    expect_only("Infinitely often fire and porch", Part::EnvGoals, {"fire & region = porch"});
    expect_only("Visit porch and not fire", Part::SysGoals, {"region = porch & !fire"});
}

TEST(LtlmopSentences, GoToAndStayThere) {
    for (const char* s : {"Go to kitchen and stay there", "Visit kitchen and stay", "go to kitchen stay there"}) {
        SCOPED_TRACE(s);
        const Gr1Spec spec = translate(s);
        EXPECT_EQ(user(spec, Part::SysGoals), V{"region = kitchen"});
        EXPECT_EQ(user(spec, Part::SysTrans), V{"region = kitchen -> region' = region"});
    }
}

TEST(LtlmopSentences, StayThereIsTheSameUnderEitherRegionEncoding) {  // LTLMoP: bit form only (divergence)
    for (const char* encoding : {"True", "False"}) {
        SCOPED_TRACE(encoding);
        std::string settings = kSettings;
        settings.replace(settings.find("decompose: False"), 16,
                         std::string("decompose: False\nuse_region_bit_encoding: ") + encoding);
        const Gr1Spec s = ltlmop::parse_ltlmop(settings + "Go to kitchen and stay there\n", "mem/test.spec", house);
        EXPECT_EQ(user(s, Part::SysGoals), V{"region = kitchen"});
        EXPECT_EQ(user(s, Part::SysTrans), V{"region = kitchen -> region' = region"});
        EXPECT_EQ(s.variable_names(), (V{"fire", "person", "radio", "pick_up", "carrying", "region"}));
    }
}

TEST(LtlmopSentences, TrailingPeriodAndInlineCommentAreIgnored) {  // LTLMoP fails on both (divergence)
    expect_only("Visit porch.", Part::SysGoals, {"region = porch"});
    expect_only("Visit porch # the front door", Part::SysGoals, {"region = porch"});
}

TEST(LtlmopSentences, CommasAreSpaces) {  // docs/LTLMOP.md 2.1, step 4
    expect_only("If you are sensing fire, then do radio", Part::SysTrans, {"fire' -> radio'"});
    expect_only("Always not radio, or pick_up", Part::SysTrans, {"!radio' | pick_up'"});
}

TEST(LtlmopSentences, TrueAndFalseInsideAFormulaAreConstants) {  // LTLMoP sets every sensor (divergence)
    expect_only("Env starts with fire or false", Part::EnvInit, {"fire"});
    expect_only("Always true", Part::SysTrans, {"TRUE"});
}

TEST(LtlmopSentences, EnvStartsWithFalseWithoutEnabledSensorsGivesNothing) {
    std::string settings = kSettings;
    settings.replace(settings.find("fire, 1\nperson, 1"), 17, "fire, 0\nperson, 0");
    const Gr1Spec s = ltlmop::parse_ltlmop(settings + "Env starts with false\nVisit porch\n", "mem/test.spec", house);
    EXPECT_TRUE(s.part(Part::EnvInit).empty());
    EXPECT_EQ(user(s, Part::SysGoals), V{"region = porch"});
    EXPECT_EQ(s.part(Part::SysGoals).at(0).provenance.pos.line, 2u);
}

TEST(LtlmopSentences, KeywordsIgnoreCase) {
    expect_only("ALWAYS NOT radio", Part::SysTrans, {"!radio'"});
    expect_only("IF fire THEN do radio", Part::SysTrans, {"fire -> radio'"});
}

// ---- conditionals -------------------------------------------------------------------

TEST(LtlmopConditionals, IfThenSafety) {
    expect_only("If you are sensing person then do radio", Part::SysTrans, {"person' -> radio'"});
    expect_only("If you sensed fire then do not radio", Part::SysTrans, {"fire -> !radio'"});
    expect_only("If you did not activate carrying then always not porch", Part::SysTrans,
                {"!carrying -> !(region' = porch)"});
    expect_only("If you are sensing person then do porch", Part::SysTrans, {"person' -> region' = porch"});
}

TEST(LtlmopConditionals, IfThenEnvironmentSafety) {
    expect_only("If you were in hall then do person", Part::EnvTrans, {"region = hall -> person'"});
    expect_only("If you are sensing fire then do person", Part::EnvTrans, {"fire' -> person'"});
}

TEST(LtlmopConditionals, PresentTenseRobotPropositionInAnAssumptionStaysCurrentWithAWarning) {
    const Gr1Spec s = translate("If you are in porch then do not person");
    EXPECT_EQ(user(s, Part::EnvTrans), V{"region = porch -> !person'"});
    bool warned = false;
    for (const auto& w : s.warnings) warned = warned || w.find("'porch' is the robot's") != std::string::npos;
    EXPECT_TRUE(warned);
}

TEST(LtlmopConditionals, ConditionWithoutPhraseIsCurrent) {
    expect_only("if fire then do radio", Part::SysTrans, {"fire -> radio'"});
    expect_only("Do radio if and only if fire and not person", Part::SysTrans, {"fire & !person <-> radio'"});
}

TEST(LtlmopConditionals, Unless) {
    expect_only("Do radio unless you are sensing fire", Part::SysTrans, {"radio' | fire'"});
    expect_only("Visit porch unless you are sensing fire", Part::SysGoals, {"region = porch | fire"});
}

TEST(LtlmopConditionals, IfAndOnlyIf) {
    expect_only("Do pick_up if and only if you are sensing fire and you are not activating carrying", Part::SysTrans,
                {"fire' & !carrying' <-> pick_up'"});
    expect_only("Do pick_up if and only if you were in porch", Part::SysTrans, {"region = porch <-> pick_up'"});
}

TEST(LtlmopConditionals, ConditionalGoalsAreCurrentInBothTenses) {
    expect_only("if you are sensing fire then visit porch", Part::SysGoals, {"fire -> region = porch"});
    expect_only("if you sensed fire then visit porch", Part::SysGoals, {"fire -> region = porch"});
    expect_only("if you are sensing fire then infinitely often sense person", Part::EnvGoals, {"fire -> person"});
}

TEST(LtlmopConditionals, StayThere) {
    expect_only("If you are activating radio or you were activating radio then stay there", Part::SysTrans,
                {"radio' | radio -> region' = region"});
    expect_only("if you are in hall then stay there", Part::SysTrans, {"region' = hall -> region' = region"});
    expect_only("If you are sensing fire then stay", Part::SysTrans, {"fire' -> region' = region"});
}

// Stay there if and only if C: stay when C holds at the next step, move when it does not
// (LTLMoP's G(C' <-> stay)).
TEST(LtlmopConditionals, StayThereIfAndOnlyIf) {
    expect_only("Stay there if and only if you are sensing fire", Part::SysTrans, {"fire' <-> region' = region"});
    expect_only("stay if and only if you were in hall", Part::SysTrans, {"region = hall <-> region' = region"});
}

// "Do a and do b if and only if C" (LTLMoP's 2011 examples): the repeated keyword is dropped.
TEST(LtlmopConditionals, RepeatedDoAndSenseInOneRequirement) {
    expect_only("Do radio and do pick_up if and only if you are in hall", Part::SysTrans,
                {"region' = hall <-> radio' & pick_up'"});
    expect_only("If you were in hall then do not sense fire", Part::EnvTrans, {"region = hall -> !fire'"});
    expect_only("Always do radio or do not pick_up", Part::SysTrans, {"radio' | !pick_up'"});
    expect_only("Do (do radio) and not (do pick_up)", Part::SysTrans, {"radio' & !pick_up'"});
    expect_only("sense fire and sense person", Part::EnvTrans, {"fire' & person'"});
}

// "R if C" without then: read as "If C then R" (LTLMoP rejects it).
TEST(LtlmopConditionals, RequirementIfCondition) {
    expect_only("Visit kitchen if not fire", Part::SysGoals, {"!fire -> region = kitchen"});
    expect_only("Do radio if you are sensing fire", Part::SysTrans, {"fire' -> radio'"});
    expect_only("Stay there if you are activating radio", Part::SysTrans, {"radio' -> region' = region"});
}

TEST(LtlmopConditionals, GoToAndStayThereUnderACondition) {
    const Gr1Spec s = translate("If you are sensing fire then go to porch and stay there");
    EXPECT_EQ(user(s, Part::SysGoals), V{"fire -> region = porch"});
    EXPECT_EQ(user(s, Part::SysTrans), V{"fire -> (region = porch -> region' = region)"});
}

TEST(LtlmopConditionals, NegativePhraseNegatesItsWholeBody) {
    expect_only("if you are not sensing fire and person then do radio", Part::SysTrans,
                {"!(fire' & person') -> radio'"});
    expect_only("if you are not sensing fire and you are activating pick_up then do radio", Part::SysTrans,
                {"!fire' & pick_up' -> radio'"});
}

TEST(LtlmopConditionals, ParenthesesAroundPhrases) {
    expect_only("if (you are sensing fire or you sensed person) and you are in hall then do radio", Part::SysTrans,
                {"(fire' | person) & region' = hall -> radio'"});
    expect_only("if not you are sensing fire then do radio", Part::SysTrans, {"!fire' -> radio'"});
}

TEST(LtlmopConditionals, Edges) {
    expect_only("if start of fire then do radio", Part::SysTrans, {"!fire & fire' -> radio'"});
    expect_only("if beginning of pick_up then do radio", Part::SysTrans, {"!pick_up & pick_up' -> radio'"});
    expect_only("if end of radio then do pick_up", Part::SysTrans, {"radio & !radio' -> pick_up'"});
    expect_only("if start of fire then do person", Part::EnvTrans, {"!fire & fire' -> person'"});
}

TEST(LtlmopConditionals, TensePhraseBeforeAnEdgeDoesNotMatter) {
    expect_only("if you were activating start of radio then stay there", Part::SysTrans,
                {"!radio & radio' -> region' = region"});
    expect_only("if you are sensing end of fire then do radio", Part::SysTrans, {"fire & !fire' -> radio'"});
}

TEST(LtlmopConditionals, PhrasesIgnoreCase) {  // LTLMoP compares phrases case-sensitively (divergence)
    expect_only("If You are sensing fire then do radio", Part::SysTrans, {"fire' -> radio'"});
}

// Every phrase of the table in docs/LTLMOP.md 2.4, in a safety: present tense is next,
// past tense is current, negative phrases negate.
TEST(LtlmopConditionals, EveryPhraseOfTheTable) {
    struct Row {
        std::vector<std::string> phrases;
        std::string prop;
        bool next;
        bool negative;
    };
    const std::vector<Row> rows = {
        {{"the robot was in", "you were in", "it was in", "was in", "were in"}, "hall", false, false},
        {{"the robot was not in", "you were not in", "it was not in", "was not in", "were not in"},
         "hall",
         false,
         true},
        {{"the robot sensed", "you sensed", "it sensed", "you were sensing", "sensed"}, "fire", false, false},
        {{"the robot did not sense", "you did not sense", "it did not sense", "you were not sensing", "did not sense"},
         "fire",
         false,
         true},
        {{"the robot activated", "you activated", "it activated", "activated", "you were activating"},
         "pick_up",
         false,
         false},
        {{"the robot did not activate", "you did not activate", "it did not activate", "did not activate",
          "you were not activating"},
         "pick_up",
         false,
         true},
        {{"the robot is in", "you are in", "it is in", "is in", "are in"}, "hall", true, false},
        {{"the robot is not in", "you are not in", "it is not in", "is not in", "are not in"}, "hall", true, true},
        {{"the robot is sensing", "you are sensing", "it is sensing", "are sensing", "is sensing"},
         "fire",
         true,
         false},
        {{"the robot is not sensing", "you are not sensing", "it is not sensing", "are not sensing", "is not sensing"},
         "fire",
         true,
         true},
        {{"the robot is activating", "you are activating", "it is activating", "are activating", "is activating"},
         "pick_up",
         true,
         false},
        {{"the robot is not activating", "you are not activating", "it is not activating", "are not activating",
          "is not activating"},
         "pick_up",
         true,
         true},
    };
    for (const auto& row : rows) {
        std::string atom = row.prop == "hall" ? std::string("region = hall") : row.prop;
        if (row.next) atom = row.prop == "hall" ? "region' = hall" : row.prop + "'";
        const std::string cond = row.negative ? (row.prop == "hall" ? "!(" + atom + ")" : "!" + atom) : atom;
        for (const auto& phrase : row.phrases)
            expect_only("If " + phrase + " " + row.prop + " then do radio", Part::SysTrans, {cond + " -> radio'"});
    }
}

// ---- memory macros ------------------------------------------------------------------

TEST(LtlmopMacros, SetAndReset) {
    expect_only("carrying is set on pick_up and reset on radio", Part::SysTrans,
                {"pick_up & !radio -> carrying'", "radio -> !carrying'", "carrying & !radio -> carrying'",
                 "!carrying & !pick_up -> !carrying'"});
}

TEST(LtlmopMacros, SetAndResetReadSensorsNextAndFalseResets) {
    expect_only("carrying is set on fire and reset on false", Part::SysTrans,
                {"fire' -> carrying'", "TRUE", "carrying -> carrying'", "!carrying & !fire' -> !carrying'"});
}

TEST(LtlmopMacros, SetEventIsFoundGreedily) {
    expect_only("carrying is set on pick_up and radio and reset on person", Part::SysTrans,
                {"pick_up & radio & !person' -> carrying'", "person' -> !carrying'", "carrying & !person' -> carrying'",
                 "!carrying & !(pick_up & radio) -> !carrying'"});
}

TEST(LtlmopMacros, Toggle) {
    expect_only("carrying is toggled when you are sensing fire", Part::SysTrans,
                {"carrying & fire' -> !carrying'", "!carrying & fire' -> carrying'", "carrying & !fire' -> carrying'",
                 "!carrying & !fire' -> !carrying'"});
    expect_only("radio is toggled on start of person", Part::SysTrans,
                {"radio & !person & person' -> !radio'", "!radio & !person & person' -> radio'",
                 "radio & !(!person & person') -> radio'", "!radio & !(!person & person') -> !radio'"});
}

TEST(LtlmopMacros, AfterEachTime) {
    const Gr1Spec s = translate("After each time you are sensing fire, visit porch");
    EXPECT_EQ(user(s, Part::SysTrans),
              (V{"m_fire_without_porch' <-> (fire' | m_fire_without_porch) & !(region' = porch)",
                 "!m_fire_without_porch & m_fire_without_porch' -> region' = region"}));
    EXPECT_EQ(user(s, Part::SysGoals), V{"m_fire_without_porch -> region = porch"});
    const auto m = s.find_variable("m_fire_without_porch");
    ASSERT_TRUE(m);
    EXPECT_EQ(s.variables[*m].player, Player::Sys);
    EXPECT_EQ(s.variables[*m].role, VarRole::Memory);
    EXPECT_EQ(s.variables[*m].declared_at.line, 1u);
}

TEST(LtlmopMacros, AtLeastOnce) {
    const Gr1Spec s = translate("If you are sensing fire then visit porch at least once");
    EXPECT_EQ(user(s, Part::SysTrans), V{"m_porch_fire' <-> m_porch_fire | region' = porch"});
    EXPECT_EQ(user(s, Part::SysGoals), V{"fire -> m_porch_fire"});
    EXPECT_EQ(s.variables[*s.find_variable("m_porch_fire")].role, VarRole::Memory);
}

TEST(LtlmopMacros, AtLeastOnceUnderAllMakesOneMemoryPerMember) {
    const Gr1Spec s =
        translate("Group spots is porch, kitchen\nif you are sensing fire then visit all spots at least once");
    EXPECT_EQ(user(s, Part::SysTrans), (V{"m_porch_fire' <-> m_porch_fire | region' = porch",
                                          "m_kitchen_fire' <-> m_kitchen_fire | region' = kitchen"}));
    EXPECT_EQ(user(s, Part::SysGoals), V{"fire -> m_porch_fire & m_kitchen_fire"});
}

TEST(LtlmopMacros, MemoryNamesStayUnique) {
    const Gr1Spec s = translate("After each time fire, visit porch\nAfter each time fire, visit porch");
    EXPECT_TRUE(s.find_variable("m_fire_without_porch"));
    EXPECT_TRUE(s.find_variable("m_fire_without_porch_2"));
}

// ---- groups and quantifiers -----------------------------------------------------------

TEST(LtlmopQuantifiers, AllInAGoalGivesOneGoalPerMember) {
    const Gr1Spec s = translate("Group rooms is porch, hall, kitchen\nVisit all rooms");
    EXPECT_EQ(user(s, Part::SysGoals), (V{"region = porch", "region = hall", "region = kitchen"}));
    for (uint32_t i = 0; i < 3; ++i) {
        EXPECT_EQ(s.part(Part::SysGoals)[i].provenance.pos.line, 2u);
        EXPECT_EQ(s.part(Part::SysGoals)[i].provenance.index, i);
    }
}

TEST(LtlmopQuantifiers, AnyInAGoalGivesTheDisjunction) {
    expect_only("Group rooms are porch, hall, kitchen\nVisit any rooms", Part::SysGoals,
                {"region = porch | region = hall | region = kitchen"});
}

TEST(LtlmopQuantifiers, SingularAliasInACondition) {
    expect_only("Group rooms is porch, hall\nIf you are in any room then do radio", Part::SysTrans,
                {"region' = porch | region' = hall -> radio'"});
    expect_only("Group rooms is porch, hall\nIf you were in all rooms then do radio", Part::SysTrans,
                {"region = porch & region = hall -> radio'"});
}

TEST(LtlmopQuantifiers, AllInASafetyGivesOneConjunctPerMember) {
    expect_only("Group rooms is porch, hall\nAlways not all rooms", Part::SysTrans,
                {"!(region' = porch)", "!(region' = hall)"});
    expect_only("Group rooms is porch, hall\nIf you are sensing fire then do not all rooms", Part::SysTrans,
                {"fire' -> !(region' = porch)", "fire' -> !(region' = hall)"});
}

TEST(LtlmopQuantifiers, ConditionalGoalOverAll) {
    expect_only("Group rooms is porch, hall\nIf you are not activating radio then visit all rooms", Part::SysGoals,
                {"!radio -> region = porch", "!radio -> region = hall"});
}

TEST(LtlmopQuantifiers, RobotStartsInAnyGroup) {
    expect_only("Group docks is porch, garden\nRobot starts in any docks", Part::SysInit,
                {"region = porch | region = garden"});
}

TEST(LtlmopQuantifiers, RobotStartsInAllGroupIsTheConjunction) {
    expect_only("Group docks is porch, garden\nRobot starts in all docks", Part::SysInit,
                {"region = porch & region = garden"});
}

TEST(LtlmopQuantifiers, InsideSetResetAndToggleEvents) {
    expect_only("Group hazards is fire, person\ncarrying is set on any hazards and reset on radio", Part::SysTrans,
                {"(fire' | person') & !radio -> carrying'", "radio -> !carrying'", "carrying & !radio -> carrying'",
                 "!carrying & !(fire' | person') -> !carrying'"});
    expect_only("Group hazards is fire, person\ncarrying is toggled when all hazards", Part::SysTrans,
                {"carrying & fire & person -> !carrying'", "!carrying & fire & person -> carrying'",
                 "carrying & !(fire & person) -> carrying'", "!carrying & !(fire & person) -> !carrying'"});
}

TEST(LtlmopQuantifiers, AnyAtLeastOnceUsesOneMemory) {  // LTLMoP does not implement it (divergence)
    const Gr1Spec s = translate("Group rooms is porch, hall\nif fire then visit any rooms at least once");
    EXPECT_EQ(user(s, Part::SysTrans),
              V{"m_porch_or_hall_fire' <-> m_porch_or_hall_fire | region' = porch | region' = hall"});
    EXPECT_EQ(user(s, Part::SysGoals), V{"fire -> m_porch_or_hall_fire"});
}

TEST(LtlmopQuantifiers, EmptyMembersAreDropped) {
    expect_only("Group rooms is empty\nVisit all rooms", Part::SysGoals, {});
    expect_only("Group rooms is porch, empty\nVisit all rooms", Part::SysGoals, {"region = porch"});
}

TEST(LtlmopQuantifiers, GoToAnyGroupAndStayThere) {  // LTLMoP leaks a placeholder here (divergence)
    const Gr1Spec s = translate("Group rooms is porch, hall\nGo to any rooms and stay there");
    EXPECT_EQ(user(s, Part::SysGoals), V{"region = porch | region = hall"});
    EXPECT_EQ(user(s, Part::SysTrans), V{"region = porch | region = hall -> region' = region"});
}

TEST(LtlmopQuantifiers, GroupsOfSensorsAndActions) {
    expect_only("Group hazards is fire, person\nInfinitely often not any hazards", Part::EnvGoals,
                {"!(fire | person)"});
    expect_only("Group tools is radio, pick_up\nIf you are sensing fire then do all tools", Part::SysTrans,
                {"fire' -> radio'", "fire' -> pick_up'"});
}

// ---- errors of single sentences (the corpus in ltlmop_malformed_test.cpp has more) --------

void expect_error(const std::string& block, const std::string& message, uint32_t line, uint32_t column) {
    SCOPED_TRACE(block);
    try {
        (void)translate(block);
        FAIL() << "accepted";
    } catch (const SourceError& e) {
        EXPECT_NE(e.message().find(message), std::string::npos) << e.what();
        EXPECT_EQ(e.pos().line, line) << e.what();
        EXPECT_EQ(e.pos().column, column) << e.what();
    }
}

TEST(LtlmopSentenceErrors, QuantifiersWhereTheyCannotBeUsed) {
    expect_error("Group hs is fire, person\nEnv starts with all hs", "cannot be used in the environment's initial", 2,
                 17);
    expect_error("Group rooms is porch\nIf fire then always any rooms", "cannot be used in a safety", 2, 21);
    expect_error("Group rooms is porch\nAfter each time fire, visit all rooms",
                 "'all' in the goal of 'After each time'", 2, 29);
}

TEST(LtlmopSentenceErrors, MacroShapes) {
    expect_error("carrying is set on radio", "expected 'and reset on <event>'", 1, 25);
    expect_error("fire is toggled when radio", "'fire' is a sensor, but 'is toggled'", 1, 1);
    expect_error("After each time fire visit porch", "expected a comma", 1, 33);
    expect_error("After each time fire, always radio", "needs a goal", 1, 23);
    expect_error("Visit porch at least once if and only if fire", "cannot be used with 'if and only if'", 1, 1);
    expect_error("Go to stay there", "expected where to go", 1, 7);
    expect_error("Go to porch and stay there now", "expected the sentence to end after 'stay there'", 1, 28);
    expect_error("if you are sensing fire then go to porch and stay there if and only if person",
                 "expected the sentence to end after 'stay there'", 1, 57);
    expect_error("Go to porch and stay there if and only if you are sensing fire",
                 "cannot be used with 'if and only if'", 1, 1);
}

// LTLMoP's error numbers of docs/LTLMOP.md 2.7, one sentence each, at the offending word.
TEST(LtlmopSentenceErrors, UnknownPropositionsInEveryPosition) {
    expect_error("Env starts with smoke", "unknown proposition 'smoke'", 1, 17);                        // 1
    expect_error("Robot starts with smoke", "unknown proposition 'smoke'", 1, 19);                      // 1
    expect_error("Always smoke", "unknown proposition 'smoke'", 1, 8);                                  // 2
    expect_error("Infinitely often smoke", "unknown proposition 'smoke'", 1, 18);                       // 4
    expect_error("If you are sensing smoke then do radio", "unknown proposition 'smoke'", 1, 20);       // 8
    expect_error("carrying is set on smoke and reset on radio", "unknown proposition 'smoke'", 1, 20);  // 9
    expect_error("carrying is set on radio and reset on smoke", "unknown proposition 'smoke'", 1, 39);  // 10
    expect_error("carrying is toggled when smoke", "unknown proposition 'smoke'", 1, 26);
    expect_error("smoke is set on radio and reset on fire", "unknown proposition 'smoke'", 1, 1);
}

TEST(LtlmopSentenceErrors, GoalsOfTheEnvironmentWhereTheRobotsAreNeeded) {  // 14 / 15
    expect_error("After each time radio, infinitely often sense person",
                 "'person' is a sensor, but 'After each time' needs a goal of the robot", 1, 47);
    expect_error("If fire then infinitely often sense person at least once",
                 "'person' is a sensor, but 'at least once' needs a goal of the robot", 1, 37);
    expect_error("If fire then radio", "cannot tell what kind of requirement 'radio' is", 1, 14);  // 13
    expect_error("Visit porch unless", "expected a condition next to 'unless'", 1, 13);            // 6
}

TEST(LtlmopSentenceErrors, EmptyParts) {
    expect_error("Visit", "expected a proposition after 'Visit'", 1, 6);
    expect_error("If then do radio", "expected a condition next to 'then'", 1, 4);
    expect_error("Robot starts in", "expected a region after 'in'", 1, 14);
    expect_error("Robot starts in porch with", "expected the robot's initial actions", 1, 27);
    expect_error("Group rooms is porch hall", "is not one name", 1, 16);
    expect_error("Visit rooms", "unknown proposition 'rooms'", 1, 7);
    expect_error("Group rooms is porch\nVisit rooms", "'rooms' is a group", 2, 7);
    expect_error("Visit Porch", "unknown proposition 'Porch'", 1, 7);
}

// ---- provenance, topology and the model -------------------------------------------------

TEST(LtlmopProvenance, LinesCountCommentsAndBlanksAndEveryConjunctIsTraced) {
    const Gr1Spec s = translate("# comment\n\nEnv starts with false\n  Visit porch\n\nAlways not radio");
    const auto& init = s.part(Part::EnvInit);
    ASSERT_EQ(init.size(), 2u);
    EXPECT_EQ(init[1].provenance.pos.line, 3u);
    EXPECT_EQ(init[1].provenance.pos.column, 1u);
    EXPECT_EQ(init[1].provenance.pos.file, "mem/test.spec");
    EXPECT_EQ(init[1].provenance.index, 1u);
    EXPECT_EQ(init[1].provenance.sentence, "Env starts with false");
    EXPECT_EQ(init[1].provenance.origin, Origin::User);
    EXPECT_EQ(init[1].provenance.part, Part::EnvInit);
    const auto& goal = s.part(Part::SysGoals).at(0);
    EXPECT_EQ(goal.provenance.pos.line, 4u);
    EXPECT_EQ(goal.provenance.sentence, "Visit porch");
    EXPECT_EQ(s.part(Part::SysTrans).at(0).provenance.pos.line, 6u);
}

TEST(LtlmopProvenance, TopologyHasOneConjunctPerRegion) {
    const Gr1Spec s = translate("");
    std::vector<std::string> topo;
    for (const auto& c : s.part(Part::SysTrans)) {
        EXPECT_EQ(c.provenance.origin, Origin::Topology);
        EXPECT_EQ(c.provenance.pos.file, "mem/house.regions");
        topo.push_back(c.provenance.region + ": " + to_string(c.formula, s.variables));
    }
    EXPECT_EQ(topo, (V{"porch: region = porch -> region' = porch | region' = hall | region' = garden",
                       "hall: region = hall -> region' = hall | region' = porch | region' = kitchen",
                       "kitchen: region = kitchen -> region' = kitchen | region' = hall | region' = garden",
                       "garden: region = garden -> region' = garden | region' = porch | region' = kitchen"}));
}

TEST(LtlmopProvenance, VariablesWorkspaceAndSettings) {
    const Gr1Spec s = translate("Visit porch");
    EXPECT_EQ(s.variable_names(), (V{"fire", "person", "radio", "pick_up", "carrying", "region"}));
    EXPECT_EQ(s.variables[0].role, VarRole::Sensor);
    EXPECT_EQ(s.variables[0].player, Player::Env);
    EXPECT_EQ(s.variables[2].role, VarRole::Action);
    EXPECT_EQ(s.variables[4].role, VarRole::Custom);
    EXPECT_EQ(s.variables[4].player, Player::Sys);
    EXPECT_EQ(s.variables[0].declared_at.line, 19u);
    EXPECT_EQ(s.variables[5].role, VarRole::Location);
    EXPECT_EQ(s.variables[5].labels, (V{"porch", "hall", "kitchen", "garden"}));
    ASSERT_TRUE(s.workspace);
    EXPECT_EQ(s.workspace->location_var, 5u);
    EXPECT_EQ(s.workspace->pieces.size(), 4u);
    EXPECT_EQ(s.workspace->regions.size(), 5u) << "the four regions and the pillar (an obstacle, drawn)";
    EXPECT_EQ(s.init, InitSemantics::All);
    EXPECT_EQ(s.format, InputFormat::Ltlmop);
    EXPECT_EQ(s.source, "mem/test.spec");
    EXPECT_NO_THROW(validate(s, false));
}

TEST(LtlmopProvenance, UnusedPropositionsAreWarnedAbout) {
    const Gr1Spec s = translate("Visit porch");
    bool warned = false;
    for (const auto& w : s.warnings) warned = warned || w.find("sensor 'fire' is never used") != std::string::npos;
    EXPECT_TRUE(warned);
}

// The verdicts of the new sentence forms on tiny specs: the brute-force reference and the
// solver agree, and each pair differs in the one sentence that decides it.
void expect_verdict(const std::string& block, bool expected) {
    SCOPED_TRACE(block);
    const Gr1Spec s = translate(block);
    EXPECT_EQ(test::reference_solve(s).realizable(InitSemantics::All), expected);
    EXPECT_EQ(solve(s, SolveOptions{}).realizable, expected);
}

TEST(LtlmopSentenceVerdicts, NewFormsAgreeWithTheReference) {
    // stay iff fire: with fire off the robot must move, so it cannot keep to the porch
    expect_verdict("Robot starts in porch\nStay there if and only if you are sensing fire\nAlways porch", false);
    expect_verdict("Robot starts in porch\nIf you are sensing fire then stay there\nAlways porch", true);
    // ... and when the fire is off now and then it can go round to the kitchen
    expect_verdict("Infinitely often not fire\nStay there if and only if you are sensing fire\nVisit kitchen", true);
    expect_verdict("Stay there if and only if you are sensing fire\nVisit kitchen", false);
    // in the hall both actions, but never the radio: the hall is closed
    expect_verdict("Do radio and do pick_up if and only if you are in hall\nAlways not radio\nVisit hall", false);
    expect_verdict("Do radio and do pick_up if and only if you are in hall\nAlways not radio\nVisit kitchen", true);
    // the assumption "after the hall, no fire" is what makes the goal reachable
    expect_verdict("If you were in hall then do not sense fire\nVisit hall and not fire", true);
    expect_verdict("Visit hall and not fire", false);
    // R if C
    expect_verdict("Visit kitchen if fire\nAlways not kitchen", false);
    expect_verdict("Visit kitchen if fire\nInfinitely often not fire\nAlways not kitchen", true);
}

}  // namespace
}  // namespace gr1x
