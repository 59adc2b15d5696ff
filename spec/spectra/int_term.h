// Integer-valued expressions over finite-domain variables, as a case split: a list of
// (guard, linear sum) pairs whose guards are pairwise exclusive. Linear arithmetic stays
// symbolic; *, / and mod of two variable operands are expanded over the operands' finite
// domains (exact, and small for the domains robot specifications use).
#pragma once

#include <cstdint>
#include <vector>

#include "spec/formula.h"
#include "spec/variable.h"

namespace gr1x::spectra {

struct IntCase {
    Formula guard;  // TRUE for an unconditional term
    LinearSum sum;
};

class IntTerm {
public:
    IntTerm() = default;
    static IntTerm constant(int64_t c);
    static IntTerm variable(VarRef v);
    static IntTerm of_cases(std::vector<IntCase> cases);

    [[nodiscard]] const std::vector<IntCase>& cases() const { return cases_; }
    // The value when the term is one unconditional constant.
    [[nodiscard]] std::optional<int64_t> constant_value() const;

    // Throws std::length_error when an expansion would exceed kMaxCases cases.
    static constexpr size_t kMaxCases = 1 << 14;
    friend IntTerm operator+(const IntTerm& a, const IntTerm& b);
    friend IntTerm operator-(const IntTerm& a, const IntTerm& b);
    [[nodiscard]] IntTerm negated() const;
    // Throws std::domain_error on a divisor that can be 0. `vars` gives the domains.
    static IntTerm multiply(const IntTerm& a, const IntTerm& b, const std::vector<Variable>& vars);
    static IntTerm divide(const IntTerm& a, const IntTerm& b, const std::vector<Variable>& vars);
    static IntTerm modulo(const IntTerm& a, const IntTerm& b, const std::vector<Variable>& vars);
    // Every case's sum a constant (variables expanded over their domains).
    [[nodiscard]] IntTerm expanded(const std::vector<Variable>& vars) const;

    // a op b as a formula.
    static Formula compare(const IntTerm& a, CmpOp op, const IntTerm& b);

private:
    std::vector<IntCase> cases_;
};

}  // namespace gr1x::spectra
