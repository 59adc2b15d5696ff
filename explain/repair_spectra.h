// Repairs written in Spectra: assumptions as `asm alwEv ...;`, `asm G ...;`, `asm ini ...;`
// naming the user's variables, and a guarantee statement (which may span lines) removed or
// weakened in place. Internal to explain/repair_text.cpp.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "explain/repair.h"
#include "explain/repair_candidates.h"
#include "spec/gr1_spec.h"

namespace gr1x {

// The assumption statement of one situation of an EnvGoal, EnvSafety or EnvInit candidate;
// empty when a variable has no name Spectra can read.
std::string spectra_assumption(const Gr1Spec& spec, RepairKind kind, const Situation& s);

// The removal (DropGuarantee) or replacement (WeakenGuarantee: `gar [name:] G (s) | (body);`)
// of the statement that conjunct c.part[c.index] was read from; nothing when the statement
// shares its lines with another or has a form that cannot be weakened (not G/alw).
std::optional<FileEdit> spectra_statement_edit(const Gr1Spec& spec, std::string_view text, const RepairCandidate& c);

}  // namespace gr1x
