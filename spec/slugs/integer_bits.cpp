#include "spec/slugs/integer_bits.h"

#include <charconv>
#include <vector>

namespace gr1x::slugs {

namespace {

template <class T>
std::optional<T> parse_number(std::string_view s) {
    T value{};
    if (s.empty() || s.front() == '+') return std::nullopt;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size()) return std::nullopt;
    return value;
}

}  // namespace

Formula value_interval(VarRef ref, const Variable& var, int64_t a, int64_t b) {
    if (a == b) return Formula::equals(ref, static_cast<int32_t>(a));
    std::vector<Formula> bounds;
    if (a > var.lo) bounds.push_back(Formula::compare(LinearSum::of(ref), CmpOp::Ge, LinearSum::of(a)));
    if (b < var.hi) bounds.push_back(Formula::compare(LinearSum::of(ref), CmpOp::Le, LinearSum::of(b)));
    return Formula::conj(std::move(bounds));
}

bool fills_its_bits(int64_t lo, int64_t hi) {
    const int64_t size = hi - lo + 1;
    return size > 0 && (size & (size - 1)) == 0;
}

std::string bit_name(const Variable& v, uint32_t k) {
    if (k == 0) return v.name + "@0." + std::to_string(v.lo) + "." + std::to_string(v.hi);
    return v.name + "@" + std::to_string(k);
}

std::optional<BitName> parse_bit_name(std::string_view name) {
    const size_t at = name.rfind('@');
    if (at == std::string_view::npos || at == 0) return std::nullopt;
    BitName out;
    out.base = std::string(name.substr(0, at));
    const std::string_view rest = name.substr(at + 1);
    if (rest.starts_with("0.")) {
        // "0.lo.hi": lo may be negative, so split at the last '.' that follows a digit.
        const std::string_view bounds = rest.substr(2);
        const size_t dot = bounds.find('.', 1);
        if (dot == std::string_view::npos) return std::nullopt;
        const auto lo = parse_number<int32_t>(bounds.substr(0, dot));
        const auto hi = parse_number<int32_t>(bounds.substr(dot + 1));
        if (!lo || !hi || *lo > *hi) return std::nullopt;
        out.lo = *lo;
        out.hi = *hi;
        return out;
    }
    const auto k = parse_number<uint32_t>(rest);
    if (!k || *k == 0 || rest.front() == '0') return std::nullopt;
    out.index = *k;
    return out;
}

Formula bit_formula(VarRef ref, const Variable& var, uint32_t k) {
    const int64_t span = int64_t{var.hi} - var.lo;
    const int64_t half = int64_t{1} << k;
    const int64_t period = half * 2;
    std::vector<Formula> pieces;
    for (int64_t start = half; start <= span; start += period) {
        const int64_t stop = std::min(start + half - 1, span);
        pieces.push_back(value_interval(ref, var, var.lo + start, var.lo + stop));
    }
    return Formula::disj(std::move(pieces));
}

uint64_t tree_size(const Formula& f) {
    uint64_t n = 1;
    for (const auto& c : f.children()) n += tree_size(c);
    return n;
}

}  // namespace gr1x::slugs
