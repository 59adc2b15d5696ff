#include "spec/ltlmop/decomposition.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <numeric>
#include <unordered_map>

#include "spec/ltlmop/box_index.h"
#include "spec/ltlmop/convex_partition.h"
#include "spec/ltlmop/python_dict_order.h"
#include "spec/ltlmop/shared_borders.h"
#include "spec/source_error.h"

namespace gr1x::ltlmop {

namespace {

// More pieces than this is not a map a robot moves in (a resource limit, exit 3).
constexpr uint32_t kMaxPieces = 100000;

// LTLMoP drops a piece whose area is below this fraction of the largest piece's.
constexpr double kSliver = 1e-7;
// Vertices whose turn has a smaller sine are on a straight line (LTLMoP prunes them).
constexpr double kStraight = 1e-9;

struct RawPiece {
    std::string name;
    Shape shape;
    std::vector<uint32_t> areas;
};

// The rings a ring falls into when it touches itself at a repeated vertex.
void split_at_repeats(const Ring& ring, std::vector<Ring>& out) {
    for (size_t i = 0; i < ring.size(); ++i)
        for (size_t j = i + 1; j < ring.size(); ++j) {
            if (ring[i] != ring[j]) continue;
            const Ring loop(ring.begin() + static_cast<std::ptrdiff_t>(i),
                            ring.begin() + static_cast<std::ptrdiff_t>(j));
            Ring rest(ring.begin(), ring.begin() + static_cast<std::ptrdiff_t>(i));
            rest.insert(rest.end(), ring.begin() + static_cast<std::ptrdiff_t>(j), ring.end());
            split_at_repeats(loop, out);
            split_at_repeats(rest, out);
            return;
        }
    if (ring.size() >= 3) out.push_back(ring);
}

Ring without_straight_vertices(Ring r) {
    bool changed = true;
    while (changed && r.size() > 3) {
        changed = false;
        for (size_t i = 0; i < r.size() && r.size() > 3; ++i) {
            const Eigen::Vector2d& a = r[(i + r.size() - 1) % r.size()];
            const Eigen::Vector2d& b = r[i];
            const Eigen::Vector2d& c = r[(i + 1) % r.size()];
            const Eigen::Vector2d u = b - a;
            const Eigen::Vector2d v = c - b;
            const double sine = u.x() * v.y() - u.y() * v.x();
            if (b == a || std::abs(sine) <= kStraight * u.norm() * v.norm()) {
                r.erase(r.begin() + static_cast<std::ptrdiff_t>(i));
                changed = true;
            }
        }
    }
    return r;
}

Shape pruned(const Shape& s) {
    Shape out{without_straight_vertices(s.outer), {}};
    for (const Ring& h : s.holes) out.holes.push_back(without_straight_vertices(h));
    return out;
}

// Left to right, then top to bottom: the order in which one cell's pieces are numbered.
bool before(const Shape& a, const Shape& b) {
    const auto key = [](const Shape& s) {
        Eigen::Vector2d m = s.outer.front();
        for (const auto& p : s.outer) m = m.cwiseMin(p);
        return std::pair(m.x(), m.y());
    };
    return key(a) < key(b);
}

// False when the boxes meet only along a line or at a point: then shapes within them share
// no interior and their intersection is empty.
bool boxes_meet_inside(const Eigen::AlignedBox2d& a, const Eigen::AlignedBox2d& b) {
    return (a.intersection(b).sizes().array() > 0).all();
}

// Cuts the boundary by every area in LTLMoP's order and numbers the pieces: depth first,
// each cell cut by the next area in sorted name order whose bounding box meets the cell's,
// the part outside the area before the part inside. Only those areas are visited: each cell
// carries the areas (by depth) whose boxes meet its own, taken from an rtree or, when its
// box lies within its parent's, from the parent's list. Iterative, so that thousands of
// areas do not exhaust the stack.
class Cutter {
public:
    explicit Cutter(const DecompositionInput& in) : in_(in) {
        order_.resize(in.areas.size());
        std::iota(order_.begin(), order_.end(), 0U);
        std::sort(order_.begin(), order_.end(),
                  [&in](uint32_t a, uint32_t b) { return in.areas[a].name < in.areas[b].name; });
        for (const uint32_t a : order_)
            boxes_.push_back(in.areas[a].area.empty() ? Eigen::AlignedBox2d() : in.areas[a].area.bounds());
    }

