// The malformed-input corpus of tests/data/ltlmop/malformed/: every file must be rejected
// with a SourceError that names the right file, line and column and says what is wrong.
// (Lines inside the Spec block count from the `Spec:` header, as LTLMoP numbers them.)
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include "spec/ltlmop/ltlmop_reader.h"
#include "tests/support/paths.h"

namespace gr1x {
namespace {

struct Case {
    const char* spec;     // file under tests/data/ltlmop/malformed/
    const char* where;    // the file the error must name
    const char* message;  // a substring of the message
    uint32_t line;        // 0: the whole file
    uint32_t column;      // 0: no column
};

const Case kCases[] = {
    {"unknown_proposition.spec", "unknown_proposition.spec", "unknown proposition 'porhc'", 2, 7},
    {"mixed_safety.spec", "mixed_safety.spec", "cannot mix the environment's and the robot's", 1, 17},
    {"next_in_goal.spec", "next_in_goal.spec", "cannot be used in a goal", 1, 4},
    {"stay_in_after_each_time.spec", "stay_in_after_each_time.spec", "'stay there' cannot be used in 'After each time'",
     1, 39},
    {"unbalanced_open.spec", "unbalanced_open.spec", "'(' is never closed", 1, 8},
    {"unbalanced_close.spec", "unbalanced_close.spec", "')' has no matching '('", 1, 13},
    {"group_before_definition.spec", "group_before_definition.spec", "no group 'rooms' is defined before this line", 1,
     11},
    {"unknown_form.spec", "unknown_form.spec", "not in a known form", 1, 1},
    {"disabled_sensor.spec", "disabled_sensor.spec", "'alarm' is a disabled sensor", 1, 12},
    {"disabled_action.spec", "disabled_action.spec", "'camera' is a disabled action", 1, 4},
    {"any_in_safety.spec", "any_in_safety.spec", "cannot be used in a safety", 2, 8},
    {"region_in_env_init.spec", "region_in_env_init.spec", "may only use sensors", 1, 17},
    {"sensor_in_robot_start.spec", "sensor_in_robot_start.spec", "may only use actions and custom propositions", 1, 19},
    {"stay_goal_of_a_sensor.spec", "stay_goal_of_a_sensor.spec", "needs a goal of the robot", 1, 7},
    {"set_a_sensor.spec", "set_a_sensor.spec", "'fire' is a sensor, but 'is set on'", 1, 1},
    {"locative_phrase.spec", "locative_phrase.spec",
     "the locative phrase 'near porch' needs LTLMoP's decomposition of the map", 1, 7},
    {"obstacle_used.spec", "obstacle_used.spec", "'pillar' is an obstacle", 1, 7},
    {"boundary_used.spec", "boundary_used.spec", "'boundary' is the boundary of the workspace", 1, 7},
    {"edge_of_two_propositions.spec", "edge_of_two_propositions.spec", "takes exactly one proposition", 1, 13},
    {"if_without_then.spec", "if_without_then.spec", "'if' without 'then'", 1, 1},
    {"robot_edge_in_assumption.spec", "robot_edge_in_assumption.spec", "cannot be used in an environment assumption", 1,
     13},
    {"unexpected_character.spec", "unexpected_character.spec", "unexpected character ';'", 1, 12},
    {"period_inside.spec", "period_inside.spec", "unexpected '.'", 1, 12},
    {"nested_too_deeply.spec", "nested_too_deeply.spec", "nested too deeply", 1, 72},
    {"two_quantifiers.spec", "two_quantifiers.spec", "only one 'all' or 'any'", 2, 20},
    {"group_defined_twice.spec", "group_defined_twice.spec", "already defined on line 1", 2, 7},
    {"unresolvable_requirement.spec", "unresolvable_requirement.spec", "cannot tell what kind of requirement", 1, 14},
    {"missing_operator.spec", "missing_operator.spec", "expected 'and' or 'or' before 'hall'", 1, 13},
    {"robot_starts_at.spec", "robot_starts_at.spec", "expected 'in <region>' or 'with <actions>'", 1, 14},
    {"unsupported_parser.spec", "unsupported_parser.spec", "parser 'slurp' is not supported yet", 11, 1},
    {"region_split_in_pieces.spec", "region_split_in_pieces.spec", "mapped to 2 pieces (p1, p2)", 26, 1},
    {"others_not_empty.spec", "others_not_empty.spec", "gives 'others' (free space no region covers) the pieces p2", 30,
     1},
    {"missing_region_file.spec", "missing_region_file.spec", "the region file '", 16, 1},
    {"sensor_without_flag.spec", "sensor_without_flag.spec", "expected '<name>, 0' or '<name>, 1', found 'fire 1'", 19,
     1},
    {"declared_twice.spec", "declared_twice.spec", "proposition 'radio' is declared twice: as an action at ", 19, 1},
    {"region_and_sensor.spec", "region_and_sensor.spec", "'porch' is both a region and a sensor", 19, 1},
    {"locative_region_in_mapping.spec", "locative_region_in_mapping.spec",
     "RegionMapping has the locative area 'near$porch$50'", 30, 1},
    {"shared_piece.spec", "shared_piece.spec", "regions 'hall' and 'kitchen' share the piece p3 (they overlap)", 28, 1},
    {"mapping_unknown_region.spec", "mapping_unknown_region.spec",
     "RegionMapping names 'cellar', which is not a region of", 30, 1},
    {"mapping_missing_region.spec", "mapping_missing_region.spec", "region 'kitchen' has no RegionMapping entry", 26,
     1},
    {"mapping_lists_twice.spec", "mapping_lists_twice.spec", "RegionMapping lists 'porch' twice", 29, 1},
    {"bad_json.spec", "bad_json.regions", "not valid JSON: unexpected ','; expected string literal", 71, 24},
    {"huge_number.spec", "huge_number.regions", "the Regions data is not valid JSON: a number is too large", 38, 13},
    {"unknown_transition_region.spec", "unknown_transition_region.regions", "unknown region 'kitchn' in Transitions",
     201, 6},
    {"unknown_obstacle.spec", "unknown_obstacle.regions", "unknown region 'shed' in Obstacles", 13, 1},
    {"only_boundary.spec", "only_boundary.regions", "no region the robot can be in", 1, 0},
    {"legacy_bad_vertices.spec", "legacy_bad_vertices.regions", "must be at least 3 (x, y) pairs", 2, 1},
    {"duplicate_region.spec", "duplicate_region.regions", "region 'Porch' is defined twice", 3, 1},
    {"json_bad_type.spec", "json_bad_type.regions", "'type' must be \"poly\" or \"rect\"", 2, 3},
    {"json_duplicate_on_one_line.spec", "json_duplicate_on_one_line.regions", "region 'PORCH' is defined twice", 2,
     153},
    {"no_spec_block.spec", "no_spec_block.spec", "the SPECIFICATION section has no 'Spec:' block", 23, 1},
    {"crossing_outline.spec", "crossing_outline.regions",
     "region 'bowtie' cannot be decomposed: its outline crosses itself", 48, 9},
    {"far_vertex.spec", "far_vertex.regions", "region 'far' has a vertex beyond 1e9", 48, 9},
    {"empty.spec", "empty.spec", "the file is empty", 0, 0},
    {"binary.spec", "binary.spec", "not a text file", 2, 2},
    {"binary_without_nul.spec", "binary_without_nul.spec", "text before the first header", 1, 1},
    {"no_specification_section.spec", "no_specification_section.spec", "no 'SPECIFICATION' section", 0, 0},
    {"no_region_file.spec", "no_region_file.spec", "names no region file", 0, 0},
};

std::string dir() { return test::source_path("tests/data/ltlmop/malformed"); }

class LtlmopMalformed : public ::testing::TestWithParam<Case> {};

TEST_P(LtlmopMalformed, IsRejectedWithItsPosition) {
    const Case& c = GetParam();
    const std::string path = dir() + "/" + c.spec;
    try {
        (void)ltlmop::read_ltlmop(path);
        FAIL() << c.spec << " was accepted";
    } catch (const SourceError& e) {
        EXPECT_NE(e.message().find(c.message), std::string::npos) << e.what();
        EXPECT_EQ(std::filesystem::path(e.pos().file).filename().string(), c.where) << e.what();
        EXPECT_EQ(e.pos().line, c.line) << e.what();
        EXPECT_EQ(e.pos().column, c.column) << e.what();
    }
}

INSTANTIATE_TEST_SUITE_P(Corpus, LtlmopMalformed, ::testing::ValuesIn(kCases), [](const auto& param_info) {
    std::string name = std::filesystem::path(param_info.param.spec).stem().string();
    for (char& ch : name)
        if (ch == '-') ch = '_';
    return name;
});

TEST(LtlmopMalformedCorpus, EveryFileIsListed) {
    std::set<std::string> listed;
    for (const Case& c : kCases) {
        listed.insert(c.spec);
        if (std::string(c.where) != c.spec) listed.insert(c.where);
    }
    for (const auto& entry : std::filesystem::directory_iterator(dir()))
        EXPECT_EQ(listed.count(entry.path().filename().string()), 1u) << entry.path();
    EXPECT_GE(std::size(kCases), 30u);  // issue 2: at least 30 malformed inputs
}

// Both declarations are named with file:line:column, the earlier first.
TEST(LtlmopMalformedCorpus, DeclaredTwiceNamesBothDeclarations) {
    const std::string path = dir() + "/declared_twice.spec";
    try {
        (void)ltlmop::read_ltlmop(path);
        FAIL();
    } catch (const SourceError& e) {
        EXPECT_EQ(e.message(), "proposition 'radio' is declared twice: as an action at " + path +
                                   ":5:1 and as a sensor at " + path + ":19:1")
            << e.what();
    }
}

TEST(LtlmopMalformedCorpus, HintsNameTheNearestPropositionAndTheLaterDefinition) {
    try {
        (void)ltlmop::read_ltlmop(dir() + "/unknown_proposition.spec");
        FAIL();
    } catch (const SourceError& e) {
        EXPECT_NE(e.hint().find("did you mean 'porch'?"), std::string::npos) << e.what();
        EXPECT_NE(e.hint().find("Spec line 2 is line 27 of the file"), std::string::npos) << e.what();
    }
    try {
        (void)ltlmop::read_ltlmop(dir() + "/group_before_definition.spec");
        FAIL();
    } catch (const SourceError& e) {
        EXPECT_NE(e.hint().find("it is defined on line 2"), std::string::npos) << e.what();
    }
    try {  // a sentence in no known form names its first word and lists every form
        (void)ltlmop::read_ltlmop(dir() + "/unknown_form.spec");
        FAIL();
    } catch (const SourceError& e) {
        EXPECT_NE(e.message().find("(it starts with 'Please')"), std::string::npos) << e.what();
        for (const char* form : {"'Env starts with ...'", "'Robot starts in <region> with ...'",
                                 "'Always/Do/Sense ...'", "'Visit/Go to/Infinitely often ...'",
                                 "'Go to <region> and stay there'", "'If <condition> then <requirement>'",
                                 "'<requirement> unless <condition>'", "'<requirement> if and only if <condition>'",
                                 "'Group <name> is a, b, c'", "'<p> is set on <event> and reset on <event>'",
                                 "'<p> is toggled when <event>'", "'After each time <condition>, visit <goal>'"})
            EXPECT_NE(e.hint().find(form), std::string::npos) << form << ": " << e.what();
    }
    try {
        (void)ltlmop::read_ltlmop(dir() + "/missing_region_file.spec");
        FAIL();
    } catch (const SourceError& e) {
        EXPECT_NE(e.message().find("malformed/nowhere.regions"), std::string::npos) << e.what();
    }
}

// A 1 MB line (written at run time rather than kept in the repository).
TEST(LtlmopMalformedCorpus, MegabyteLineIsRejectedQuickly) {
    const auto tmp = std::filesystem::temp_directory_path() / ("gr1x_ltlmop_long_" + std::to_string(::getpid()));
    std::filesystem::create_directories(tmp);
    std::filesystem::copy_file(test::source_path("tests/data/ltlmop/house.regions"), tmp / "house.regions",
                               std::filesystem::copy_options::overwrite_existing);
    std::string line = "Visit porch";
    while (line.size() < (1u << 20)) line += " or porch";
    {
        std::ofstream out(tmp / "long.spec");
        out << "=== SETTINGS ===\nRegionFile:\nhouse.regions\nCompileOptions:\ndecompose: False\n"
               "=== SPECIFICATION ===\nSpec:\n# a long line follows\n"
            << line << "\n";
    }
    try {
        (void)ltlmop::read_ltlmop((tmp / "long.spec").string());
        FAIL();
    } catch (const SourceError& e) {
        EXPECT_NE(e.message().find("the sentence is too long"), std::string::npos) << e.what();
        EXPECT_EQ(e.pos().line, 2u);
        EXPECT_EQ(e.pos().column, 1u);
    }
    // The same line in a comment is fine.
    {
        std::ofstream out(tmp / "long_comment.spec");
        out << "=== SETTINGS ===\nRegionFile:\nhouse.regions\nCompileOptions:\ndecompose: False\n"
               "=== SPECIFICATION ===\nSpec:\n# "
            << line << "\nVisit porch\n";
    }
    EXPECT_EQ(ltlmop::read_ltlmop((tmp / "long_comment.spec").string()).part(Part::SysGoals).size(), 1u);
    std::filesystem::remove_all(tmp);
}

}  // namespace
}  // namespace gr1x

