// MiniSat behind four calls: add a clause, solve under assumptions, read the model, read
// the failed assumptions. Literals are DIMACS-style (see cnf.h); variables are created on
// first use.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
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

    // From now on the solver's bytes are charged to `budget`: after every few thousand
    // clauses added, and during solve() every few thousand conflicts (the learnt clauses
    // grow), so that a long call also stops at --timeout. ResourceLimit "in <what>, after N
    // SAT calls".
    void charge_to(ResourceBudget* budget, std::string what);
    // An estimate of MiniSat's memory from its own counts (it reports no bytes): each
    // clause, original or learnt, takes its literals plus a header and an extra word in the
    // clause region, which grows by half when full; a CRef in its list; two watchers of 8
    // bytes in lists that also grow by half; each variable about 100 bytes (value, reason
    // and level, activity, polarity, decision flag, heap entry, trail slot, the two watcher
    // lists' headers, the model).
    [[nodiscard]] uint64_t bytes() const;

private:
    void charge();

    std::unique_ptr<Minisat::Solver> solver_;
    uint64_t solve_calls_ = 0;
    uint64_t clauses_added_ = 0;
    std::string what_;
    MemoryCharge charge_;
};

// Adds every clause of `cnf` to `solver`, a clause of group g as (clause | -selector(g)).
void load(SatSolver& solver, const Cnf& cnf);

// A solver holding `cnf`, loaded; charged to `budget` (if any) as "the SAT solver of <cnf.what()>".
[[nodiscard]] SatSolver make_solver(const Cnf& cnf, ResourceBudget* budget = nullptr);

}  // namespace gr1x::encoder
