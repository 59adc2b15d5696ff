// Region adjacency graphs: distances, eccentricity, diameter and shortest paths, computed
// by hand for the firefighting floorplan, the paper's hallway and a disconnected map.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

#include "graph/workspace_graph.h"

namespace gr1x {
namespace {

using Ids = std::vector<uint32_t>;
using Names = std::vector<std::string>;

Workspace make_workspace(const Names& names, std::vector<std::pair<uint32_t, uint32_t>> adjacent) {
    Workspace ws;
    for (uint32_t i = 0; i < names.size(); ++i) {
        ws.regions.push_back(Region{names[i], RegionKind::Room, {}, {128, 128, 128}, {i}});
        ws.pieces.push_back(Piece{"", {i}, {}, names[i], i});
    }
    label_pieces(ws);
    ws.adjacent = std::move(adjacent);
    return ws;
}

// porch-living, porch-kitchen, kitchen-deck, kitchen-dining, dining-living, living-bedroom, bedroom-deck.
Workspace firefighting() {
    return make_workspace({"porch", "living", "kitchen", "deck", "dining", "bedroom"},
                          {{0, 1}, {0, 2}, {1, 4}, {1, 5}, {2, 3}, {2, 4}, {3, 5}});
}

// start - r2 - r3 - r4 - r5 - r6 - r7 - r8 - goal (hallway.regions of the paper).
Workspace hallway() {
    std::vector<std::pair<uint32_t, uint32_t>> adjacent;
    for (uint32_t r = 0; r + 1 < 9; ++r) adjacent.emplace_back(r, r + 1);
    return make_workspace({"start", "r2", "r3", "r4", "r5", "r6", "r7", "r8", "goal"}, adjacent);
}

TEST(GraphWorkspace, FirefightingDistancesByHand) {
    const WorkspaceGraph g(firefighting());
    const std::vector<Ids> expected{
        {0, 1, 1, 2, 2, 2},  // porch
        {1, 0, 2, 2, 1, 1},  // living
        {1, 2, 0, 1, 1, 2},  // kitchen
        {2, 2, 1, 0, 2, 1},  // deck
        {2, 1, 1, 2, 0, 2},  // dining
        {2, 1, 2, 1, 2, 0},  // bedroom
    };
    ASSERT_EQ(g.size(), 6U);
    for (uint32_t r = 0; r < 6; ++r) {
        EXPECT_EQ(g.distances_from(r), expected[r]) << g.name(r);
        EXPECT_EQ(g.eccentricity(r), 2U) << g.name(r);
    }
    EXPECT_EQ(g.distance(3, 0), 2U);
    EXPECT_EQ(g.diameter(), 2U);
    EXPECT_TRUE(g.connected());
}

TEST(GraphWorkspace, FirefightingPathsAndMoves) {
    const WorkspaceGraph g(firefighting());
    EXPECT_EQ(g.shortest_path("porch", "deck"), (Names{"porch", "kitchen", "deck"}));
    EXPECT_EQ(g.shortest_path("bedroom", "living"), (Names{"bedroom", "living"}));
    EXPECT_EQ(g.shortest_path("dining", "dining"), Names{"dining"});
    EXPECT_EQ(g.shortest_path(5, 0).size(), 3U);  // bedroom - living - porch
    EXPECT_EQ(g.shortest_path(5, 0), (Ids{5, 1, 0}));
    EXPECT_EQ(g.moves(0), (Ids{0, 1, 2})) << "staying is a move";
    EXPECT_EQ(g.moves(3), (Ids{2, 3, 5}));
}

TEST(GraphWorkspace, HallwayDiameterIsTheDistanceToTheGoal) {
    const WorkspaceGraph g(hallway());
    EXPECT_EQ(g.distance(0, 8), 8U);
    EXPECT_EQ(g.diameter(), 8U);
    EXPECT_EQ(g.eccentricity(0), 8U);
    EXPECT_EQ(g.eccentricity(4), 4U);
    EXPECT_EQ(g.eccentricity(6), 6U);
    EXPECT_EQ(g.shortest_path("start", "goal"), (Names{"start", "r2", "r3", "r4", "r5", "r6", "r7", "r8", "goal"}));
    EXPECT_EQ(g.shortest_path("r5", "r3"), (Names{"r5", "r4", "r3"}));
}

TEST(GraphWorkspace, DisconnectedRegions) {
    const WorkspaceGraph g(make_workspace({"a", "b", "c", "d"}, {{0, 1}, {1, 2}}));
    EXPECT_FALSE(g.connected());
    EXPECT_EQ(g.distance(0, 3), kUnreachable);
    EXPECT_EQ(g.distance(0, 2), 2U);
    EXPECT_EQ(g.eccentricity(3), 0U);
    EXPECT_EQ(g.diameter(), 2U);
    EXPECT_TRUE(g.shortest_path(0, 3).empty());
    EXPECT_TRUE(g.shortest_path("d", "a").empty());
    EXPECT_EQ(g.moves(3), Ids{3});
}

TEST(GraphWorkspace, EmptyAndSingleRegionWorkspaces) {
    const WorkspaceGraph none(Workspace{});
    EXPECT_EQ(none.size(), 0U);
    EXPECT_EQ(none.diameter(), 0U);
    EXPECT_TRUE(none.connected());
    const WorkspaceGraph one(make_workspace({"only"}, {}));
    EXPECT_EQ(one.diameter(), 0U);
    EXPECT_EQ(one.shortest_path("only", "only"), Names{"only"});
}

TEST(GraphWorkspace, BadInputIsRejected) {
    EXPECT_THROW(WorkspaceGraph(make_workspace({"a", "b"}, {{0, 2}})), std::invalid_argument);
    const WorkspaceGraph g(firefighting());
    EXPECT_THROW((void)g.shortest_path("porch", "garage"), std::invalid_argument);
    EXPECT_THROW((void)g.distance(0, 6), std::out_of_range);
    EXPECT_THROW((void)g.moves(6), std::out_of_range);
    EXPECT_THROW((void)g.name(6), std::out_of_range);
}

}  // namespace
}  // namespace gr1x
