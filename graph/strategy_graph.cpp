#include "graph/strategy_graph.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "graph/bfs_path.h"

namespace gr1x {
namespace {

void check_node(size_t node, size_t count, const char* what) {
    if (node >= count)
        throw std::invalid_argument(std::string(what) + " " + std::to_string(node) + " is not one of the " +
                                    std::to_string(count) + " nodes");
}

// Adds u -> v for every distinct v of `successors`, in order of first occurrence;
// added[v] == u + 1 marks the successors of u already added.
void add_out_edges(NodeGraph& g, uint32_t u, const std::vector<uint32_t>& successors, std::vector<uint32_t>& added) {
    for (const uint32_t v : successors) {
        check_node(v, added.size(), "successor");
        if (added[v] == u + 1) continue;
        added[v] = u + 1;
        boost::add_edge(u, v, g);
    }
}

template <class Nodes>
NodeGraph build(const Nodes& nodes, const std::vector<uint32_t>& initial) {
    NodeGraph g(nodes.size());
    std::vector<uint32_t> added(nodes.size(), 0);
    for (size_t u = 0; u < nodes.size(); ++u) add_out_edges(g, static_cast<uint32_t>(u), nodes[u].successors, added);
    for (const uint32_t q : initial) check_node(q, nodes.size(), "initial node");
    return g;
}

template <class Nodes, class Keep>
std::vector<uint32_t> select(const Nodes& nodes, Keep keep) {
    std::vector<uint32_t> out;
    for (size_t q = 0; q < nodes.size(); ++q)
        if (keep(nodes[q])) out.push_back(static_cast<uint32_t>(q));
    return out;
}

std::vector<bool> membership(const std::vector<uint32_t>& members, size_t count) {
    std::vector<bool> in(count, false);
    for (const uint32_t v : members) {
        check_node(v, count, "target");
        in[v] = true;
    }
    return in;
}

}  // namespace

NodeGraph counterstrategy_graph(const Counterstrategy& cs) { return build(cs.nodes, cs.initial); }

NodeGraph strategy_graph(const Strategy& strategy) { return build(strategy.nodes, strategy.initial); }

uint64_t graph_bytes(const NodeGraph& g) {
    constexpr uint64_t kPerVertex = 2 * (24 + 16) + 8;
    constexpr uint64_t kPerEdge = (16 + 16 + 16) + 2 * 16 * 3 / 2;
    return boost::num_vertices(g) * kPerVertex + boost::num_edges(g) * kPerEdge;
}

std::vector<uint32_t> deadlock_nodes(const Counterstrategy& cs) {
    return select(cs.nodes, [](const CounterNode& n) { return n.deadlock; });
}

std::vector<uint32_t> nodes_with_sys_goal(const Counterstrategy& cs, uint32_t k) {
    return select(cs.nodes, [k](const CounterNode& n) { return n.sys_goal == k; });
}

std::vector<uint32_t> prevented_goals(const Counterstrategy& cs) {
    std::vector<uint32_t> goals;
    for (const auto& n : cs.nodes) goals.push_back(n.sys_goal);
    std::sort(goals.begin(), goals.end());
    goals.erase(std::unique(goals.begin(), goals.end()), goals.end());
    return goals;
}

std::vector<uint32_t> nodes_with_goal(const Strategy& strategy, uint32_t j) {
    return select(strategy.nodes, [j](const StrategyNode& n) { return n.goal == j; });
}

std::vector<uint32_t> reachable_nodes(const NodeGraph& g, const std::vector<uint32_t>& sources) {
    std::vector<uint32_t> seen;
    detail::PathSearch<NodeGraph> search(g);
    (void)search.find(sources, [&seen](uint32_t v) {
        seen.push_back(v);
        return false;
    });
    std::sort(seen.begin(), seen.end());
    return seen;
}

std::vector<uint32_t> shortest_path(const NodeGraph& g, const std::vector<uint32_t>& sources,
                                    const std::vector<uint32_t>& targets) {
    const std::vector<bool> is_target = membership(targets, boost::num_vertices(g));
    detail::PathSearch<NodeGraph> search(g);
    return search.find(sources, [&is_target](uint32_t v) { return static_cast<bool>(is_target[v]); });
}

}  // namespace gr1x