namespace gr1x {
namespace {

// Random edits of valid specs and maps: every outcome is a spec or a SourceError, never
// another exception or a crash (run under the sanitizers too).
TEST(LtlmopMalformedCorpus, RandomMutationsNeverCrash) {
    const std::string regions = test::read_text(test::source_path("examples/hallway/hallway.regions"));
    std::vector<std::string> seeds;
    for (const char* f : {"hallway_livelock.spec", "hallway_deadlock.spec", "hallway_patrol.spec"})
        seeds.push_back(test::read_text(test::source_path("examples/hallway/" + std::string(f))));
    seeds.back() +=
        "Group rooms is dock, lab\nIf you were activating start of horn then visit all rooms\n"
        "After each time you are sensing crowd, visit any rooms\nparcel is toggled when end of crowd\n";
    const std::vector<std::string> pieces = {
        " ",     "(",    ")",    ",",     ".",        "#",        "\n",        "\t",
        "=",     ":",    "!",    "&",     "|",        "->",       "<->",       "and",
        "not",   "all ", "any ", "if ",   " then ",   "stay",     "start of ", "you are sensing ",
        "crowd", "door", "\"",   "[",     "]",        "{",        "}",         "1",
        "-",     "\x01", "\xff", "Spec:", "Regions:", "=== X ==="};
    std::mt19937 rng(12345);
    const auto mutate = [&](std::string s) {
        const int edits = 1 + static_cast<int>(rng() % 4);
        for (int k = 0; k < edits && !s.empty(); ++k) {
            const size_t at = rng() % s.size();
            const std::string& piece = pieces[rng() % pieces.size()];
            switch (rng() % 3) {
                case 0: s.erase(at, 1 + rng() % 8); break;
                case 1: s.insert(at, piece); break;
                default: s.replace(at, 1 + rng() % 3, piece); break;
            }
        }
        return s;
    };
    size_t accepted = 0;
    size_t rejected = 0;
    for (int round = 0; round < 3000; ++round) {
        const std::string spec = round % 3 == 0 ? seeds[rng() % seeds.size()] : mutate(seeds[rng() % seeds.size()]);
        const std::string map = round % 3 == 0 ? mutate(regions) : regions;
        try {
            const Gr1Spec s = ltlmop::parse_ltlmop(spec, "fuzz/x.spec", [&](const std::string& path) {
                return path == "fuzz/hallway.regions" ? std::optional<std::string>(map) : std::nullopt;
            });
            EXPECT_NO_THROW(validate(s, false));
            ++accepted;
        } catch (const SourceError&) {
            ++rejected;
        }
    }
    EXPECT_GT(accepted, 0u);
    EXPECT_GT(rejected, 0u);
}

}  // namespace
}  // namespace gr1x
