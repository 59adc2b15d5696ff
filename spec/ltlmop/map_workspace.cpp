#include "spec/ltlmop/map_workspace.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <string_view>
#include <unordered_map>

#include "spec/ltlmop/decomposition.h"
#include "spec/ltlmop/locative_areas.h"
#include "spec/ltlmop/text_util.h"
#include "spec/ltlmop/topology.h"
#include "spec/text_file.h"

namespace gr1x::ltlmop {

namespace {

std::optional<uint32_t> boundary_of(const RegionsFile& map) {
    for (uint32_t i = 0; i < map.regions.size(); ++i)
        if (is_boundary(map.regions[i].name)) return i;
    return std::nullopt;
}

bool has_polygon(const RegionShape& r) { return r.polygon.size() >= 3; }

// Why the map cannot be decomposed (empty when it can).
std::string why_not_decomposed(const RegionsFile& map, const RobotRegions& robot) {
    const auto b = boundary_of(map);
    if (!b) return "the map has no 'boundary' region";
    if (!has_polygon(map.regions[*b])) return "the map has no polygons (only its topology)";
    for (const uint32_t i : robot.file_index)
        if (!has_polygon(map.regions[i])) return "region '" + map.regions[i].name + "' has no polygon";
    return "";
}

Outline outline_of(const Shape& s) { return Outline{s.outer, s.holes}; }

Region room(const RegionShape& r, RegionKind kind) {
    Region out{r.name, kind, {}, r.color, {}};
    if (has_polygon(r)) out.outlines.push_back(Outline{r.polygon, r.holes});
    return out;
}

void add_obstacles(const RegionsFile& map, Workspace& ws) {
    for (const uint32_t o : map.obstacles) ws.regions.push_back(room(map.regions[o], RegionKind::Obstacle));
}

// Every region one piece, adjacent as the Transitions (or identical faces) say.
Workspace identity_workspace(const RegionsFile& map, const RobotRegions& robot) {
    Workspace ws;
    for (uint32_t i = 0; i < robot.size(); ++i) {
        const RegionShape& r = map.regions[robot.file_index[i]];
        ws.regions.push_back(room(r, RegionKind::Room));
        ws.regions.back().pieces = {i};
        Piece p;
        p.regions = {i};
        if (has_polygon(r)) p.outline = Outline{r.polygon, r.holes};
        p.ltlmop_name = r.name;
        p.ltlmop_index = i;
        ws.pieces.push_back(std::move(p));
    }
    add_obstacles(map, ws);
    ws.adjacent = adjacency(map, robot);
    label_pieces(ws);
    return ws;
}

// Coordinates beyond this are not a drawn map (LTLMoP's are pixels) and would overflow the
// geometry's arithmetic.
constexpr double kMaxCoordinate = 1e9;

// A region's polygon as an area; throws SourceError at the region when it cannot be one.
PolygonSet drawn_area(const RegionShape& r) {
    const auto check = [&r](const std::vector<Eigen::Vector2d>& ring) {
        for (const auto& p : ring)
            if (!(std::abs(p.x()) <= kMaxCoordinate && std::abs(p.y()) <= kMaxCoordinate))
                throw SourceError(r.pos, "region '" + printable(r.name) + "' has a vertex beyond 1e9",
                                  "gr1x decomposes maps whose coordinates lie within -1e9..1e9");
    };
    check(r.polygon);
    for (const auto& h : r.holes) check(h);
    try {
        return PolygonSet::of_drawn(r.polygon, r.holes);
    } catch (const std::invalid_argument& e) {
        throw SourceError(r.pos, "region '" + printable(r.name) + "' cannot be decomposed: " + e.what(),
                          "fix its polygon in LTLMoP's region editor, or set 'decompose: False'");
    }
}

// The input of the decomposition: every region but the boundary (obstacles included), then
// the locative areas, each under LTLMoP's name.
DecompositionInput decomposition_input(const RegionsFile& map, const std::vector<Locative>& locatives, bool convexify) {
    DecompositionInput in;
    in.convexify = convexify;
    in.boundary = drawn_area(map.regions[*boundary_of(map)]);
    for (uint32_t i = 0; i < map.regions.size(); ++i) {
        const RegionShape& r = map.regions[i];
        if (is_boundary(r.name)) continue;
        in.areas.push_back(MapArea{r.name, drawn_area(r), map.is_obstacle(i)});
    }
    for (const Locative& l : locatives) {
        const Ring& a = map.regions[*map.find(l.a)].polygon;
        const PolygonSet area = l.kind == Locative::Kind::Near ? near_area(a, l.distance)
                                                               : between_area(a, map.regions[*map.find(l.b)].polygon);
        in.areas.push_back(MapArea{l.key(), area, false});
    }
    return in;
}

// Rooms in robot order, then locatives: the workspace region of each decomposition area.
std::vector<int32_t> region_of_area(const RegionsFile& map, const RobotRegions& robot, const DecompositionInput& in,
                                    size_t locatives) {
    std::vector<int32_t> out(in.areas.size(), -1);
    std::unordered_map<std::string_view, int32_t> robot_index;  // region names are unique
    for (uint32_t i = 0; i < robot.size(); ++i)
        robot_index.emplace(map.regions[robot.file_index[i]].name, static_cast<int32_t>(i));
    for (uint32_t a = 0; a + locatives < in.areas.size(); ++a)
        if (const auto it = robot_index.find(in.areas[a].name); it != robot_index.end()) out[a] = it->second;
    for (size_t k = 0; k < locatives; ++k)
        out[in.areas.size() - locatives + k] = static_cast<int32_t>(robot.size() + k);
    return out;
}

// The domain order of the pieces: by the regions they lie in (free space last), then left
// to right and top to bottom.
std::vector<uint32_t> domain_order(const std::vector<Piece>& pieces) {
    std::vector<uint32_t> order(pieces.size());
    std::iota(order.begin(), order.end(), 0U);
    const auto corner = [&pieces](uint32_t i) {
        Eigen::Vector2d m(0, 0);
        if (!pieces[i].outline.polygon.empty()) m = pieces[i].outline.polygon.front();
        for (const auto& p : pieces[i].outline.polygon) m = m.cwiseMin(p);
        return std::pair(m.x(), m.y());
    };
    std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) {
        const auto& ra = pieces[a].regions;
        const auto& rb = pieces[b].regions;
        if (ra.empty() != rb.empty()) return rb.empty();
        if (ra != rb) return ra < rb;
        return corner(a) < corner(b);
    });
    return order;
}

