// States the system has lost for sure, known from the formulas alone (internal to the arena).
//
// A system safety conjunct c that reads only the current state (Spectra's `G p`) leaves the
// system no reply wherever it fails, so such a state is lost for the system unless the
// environment has no move there. When the environment's conjuncts that read next values allow
// some move from every valuation (checked by enumerating the current values they read), the
// environment has no move exactly where its current-state conjuncts E fail. Then, whatever the
// goals, a state with !E is won by the system and one with E & !c is lost: the arena needs only
// the states with E & C in full. Of a move's replies into won states one stands for the others;
// a reply into a lost state can be left out; of the initial states of one input, one won and one
// lost state stand for all the others. None of this changes the winner of the game or of any
// game on the same arena with other goals (what the diagnosis solves), nor the infinite paths
// (what its cooperative analyses read): every state left out is a dead end.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/move_enumerator.h"
#include "spec/formula.h"

namespace gr1x {

struct LostStates {
    bool applies = false;
    std::vector<Formula> kept;  // the conjuncts of E and of C: the states kept in full
    std::vector<Formula> won;   // !E (nothing when E is TRUE): the environment has no move
    std::vector<Formula> lost;  // E & !c for each c of C
};

// `env_trans`, `sys_trans`: the conjuncts of rho_e and rho_s; `env_vars`: the environment's
// variables; `domains`: every slot's domain (2n slots). Does not apply when rho_s has no
// current-state conjunct, or when more than `max_checks` valuations would need checking.
// Does `f` read the current state only (no next value, and some variable)? The conjuncts
// of rho_e and rho_s that make E and C above.
bool reads_current_state_only(const Formula& f);
// The conjunction of the pieces of `f` (split_conjuncts, as the arena splits rho_e and rho_s)
// that read the current state only; TRUE when there is none.
Formula current_state_part(const Formula& f);

LostStates lost_states(const std::vector<Formula>& env_trans, const std::vector<Formula>& sys_trans,
                       const std::vector<uint32_t>& env_vars, const std::vector<SlotDomain>& domains,
                       uint64_t max_checks);

}  // namespace gr1x
