#include "spec/ltlmop/topology.h"

#include <algorithm>

#include "spec/ltlmop/box_index.h"

namespace gr1x::ltlmop {

namespace {

using Face = Segment;
constexpr double kTolerance = 1e-6;

bool same_point(const Eigen::Vector2d& p, const Eigen::Vector2d& q) {
    return (p - q).cwiseAbs().maxCoeff() <= kTolerance;
}

bool same_face(const Face& f, const Face& g) {
    return (same_point(f[0], g[0]) && same_point(f[1], g[1])) || (same_point(f[0], g[1]) && same_point(f[1], g[0]));
}

void add_ring(const std::vector<Eigen::Vector2d>& ring, std::vector<Face>& out) {
    for (size_t i = 0; i < ring.size(); ++i) {
        const Eigen::Vector2d& p = ring[i];
        const Eigen::Vector2d& q = ring[(i + 1) % ring.size()];
        if (!same_point(p, q)) out.push_back({p, q});
    }
}

std::vector<Face> faces(const RegionShape& r) {
    std::vector<Face> out;
    add_ring(r.polygon, out);
    for (const auto& h : r.holes) add_ring(h, out);
    return out;
}

bool share_face(const std::vector<Face>& a, const std::vector<Face>& b) {
    for (const Face& f : a)
        for (const Face& g : b)
            if (same_face(f, g)) return true;
    return false;
}

// Only regions whose boxes (widened by the tolerance) meet can share a face.
std::vector<std::pair<uint32_t, uint32_t>> from_faces(const RegionsFile& map, const RobotRegions& robot) {
    std::vector<std::vector<Face>> fs;
    std::vector<Eigen::AlignedBox2d> boxes;
    for (const uint32_t i : robot.file_index) {
        fs.push_back(faces(map.regions[i]));
        boxes.push_back(box_of(fs.back(), kTolerance));
    }
    const BoxIndex index(boxes);
    std::vector<std::pair<uint32_t, uint32_t>> out;
    for (uint32_t a = 0; a < fs.size(); ++a)
        for (const uint32_t b : index.meeting(boxes[a]))
            if (b > a && share_face(fs[a], fs[b])) out.emplace_back(a, b);
    return out;
}

std::vector<std::pair<uint32_t, uint32_t>> from_transitions(const RegionsFile& map, const RobotRegions& robot) {
    std::vector<int64_t> robot_of(map.regions.size(), -1);
    for (size_t i = 0; i < robot.file_index.size(); ++i) robot_of[robot.file_index[i]] = static_cast<int64_t>(i);
    std::vector<std::pair<uint32_t, uint32_t>> out;
    for (const auto& t : map.transitions) {
        const int64_t a = robot_of[t.a];
        const int64_t b = robot_of[t.b];
        if (a < 0 || b < 0 || a == b || t.faces.empty()) continue;
        out.emplace_back(static_cast<uint32_t>(std::min(a, b)), static_cast<uint32_t>(std::max(a, b)));
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

// "from porch the robot may stay or move to living, kitchen"
std::string describe(const Workspace& ws, uint32_t p, const std::vector<uint32_t>& ns) {
    std::string s = "from " + ws.describe(p) + " the robot may stay";
    for (size_t k = 0; k < ns.size(); ++k) s += (k == 0 ? " or move to " : ", ") + ws.describe(ns[k]);
    return s;
}

// Where free space is defined: the boundary's definition.
SourcePos boundary_position(const RegionsFile& map) {
    for (const auto& r : map.regions)
        if (is_boundary(r.name)) return r.pos;
    return SourcePos{map.path, map.regions_line, 0};
}

// Where the piece is defined: its first region's definition, or `free_space`.
SourcePos position_of(const Workspace& ws, const RegionsFile& map, uint32_t p, const SourcePos& free_space) {
    for (const uint32_t r : ws.pieces[p].regions)
        if (const auto i = map.find(ws.regions[r].name)) return map.regions[*i].pos;
    return free_space;
}

}  // namespace

std::vector<std::pair<uint32_t, uint32_t>> adjacency(const RegionsFile& map, const RobotRegions& robot) {
    return map.has_transitions ? from_transitions(map, robot) : from_faces(map, robot);
}

std::vector<Conjunct> topology_conjuncts(const Workspace& ws, const RegionsFile& map) {
    std::vector<Conjunct> out;
    const uint32_t loc = ws.location_var;
    const auto neighbours = ws.neighbour_lists();
    const SourcePos free_space = boundary_position(map);
    for (uint32_t r = 0; r < ws.pieces.size(); ++r) {
        std::vector<Formula> moves{Formula::equals({loc, true}, static_cast<int32_t>(r))};
        for (const uint32_t n : neighbours[r]) moves.push_back(Formula::equals({loc, true}, static_cast<int32_t>(n)));
        Provenance p;
        p.part = Part::SysTrans;
        p.origin = Origin::Topology;
        p.pos = position_of(ws, map, r, free_space);
        p.sentence = describe(ws, r, neighbours[r]);
        p.region = ws.pieces[r].label;
        out.push_back(Conjunct{
            Formula::implies(Formula::equals({loc, false}, static_cast<int32_t>(r)), Formula::disj(std::move(moves))),
            std::move(p)});
    }
    return out;
}

}  // namespace gr1x::ltlmop
