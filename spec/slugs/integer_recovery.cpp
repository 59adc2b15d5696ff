#include "spec/slugs/integer_recovery.h"

#include <algorithm>
#include <bit>
#include <limits>
#include <numeric>
#include <optional>
#include <span>
#include <unordered_map>

#include "spec/slugs/integer_bits.h"

namespace gr1x::slugs {

namespace {

// Work units (table words, valuations tried) one formula may spend; some 0.05 s.
constexpr uint64_t kMaxWork = uint64_t{1} << 24;
// The longest run of neighbouring operands of a conjunction or disjunction tried as one.
constexpr size_t kMaxRun = 12;

using Bits = std::vector<uint64_t>;

bool is_leaf(const Formula& f) { return f.kind() == Kind::Const || f.kind() == Kind::Atom || f.kind() == Kind::Cmp; }

// A node's identity: the address of its children, which only it owns (non-leaf nodes only).
const void* key_of(const Formula& f) { return f.children().data(); }

// The valuations of some variables, numbered in mixed radix (the first variable varies fastest).
struct Frame {
    std::vector<VarRef> refs;
    std::vector<int32_t> lo;
    std::vector<uint64_t> size;
    std::vector<uint64_t> stride;
    uint64_t count = 1;

    Frame(std::vector<VarRef> r, const std::vector<Variable>& vars) : refs(std::move(r)) {
        for (const VarRef ref : refs) {
            lo.push_back(vars[ref.var].lo);
            size.push_back(vars[ref.var].domain_size());
            stride.push_back(count);
            count = count > kMaxRecoveredValuations ? count : count * size.back();
        }
    }
    [[nodiscard]] size_t words() const { return (count + 63) / 64; }
    [[nodiscard]] int64_t value(uint64_t i, size_t j) const {
        return lo[j] + static_cast<int64_t>((i / stride[j]) % size[j]);
    }
    [[nodiscard]] size_t position(VarRef r) const {
        return static_cast<size_t>(std::lower_bound(refs.begin(), refs.end(), r) - refs.begin());
    }
};

bool bit(const Bits& b, uint64_t i) { return ((b[i / 64] >> (i % 64)) & 1U) != 0; }
void set_bit(Bits& b, uint64_t i) { b[i / 64] |= uint64_t{1} << (i % 64); }
void clear_tail(Bits& b, uint64_t count) {
    if (count % 64 != 0) b.back() &= (uint64_t{1} << (count % 64)) - 1;
}

// The union of the intervals a..b, as value_interval()s.
Formula intervals_formula(VarRef ref, const Variable& var, const std::vector<std::pair<int64_t, int64_t>>& runs) {
    std::vector<Formula> pieces;
    for (const auto& [a, b] : runs) pieces.push_back(value_interval(ref, var, a, b));
    return Formula::disj(std::move(pieces));
}

// The maximal runs of values v of var (lo..hi) with holds(v) == want.
template <class P>
std::vector<std::pair<int64_t, int64_t>> runs_of(const Variable& var, P holds, bool want) {
    std::vector<std::pair<int64_t, int64_t>> out;
    for (int64_t v = var.lo; v <= var.hi; ++v) {
        if (holds(v) != want) continue;
        if (!out.empty() && out.back().second == v - 1)
            out.back().second = v;
        else
            out.emplace_back(v, v);
    }
    return out;
}

// The set of values of one integer variable, written with as few intervals as the set or its
// complement needs.
Formula value_set_formula(VarRef ref, const Variable& var, const Frame& frame, const Bits& b) {
    const auto holds = [&](int64_t v) { return bit(b, static_cast<uint64_t>(v - frame.lo[0])); };
    const auto in = runs_of(var, holds, true);
    const auto out = runs_of(var, holds, false);
    if (in.size() <= out.size()) return intervals_formula(ref, var, in);
    if (out.size() == 1 && out[0].first == out[0].second)
        return Formula::compare(LinearSum::of(ref), CmpOp::Ne, LinearSum::of(out[0].first));
    return Formula::negate(intervals_formula(ref, var, out));
}

class Recovery {
public:
    explicit Recovery(const std::vector<Variable>& vars) : vars_(vars) {}

