// The workspace that an LTLMoP spec gets from its map (spec/ltlmop/map_workspace.h): the
// pieces of the bundled apartment (an open kitchen overlapping the hall, free space above and
// below it) and of a plaza with locative areas, worked out by hand from the rectangles and
// LTLMoP's numbering rule; verdicts argued by hand from the geometry and confirmed by the
// brute-force reference solver; topology-only maps; RegionMapping remarks; and what the
// user sees (explanations, the HTML map, the .aut region bits) names the user's regions.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <map>
#include <regex>
#include <set>

#include "explain/explanation.h"
#include "explain/html_report.h"
#include "explain/report.h"
#include "solver/export/strategy_export.h"
#include "solver/solve.h"
#include "spec/ltlmop/ltlmop_reader.h"
#include "tests/support/paths.h"
#include "tests/support/reference_solver.h"

namespace gr1x {
namespace {

using Names = std::vector<std::string>;

std::string data(const std::string& f) { return test::source_path("tests/data/ltlmop/map/" + f); }
std::string apartment(const std::string& f) { return test::source_path("examples/apartment/" + f); }

const Region& region(const Workspace& ws, const std::string& name) {
    const int32_t r = ws.find_region(name);
    EXPECT_GE(r, 0) << name;
    return ws.regions.at(static_cast<size_t>(std::max(r, 0)));
}

Names labels(const Workspace& ws, const std::vector<uint32_t>& pieces) {
    Names out;
    for (const uint32_t p : pieces) out.push_back(ws.pieces[p].label);
    std::sort(out.begin(), out.end());
    return out;
}

Names ltlmop_names(const Workspace& ws, const std::vector<uint32_t>& pieces) {
    Names out;
    for (const uint32_t p : pieces) out.push_back(ws.pieces[p].ltlmop_name);
    std::sort(out.begin(), out.end());
    return out;
}

std::set<std::pair<std::string, std::string>> adjacency(const Workspace& ws) {
    std::set<std::pair<std::string, std::string>> out;
    for (const auto& [a, b] : ws.adjacent) out.insert(std::minmax(ws.pieces[a].label, ws.pieces[b].label));
    return out;
}

using Pairs = std::set<std::pair<std::string, std::string>>;

// The pairs, each with its names in order.
Pairs pairs(std::initializer_list<std::pair<std::string, std::string>> xs) {
    Pairs out;
    for (const auto& [a, b] : xs) out.insert(std::minmax(a, b));
    return out;
}

bool realizable(const Gr1Spec& spec) { return solve(spec, SolveOptions{}).realizable; }

std::ptrdiff_t count(const std::string& text, const std::regex& re) {
    return std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator());
}

const std::regex kPieceName(R"(\bp[0-9]+\b)");

TEST(ApartmentMap, PiecesAreTheOverlapsAndTheFreeSpace) {
    const Gr1Spec spec = ltlmop::read_ltlmop(apartment("apartment_livelock.spec"));
    ASSERT_TRUE(spec.workspace);
    const Workspace& ws = *spec.workspace;
    EXPECT_TRUE(ws.decomposed);
    // bedroom, kitchen alone, kitchen and hall, hall alone (0..300 x 100..200, convex),
    // study, and the free space above the hall (150..300 x 0..100) and below it (0..350 x 200..300).
    EXPECT_EQ(labels(ws, region(ws, "hall").pieces), (Names{"hall", "hall+kitchen"}));
    EXPECT_EQ(labels(ws, region(ws, "kitchen").pieces), (Names{"hall+kitchen", "kitchen"}));
    EXPECT_EQ(labels(ws, region(ws, "bedroom").pieces), (Names{"bedroom"}));
    EXPECT_EQ(labels(ws, region(ws, "study").pieces), (Names{"study"}));
    ASSERT_EQ(ws.pieces.size(), 7u);
    EXPECT_EQ(spec.variables[ws.location_var].labels.size(), 7u);
    // LTLMoP's numbers: areas sorted (bedroom, hall, kitchen, study), subsets with each area
    // excluded before included: free space (two polygons) p1 p2, study p3, kitchen p4, hall
    // p5, hall and kitchen p6, bedroom p7. The spec's RegionMapping says the same.
    EXPECT_EQ(ltlmop_names(ws, region(ws, "study").pieces), (Names{"p3"}));
    EXPECT_EQ(ltlmop_names(ws, region(ws, "kitchen").pieces), (Names{"p4", "p6"}));
    EXPECT_EQ(ltlmop_names(ws, region(ws, "hall").pieces), (Names{"p5", "p6"}));
    EXPECT_EQ(ltlmop_names(ws, region(ws, "bedroom").pieces), (Names{"p7"}));
    for (const auto& w : spec.warnings) EXPECT_EQ(w.find("RegionMapping"), std::string::npos) << w;
    // Borders of positive length; hall and kitchen alone touch only at the point (300, 100).
    EXPECT_EQ(adjacency(ws), pairs({
                                 {"bedroom", "hall"},
                                 {"bedroom", "free_space.2"},
                                 {"free_space.2", "hall"},
                                 {"free_space.2", "kitchen"},
                                 {"kitchen", "hall+kitchen"},
                                 {"hall", "hall+kitchen"},
                                 {"free_space.1", "hall"},
                                 {"hall+kitchen", "study"},
                                 {"free_space.1", "hall+kitchen"},
                                 {"free_space.1", "study"},
                             }));
    EXPECT_EQ(ws.describe(static_cast<uint32_t>(ws.find("hall+kitchen"))), "hall and kitchen");
    EXPECT_EQ(ws.describe(static_cast<uint32_t>(ws.find("free_space.1"))), "free space (part 1 of 2)");
}

TEST(ApartmentMap, VerdictsFollowFromTheGeometry) {
    // While the hall is being mopped the robot may not enter it, and the hall (with the
    // kitchen's part of it) separates the bedroom side from the study side: without an
    // assumption that the mopping stops, the environment keeps the robot away from the
    // study. With it, the robot crosses the hall in one step (the hall alone touches the
    // bedroom above and the free space below) when the floor is dry.
    const Gr1Spec livelock = ltlmop::read_ltlmop(apartment("apartment_livelock.spec"));
    const Gr1Spec patrol = ltlmop::read_ltlmop(apartment("apartment_patrol.spec"));
    EXPECT_FALSE(realizable(livelock));
    EXPECT_TRUE(realizable(patrol));
    EXPECT_FALSE(test::reference_solve(livelock).realizable(livelock.init));
    EXPECT_TRUE(test::reference_solve(patrol).realizable(patrol.init));
}

TEST(ApartmentMap, TheExplanationNamesOnlyTheUsersRegions) {
    const Gr1Spec spec = ltlmop::read_ltlmop(apartment("apartment_livelock.spec"));
    const Explanation e = explain(spec, ExplainOptions{});
    ASSERT_TRUE(e.explained);
    const std::string text = text_report(spec, e, false);
    const std::string json = json_report(spec, e).dump();
    const std::string html = html_report(spec, e);
    for (const std::string* out : {&text, &json, &html}) EXPECT_FALSE(std::regex_search(*out, kPieceName)) << *out;
    EXPECT_NE(text.find("hall"), std::string::npos) << text;
    // The map draws one piece per location value, the rooms outlined over them.
    EXPECT_EQ(count(html, std::regex("<polygon class=\"region[^\"]* piece\"")), 7);
    EXPECT_EQ(count(html, std::regex("<path class=\"outline\"")), 4);
    EXPECT_NE(html.find("<title>hall and kitchen</title>"), std::string::npos);
    EXPECT_NE(html.find("<title>free space (part 2 of 2)</title>"), std::string::npos);
}

TEST(ApartmentMap, TheAutRegionBitsNumberThePiecesAsLtlmop) {
    const Gr1Spec spec = ltlmop::read_ltlmop(apartment("apartment_patrol.spec"));
    SolveOptions so;
    so.strategy = true;
    const SolveResult r = solve(spec, so);
    ASSERT_TRUE(r.realizable && r.strategy);
    const Workspace& ws = *spec.workspace;
    // Three region bits (7 pieces); each state's bits are its piece's number in LTLMoP's
    // decomposed map (LTLMoP's own order of the pieces, not gr1x's order of the values).
    const std::string aut = strategy_to_aut(spec, *r.strategy);
    const std::regex state(R"(State (\d+) with rank \S+ -> <([^>]*)>)");
    size_t states = 0;
    std::set<uint32_t> seen;
    for (auto it = std::sregex_iterator(aut.begin(), aut.end(), state); it != std::sregex_iterator(); ++it) {
        const std::string bits = (*it)[2];
        uint32_t value = 0;
        for (const char* b : {"bit0:", "bit1:", "bit2:"}) {
            const size_t at = bits.find(b);
            ASSERT_NE(at, std::string::npos) << bits;
            value = 2 * value + static_cast<uint32_t>(bits[at + 5] - '0');
        }
        const Valuation& v = r.strategy->nodes.at(std::stoul((*it)[1])).state;
        EXPECT_EQ(value, ws.pieces.at(static_cast<size_t>(v[ws.location_var])).ltlmop_index);
        seen.insert(value);
        ++states;
    }
    EXPECT_EQ(states, r.strategy->nodes.size());
    EXPECT_GT(seen.size(), 1u);
    std::set<uint32_t> indices;
    for (const Piece& p : ws.pieces) indices.insert(p.ltlmop_index);
    EXPECT_EQ(indices.size(), ws.pieces.size()) << "a permutation of 0..6";
    EXPECT_EQ(*indices.rbegin(), ws.pieces.size() - 1);
}

TEST(LocativeRegions, BetweenNearAndWithinAreAreasOfTheMap) {
    const Gr1Spec spec = ltlmop::read_ltlmop(data("locatives.spec"));
    const Workspace& ws = *spec.workspace;
    // plaza: west 0..100, east 200..300, boundary 0..300 (y 0..100). "between west and east"
    // is the gap 100..200; "near east" (50) covers x >= 150 of the boundary, "within 30 of
    // east" x >= 170 (their cut corners lie outside the boundary).
    EXPECT_EQ(ws.pieces.size(), 5u);
    EXPECT_TRUE(region(ws, "between west and east").kind == RegionKind::Locative);
    EXPECT_EQ(labels(ws, region(ws, "between west and east").pieces),
              (Names{"between_west_and_east", "between_west_and_east+near_east",
                     "between_west_and_east+near_east+within_30_of_east"}));
    EXPECT_EQ(labels(ws, region(ws, "near east").pieces),
              (Names{"between_west_and_east+near_east", "between_west_and_east+near_east+within_30_of_east",
                     "east+near_east+within_30_of_east"}));
    EXPECT_EQ(region(ws, "within 30 of east").pieces.size(), 2u);
    // Areas sorted: between$west$and$east$, east, near$east$30, near$east$50, west: west
    // alone is p1, east (with both near areas) p2, the gap alone p3, then p4, p5.
    EXPECT_EQ(ltlmop_names(ws, region(ws, "west").pieces), (Names{"p1"}));
    EXPECT_EQ(ltlmop_names(ws, region(ws, "east").pieces), (Names{"p2"}));
    EXPECT_EQ(ltlmop_names(ws, region(ws, "between west and east").pieces), (Names{"p3", "p4", "p5"}));
    EXPECT_EQ(adjacency(ws).size(), 4u) << "a row of five";
    // `Visit between east and west` is the same area, and `Always not within 30 of east`
    // keeps the robot out of east: `Visit east` cannot be met.
    EXPECT_FALSE(realizable(spec));
    EXPECT_FALSE(test::reference_solve(spec).realizable(spec.init));
    const Explanation e = explain(spec, ExplainOptions{});
    EXPECT_FALSE(std::regex_search(text_report(spec, e, false), kPieceName));
}

TEST(LocativeRegions, WithinFromAndTheRealizableVariant) {
    const Gr1Spec spec = ltlmop::read_ltlmop(data("locatives_realizable.spec"));
    const Workspace& ws = *spec.workspace;
    EXPECT_EQ(ws.pieces.size(), 5u);
    EXPECT_EQ(region(ws, "within 30 of west").pieces.size(), 2u) << "west and the gap's first 30";
    EXPECT_TRUE(realizable(spec));
    EXPECT_TRUE(test::reference_solve(spec).realizable(spec.init));
    // The locative areas are drawn (dashed) on the map.
    SolveOptions so;
    so.strategy = true;
    const SolveResult r = solve(spec, so);
    ASSERT_TRUE(r.strategy);
    const std::string html = html_controller_report(spec, *r.strategy);
    EXPECT_NE(html.find("<path class=\"outline locative\""), std::string::npos);
    EXPECT_NE(html.find(">between west and east</text>"), std::string::npos);
}

TEST(LegacyMaps, AreDecomposedLikeJsonMaps) {
    const Gr1Spec spec = ltlmop::read_ltlmop(data("legacy_overlap.spec"));
    ASSERT_TRUE(spec.workspace);
    const Workspace& ws = *spec.workspace;
    EXPECT_TRUE(ws.decomposed);
    // a alone (0..10), a and b (10..20), b alone (20..30), the free space above (0..30 x 10..20).
    EXPECT_EQ(labels(ws, region(ws, "a").pieces), (Names{"a", "a+b"}));
    EXPECT_EQ(labels(ws, region(ws, "b").pieces), (Names{"a+b", "b"}));
    ASSERT_EQ(ws.pieces.size(), 4u);
    EXPECT_EQ(adjacency(ws),
              pairs({{"a", "a+b"}, {"a+b", "b"}, {"a", "free_space"}, {"a+b", "free_space"}, {"b", "free_space"}}));
    EXPECT_TRUE(realizable(spec));
}

TEST(TopologyOnlyMaps, TheTransitionsAreTheTopology) {
    const Gr1Spec spec = ltlmop::read_ltlmop(data("topology_only.spec"));
    const Workspace& ws = *spec.workspace;
    EXPECT_FALSE(ws.decomposed);
    EXPECT_FALSE(ws.has_geometry());
    EXPECT_EQ(labels(ws, {0, 1, 2, 3}), (Names{"far_south", "hub", "north", "south"}));
    EXPECT_EQ(adjacency(ws), pairs({{"hub", "north"}, {"hub", "south"}, {"far_south", "south"}}));
    EXPECT_TRUE(realizable(spec));
    // No polygons: the report lays the states out instead of drawing a map.
    SolveOptions so;
    so.strategy = true;
    const SolveResult r = solve(spec, so);
    ASSERT_TRUE(r.strategy);
    EXPECT_NE(html_controller_report(spec, *r.strategy).find("laid out by multidimensional scaling"),
              std::string::npos);
}

TEST(RegionMappingRemarks, AStaleMappingIsOnlyWarnedAbout) {
    // house.regions decomposes: the pillar (an obstacle) makes the hall a ring, the garden's
    // hole is free space. The spec's mapping is the identity: it is stale, not wrong.
    const std::string spec_text =
        test::read_text(test::source_path("tests/data/ltlmop/malformed/mapping_lists_twice.spec"));
    std::string text = spec_text;
    text.replace(text.find("../no_boundary.regions"), 22, "house.regions");
    const Gr1Spec spec =
        ltlmop::parse_ltlmop(text, "mem/stale.spec", [](const std::string& p) -> std::optional<std::string> {
            if (p == "mem/house.regions") return test::read_text(test::source_path("tests/data/ltlmop/house.regions"));
            return std::nullopt;
        });
    std::string all;
    for (const auto& w : spec.warnings) all += w + "\n";
    EXPECT_NE(all.find("RegionMapping lists 'porch' twice"), std::string::npos) << all;
    EXPECT_NE(all.find("RegionMapping gives 'hall' 1 piece (p3); gr1x's decomposition of the map gives"),
              std::string::npos)
        << all;
    EXPECT_NE(all.find("RegionMapping gives 'others' no pieces; gr1x's decomposition of the map gives 1"),
              std::string::npos)
        << all;
    EXPECT_GE(spec.workspace->regions[static_cast<size_t>(spec.workspace->find_region("hall"))].pieces.size(), 4u);
}

}  // namespace
}  // namespace gr1x