Workspace workspace_of(const Decomposition& d, const std::vector<int32_t>& region_of, const RegionsFile& map,
                       const RobotRegions& robot, const std::vector<Locative>& locatives) {
    Workspace ws;
    ws.decomposed = true;
    for (const uint32_t i : robot.file_index) ws.regions.push_back(room(map.regions[i], RegionKind::Room));
    for (const Locative& l : locatives) ws.regions.push_back(Region{l.phrase(), RegionKind::Locative, {}, {}, {}});
    std::vector<Piece> pieces;
    for (uint32_t i = 0; i < d.pieces.size(); ++i) {
        Piece p;
        for (const uint32_t a : d.pieces[i].areas)
            if (region_of[a] >= 0) p.regions.push_back(static_cast<uint32_t>(region_of[a]));
        std::sort(p.regions.begin(), p.regions.end());
        p.outline = outline_of(d.pieces[i].shape);
        p.ltlmop_name = d.pieces[i].name;
        p.ltlmop_index = i;
        pieces.push_back(std::move(p));
    }
    const std::vector<uint32_t> order = domain_order(pieces);
    std::vector<uint32_t> position(order.size());
    for (uint32_t k = 0; k < order.size(); ++k) position[order[k]] = k;
    for (const uint32_t i : order) ws.pieces.push_back(std::move(pieces[i]));
    for (uint32_t k = 0; k < ws.pieces.size(); ++k)
        for (const uint32_t r : ws.pieces[k].regions) ws.regions[r].pieces.push_back(k);
    for (const auto& [a, b] : d.adjacent)
        ws.adjacent.emplace_back(std::min(position[a], position[b]), std::max(position[a], position[b]));
    std::sort(ws.adjacent.begin(), ws.adjacent.end());
    add_obstacles(map, ws);
    label_pieces(ws);
    return ws;
}

// The outline of each locative area: the union of its pieces.
void outline_locatives(Workspace& ws) {
    for (Region& r : ws.regions) {
        if (r.kind != RegionKind::Locative) continue;
        PolygonSet all;
        for (const uint32_t p : r.pieces)
            all = all | PolygonSet::of(ws.pieces[p].outline.polygon, ws.pieces[p].outline.holes);
        for (const Shape& s : all.shapes()) r.outlines.push_back(outline_of(s));
    }
}

