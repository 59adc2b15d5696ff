// The straightforward computation of LTLMoP's map decomposition, the oracle against which
// spec/ltlmop/decomposition.h is checked where it takes short cuts (a spatial index, cuts
// skipped where a cell and an area only touch, adjacency found through boxes). It shares
// the polygon operations (PolygonSet) and Python's dict order, nothing else: every area, in
// sorted name order, cuts every cell whose bounding box meets its own (outside, then
// inside, both computed each time), recursively; two pieces are adjacent when an edge of
// one and an edge of the other lie on one line and overlap, comparing every pair.
#pragma once

#include <optional>
#include <string>

#include "spec/ltlmop/decomposition.h"

namespace gr1x::test {

// The decomposition of `in` without convexify (in.convexify is ignored), or nothing (with
// the reason in `why`) for a map this reference leaves out: one whose cells touch
// themselves at a vertex or leave slivers.
[[nodiscard]] std::optional<ltlmop::Decomposition> reference_decomposition(const ltlmop::DecompositionInput& in,
                                                                           std::string& why);

}  // namespace gr1x::test
