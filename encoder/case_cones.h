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
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include "encoder/cnf.h"
#include "encoder/sat.h"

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

// Asks cases of their cones, on one solver that holds the cones asked so far and is made
// anew after every kCasesPerSolver cases: every refutation leaves a learnt clause that the
// later cases may have to visit, and a solver per case would pay MiniSat's set-up and each
// shared definition every time.
class CaseRefuter {
public:
    // Per group of a cone: not assumed (refined away, or the one being tried), assumed, or
    // a unit clause (known to be in every core; must stay so for the refuter's life).
    enum class Use : uint8_t { Free, Assumed, Given };
    static constexpr uint32_t kCasesPerSolver = 64;

    CaseRefuter(const Cnf& cnf, std::span<const Lit> cases);

    // Case c on its cone (and the cones asked since the solver was made), under the literals
    // of `extra` whose variables the solver knows, each group as use(g) says. Unsatisfiable:
    // the failed assumptions (the formula's literals: the case, extra ones, selectors), which
    // are then unsatisfiable with the whole formula too; otherwise none, which proves nothing.
    [[nodiscard]] std::optional<std::vector<Lit>> refute(size_t c, std::span<const Lit> extra,
                                                         const std::function<Use(GroupId)>& use);
    [[nodiscard]] uint64_t sat_calls() const { return calls_; }
    [[nodiscard]] uint64_t bytes() const;

private:
    void reset();
    Lit local(Lit l);

    const Cnf* cnf_;
    std::vector<Lit> cases_;
    CaseCones cones_;
    std::optional<SatSolver> solver_;
    uint32_t asked_ = 0;             // cases asked of solver_
    uint32_t generation_ = 0;        // of solver_: loaded_ and unit_of_ name it
    std::vector<int32_t> local_of_;  // per variable of the formula: solver_'s, 0 when none
    std::vector<Var> global_of_;     // per variable of solver_ (from 1): the formula's
    std::vector<uint32_t> loaded_;   // per clause: the generation that holds it
    std::vector<uint32_t> unit_of_;  // per group: the generation that holds its unit clause
    uint64_t calls_ = 0;
};

}  // namespace gr1x::encoder
