// The robot's workspace: the user's regions, the pieces of the map the robot's location
// ranges over, and which pieces touch.
//
// Without decomposition every region is one piece. With LTLMoP's decomposition
// (docs/LTLMOP_DIVERGENCES.md) a piece is a convex part of the map that no region boundary
// crosses: it lies in every region that covers it (several where regions overlap) or in
// none (free space), and a region is the union of its pieces. The location variable's
// values are the pieces; everything shown to the user names them by their regions.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace gr1x {

// A polygon with holes; vertices absolute, y grows downward (LTLMoP's picture).
struct Outline {
    std::vector<Eigen::Vector2d> polygon;
    std::vector<std::vector<Eigen::Vector2d>> holes;
};

enum class RegionKind : uint8_t {
    Room,      // a region of the map file that sentences name
    Locative,  // an area named by a phrase: "between a and b", "near a", "within 40 of a"
    Obstacle,  // a region of the map the robot cannot enter (drawn, never a location)
};

struct Region {
    std::string name;  // as sentences name it
    RegionKind kind = RegionKind::Room;
    std::vector<Outline> outlines;  // its shape; empty for a map without geometry
    std::array<uint8_t, 3> color{128, 128, 128};
    std::vector<uint32_t> pieces;  // indices into Workspace::pieces, ascending (none for obstacles)
};

struct Piece {
    std::string label;              // the location value's name: unique, made of region names
    std::vector<uint32_t> regions;  // the rooms and locative areas covering it (ascending); none: free space
    Outline outline;                // empty for a map without geometry
    std::string ltlmop_name;        // LTLMoP's name: "p13" when decomposed, else the region's name
    uint32_t ltlmop_index = 0;      // its number in LTLMoP's region bits (its place in LTLMoP's map)
    uint32_t part = 1;              // it is part `part` (from 1) of the `parts` pieces lying in the
    uint32_t parts = 1;             //   same regions (set by label_pieces)
};

struct Workspace {
    std::vector<Region> regions;                          // rooms in map order, then locatives, then obstacles
    std::vector<Piece> pieces;                            // the location variable's values, in domain order
    std::vector<std::pair<uint32_t, uint32_t>> adjacent;  // pieces sharing a border; first < second, sorted
    uint32_t location_var = 0;                            // the Enum variable whose values are pieces
    bool decomposed = false;                              // the pieces come from LTLMoP's decomposition

    [[nodiscard]] bool are_adjacent(uint32_t a, uint32_t b) const;
    [[nodiscard]] std::vector<uint32_t> neighbours(uint32_t piece) const;
    // neighbours(p) of every piece p, in one pass over `adjacent`.
    [[nodiscard]] std::vector<std::vector<uint32_t>> neighbour_lists() const;
    // The piece labelled `label`, or -1.
    [[nodiscard]] int32_t find(const std::string& label) const;
    // The region called `name`, or -1.
    [[nodiscard]] int32_t find_region(const std::string& name) const;
    // Where the robot is when at `piece`, in the user's words: "kitchen", "kitchen and hall",
    // "free space", "r4 (part 1 of 2)".
    [[nodiscard]] std::string describe(uint32_t piece) const;
    // "from kitchen the robot can only stay or move to hall, free space"
    [[nodiscard]] std::string moves_text(uint32_t piece) const;
    // Some region or piece has a polygon to draw.
    [[nodiscard]] bool has_geometry() const;
};

// Gives every piece its label: the names of its regions joined by '+' ("kitchen+hall"), or
// "free_space"; with ".1", ".2", ... where several pieces lie in the same regions.
void label_pieces(Workspace& ws);

}  // namespace gr1x