    Formula rewrite(const Formula& f) {
        if (is_leaf(f)) return f;
        const void* key = key_of(f);
        if (const auto it = done_.find(key); it != done_.end()) return it->second;
        if (!reads_an_integer(support(f))) return f;  // Boolean structure stays as written
        std::optional<Formula> out = replacement(f);
        if (!out) out = rebuilt(f);
        done_.emplace(key, *out);
        return *out;
    }

private:
    // The comparison or value set equal to `f`, when there is one within the bounds.
    std::optional<Formula> replacement(const Formula& f) {
        const std::vector<VarRef>& refs = support(f);
        if (refs.empty() || refs.size() > kMaxRecoveredVars || work_ > kMaxWork) return std::nullopt;
        if ((f.kind() == Kind::And || f.kind() == Kind::Or) && !small_enough(f.children())) return std::nullopt;
        Frame frame(refs, vars_);
        if (frame.count > kMaxRecoveredValuations) return std::nullopt;
        std::unordered_map<const void*, Bits> memo;
        const Bits b = table(f, frame, memo);
        return match(frame, b);
    }

    Formula rebuilt(const Formula& f) {
        if (f.kind() == Kind::And || f.kind() == Kind::Or) return rebuilt_junction(f);
        std::vector<Formula> kids;
        for (const auto& c : f.children()) kids.push_back(rewrite(c));
        switch (f.kind()) {
            case Kind::Not: return Formula::negate(std::move(kids[0]));
            case Kind::Implies: return Formula::implies(std::move(kids[0]), std::move(kids[1]));
            case Kind::Iff: return Formula::iff(std::move(kids[0]), std::move(kids[1]));
            case Kind::Xor: return Formula::exclusive_or(std::move(kids[0]), std::move(kids[1]));
            default: return f;
        }
    }

    // A flattened conjunction or disjunction keeps the operands of each nested one next to each
    // other (`& & a b c` and `& a & b c` both give a, b, c): runs of neighbouring operands are
    // tried, longest first, before each operand alone.
    Formula rebuilt_junction(const Formula& f) {
        const auto kids = f.children();
        const size_t k = kids.size();
        const auto junction = [&](size_t from, size_t to) {
            std::vector<Formula> part(kids.begin() + static_cast<ptrdiff_t>(from),
                                      kids.begin() + static_cast<ptrdiff_t>(to));
            // Kept alive: the memos are keyed by node addresses, which must not be reused.
            runs_.push_back(f.kind() == Kind::And ? Formula::conj(std::move(part)) : Formula::disj(std::move(part)));
            return runs_.back();
        };
        std::vector<Formula> out;
        for (size_t i = 0; i < k;) {
            size_t next = i + 1;
            std::optional<Formula> found;
            for (size_t j = std::min(k - (i == 0 ? 1 : 0), i + kMaxRun); j >= i + 2 && !found; --j) {
                if (small_enough(kids.subspan(i, j - i))) found = replacement(junction(i, j));
                if (found) next = j;
            }
            out.push_back(found ? *found : rewrite(kids[i]));
            i = next;
        }
        return f.kind() == Kind::And ? Formula::conj(std::move(out)) : Formula::disj(std::move(out));
    }

    bool reads_an_integer(const std::vector<VarRef>& refs) const {
        return std::any_of(refs.begin(), refs.end(), [&](VarRef r) { return vars_[r.var].type != VarType::Boolean; });
    }

    // True when the operands together read few enough variables to be tried, and each shares a
    // variable with the others (operands over separate variables are best recovered apart).
    bool small_enough(std::span<const Formula> operands) {
        std::vector<std::vector<VarRef>> supports;
        std::vector<VarRef> refs;
        for (const auto& c : operands) {
            supports.push_back(leaf_or_node_support(c));
            refs.insert(refs.end(), supports.back().begin(), supports.back().end());
        }
        std::sort(refs.begin(), refs.end());
        refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
        if (!reads_an_integer(refs) || refs.size() > kMaxRecoveredVars) return false;
        if (Frame(refs, vars_).count > kMaxRecoveredValuations) return false;
        return connected(supports);
    }

    static bool connected(const std::vector<std::vector<VarRef>>& supports) {
        std::vector<VarRef> reached = supports[0];
        std::vector<bool> in(supports.size(), false);
        in[0] = true;
        for (bool grew = true; grew;) {
            grew = false;
            for (size_t k = 0; k < supports.size(); ++k) {
                if (in[k]) continue;
                const bool meets = std::any_of(supports[k].begin(), supports[k].end(), [&](VarRef r) {
                    return std::find(reached.begin(), reached.end(), r) != reached.end();
                });
                if (!meets) continue;
                in[k] = grew = true;
                reached.insert(reached.end(), supports[k].begin(), supports[k].end());
            }
        }
        return std::all_of(in.begin(), in.end(), [](bool b) { return b; });
    }

