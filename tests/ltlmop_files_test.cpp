// The file readers of the LTLMoP front end: the generic section/header/data format, the
// .spec settings, and the .regions file (JSON and legacy), with adjacency and topology.
#include <gtest/gtest.h>

#include "spec/ltlmop/map_workspace.h"
#include "spec/ltlmop/region_list.h"
#include "spec/ltlmop/regions_file.h"
#include "spec/ltlmop/section_file.h"
#include "spec/ltlmop/spec_file.h"
#include "spec/ltlmop/topology.h"
#include "tests/support/paths.h"

namespace gr1x::ltlmop {
namespace {

std::vector<std::string> texts(const Header& h) {
    std::vector<std::string> out;
    for (const auto& d : h.data) out.push_back(d.text);
    return out;
}

using V = std::vector<std::string>;

TEST(LtlmopSectionFile, SectionsHeadersAndData) {
    const SectionFile f = parse_section_file(
        "# file comment\n\n=== ONE ===\nA: # a comment\n  x, 1\n# skipped\n\ny\nB:\nz\n==TWO==\nA:\nw\n", "f");
    ASSERT_EQ(f.sections.size(), 2u);
    EXPECT_EQ(f.sections[0].title, "ONE");
    EXPECT_EQ(f.sections[1].title, "TWO");
    const Header* a = f.sections[0].find("A");
    ASSERT_NE(a, nullptr);
    EXPECT_EQ(texts(*a), (V{"x, 1", "y"}));
    EXPECT_EQ(a->data[0].line, 5u);
    EXPECT_EQ(a->data[0].indent, 2u);
    EXPECT_EQ(texts(*f.sections[0].find("B")), V{"z"});
    EXPECT_EQ(texts(*f.find("two")->find("A")), V{"w"});
    EXPECT_EQ(f.sections[0].find("a"), nullptr);  // header names are case-sensitive
}

TEST(LtlmopSectionFile, FileWithoutSectionsIsOneSection) {
    const SectionFile f = parse_section_file("Regions:\na\nb\n", "r");
    ASSERT_EQ(f.sections.size(), 1u);
    EXPECT_EQ(f.sections[0].title, "");
    EXPECT_EQ(texts(*f.find_header("Regions")), (V{"a", "b"}));
}

TEST(LtlmopSectionFile, SpecBlockKeepsCommentsAndBlanksButNotTrailingBlanks) {
    const SectionFile f = parse_section_file("Spec: # structured English\n# c\n\n   Visit porch\n\n\n", "s");
    EXPECT_EQ(texts(*f.find_header("Spec")), (V{"# c", "", "Visit porch"}));
}

TEST(LtlmopSectionFile, HeaderLikeLineEndsTheSpecBlock) {
    const SectionFile f = parse_section_file("Spec:\nVisit porch\nNote:\nVisit deck\n", "s");
    EXPECT_EQ(texts(*f.find_header("Spec")), V{"Visit porch"});
    EXPECT_EQ(texts(*f.find_header("Note")), V{"Visit deck"});
}

TEST(LtlmopSectionFile, CrLfLineEndings) {
    const SectionFile f = parse_section_file("=== S ===\r\nA:\r\nx\r\n", "s");
    EXPECT_EQ(texts(*f.find("S")->find("A")), V{"x"});
}

// Lines end as Python's universal newlines end them; a UTF-8 byte order mark is skipped.
TEST(LtlmopSectionFile, CrOnlyMixedLineEndingsAndByteOrderMark) {
    for (const char* text : {"=== S ===\rA:\rx\r\rB:\ry", "\xEF\xBB\xBF=== S ===\nA:\r\nx\r\rB:\ny\n"}) {
        const SectionFile f = parse_section_file(text, "s");
        ASSERT_EQ(f.sections.size(), 1u) << text;
        EXPECT_EQ(texts(*f.find("S")->find("A")), V{"x"});
        const Header* b = f.find("S")->find("B");
        ASSERT_NE(b, nullptr);
        EXPECT_EQ(texts(*b), V{"y"});
        EXPECT_EQ(b->line, 5u);  // "\r\r" is two line ends, "\r\n" one
    }
}

TEST(LtlmopSectionFile, NulByteIsReportedAtItsLineAndColumn) {
    try {
        (void)parse_section_file(std::string_view("A:\rab\0c\n", 9), "s");
        FAIL();
    } catch (const SourceError& e) {
        EXPECT_EQ(e.pos().line, 2u);
        EXPECT_EQ(e.pos().column, 3u);
        EXPECT_NE(e.message().find("NUL byte"), std::string::npos);
    }
}

TEST(LtlmopSectionFile, DataBeforeAnyHeaderIsAnError) {
    try {
        (void)parse_section_file("# c\nstray\nA:\n", "s");
        FAIL();
    } catch (const SourceError& e) {
        EXPECT_EQ(e.pos().line, 2u);
        EXPECT_NE(e.message().find("text before the first header"), std::string::npos);
    }
}

const char* const kSpec = R"(======== SETTINGS ========

Actions: # ...
radio, 1
drop,0

CompileOptions:
decompose: yes
convexify: T
PARSER :  Structured
nonsense

Customs:
memo

RegionFile:
maps/../house.regions

Sensors:
fire , 1

======== SPECIFICATION ========

RegionMapping:
porch = p1
others =

Spec: # Specification in structured English
# one
Visit porch
)";

TEST(LtlmopSpecFile, SettingsAndSpecification) {
    const SpecFile f = parse_spec_file(kSpec, "dir/x.spec");
    ASSERT_EQ(f.actions.size(), 2u);
    EXPECT_EQ(f.actions[0].name, "radio");
    EXPECT_TRUE(f.actions[0].enabled);
    EXPECT_EQ(f.actions[1].name, "drop");
    EXPECT_FALSE(f.actions[1].enabled);
    EXPECT_EQ(f.actions[1].pos.line, 5u);
    ASSERT_EQ(f.sensors.size(), 1u);
    EXPECT_EQ(f.sensors[0].name, "fire");
    ASSERT_EQ(f.customs.size(), 1u);
    EXPECT_EQ(f.customs[0].name, "memo");
    EXPECT_FALSE(f.options.decompose);  // only true, t and 1 are true
    EXPECT_TRUE(f.options.convexify);
    EXPECT_EQ(f.options.parser, "structured");
    EXPECT_TRUE(f.options.use_region_bit_encoding);  // defaults
    EXPECT_FALSE(f.options.fastslow);
    EXPECT_EQ(f.options.synthesizer, "jtlv");
    EXPECT_EQ(region_file_path(f), "dir/house.regions");
    ASSERT_EQ(f.region_mapping.size(), 2u);
    EXPECT_EQ(f.region_mapping[0].region, "porch");
    EXPECT_EQ(f.region_mapping[0].pieces, V{"p1"});
    EXPECT_TRUE(f.region_mapping[1].pieces.empty());
    ASSERT_EQ(f.spec.size(), 2u);
    EXPECT_EQ(f.spec[1].text, "Visit porch");
    EXPECT_EQ(f.spec[1].number, 2u);
    EXPECT_EQ(f.spec[1].file_line, 30u);
}

TEST(LtlmopSpecFile, DefaultsWithoutCompileOptions) {
    const SpecFile f = parse_spec_file("=== SETTINGS ===\nRegionFile:\nm.regions\n=== SPECIFICATION ===\nSpec:\n", "s");
    EXPECT_TRUE(f.options.decompose);
    EXPECT_TRUE(f.options.convexify);
    EXPECT_EQ(f.options.parser, "structured");
    EXPECT_TRUE(f.spec.empty());
    EXPECT_FALSE(f.has_region_mapping);
}

TEST(LtlmopSpecFile, OtherHeadersAreIgnored) {  // CurrentConfigName, and keys of older files (Taxi.spec)
    const SpecFile f = parse_spec_file(
        "=== SETTINGS ===\nCurrentConfigName:\nBasic Simulation\ncurrentExperimentName:\ntaxi\nSensors:\n"
        "RedLight,1\nRegionFile:\nm.regions\n=== SPECIFICATION ===\nSpec:\nVisit porch\n",
        "s");
    ASSERT_EQ(f.sensors.size(), 1u);
    EXPECT_EQ(f.sensors[0].name, "RedLight");
    EXPECT_TRUE(f.sensors[0].enabled);
    EXPECT_EQ(region_file_path(f), "m.regions");
    ASSERT_EQ(f.spec.size(), 1u);
    EXPECT_EQ(f.spec[0].file_line, 12u);
}

TEST(LtlmopSpecFile, LineNumbersOfTheSharedCounterExample) {
    GR1X_REQUIRE_SHARED();
    const std::string path = test::shared_path("examples/ltlmop/unsynth/unsynth_counter.spec");
    const SpecFile f = parse_spec_file(test::read_text(path), path);
    bool found = false;
    for (const auto& l : f.spec)
        if (l.text == "Visit porch") {
            EXPECT_EQ(l.number, 8u);
            found = true;
        }
    EXPECT_TRUE(found);
}

TEST(LtlmopRegionsFile, JsonRegionsObstaclesAndTransitions) {
    const std::string path = test::source_path("tests/data/ltlmop/house.regions");
    const RegionsFile f = parse_regions_file(test::read_text(path), path);
    ASSERT_EQ(f.regions.size(), 6u);
    EXPECT_EQ(f.regions[0].name, "boundary");
    const RegionShape& garden = f.regions[5];
    EXPECT_EQ(garden.name, "garden");
    ASSERT_EQ(garden.polygon.size(), 4u);
    EXPECT_EQ(garden.polygon[1], Eigen::Vector2d(400, 100));  // position + point
    ASSERT_EQ(garden.holes.size(), 1u);
    EXPECT_EQ(garden.holes[0][0], Eigen::Vector2d(180, 140));
    EXPECT_EQ(garden.color, (std::array<uint8_t, 3>{0, 200, 0}));
    const RegionShape& hall = f.regions[2];  // a rect: corners from position and size
    EXPECT_EQ(hall.polygon[2], Eigen::Vector2d(300, 100));
    ASSERT_EQ(f.obstacles.size(), 1u);
    EXPECT_EQ(f.regions[f.obstacles[0]].name, "pillar");  // matched case-insensitively
    EXPECT_TRUE(f.has_transitions);
    EXPECT_EQ(f.transitions.size(), 7u);
    EXPECT_EQ(f.regions[f.transitions[1].b].name, "hall");
    EXPECT_GT(garden.pos.line, 0u);
}

TEST(LtlmopRegionsFile, RobotRegionsAndAdjacencyFromTransitions) {
    const std::string path = test::source_path("tests/data/ltlmop/house.regions");
    const RegionsFile f = parse_regions_file(test::read_text(path), path);
    const RobotRegions robot = robot_regions(f);
    EXPECT_EQ(robot.names, (V{"porch", "hall", "kitchen", "garden"}));
    // boundary-porch and hall-pillar are dropped, hall-garden has no face.
    EXPECT_EQ(adjacency(f, robot), (std::vector<std::pair<uint32_t, uint32_t>>{{0, 1}, {0, 3}, {1, 2}, {2, 3}}));
}

TEST(LtlmopRegionsFile, LegacyRegionsAndAdjacencyFromIdenticalFaces) {
    const std::string path = test::source_path("tests/data/ltlmop/legacy_faces.regions");
    const RegionsFile f = parse_regions_file(test::read_text(path), path);
    ASSERT_EQ(f.regions.size(), 4u);
    EXPECT_EQ(f.regions[1].polygon[2], Eigen::Vector2d(20, 10));
    EXPECT_EQ(f.regions[0].color, (std::array<uint8_t, 3>{255, 0, 0}));
    EXPECT_FALSE(f.has_transitions);
    const RobotRegions robot = robot_regions(f);
    // a|b and b|c share an edge; c and d touch at the corner (30,10) only.
    EXPECT_EQ(adjacency(f, robot), (std::vector<std::pair<uint32_t, uint32_t>>{{0, 1}, {1, 2}}));
    // decompose is on by default, but the map has no boundary and the spec no RegionMapping
    SpecFile spec;
    std::vector<std::string> warnings;
    const MapWorkspace mw = build_workspace(f, robot, spec, warnings);
    EXPECT_FALSE(mw.workspace.decomposed);
    EXPECT_EQ(warnings.size(), 1u);
}

TEST(LtlmopRegionsFile, AGridWithoutTransitionsIsAdjacentAlongItsRowsAndColumns) {
    constexpr uint32_t kRows = 12;
    std::string text = "Regions:\n[";
    for (uint32_t k = 0; k < kRows * kRows; ++k)
        text += std::string(k == 0 ? "" : ",\n") + R"({"name": "c)" + std::to_string(k) +
                R"(", "type": "rect", "position": [)" + std::to_string(10 * (k % kRows)) + ", " +
                std::to_string(10 * (k / kRows)) + R"(], "size": [10, 10]})";
    text += "]\n";
    const RegionsFile f = parse_regions_file(text, "grid.regions");
    ASSERT_FALSE(f.has_transitions);
    const RobotRegions robot = robot_regions(f);
    ASSERT_EQ(robot.names.size(), kRows * kRows);
    std::vector<std::pair<uint32_t, uint32_t>> want;  // corners touch at a point only
    for (uint32_t k = 0; k < kRows * kRows; ++k) {
        if (k % kRows + 1 < kRows) want.emplace_back(k, k + 1);
        if (k + kRows < kRows * kRows) want.emplace_back(k, k + kRows);
    }
    for (uint32_t k = 0; k < kRows * kRows; ++k) ASSERT_EQ(robot.names[k], "c" + std::to_string(k));
    EXPECT_EQ(adjacency(f, robot), want);
}

