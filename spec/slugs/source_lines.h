// The line and section layout shared by slugs' two formats: trimmed lines, `#` comments,
// `[SECTION]` headers, and which variables each formula section may mention.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "spec/gr1_spec.h"

namespace gr1x::slugs {

enum class Section : uint8_t { Input, Output, EnvInit, SysInit, EnvTrans, SysTrans, EnvLiveness, SysLiveness };

// Limits that keep malformed input from exhausting the stack (formulas are trees).
inline constexpr uint32_t kMaxNesting = 200;             // parentheses, `!` and `X` around one operand
inline constexpr uint32_t kMaxFormulaDepth = 1000;       // depth of a formula tree after flattening
inline constexpr uint64_t kMaxExpandedSize = 4'000'000;  // nodes of a formula once `$` buffers are unshared

// One line of a file, without surrounding blanks (spaces, tabs, CR).
struct SourceLine {
    uint32_t number = 0;    // 1-based line number
    uint32_t column = 1;    // 1-based column of text's first character in the file's line
    std::string_view text;  // trimmed; points into the file's text
    bool comment = false;   // starts with '#'
};

// A non-empty line inside a section (comments included, flagged).
struct SectionLine {
    Section section = Section::Input;
    SourceLine line;
};

// How header lines are recognised.
enum class HeaderStyle : uint8_t {
    Slugsin,     // every line starting with '[' is a header (as the slugs binary reads)
    Structured,  // only `[NAME]` with NAME in A-Z and '_'; other lines starting with '[' are formulas
};

// Splits `text` into the lines of its sections, in file order. Empty lines and comments before
// the first header are dropped. Throws SourceError on a control character (a binary file), a
// header slugs does not know ("Sorry. Didn't recognize category ..."), a line before the first
// header, and a file without any header.
std::vector<SectionLine> split_sections(std::string_view text, const std::string& filename, HeaderStyle style);

[[nodiscard]] std::string_view section_header(Section s);  // "[INPUT]", ...
[[nodiscard]] bool is_variable_section(Section s);
[[nodiscard]] Part part_of(Section s);  // formula sections only
[[nodiscard]] Section section_of(Part p);
[[nodiscard]] bool is_env_section(Section s);  // [INPUT], [ENV_*]

// Why `v` (primed when `next`) may not appear in section `s` (slugs' table of allowed
// variables), or nullopt when it may.
[[nodiscard]] std::optional<std::string> disallowed_variable(Section s, const Variable& v, bool next);

// The first line gr1x's writers give a file whose specification has the `all` initial semantics
// (LTLMoP's); the readers take it back, so that an exported specification keeps its meaning.
inline constexpr std::string_view kRoboticsSemanticsMarker = "# Run slugs with --sysInitRoboticsSemantics";
// `all` when `text` starts with kRoboticsSemanticsMarker, else slugs' default (env-all-sys-exists).
[[nodiscard]] InitSemantics initial_semantics(std::string_view text);

}  // namespace gr1x::slugs
