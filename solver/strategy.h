// The explicit controller and counterstrategy that the solver produces.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "solver/resource_budget.h"

namespace gr1x {

// One value per specification variable, in the specification's variable order.
using Valuation = std::vector<int32_t>;

// A node of a controller: a game state together with the system goal pursued.
struct StrategyNode {
    Valuation state;
    uint32_t goal = 0;                 // index of the system goal pursued (the .aut rank)
    std::vector<uint32_t> successors;  // exactly one per legal environment input x';
                                       // successor state = (x', the system's reply y')
};

// A controller (Mealy machine with goal memory): from each node, for every legal input
// of the environment, the node reached after the system's reply.
struct Strategy {
    std::vector<StrategyNode> nodes;
    std::vector<uint32_t> initial;  // `all`: one per initial state; otherwise one per initial input
};

// A node of an environment counterstrategy (Definition 1 of Raman & Kress-Gazit):
// one input per state (delta_e), every legal system reply a successor (delta_s).
struct CounterNode {
    Valuation state;
    uint32_t env_goal = 0;             // i: the environment goal being pursued
    uint32_t sys_goal = 0;             // j: the system goal prevented (gamma_goals)
    Valuation input;                   // the environment's next input: full length, only the
                                       // environment variables are meaningful
    bool deadlock = false;             // `input` leaves the system no legal reply
    std::vector<uint32_t> successors;  // one per legal system reply y', state (input, y')
};

struct Counterstrategy {
    std::vector<CounterNode> nodes;
    // `all`: the losing initial states. `env-all-sys-exists`: every initial state with the
    // one initial input against which every allowed system start loses.
    std::vector<uint32_t> initial;
    // Built on an arena without the system's replies into states it has lost for sure
    // (SolveOptions::counterstrategy_without_lost_replies, solver/lost_states.h): a reply into
    // a state where the environment's current-state safeties E hold and a current-state system
    // safety fails is not among a node's successors, nor is such a start (but one per input).
    // Every such reply loses at once (the system has no move there); a reader that checks
    // that the nodes answer every reply counts these as answered.
    bool omits_lost_replies = false;
    // Variables left out of the arena's state (SolveOptions::counterstrategy_without_unread):
    // no transition or goal reads their current value, so the nodes' states hold only a
    // placeholder there (the lowest value), and two states that differ only there are one.
    // A reply's value of such a variable is read (primed) but tells no successor apart. An
    // initial condition may read one: a start's placeholder stands for the value it started
    // with, and an initial node's input may fail theta_e there. Sorted.
    std::vector<uint32_t> dropped_vars;
};

// Whether the states of `cs` carry variable `v` (it is not among Counterstrategy::dropped_vars).
[[nodiscard]] inline bool carries(const Counterstrategy& cs, uint32_t v) {
    return !std::binary_search(cs.dropped_vars.begin(), cs.dropped_vars.end(), v);
}

// The bytes a machine holds (its nodes, their valuations and successor lists), for the
// memory account of the phases that keep one.
[[nodiscard]] inline uint64_t bytes_of(const Counterstrategy& cs) {
    uint64_t b = heap_bytes(cs.nodes) + heap_bytes(cs.initial) + heap_bytes(cs.dropped_vars);
    for (const CounterNode& n : cs.nodes) b += heap_bytes(n.state) + heap_bytes(n.input) + heap_bytes(n.successors);
    return b;
}
[[nodiscard]] inline uint64_t bytes_of(const Strategy& s) {
    uint64_t b = heap_bytes(s.nodes) + heap_bytes(s.initial);
    for (const StrategyNode& n : s.nodes) b += heap_bytes(n.state) + heap_bytes(n.successors);
    return b;
}

}  // namespace gr1x