    std::vector<VarRef> leaf_or_node_support(const Formula& f) {
        if (!is_leaf(f)) return support(f);
        return f.support();
    }

    // The sorted variable references of `f` (memoised by node).
    const std::vector<VarRef>& support(const Formula& f) {
        const void* key = key_of(f);
        if (const auto it = supports_.find(key); it != supports_.end()) return it->second;
        std::vector<VarRef> out;
        for (const auto& c : f.children()) {
            if (c.kind() == Kind::Atom) {
                out.push_back(c.var());
            } else if (c.kind() == Kind::Cmp) {
                for (const auto& [ref, coeff] : c.sum().terms) out.push_back(ref);
            } else if (!is_leaf(c)) {
                const auto& s = support(c);
                out.insert(out.end(), s.begin(), s.end());
            }
        }
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return supports_.emplace(key, std::move(out)).first->second;
    }

    // The truth table of `f` over `frame` (every variable of f is in it).
    Bits table(const Formula& f, const Frame& frame, std::unordered_map<const void*, Bits>& memo) {
        const size_t words = frame.words();
        work_ += words;
        if (f.kind() == Kind::Cmp) {  // shared by many gates: a comparison node is known by its sum
            const void* key = &f.sum();
            if (const auto it = memo.find(key); it != memo.end()) return it->second;
            work_ += frame.count;
            return memo.emplace(key, leaf_table(f, frame)).first->second;
        }
        if (is_leaf(f)) {
            work_ += frame.count;
            return leaf_table(f, frame);
        }
        if (const auto it = memo.find(key_of(f)); it != memo.end()) return it->second;
        const auto kids = f.children();
        Bits out = table(kids[0], frame, memo);
        switch (f.kind()) {
            case Kind::Not:
                for (auto& w : out) w = ~w;
                break;
            case Kind::And:
            case Kind::Or:
                for (size_t k = 1; k < kids.size(); ++k) {
                    const Bits c = table(kids[k], frame, memo);
                    for (size_t w = 0; w < words; ++w) out[w] = f.kind() == Kind::And ? out[w] & c[w] : out[w] | c[w];
                }
                break;
            default: {  // Implies, Iff, Xor
                const Bits c = table(kids[1], frame, memo);
                for (size_t w = 0; w < words; ++w)
                    out[w] = f.kind() == Kind::Implies ? ~out[w] | c[w]
                             : f.kind() == Kind::Iff   ? ~(out[w] ^ c[w])
                                                       : out[w] ^ c[w];
            }
        }
        clear_tail(out, frame.count);
        return memo.emplace(key_of(f), std::move(out)).first->second;
    }

    // A constant, an atom or a comparison, valuation by valuation (the frame's values counted
    // up digit by digit).
    static Bits leaf_table(const Formula& f, const Frame& frame) {
        Bits out(frame.words(), f.kind() == Kind::Const && f.value() ? ~uint64_t{0} : 0);
        if (f.kind() == Kind::Const) {
            clear_tail(out, frame.count);
            return out;
        }
        struct Term {
            size_t position;
            int64_t coeff;
        };
        std::vector<Term> terms;
        int64_t constant = 0;
        CmpOp op = CmpOp::Ne;  // an atom: value != 0
        if (f.kind() == Kind::Atom) {
            terms.push_back({frame.position(f.var()), 1});
        } else {
            for (const auto& [ref, coeff] : f.sum().terms) terms.push_back({frame.position(ref), coeff});
            constant = f.sum().constant;
            op = f.cmp_op();
        }
        std::vector<uint64_t> digit(frame.refs.size(), 0);
        for (uint64_t i = 0; i < frame.count; ++i) {
            int64_t sum = constant;
            for (const Term& t : terms)
                sum += t.coeff * (frame.lo[t.position] + static_cast<int64_t>(digit[t.position]));
            if (compare_holds(sum, op)) set_bit(out, i);
            for (size_t j = 0; j < digit.size() && ++digit[j] == frame.size[j]; ++j) digit[j] = 0;
        }
        return out;
    }

    // The formula over the variables the table depends on, when it is one of the recovered forms.
    std::optional<Formula> match(const Frame& frame, const Bits& b) {
        std::vector<VarRef> read;
        for (size_t j = 0; j < frame.refs.size(); ++j)
            if (depends_on(frame, b, j)) read.push_back(frame.refs[j]);
        if (read.empty()) return Formula::constant(bit(b, 0));
        Frame small(read, vars_);
        const Bits sb = read.size() == frame.refs.size() ? b : project(frame, b, small);
        if (read.size() == 1) {
            const Variable& var = vars_[read[0].var];
            if (var.type == VarType::Boolean)
                return bit(sb, 1) ? Formula::atom(read[0]) : Formula::negate(Formula::atom(read[0]));
            return value_set_formula(read[0], var, small, sb);
        }
        for (const VarRef r : read)
            if (vars_[r.var].type == VarType::Boolean) return std::nullopt;
        if (auto f = box(small, sb, true)) return f;
        if (auto f = linear(small, sb)) return f;
        return box(small, sb, false);
    }

