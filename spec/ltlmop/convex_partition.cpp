#include "spec/ltlmop/convex_partition.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <optional>
#include <set>
#include <tuple>

namespace gr1x::ltlmop {

namespace {

using V2 = Eigen::Vector2d;

// Turns whose sine is below this count as straight.
constexpr double kSine = 1e-9;

double cross(const V2& u, const V2& v) { return u.x() * v.y() - u.y() * v.x(); }

int orientation(const Ring& r) { return signed_area2(r) > 0 ? 1 : -1; }

// a -> b -> c turns to the inside (or goes straight) on a ring of orientation `s`.
bool convex_turn(const V2& a, const V2& b, const V2& c, int s) {
    const V2 u = b - a;
    const V2 v = c - b;
    return s * cross(u, v) >= -kSine * u.norm() * v.norm();
}

// Where `p` lies against the convex ring `poly` of orientation `s`: +1 strictly inside,
// 0 on its boundary, -1 outside.
int locate(const Ring& poly, int s, const V2& p) {
    int where = 1;
    for (size_t k = 0; k < poly.size(); ++k) {
        const V2& a = poly[k];
        const V2& b = poly[(k + 1) % poly.size()];
        const double c = s * cross(b - a, p - a);
        const double tol = kSine * (b - a).norm() * std::max(1.0, (p - a).norm());
        if (c < -tol) return -1;
        if (c <= tol) where = 0;
    }
    return where;
}

// The open segments ab and cd cross at one point inside both.
bool cross_properly(const V2& a, const V2& b, const V2& c, const V2& d) {
    const double d1 = cross(b - a, c - a);
    const double d2 = cross(b - a, d - a);
    const double d3 = cross(d - c, a - c);
    const double d4 = cross(d - c, b - c);
    return ((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0));
}

// The state of one MP5 run over a shape.
class Mp5 {
public:
    explicit Mp5(const Shape& s) : p_(s.outer), holes_(s.holes) {
        for (const Ring& h : holes_) hole_areas_.push_back(PolygonSet::of(h));
        if (orientation(p_) > 0) std::reverse(p_.begin(), p_.end());
        p_ = without_spikes(std::move(p_));
    }

    // Appends the convex polygons to `out`; false when the procedure gets stuck.
    bool run(std::vector<Ring>& out) {
        const size_t limit = 64 * (p_.size() + 8 * holes_.size() + 8) * (p_.size() + 8 * holes_.size() + 8);
        for (size_t step = 0; p_.size() >= 3; ++step) {
            if (step > limit || stuck_ > 4) return false;
            if (orientation(p_) != orientation_) std::reverse(p_.begin(), p_.end());
            std::vector<size_t> cand;
            if (const auto b = initial_vertex()) {
                cand = {*b, (*b + 1) % p_.size()};
            } else if (!notches_.empty()) {
                notches_.clear();
                orientation_ = -orientation_;
                if (++stuck_ > 2 && bridge_nearest_hole()) stuck_ = 0;
                continue;
            } else if (holes_.empty()) {
                out.push_back(p_);
                p_.clear();
                break;
            } else if (covered_hole(p_, orientation_)) {
                cand = {0, 1};
            } else {
                return false;
            }
            grow(cand);
            if (cand.size() > 2) start_ = p_[cand.back()];
            if (const auto m = cand.size() > 2 ? hole_to_merge(cand) : std::nullopt) {
                stuck_ = 0;
                notches_.clear();
                merge_hole(cand[0], m->first, m->second);
                continue;
            }
            while (cand.size() > 2 && overlaps_hole(cand)) cand.pop_back();
            if (cand.size() <= 2) {
                notches_.insert(cand[0]);
                continue;
            }
            stuck_ = 0;
            notches_.clear();
            start_ = p_[cand.back()];
            out.push_back(ring_of(cand));
            cut_off(cand);
        }
        return true;
    }

private:
    // The first notch at or after the vertex where the last polygon ended, not yet tried.
    std::optional<size_t> initial_vertex() const {
        const size_t n = p_.size();
        const auto at = std::find(p_.begin(), p_.end(), start_);
        const size_t first = at == p_.end() ? 0 : static_cast<size_t>(at - p_.begin());
        for (size_t k = 0; k < n; ++k) {
            const size_t b = (first + k) % n;
            if (notches_.count(b) == 0 && !convex_turn(p_[(b + n - 1) % n], p_[b], p_[(b + 1) % n], orientation_))
                return b;
        }
        return std::nullopt;
    }

