// The cone of each case of a query by cases (mus.h, MusOptions::cases): the clauses that
// name the negation of the case's literal (what holds in that case), and, transitively,
// every clause that names a defined variable (Cnf::new_defined_var) of a clause already in
// the cone; then every hard clause without a case literal whose variables the cone names
// already (e.g. "at most one of these two values"). Other case literals and undefined variables (the value
// literals of the specification's variables, the selectors) are not followed, so the cone
// of "the robot answers at node q" holds q's sentences, its excluded replies and their
// definitions, and of the reply's domain clauses those over the values q mentions, not
// the other nodes nor the rest of a large domain.
//
// The cone is a subset of the formula: when the case is unsatisfiable on its cone under
// some assumptions, it is so on the whole formula under the same assumptions. The converse
// does not hold (a refutation may need a domain clause), so a satisfiable cone proves nothing.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "encoder/cnf.h"

namespace gr1x::encoder {

class CaseCones {
public:
    CaseCones() = default;
    CaseCones(const Cnf& cnf, std::span<const Lit> cases);

    // The clause indices (into cnf.clauses()) of case c's cone, ascending. Throws
    // std::out_of_range for an unknown case. Not const: it marks what it visits.
    [[nodiscard]] std::vector<uint32_t> cone(size_t c);
    [[nodiscard]] uint64_t bytes() const;

private:
    const Cnf* cnf_ = nullptr;
    // CSR lists: per case, the clauses naming the negation of its literal; per defined
    // variable (by its rank among them), the clauses naming it.
    std::vector<uint32_t> case_begin_, case_clauses_;
    std::vector<uint32_t> rank_;  // per variable: its rank among the defined ones, or UINT32_MAX
    std::vector<uint32_t> var_begin_, var_clauses_;
    // Per undefined variable: the hard clauses naming it.
    std::vector<uint32_t> hard_begin_, hard_clauses_;
    // Per clause and per variable: the number of the cone() call that last visited it.
    std::vector<uint32_t> clause_seen_, var_seen_;
    uint32_t visit_ = 0;
};

}  // namespace gr1x::encoder
