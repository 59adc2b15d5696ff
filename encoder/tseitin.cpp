#include "encoder/tseitin.h"

#include <stdexcept>
#include <string>

namespace gr1x::encoder {
namespace {

constexpr size_t kPairwiseLimit = 8;

std::vector<Lit> negated(std::vector<Lit> lits) {
    for (Lit& l : lits) l = -l;
    return lits;
}

// The value combinations of a comparison's variables, visited like an odometer.
class Combinations {
public:
    Combinations(const LinearSum& sum, const std::vector<Variable>& vars) : sum_(sum), vars_(vars) {
        for (const auto& term : sum.terms) values_.push_back(vars[term.first.var].lo);
    }
    [[nodiscard]] const std::vector<int32_t>& values() const { return values_; }
    [[nodiscard]] int64_t total() const {
        int64_t s = sum_.constant;
        for (size_t i = 0; i < values_.size(); ++i) s += int64_t{sum_.terms[i].second} * values_[i];
        return s;
    }
    bool next() {
        for (size_t i = 0; i < values_.size(); ++i) {
            const Variable& v = vars_[sum_.terms[i].first.var];
            if (values_[i] < v.hi) {
                ++values_[i];
                return true;
            }
            values_[i] = v.lo;
        }
        return false;
    }

private:
    const LinearSum& sum_;
    const std::vector<Variable>& vars_;
    std::vector<int32_t> values_;
};

uint64_t combination_count(const LinearSum& sum, const std::vector<Variable>& vars) {
    uint64_t n = 1;
    for (const auto& term : sum.terms) {
        n *= vars[term.first.var].domain_size();
        if (n > kMaxCombinations) return n;
    }
    return n;
}

}  // namespace

std::vector<uint32_t> all_variables(const std::vector<Variable>& vars) {
    std::vector<uint32_t> out(vars.size());
    for (uint32_t i = 0; i < vars.size(); ++i) out[i] = i;
    return out;
}

Encoding::Encoding(std::vector<Variable> variables) : vars_(std::move(variables)) {}

Lit Encoding::true_literal() {
    if (true_ == 0) {
        true_ = cnf_.new_var();
        cnf_.set_name(true_, "TRUE");
        cnf_.add_clause({true_});
    }
    return true_;
}

void Encoding::ensure_step(uint32_t step) {
    while (base_.size() <= step) {
        const auto t = static_cast<uint32_t>(base_.size());
        base_.emplace_back(vars_.size(), 0);
        for (uint32_t v = 0; v < vars_.size(); ++v) create_variable(v, t);
    }
}

void Encoding::create_variable(uint32_t var, uint32_t step) {
    const Variable& v = vars_[var];
    const uint32_t n = v.type == VarType::Boolean ? 1 : v.domain_size();
    std::vector<Lit> lits;
    for (uint32_t k = 0; k < n; ++k) {
        const Var x = cnf_.new_var();
        const int32_t value = v.type == VarType::Boolean ? 1 : v.lo + static_cast<int32_t>(k);
        if (atoms_.size() < static_cast<size_t>(x)) atoms_.resize(static_cast<size_t>(x));
        atoms_[static_cast<size_t>(x - 1)] = Atom{var, value, step};
        const std::string suffix = "@" + std::to_string(step);
        cnf_.set_name(x, v.type == VarType::Boolean ? v.name + suffix : v.name + "=" + v.value_name(value) + suffix);
        lits.push_back(x);
    }
    base_[step][var] = lits.front();
    if (v.type != VarType::Boolean) exactly_one(lits, step);
}

void Encoding::exactly_one(const std::vector<Lit>& lits, uint32_t step) {
    cnf_.add_clause(lits, kHard, step);
    if (lits.size() <= kPairwiseLimit) {
        for (size_t i = 0; i < lits.size(); ++i)
            for (size_t j = i + 1; j < lits.size(); ++j) cnf_.add_clause({-lits[i], -lits[j]}, kHard, step);
        return;
    }
    // Sequential counter (Sinz 2005): s_i means "some of lits[0..i] is true".
    Lit prev = cnf_.new_var();
    cnf_.add_clause({-lits[0], prev}, kHard, step);
    for (size_t i = 1; i + 1 < lits.size(); ++i) {
        const Lit s = cnf_.new_var();
        cnf_.add_clause({-lits[i], s}, kHard, step);
        cnf_.add_clause({-prev, s}, kHard, step);
        cnf_.add_clause({-lits[i], -prev}, kHard, step);
        prev = s;
    }
    cnf_.add_clause({-lits.back(), -prev}, kHard, step);
}

Lit Encoding::value_literal(uint32_t var, int32_t value, uint32_t step) {
    if (var >= vars_.size()) throw std::logic_error("Encoding: unknown variable " + std::to_string(var));
    ensure_step(step);
    const Variable& v = vars_[var];
    if (!v.contains(value)) return -true_literal();
    const Var base = base_[step][var];
    if (v.type == VarType::Boolean) return value == 1 ? base : -base;
    return base + (value - v.lo);
}

Lit Encoding::ref_literal(VarRef r, int32_t value, uint32_t step) {
    return value_literal(r.var, value, r.next ? step + 1 : step);
}

void Encoding::fix(const Valuation& values, std::span<const uint32_t> which, uint32_t step) {
    for (const uint32_t v : which) cnf_.add_clause({value_literal(v, values.at(v), step)}, kHard, step);
}

std::optional<Atom> Encoding::atom(Var v) const {
    if (v <= 0 || static_cast<size_t>(v) > atoms_.size()) return std::nullopt;
    return atoms_[static_cast<size_t>(v - 1)];
}

Valuation Encoding::decode(const SatSolver& solver, uint32_t step) const {
    Valuation out(vars_.size(), 0);
    for (uint32_t i = 0; i < vars_.size(); ++i) {
        const Variable& v = vars_[i];
        out[i] = v.lo;
        if (step >= base_.size()) continue;
        const Var base = base_[step][i];
        if (v.type == VarType::Boolean) {
            out[i] = solver.model_value(base) ? 1 : 0;
            continue;
        }
        for (uint32_t k = 0; k < v.domain_size(); ++k)
            if (solver.model_value(base + static_cast<Var>(k))) out[i] = v.lo + static_cast<int32_t>(k);
    }
    return out;
}

Lit Encoding::define(Kind kind, const std::vector<Lit>& kids, GroupId group, uint32_t step) {
    const Lit x = cnf_.new_defined_var();
    auto clause = [&](std::vector<Lit> c) { cnf_.add_clause(std::move(c), group, step); };
    switch (kind) {
        case Kind::And: {  // x <-> AND kids
            for (const Lit k : kids) clause({-x, k});
            std::vector<Lit> c = negated(kids);
            c.push_back(x);
            clause(std::move(c));
            return x;
        }
        case Kind::Or: {  // x <-> OR kids
            for (const Lit k : kids) clause({x, -k});
            std::vector<Lit> c = kids;
            c.push_back(-x);
            clause(std::move(c));
            return x;
        }
        case Kind::Implies: return -define(Kind::And, {kids[0], -kids[1]}, group, step);
        case Kind::Iff:
        case Kind::Xor: {  // x <-> (a <-> b), or x <-> (a xor b) with the sign of x flipped
            const Lit a = kids[0];
            const Lit b = kids[1];
            clause({-x, -a, b});
            clause({-x, a, -b});
            clause({x, a, b});
            clause({x, -a, -b});
            return kind == Kind::Iff ? x : -x;
        }
        default: throw std::logic_error("Encoding::define: not a connective");
    }
}

Lit Encoding::literal(const Formula& f, uint32_t step, GroupId group) {
    switch (f.kind()) {
        case Kind::Const: return f.value() ? true_literal() : -true_literal();
        case Kind::Atom: {
            const VarRef r = f.var();
            if (vars_.at(r.var).type == VarType::Boolean) return ref_literal(r, 1, step);
            return -ref_literal(r, 0, step);  // a non-Boolean atom reads "not zero"
        }
        case Kind::Cmp: return compare_literal(f, step, group);
        case Kind::Not: return -literal(f.children()[0], step, group);
        case Kind::And:
        case Kind::Or:
        case Kind::Implies:
        case Kind::Iff:
        case Kind::Xor: {
            std::vector<Lit> kids;
            for (const Formula& c : f.children()) kids.push_back(literal(c, step, group));
            return define(f.kind(), kids, group, step);
        }
    }
    throw std::logic_error("Encoding::literal: unknown formula kind");
}

void Encoding::check_combinations(const Formula& f) const {
    for (const auto& term : f.sum().terms)
        if (term.first.var >= vars_.size())
            throw std::logic_error("Encoding: unknown variable " + std::to_string(term.first.var));
    const uint64_t n = combination_count(f.sum(), vars_);
    if (n > kMaxCombinations)
        throw ResourceLimit("the comparison `" + to_string(f, vars_) + "` has more than " +
                            std::to_string(kMaxCombinations) +
                            " value combinations; the SAT encoding enumerates them one by one: "
                            "use smaller domains or fewer variables in one comparison");
}

std::vector<Lit> Encoding::combination_clause(const Formula& f, const std::vector<int32_t>& values, uint32_t step) {
    std::vector<Lit> c;
    const auto& terms = f.sum().terms;
    for (size_t i = 0; i < terms.size(); ++i) c.push_back(-ref_literal(terms[i].first, values[i], step));
    return c;
}

bool Encoding::by_pairs(const Formula& f) const {
    const auto& terms = f.sum().terms;
    return terms.size() == 2 && terms[0].first.var < vars_.size() && terms[1].first.var < vars_.size() &&
           combination_count(f.sum(), vars_) > kPairTableFrom;
}

template <class F>
void Encoding::for_each_first_value(const Formula& f, F&& fn) const {
    const auto& [r0, c0] = f.sum().terms[0];
    const auto& [r1, c1] = f.sum().terms[1];
    const Variable& v0 = vars_[r0.var];
    const Variable& v1 = vars_[r1.var];
    std::vector<int32_t> holding, failing;
    for (int64_t a = v0.lo; a <= v0.hi; ++a) {
        holding.clear();
        failing.clear();
        for (int64_t b = v1.lo; b <= v1.hi; ++b)
            (compare_holds(f.sum().constant + c0 * a + c1 * b, f.cmp_op()) ? holding : failing)
                .push_back(static_cast<int32_t>(b));
        fn(static_cast<int32_t>(a), holding, failing);
    }
}

/*--------------------------------------------------------------------------------------
 | x <-> (c0 t0 + c1 t1 + k op 0), per value a of t0, with H the values b of t1 under which
 | it holds and F the rest. t1 is one-hot, so "t1 in H" is "t1 not in F": each direction
 | takes the shorter form.
 |   x -> holds:   [t0=a] & x -> OR H,   or  [t0=a] & [t1=b] -> !x for each b in F;
 |   !x -> fails:  [t0=a] & !x -> OR F,  or  [t0=a] & [t1=b] -> x  for each b in H.
 *------------------------------------------------------------------------------------*/
Lit Encoding::pair_literal(const Formula& f, uint32_t step, GroupId group) {
    const Lit x = cnf_.new_defined_var();
    const VarRef r0 = f.sum().terms[0].first;
    const VarRef r1 = f.sum().terms[1].first;
    auto direction = [&](Lit at, Lit when, const std::vector<int32_t>& to, const std::vector<int32_t>& not_to) {
        if (not_to.size() <= to.size()) {
            for (const int32_t b : not_to) cnf_.add_clause({-at, -ref_literal(r1, b, step), -when}, group, step);
            return;
        }
        std::vector<Lit> c{-at, -when};
        for (const int32_t b : to) c.push_back(ref_literal(r1, b, step));
        cnf_.add_clause(std::move(c), group, step);
    };
    for_each_first_value(f, [&](int32_t a, const std::vector<int32_t>& holding, const std::vector<int32_t>& failing) {
        const Lit at = ref_literal(r0, a, step);
        direction(at, x, holding, failing);
        direction(at, -x, failing, holding);
    });
    return x;
}

// The comparison (or its negation) as top clauses: per value a of t0, t1 takes one of the
// b's under which it has the wanted truth value (or, when those are many, none of the others).
void Encoding::add_pair_compare(const Formula& f, bool positive, const Target& to) {
    const VarRef r0 = f.sum().terms[0].first;
    const VarRef r1 = f.sum().terms[1].first;
    for_each_first_value(f, [&](int32_t a, const std::vector<int32_t>& holding, const std::vector<int32_t>& failing) {
        const auto& good = positive ? holding : failing;
        const auto& bad = positive ? failing : holding;
        const Lit at = ref_literal(r0, a, to.step);
        if (bad.empty()) return;
        if (bad.size() <= good.size()) {
            for (const int32_t b : bad) add_top_clause({-at, -ref_literal(r1, b, to.step)}, to);
            return;
        }
        std::vector<Lit> c{-at};
        for (const int32_t b : good) c.push_back(ref_literal(r1, b, to.step));
        add_top_clause(std::move(c), to);
    });
}

Lit Encoding::compare_literal(const Formula& f, uint32_t step, GroupId group) {
    if (by_pairs(f)) return pair_literal(f, step, group);
    check_combinations(f);
    const auto& terms = f.sum().terms;
    if (terms.size() == 1 && (f.cmp_op() == CmpOp::Eq || f.cmp_op() == CmpOp::Ne) &&
        (terms[0].second == 1 || terms[0].second == -1)) {  // `v = k`, `v != k`: one value literal
        const int64_t k = -f.sum().constant * terms[0].second;
        const Variable& v = vars_[terms[0].first.var];
        const Lit eq = v.contains(k) ? ref_literal(terms[0].first, static_cast<int32_t>(k), step) : -true_literal();
        return f.cmp_op() == CmpOp::Eq ? eq : -eq;
    }
    // A first pass counts (a comparison of one variable against a constant, `region = 5`,
    // is one value literal: no combination is stored).
    uint64_t holds = 0;
    uint64_t fails = 0;
    std::vector<int32_t> a_hold, a_fail;
    {
        Combinations combos(f.sum(), vars_);
        do {
            const bool h = compare_holds(combos.total(), f.cmp_op());
            if ((h ? holds : fails)++ == 0) (h ? a_hold : a_fail) = combos.values();
        } while (combos.next());
    }
    if (fails == 0) return true_literal();
    if (holds == 0) return -true_literal();
    if (f.sum().terms.size() == 1 && holds == 1) return ref_literal(f.sum().terms[0].first, a_hold[0], step);
    if (f.sum().terms.size() == 1 && fails == 1) return -ref_literal(f.sum().terms[0].first, a_fail[0], step);
    // Exactly one combination is true (one-hot), so x <-> (the true one satisfies the comparison).
    const Lit x = cnf_.new_defined_var();
    Combinations combos(f.sum(), vars_);
    do {
        std::vector<Lit> c = combination_clause(f, combos.values(), step);
        c.push_back(compare_holds(combos.total(), f.cmp_op()) ? x : -x);
        cnf_.add_clause(std::move(c), group, step);
    } while (combos.next());
    return x;
}

void Encoding::add_top_clause(std::vector<Lit> lits, const Target& to) {
    if (to.guard != 0) lits.push_back(-to.guard);
    cnf_.add_clause(std::move(lits), to.group, to.step);
}

void Encoding::add_compare(const Formula& f, bool positive, const Target& to) {
    if (by_pairs(f)) return add_pair_compare(f, positive, to);
    check_combinations(f);
    Combinations combos(f.sum(), vars_);
    do {
        if (compare_holds(combos.total(), f.cmp_op()) != positive)
            add_top_clause(combination_clause(f, combos.values(), to.step), to);
    } while (combos.next());
}

void Encoding::add(const Formula& f, uint32_t step, GroupId group, Lit guard) {
    add_polar(f, true, Target{step, group, guard});
}

void Encoding::add_polar(const Formula& f, bool positive, const Target& to) {
    const auto kids = f.children();
    const Kind k = f.kind();
    auto lit = [&](const Formula& g, bool pos) {
        return pos ? literal(g, to.step, to.group) : -literal(g, to.step, to.group);
    };
    if (k == Kind::Const) {
        if (f.value() != positive) add_top_clause({}, to);
    } else if (k == Kind::Not) {
        add_polar(kids[0], !positive, to);
    } else if (k == Kind::Cmp) {
        add_compare(f, positive, to);
    } else if ((k == Kind::And && positive) || (k == Kind::Or && !positive)) {
        for (const Formula& c : kids) add_polar(c, positive, to);
    } else if (k == Kind::Or || k == Kind::And) {  // one clause
        std::vector<Lit> c;
        for (const Formula& child : kids) c.push_back(lit(child, positive));
        add_top_clause(std::move(c), to);
    } else if (k == Kind::Implies && positive) {
        add_top_clause({lit(kids[0], false), lit(kids[1], true)}, to);
    } else if (k == Kind::Implies) {
        add_polar(kids[0], true, to);
        add_polar(kids[1], false, to);
    } else {
        add_top_clause({lit(f, positive)}, to);
    }
}

}  // namespace gr1x::encoder
