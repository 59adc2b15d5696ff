// Reading an LTLMoP specification (.spec with its .regions) into a Gr1Spec.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <string_view>

#include "spec/gr1_spec.h"

namespace gr1x::ltlmop {

// Reads `spec_path` and the region file it names (relative to the spec's folder), and
// translates its structured-English Spec block. The robot's location is one Enum variable
// named "region" whose labels are the region names; the topology adds one sys-trans
// conjunct per region (Origin::Topology). Initial semantics: InitSemantics::All.
// Throws SourceError with file:line:column on any problem.
Gr1Spec read_ltlmop(const std::string& spec_path);

// The same from text in memory: `read_file(path)` gives the text of the region file (or
// nothing when it does not exist). For tests and for callers that do not read files.
using FileReader = std::function<std::optional<std::string>(const std::string& path)>;
Gr1Spec parse_ltlmop(std::string_view spec_text, const std::string& spec_path, const FileReader& read_file);

// The FileReader of read_ltlmop(): the file's text from disk, nothing when it is not a regular file.
std::optional<std::string> read_region_file_from_disk(const std::string& path);

}  // namespace gr1x::ltlmop
