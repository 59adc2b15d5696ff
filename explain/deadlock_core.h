// Deadlock cores: for every deadlock (state, input) of the counterstrategy, the group-MUS
// of psi_dead names the system safeties that together forbid every reply.
#pragma once

#include <functional>
#include <optional>
#include <vector>

#include "encoder/cnf.h"
#include "explain/explanation.h"

namespace gr1x {

// The group-MUS of psi_dead at one deadlock (state, input).
struct DeadlockMus {
    bool unsat = false;            // no reply of the system is legal there
    std::vector<uint32_t> safety;  // the SysTrans conjuncts that together forbid every reply, sorted
    uint64_t sat_calls = 0;
    uint64_t clauses = 0;  // of the query
};

// The safety conjuncts (among `within`, default all) that together forbid every reply at
// (state, input), with `lost_replies_closed` also those that lose at once
// (UnrollOptions::lost_replies_closed); `on_core` (if any) sees the query and the MUS's groups.
DeadlockMus deadlock_mus(
    const Gr1Spec& spec, const Valuation& state, const Valuation& input, bool lost_replies_closed,
    const std::optional<std::vector<uint32_t>>& within = std::nullopt,
    const std::function<void(const encoder::Cnf&, const std::vector<encoder::GroupId>&)>& on_core = {},
    ResourceBudget* budget = nullptr);

// The distinct deadlocks among `nodes` of `cs` (at most options.max_deadlocks explained,
// the rest listed in e.unexplained_deadlocks), each with a group-MUS of psi_dead among the
// safety conjuncts `within` (default: all). Appends to e.deadlocks, adds to e.sat_calls.
// The queries and their solvers are charged to `budget` (if any), one deadlock at a time.
void explain_deadlock_cases(const Gr1Spec& spec, const Counterstrategy& cs, const std::vector<uint32_t>& nodes,
                            const std::optional<std::vector<uint32_t>>& within, const ExplainOptions& options,
                            Explanation& e, ResourceBudget* budget = nullptr);

// The deadlock method of --unroll reactive or paper: the deadlocks of `cs` (a
// counterstrategy of the safety game, whose every play ends in a deadlock). Fills
// e.deadlocks, e.core.safety (the union), e.sat_calls.
void explain_deadlocks(const Gr1Spec& spec, const Counterstrategy& cs, const ExplainOptions& options, Explanation& e,
                       ResourceBudget* budget = nullptr);

}  // namespace gr1x