    std::vector<RawPiece> run(uint32_t& count) {
        const BoxIndex index(boxes_);
        std::vector<Cell> stack;
        stack.push_back(cell_of(in_.boundary, {}, 0, nullptr, index));
        while (!stack.empty()) {
            Cell c = std::move(stack.back());
            stack.pop_back();
            step(std::move(c), stack, index, count);
        }
        return std::move(out_);
    }

private:
    struct Cell {
        PolygonSet shape;
        Eigen::AlignedBox2d box;
        std::vector<uint32_t> inside;  // the areas it lies in, by input index, in depth order
        std::shared_ptr<const std::vector<uint32_t>> candidates;  // depths whose boxes may meet `box`, ascending
        size_t next = 0;                                          // the first candidate not yet cut by
    };

    // A cell cut by the areas from `depth` on; `parent` is the cell it was cut from.
    Cell cell_of(PolygonSet shape, std::vector<uint32_t> inside, uint32_t depth, const Cell* parent,
                 const BoxIndex& index) const {
        Cell c{std::move(shape), {}, std::move(inside), nullptr, 0};
        c.box = c.shape.bounds();
        if (parent != nullptr && parent->box.contains(c.box)) {
            c.candidates = parent->candidates;
            c.next = parent->next;
        } else {
            c.candidates = std::make_shared<const std::vector<uint32_t>>(index.meeting(c.box));
        }
        const auto& cs = *c.candidates;
        c.next = static_cast<size_t>(
            std::lower_bound(cs.begin() + static_cast<std::ptrdiff_t>(c.next), cs.end(), depth) - cs.begin());
        return c;
    }

    // Cuts `c` by its next area, pushing the inside part and then the outside part (which is
    // thus taken first), or emits it when no area is left.
    void step(Cell c, std::vector<Cell>& stack, const BoxIndex& index, uint32_t& count) {
        const auto& cs = *c.candidates;
        while (c.next < cs.size() && !c.box.intersects(boxes_[cs[c.next]])) ++c.next;
        if (c.next == cs.size()) return emit(c.shape, c.inside, count);
        const uint32_t depth = cs[c.next];
        const PolygonSet& area = in_.areas[order_[depth]].area;
        // The difference is taken even where the two only touch: Boost.Geometry then returns the
        // cell with its rings started elsewhere, and MP5 (convex_partition.h) depends on that start.
        PolygonSet outside = c.shape - area;
        if (PolygonSet within = boxes_meet_inside(c.box, boxes_[depth]) ? c.shape & area : PolygonSet();
            !within.empty()) {
            std::vector<uint32_t> inside = c.inside;
            inside.push_back(order_[depth]);
            stack.push_back(cell_of(std::move(within), std::move(inside), depth + 1, nullptr, index));
        }
        if (!outside.empty()) stack.push_back(cell_of(std::move(outside), std::move(c.inside), depth + 1, &c, index));
    }

    void emit(const PolygonSet& cell, const std::vector<uint32_t>& inside, uint32_t& count) {
        std::vector<uint32_t> areas = inside;
        std::sort(areas.begin(), areas.end());
        std::vector<Shape> shapes;
        for (const Shape& s : cell.shapes()) {
            std::vector<Ring> rings;
            split_at_repeats(s.outer, rings);
            for (const Ring& r : rings) {
                if (rings.size() == 1) {
                    shapes.push_back(s);
                    continue;
                }
                PolygonSet part = PolygonSet::of(r);
                for (const Ring& h : s.holes) part = part - PolygonSet::of(h);
                for (const Shape& p : part.shapes()) shapes.push_back(p);
            }
        }
        std::stable_sort(shapes.begin(), shapes.end(), before);
        if (count + shapes.size() > kMaxPieces)
            throw ResourceLimit("the decomposition of the map has more than " + std::to_string(kMaxPieces) + " pieces");
        for (Shape& s : shapes) out_.push_back(RawPiece{"p" + std::to_string(count++), pruned(s), areas});
    }

