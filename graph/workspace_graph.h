// The robot's workspace as a graph: one vertex per location (a region, or a piece of the
// decomposed map: Workspace::pieces), an edge between adjacent ones and a self-loop at every
// one (the robot may always stay). "Region" below means such a location; names are the
// pieces' labels. Distances count moves; they bound how deep an unrolling must go.
#pragma once

#include <boost/graph/adjacency_list.hpp>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "spec/workspace.h"

namespace gr1x {

using RegionGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;

// The distance between regions that no sequence of moves connects.
inline constexpr uint32_t kUnreachable = std::numeric_limits<uint32_t>::max();

class WorkspaceGraph {
public:
    // Throws std::invalid_argument when an adjacent pair names a region that does not exist.
    explicit WorkspaceGraph(const Workspace& workspace);

    [[nodiscard]] uint32_t size() const { return static_cast<uint32_t>(names_.size()); }
    [[nodiscard]] const RegionGraph& graph() const { return graph_; }
    [[nodiscard]] const std::string& name(uint32_t region) const { return names_.at(region); }

    // The regions reachable in one step: the region itself and its neighbours, ascending.
    [[nodiscard]] std::vector<uint32_t> moves(uint32_t region) const;
    // Fewest moves from a to b (0 when a == b), or kUnreachable.
    [[nodiscard]] uint32_t distance(uint32_t a, uint32_t b) const;
    // distance(region, r) for every region r.
    [[nodiscard]] const std::vector<uint32_t>& distances_from(uint32_t region) const;
    // The largest distance from `region` to a region reachable from it.
    [[nodiscard]] uint32_t eccentricity(uint32_t region) const;
    // The largest distance between two regions that are connected (0 without regions); use
    // connected() to know whether every pair is.
    [[nodiscard]] uint32_t diameter() const;
    // Every region can reach every other.
    [[nodiscard]] bool connected() const;
    // A shortest sequence of regions from `from` to `to`, both included; empty when unreachable.
    [[nodiscard]] std::vector<uint32_t> shortest_path(uint32_t from, uint32_t to) const;
    // The same by region names; throws std::invalid_argument for a name that is not a region.
    [[nodiscard]] std::vector<std::string> shortest_path(const std::string& from, const std::string& to) const;

    // All of the above throw std::out_of_range for a region index >= size().

private:
    void check(uint32_t region) const;
    [[nodiscard]] uint32_t index_of(const std::string& name) const;

    RegionGraph graph_;
    std::vector<std::string> names_;
    std::vector<std::vector<uint32_t>> distance_;  // all pairs, by breadth-first search from each region
    std::vector<std::vector<uint32_t>> parent_;    // parent_[s][r]: r's predecessor on a shortest path from s
};

}  // namespace gr1x
