// The areas of LTLMoP's locative phrases (its regions.py): what "near R" / "within D of R"
// and "between A and B" cover on the map.
#pragma once

#include "spec/ltlmop/polygon_set.h"

namespace gr1x::ltlmop {

// Within `distance` of the polygon `outline`, over-estimated as LTLMoP does: every edge
// pushed out by `distance`, each corner cut by the tangent to the circle of that radius
// around it, and the convex hull of it all.
[[nodiscard]] PolygonSet near_area(const Ring& outline, double distance);

// Between two polygons: the convex hull of both, minus both.
[[nodiscard]] PolygonSet between_area(const Ring& a, const Ring& b);

}  // namespace gr1x::ltlmop
