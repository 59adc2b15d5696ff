// Parsing one Spectra file into a Module (imports are listed, not followed).
#pragma once

#include <string>
#include <string_view>

#include "spec/spectra/ast.h"

namespace gr1x::spectra {

// Throws SourceError with file:line:column at a syntax error, and at a construct gr1x does not
// read (regular expressions, triggers, existential guarantees, regtest), naming it.
// Weights are parsed and dropped, with a warning in Module::warnings.
Module parse_module(std::string_view text, const std::string& filename);

}  // namespace gr1x::spectra
