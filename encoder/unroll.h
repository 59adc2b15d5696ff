// What the unrollings share, and the deadlock query.
//
// Every unrolling encodes the system safety conjuncts (spec.part(Part::SysTrans), topology
// included) as clause groups, one group per conjunct shared by all time steps, and the
// situation being explained (states, inputs, the counterstrategy) as hard clauses. Steps
// count from 0; a conjunct "at step t" reads the current variables at t, primed ones at t + 1.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "encoder/cnf.h"
#include "encoder/tseitin.h"
#include "solver/strategy.h"
#include "spec/gr1_spec.h"

namespace gr1x::encoder {

struct UnrollOptions {
    // System safety conjuncts of these origins are hard clauses instead of groups (e.g.
    // Origin::Topology to treat the workspace as fixed; by default every conjunct is a group
    // and the MUS tries topology groups for removal last).
    std::vector<Origin> hard_origins;
    // The counterstrategy omits the replies into lost states (Counterstrategy::
    // omits_lost_replies): the queries that ask for a reply (deadlock, closure) also read, at
    // the reply's state, each safety's lost-reply closure (lost_reply_closures) in its group.
    bool lost_replies_closed = false;
};

// An encoded query: UNSAT with every group means the situation cannot be escaped.
struct Unrolling {
    Encoding encoding;
    std::vector<GroupId> group_of_conjunct;  // per system safety conjunct: its group, or kHard
    uint32_t depth = 0;                      // the number of moves encoded
};

// Each unrolling's CNF is charged to `budget` (if any) while it is built and while the
// Unrolling lives (Cnf::charge_to).

// One group per system safety conjunct (kHard for hard origins), in conjunct order.
[[nodiscard]] std::vector<GroupId> add_safety_groups(Cnf& cnf, const Gr1Spec& spec, const UnrollOptions& options);

// The conjunct indices (within Part::SysTrans) of `groups`.
[[nodiscard]] std::vector<uint32_t> conjuncts_of(const Cnf& cnf, const std::vector<GroupId>& groups);

// Per system safety conjunct c: `!E | c_now`, with c_now the part of c that reads only the
// current state and E the environment's such part of rho_e (solver/lost_states.h); none when
// c has no such part. At the state a reply leads to, it fails exactly where the environment
// can move and c forbids every move of the system: such a reply loses at once.
[[nodiscard]] std::vector<std::optional<Formula>> lost_reply_closures(const Gr1Spec& spec);

// System goal `k`; TRUE for k == 0 when the spec has no system goal. Throws std::out_of_range.
[[nodiscard]] Formula system_goal(const Gr1Spec& spec, uint32_t k);

// psi_dead(q, x'): the state q at step 0 and the environment part of `input` at step 1 as
// hard unit clauses, every system safety conjunct at step 0 as its group (with
// lost_replies_closed, also its lost-reply closure at step 1). UNSAT iff the system has no
// legal reply to `input` in `state` (that does not lose at once); the group-MUS names the safeties that
// forbid every reply. A model's step-1 valuation (Encoding::decode) is a legal reply.
[[nodiscard]] Unrolling unroll_deadlock(const Gr1Spec& spec, const Valuation& state, const Valuation& input,
                                        const UnrollOptions& options = {}, ResourceBudget* budget = nullptr);

}  // namespace gr1x::encoder
