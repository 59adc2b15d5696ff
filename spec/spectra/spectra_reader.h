// Reading a Spectra specification (.spectra) into a Gr1Spec.
#pragma once

#include <string>
#include <string_view>

#include "spec/gr1_spec.h"

namespace gr1x::spectra {

// The module and the files it imports (paths relative to the importing file; an imported file
// may declare patterns, predicates, defines and types). Environment variables are the
// environment's, system and auxiliary variables the system's; `asm`/`gar` give the parts by
// their temporal operator (none: initial, G: safety, GF: goal, alw: initial and safety).
// Initial semantics: InitSemantics::EnvAllSysExists, Spectra's (GameSolver.sysWinAllInitial).
// Goals may read next values. Throws SourceError with file:line:column.
Gr1Spec parse_spectra(std::string_view text, const std::string& filename);
Gr1Spec read_spectra(const std::string& path);

}  // namespace gr1x::spectra
