#include "spec/formula.h"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace gr1x {

struct Formula::Node {
    Kind kind = Kind::Const;
    bool value = true;
    VarRef var;
    CmpOp op = CmpOp::Eq;
    LinearSum sum;
    std::vector<Formula> children;
};

namespace {
std::shared_ptr<const Formula::Node> make_node(Formula::Node n) {
    return std::make_shared<const Formula::Node>(std::move(n));
}

LinearSum normalised(LinearSum s) {
    std::map<VarRef, int64_t> acc;
    for (const auto& [ref, c] : s.terms) acc[ref] += c;
    s.terms.clear();
    for (const auto& [ref, c] : acc)
        if (c != 0) s.terms.emplace_back(ref, static_cast<int32_t>(c));
    return s;
}
}  // namespace

LinearSum operator+(LinearSum a, const LinearSum& b) {
    a.terms.insert(a.terms.end(), b.terms.begin(), b.terms.end());
    a.constant += b.constant;
    return normalised(std::move(a));
}

LinearSum operator-(LinearSum a, const LinearSum& b) {
    for (const auto& [ref, c] : b.terms) a.terms.emplace_back(ref, -c);
    a.constant -= b.constant;
    return normalised(std::move(a));
}

Formula::Formula() : node_(make_node(Node{})) {}

Formula Formula::constant(bool value) {
    static const Formula t(make_node(Node{Kind::Const, true, {}, CmpOp::Eq, {}, {}}));
    static const Formula f(make_node(Node{Kind::Const, false, {}, CmpOp::Eq, {}, {}}));
    return value ? t : f;
}

Formula Formula::atom(VarRef v) { return Formula(make_node(Node{Kind::Atom, true, v, CmpOp::Eq, {}, {}})); }

Formula Formula::compare(const LinearSum& lhs, CmpOp op, const LinearSum& rhs) {
    LinearSum d = lhs - rhs;
    if (d.terms.empty()) return constant(compare_holds(d.constant, op));
    return Formula(make_node(Node{Kind::Cmp, true, {}, op, std::move(d), {}}));
}

Formula Formula::equals(VarRef v, int32_t value) { return compare(LinearSum::of(v), CmpOp::Eq, LinearSum::of(value)); }

Formula Formula::negate(Formula f) {
    if (f.kind() == Kind::Const) return constant(!f.value());
    if (f.kind() == Kind::Not) return f.children()[0];
    return Formula(make_node(Node{Kind::Not, true, {}, CmpOp::Eq, {}, {std::move(f)}}));
}

// Flattens nested operators of the same kind, drops the neutral element, and
// returns the absorbing constant when it occurs.
Formula Formula::junction(Kind kind, std::vector<Formula> fs) {
    const bool neutral = kind == Kind::And;
    std::vector<Formula> out;
    for (auto& f : fs) {
        if (f.kind() == Kind::Const) {
            if (f.value() == neutral) continue;
            return constant(!neutral);
        }
        if (f.kind() == kind) {
            for (const auto& c : f.children()) out.push_back(c);
        } else {
            out.push_back(std::move(f));
        }
    }
    if (out.empty()) return constant(neutral);
    if (out.size() == 1) return out[0];
    return junction_node(kind, std::move(out));
}

Formula Formula::conj(std::vector<Formula> fs) { return junction(Kind::And, std::move(fs)); }
Formula Formula::disj(std::vector<Formula> fs) { return junction(Kind::Or, std::move(fs)); }

Formula Formula::junction_node(Kind kind, std::vector<Formula> children) {
    return Formula(make_node(Node{kind, true, {}, CmpOp::Eq, {}, std::move(children)}));
}

Formula Formula::implies(Formula a, Formula b) {
    if (a.kind() == Kind::Const) return a.value() ? b : constant(true);
    if (b.kind() == Kind::Const) return b.value() ? constant(true) : negate(std::move(a));
    return junction_node(Kind::Implies, {std::move(a), std::move(b)});
}

Formula Formula::iff(Formula a, Formula b) {
    if (a.kind() == Kind::Const) return a.value() ? b : negate(std::move(b));
    if (b.kind() == Kind::Const) return b.value() ? a : negate(std::move(a));
    return junction_node(Kind::Iff, {std::move(a), std::move(b)});
}

Formula Formula::exclusive_or(Formula a, Formula b) {
    if (a.kind() == Kind::Const) return a.value() ? negate(std::move(b)) : b;
    if (b.kind() == Kind::Const) return b.value() ? negate(std::move(a)) : a;
    return junction_node(Kind::Xor, {std::move(a), std::move(b)});
}

Kind Formula::kind() const { return node_->kind; }
bool Formula::is_true() const { return node_->kind == Kind::Const && node_->value; }
bool Formula::is_false() const { return node_->kind == Kind::Const && !node_->value; }
bool Formula::value() const { return node_->value; }
VarRef Formula::var() const { return node_->var; }
const LinearSum& Formula::sum() const { return node_->sum; }
CmpOp Formula::cmp_op() const { return node_->op; }
std::span<const Formula> Formula::children() const { return node_->children; }

