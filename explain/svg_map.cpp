// The map of the HTML report: the workspace's polygons, or the states laid out by MDS.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "explain/html_parts.h"
#include "graph/mds_layout.h"
#include "solver/export/strategy_export.h"

namespace gr1x::html {

std::string escape(std::string_view text) {
    std::string out;
    out.reserve(text.size());
    for (const char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#39;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string num(double x) {
    std::array<char, 32> buf{};
    std::snprintf(buf.data(), buf.size(), "%.1f", std::abs(x) < 0.05 ? 0.0 : x);
    return buf.data();
}

std::string hex_colour(const std::array<uint8_t, 3>& rgb) {
    std::array<char, 8> buf{};
    std::snprintf(buf.data(), buf.size(), "#%02x%02x%02x", rgb[0], rgb[1], rgb[2]);
    return buf.data();
}

ViewFrame::ViewFrame(const Eigen::AlignedBox2d& bounds, double width, double height, double margin, bool flip_y)
    : bounds_(bounds), height_(height), flip_y_(flip_y) {
    if (bounds_.isEmpty()) bounds_ = Eigen::AlignedBox2d(Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero());
    const Eigen::Vector2d size = bounds_.sizes();
    const double sx = size.x() > 1e-12 ? (width - 2 * margin) / size.x() : 1e12;
    const double sy = size.y() > 1e-12 ? (height - 2 * margin) / size.y() : 1e12;
    scale_ = std::min(sx, sy);
    if (scale_ >= 1e12) scale_ = 1;
    // Centre the drawing: the unused room is split evenly on both sides.
    origin_ = Eigen::Vector2d(width, height) / 2 - scale_ * size / 2;
}

Eigen::Vector2d ViewFrame::operator()(const Eigen::Vector2d& p) const {
    Eigen::Vector2d q = origin_ + scale_ * (p - bounds_.min());
    if (flip_y_) q.y() = height_ - q.y();
    return q;
}

void spread_coincident(std::vector<Eigen::Vector2d>& points, double gap) {
    auto crowded = [&](size_t k) {
        for (size_t j = 0; j < k; ++j)
            if ((points[j] - points[k]).norm() < gap) return true;
        return false;
    };
    for (size_t k = 1; k < points.size(); ++k) {
        const Eigen::Vector2d home = points[k];
        for (int turn = 1; turn < 200 && crowded(k); ++turn) {
            const double angle = 2.399963 * turn;  // the golden angle
            const double radius = gap * std::sqrt(static_cast<double>(turn)) * 0.6;
            points[k] = home + radius * Eigen::Vector2d(std::cos(angle), std::sin(angle));
        }
    }
}

namespace {

constexpr double kWidth = 800;
constexpr double kMargin = 30;

const char* kMarkers =
    "<defs><marker id=\"arrow\" viewBox=\"0 0 10 10\" refX=\"9\" refY=\"5\" markerWidth=\"7\" markerHeight=\"7\" "
    "orient=\"auto-start-reverse\"><path d=\"M0,0 L10,5 L0,10 z\" fill=\"#e07000\"/></marker></defs>\n";

// The area centroid of a simple polygon (the vertex mean when it has no area).
Eigen::Vector2d centroid(const std::vector<Eigen::Vector2d>& ring) {
    if (ring.empty()) return Eigen::Vector2d::Zero();
    double area2 = 0;
    Eigen::Vector2d c = Eigen::Vector2d::Zero();
    for (size_t k = 0; k < ring.size(); ++k) {
        const Eigen::Vector2d& a = ring[k];
        const Eigen::Vector2d& b = ring[(k + 1) % ring.size()];
        const double cross = a.x() * b.y() - b.x() * a.y();
        area2 += cross;
        c += cross * (a + b);
    }
    if (std::abs(area2) < 1e-9) {
        Eigen::Vector2d mean = Eigen::Vector2d::Zero();
        for (const auto& p : ring) mean += p;
        return mean / static_cast<double>(ring.size());
    }
    return c / (3 * area2);
}

std::string points_text(const std::vector<Eigen::Vector2d>& ring, const ViewFrame& f) {
    std::string s;
    for (const auto& p : ring) {
        const Eigen::Vector2d q = f(p);
        s += (s.empty() ? "" : " ") + num(q.x()) + "," + num(q.y());
    }
    return s;
}

std::string path_text(const Outline& o, const ViewFrame& f) {
    std::string d;
    auto ring = [&](const std::vector<Eigen::Vector2d>& pts) {
        for (size_t k = 0; k < pts.size(); ++k) {
            const Eigen::Vector2d q = f(pts[k]);
            d += (k == 0 ? "M" : " L") + num(q.x()) + "," + num(q.y());
        }
        if (!pts.empty()) d += " Z ";
    };
    ring(o.polygon);
    for (const auto& h : o.holes) ring(h);
    return d;
}

std::string paths_text(const std::vector<Outline>& outlines, const ViewFrame& f) {
    std::string d;
    for (const Outline& o : outlines) d += path_text(o, f);
    return d;
}

std::string classes(const char* base, bool trap, bool current) {
    return std::string(base) + (trap ? " trap" : "") + (current ? " current" : "");
}

std::string svg_open(double height, const std::string& label) {
    return "<svg id=\"map\" viewBox=\"0 0 " + num(kWidth) + " " + num(height) + "\" width=\"" + num(kWidth) +
           "\" height=\"" + num(height) + "\" role=\"img\" aria-label=\"" + escape(label) + "\">\n" + kMarkers;
}

// The closed path through the centres of the trap's consecutive distinct places.
std::string cycle_path(const std::vector<Eigen::Vector2d>& centres) {
    if (centres.size() < 2) return "";
    std::string d;
    for (size_t k = 0; k <= centres.size(); ++k) {
        const Eigen::Vector2d& p = centres[k % centres.size()];
        d += (k == 0 ? "M" : " L") + num(p.x()) + "," + num(p.y());
    }
    return "<path class=\"cycle-path\" d=\"" + d + "\"/>\n";
}

template <class Centre>
std::vector<Eigen::Vector2d> walk_centres(const std::vector<std::string>& keys, Centre centre_of) {
    std::vector<Eigen::Vector2d> out;
    std::string last;
    for (const auto& k : keys) {
        if (k.empty() || k == last) continue;
        if (auto c = centre_of(k)) out.push_back(*c);
        last = k;
    }
    if (out.size() > 1 && keys.size() > 1 && keys.front() == last) out.pop_back();
    return out;
}

}  // namespace

namespace {

constexpr std::array<uint8_t, 3> kFreeSpace{236, 236, 236};

// The colour a piece is filled with: its room's, the mean of its rooms' where they overlap,
// or that of free space.
std::array<uint8_t, 3> piece_colour(const Workspace& ws, const Piece& p) {
    std::array<uint32_t, 3> sum{0, 0, 0};
    uint32_t rooms = 0;
    for (const uint32_t r : p.regions) {
        if (ws.regions[r].kind != RegionKind::Room) continue;
        for (size_t c = 0; c < 3; ++c) sum[c] += ws.regions[r].color[c];
        ++rooms;
    }
    if (rooms == 0) return kFreeSpace;
    std::array<uint8_t, 3> out{};
    for (size_t c = 0; c < 3; ++c) out[c] = static_cast<uint8_t>((sum[c] + rooms / 2) / rooms);
    return out;
}

Eigen::AlignedBox2d map_bounds(const Workspace& ws) {
    Eigen::AlignedBox2d bounds;
    for (const Piece& p : ws.pieces)
        for (const auto& q : p.outline.polygon) bounds.extend(q);
    for (const Region& r : ws.regions)
        for (const Outline& o : r.outlines)
            for (const auto& q : o.polygon) bounds.extend(q);
    return bounds;
}

// One piece (a place the robot can be): filled, keyed by its label, titled in the user's words.
std::string piece_svg(const Workspace& ws, uint32_t k, const ViewFrame& frame, const std::string& cls,
                      const Eigen::Vector2d& c) {
    const Piece& p = ws.pieces[k];
    const std::string colour = hex_colour(piece_colour(ws, p));
    const std::string common = " class=\"" + cls + "\" data-key=\"" + escape(p.label) + "\" fill=\"" + colour +
                               "\" data-cx=\"" + num(c.x()) + "\" data-cy=\"" + num(c.y()) + "\"";
    std::ostringstream svg;
    if (p.outline.holes.empty())
        svg << "<polygon" << common << " points=\"" << points_text(p.outline.polygon, frame) << "\">";
    else
        svg << "<path" << common << " fill-rule=\"evenodd\" d=\"" << path_text(p.outline, frame) << "\">";
    svg << "<title>" << escape(ws.describe(k)) << "</title>"
        << (p.outline.holes.empty() ? "</polygon>\n" : "</path>\n");
    return svg.str();
}

// The regions drawn over the pieces: rooms outlined, locative areas dashed, obstacles dark.
std::string region_outlines(const Workspace& ws, const ViewFrame& frame) {
    std::ostringstream svg;
    for (const Region& r : ws.regions) {
        if (r.outlines.empty() || (!ws.decomposed && r.kind == RegionKind::Room)) continue;
        const char* cls = r.kind == RegionKind::Room       ? "outline"
                          : r.kind == RegionKind::Locative ? "outline locative"
                                                           : "obstacle";
        svg << "<path class=\"" << cls << "\" fill-rule=\"evenodd\" d=\"" << paths_text(r.outlines, frame)
            << "\"><title>" << escape(r.name) << (r.kind == RegionKind::Obstacle ? " (obstacle)" : "")
            << "</title></path>\n";
    }
    return svg.str();
}

double ring_area(const std::vector<Eigen::Vector2d>& ring) {
    double a2 = 0;
    for (size_t k = 0; k < ring.size(); ++k)
        a2 += ring[k].x() * ring[(k + 1) % ring.size()].y() - ring[(k + 1) % ring.size()].x() * ring[k].y();
    return std::abs(a2) / 2;
}

// Where a region's name goes: the centroid of its largest piece that lies in it alone (of
// its largest piece when none does, of its outline without pieces).
std::optional<Eigen::Vector2d> name_spot(const Workspace& ws, uint32_t r) {
    const Region& region = ws.regions[r];
    std::optional<uint32_t> best;
    bool best_own = false;
    for (const uint32_t p : region.pieces) {
        const bool own = ws.pieces[p].regions == std::vector<uint32_t>{r};
        const double a = ring_area(ws.pieces[p].outline.polygon);
        if (!best || (own && !best_own) || (own == best_own && a > ring_area(ws.pieces[*best].outline.polygon))) {
            best = p;
            best_own = own;
        }
    }
    if (best && ws.pieces[*best].outline.polygon.size() >= 3) return centroid(ws.pieces[*best].outline.polygon);
    if (!region.outlines.empty() && region.outlines[0].polygon.size() >= 3) return centroid(region.outlines[0].polygon);
    return std::nullopt;
}

std::string region_names(const Workspace& ws, const ViewFrame& frame) {
    std::ostringstream names;
    for (uint32_t k = 0; k < ws.regions.size(); ++k) {
        const Region& r = ws.regions[k];
        if (r.kind == RegionKind::Obstacle) continue;
        const auto spot = name_spot(ws, k);
        if (!spot) continue;
        const Eigen::Vector2d c = frame(*spot);
        names << "<text class=\"rname" << (r.kind == RegionKind::Locative ? " locative" : "") << "\" x=\"" << num(c.x())
              << "\" y=\"" << num(c.y() + (r.kind == RegionKind::Locative ? 16 : 0)) << "\">" << escape(r.name)
              << "</text>\n";
    }
    return names.str();
}

}  // namespace

MapDrawing workspace_map(const Workspace& ws, const Trap& trap) {
    MapDrawing m;
    const Eigen::AlignedBox2d bounds = map_bounds(ws);
    const double aspect = bounds.isEmpty() || bounds.sizes().x() <= 0 ? 1 : bounds.sizes().y() / bounds.sizes().x();
    const double height = std::clamp((kWidth - 2 * kMargin) * aspect + 2 * kMargin, 160.0, 900.0);
    const ViewFrame frame(bounds, kWidth, height, kMargin, false);  // LTLMoP's y grows downward, as SVG's
    std::set<std::string> trap_pieces;
    for (const TrapStep& s : trap.steps) {
        m.step_keys.push_back(s.region);
        trap_pieces.insert(s.region);
    }
    const std::string first = m.step_keys.empty() ? "" : m.step_keys.front();
    std::map<std::string, Eigen::Vector2d> centres;
    std::ostringstream svg;
    svg << svg_open(height, "the workspace map");
    for (uint32_t k = 0; k < ws.pieces.size(); ++k) {
        const Piece& p = ws.pieces[k];
        const Eigen::Vector2d c = frame(centroid(p.outline.polygon));
        centres[p.label] = c;
        m.places.push_back({p.label, Valuation(ws.location_var + 1, -1)});
        m.places.back().state[ws.location_var] = static_cast<int32_t>(k);
        const bool trapped = trap_pieces.count(p.label) > 0;
        const std::string cls = classes("region", trapped, p.label == first) + (ws.decomposed ? " piece" : "");
        svg << piece_svg(ws, k, frame, cls, c);
    }
    svg << region_outlines(ws, frame);
    if (trap.kind == "livelock")
        svg << cycle_path(walk_centres(m.step_keys, [&centres](const std::string& k) -> std::optional<Eigen::Vector2d> {
            const auto it = centres.find(k);
            return it == centres.end() ? std::nullopt : std::optional(it->second);
        }));
    svg << region_names(ws, frame) << "<text id=\"callout\" class=\"callout\"></text>\n</svg>\n";
    m.svg = svg.str();
    return m;
}

namespace {

struct StateSet {
    std::vector<Valuation> states;
    std::map<Valuation, uint32_t> index;
    uint32_t add(const Valuation& v) {
        const auto [it, inserted] = index.try_emplace(v, static_cast<uint32_t>(states.size()));
        if (inserted) states.push_back(v);
        return it->second;
    }
};

std::string summary_map(const Gr1Spec& spec, const StateSet& set, const std::vector<std::string>& keys,
                        std::vector<Place>& places) {
    std::ostringstream out;
    out << "<div id=\"map\"><p>" << set.states.size()
        << " states: too many to draw. The states of the trap:</p>\n<table class=\"summary-table\">"
        << "<tr><th>state</th><th>valuation</th></tr>\n";
    std::set<std::string> seen;
    for (size_t k = 0; k < keys.size(); ++k) {
        if (!seen.insert(keys[k]).second) continue;
        const uint32_t i = static_cast<uint32_t>(std::stoul(keys[k].substr(1)));
        places.push_back({keys[k], set.states[i]});
        out << "<tr class=\"state" << (k == 0 ? " current" : "") << "\" data-key=\"" << keys[k] << "\"><td>" << keys[k]
            << "</td><td>" << escape(valuation_text(spec, set.states[i])) << "</td></tr>\n";
    }
    out << "</table></div>\n";
    return out.str();
}

}  // namespace

MapDrawing state_map(const Gr1Spec& spec, const GroupedGraph& g, const Trap& trap, uint32_t max_nodes) {
    MapDrawing m;
    StateSet set;
    std::vector<uint32_t> node_state;
    for (const GraphNode& n : g.nodes) node_state.push_back(set.add(n.state));
    LayoutGraph layout;
    for (uint32_t q = 0; q < g.nodes.size(); ++q)
        for (const uint32_t s : g.nodes[q].successors)
            if (s < node_state.size()) layout.edges.emplace_back(node_state[q], node_state[s]);
    std::set<uint32_t> trap_states;
    for (const TrapStep& s : trap.steps) {
        const uint32_t i = set.add(s.state);
        trap_states.insert(i);
        m.step_keys.push_back("s" + std::to_string(i));
    }
    layout.vertices = static_cast<uint32_t>(set.states.size());
    if (set.states.size() > max_nodes) {
        m.svg = summary_map(spec, set, m.step_keys, m.places);
        return m;
    }
    const std::vector<Eigen::Vector2d> pts = mds_layout(layout);
    Eigen::AlignedBox2d bounds;
    for (const auto& p : pts) bounds.extend(p);
    const double height = 600;
    const ViewFrame frame(bounds, kWidth, height, 2 * kMargin, true);  // MDS's y grows upward
    std::vector<Eigen::Vector2d> at;
    for (const auto& p : pts) at.push_back(frame(p));
    spread_coincident(at, 22);
    std::ostringstream svg;
    svg << svg_open(height, "the states, laid out by multidimensional scaling of their distances");
    std::set<std::pair<uint32_t, uint32_t>> drawn;
    for (const auto& [a, b] : layout.edges)
        if (a != b && drawn.insert(std::minmax(a, b)).second)
            svg << "<line class=\"edge\" x1=\"" << num(at[a].x()) << "\" y1=\"" << num(at[a].y()) << "\" x2=\""
                << num(at[b].x()) << "\" y2=\"" << num(at[b].y()) << "\" style=\"marker-end:none\"/>\n";
    if (trap.kind == "livelock")
        svg << cycle_path(walk_centres(m.step_keys, [&at](const std::string& k) -> std::optional<Eigen::Vector2d> {
            return at[std::stoul(k.substr(1))];
        }));
    const std::string first = m.step_keys.empty() ? "" : m.step_keys.front();
    for (uint32_t i = 0; i < at.size(); ++i) {
        const std::string key = "s" + std::to_string(i);
        m.places.push_back({key, set.states[i]});
        svg << "<circle class=\"" << classes("state", trap_states.count(i) > 0, key == first) << "\" data-key=\"" << key
            << "\" data-cx=\"" << num(at[i].x()) << "\" data-cy=\"" << num(at[i].y()) << "\" cx=\"" << num(at[i].x())
            << "\" cy=\"" << num(at[i].y()) << "\" r=\"9\"><title>" << key << ": "
            << escape(valuation_text(spec, set.states[i])) << "</title></circle>\n"
            << "<text class=\"rname\" style=\"font-size:9px\" x=\"" << num(at[i].x()) << "\" y=\"" << num(at[i].y())
            << "\">" << i << "</text>\n";
    }
    svg << "<text id=\"callout\" class=\"callout\"></text>\n</svg>\n";
    m.svg = svg.str();
    return m;
}

namespace {

bool holds_at(const Place& p, const Situation& s) {
    return std::all_of(s.state.begin(), s.state.end(), [&](const Literal& l) {
        return l.var >= p.state.size() || p.state[l.var] < 0 || p.state[l.var] == l.value;
    });
}

}  // namespace

std::vector<std::string> situation_keys(const MapDrawing& m, const std::vector<Situation>& situations) {
    std::vector<std::string> out;
    for (const Place& p : m.places)
        if (std::any_of(situations.begin(), situations.end(), [&](const Situation& s) { return holds_at(p, s); }))
            out.push_back(p.key);
    return out;
}

}  // namespace gr1x::html
