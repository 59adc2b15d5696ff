#include "graph/workspace_graph.h"

#include <algorithm>
#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/visitors.hpp>
#include <boost/property_map/property_map.hpp>
#include <stdexcept>

namespace gr1x {
namespace {

RegionGraph build_graph(const Workspace& workspace) {
    const size_t n = workspace.pieces.size();
    RegionGraph g(n);
    for (uint32_t r = 0; r < n; ++r) boost::add_edge(r, r, g);
    for (const auto& [a, b] : workspace.adjacent) {
        if (a >= n || b >= n)
            throw std::invalid_argument("workspace: adjacency " + std::to_string(a) + " - " + std::to_string(b) +
                                        " names a piece beyond the " + std::to_string(n) + " pieces");
        if (a != b && !boost::edge(a, b, g).second) boost::add_edge(a, b, g);
    }
    return g;
}

// Distances and breadth-first tree parents from `source`, by boost::breadth_first_search.
void search_from(const RegionGraph& g, uint32_t source, std::vector<uint32_t>& distance,
                 std::vector<uint32_t>& parent) {
    const size_t n = boost::num_vertices(g);
    std::vector<size_t> steps(n, 0);
    std::vector<size_t> pred(n, n);
    std::vector<boost::default_color_type> color(n, boost::white_color);
    const auto index = boost::get(boost::vertex_index, g);
    boost::breadth_first_search(
        g, source,
        boost::visitor(
            boost::make_bfs_visitor(std::make_pair(
                boost::record_distances(boost::make_iterator_property_map(steps.begin(), index), boost::on_tree_edge()),
                boost::record_predecessors(boost::make_iterator_property_map(pred.begin(), index),
                                           boost::on_tree_edge()))))
            .color_map(boost::make_iterator_property_map(color.begin(), index)));
    distance.assign(n, kUnreachable);
    parent.assign(n, kUnreachable);
    for (size_t r = 0; r < n; ++r) {
        if (color[r] == boost::white_color) continue;
        distance[r] = static_cast<uint32_t>(steps[r]);
        if (pred[r] != n) parent[r] = static_cast<uint32_t>(pred[r]);
    }
}

}  // namespace

WorkspaceGraph::WorkspaceGraph(const Workspace& workspace) : graph_(build_graph(workspace)) {
    for (const auto& piece : workspace.pieces) names_.push_back(piece.label);
    distance_.resize(names_.size());
    parent_.resize(names_.size());
    for (uint32_t s = 0; s < names_.size(); ++s) search_from(graph_, s, distance_[s], parent_[s]);
}

void WorkspaceGraph::check(uint32_t region) const {
    if (region >= size())
        throw std::out_of_range("workspace: region " + std::to_string(region) + " of " + std::to_string(size()));
}

uint32_t WorkspaceGraph::index_of(const std::string& name) const {
    const auto it = std::find(names_.begin(), names_.end(), name);
    if (it == names_.end()) throw std::invalid_argument("workspace: no region called '" + name + "'");
    return static_cast<uint32_t>(it - names_.begin());
}

std::vector<uint32_t> WorkspaceGraph::moves(uint32_t region) const {
    check(region);
    std::vector<uint32_t> out;
    for (const auto v : boost::make_iterator_range(boost::adjacent_vertices(region, graph_)))
        out.push_back(static_cast<uint32_t>(v));
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

uint32_t WorkspaceGraph::distance(uint32_t a, uint32_t b) const {
    check(a);
    check(b);
    return distance_[a][b];
}

const std::vector<uint32_t>& WorkspaceGraph::distances_from(uint32_t region) const {
    check(region);
    return distance_[region];
}

uint32_t WorkspaceGraph::eccentricity(uint32_t region) const {
    uint32_t most = 0;
    for (const uint32_t d : distances_from(region))
        if (d != kUnreachable) most = std::max(most, d);
    return most;
}

uint32_t WorkspaceGraph::diameter() const {
    uint32_t most = 0;
    for (uint32_t r = 0; r < size(); ++r) most = std::max(most, eccentricity(r));
    return most;
}

bool WorkspaceGraph::connected() const {
    return std::none_of(distance_.begin(), distance_.end(), [](const std::vector<uint32_t>& row) {
        return std::find(row.begin(), row.end(), kUnreachable) != row.end();
    });
}

std::vector<uint32_t> WorkspaceGraph::shortest_path(uint32_t from, uint32_t to) const {
    if (distance(from, to) == kUnreachable) return {};
    std::vector<uint32_t> path{to};
    for (uint32_t r = to; r != from; r = parent_[from][r]) path.push_back(parent_[from][r]);
    std::reverse(path.begin(), path.end());
    return path;
}

std::vector<std::string> WorkspaceGraph::shortest_path(const std::string& from, const std::string& to) const {
    std::vector<std::string> out;
    for (const uint32_t r : shortest_path(index_of(from), index_of(to))) out.push_back(names_[r]);
    return out;
}

}  // namespace gr1x