    [[nodiscard]] Ring ring_of(const std::vector<size_t>& cand) const {
        Ring r;
        for (const size_t i : cand) r.push_back(p_[i]);
        return r;
    }

    // The index of a hole that lies wholly inside `poly` (inside or on it, which may not be
    // convex: it may be the remaining polygon P, whose area is then made once).
    std::optional<size_t> covered_hole(const Ring& poly, int s) const {
        const bool convex = is_convex(poly);
        std::optional<PolygonSet> area;
        const auto inside = [&](const V2& v) {
            if (convex) return locate(poly, s, v) >= 0;
            if (!area) area = PolygonSet::of(poly);
            return area->covers(v);
        };
        for (size_t h = 0; h < holes_.size(); ++h) {
            bool all = true;
            for (const V2& v : holes_[h]) all = all && inside(v);
            if (all) return h;
        }
        return std::nullopt;
    }

    // Grows the candidate along the boundary while it stays convex and no other vertex of P
    // lies inside it.
    void grow(std::vector<size_t>& cand) {
        const size_t n = p_.size();
        const size_t first = cand[0];
        const size_t second = cand[1];
        for (size_t step = 0; step < n; ++step) {
            const size_t i2 = cand.back();
            const size_t i1 = (i2 + n - 1) % n;
            const size_t i3 = (i2 + 1) % n;
            if (i3 == first) break;
            if (!convex_turn(p_[i1], p_[i2], p_[i3], orientation_) ||
                !convex_turn(p_[i2], p_[i3], p_[first], orientation_) ||
                !convex_turn(p_[i3], p_[first], p_[second], orientation_))
                break;
            cand.push_back(i3);
            if (vertex_inside(cand)) {
                cand.pop_back();
                break;
            }
        }
    }

    // A vertex of P lies strictly inside the candidate.
    [[nodiscard]] bool vertex_inside(const std::vector<size_t>& cand) const {
        const Ring poly = ring_of(cand);
        for (const V2& v : p_)
            if (std::find(poly.begin(), poly.end(), v) == poly.end() && locate(poly, orientation_, v) > 0) return true;
        return false;
    }

    // A hole overlaps the candidate without lying wholly inside it (LTLMoP does not check
    // this and would give a piece that overlaps the hole; here the candidate shrinks).
    [[nodiscard]] bool overlaps_hole(const std::vector<size_t>& cand) const {
        if (holes_.empty()) return false;
        const PolygonSet c = PolygonSet::of(ring_of(cand));
        for (const PolygonSet& hole : hole_areas_) {
            const double overlap = (c & hole).area();
            if (overlap > 1e-9 && overlap < hole.area() * (1 - 1e-9)) return true;
        }
        return false;
    }

    // The hole to bridge into P when the candidate covers one: (hole, vertex), the vertex
    // closest to the candidate's first vertex that the bridge reaches without crossing a hole.
    std::optional<std::pair<size_t, size_t>> hole_to_merge(const std::vector<size_t>& cand) const {
        const Ring poly = ring_of(cand);
        const auto covered = covered_hole(poly, orientation_);
        if (!covered) return std::nullopt;
        const V2& from = poly[0];
        size_t hole = *covered;
        V2 target = closest(holes_[hole], from);
        for (size_t guard = 0; guard < 64; ++guard) {
            std::optional<std::pair<size_t, V2>> nearer;
            for (size_t h = 0; h < holes_.size() && !nearer; ++h) nearer = crossing(h, from, target, poly);
            if (!nearer) break;
            hole = nearer->first;
            target = nearer->second;
        }
        const Ring& hr = holes_[hole];
        return std::pair(hole, static_cast<size_t>(std::find(hr.begin(), hr.end(), target) - hr.begin()));
    }

    static V2 closest(const Ring& ring, const V2& from) {
        V2 best = ring[0];
        for (const V2& v : ring)
            if ((v - from).norm() < (best - from).norm()) best = v;
        return best;
    }

    // When the bridge from..to crosses an edge of hole `h`: the nearest end of a crossed
    // edge that lies in the candidate.
    [[nodiscard]] std::optional<std::pair<size_t, V2>> crossing(size_t h, const V2& from, const V2& to,
                                                                const Ring& poly) const {
        const Ring& r = holes_[h];
        std::optional<V2> best;
        for (size_t k = 0; k < r.size(); ++k) {
            const V2& a = r[k];
            const V2& b = r[(k + 1) % r.size()];
            if (!cross_properly(from, to, a, b)) continue;
            for (const V2& e : {a, b})
                if (locate(poly, orientation_, e) >= 0 && (!best || (e - from).norm() < (*best - from).norm()))
                    best = e;
        }
        if (!best) return std::nullopt;
        return std::pair(h, *best);
    }