TEST(LtlmopRegionsFile, HoleEdgesCountForAdjacency) {
    const std::string text = R"(Regions:
[{"name": "yard", "type": "poly", "position": [0, 0], "size": [30, 30],
  "points": [[0, 0], [30, 0], [30, 30], [0, 30]], "holeList": [[[10, 10], [20, 10], [20, 20], [10, 20]]]},
 {"name": "shed", "type": "rect", "position": [10, 10], "size": [10, 10]}]
)";
    const RegionsFile f = parse_regions_file(text, "m.regions");
    const RobotRegions robot = robot_regions(f);
    EXPECT_EQ(adjacency(f, robot), (std::vector<std::pair<uint32_t, uint32_t>>{{0, 1}}));
    EXPECT_EQ(f.regions[1].color, (std::array<uint8_t, 3>{128, 128, 128}));  // no colour given
}

TEST(LtlmopRegionsFile, FindIgnoresCase) {
    const std::string text = R"(Regions:
[{"name": "Yard", "type": "rect", "position": [0, 0], "size": [10, 10]},
 {"name": "shed", "type": "rect", "position": [10, 0], "size": [10, 10]}]
)";
    const RegionsFile f = parse_regions_file(text, "m.regions");
    EXPECT_EQ(f.find("yard"), 0u);
    EXPECT_EQ(f.find("SHED"), 1u);
    EXPECT_EQ(f.find("she"), std::nullopt);
    RegionsFile by_hand = f;  // regions added after parsing are still found
    by_hand.regions.push_back(f.regions[0]);
    by_hand.regions.back().name = "Porch";
    EXPECT_EQ(by_hand.find("porch"), 2u);
}

