// Repair suggestions as text and JSON: the report of `gr1x repair` and the "How to fix it"
// part of `gr1x explain`.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "explain/repair.h"

namespace gr1x {

// The numbered suggestions, each with its edits and its cost, and how many candidates the
// solver checked.
std::string repair_list_text(const RepairSearch& s);

// {"repairs": [{kind, summary, cost, restriction, edits: [{action, part, line, text, with}]}],
//  "candidates_checked", "rejected", "bounded"}; action is "add", "remove" or "replace" (the
// line's new text in "with").
nlohmann::json repair_json(const RepairSearch& s);

}  // namespace gr1x
