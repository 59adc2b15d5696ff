// Reading slugs' own .slugsin format (prefix notation, $/? buffers) into a Gr1Spec.
#pragma once

#include <string>
#include <string_view>

#include "spec/gr1_spec.h"

namespace gr1x::slugs {

// Bits named `x@0.lo.hi`, `x@1`, ... are read back as one Integer variable x in lo..hi, and every
// reference to a bit becomes a formula over x. The compiler's range limits (the formula line after
// a `## Variable limits:` comment, redundant with x's domain) are dropped; a warning says when
// they are missing. `## Integer without bits: k:v...v` in a variable section (written by gr1x)
// declares an integer with one value. Every other formula line is one conjunct.
// Initial semantics: InitSemantics::EnvAllSysExists (slugs' default), or All when the file starts
// with the line gr1x writes for it (kRoboticsSemanticsMarker, "# Run slugs with
// --sysInitRoboticsSemantics"). Throws SourceError with file:line, worded as
// slugs words its errors.
Gr1Spec parse_slugsin(std::string_view text, const std::string& filename);
Gr1Spec read_slugsin(const std::string& path);

}  // namespace gr1x::slugs