TEST(LtlmopRegionsFile, SharedFloorplanAdjacency) {
    GR1X_REQUIRE_SHARED();
    const std::string path = test::shared_path("examples/ltlmop/firefighting/floorplan.regions");
    const RegionsFile f = parse_regions_file(test::read_text(path), path);
    const std::string spec_path = test::shared_path("examples/ltlmop/firefighting/firefighting.spec");
    const SpecFile spec = parse_spec_file(test::read_text(spec_path), spec_path);
    const RobotRegions robot = robot_regions(f);
    std::vector<std::string> warnings;
    EXPECT_TRUE(build_workspace(f, robot, spec, warnings).workspace.decomposed);
    EXPECT_EQ(robot.names, (V{"kitchen", "porch", "deck", "bedroom", "dining", "living"}));
    std::vector<std::string> pairs;
    for (const auto& [a, b] : adjacency(f, robot)) pairs.push_back(robot.names[a] + "-" + robot.names[b]);
    EXPECT_EQ(pairs, (V{"kitchen-porch", "kitchen-deck", "kitchen-dining", "porch-living", "deck-bedroom",
                        "bedroom-living", "dining-living"}));
    EXPECT_TRUE(warnings.empty());
}

TEST(LtlmopRegionsFile, SharedLegacyRegions) {
    GR1X_REQUIRE_SHARED();
    const std::string path = test::shared_path("examples/ltlmop/unsynth/unsynth.regions");
    const RegionsFile f = parse_regions_file(test::read_text(path), path);
    ASSERT_EQ(f.regions.size(), 7u);
    EXPECT_EQ(f.regions[0].name, "porch");
    EXPECT_EQ(f.regions[0].polygon.size(), 6u);
    EXPECT_EQ(f.regions[0].polygon[1], Eigen::Vector2d(299, 80));
    EXPECT_EQ(f.transitions.size(), 7u);
}

}  // namespace
}  // namespace gr1x::ltlmop
