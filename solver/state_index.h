// The states of an arena by their valuation: their ids sorted by packed key, looked up by
// binary search. The arena is passed to each call (the index holds no pointer to it).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "solver/arena.h"

namespace gr1x {

class StateIndex {
public:
    StateIndex() = default;
    explicit StateIndex(const Arena& arena);

    // The state of `arena` (the one indexed) whose variables have `values` (one per
    // variable, current slots), if there is one.
    [[nodiscard]] std::optional<uint32_t> find(const Arena& arena, const int32_t* values) const;
    [[nodiscard]] uint64_t bytes() const { return 4 * uint64_t{sorted_.capacity()}; }

private:
    std::vector<uint32_t> sorted_;  // state ids, ascending by packed valuation
};

}  // namespace gr1x
