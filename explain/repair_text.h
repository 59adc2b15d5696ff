// How a candidate repair is written in the user's own file (a structured-English sentence for
// LTLMoP, a formula line for structuredslugs) and said in words, and the file with the
// edits applied.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "explain/repair.h"
#include "explain/repair_candidates.h"
#include "spec/gr1_spec.h"

namespace gr1x {

// The edits that make candidate `c` in the file `text` that `spec` was read from.
std::vector<FileEdit> repair_edits(const Gr1Spec& spec, std::string_view text, const RepairCandidate& c);

// What the candidate says ("assume that the environment does not keep person forever") and
// what it costs ("it rules out 1 in 12 of the environment's situations").
std::string repair_summary(const Gr1Spec& spec, const RepairCandidate& c);
std::string repair_cost(const Gr1Spec& spec, const RepairCandidate& c);

// `text` with `edits` applied: each added line under a comment "# gr1x repair: <why>", each
// removed line kept as a comment. The other lines are as they were.
std::string apply_edits(std::string_view text, const Gr1Spec& spec, const std::vector<FileEdit>& edits,
                        const std::string& why);

}  // namespace gr1x
