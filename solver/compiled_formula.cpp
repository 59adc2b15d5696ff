#include "solver/compiled_formula.h"

#include <algorithm>
#include <limits>

namespace gr1x {

CompiledFormula::CompiledFormula(const Formula& f, uint32_t num_vars) {
    nodes_.reserve(16);
    add(f, num_vars);
    for (const VarRef r : f.support()) slots_.push_back(r.var + (r.next ? num_vars : 0));
    std::sort(slots_.begin(), slots_.end());
}

uint32_t CompiledFormula::add(const Formula& f, uint32_t num_vars) {
    const auto index = static_cast<uint32_t>(nodes_.size());
    nodes_.push_back(Node{f.kind(), CmpOp::Eq, 0, 0, f.kind() == Kind::Const && f.value() ? 1 : 0});
    switch (f.kind()) {
        case Kind::Const: break;
        case Kind::Atom: nodes_[index].first = f.var().var + (f.var().next ? num_vars : 0); break;
        case Kind::Cmp:
            nodes_[index].op = f.cmp_op();
            nodes_[index].constant = f.sum().constant;
            nodes_[index].first = static_cast<uint32_t>(terms_.size());
            nodes_[index].count = static_cast<uint32_t>(f.sum().terms.size());
            for (const auto& [r, c] : f.sum().terms) terms_.push_back({r.var + (r.next ? num_vars : 0), c});
            break;
        default: {
            std::vector<uint32_t> kids;
            for (const auto& c : f.children()) kids.push_back(add(c, num_vars));
            nodes_[index].first = static_cast<uint32_t>(children_.size());
            nodes_[index].count = static_cast<uint32_t>(kids.size());
            children_.insert(children_.end(), kids.begin(), kids.end());
        }
    }
    return index;
}

bool CompiledFormula::eval_node(uint32_t i, const int32_t* slots) const {
    const Node& n = nodes_[i];
    const uint32_t* kids = children(n);
    switch (n.kind) {
        case Kind::Const: return n.constant != 0;
        case Kind::Atom: return slots[n.first] != 0;
        case Kind::Cmp: {
            int64_t s = n.constant;
            for (uint32_t k = 0; k < n.count; ++k) {
                const Term& t = terms_[n.first + k];
                s += int64_t{t.coeff} * slots[t.slot];
            }
            return compare_holds(s, n.op);
        }
        case Kind::Not: return !eval_node(kids[0], slots);
        case Kind::And:
            for (uint32_t k = 0; k < n.count; ++k)
                if (!eval_node(kids[k], slots)) return false;
            return true;
        case Kind::Or:
            for (uint32_t k = 0; k < n.count; ++k)
                if (eval_node(kids[k], slots)) return true;
            return false;
        case Kind::Implies: return !eval_node(kids[0], slots) || eval_node(kids[1], slots);
        case Kind::Iff: return eval_node(kids[0], slots) == eval_node(kids[1], slots);
        case Kind::Xor: return eval_node(kids[0], slots) != eval_node(kids[1], slots);
    }
    return false;
}

bool CompiledFormula::guard(uint32_t& slot, int64_t& value) const {
    if (nodes_.empty() || nodes_[0].kind != Kind::Implies) return false;
    const Node& g = nodes_[children_[nodes_[0].first]];
    if (g.kind != Kind::Cmp || g.op != CmpOp::Eq || g.count != 1 || terms_[g.first].coeff != 1) return false;
    slot = terms_[g.first].slot;
    value = -g.constant;
    return true;
}

uint8_t CompiledFormula::eval3_node(uint32_t i, const int32_t* slots, const std::vector<bool>& known) const {
    constexpr uint8_t F = 0, T = 1, U = 2;
    const Node& n = nodes_[i];
    const uint32_t* kids = children(n);
    auto neg = [](uint8_t v) { return v == U ? U : static_cast<uint8_t>(1 - v); };
    switch (n.kind) {
        case Kind::Const: return n.constant != 0 ? T : F;
        case Kind::Atom: return known[n.first] ? (slots[n.first] != 0 ? T : F) : U;
        case Kind::Cmp:
            for (uint32_t k = 0; k < n.count; ++k)
                if (!known[terms_[n.first + k].slot]) return U;
            return eval_node(i, slots) ? T : F;
        case Kind::Not: return neg(eval3_node(kids[0], slots, known));
        case Kind::And:
        case Kind::Or: {
            const uint8_t absorbing = n.kind == Kind::And ? F : T;
            uint8_t result = n.kind == Kind::And ? T : F;
            for (uint32_t k = 0; k < n.count; ++k) {
                const uint8_t v = eval3_node(kids[k], slots, known);
                if (v == absorbing) return absorbing;
                if (v == U) result = U;
            }
            return result;
        }
        case Kind::Implies: {
            const uint8_t a = eval3_node(kids[0], slots, known);
            if (a == F) return T;
            const uint8_t b = eval3_node(kids[1], slots, known);
            if (b == T) return T;
            return a == T ? b : U;
        }
        case Kind::Iff:
        case Kind::Xor: {
            const uint8_t a = eval3_node(kids[0], slots, known);
            const uint8_t b = eval3_node(kids[1], slots, known);
            if (a == U || b == U) return U;
            return ((a == b) == (n.kind == Kind::Iff)) ? T : F;
        }
    }
    return U;
}

namespace {

constexpr int64_t kMaxListed = 64;  // larger intervals are not listed value by value

int64_t floor_div(int64_t a, int64_t b) { return a / b - ((a % b != 0) && ((a < 0) != (b < 0)) ? 1 : 0); }
int64_t ceil_div(int64_t a, int64_t b) { return -floor_div(-a, b); }

// The values of [from, to] within the domain lo..hi, listed or as a complement.
std::optional<CompiledFormula::SlotValues> interval(int64_t from, int64_t to, int32_t lo, int32_t hi) {
    from = std::max<int64_t>(from, lo);
    to = std::min<int64_t>(to, hi);
    if (from > to) return CompiledFormula::SlotValues{ValueSet::none(), true};
    ValueSet s;
    if (to - from < kMaxListed) {
        for (int64_t v = from; v <= to; ++v) s.values.push_back(static_cast<int32_t>(v));
    } else if ((from - lo) + (hi - to) < kMaxListed) {
        s.complement = true;
        for (int64_t v = lo; v < from; ++v) s.values.push_back(static_cast<int32_t>(v));
        for (int64_t v = to + 1; v <= hi; ++v) s.values.push_back(static_cast<int32_t>(v));
    } else {
        return CompiledFormula::SlotValues{ValueSet::all(), false};
    }
    return CompiledFormula::SlotValues{std::move(s), true};
}

}  // namespace

std::optional<CompiledFormula::SlotValues> CompiledFormula::cmp_values(const Node& n, uint32_t target,
                                                                       const int32_t* slots, int32_t lo,
                                                                       int32_t hi) const {
    int64_t a = 0;  // a * target + k op 0
    int64_t k = n.constant;
    for (uint32_t t = 0; t < n.count; ++t) {
        const Term& term = terms_[n.first + t];
        if (term.slot == target)
            a += term.coeff;
        else
            k += int64_t{term.coeff} * slots[term.slot];
    }
    if (a == 0) return SlotValues{compare_holds(k, n.op) ? ValueSet::all() : ValueSet::none(), true};
    switch (n.op) {
        case CmpOp::Eq:
        case CmpOp::Ne: {
            const bool hit = (-k) % a == 0 && -k / a >= lo && -k / a <= hi;  // a value of the domain
            const ValueSet eq = hit ? ValueSet::only(static_cast<int32_t>(-k / a)) : ValueSet::none();
            return SlotValues{n.op == CmpOp::Eq ? eq : eq.negated(), true};
        }
        case CmpOp::Lt: k += 1; break;  // a x + k < 0  <=>  a x + k + 1 <= 0
        case CmpOp::Le: break;
        case CmpOp::Gt:
            a = -a;
            k = 1 - k;
            break;  // a x + k > 0  <=>  -a x - k + 1 <= 0
        case CmpOp::Ge:
            a = -a;
            k = -k;
            break;  // a x + k >= 0 <=>  -a x - k <= 0
    }
    // a x <= -k
    return a > 0 ? interval(std::numeric_limits<int32_t>::min(), floor_div(-k, a), lo, hi)
                 : interval(ceil_div(-k, a), std::numeric_limits<int32_t>::max(), lo, hi);
}

std::optional<CompiledFormula::SlotValues> CompiledFormula::values_node(uint32_t i, uint32_t target,
                                                                        const int32_t* slots, int32_t lo,
                                                                        int32_t hi) const {
    const Node& n = nodes_[i];
    const uint32_t* kids = children(n);
    auto truth = [](bool b) { return SlotValues{b ? ValueSet::all() : ValueSet::none(), true}; };
    auto child = [&](uint32_t k) { return values_node(kids[k], target, slots, lo, hi); };
    switch (n.kind) {
        case Kind::Const: return truth(n.constant != 0);
        case Kind::Atom:
            if (n.first != target) return truth(slots[n.first] != 0);
            return SlotValues{ValueSet::only(0).negated(), true};
        case Kind::Cmp: return cmp_values(n, target, slots, lo, hi);
        case Kind::Not: {
            auto c = child(0);
            if (!c || !c->exact) return std::nullopt;
            return SlotValues{c->set.negated(), true};
        }
        case Kind::And: {  // a child that says nothing only loses exactness
            SlotValues out{ValueSet::all(), true};
            for (uint32_t k = 0; k < n.count; ++k) {
                auto c = child(k);
                if (!c) {
                    out.exact = false;
                    continue;
                }
                out.set = out.set & c->set;
                out.exact = out.exact && c->exact;
            }
            return out;
        }
        case Kind::Or: {
            SlotValues out{ValueSet::none(), true};
            for (uint32_t k = 0; k < n.count; ++k) {
                auto c = child(k);
                if (!c) return std::nullopt;
                out.set = out.set | c->set;
                out.exact = out.exact && c->exact;
            }
            return out;
        }
        case Kind::Implies: {
            auto a = child(0);
            auto b = child(1);
            if (!a || !a->exact || !b) return std::nullopt;
            return SlotValues{a->set.negated() | b->set, b->exact};
        }
        case Kind::Iff:
        case Kind::Xor: {
            auto a = child(0);
            auto b = child(1);
            if (!a || !b || !a->exact || !b->exact) return std::nullopt;
            const ValueSet same = (a->set & b->set) | (a->set.negated() & b->set.negated());
            return SlotValues{n.kind == Kind::Iff ? same : same.negated(), true};
        }
    }
    return std::nullopt;
}

std::vector<uint32_t> next_slots(const std::vector<uint32_t>& vars, uint32_t num_vars) {
    std::vector<uint32_t> out;
    for (const uint32_t v : vars) out.push_back(num_vars + v);
    return out;
}

std::vector<CompiledFormula> compile_part(const Gr1Spec& spec, Part part) {
    std::vector<CompiledFormula> out;
    const auto n = static_cast<uint32_t>(spec.variables.size());
    for (const auto& c : spec.part(part)) out.emplace_back(c.formula, n);
    return out;
}

}  // namespace gr1x
