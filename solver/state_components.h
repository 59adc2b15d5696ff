// The strongly connected components of an arena's state graph (state s -> every target of
// its edges), for the diagnosis. graph/ (Boost.Graph) comes after solver/ and works on
// strategies, so it cannot serve here; solver/verify.cpp keeps its own copy on purpose (the
// checker shares no code with what it checks).
#pragma once

#include <cstdint>
#include <vector>

#include "solver/arena.h"

namespace gr1x {

struct StateComponents {
    // By state: its component, 0 .. count-1; an edge between two components goes from the
    // later-numbered one to the earlier (reverse topological order).
    std::vector<uint32_t> component;
    uint32_t count = 0;
};

// Tarjan's algorithm without recursion: linear in the arena.
StateComponents state_components(const Arena& a);

}  // namespace gr1x
