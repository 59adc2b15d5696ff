// How slugs' compiler stores an integer variable lo..hi as Boolean bits: nb bits named
// `x@0.lo.hi`, `x@1`, ..., `x@(nb-1)` holding the unsigned value x - lo, least significant
// bit first, where nb is the smallest number with 2^nb > hi - lo (nb = 0 when lo = hi).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "spec/formula.h"
#include "spec/variable.h"

namespace gr1x::slugs {

// The largest integer domain the slugsin reader turns back into one variable: every
// reference to a bit becomes a formula over the variable with about size/2^(k+1) terms.
inline constexpr int64_t kMaxBitDecodedDomain = 65536;

// True when hi - lo + 1 is a power of two: every bit pattern is a value, no range limit needed.
[[nodiscard]] bool fills_its_bits(int64_t lo, int64_t hi);
// "x@0.lo.hi" for k = 0, "x@k" otherwise.
[[nodiscard]] std::string bit_name(const Variable& v, uint32_t k);

// A parsed bit name: `x@0.lo.hi` (index 0, with bounds) or `x@k` with k >= 1.
struct BitName {
    std::string base;
    uint32_t index = 0;
    int32_t lo = 0;  // index 0 only
    int32_t hi = 0;  // index 0 only
};
// nullopt when `name` is not of either form (it is then an ordinary Boolean name).
[[nodiscard]] std::optional<BitName> parse_bit_name(std::string_view name);

// a <= ref <= b (lo <= a <= b <= hi) as one formula: `ref = a` when a = b, otherwise the bounds
// that the domain var.lo..var.hi does not imply (TRUE when it implies both).
[[nodiscard]] Formula value_interval(VarRef ref, const Variable& var, int64_t a, int64_t b);

// "bit k of (value - lo) is 1" as a formula over `ref` (a variable with domain var.lo..var.hi):
// a disjunction of value intervals, built from comparisons.
[[nodiscard]] Formula bit_formula(VarRef ref, const Variable& var, uint32_t k);

// The number of nodes of `f` counted as a tree (shared subtrees counted each time).
[[nodiscard]] uint64_t tree_size(const Formula& f);

}  // namespace gr1x::slugs
