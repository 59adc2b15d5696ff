#include "spec/ltlmop/shared_borders.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "spec/ltlmop/box_index.h"

namespace gr1x::ltlmop {

namespace {

using V2 = Eigen::Vector2d;
using Edge = Segment;

std::vector<Edge> edges_of(const Shape& s) {
    std::vector<Edge> out;
    auto add = [&out](const Ring& r) {
        for (size_t k = 0; k < r.size(); ++k) {
            const V2& a = r[k];
            const V2& b = r[(k + 1) % r.size()];
            if (a != b) out.push_back({a, b});
        }
    };
    add(s.outer);
    for (const Ring& h : s.holes) add(h);
    return out;
}

double distance_to_line(const V2& p, const V2& a, const V2& dir) {
    const V2 d = p - a;
    return std::abs(d.x() * dir.y() - d.y() * dir.x());
}

// The two edges lie on one line and overlap by more than `tol`.
bool share(const Edge& e, const Edge& f, double tol) {
    const V2 dir = (e[1] - e[0]).normalized();
    if (distance_to_line(f[0], e[0], dir) > tol || distance_to_line(f[1], e[0], dir) > tol) return false;
    const double e1 = (e[1] - e[0]).dot(dir);
    const double f0 = (f[0] - e[0]).dot(dir);
    const double f1 = (f[1] - e[0]).dot(dir);
    const double lo = std::max(0.0, std::min(f0, f1));
    const double hi = std::min(e1, std::max(f0, f1));
    return hi - lo > tol;
}

}  // namespace

std::vector<std::pair<uint32_t, uint32_t>> shared_borders(const std::vector<Shape>& shapes, double tolerance) {
    std::vector<std::vector<Edge>> edges;
    std::vector<Eigen::AlignedBox2d> boxes;
    for (const Shape& s : shapes) {
        edges.push_back(edges_of(s));
        boxes.push_back(box_of(edges.back(), tolerance));
    }
    const BoxIndex index(boxes);
    std::vector<std::pair<uint32_t, uint32_t>> out;
    for (uint32_t i = 0; i < shapes.size(); ++i)
        for (const uint32_t j : index.meeting(boxes[i])) {
            if (j <= i || !boxes[i].intersects(boxes[j])) continue;
            bool touching = false;
            for (const Edge& e : edges[i]) {
                for (const Edge& f : edges[j]) touching = touching || share(e, f, tolerance);
                if (touching) break;
            }
            if (touching) out.emplace_back(i, j);
        }
    return out;
}

}  // namespace gr1x::ltlmop
