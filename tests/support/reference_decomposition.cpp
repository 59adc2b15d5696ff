#include "tests/support/reference_decomposition.h"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "spec/ltlmop/python_dict_order.h"

namespace gr1x::test {

namespace {

using ltlmop::Decomposition;
using ltlmop::DecompositionInput;
using ltlmop::MapPiece;
using ltlmop::PolygonSet;
using ltlmop::Ring;
using ltlmop::Shape;

// The straight vertices go, as LTLMoP prunes them (sine of the turn within 1e-9).
Ring pruned(Ring r) {
    for (bool changed = true; changed && r.size() > 3;) {
        changed = false;
        for (size_t i = 0; i < r.size() && r.size() > 3; ++i) {
            const Eigen::Vector2d u = r[i] - r[(i + r.size() - 1) % r.size()];
            const Eigen::Vector2d v = r[(i + 1) % r.size()] - r[i];
            if (u.isZero(0) || std::abs(u.x() * v.y() - u.y() * v.x()) <= 1e-9 * u.norm() * v.norm()) {
                r.erase(r.begin() + static_cast<std::ptrdiff_t>(i));
                changed = true;
            }
        }
    }
    return r;
}

bool has_repeated_vertex(const Ring& r) {
    for (size_t i = 0; i < r.size(); ++i)
        for (size_t j = i + 1; j < r.size(); ++j)
            if (r[i] == r[j]) return true;
    return false;
}

std::pair<double, double> lowest_corner(const Shape& s) {
    Eigen::Vector2d m = s.outer.front();
    for (const auto& p : s.outer) m = m.cwiseMin(p);
    return {m.x(), m.y()};
}

struct Cut {
    const DecompositionInput& in;
    std::vector<uint32_t> order;  // the areas in sorted name order
    std::vector<MapPiece> pieces;
    std::string why;

    void cut(const PolygonSet& cell, size_t depth, std::vector<uint32_t>& inside) {
        if (depth == order.size()) return emit(cell, inside);
        const PolygonSet& area = in.areas[order[depth]].area;
        if (area.empty() || !cell.bounds().intersects(area.bounds())) return cut(cell, depth + 1, inside);
        const PolygonSet outside = cell - area;
        const PolygonSet within = cell & area;
        if (!outside.empty()) cut(outside, depth + 1, inside);
        if (!within.empty()) {
            inside.push_back(order[depth]);
            cut(within, depth + 1, inside);
            inside.pop_back();
        }
    }

    void emit(const PolygonSet& cell, const std::vector<uint32_t>& inside) {
        std::vector<Shape> shapes = cell.shapes();
        for (const Shape& s : shapes) {
            bool repeats = has_repeated_vertex(s.outer);
            for (const Ring& h : s.holes) repeats = repeats || has_repeated_vertex(h);
            if (repeats) why = "a cell touches itself at a vertex";
        }
        std::stable_sort(shapes.begin(), shapes.end(),
                         [](const Shape& a, const Shape& b) { return lowest_corner(a) < lowest_corner(b); });
        std::vector<uint32_t> areas = inside;
        std::sort(areas.begin(), areas.end());
        for (const Shape& s : shapes) {
            Shape p{pruned(s.outer), {}};
            for (const Ring& h : s.holes) p.holes.push_back(pruned(h));
            pieces.push_back(MapPiece{"p" + std::to_string(pieces.size() + 1), std::move(p), areas});
        }
    }
};

using Edge = std::array<Eigen::Vector2d, 2>;

std::vector<Edge> edges_of(const Shape& s) {
    std::vector<Edge> out;
    const auto add = [&out](const Ring& r) {
        for (size_t k = 0; k < r.size(); ++k)
            if (r[k] != r[(k + 1) % r.size()]) out.push_back({r[k], r[(k + 1) % r.size()]});
    };
    add(s.outer);
    for (const Ring& h : s.holes) add(h);
    return out;
}

// f lies on e's line within `tol` and overlaps e by more than `tol`.
bool share(const Edge& e, const Edge& f, double tol) {
    const Eigen::Vector2d d = (e[1] - e[0]).normalized();
    const auto off_line = [&](const Eigen::Vector2d& p) {
        const Eigen::Vector2d q = p - e[0];
        return std::abs(q.x() * d.y() - q.y() * d.x()) > tol;
    };
    if (off_line(f[0]) || off_line(f[1])) return false;
    const double a = (f[0] - e[0]).dot(d);
    const double b = (f[1] - e[0]).dot(d);
    return std::min((e[1] - e[0]).dot(d), std::max(a, b)) - std::max(0.0, std::min(a, b)) > tol;
}

bool borders(const Shape& a, const Shape& b, double tol) {
    const std::vector<Edge> ea = edges_of(a);
    const std::vector<Edge> eb = edges_of(b);
    for (const Edge& e : ea)
        for (const Edge& f : eb)
            if (share(e, f, tol)) return true;
    return false;
}

}  // namespace

std::optional<Decomposition> reference_decomposition(const DecompositionInput& in, std::string& why) {
    Cut c{in, std::vector<uint32_t>(in.areas.size()), {}, {}};
    std::iota(c.order.begin(), c.order.end(), 0U);
    std::sort(c.order.begin(), c.order.end(),
              [&in](uint32_t a, uint32_t b) { return in.areas[a].name < in.areas[b].name; });
    std::vector<uint32_t> inside;
    c.cut(in.boundary, 0, inside);
    double largest = 0;
    for (const MapPiece& p : c.pieces) largest = std::max(largest, ltlmop::shape_area(p.shape));
    for (const MapPiece& p : c.pieces)
        if (ltlmop::shape_area(p.shape) < 1e-7 * largest) c.why = "a piece is a sliver";
    if (!c.why.empty()) {
        why = c.why;
        return std::nullopt;
    }
    ltlmop::PythonDictOrder dict;
    for (const MapPiece& p : c.pieces) dict.insert(p.name);
    Decomposition d;
    d.pieces_of.resize(in.areas.size());
    for (const std::string& name : dict.keys()) {
        const MapPiece& p = c.pieces[std::stoul(name.substr(1)) - 1];
        if (std::any_of(p.areas.begin(), p.areas.end(), [&in](uint32_t a) { return in.areas[a].obstacle; })) continue;
        for (const uint32_t a : p.areas) d.pieces_of[a].push_back(static_cast<uint32_t>(d.pieces.size()));
        d.pieces.push_back(p);
    }
    const Eigen::AlignedBox2d box = in.boundary.bounds();
    const double tol = 1e-6 * std::max(1.0, box.sizes().norm());
    for (uint32_t i = 0; i < d.pieces.size(); ++i)
        for (uint32_t j = i + 1; j < d.pieces.size(); ++j)
            if (borders(d.pieces[i].shape, d.pieces[j].shape, tol)) d.adjacent.emplace_back(i, j);
    return d;
}

}  // namespace gr1x::test
