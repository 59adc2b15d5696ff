// The environment's winning region E = mu Z. OR_j nu Y. AND_i mu X.
// ecox((Z' | !J^s_j) & Y' & (X' | J^e_i)), the exact complement of W, with what a
// counterstrategy needs: each state's level (the Z iterate it entered), the system goal
// it prevents, and for each (j, i) the environment move that makes progress.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/arena.h"
#include "solver/bitset.h"
#include "solver/resource_budget.h"

namespace gr1x {

struct EnvFixpoint {
    Bitset losing;                    // E: states the environment wins from
    std::vector<uint32_t> level;      // 1-based step (Z round, goal j) where the state entered E; 0 outside
    std::vector<uint32_t> prevented;  // the j of that step
    // witness[j][i][s]: the move the environment takes at s (memory i, j = prevented[s]);
    // kNoMove elsewhere. Empty unless asked for.
    std::vector<std::vector<std::vector<uint32_t>>> witness;
    static constexpr uint32_t kNoMove = 0xffffffffU;
};

// `budget` (if any) is checked before the witnesses are allocated and during every pass.
EnvFixpoint solve_env_fixpoint(const Arena& arena, bool witnesses, const ResourceBudget* budget = nullptr);

}  // namespace gr1x
