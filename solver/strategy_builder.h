// Extraction of explicit controllers and counterstrategies from the fixpoints.
#pragma once

#include "solver/arena.h"
#include "solver/env_fixpoint.h"
#include "solver/resource_budget.h"
#include "solver/strategy.h"
#include "solver/sys_fixpoint.h"

namespace gr1x {

// A Mealy machine over (state, goal pursued), breadth-first from the initial states:
// `all`: every initial state; otherwise one winning initial state per initial input.
// Needs a complete fixpoint with ranks. `budget` (if any) counts the machine as it grows.
Strategy build_strategy(const Arena& arena, const SysFixpoint& fp, InitSemantics init,
                        const ResourceBudget* budget = nullptr);

// Definition 1 of the paper over (state, i, j), breadth-first from the initial states:
// `all`: every losing initial state; otherwise all initial states of the first initial
// input that loses against every system start. Needs witnesses.
Counterstrategy build_counterstrategy(const Arena& arena, const EnvFixpoint& fp, InitSemantics init,
                                      const ResourceBudget* budget = nullptr);

}  // namespace gr1x
