// The Spec block of a `parser: ltl` specification (docs/LTLMOP.md 2.9): LTLMoP's raw LTL.
//
// `#` starts a comment. The first line of dashes (`--`) separates the environment's
// formulas (above) from the robot's (below). Every other non-empty line is one formula,
// split at its top-level `&` into conjuncts: a conjunct without temporal operator is an
// initial condition, `[] f` a safety (`next` allowed, not on the robot's propositions in
// the environment's part), `[]<> f` a goal. Names: `e.<sensor>`, `s.<action or custom>`,
// a region bare or as `s.<region>`, and `s.bit0`, `s.bit1`, ... the bits of LTLMoP's
// region encoding (bit0 most significant; region i is the i-th value of the location, in
// the map's order). LTLMoP's macros: `FOLLOW_SENSOR_CONSTRAINTS` (old name
// `ENVIRONMENT TOPOLOGY`: the topology copied onto the sensors sbit0, sbit1, ..., which
// are added when the spec does not declare them), `STAY_THERE` (`region' = region`) and
// `TARGET_IS_STATIONARY` (every sbit keeps its value).
#pragma once

#include <string>
#include <vector>

#include "spec/gr1_spec.h"
#include "spec/ltlmop/spec_file.h"
#include "spec/ltlmop/vocabulary.h"
#include "spec/workspace.h"

namespace gr1x::ltlmop {

// Appends the conjuncts of `lines` to the parts of `spec`, each with Provenance{part,
// Origin::User, {path, Spec line, column of the conjunct}, the line without its comment,
// index among the line's conjuncts}; safeties without their [], goals without their []<>.
// Throws SourceError at the offending token (Spec-block line, file column).
void translate_ltl(const std::vector<SpecLine>& lines, const std::string& path, const Vocabulary& vocab,
                   const Workspace& workspace, Gr1Spec& spec);

}  // namespace gr1x::ltlmop
