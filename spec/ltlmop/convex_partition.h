// Cutting a polygon (holes allowed) into convex polygons as LTLMoP's `convexify` does:
// the MP5 procedure (Fernandez, Canovas, Pereira 2000), which grows a convex polygon from a
// notch along the boundary, cuts it off and repeats, turning around when every notch has
// failed and bridging a hole into the boundary when a grown polygon would cover it.
#pragma once

#include <vector>

#include "spec/ltlmop/polygon_set.h"

namespace gr1x::ltlmop {

// The convex polygons (outer rings, no holes) that tile `shape`. A convex shape without
// holes comes back whole. Where MP5 gets stuck or its parts do not tile the shape (holes
// that no grown polygon covers whole), the shape is cut into horizontal trapezoids instead,
// merged while convex, so the answer always tiles the shape with convex polygons.
[[nodiscard]] std::vector<Ring> convex_partition(const Shape& shape);

// True when every turn of `ring` goes the same way (collinear vertices allowed).
[[nodiscard]] bool is_convex(const Ring& ring);

}  // namespace gr1x::ltlmop
