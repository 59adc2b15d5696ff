// LTLMoP's decomposition of a map into pieces (its parseLP.py, redone): the boundary is cut
// by every area (regions, obstacles and locative areas) into the pieces that lie in exactly
// the same areas, the pieces of free space included; slivers are dropped; with `convexify`
// each piece is cut into convex ones (convex_partition.h); pieces of obstacles are removed;
// two pieces are adjacent when their borders share a segment of positive length.
//
// The pieces are named and ordered as LTLMoP names and orders them, so that the piece count
// of each area can be checked against the spec's RegionMapping and a controller's region
// bits mean what they mean to LTLMoP: the areas are taken in sorted name order and their
// subsets in LTLMoP's order (each area excluded before included), numbering p1, p2, ...;
// convex parts get the next numbers; the final order is that of LTLMoP's piece dictionary.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "spec/ltlmop/polygon_set.h"

namespace gr1x::ltlmop {

struct MapArea {
    std::string name;  // as LTLMoP names it: the region's name, "near$a$50", "between$a$and$b$"
    PolygonSet area;
    bool obstacle = false;
};

struct DecompositionInput {
    PolygonSet boundary;
    std::vector<MapArea> areas;
    bool convexify = true;
};

struct MapPiece {
    std::string name;             // "p13"
    Shape shape;                  // convex (no holes) when convexified
    std::vector<uint32_t> areas;  // the areas covering it (indices into the input), ascending
};

struct Decomposition {
    std::vector<MapPiece> pieces;                         // LTLMoP's order
    std::vector<std::vector<uint32_t>> pieces_of;         // per input area: its pieces, ascending (obstacles: none)
    std::vector<std::pair<uint32_t, uint32_t>> adjacent;  // first < second, sorted

    // The pieces that no area covers (LTLMoP's `others`).
    [[nodiscard]] std::vector<uint32_t> others() const;
};

// Throws ResourceLimit beyond 100000 pieces and GeometryError where Boost.Geometry fails.
[[nodiscard]] Decomposition decompose(const DecompositionInput& input);

}  // namespace gr1x::ltlmop