    // Bridges hole `h` into P at vertex `b`: P[b], the hole from vertex `v` round to `v`
    // against P's direction, P[b] again, then the rest of P.
    void merge_hole(size_t b, size_t h, size_t v) {
        const Ring hole = holes_[h];
        holes_.erase(holes_.begin() + static_cast<std::ptrdiff_t>(h));
        hole_areas_.erase(hole_areas_.begin() + static_cast<std::ptrdiff_t>(h));
        Ring seq(hole.begin() + static_cast<std::ptrdiff_t>(v), hole.end());
        seq.insert(seq.end(), hole.begin(), hole.begin() + static_cast<std::ptrdiff_t>(v) + 1);
        if (orientation(hole) == orientation_) std::reverse(seq.begin(), seq.end());
        seq.push_back(p_[b]);
        p_.insert(p_.begin() + static_cast<std::ptrdiff_t>(b) + 1, seq.begin(), seq.end());
    }

    // When every notch fails in both directions because each candidate overlaps a hole:
    // bridges the hole nearest to a vertex of P that sees it (LTLMoP would cut pieces
    // overlapping the hole instead).
    bool bridge_nearest_hole() {
        if (holes_.empty()) return false;
        const PolygonSet inside = PolygonSet::of(p_, holes_);
        std::optional<std::tuple<double, size_t, size_t, size_t>> best;
        for (size_t i = 0; i < p_.size(); ++i)
            for (size_t h = 0; h < holes_.size(); ++h)
                for (size_t v = 0; v < holes_[h].size(); ++v) {
                    const double d = (holes_[h][v] - p_[i]).norm();
                    if ((!best || d < std::get<0>(*best)) && sees(p_[i], holes_[h][v], inside)) best = {d, i, h, v};
                }
        if (!best) return false;
        merge_hole(std::get<1>(*best), std::get<2>(*best), std::get<3>(*best));
        return true;
    }

    // The segment a-b runs inside the polygon: it crosses no edge and its middle is inside.
    [[nodiscard]] bool sees(const V2& a, const V2& b, const PolygonSet& inside) const {
        const auto crosses = [&](const Ring& r) {
            for (size_t k = 0; k < r.size(); ++k)
                if (cross_properly(a, b, r[k], r[(k + 1) % r.size()])) return true;
            return false;
        };
        if (crosses(p_)) return false;
        for (const Ring& h : holes_)
            if (crosses(h)) return false;
        return inside.covers((a + b) / 2);
    }

    // Removes the candidate's inner vertices from P: its first and last vertex stay, joined.
    void cut_off(const std::vector<size_t>& cand) {
        std::set<size_t> gone(cand.begin() + 1, cand.end() - 1);
        Ring rest;
        for (size_t i = 0; i < p_.size(); ++i)
            if (gone.count(i) == 0) rest.push_back(p_[i]);
        p_ = std::move(rest);
        p_ = without_spikes(std::move(p_));
    }

