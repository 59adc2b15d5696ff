// Turning slugs' bit circuits back into integer formulas. A .slugsin file spells `x' <= x + 1`,
// `x = y` or `a + b + c <= 4` as adders and comparators over the bits of x, y, ...; read back
// (integer_bits.h), each bit is a set of values and the circuit a large tree that the solver
// evaluates gate by gate. recover_integers finds, from the top down, each subformula over a
// few integer variables that is, on their domains, a set of values of one variable, a product of
// such sets, or a linear comparison with small coefficients, and puts that in its place (judged
// by its truth table over the domains, so values outside them play no part).
#pragma once

#include <vector>

#include "spec/formula.h"
#include "spec/variable.h"

namespace gr1x::slugs {

// Bounds of the search: a subformula is tried when it reads at most kMaxRecoveredVars variables
// with at most kMaxRecoveredValuations valuations together; the work on one formula is bounded
// (beyond it the rest stays as it is).
inline constexpr size_t kMaxRecoveredVars = 6;
inline constexpr uint64_t kMaxRecoveredValuations = uint64_t{1} << 15;

// A formula that holds for exactly the same values of the variables of `vars` (each within its
// domain lo..hi) as `f`.
[[nodiscard]] Formula recover_integers(const Formula& f, const std::vector<Variable>& vars);

}  // namespace gr1x::slugs
