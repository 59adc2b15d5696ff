// The system's winning region W = nu Z. AND_j mu Y. OR_i nu X. cox((J^s_j & Z') | Y' | (!J^e_i & X'))
// on the arena, goals read on edges; every inner nu X is one linear-time pass with
// per-move counters of good successors.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "solver/arena.h"
#include "solver/bitset.h"
#include "solver/resource_budget.h"

namespace gr1x {

struct SysFixpointOptions {
    bool ranks = false;  // keep the ranks a strategy needs
    // Called with a superset of W after each goal's mu Y; returning false stops early
    // (the initial condition is already lost).
    std::function<bool(const Bitset& upper_bound)> keep_going;
    std::function<void(const Progress&)> progress;
    // Checked before the ranks are allocated and during every pass (memory: the arena is
    // held in it; time). None: no limit.
    const ResourceBudget* budget = nullptr;
    // The arena's safety region nu Z. cox(Z) (SysFixpoint::safe of an earlier solve on the
    // same arena: it does not depend on the goals), so that it is not computed again.
    const Bitset* safe_region = nullptr;
};

struct SysFixpoint {
    Bitset winning;                 // W, or a superset when !complete
    Bitset safe;                    // the safety region nu Z. cox(Z), exact (W lies within it)
    bool complete = true;           // false when keep_going stopped it
    uint32_t iterations = 0;        // outer (Z) iterations
    uint64_t attractor_passes = 0;  // inner nu X computations, each linear in the arena
    // ranks[j][s]: the mu Y iterate (1-based) in which s entered, 0 when not in Y_j;
    // cell[j][s]: the first environment goal i whose nu X held s there. Final iteration only.
    std::vector<std::vector<uint32_t>> rank;
    std::vector<std::vector<uint32_t>> cell;
};

// Goals are bitsets over the arena's edges; by default the arena's own.
struct GoalSets {
    std::vector<Bitset> env;  // at least one (TRUE when the spec has none)
    std::vector<Bitset> sys;  // at least one
};

SysFixpoint solve_sys_fixpoint(const Arena& arena, const SysFixpointOptions& options);
SysFixpoint solve_sys_fixpoint(const Arena& arena, const GoalSets& goals, const SysFixpointOptions& options);

}  // namespace gr1x
