#include "encoder/sat.h"

// MiniSat's Options.h writes "%"PRIi64 without a space, which clang rejects by default.
#if defined(__clang__)
#pragma clang diagnostic push
#pragma clang diagnostic ignored "-Wreserved-user-defined-literal"
#endif
#include <minisat/core/Solver.h>
#if defined(__clang__)
#pragma clang diagnostic pop
#endif

#include <stdexcept>

namespace gr1x::encoder {
namespace {

Minisat::Lit to_minisat(Minisat::Solver& s, Lit l) {
    if (l == 0) throw std::logic_error("SatSolver: literal 0");
    const Var v = var_of(l);
    while (s.nVars() < v) s.newVar();
    return Minisat::mkLit(v - 1, l < 0);
}

Lit from_minisat(Minisat::Lit l) {
    const Var v = Minisat::var(l) + 1;
    return Minisat::sign(l) ? -v : v;
}

}  // namespace

using Minisat::lbool;  // the l_True macro names it unqualified

SatSolver::SatSolver() : solver_(std::make_unique<Minisat::Solver>()) {}
SatSolver::~SatSolver() = default;
SatSolver::SatSolver(SatSolver&&) noexcept = default;
SatSolver& SatSolver::operator=(SatSolver&&) noexcept = default;

void SatSolver::add_clause(std::span<const Lit> clause) {
    Minisat::vec<Minisat::Lit> ps;
    for (const Lit l : clause) ps.push(to_minisat(*solver_, l));
    solver_->addClause_(ps);
    if ((++clauses_added_ & 0xfff) == 0) charge();
}

void SatSolver::charge_to(ResourceBudget* budget, std::string what) {
    what_ = std::move(what);
    charge_ = MemoryCharge(budget);
    charge();
}

void SatSolver::charge() {
    charge_.set(bytes(), [this] { return "in " + what_ + ", after " + std::to_string(solve_calls_) + " SAT calls"; });
}

uint64_t SatSolver::bytes() const {
    const Minisat::Solver& s = *solver_;
    const auto clauses = static_cast<uint64_t>(s.nClauses()) + static_cast<uint64_t>(s.nLearnts());
    const uint64_t words = s.clauses_literals + s.learnts_literals + 2 * clauses;
    return words * 4 * 3 / 2 + clauses * (4 + 2 * 8 * 3 / 2) + static_cast<uint64_t>(s.nVars()) * 100;
}

void SatSolver::prefer(Lit l) {
    const Minisat::Lit m = to_minisat(*solver_, l);
    // MiniSat's user polarity is the sign of the decision literal: l_True decides var false.
    solver_->setPolarity(Minisat::var(m), Minisat::sign(m) ? l_True : l_False);
}

bool SatSolver::solve(std::span<const Lit> assumptions) {
    Minisat::vec<Minisat::Lit> ps;
    for (const Lit l : assumptions) ps.push(to_minisat(*solver_, l));
    ++solve_calls_;
    if (charge_.budget() == nullptr) return solver_->solve(ps);
    // In rounds of kConflicts conflicts: a call that finishes within one round searches as
    // solve() would; a longer one restarts between rounds, keeping what it learnt.
    constexpr int64_t kConflicts = 1 << 16;
    Minisat::lbool r = l_Undef;
    for (;;) {
        solver_->setConfBudget(kConflicts);
        r = solver_->solveLimited(ps);
        if (r != l_Undef) break;
        charge();
    }
    solver_->budgetOff();
    charge();
    return r == l_True;
}

bool SatSolver::model_value(Var v) const {
    if (v <= 0 || v > solver_->model.size()) return false;
    return solver_->modelValue(v - 1) == l_True;  // l_True is a MiniSat macro
}

std::vector<Lit> SatSolver::failed_assumptions() const {
    // MiniSat's final conflict is a clause over the negations of the failed assumptions.
    std::vector<Lit> out;
    const auto& conflict = solver_->conflict;
    out.reserve(static_cast<size_t>(conflict.size()));
    for (int i = 0; i < conflict.size(); ++i) out.push_back(-from_minisat(conflict[i]));
    return out;
}

void load(SatSolver& solver, const Cnf& cnf) {
    std::vector<Lit> buf;
    for (const Clause& c : cnf.clauses()) {
        buf.assign(c.lits.begin(), c.lits.end());
        if (c.group != kHard) buf.push_back(-cnf.group(c.group).selector);
        solver.add_clause(buf);
    }
}

SatSolver make_solver(const Cnf& cnf, ResourceBudget* budget) {
    SatSolver s;
    if (budget != nullptr) s.charge_to(budget, "the SAT solver of " + cnf.what());
    // Variables that no clause mentions still get a value in models.
    if (cnf.num_vars() > 0) {
        const Lit last = static_cast<Lit>(cnf.num_vars());
        const std::vector<Lit> taut{last, -last};
        s.add_clause(taut);
    }
    load(s, cnf);
    for (const Lit l : cnf.preferred()) s.prefer(l);
    return s;
}

}  // namespace gr1x::encoder