    // A product of one set of values per variable (`truth`) or the complement of one, as a
    // conjunction of value sets.
    std::optional<Formula> box(const Frame& frame, const Bits& b, bool truth) {
        std::vector<Bits> seen;  // per variable: the values (less lo) of the valuations with `truth`
        for (size_t j = 0; j < frame.refs.size(); ++j) seen.emplace_back((frame.size[j] + 63) / 64, 0);
        uint64_t members = 0;
        work_ += frame.count * frame.refs.size();
        for (uint64_t i = 0; i < frame.count; ++i) {
            if (bit(b, i) != truth) continue;
            ++members;
            for (size_t j = 0; j < frame.refs.size(); ++j) set_bit(seen[j], (i / frame.stride[j]) % frame.size[j]);
        }
        uint64_t product = 1;
        for (const auto& s : seen) {
            uint64_t values = 0;
            for (const uint64_t w : s) values += static_cast<uint64_t>(std::popcount(w));
            product *= values;
        }
        if (members == 0 || product != members) return std::nullopt;
        std::vector<Formula> sides;
        for (size_t j = 0; j < frame.refs.size(); ++j)
            sides.push_back(
                value_set_formula(frame.refs[j], vars_[frame.refs[j].var], Frame({frame.refs[j]}, vars_), seen[j]));
        Formula f = Formula::conj(std::move(sides));
        return truth ? f : Formula::negate(std::move(f));
    }

    bool depends_on(const Frame& frame, const Bits& b, size_t j) {
        work_ += frame.count;
        for (uint64_t i = 0; i < frame.count; ++i)
            if ((i / frame.stride[j]) % frame.size[j] + 1 < frame.size[j] && bit(b, i) != bit(b, i + frame.stride[j]))
                return true;
        return false;
    }

    // `b` over `to`, a subset of frame's variables on which it does not depend otherwise.
    Bits project(const Frame& frame, const Bits& b, const Frame& to) {
        Bits out(to.words(), 0);
        work_ += to.count;
        for (uint64_t i = 0; i < to.count; ++i) {
            uint64_t from = 0;
            for (size_t j = 0; j < to.refs.size(); ++j)
                from += static_cast<uint64_t>(to.value(i, j) - to.lo[j]) * frame.stride[frame.position(to.refs[j])];
            if (bit(b, from)) set_bit(out, i);
        }
        return out;
    }

    // What a linear comparison's table must look like, read along each variable's lines (the
    // valuations that differ in that variable only).
    struct Shape {
        bool monotone = true;       // in each variable, never both rising and falling (<=, >=)
        std::vector<int32_t> sign;  // monotone: the sign of each coefficient in `sum <= t`
        bool one_true = true;       // at most one true valuation on each line (=)
        bool one_false = true;      // at most one false valuation on each line (!=)
    };

    Shape shape_of(const Frame& frame, const Bits& b) {
        Shape out;
        for (size_t j = 0; j < frame.refs.size(); ++j) {
            work_ += frame.count;
            bool rises = false;
            bool falls = false;
            for (uint64_t i = 0; i < frame.count; ++i) {
                if ((i / frame.stride[j]) % frame.size[j] != 0) continue;  // a line starts at value lo
                uint64_t trues = 0;
                for (uint64_t v = 0; v < frame.size[j]; ++v) {
                    const bool now = bit(b, i + v * frame.stride[j]);
                    trues += now ? 1 : 0;
                    if (v == 0) continue;
                    const bool before = bit(b, i + (v - 1) * frame.stride[j]);
                    rises = rises || (!before && now);
                    falls = falls || (before && !now);
                }
                out.one_true = out.one_true && trues <= 1;
                out.one_false = out.one_false && trues + 1 >= frame.size[j];
            }
            out.monotone = out.monotone && !(rises && falls);
            out.sign.push_back(falls ? 1 : -1);  // true for small values: a positive coefficient
        }
        return out;
    }