    Ring p_;
    std::vector<Ring> holes_;
    std::vector<PolygonSet> hole_areas_;  // PolygonSet::of(holes_[h]), made once
    int orientation_ = -1;
    std::set<size_t> notches_;
    V2 start_{0, 0};
    int stuck_ = 0;  // turns without a polygon found
};

// Merges parts two at a time while the union of a pair is one convex polygon. A pair found
// not to merge is not tried again until one of its parts has changed (each part has an id,
// renewed when it grows). Pre: the parts are convex and their interiors disjoint (the slabs
// of one shape).
std::vector<Ring> merge_convex(std::vector<PolygonSet> parts) {
    std::vector<size_t> id(parts.size());
    for (size_t k = 0; k < id.size(); ++k) id[k] = k;
    size_t next_id = parts.size();
    std::set<std::pair<size_t, size_t>> failed;
    const auto touch = [](const PolygonSet& a, const PolygonSet& b) {
        const Eigen::AlignedBox2d x = a.bounds();
        const Eigen::AlignedBox2d y = b.bounds();
        const V2 pad(1e-9 * (1 + x.sizes().norm()), 1e-9 * (1 + x.sizes().norm()));
        return Eigen::AlignedBox2d(x.min() - pad, x.max() + pad).intersects(y);
    };
    // The union of a and b (interiors disjoint) is their vertices' convex hull when it is convex:
    // a hull larger than the two parts by far more than the tolerance below (1e-6 against
    // 1e-9) rejects the pair without computing the union.
    const auto far_from_convex = [](const PolygonSet& a, const PolygonSet& b) {
        std::vector<V2> points;
        for (const PolygonSet* p : {&a, &b})
            for (const Shape& sh : p->shapes()) points.insert(points.end(), sh.outer.begin(), sh.outer.end());
        return PolygonSet::hull_of(points).area() > (a.area() + b.area()) * (1 + 1e-6) + 1e-6;
    };
    for (bool merged = true; merged;) {
        merged = false;
        for (size_t i = 0; i < parts.size(); ++i)
            for (size_t j = i + 1; j < parts.size(); ++j) {
                if (!touch(parts[i], parts[j]) || failed.count({id[i], id[j]}) != 0) continue;
                if (far_from_convex(parts[i], parts[j])) {
                    failed.emplace(id[i], id[j]);
                    continue;
                }
                const PolygonSet u = parts[i] | parts[j];
                if (u.shapes().size() != 1 || !u.shapes()[0].holes.empty() ||
                    u.convex_hull().area() > u.area() * (1 + 1e-9) + 1e-9) {
                    failed.emplace(id[i], id[j]);
                    continue;
                }
                parts[i] = u;
                id[i] = next_id++;
                parts.erase(parts.begin() + static_cast<std::ptrdiff_t>(j));
                id.erase(id.begin() + static_cast<std::ptrdiff_t>(j));
                --j;
                merged = true;
            }
    }
    std::vector<Ring> out;
    for (const PolygonSet& p : parts) out.push_back(p.shapes()[0].outer);
    return out;
}

// The fallback: horizontal slabs through every vertex cut the shape into trapezoids (convex,
// as no vertex lies inside a slab), which are then merged pairwise while their union stays
// convex. Always terminates and keeps the holes out.
std::vector<Ring> slabs(const Shape& s) {
    std::vector<double> ys;
    for (const V2& p : s.outer) ys.push_back(p.y());
    for (const Ring& h : s.holes)
        for (const V2& p : h) ys.push_back(p.y());
    std::sort(ys.begin(), ys.end());
    ys.erase(std::unique(ys.begin(), ys.end()), ys.end());
    const PolygonSet whole = PolygonSet::of(s);
    const Eigen::AlignedBox2d box = whole.bounds();
    const double x0 = box.min().x() - 1;
    const double x1 = box.max().x() + 1;
    std::vector<PolygonSet> parts;
    for (size_t k = 0; k + 1 < ys.size(); ++k) {
        const PolygonSet slab =
            whole & PolygonSet::of(Ring{{x0, ys[k]}, {x1, ys[k]}, {x1, ys[k + 1]}, {x0, ys[k + 1]}});
        for (const Shape& part : slab.shapes()) parts.push_back(PolygonSet::of(part.outer));
    }
    return merge_convex(std::move(parts));
}

bool tiles(const Shape& s, const std::vector<Ring>& parts) {
    double sum = 0;
    for (const Ring& r : parts) {
        if (!is_convex(r)) return false;
        sum += std::abs(signed_area2(r)) / 2;
    }
    const double whole = shape_area(s);
    return std::abs(sum - whole) <= 1e-7 * std::max(1.0, whole);
}

}  // namespace

bool is_convex(const Ring& ring) {
    if (ring.size() < 3) return false;
    const int s = orientation(ring);
    for (size_t b = 0; b < ring.size(); ++b)
        if (!convex_turn(ring[(b + ring.size() - 1) % ring.size()], ring[b], ring[(b + 1) % ring.size()], s))
            return false;
    return true;
}

std::vector<Ring> convex_partition(const Shape& shape) {
    std::vector<Ring> parts;
    Mp5 mp5(shape);
    if (mp5.run(parts)) {
        std::vector<Ring> kept;
        for (Ring& r : parts) {
            r = without_spikes(std::move(r));
            if (r.size() >= 3 && std::abs(signed_area2(r)) > 1e-12) kept.push_back(std::move(r));
        }
        if (tiles(shape, kept)) return kept;
    }
    return slabs(shape);
}

}  // namespace gr1x::ltlmop
