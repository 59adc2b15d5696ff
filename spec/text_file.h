// Reading a whole input file, with the errors a user can act on.
#pragma once

#include <string>

#include "spec/source_error.h"

namespace gr1x {

// The whole file; throws SourceError at `pos` ("cannot read 'path': no such file", "...: it
// is a directory", ...) when it cannot be read.
[[nodiscard]] std::string read_text_file(const std::string& path, const SourcePos& pos);

}  // namespace gr1x
