// The livelock unrolling of Raman & Kress-Gazit: Psi_live^d(B_k, C, phi_s^t).
//
// For a cycle C = (q_0, ..., q_{m-1}) of counterstrategy nodes and depth d:
//   hard   the whole state of q_0 at step 0;
//   hard   Psi_X^{d+1}(C): the environment part of the state of q_{t mod m} at every step t = 1..d
//          (the cycle's input sequence replayed, whatever the robot does);
//   groups every system safety conjunct at every step 0..d-1 (one selector per conjunct);
//   hard   B_k^d: system goal k holds at some step 0..d (a goal that reads primed
//          variables, a transition goal, at some step 0..d-1), one clause over the goal's
//          literal at each step.
// UNSAT with every group: the robot cannot reach goal k within d moves against that input
// sequence, so "the goal is never reached" is what the group-MUS explains (a B_k that
// asserted the goal false at every step would be satisfied by any idle robot). Unsound
// when the environment reacts to the robot (see unroll_reactive.h).
#pragma once

#include <cstdint>
#include <span>

#include "encoder/unroll.h"
#include "solver/strategy.h"
#include "spec/gr1_spec.h"

namespace gr1x::encoder {

// Throws std::invalid_argument on an empty cycle or an unknown node id, std::out_of_range
// on an unknown goal.
[[nodiscard]] Unrolling unroll_paper(const Gr1Spec& spec, const Counterstrategy& cs, std::span<const uint32_t> cycle,
                                     uint32_t goal, uint32_t depth, const UnrollOptions& options = {},
                                     ResourceBudget* budget = nullptr);

}  // namespace gr1x::encoder
