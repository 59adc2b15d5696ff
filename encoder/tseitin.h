// Encoding formulas over finite-domain variables at a time step into CNF.
//
// Variables at a step (created for all specification variables the first time the step
// is used):
//   Boolean          one SAT variable x, true iff the variable is 1;
//   Enum or Integer  one-hot: one SAT variable [v = k] per value k of the domain, with
//                    "exactly one" as hard clauses (at least one: one clause; at most one:
//                    pairwise for domains up to 8 values, a sequential counter beyond).
// A formula at step t reads its current variables at step t and its primed variables at
// step t + 1. Sub-formulas get Tseitin variables defined by equivalences; a comparison
// (sum op 0) is expanded over the value combinations of its variables (one clause per
// combination, relying on the one-hot literals), at most `kMaxCombinations` of them; one
// of two variables over more than kPairTableFrom combinations (`region' = region`) is
// encoded per value of its first variable instead, by the values of the second under
// which it holds or fails (whichever are fewer), so its size follows the two domains' sum.
// The defining clauses of a formula go to the group it is encoded for; the exactly-one
// clauses and the constant TRUE are hard.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "encoder/cnf.h"
#include "encoder/sat.h"
#include "solver/strategy.h"
#include "spec/formula.h"
#include "spec/variable.h"

namespace gr1x::encoder {

// What a SAT variable means: "variable `var` has value `value` at step `step`" (for a
// Boolean variable, value 1: the variable is true).
struct Atom {
    uint32_t var = 0;
    int32_t value = 0;
    uint32_t step = 0;
};

inline constexpr uint64_t kMaxCombinations = uint64_t{1} << 16;
inline constexpr uint64_t kPairTableFrom = 1024;

class Encoding {
public:
    explicit Encoding(std::vector<Variable> variables);

    [[nodiscard]] Cnf& cnf() { return cnf_; }
    [[nodiscard]] const Cnf& cnf() const { return cnf_; }
    [[nodiscard]] const std::vector<Variable>& variables() const { return vars_; }

    // A literal that is always true (hard).
    [[nodiscard]] Lit true_literal();
    // The literal [var = value] at `step`; the FALSE literal when value is outside the domain.
    [[nodiscard]] Lit value_literal(uint32_t var, int32_t value, uint32_t step);
    // A literal equivalent to `f` at `step`; its defining clauses belong to `group`.
    // Throws ResourceLimit when a comparison of three or more variables has more than
    // kMaxCombinations value combinations.
    [[nodiscard]] Lit literal(const Formula& f, uint32_t step, GroupId group = kHard);
    // Adds `f` at `step` as a constraint of `group` (top-level conjunctions and disjunctions
    // become clauses directly, without Tseitin variables); with a guard literal g, adds g -> f.
    void add(const Formula& f, uint32_t step, GroupId group = kHard, Lit guard = 0);
    // Hard unit clauses: each variable in `which` has its value of `values` at `step`.
    void fix(const Valuation& values, std::span<const uint32_t> which, uint32_t step);
    // Creates the value literals of every variable at `step` (done on first use anyway).
    void ensure_step(uint32_t step);

    // The meaning of SAT variable v, if it is a value literal.
    [[nodiscard]] std::optional<Atom> atom(Var v) const;
    // The valuation at `step` in the solver's last model (variables without literals at
    // that step read as their lowest value).
    [[nodiscard]] Valuation decode(const SatSolver& solver, uint32_t step) const;
    // How many steps have value literals.
    [[nodiscard]] uint32_t steps() const { return static_cast<uint32_t>(base_.size()); }

private:
    [[nodiscard]] Lit ref_literal(VarRef r, int32_t value, uint32_t step);
    [[nodiscard]] Lit define(Kind kind, const std::vector<Lit>& kids, GroupId group, uint32_t step);
    [[nodiscard]] Lit compare_literal(const Formula& f, uint32_t step, GroupId group);
    struct Target {  // where the clauses of add() go
        uint32_t step;
        GroupId group;
        Lit guard;
    };
    void add_compare(const Formula& f, bool positive, const Target& to);
    void add_polar(const Formula& f, bool positive, const Target& to);
    void add_top_clause(std::vector<Lit> lits, const Target& to);
    void check_combinations(const Formula& f) const;
    [[nodiscard]] bool by_pairs(const Formula& f) const;
    // For each value a of the first term's variable: the values of the second's under which
    // the comparison holds (`holding`) and the rest, in domain order.
    template <class F>
    void for_each_first_value(const Formula& f, F&& fn) const;
    [[nodiscard]] Lit pair_literal(const Formula& f, uint32_t step, GroupId group);
    void add_pair_compare(const Formula& f, bool positive, const Target& to);
    [[nodiscard]] std::vector<Lit> combination_clause(const Formula& f, const std::vector<int32_t>& values,
                                                      uint32_t step);
    void create_variable(uint32_t var, uint32_t step);
    void exactly_one(const std::vector<Lit>& lits, uint32_t step);

    std::vector<Variable> vars_;
    Cnf cnf_;
    Lit true_ = 0;
    std::vector<std::vector<Var>> base_;      // [step][var]: first SAT variable of the variable
    std::vector<std::optional<Atom>> atoms_;  // index v-1
};

// Every variable index 0..n-1.
[[nodiscard]] std::vector<uint32_t> all_variables(const std::vector<Variable>& vars);

}  // namespace gr1x::encoder
