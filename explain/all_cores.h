// Every minimal unrealizable core, not just one: unrealizable cores are not unique (a
// robot may be trapped by a deadlock and, independently, by a livelock). Enumerated over
// the guarantee groups with the realizability oracle, MARCO-style: a SAT "map" holds the
// subsets not yet explored; an unrealizable seed shrinks to a new minimal core (its
// supersets are then blocked), a realizable one grows to a maximal realizable set (its
// subsets are then blocked).
#pragma once

#include <cstdint>
#include <vector>

#include "explain/minimize.h"

namespace gr1x {

struct CoreEnumeration {
    std::vector<std::vector<GuaranteeRef>> cores;  // each minimal; in the order found
    bool complete = false;                         // false when `max_cores` stopped the search
    uint32_t realizability_checks = 0;
};

// At most `max_cores` minimal cores of the oracle's spec, which must be unrealizable.
CoreEnumeration enumerate_cores(RealizabilityOracle& oracle, uint32_t max_cores,
                                MinimizeMethod method = MinimizeMethod::QuickXplain);

}  // namespace gr1x
