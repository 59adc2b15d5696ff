// Reading a specification file of any supported format, chosen by its extension.
#pragma once

#include <string>
#include <string_view>

#include "spec/gr1_spec.h"

namespace gr1x {

// .spec -> LTLMoP, .structuredslugs -> structuredslugs, .slugsin -> slugsin, .spectra -> Spectra.
// The result is validated (see validate()). Throws SourceError.
Gr1Spec load_spec(const std::string& path);

// The same for `text` as if it were the content of the file `path` (an LTLMoP spec's region
// file is still read from disk, beside `path`).
Gr1Spec parse_spec(std::string_view text, const std::string& path);

}  // namespace gr1x
