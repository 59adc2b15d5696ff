// Controllers and counterstrategies as Boost.Graph directed graphs, and the node sets the
// explanations start from (deadlocks, Q_k).
#pragma once

#include <boost/graph/adjacency_list.hpp>
#include <cstdint>
#include <vector>

#include "solver/strategy.h"

namespace gr1x {

// Vertex v is node v of the strategy or counterstrategy; one edge u -> v per distinct
// successor v of node u, in the order of first occurrence in `successors`. In-edges are
// available (bidirectional), so predecessors can be listed too.
using NodeGraph = boost::adjacency_list<boost::vecS, boost::vecS, boost::bidirectionalS>;

// Throw std::invalid_argument when a successor or initial node is not a node.
[[nodiscard]] NodeGraph counterstrategy_graph(const Counterstrategy& cs);
[[nodiscard]] NodeGraph strategy_graph(const Strategy& strategy);
// An estimate of the bytes `g` holds, for the memory account: per vertex its two edge
// vectors (out and in) with their allocations, per edge a node of the edge list (listS:
// two links, the ends, the allocator's header) and an entry in each of the two vectors,
// which grow by doubling.
[[nodiscard]] uint64_t graph_bytes(const NodeGraph& g);

// Counterstrategy nodes whose input leaves the system no legal reply, ascending.
[[nodiscard]] std::vector<uint32_t> deadlock_nodes(const Counterstrategy& cs);
// Q_k: the counterstrategy nodes whose prevented system goal (gamma_goals) is k, ascending.
// Deadlock nodes with that goal are included.
[[nodiscard]] std::vector<uint32_t> nodes_with_sys_goal(const Counterstrategy& cs, uint32_t k);
// The distinct prevented system goals (the k with Q_k non-empty), ascending.
[[nodiscard]] std::vector<uint32_t> prevented_goals(const Counterstrategy& cs);
// The controller nodes pursuing system goal j, ascending.
[[nodiscard]] std::vector<uint32_t> nodes_with_goal(const Strategy& strategy, uint32_t j);

// The vertices reachable from `sources` (sources included), ascending.
// Throws std::invalid_argument when a source is not a vertex.
[[nodiscard]] std::vector<uint32_t> reachable_nodes(const NodeGraph& g, const std::vector<uint32_t>& sources);
// A path with the fewest edges from some source to some target, both ends included (a
// single vertex when a source is a target); empty when no target is reachable.
// Throws std::invalid_argument when a source or target is not a vertex.
[[nodiscard]] std::vector<uint32_t> shortest_path(const NodeGraph& g, const std::vector<uint32_t>& sources,
                                                  const std::vector<uint32_t>& targets);

}  // namespace gr1x
