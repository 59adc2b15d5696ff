// Why a specification is (un)realizable, on explicit sets, in the classification of
// LTLMoP's analysis: vacuous wins, deadlock or livelock, unsatisfiable or unrealizable,
// and the culprit goal.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "solver/arena.h"
#include "solver/resource_budget.h"
#include "spec/gr1_spec.h"

namespace gr1x {

enum class Failure : uint8_t { None, Deadlock, Livelock };
std::string_view failure_name(Failure f);  // "none", "deadlock", "livelock"

struct Diagnosis {
    bool realizable = false;
    bool vacuous = false;  // realizable only because the environment cannot keep its assumptions
    // Decided where vacuity cannot be told: on a part (partial_game.h), or keeping one reply
    // per move (SolveOptions::one_reply_first).
    bool vacuity_unknown = false;
    bool unsatisfiable = false;  // the robot fails whatever the environment does
    Failure failure = Failure::None;
    std::optional<uint32_t> culprit_goal;     // index in SysGoals: the first goal whose addition fails
    std::vector<uint32_t> unreachable_goals;  // system goals on no reachable move (whole unpruned arenas)
    std::vector<std::string> findings;        // LTLMoP's analysis messages
    std::string summary;                      // one or two sentences a robotics student understands
};

// Can both players together, from the initial condition (under `init`), meet every goal
// infinitely often? On a partial arena (Arena::complete() false) nullopt when the part
// built cannot tell.
std::optional<bool> cooperatively_satisfiable(const Arena& arena, InitSemantics init);

// `realizable` is the verdict solve() gave on the same arena and semantics. Works on that
// arena alone (no second arena is built). `budget` (if any) bounds its fixpoints.
// `safe_region`: the arena's safety region (SysFixpoint::safe) when known, so that its
// fixpoints do not compute it again.
Diagnosis diagnose(const Gr1Spec& spec, const Arena& arena, InitSemantics init, bool realizable,
                   const ResourceBudget* budget = nullptr, const Bitset* safe_region = nullptr);

}  // namespace gr1x
