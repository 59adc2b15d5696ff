// DIMACS CNF text of a query, for checking it with other SAT solvers (minisat, picosat).
//
// The clauses are written as the solver sees them: a clause of group g carries the negated
// selector of g. The query's choice of groups is written as unit clauses: the selectors of
// the chosen groups positive, of the others negative. Comment lines name every group
// (`c group <id> <part> line <n> <text>`, then `c selector <id> <var>`) and, when known,
// every named variable (`c var <n> <name>`).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "encoder/cnf.h"

namespace gr1x::encoder {

struct DimacsQuery {
    std::optional<std::vector<GroupId>> groups;  // the groups taking part (default: all)
    std::vector<Lit> assumptions;                // further literals written as unit clauses
    std::vector<std::string> comments;           // written first, one `c` line each
    bool variable_names = true;                  // write the `c var` lines
};

[[nodiscard]] std::string to_dimacs(const Cnf& cnf, const DimacsQuery& query = {});
// Writes to_dimacs() to `path`; throws SourceError (the path and the reason) when it cannot.
void write_dimacs(const std::string& path, const Cnf& cnf, const DimacsQuery& query = {});

}  // namespace gr1x::encoder
