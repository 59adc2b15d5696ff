#include "spec/slugs/slugsin_encoder.h"

#include "spec/slugs/circuit.h"
#include "spec/slugs/integer_bits.h"

namespace gr1x::slugs {

namespace {

class Encoder {
public:
    explicit Encoder(const std::vector<Variable>& vars) : vars_(vars) {}

    Circuit::Bit bit(const Formula& f) {
        switch (f.kind()) {
            case Kind::Const: return Circuit::constant(f.value());
            case Kind::Atom: return atom(f.var());
            case Kind::Cmp: return compare(f.sum(), f.cmp_op());
            case Kind::Not: return c_.negation(bit(f.children()[0]));
            case Kind::And:
            case Kind::Or: return junction(f);
            case Kind::Implies: return c_.disjunction(c_.negation(bit(f.children()[0])), bit(f.children()[1]));
            case Kind::Iff: return c_.negation(c_.exclusive(bit(f.children()[0]), bit(f.children()[1])));
            case Kind::Xor: return c_.exclusive(bit(f.children()[0]), bit(f.children()[1]));
        }
        return Circuit::constant(false);
    }

    // The unsigned bits of ref's value minus lo.
    Circuit::Word offset_value(VarRef ref) {
        const Variable& v = vars_[ref.var];
        Circuit::Word w;
        if (v.type == VarType::Boolean) return {c_.input(bit_token(v, 0, ref.next))};
        for (uint32_t k = 0; k < domain_bits(v.lo, v.hi); ++k) w.push_back(c_.input(bit_token(v, k, ref.next)));
        return w;
    }

    [[nodiscard]] std::string print(Circuit::Bit b) const { return c_.print(b); }
    Circuit& circuit() { return c_; }

private:
    Circuit::Bit atom(VarRef ref) {
        const Variable& v = vars_[ref.var];
        if (v.type == VarType::Boolean) return c_.input(bit_token(v, 0, ref.next));
        return compare(LinearSum::of(ref), CmpOp::Ne);  // a non-Boolean read as a truth value
    }

    // A balanced tree of binary gates, so that long conjunctions print (and read back) shallow.
    Circuit::Bit junction(const Formula& f) { return junction(f.kind(), f.children(), 0, f.children().size()); }

    Circuit::Bit junction(Kind kind, std::span<const Formula> cs, size_t begin, size_t end) {
        if (end - begin == 1) return bit(cs[begin]);
        const size_t mid = begin + (end - begin) / 2;
        const Circuit::Bit a = junction(kind, cs, begin, mid);
        const Circuit::Bit b = junction(kind, cs, mid, end);
        return kind == Kind::And ? c_.conjunction(a, b) : c_.disjunction(a, b);
    }

    // sum op 0 as positive part + k op negative part + k', all unsigned.
    Circuit::Bit compare(const LinearSum& s, CmpOp op) {
        int64_t constant = s.constant;
        Circuit::Word pos;
        Circuit::Word neg;
        for (const auto& [ref, c] : s.terms) {
            const Variable& v = vars_[ref.var];
            constant += int64_t{c} * (v.type == VarType::Boolean ? 0 : v.lo);
            const uint64_t factor = c > 0 ? static_cast<uint64_t>(c) : static_cast<uint64_t>(-int64_t{c});
            Circuit::Word term = c_.times(offset_value(ref), factor);
            if (c > 0)
                pos = c_.add(pos, term);
            else
                neg = c_.add(neg, term);
        }
        if (constant >= 0)
            pos = c_.add(pos, Circuit::number(static_cast<uint64_t>(constant)));
        else
            neg = c_.add(neg, Circuit::number(static_cast<uint64_t>(-constant)));
        switch (op) {
            case CmpOp::Eq: return c_.equal(pos, neg);
            case CmpOp::Ne: return c_.negation(c_.equal(pos, neg));
            case CmpOp::Lt: return c_.less(pos, neg, false);
            case CmpOp::Le: return c_.less(pos, neg, true);
            case CmpOp::Gt: return c_.less(neg, pos, false);
            case CmpOp::Ge: return c_.less(neg, pos, true);
        }
        return Circuit::constant(false);
    }

    const std::vector<Variable>& vars_;
    Circuit c_;
};

}  // namespace

std::string bit_token(const Variable& v, uint32_t k, bool next) {
    std::string t = v.type == VarType::Boolean ? v.name : bit_name(v, k);
    return next ? t + "'" : t;
}

std::string encode_prefix(const Formula& f, const std::vector<Variable>& vars) {
    Encoder e(vars);
    return e.print(e.bit(f));
}

std::string encode_range_limit(VarRef ref, const std::vector<Variable>& vars) {
    const Variable& v = vars[ref.var];
    Encoder e(vars);
    const Circuit::Word bits = e.offset_value(ref);
    const auto span = static_cast<uint64_t>(int64_t{v.hi} - v.lo);
    return e.print(e.circuit().less(bits, Circuit::number(span), true));
}

}  // namespace gr1x::slugs
