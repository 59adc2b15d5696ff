// Reading slugs' .structuredslugs format into a Gr1Spec.
#pragma once

#include <string>
#include <string_view>

#include "spec/gr1_spec.h"

namespace gr1x::slugs {

// Each non-empty, non-comment formula line is one conjunct, with its line number. Lines that read
// as slugsin prefix notation (or contain `$`) are read as prefix, as slugs' compiler passes them
// through. A line `[NAME]` (NAME in A-Z and _) is a section header; other lines starting with `[`
// are formulas. Negative lower bounds are accepted (with a warning: slugs' compiler loops on them).
// Initial semantics: InitSemantics::EnvAllSysExists (slugs' default), or All when the file starts
// with the line gr1x writes for it (kRoboticsSemanticsMarker, "# Run slugs with
// --sysInitRoboticsSemantics"). Goals may use primed variables.
// Throws SourceError with file:line:column.
Gr1Spec parse_structuredslugs(std::string_view text, const std::string& filename);
Gr1Spec read_structuredslugs(const std::string& path);

}  // namespace gr1x::slugs
