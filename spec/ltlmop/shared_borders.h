// Which polygons of a tiling touch along a border: LTLMoP's adjacency of decomposed pieces.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "spec/ltlmop/polygon_set.h"

namespace gr1x::ltlmop {

// The pairs (i < j, sorted) of shapes whose boundaries (holes included) share a segment
// longer than `tolerance`: an edge of one and an edge of the other lie on one line within
// `tolerance` and overlap along it. Touching at a point is not sharing a border.
[[nodiscard]] std::vector<std::pair<uint32_t, uint32_t>> shared_borders(const std::vector<Shape>& shapes,
                                                                        double tolerance);

}  // namespace gr1x::ltlmop
