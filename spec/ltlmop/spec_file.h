// The .spec file of LTLMoP (docs/LTLMOP.md 1.2): the SETTINGS (propositions, region file,
// compile options) and the SPECIFICATION (RegionMapping and the structured-English Spec).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "spec/ltlmop/section_file.h"
#include "spec/source_error.h"

namespace gr1x::ltlmop {

struct Proposition {
    std::string name;
    bool enabled = true;  // Sensors and Actions carry a 0/1 flag; Customs are always enabled
    SourcePos pos;        // its data line in the .spec file
};

// CompileOptions with LTLMoP's defaults for missing keys.
struct CompileOptions {
    bool convexify = true;
    bool fastslow = false;
    bool symbolic = false;
    bool decompose = true;
    bool use_region_bit_encoding = true;
    std::string synthesizer = "jtlv";
    std::string parser = "structured";
    SourcePos parser_pos;  // where `parser:` was given (unknown when defaulted)
};

struct MappingEntry {
    std::string region;               // left of '='
    std::vector<std::string> pieces;  // right of '=', split on ',' (empty items dropped)
    SourcePos pos;
};

struct SpecLine {
    std::string text;     // as written, without surrounding whitespace
    uint32_t number = 0;  // 1-based line inside the Spec block (comments and blanks count)
    uint32_t file_line = 0;
    uint32_t indent = 0;  // leading whitespace removed by the reader
};

struct SpecFile {
    std::string path;
    std::vector<Proposition> sensors;
    std::vector<Proposition> actions;
    std::vector<Proposition> customs;
    std::string region_file;  // as written (relative to the spec's folder)
    SourcePos region_file_pos;
    CompileOptions options;
    bool has_region_mapping = false;
    std::vector<MappingEntry> region_mapping;
    std::vector<SpecLine> spec;
    std::vector<std::string> warnings;
};

// Parses the text of a .spec file. Throws SourceError (with the real file line) on a
// missing section or header, a malformed proposition line, a duplicate name, etc.
[[nodiscard]] SpecFile parse_spec_file(std::string_view text, const std::string& path);

// The path of the region file: `region_file` resolved against the spec's folder.
[[nodiscard]] std::string region_file_path(const SpecFile& spec);

// The text of the spec `path` as it must read when saved as `new_path`: its RegionFile line
// made relative to the new folder (the rest unchanged). Throws SourceError as parse_spec_file.
[[nodiscard]] std::string moved_spec_text(std::string_view text, const std::string& path, const std::string& new_path);

}  // namespace gr1x::ltlmop
