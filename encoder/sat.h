// MiniSat behind four calls: add a clause, solve under assumptions, read the model, read
// the failed assumptions. Literals are DIMACS-style (see cnf.h); variables are created on
// first use.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "encoder/cnf.h"

namespace Minisat {
class Solver;
}

namespace gr1x::encoder {

class SatSolver {
public:
    SatSolver();
    ~SatSolver();
    SatSolver(SatSolver&&) noexcept;
    SatSolver& operator=(SatSolver&&) noexcept;
    SatSolver(const SatSolver&) = delete;
    SatSolver& operator=(const SatSolver&) = delete;

    void add_clause(std::span<const Lit> clause);
    // A hint: when the solver decides var(l), it tries l first.
    void prefer(Lit l);
    // True when the clauses and the assumptions (literals taken as true) have a model.
    bool solve(std::span<const Lit> assumptions = {});
    // The value of a variable in the last model (the last solve() returned true).
    [[nodiscard]] bool model_value(Var v) const;
    [[nodiscard]] bool model_value_of(Lit l) const { return l > 0 ? model_value(l) : !model_value(-l); }
    // After a solve() that returned false: the assumptions of the final conflict, a subset
    // of the assumptions that is already unsatisfiable with the clauses (empty when the
    // clauses alone are).
    [[nodiscard]] std::vector<Lit> failed_assumptions() const;

    [[nodiscard]] uint64_t solve_calls() const { return solve_calls_; }

private:
    std::unique_ptr<Minisat::Solver> solver_;
    uint64_t solve_calls_ = 0;
};

// Adds every clause of `cnf` to `solver`, a clause of group g as (clause | -selector(g)).
void load(SatSolver& solver, const Cnf& cnf);

// A solver holding `cnf`, loaded.
[[nodiscard]] SatSolver make_solver(const Cnf& cnf);

}  // namespace gr1x::encoder