    const DecompositionInput& in_;
    std::vector<uint32_t> order_;             // depth -> input index
    std::vector<Eigen::AlignedBox2d> boxes_;  // by depth (empty for an empty area)
    std::vector<RawPiece> out_;
};

// LTLMoP's removeSmallRegions: pieces below kSliver of the largest go.
void drop_slivers(std::vector<RawPiece>& pieces, PythonDictOrder& dict) {
    double largest = 0;
    for (const RawPiece& p : pieces) largest = std::max(largest, shape_area(p.shape));
    std::vector<RawPiece> kept;
    for (RawPiece& p : pieces) {
        if (shape_area(p.shape) < kSliver * largest)
            dict.erase(p.name);
        else
            kept.push_back(std::move(p));
    }
    pieces = std::move(kept);
}

// Each piece's position by its name (names are unique).
std::unordered_map<std::string, size_t> positions_by_name(const std::vector<RawPiece>& pieces) {
    std::unordered_map<std::string, size_t> out;
    for (size_t i = 0; i < pieces.size(); ++i) out.emplace(pieces[i].name, i);
    return out;
}

// LTLMoP's convexify: in dictionary order, a piece that falls into several convex parts is
// replaced by them, numbered on; the rest keep their names.
std::vector<RawPiece> convexified(std::vector<RawPiece> pieces, const PythonDictOrder& dict, uint32_t& count,
                                  PythonDictOrder& out_dict) {
    std::vector<RawPiece> out;
    const auto position = positions_by_name(pieces);
    for (const std::string& name : dict.keys()) {
        const auto it = pieces.begin() + static_cast<std::ptrdiff_t>(position.at(name));
        const std::vector<Ring> parts = convex_partition(it->shape);
        if (parts.size() <= 1) {
            out_dict.insert(name);
            if (parts.size() == 1) it->shape = Shape{parts[0], {}};
            out.push_back(std::move(*it));
            continue;
        }
        for (const Ring& r : parts) {
            RawPiece p{"p" + std::to_string(count++), Shape{r, {}}, it->areas};
            out_dict.insert(p.name);
            out.push_back(std::move(p));
        }
    }
    return out;
}

bool in_obstacle(const RawPiece& p, const DecompositionInput& in) {
    return std::any_of(p.areas.begin(), p.areas.end(), [&in](uint32_t a) { return in.areas[a].obstacle; });
}

double scale_of(const DecompositionInput& in) {
    const Eigen::AlignedBox2d b = in.boundary.bounds();
    return b.isEmpty() ? 1.0 : std::max(1.0, b.sizes().norm());
}

}  // namespace

std::vector<uint32_t> Decomposition::others() const {
    std::vector<uint32_t> out;
    for (uint32_t i = 0; i < pieces.size(); ++i)
        if (pieces[i].areas.empty()) out.push_back(i);
    return out;
}

Decomposition decompose(const DecompositionInput& input) {
    uint32_t count = 1;
    std::vector<RawPiece> raw = Cutter(input).run(count);
    PythonDictOrder dict;
    for (const RawPiece& p : raw) dict.insert(p.name);
    drop_slivers(raw, dict);
    PythonDictOrder final_dict;
    if (input.convexify)
        raw = convexified(std::move(raw), dict, count, final_dict);
    else
        final_dict = dict;
    Decomposition d;
    d.pieces_of.resize(input.areas.size());
    const auto position = positions_by_name(raw);
    for (const std::string& name : final_dict.keys()) {
        const auto found = position.find(name);
        if (found == position.end()) continue;
        const auto it = raw.begin() + static_cast<std::ptrdiff_t>(found->second);
        if (in_obstacle(*it, input)) continue;
        for (const uint32_t a : it->areas) d.pieces_of[a].push_back(static_cast<uint32_t>(d.pieces.size()));
        d.pieces.push_back(MapPiece{it->name, std::move(it->shape), it->areas});
    }
    std::vector<Shape> shapes;
    for (const MapPiece& p : d.pieces) shapes.push_back(p.shape);
    d.adjacent = shared_borders(shapes, 1e-6 * scale_of(input));
    return d;
}

}  // namespace gr1x::ltlmop