// Warns where the spec's RegionMapping (what LTLMoP computed when it last compiled the spec)
// gives an area another number of pieces than this decomposition.
void compare_mapping(const SpecFile& spec, const Decomposition& d, const DecompositionInput& in,
                     std::vector<std::string>& warnings) {
    std::map<std::string, std::vector<uint32_t>> computed;
    for (uint32_t a = 0; a < in.areas.size(); ++a)
        if (!in.areas[a].obstacle) computed[in.areas[a].name] = d.pieces_of[a];
    computed["others"] = d.others();
    std::map<std::string, uint32_t> seen;
    for (const MappingEntry& e : spec.region_mapping) {
        const std::string name = iequals(e.region, "others") ? "others" : e.region;
        const auto warn = [&](const std::string& what) {
            warnings.push_back(e.pos.to_string() + ": warning: " + what);
        };
        if (const auto [it, fresh] = seen.emplace(name, e.pos.line); !fresh) {
            warn("RegionMapping lists '" + printable(name) + "' twice (also on line " + std::to_string(it->second) +
                 ")");
            continue;
        }
        const auto it = computed.find(name);
        if (it == computed.end()) {
            if (name.find('$') == std::string::npos)
                warn("RegionMapping names '" + printable(name) +
                     "', which is not a region of the map; gr1x decomposes the map itself");
            continue;
        }
        const size_t have = it->second.size();
        if (have == e.pieces.size()) continue;
        const std::string recorded = e.pieces.empty()
                                         ? "no pieces"
                                         : std::to_string(e.pieces.size()) + " piece" +
                                               (e.pieces.size() == 1 ? "" : "s") + " (" + join(e.pieces, ", ") + ")";
        warn("RegionMapping gives '" + printable(name) + "' " + recorded + "; gr1x's decomposition of the map gives " +
             std::to_string(have));
    }
    if (spec.region_mapping.empty()) return;
    for (const MapArea& a : in.areas)
        if (!a.obstacle && a.name.find('$') == std::string::npos && seen.count(a.name) == 0)
            warnings.push_back(spec.region_mapping[0].pos.to_string() + ": warning: RegionMapping has no entry for '" +
                               a.name + "'; gr1x decomposes the map itself");
}

MapWorkspace decomposed(const RegionsFile& map, const RobotRegions& robot, const SpecFile& spec,
                        std::vector<std::string>& warnings) {
    std::vector<std::string> names;
    for (const RegionShape& r : map.regions)
        if (!is_boundary(r.name)) names.push_back(r.name);
    MapWorkspace out;
    out.locatives = find_locatives(spec.spec, names);
    const DecompositionInput in = decomposition_input(map, out.locatives, spec.options.convexify);
    Decomposition d;
    try {
        d = decompose(in);
    } catch (const GeometryError& e) {
        throw SourceError(SourcePos{map.path, map.regions_line, 0},
                          std::string("the map could not be decomposed: ") + printable(e.what(), 200),
                          "look for regions whose outlines nearly coincide, or set 'decompose: False'");
    }
    out.workspace = workspace_of(d, region_of_area(map, robot, in, out.locatives.size()), map, robot, out.locatives);
    outline_locatives(out.workspace);
    if (spec.has_region_mapping) compare_mapping(spec, d, in, warnings);
    for (const Region& r : out.workspace.regions)
        if (r.kind != RegionKind::Obstacle && r.pieces.empty())
            warnings.push_back(SourcePos{map.path, map.regions_line, 0}.to_string() + ": warning: no part of '" +
                               r.name + "' is inside the boundary and outside the obstacles; it is never true");
    return out;
}

}  // namespace

MapWorkspace build_workspace(const RegionsFile& map, const RobotRegions& robot, const SpecFile& spec,
                             std::vector<std::string>& warnings) {
    const std::string why = why_not_decomposed(map, robot);
    if (spec.options.decompose && why.empty()) return decomposed(map, robot, spec, warnings);
    if (spec.options.decompose) check_identity_mapping(spec, map, robot, why, warnings);
    return MapWorkspace{identity_workspace(map, robot), {}};
}

}  // namespace gr1x::ltlmop