    // sum(c_j * x_j) op t with small coefficients, when one equals the table.
    std::optional<Formula> linear(const Frame& frame, const Bits& b) {
        const size_t n = frame.refs.size();
        const Shape shape = shape_of(frame, b);
        if (!shape.monotone && !shape.one_true && !shape.one_false) return std::nullopt;
        values_.resize(frame.count * n);
        for (uint64_t i = 0; i < frame.count; ++i)
            for (size_t j = 0; j < n; ++j) values_[i * n + j] = frame.value(i, j);
        // Signs: fixed by the monotone directions (c[0] > 0, the others relative to it), otherwise free.
        std::vector<int32_t> fixed;
        if (shape.monotone)
            for (size_t j = 0; j < n; ++j) fixed.push_back(shape.sign[j] * shape.sign[0]);
        const int32_t largest = shape.monotone ? (n <= 3 ? 3 : 2) : (n <= 2 ? 3 : n == 3 ? 2 : 1);
        for (int32_t max_coeff = 1; max_coeff <= largest; ++max_coeff) {
            std::vector<int32_t> c(n, 0);
            if (auto f = search(frame, b, fixed, c, 0, max_coeff)) return f;
        }
        return std::nullopt;
    }

    // Tries every coefficient vector from position j on: c[0] > 0, each nonzero, with the sign
    // fixed[j] when given, gcd 1, largest |c| = max_coeff.
    std::optional<Formula> search(const Frame& frame, const Bits& b, const std::vector<int32_t>& fixed,
                                  std::vector<int32_t>& c, size_t j, int32_t max_coeff) {
        if (work_ > kMaxWork) return std::nullopt;
        if (j == c.size()) {
            int32_t g = 0;
            int32_t largest = 0;
            for (const int32_t x : c) {
                g = std::gcd(g, x);
                largest = std::max(largest, std::abs(x));
            }
            if (g != 1 || largest != max_coeff) return std::nullopt;
            return try_coefficients(frame, b, c);
        }
        for (int32_t x = -max_coeff; x <= max_coeff; ++x) {
            if (x == 0 || (j == 0 && x < 0) || (!fixed.empty() && (x > 0) != (fixed[j] > 0))) continue;
            c[j] = x;
            if (auto f = search(frame, b, fixed, c, j + 1, max_coeff)) return f;
        }
        return std::nullopt;
    }

    std::optional<Formula> try_coefficients(const Frame& frame, const Bits& b, const std::vector<int32_t>& c) {
        work_ += frame.count * c.size();
        constexpr int64_t kHigh = std::numeric_limits<int64_t>::max();
        constexpr int64_t kLow = std::numeric_limits<int64_t>::min();
        int64_t min_t = kHigh, max_t = kLow, min_f = kHigh, max_f = kLow;
        std::vector<int64_t>& sums = sums_;
        sums.resize(frame.count);
        const size_t n = c.size();
        for (uint64_t i = 0; i < frame.count; ++i) {
            int64_t s = 0;
            for (size_t j = 0; j < n; ++j) s += c[j] * values_[i * n + j];
            sums[i] = s;
            if (bit(b, i)) {
                min_t = std::min(min_t, s);
                max_t = std::max(max_t, s);
            } else {
                min_f = std::min(min_f, s);
                max_f = std::max(max_f, s);
            }
        }
        const auto avoids = [&](int64_t t, bool truth) {
            for (uint64_t i = 0; i < frame.count; ++i)
                if (bit(b, i) == truth && sums[i] == t) return false;
            return true;
        };
        LinearSum sum;
        for (size_t j = 0; j < c.size(); ++j) sum.terms.emplace_back(frame.refs[j], c[j]);
        const auto make = [&](CmpOp op, int64_t t) { return Formula::compare(sum, op, LinearSum::of(t)); };
        if (min_t == max_t && avoids(min_t, false)) return make(CmpOp::Eq, min_t);
        if (max_t < min_f) return make(CmpOp::Le, max_t);
        if (min_t > max_f) return make(CmpOp::Ge, min_t);
        if (min_f == max_f && avoids(min_f, true)) return make(CmpOp::Ne, min_f);
        return std::nullopt;
    }

    const std::vector<Variable>& vars_;
    uint64_t work_ = 0;
    std::vector<int64_t> sums_;    // scratch of try_coefficients
    std::vector<int64_t> values_;  // scratch of linear(): the frame's values, valuation by valuation
    std::unordered_map<const void*, Formula> done_;
    std::unordered_map<const void*, std::vector<VarRef>> supports_;
    std::vector<Formula> runs_;
};

}  // namespace

Formula recover_integers(const Formula& f, const std::vector<Variable>& vars) { return Recovery(vars).rewrite(f); }

}  // namespace gr1x::slugs