Formula Formula::map_refs(const std::function<VarRef(VarRef)>& f) const {
    switch (kind()) {
        case Kind::Const: return *this;
        case Kind::Atom: return atom(f(var()));
        case Kind::Cmp: {
            LinearSum s;
            s.constant = sum().constant;
            for (const auto& [ref, c] : sum().terms) s.terms.emplace_back(f(ref), c);
            return Formula(make_node(Node{Kind::Cmp, true, {}, cmp_op(), normalised(std::move(s)), {}}));
        }
        default: {
            std::vector<Formula> cs;
            for (const auto& c : children()) cs.push_back(c.map_refs(f));
            return Formula(make_node(Node{kind(), true, {}, CmpOp::Eq, {}, std::move(cs)}));
        }
    }
}

Formula Formula::primed() const {
    return map_refs([](VarRef r) {
        if (r.next) throw std::logic_error("next applied to a primed variable");
        return VarRef{r.var, true};
    });
}

bool Formula::has_next() const {
    for (const auto& r : support())
        if (r.next) return true;
    return false;
}

namespace {
void collect(const Formula& f, std::vector<VarRef>& out) {
    switch (f.kind()) {
        case Kind::Const: return;
        case Kind::Atom: out.push_back(f.var()); return;
        case Kind::Cmp:
            for (const auto& [ref, c] : f.sum().terms) out.push_back(ref);
            return;
        default:
            for (const auto& c : f.children()) collect(c, out);
    }
}
}  // namespace

std::vector<VarRef> Formula::support() const {
    std::vector<VarRef> out;
    collect(*this, out);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

bool operator==(const Formula& a, const Formula& b) {
    if (a.node_ == b.node_) return true;
    if (a.kind() != b.kind()) return false;
    switch (a.kind()) {
        case Kind::Const: return a.value() == b.value();
        case Kind::Atom: return a.var() == b.var();
        case Kind::Cmp: return a.cmp_op() == b.cmp_op() && a.sum() == b.sum();
        default: {
            const auto ca = a.children();
            const auto cb = b.children();
            return std::equal(ca.begin(), ca.end(), cb.begin(), cb.end());
        }
    }
}

void split_conjuncts(const Formula& f, std::vector<Formula>& out) {
    const auto kids = f.children();
    if (f.kind() == Kind::And) {
        for (const auto& k : kids) split_conjuncts(k, out);
    } else if (f.kind() == Kind::Implies && kids[1].kind() == Kind::And) {
        for (const auto& k : kids[1].children()) split_conjuncts(Formula::implies(kids[0], k), out);
    } else if (f.kind() == Kind::Not && kids[0].kind() == Kind::Or) {
        for (const auto& k : kids[0].children()) split_conjuncts(Formula::negate(k), out);
    } else {
        out.push_back(f);
    }
}

Formula partially_evaluate(const Formula& f, const std::function<std::optional<int32_t>(VarRef)>& known) {
    auto kids = [&] {
        std::vector<Formula> cs;
        for (const auto& c : f.children()) cs.push_back(partially_evaluate(c, known));
        return cs;
    };
    switch (f.kind()) {
        case Kind::Const: return f;
        case Kind::Atom: {
            const auto v = known(f.var());
            return v ? Formula::constant(*v != 0) : f;
        }
        case Kind::Cmp: {
            LinearSum s;
            s.constant = f.sum().constant;
            for (const auto& [ref, c] : f.sum().terms) {
                if (const auto v = known(ref))
                    s.constant += int64_t{c} * *v;
                else
                    s.terms.emplace_back(ref, c);
            }
            return Formula::compare(s, f.cmp_op(), LinearSum::of(int64_t{0}));
        }
        case Kind::Not: return Formula::negate(partially_evaluate(f.children()[0], known));
        case Kind::And: return Formula::conj(kids());
        case Kind::Or: return Formula::disj(kids());
        case Kind::Implies: {
            auto cs = kids();
            return Formula::implies(std::move(cs[0]), std::move(cs[1]));
        }
        case Kind::Iff: {
            auto cs = kids();
            return Formula::iff(std::move(cs[0]), std::move(cs[1]));
        }
        case Kind::Xor: {
            auto cs = kids();
            return Formula::exclusive_or(std::move(cs[0]), std::move(cs[1]));
        }
    }
    return f;
}

Formula operator!(Formula f) { return Formula::negate(std::move(f)); }
Formula operator&(Formula a, Formula b) { return Formula::conj({std::move(a), std::move(b)}); }
Formula operator|(Formula a, Formula b) { return Formula::disj({std::move(a), std::move(b)}); }

bool holds(const Formula& f, const std::vector<int32_t>& cur, const std::vector<int32_t>& next) {
    return evaluate(f, [&](VarRef r) { return r.next ? next[r.var] : cur[r.var]; });
}

}  // namespace gr1x
