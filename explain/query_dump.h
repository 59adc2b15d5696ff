// --dump-cnf: every SAT query of an explanation written as DIMACS into one folder.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "encoder/cnf.h"
#include "explain/explanation.h"

namespace gr1x {

// Writes `cnf` as <options.dump_cnf_dir>/<name>.cnf (nothing when the folder option is
// empty), with the `groups` that take part (default: all).
void dump_query(const ExplainOptions& options, const encoder::Cnf& cnf, const std::string& name,
                const std::optional<std::vector<encoder::GroupId>>& groups = std::nullopt);

}  // namespace gr1x
