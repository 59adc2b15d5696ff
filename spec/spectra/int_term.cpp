#include "spec/spectra/int_term.h"

#include <stdexcept>

namespace gr1x::spectra {

namespace {

template <class Op>
IntTerm combine(const IntTerm& a, const IntTerm& b, Op op) {
    std::vector<IntCase> out;
    for (const IntCase& x : a.cases()) {
        for (const IntCase& y : b.cases()) {
            Formula g = x.guard & y.guard;
            if (g.is_false()) continue;
            out.push_back(IntCase{std::move(g), op(x.sum, y.sum)});
            if (out.size() > IntTerm::kMaxCases) throw std::length_error("integer expression too large to expand");
        }
    }
    return IntTerm::of_cases(std::move(out));
}

// Floor division and a remainder in [0, |d|).
int64_t floor_div(int64_t n, int64_t d) {
    int64_t q = n / d;
    if ((n % d != 0) && ((n < 0) != (d < 0))) --q;
    return q;
}
int64_t euclid_mod(int64_t n, int64_t d) {
    const int64_t r = n % d;
    return r < 0 ? r + (d < 0 ? -d : d) : r;
}

template <class Op>
IntTerm constant_op(const IntTerm& a, const IntTerm& b, const std::vector<Variable>& vars, Op op) {
    return combine(a.expanded(vars), b.expanded(vars), [&](const LinearSum& x, const LinearSum& y) {
        if (y.constant == 0) throw std::domain_error("division by zero");
        return LinearSum::of(op(x.constant, y.constant));
    });
}

}  // namespace

IntTerm IntTerm::constant(int64_t c) { return of_cases({IntCase{Formula::constant(true), LinearSum::of(c)}}); }
IntTerm IntTerm::variable(VarRef v) { return of_cases({IntCase{Formula::constant(true), LinearSum::of(v)}}); }
IntTerm IntTerm::of_cases(std::vector<IntCase> cases) {
    IntTerm t;
    t.cases_ = std::move(cases);
    return t;
}

std::optional<int64_t> IntTerm::constant_value() const {
    if (cases_.size() != 1 || !cases_[0].guard.is_true() || !cases_[0].sum.terms.empty()) return std::nullopt;
    return cases_[0].sum.constant;
}

IntTerm operator+(const IntTerm& a, const IntTerm& b) {
    return combine(a, b, [](const LinearSum& x, const LinearSum& y) { return x + y; });
}
IntTerm operator-(const IntTerm& a, const IntTerm& b) {
    return combine(a, b, [](const LinearSum& x, const LinearSum& y) { return x - y; });
}

IntTerm IntTerm::negated() const { return IntTerm::constant(0) - *this; }

IntTerm IntTerm::expanded(const std::vector<Variable>& vars) const {
    std::vector<IntCase> out;
    for (const IntCase& c : cases_) {
        // Enumerate the valuations of the sum's variables, odometer style.
        std::vector<int32_t> value;
        for (const auto& [ref, coeff] : c.sum.terms) value.push_back(vars[ref.var].lo);
        while (true) {
            std::vector<Formula> guard{c.guard};
            int64_t total = c.sum.constant;
            for (size_t k = 0; k < value.size(); ++k) {
                const auto& [ref, coeff] = c.sum.terms[k];
                guard.push_back(Formula::equals(ref, value[k]));
                total += int64_t{coeff} * value[k];
            }
            Formula g = Formula::conj(std::move(guard));
            if (!g.is_false()) out.push_back(IntCase{std::move(g), LinearSum::of(total)});
            if (out.size() > kMaxCases) throw std::length_error("integer expression too large to expand");
            size_t k = 0;
            while (k < value.size() && value[k] == vars[c.sum.terms[k].first.var].hi)
                value[k] = vars[c.sum.terms[k].first.var].lo, ++k;
            if (k == value.size()) break;
            ++value[k];
        }
    }
    return of_cases(std::move(out));
}

IntTerm IntTerm::multiply(const IntTerm& a, const IntTerm& b, const std::vector<Variable>& vars) {
    const auto scale = [](LinearSum s, int64_t k) {
        if (k == 0) return LinearSum::of(int64_t{0});
        for (auto& [ref, coeff] : s.terms) coeff = static_cast<int32_t>(coeff * k);
        s.constant *= k;
        return s;
    };
    const auto all_constant = [](const IntTerm& t) {
        for (const IntCase& c : t.cases())
            if (!c.sum.terms.empty()) return false;
        return true;
    };
    if (all_constant(b))
        return combine(a, b, [&](const LinearSum& x, const LinearSum& y) { return scale(x, y.constant); });
    if (all_constant(a))
        return combine(a, b, [&](const LinearSum& x, const LinearSum& y) { return scale(y, x.constant); });
    return combine(a.expanded(vars), b, [&](const LinearSum& x, const LinearSum& y) { return scale(y, x.constant); });
}

IntTerm IntTerm::divide(const IntTerm& a, const IntTerm& b, const std::vector<Variable>& vars) {
    return constant_op(a, b, vars, floor_div);
}

IntTerm IntTerm::modulo(const IntTerm& a, const IntTerm& b, const std::vector<Variable>& vars) {
    return constant_op(a, b, vars, euclid_mod);
}

Formula IntTerm::compare(const IntTerm& a, CmpOp op, const IntTerm& b) {
    std::vector<Formula> out;
    for (const IntCase& x : a.cases()) {
        for (const IntCase& y : b.cases()) {
            Formula f = x.guard & y.guard & Formula::compare(x.sum, op, y.sum);
            if (!f.is_false()) out.push_back(std::move(f));
        }
    }
    return Formula::disj(std::move(out));
}

}  // namespace gr1x::spectra
