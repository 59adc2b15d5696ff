// LTLMoP's map decomposition (spec/ltlmop/decomposition.h) on hand-made maps: invariants
// that every decomposition must keep (the pieces tile the free part of the boundary, are
// disjoint and convex, and lie in exactly the areas they list), known answers that follow
// from the geometry (a region crossed by another falls in two; point contact is not
// adjacency; a square ring needs at least four convex pieces) and from LTLMoP's numbering
// rule (areas in sorted name order, each excluded before included), and Python 2's dict
// order checked against a map that LTLMoP itself decomposed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <regex>

#include "spec/ltlmop/convex_partition.h"
#include "spec/ltlmop/decomposition.h"
#include "spec/ltlmop/locative_areas.h"
#include "spec/ltlmop/ltlmop_reader.h"
#include "spec/ltlmop/python_dict_order.h"
#include "spec/ltlmop/spec_file.h"
#include "tests/support/paths.h"
#include "tests/support/reference_decomposition.h"

namespace gr1x::ltlmop {
namespace {

Ring rect(double x, double y, double w, double h) { return {{x, y}, {x + w, y}, {x + w, y + h}, {x, y + h}}; }

MapArea area(const std::string& name, const Ring& r, bool obstacle = false) {
    return MapArea{name, PolygonSet::of(r), obstacle};
}

PolygonSet piece_set(const MapPiece& p) { return PolygonSet::of(p.shape); }

double overlap(const PolygonSet& a, const PolygonSet& b) { return (a & b).area(); }

// The invariants of every decomposition of `in` (with `slack`: the area LTLMoP may drop as slivers).
void expect_invariants(const DecompositionInput& in, const Decomposition& d, double slack = 1e-6) {
    PolygonSet free = in.boundary;
    for (const MapArea& a : in.areas)
        if (a.obstacle) free = free - a.area;
    PolygonSet all;
    double sum = 0;
    for (size_t i = 0; i < d.pieces.size(); ++i) {
        const PolygonSet pi = piece_set(d.pieces[i]);
        EXPECT_GT(pi.area(), 0) << d.pieces[i].name;
        if (in.convexify) {
            EXPECT_TRUE(d.pieces[i].shape.holes.empty()) << d.pieces[i].name;
            EXPECT_TRUE(is_convex(d.pieces[i].shape.outer)) << d.pieces[i].name;
        }
        for (size_t j = i + 1; j < d.pieces.size(); ++j)
            EXPECT_LT(overlap(pi, piece_set(d.pieces[j])), 1e-6) << d.pieces[i].name << " " << d.pieces[j].name;
        sum += pi.area();
        all = all | pi;
        EXPECT_LT((pi - free).area(), 1e-6) << d.pieces[i].name << " leaves the free part of the boundary";
    }
    EXPECT_NEAR(sum, free.area(), slack) << "the areas of the pieces add up to the free part of the boundary";
    EXPECT_NEAR(all.area(), free.area(), slack) << "the pieces cover the free part of the boundary";
    ASSERT_EQ(d.pieces_of.size(), in.areas.size());
    for (size_t a = 0; a < in.areas.size(); ++a) {
        if (in.areas[a].obstacle) {
            EXPECT_TRUE(d.pieces_of[a].empty()) << in.areas[a].name;
            continue;
        }
        double inside = 0;
        for (const uint32_t p : d.pieces_of[a]) {
            inside += piece_set(d.pieces[p]).area();
            EXPECT_NEAR(overlap(piece_set(d.pieces[p]), in.areas[a].area), piece_set(d.pieces[p]).area(), 1e-6)
                << d.pieces[p].name << " lies in " << in.areas[a].name;
        }
        EXPECT_NEAR(inside, (in.areas[a].area & free).area(), slack) << in.areas[a].name;
        for (size_t p = 0; p < d.pieces.size(); ++p)
            if (std::find(d.pieces_of[a].begin(), d.pieces_of[a].end(), p) == d.pieces_of[a].end()) {
                EXPECT_LT(overlap(piece_set(d.pieces[p]), in.areas[a].area), 1e-6)
                    << d.pieces[p].name << " is not in " << in.areas[a].name;
            }
    }
}

std::vector<std::string> names_of(const Decomposition& d, const std::vector<uint32_t>& pieces) {
    std::vector<std::string> out;
    for (const uint32_t p : pieces) out.push_back(d.pieces[p].name);
    std::sort(out.begin(), out.end());
    return out;
}

bool adjacent(const Decomposition& d, uint32_t a, uint32_t b) {
    const auto key = std::minmax(a, b);
    return std::find(d.adjacent.begin(), d.adjacent.end(), std::pair(key.first, key.second)) != d.adjacent.end();
}

TEST(Decomposition, OverlappingRegionsSplitIntoThreePiecesNumberedAsLtlmop) {
    // b is listed first, but LTLMoP sorts the names: a, b; subsets (a, b) in the order
    // 00 (free space: empty here), 01 (b only) = p1, 10 (a only) = p2, 11 (both) = p3.
    DecompositionInput in{
        PolygonSet::of(rect(0, 0, 100, 40)), {area("b", rect(40, 0, 60, 40)), area("a", rect(0, 0, 60, 40))}, true};
    const Decomposition d = decompose(in);
    expect_invariants(in, d);
    ASSERT_EQ(d.pieces.size(), 3u);
    EXPECT_EQ(names_of(d, d.pieces_of[0]), (std::vector<std::string>{"p1", "p3"}));
    EXPECT_EQ(names_of(d, d.pieces_of[1]), (std::vector<std::string>{"p2", "p3"}));
    EXPECT_TRUE(d.others().empty());
    const auto find = [&d](const std::string& n) {
        for (uint32_t i = 0; i < d.pieces.size(); ++i)
            if (d.pieces[i].name == n) return i;
        return 99U;
    };
    EXPECT_TRUE(adjacent(d, find("p1"), find("p3")));
    EXPECT_TRUE(adjacent(d, find("p2"), find("p3")));
    EXPECT_FALSE(adjacent(d, find("p1"), find("p2"))) << "b only and a only do not touch";
}

TEST(Decomposition, FreeSpaceIsTheFirstSubsetAndGetsPieceOne) {
    DecompositionInput in{PolygonSet::of(rect(0, 0, 100, 40)), {area("room", rect(0, 0, 50, 40))}, true};
    const Decomposition d = decompose(in);
    expect_invariants(in, d);
    ASSERT_EQ(d.others().size(), 1u);
    EXPECT_EQ(d.pieces[d.others()[0]].name, "p1");
    EXPECT_EQ(names_of(d, d.pieces_of[0]), (std::vector<std::string>{"p2"}));
    EXPECT_EQ(d.adjacent.size(), 1u);
}

TEST(Decomposition, ARegionInsideAnotherMakesARingOfAtLeastFourConvexPieces) {
    DecompositionInput in{PolygonSet::of(rect(0, 0, 100, 100)),
                          {area("outer", rect(0, 0, 100, 100)), area("inner", rect(40, 40, 20, 20))},
                          true};
    const Decomposition d = decompose(in);
    expect_invariants(in, d);
    EXPECT_EQ(d.pieces_of[1].size(), 1u);
    // Both pieces lists hold the inner square; the ring around it is outer's alone.
    EXPECT_GE(d.pieces_of[0].size(), 1u + 4u) << "a square ring needs at least four convex pieces";
    for (const uint32_t p : d.pieces_of[0])
        if (p != d.pieces_of[1][0]) {
            EXPECT_EQ(d.pieces[p].areas, (std::vector<uint32_t>{0}));
        }
    bool inner_touches_ring = false;
    for (const uint32_t p : d.pieces_of[0])
        inner_touches_ring = inner_touches_ring || (p != d.pieces_of[1][0] && adjacent(d, p, d.pieces_of[1][0]));
    EXPECT_TRUE(inner_touches_ring);
}

TEST(Decomposition, WithoutConvexifyTheRingStaysOnePieceWithAHole) {
    DecompositionInput in{PolygonSet::of(rect(0, 0, 100, 100)),
                          {area("outer", rect(0, 0, 100, 100)), area("inner", rect(40, 40, 20, 20))},
                          false};
    const Decomposition d = decompose(in);
    expect_invariants(in, d);
    ASSERT_EQ(d.pieces.size(), 2u);
    size_t holes = 0;
    for (const MapPiece& p : d.pieces) holes += p.shape.holes.size();
    EXPECT_EQ(holes, 1u);
    EXPECT_EQ(d.adjacent.size(), 1u) << "a hole's edges count as border";
}

TEST(Decomposition, AHoleOfARegionIsFreeSpace) {
    DecompositionInput in{PolygonSet::of(rect(0, 0, 100, 100)), {}, true};
    in.areas.push_back(MapArea{"garden", PolygonSet::of(rect(0, 0, 100, 100), {rect(30, 30, 40, 40)}), false});
    const Decomposition d = decompose(in);
    expect_invariants(in, d);
    ASSERT_EQ(d.others().size(), 1u);
    EXPECT_NEAR(piece_set(d.pieces[d.others()[0]]).area(), 1600, 1e-6);
    EXPECT_GE(d.pieces_of[0].size(), 4u);
}

TEST(Decomposition, ARegionCrossedByAnotherFallsInTwo) {
    DecompositionInput in{PolygonSet::of(rect(0, 0, 100, 100)),
                          {area("road", rect(0, 40, 100, 20)), area("river", rect(40, 0, 20, 100))},
                          true};
    const Decomposition d = decompose(in);
    expect_invariants(in, d);
    // road alone: west and east of the river; river alone: north and south; one crossing.
    size_t road_only = 0;
    size_t river_only = 0;
    size_t both = 0;
    for (const MapPiece& p : d.pieces) {
        road_only += p.areas == std::vector<uint32_t>{0};
        river_only += p.areas == std::vector<uint32_t>{1};
        both += p.areas.size() == 2;
    }
    EXPECT_EQ(road_only, 2u);
    EXPECT_EQ(river_only, 2u);
    EXPECT_EQ(both, 1u);
    EXPECT_EQ(d.others().size(), 4u) << "the four corners of free space";
}

TEST(Decomposition, TouchingAtAPointIsNotAdjacent) {
    DecompositionInput in{PolygonSet::of(rect(0, 0, 100, 100)),
                          {area("nw", rect(0, 0, 50, 50)), area("se", rect(50, 50, 50, 50))},
                          false};
    const Decomposition d = decompose(in);
    expect_invariants(in, d);
    ASSERT_EQ(d.pieces_of[0].size(), 1u);
    ASSERT_EQ(d.pieces_of[1].size(), 1u);
    EXPECT_FALSE(adjacent(d, d.pieces_of[0][0], d.pieces_of[1][0]));
    ASSERT_EQ(d.others().size(), 2u) << "free space touches itself only at the centre point: two pieces";
    for (const uint32_t f : d.others()) {
        EXPECT_TRUE(adjacent(d, f, d.pieces_of[0][0]));
        EXPECT_TRUE(adjacent(d, f, d.pieces_of[1][0]));
    }
    EXPECT_FALSE(adjacent(d, d.others()[0], d.others()[1]));
}

TEST(Decomposition, ANonConvexRegionIsCutIntoConvexPieces) {
    const Ring l{{0, 0}, {60, 0}, {60, 20}, {20, 20}, {20, 60}, {0, 60}};  // an L: one notch
    DecompositionInput in{PolygonSet::of(l), {area("ell", l)}, true};
    const Decomposition d = decompose(in);
    expect_invariants(in, d);
    EXPECT_EQ(d.pieces_of[0].size(), 2u) << "one notch, one cut";
    EXPECT_EQ(d.adjacent.size(), 1u);
}

TEST(Decomposition, SliversAreDroppedAsLtlmopDropsThem) {
    // The room leaves a corner of 100 x 0.1 free (area 5): below 1e-7 of the largest piece's
    // area (1e8), so LTLMoP drops it.
    const Ring room{{100, 0}, {10000, 0}, {10000, 10000}, {0, 10000}, {0, 0.1}};
    DecompositionInput in{PolygonSet::of(rect(0, 0, 10000, 10000)), {area("room", room)}, true};
    const Decomposition d = decompose(in);
    expect_invariants(in, d, 5.1);
    EXPECT_TRUE(d.others().empty());
    EXPECT_EQ(d.pieces.size(), 1u);
    EXPECT_EQ(d.pieces[0].name, "p2") << "the sliver was p1: its number stays used";
}

TEST(Decomposition, ObstaclePiecesAreRemovedAndCutRegionsAroundThem) {
    DecompositionInput in{PolygonSet::of(rect(0, 0, 100, 40)),
                          {area("hall", rect(0, 0, 100, 40)), area("pillar", rect(45, 15, 10, 10), true)},
                          true};
    const Decomposition d = decompose(in);
    expect_invariants(in, d);
    EXPECT_TRUE(d.pieces_of[1].empty());
    for (const MapPiece& p : d.pieces) EXPECT_EQ(p.areas, (std::vector<uint32_t>{0}));
    EXPECT_GE(d.pieces.size(), 4u) << "the hall around the pillar is a ring";
}

// Piece by piece (names, areas, vertices in order), the areas' pieces and the adjacency.
void expect_same(const Decomposition& got, const Decomposition& want) {
    ASSERT_EQ(got.pieces.size(), want.pieces.size());
    for (size_t i = 0; i < got.pieces.size(); ++i) {
        EXPECT_EQ(got.pieces[i].name, want.pieces[i].name) << "piece " << i;
        EXPECT_EQ(got.pieces[i].areas, want.pieces[i].areas) << want.pieces[i].name;
        EXPECT_TRUE(got.pieces[i].shape.outer == want.pieces[i].shape.outer) << want.pieces[i].name;
        EXPECT_TRUE(got.pieces[i].shape.holes == want.pieces[i].shape.holes) << want.pieces[i].name;
    }
    EXPECT_EQ(got.pieces_of, want.pieces_of);
    EXPECT_EQ(got.adjacent, want.adjacent);
}

// `rows` x `rows` squares r<row>_<col> (sorted by name: r0_0, r0_1, r0_10, ..., r10_0, ...,
// r1_0, ...) in a boundary with a margin of free space around them.
DecompositionInput grid(int rows, bool convexify) {
    DecompositionInput in{PolygonSet::of(rect(0, 0, 10.0 * rows + 10, 10.0 * rows + 10)), {}, convexify};
    for (int r = 0; r < rows; ++r)
        for (int c = 0; c < rows; ++c)
            in.areas.push_back(
                area("r" + std::to_string(r) + "_" + std::to_string(c), rect(5 + 10.0 * c, 5 + 10.0 * r, 10, 10)));
    return in;
}

TEST(Decomposition, AGridIsCutAsTheStraightforwardComputationCutsIt) {
    const DecompositionInput in = grid(12, false);
    std::string why;
    const auto want = test::reference_decomposition(in, why);
    ASSERT_TRUE(want) << why;
    ASSERT_EQ(want->pieces.size(), 145u) << "144 squares and the frame of free space";
    EXPECT_EQ(want->adjacent.size(), 2u * 12 * 11 + 4 * 11) << "neighbours, and the frame with the squares on the edge";
    expect_same(decompose(in), *want);
    const Decomposition convex = decompose(grid(12, true));
    ASSERT_EQ(convex.pieces.size(), 144u + 4u) << "the frame falls into four convex pieces";
    for (size_t a = 0; a < in.areas.size(); ++a) {
        ASSERT_EQ(convex.pieces_of[a].size(), 1u);
        EXPECT_EQ(convex.pieces[convex.pieces_of[a][0]].name, want->pieces[want->pieces_of[a][0]].name);
    }
}

// Rectangles that overlap in many ways, a triangle across them and an obstacle; no two
// edges on one line, so that no cell touches itself at a vertex.
DecompositionInput overlapping(unsigned seed) {
    std::mt19937 rng(seed);
    std::vector<double> xs;
    std::vector<double> ys;
    for (int k = 1; k < 60; ++k) xs.push_back(7.0 * k), ys.push_back(7.0 * k + 3);
    std::shuffle(xs.begin(), xs.end(), rng);
    std::shuffle(ys.begin(), ys.end(), rng);
    DecompositionInput in{PolygonSet::of(rect(0, 0, 430, 430)), {}, false};
    for (size_t k = 0; k < 12; ++k) {
        const double x0 = std::min(xs[2 * k], xs[2 * k + 1]);
        const double x1 = std::max(xs[2 * k], xs[2 * k + 1]);
        const double y0 = std::min(ys[2 * k], ys[2 * k + 1]);
        const double y1 = std::max(ys[2 * k], ys[2 * k + 1]);
        in.areas.push_back(area("room" + std::to_string(k), rect(x0, y0, x1 - x0, y1 - y0), k == 5));
    }
    in.areas.push_back(area("ramp", {{1, 2}, {421, 118}, {97, 409}}));
    return in;
}

TEST(Decomposition, OverlappingRegionsAreCutAsTheStraightforwardComputationCutsThem) {
    for (const unsigned seed : {1U, 2U, 3U}) {
        const DecompositionInput in = overlapping(seed);
        std::string why;
        const auto want = test::reference_decomposition(in, why);
        ASSERT_TRUE(want) << why << " (seed " << seed << ")";
        EXPECT_GT(want->pieces.size(), 2 * in.areas.size()) << "seed " << seed;
        expect_same(decompose(in), *want);
    }
}

TEST(LocativeAreas, BetweenTwoSquaresIsTheGapAndNearCoversTheRegionAndItsMargin) {
    const Ring a = rect(0, 0, 10, 10);
    const Ring b = rect(30, 0, 10, 10);
    EXPECT_NEAR(between_area(a, b).area(), 200, 1e-9) << "the 20 x 10 gap";
    const PolygonSet near = near_area(a, 5);
    // The square grown by 5 with its corners cut by the tangent at distance 5: between the
    // rounded buffer (100 + 4*50 + 25*pi) and the mitred one (400).
    EXPECT_GT(near.area(), 100 + 200 + 25 * M_PI);
    EXPECT_LT(near.area(), 400);
    EXPECT_NEAR((near & PolygonSet::of(a)).area(), 100, 1e-9);
    EXPECT_TRUE(is_convex(near.shapes().at(0).outer));
}

TEST(PolygonSet, ADrawnOutlineMayRepeatVerticesAndDoubleBackButNotCrossItself) {
    // A repeated vertex and a spike (out to (15, 5) and back) leave the 10 x 10 square.
    const Ring spiky{{0, 0}, {10, 0}, {10, 0}, {10, 5}, {15, 5}, {10, 5}, {10, 10}, {0, 10}};
    EXPECT_NEAR(PolygonSet::of_drawn(spiky).area(), 100, 1e-9);
    const Ring bowtie{{0, 0}, {10, 10}, {10, 0}, {0, 10}};
    EXPECT_THROW((void)PolygonSet::of_drawn(bowtie), std::invalid_argument);
    EXPECT_THROW((void)PolygonSet::of_drawn(rect(0, 0, 100, 100),
                                            {rect(10, 10, 20, 20), {{40, 40}, {50, 50}, {50, 40}, {40, 50}}}),
                 std::invalid_argument);
    EXPECT_NEAR(PolygonSet::of_drawn(rect(0, 0, 100, 100), {rect(10, 10, 20, 20)}).area(), 10000 - 400, 1e-9);
}

TEST(ConvexPartition, EveryPartIsConvexAndTheyTileTheShape) {
    const Shape comb{{{0, 0},
                      {100, 0},
                      {100, 50},
                      {80, 50},
                      {80, 20},
                      {60, 20},
                      {60, 50},
                      {40, 50},
                      {40, 20},
                      {20, 20},
                      {20, 50},
                      {0, 50}},
                     {}};
    const auto parts = convex_partition(comb);
    double sum = 0;
    for (const Ring& r : parts) {
        EXPECT_TRUE(is_convex(r));
        sum += std::abs(signed_area2(r)) / 2;
    }
    EXPECT_NEAR(sum, shape_area(comb), 1e-9);
    EXPECT_GE(parts.size(), 4u) << "four teeth: every notch needs a cut";
}

// The free-space piece counts of docs/LTLMOP_DIVERGENCES.md, where they differ from the
// spec's RegionMapping: `| spec | others in RegionMapping | gr1x |`.
std::map<std::string, size_t> documented_free_space_counts() {
    std::map<std::string, size_t> out;
    std::ifstream in(test::source_path("docs/LTLMOP_DIVERGENCES.md"));
    const std::regex row(R"(^\| ([^ |]+\.spec) \| (\d+) \| (\d+) \|)");
    std::string line;
    std::smatch m;
    while (std::getline(in, line))
        if (std::regex_search(line, m, row)) out[m[1]] = std::stoul(m[3]);
    return out;
}

TEST(Decomposition, TheSharedMapsFallIntoThePiecesLtlmopRecorded) {
    // Known answers: the RegionMapping that LTLMoP wrote into each spec when it decomposed the
    // map (the pieces of every region and of free space), but for the free space of the maps
    // the divergences document lists (MP5's fallback cuts those differently).
    GR1X_REQUIRE_SHARED();
    const std::map<std::string, size_t> documented = documented_free_space_counts();
    ASSERT_EQ(documented.size(), 5u);
    size_t specs = 0;
    size_t counts = 0;
    size_t documented_seen = 0;
    for (const char* folder : {"corpora/ltlmop-examples", "examples"})
        for (const auto& e : std::filesystem::recursive_directory_iterator(test::shared_path(folder))) {
            if (e.path().extension() != ".spec") continue;
            const std::string path = e.path().string();
            const SpecFile file = parse_spec_file(test::read_text(path), path);
            if (!file.has_region_mapping || !file.options.decompose) continue;
            if (test::read_text(path).find("parser: slurp") != std::string::npos) continue;
            SCOPED_TRACE(path);
            const Gr1Spec spec = read_ltlmop(path);
            ASSERT_TRUE(spec.workspace);
            const Workspace& ws = *spec.workspace;
            ++specs;
            std::string relative = std::filesystem::relative(e.path(), test::shared_path(folder)).string();
            const auto doc = documented.find(relative);
            documented_seen += doc != documented.end();
            for (const MappingEntry& m : file.region_mapping) {
                if (m.region.find('$') != std::string::npos) continue;  // a locative area: LTLMoP's own name
                size_t have = 0;
                if (m.region == "others") {
                    for (const Piece& p : ws.pieces) have += p.regions.empty();
                    EXPECT_EQ(have, doc == documented.end() ? m.pieces.size() : doc->second) << "free space";
                } else {
                    const int32_t r = ws.find_region(m.region);
                    ASSERT_GE(r, 0) << m.region;
                    EXPECT_EQ(ws.regions[static_cast<size_t>(r)].pieces.size(), m.pieces.size()) << m.region;
                }
                ++counts;
            }
        }
    EXPECT_GE(specs, 25u);
    EXPECT_GE(counts, 150u);
    EXPECT_EQ(documented_seen, documented.size());
}

TEST(PythonDictOrder, ReproducesTheOrderOfAMapLtlmopDecomposed) {
    // LTLMoP's own lpdemo_decomposed.regions (2011, the ancestor of testing/bears) lists its
    // pieces in this order. Its decomposition numbered p1..p14, then (iterating that dict)
    // cut p2 into p15..p22, p3 into p23..p24, p1 into p25..p46, p6 into p47..p48, p5 into
    // p49..p53 and p11 into p54..p56, inserting into a new dict as it went.
    PythonDictOrder first;
    for (int i = 1; i <= 14; ++i) first.insert("p" + std::to_string(i));
    const std::vector<std::string> iterated = first.keys();
    const std::map<std::string, std::pair<int, int>> cut{{"p2", {15, 22}}, {"p3", {23, 24}}, {"p1", {25, 46}},
                                                         {"p6", {47, 48}}, {"p5", {49, 53}}, {"p11", {54, 56}}};
    PythonDictOrder second;
    for (const auto& k : iterated) {
        const auto it = cut.find(k);
        if (it == cut.end()) {
            second.insert(k);
            continue;
        }
        for (int i = it->second.first; i <= it->second.second; ++i) second.insert("p" + std::to_string(i));
    }
    std::string order;
    for (const auto& k : second.keys()) order += k + " ";
    EXPECT_EQ(order,
              "p49 p51 p48 p55 p25 p24 p27 p26 p21 p20 p23 p22 p47 p46 p45 p44 p29 p28 p41 p40 p18 p43 p56 p42 p52 "
              "p53 p19 p10 p38 p39 p14 p15 p16 p17 p32 p33 p30 p31 p36 p37 p34 p35 p7 p4 p50 p8 p9 p12 p54 p13 ");
}

TEST(PythonDictOrder, DeletedKeysLeaveTheirSlotsAndAreNotListed) {
    PythonDictOrder d;
    for (const char* k : {"p1", "p2", "p3"}) d.insert(k);
    d.erase("p2");
    d.erase("nothing");
    EXPECT_EQ(d.keys().size(), 2u);
    d.insert("p2");
    EXPECT_EQ(d.keys().size(), 3u);
    EXPECT_EQ(python2_str_hash(""), 0u);
}

}  // namespace
}  // namespace gr1x::ltlmop
