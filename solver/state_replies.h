// The replies and starts a specification allows at given states, enumerated from its
// formulas without building its arena: what LabelledArena::successors and ::starts give
// for one member of a family, for a caller that needs them at a few states only (the
// closed nodes of a core's check).
#pragma once

#include <optional>
#include <vector>

#include "solver/move_enumerator.h"
#include "solver/strategy.h"
#include "spec/gr1_spec.h"

namespace gr1x {

class StateReplies {
public:
    explicit StateReplies(const Gr1Spec& spec);

    // The successor states the system may reply with from `state` when the environment
    // picks the environment part of `input` (full valuations), in the order of the
    // enumeration; none when rho_e does not allow that input there.
    [[nodiscard]] std::optional<std::vector<Valuation>> successors(const Valuation& state, const Valuation& input);
    // The initial states (theta_e & theta_s) whose environment part is `input`'s.
    [[nodiscard]] std::vector<Valuation> starts(const Valuation& input);
    // What grows with the states asked: the enumerators' caches.
    [[nodiscard]] uint64_t bytes() const { return replies_.cache_bytes() + initial_.cache_bytes(); }

private:
    // The states whose environment part is input's and system part a row of `sol`.
    [[nodiscard]] std::vector<Valuation> states(const MoveEnumerator::Solutions& sol, const Valuation& input) const;

    uint32_t n_;
    std::vector<uint32_t> env_vars_, sys_vars_;
    std::vector<CompiledFormula> env_trans_;
    MoveEnumerator replies_;  // the system's next values under rho_s
    MoveEnumerator initial_;  // the system's initial values under theta_e & theta_s
};

}  // namespace gr1x
