// Areas of the plane bounded by polygons, with the set operations that LTLMoP's map
// decomposition needs (intersection, difference, union, convex hull). Computed with
// Boost.Geometry; the header keeps Boost out of its users.
#pragma once

#include <Eigen/Geometry>
#include <stdexcept>
#include <vector>

namespace gr1x::ltlmop {

// Boost.Geometry could not compute a set operation on degenerate input.
class GeometryError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The vertices of a closed polygon boundary, in order, the first not repeated at the end.
using Ring = std::vector<Eigen::Vector2d>;

// One connected polygon: its outer boundary and its holes.
struct Shape {
    Ring outer;
    std::vector<Ring> holes;
};

// Every operation throws GeometryError where Boost.Geometry fails.
class PolygonSet {
public:
    PolygonSet() = default;
    // The area enclosed by `outer` minus its holes (any orientation; a ring with fewer
    // than three distinct vertices encloses nothing).
    static PolygonSet of(const Ring& outer, const std::vector<Ring>& holes = {});
    static PolygonSet of(const Shape& s) { return of(s.outer, s.holes); }
    // The same for an outline a user drew: throws std::invalid_argument when an edge of it
    // crosses another (repeated vertices and spikes are fine: they are removed).
    static PolygonSet of_drawn(const Ring& outer, const std::vector<Ring>& holes = {});
    // The convex hull of points (nothing when they all lie on one line).
    static PolygonSet hull_of(const std::vector<Eigen::Vector2d>& points);

    [[nodiscard]] PolygonSet operator&(const PolygonSet& other) const;  // intersection
    [[nodiscard]] PolygonSet operator-(const PolygonSet& other) const;  // difference
    [[nodiscard]] PolygonSet operator|(const PolygonSet& other) const;  // union
    [[nodiscard]] PolygonSet convex_hull() const;

    [[nodiscard]] double area() const;
    [[nodiscard]] bool empty() const { return shapes_.empty(); }
    [[nodiscard]] Eigen::AlignedBox2d bounds() const;
    // The connected polygons; outer rings run counterclockwise in the y-down picture
    // (negative signed area in the x-right, y-up sense), holes the other way.
    [[nodiscard]] const std::vector<Shape>& shapes() const { return shapes_; }
    // True when `p` lies inside or on the boundary.
    [[nodiscard]] bool covers(const Eigen::Vector2d& p) const;

private:
    std::vector<Shape> shapes_;
};

// The ring without repeated vertices and without the vertices where the boundary doubles
// back on itself (its two edges within 1e-4 of the same direction, as LTLMoP's MP5 drops
// them); empty when fewer than three vertices remain.
[[nodiscard]] Ring without_spikes(Ring ring);

// Twice the signed area of a ring (positive when counterclockwise with y up).
[[nodiscard]] double signed_area2(const Ring& ring);
// The area of one shape (outer minus holes).
[[nodiscard]] double shape_area(const Shape& s);

}  // namespace gr1x::ltlmop
