// The candidate repairs of an unrealizable specification, read off its explanation: the
// situations of its deadlocks, the inputs its livelock trap holds, the sentences of its core.
// Candidates are unverified; explain/repair.cpp checks each one.
#pragma once

#include <cstdint>
#include <vector>

#include "explain/explanation.h"
#include "explain/repair.h"
#include "spec/gr1_spec.h"

namespace gr1x {

struct RepairCandidate {
    RepairKind kind = RepairKind::EnvGoal;
    // EnvSafety: each situation is ruled out (the environment never gives `input` after
    // `state`). EnvGoal: one situation whose `input` the environment may not hold forever.
    // EnvInit: each situation's `input` (current values) is ruled out as a start.
    // WeakenGuarantee: the guarantee no longer binds right after `state` when `input` comes.
    std::vector<Situation> situations;
    Part part = Part::SysTrans;  // Weaken/DropGuarantee: the conjunct whose sentence is changed
    uint32_t index = 0;
    double restriction = 0;  // share of the situations an added assumption rules out
};

// Ordered weakest first: environment goals, then safeties ruling out the fewest situations,
// then initial conditions, then core safeties weakened (relaxed in the fewest situations
// first), then the removal of core sentences and robot starts (each once).
std::vector<RepairCandidate> repair_candidates(const Gr1Spec& spec, const Explanation& e);

}  // namespace gr1x
