// Livelock cores: the sentences that keep the robot inside a trap of the counterstrategy
// (a strongly connected part of Q_k it cannot leave), by the reactive unrolling (the
// counterstrategy encoded as hard clauses) or the paper's (the cycle's inputs replayed),
// deepened until the core is verified by realizability.
#pragma once

#include "explain/explanation.h"

namespace gr1x {

// Fills e.core, e.goal, e.depth, e.verified, e.trap_nodes, e.sat_calls; returns whether
// some depth verified. The counterstrategy's graph and cycles, each depth's unrolling and its
// solver, and the checks are charged to `budget` (if any).
bool explain_livelock(const Gr1Spec& spec, const ExplainOptions& options, Explanation& e,
                      ResourceBudget* budget = nullptr);

}  // namespace gr1x
