// Realizability proofs for the members of a LabelledArena's family that keep fewer
// guarantees than one solved member U: dropping a guarantee never hurts the robot, so U's
// winning region stays winning, and a member is realizable when the robot can force each
// of its starts into that region with the moves the member allows (the moves of U plus the
// replies into that region that only the dropped safeties forbade). One backward attractor
// pass over U's arena, no rebuild: the cheap necessity test of core minimization, where
// almost every check of a large core is realizable.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/arena.h"
#include "solver/bitset.h"
#include "solver/labelled_arena.h"
#include "solver/pod_vector.h"

namespace gr1x {

class SupersetWinning {
public:
    // Solves U = the member keeping `u` exactly (no early stop). `family` must outlive this.
    SupersetWinning(const LabelledArena& family, KeptConjuncts u, InitSemantics init);

    [[nodiscard]] const KeptConjuncts& member() const { return u_; }
    // Is U realizable?
    [[nodiscard]] bool realizable() const { return realizable_; }
    // keeps_within(keep, U)?
    [[nodiscard]] bool covers(const KeptConjuncts& keep) const;
    // True: the member keeping `keep` is realizable. False: not proved (it may still be).
    // Pre: covers(keep).
    [[nodiscard]] bool proves_realizable(const KeptConjuncts& keep) const;
    // What it holds (U's arena and the attractor's tables).
    [[nodiscard]] uint64_t bytes() const;

private:
    // The moves of arena_ that `keep` gives a reply into winning_ beyond U's.
    [[nodiscard]] std::vector<uint32_t> moves_gaining_replies(const KeptConjuncts& keep) const;

    const LabelledArena* family_;
    KeptConjuncts u_;
    InitSemantics init_;
    std::vector<uint32_t> id_;    // per base state of the family: its state in arena_, or kNoState
    Arena arena_;                 // U's arena
    Bitset winning_;              // U's winning region, exact
    Bitset replied_;              // per move of arena_: some successor in winning_
    std::vector<uint32_t> open_;  // per state of arena_: its moves without such a successor
    // Per state of arena_, the moves without such a successor that have an edge into it
    // (CSR): the attractor's predecessors, without the moves already replied.
    PodVector<uint32_t> open_pred_begin_, open_preds_;
    // Per state of arena_: its initial group (Arena::init_group_begin), or kNoState.
    std::vector<uint32_t> group_of_;
    // The initial condition outside winning_: the initial states (`all`) or the initial groups
    // without one (otherwise); per group, whether it still counts.
    uint32_t missing_ = 0;
    std::vector<bool> group_missing_;
    bool realizable_ = false;
};

}  // namespace gr1x
