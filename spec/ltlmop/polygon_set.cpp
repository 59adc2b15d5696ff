#include "spec/ltlmop/polygon_set.h"

#include <cmath>
#include <stdexcept>
#include <typeinfo>

#include "spec/ltlmop/boost_geometry.h"

namespace gr1x::ltlmop {

namespace {

namespace bg = boost::geometry;
using BPoint = bg::model::d2::point_xy<double>;
using BPolygon = bg::model::polygon<BPoint>;  // clockwise (y up), closed
using BMulti = bg::model::multi_polygon<BPolygon>;
using BRing = BPolygon::ring_type;

// Shapes with less area than this (in square map units) are rounding noise of the set
// operations, not parts of the map.
constexpr double kNoise = 1e-9;

BRing to_boost(const Ring& ring) {
    BRing out;
    out.reserve(ring.size() + 1);
    for (const auto& p : ring) out.emplace_back(p.x(), p.y());
    if (!ring.empty()) out.emplace_back(ring.front().x(), ring.front().y());
    return out;
}

Ring from_boost(const BRing& ring) {
    Ring out;
    out.reserve(ring.size());
    for (const auto& p : ring) out.emplace_back(p.x(), p.y());
    if (out.size() > 1 && out.front() == out.back()) out.pop_back();
    return out;
}

BMulti to_boost(const std::vector<Shape>& shapes) {
    BMulti out;
    out.reserve(shapes.size());
    for (const Shape& s : shapes) {
        BPolygon& p = out.emplace_back();
        p.outer() = to_boost(s.outer);
        p.inners().reserve(s.holes.size());
        for (const Ring& h : s.holes) p.inners().push_back(to_boost(h));
    }
    return out;
}

std::vector<Shape> from_boost(const BMulti& m) {
    std::vector<Shape> out;
    for (const BPolygon& p : m) {
        if (std::abs(bg::area(p)) < kNoise) continue;
        Shape s{from_boost(p.outer()), {}};
        for (const BRing& h : p.inners())
            if (std::abs(bg::area(h)) >= kNoise) s.holes.push_back(from_boost(h));
        out.push_back(std::move(s));
    }
    return out;
}

// Runs a Boost.Geometry computation, turning its exceptions into GeometryError.
template <class F>
void guarded(F f) {
    try {
        f();
    } catch (const bg::exception& e) {
        throw GeometryError(e.what());
    } catch (const std::bad_cast& e) {  // boost::numeric::bad_numeric_cast: coordinates overflow
        throw GeometryError(e.what());
    }
}

// A ring without repeated consecutive vertices.
Ring without_repeats(const Ring& ring) {
    Ring out;
    for (const auto& p : ring)
        if (out.empty() || out.back() != p) out.push_back(p);
    while (out.size() > 1 && out.front() == out.back()) out.pop_back();
    return out;
}

}  // namespace

Ring without_spikes(Ring ring) {
    constexpr double kSpikeCosine = 1e-4;
    bool changed = true;
    while (changed && ring.size() >= 3) {
        changed = false;
        for (size_t i = 0; i < ring.size() && !changed; ++i) {
            const Eigen::Vector2d& a = ring[(i + ring.size() - 1) % ring.size()];
            const Eigen::Vector2d& b = ring[i];
            const Eigen::Vector2d& c = ring[(i + 1) % ring.size()];
            const Eigen::Vector2d u = a - b;
            const Eigen::Vector2d v = c - b;
            changed = b == c ||
                      (u.norm() > 0 && v.norm() > 0 && std::abs(u.dot(v) / (u.norm() * v.norm()) - 1) < kSpikeCosine);
            if (changed) ring.erase(ring.begin() + static_cast<std::ptrdiff_t>(i));
        }
    }
    if (ring.size() < 3) ring.clear();
    return ring;
}

double signed_area2(const Ring& ring) {
    double a = 0;
    for (size_t k = 0; k < ring.size(); ++k) {
        const Eigen::Vector2d& p = ring[k];
        const Eigen::Vector2d& q = ring[(k + 1) % ring.size()];
        a += p.x() * q.y() - q.x() * p.y();
    }
    return a;
}

double shape_area(const Shape& s) {
    double a = std::abs(signed_area2(s.outer));
    for (const Ring& h : s.holes) a -= std::abs(signed_area2(h));
    return a / 2;
}

PolygonSet PolygonSet::of(const Ring& outer, const std::vector<Ring>& holes) {
    PolygonSet out;
    const Ring o = without_repeats(outer);
    if (o.size() < 3 || std::abs(signed_area2(o)) / 2 < kNoise) return out;
    BPolygon p;
    p.outer() = to_boost(o);
    for (const Ring& h : holes) {
        const Ring r = without_repeats(h);
        if (r.size() >= 3) p.inners().push_back(to_boost(r));
    }
    bg::correct(p);
    // A self-touching or self-crossing outline is made valid by uniting it with nothing.
    BMulti m;
    if (bg::is_valid(p)) {
        m.push_back(std::move(p));
    } else {
        BMulti empty;
        guarded([&] { bg::union_(BMulti{p}, empty, m); });
    }
    out.shapes_ = from_boost(m);
    return out;
}

namespace {

// True when an edge of the ring (spikes removed) crosses another.
bool crosses_itself(const Ring& ring) {
    const Ring r = without_spikes(ring);
    if (r.size() < 3) return false;
    BPolygon p;
    p.outer() = to_boost(r);
    bool crossing = false;
    guarded([&] { crossing = bg::intersects(p.outer()); });
    return crossing;
}

}  // namespace

PolygonSet PolygonSet::of_drawn(const Ring& outer, const std::vector<Ring>& holes) {
    if (crosses_itself(outer)) throw std::invalid_argument("its outline crosses itself");
    for (const Ring& h : holes)
        if (crosses_itself(h)) throw std::invalid_argument("the outline of one of its holes crosses itself");
    return of(outer, holes);
}

PolygonSet PolygonSet::operator&(const PolygonSet& other) const {
    PolygonSet out;
    if (empty() || other.empty()) return out;
    BMulti m;
    guarded([&] { bg::intersection(to_boost(shapes_), to_boost(other.shapes_), m); });
    out.shapes_ = from_boost(m);
    return out;
}

PolygonSet PolygonSet::operator-(const PolygonSet& other) const {
    if (empty() || other.empty()) return *this;
    PolygonSet out;
    BMulti m;
    guarded([&] { bg::difference(to_boost(shapes_), to_boost(other.shapes_), m); });
    out.shapes_ = from_boost(m);
    return out;
}

PolygonSet PolygonSet::operator|(const PolygonSet& other) const {
    if (empty()) return other;
    if (other.empty()) return *this;
    PolygonSet out;
    BMulti m;
    guarded([&] { bg::union_(to_boost(shapes_), to_boost(other.shapes_), m); });
    out.shapes_ = from_boost(m);
    return out;
}

PolygonSet PolygonSet::convex_hull() const {
    PolygonSet out;
    if (empty()) return out;
    BPolygon hull;
    guarded([&] { bg::convex_hull(to_boost(shapes_), hull); });
    out.shapes_ = from_boost(BMulti{hull});
    return out;
}

PolygonSet PolygonSet::hull_of(const std::vector<Eigen::Vector2d>& points) {
    bg::model::multi_point<BPoint> mp;
    for (const auto& p : points) mp.emplace_back(p.x(), p.y());
    PolygonSet out;
    if (mp.size() < 3) return out;
    BPolygon hull;
    guarded([&] { bg::convex_hull(mp, hull); });
    out.shapes_ = from_boost(BMulti{hull});
    return out;
}

double PolygonSet::area() const {
    double a = 0;
    for (const Shape& s : shapes_) a += shape_area(s);
    return a;
}

Eigen::AlignedBox2d PolygonSet::bounds() const {
    Eigen::AlignedBox2d b;
    for (const Shape& s : shapes_)
        for (const auto& p : s.outer) b.extend(p);
    return b;
}

bool PolygonSet::covers(const Eigen::Vector2d& p) const {
    const BPoint q(p.x(), p.y());
    for (const Shape& s : shapes_) {
        BPolygon poly;
        poly.outer() = to_boost(s.outer);
        for (const Ring& h : s.holes) poly.inners().push_back(to_boost(h));
        if (bg::covered_by(q, poly)) return true;
    }
    return false;
}

}  // namespace gr1x::ltlmop
