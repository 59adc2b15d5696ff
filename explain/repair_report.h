// Repair suggestions as text and JSON: the report of `gr1x repair` and the "How to fix it"
// part of `gr1x explain`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "explain/repair.h"

namespace gr1x {

// The lines an edit removes as the reports name them: "line 8", "lines 8-9", and for LTLMoP
// input "line 6 (line 43 of the file)" (the Spec block's numbering, as the marked listing
// and the summaries use, then the file's).
std::string edit_lines_text(const FileEdit& ed);

// The numbered suggestions, each with its edits and its cost, and how many candidates the
// solver checked.
std::string repair_list_text(const RepairSearch& s);

// {"repairs": [{kind, summary, cost, restriction, edits: [{action, part, line, text, with}]}],
//  "candidates_checked", "rejected", "bounded"}; action is "add", "remove" or "replace" (the
// line's new text in "with"); `line` is the file's line, and for LTLMoP input `spec_line` the
// line inside the Spec block (the numbering of every other part of the reports).
nlohmann::json repair_json(const RepairSearch& s);

}  // namespace gr1x
