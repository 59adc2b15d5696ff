#include "spec/ltlmop/locative_areas.h"

#include <cmath>

namespace gr1x::ltlmop {

namespace {

using V2 = Eigen::Vector2d;

// The outward unit normal of the edge p -> q on a ring of orientation `s` (+1: counterclockwise, y up).
V2 outward(const V2& p, const V2& q, int s) {
    const V2 d = (q - p).normalized();
    return s > 0 ? V2(d.y(), -d.x()) : V2(-d.y(), d.x());
}

// The point where the lines n1.x = c1 and n2.x = c2 meet (the normals are not parallel).
V2 meet(const V2& n1, double c1, const V2& n2, double c2) {
    const double det = n1.x() * n2.y() - n1.y() * n2.x();
    return V2((c1 * n2.y() - c2 * n1.y()) / det, (n1.x() * c2 - n2.x() * c1) / det);
}

}  // namespace

PolygonSet near_area(const Ring& outline, double distance) {
    Ring ring;
    for (const V2& p : outline)
        if (ring.empty() || ring.back() != p) ring.push_back(p);
    while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
    if (ring.size() < 3) return {};
    const int s = signed_area2(ring) > 0 ? 1 : -1;
    Ring points;
    for (size_t k = 0; k < ring.size(); ++k) {
        const V2& prev = ring[(k + ring.size() - 1) % ring.size()];
        const V2& v = ring[k];
        const V2& next = ring[(k + 1) % ring.size()];
        const V2 n1 = outward(prev, v, s);
        const V2 n2 = outward(v, next, s);
        const V2 mid = n1 + n2;
        if (mid.norm() < 1e-9 || std::abs(n1.x() * n2.y() - n1.y() * n2.x()) < 1e-9) {
            points.push_back(v + distance * n1);
            points.push_back(v + distance * n2);
            continue;
        }
        const V2 u = mid.normalized();  // the corner's bisector, pointing out
        const double tangent = u.dot(v) + distance;
        points.push_back(meet(n1, n1.dot(v) + distance, u, tangent));
        points.push_back(meet(n2, n2.dot(v) + distance, u, tangent));
    }
    return PolygonSet::hull_of(points);
}

PolygonSet between_area(const Ring& a, const Ring& b) {
    const PolygonSet pa = PolygonSet::of(a);
    const PolygonSet pb = PolygonSet::of(b);
    return (pa | pb).convex_hull() - pa - pb;
}

}  // namespace gr1x::ltlmop
