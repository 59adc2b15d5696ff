// Expressions of a Spectra module as formulas and integer terms (part of Translator).
#include <algorithm>
#include <stdexcept>

#include "spec/spectra/translator.h"

namespace gr1x::spectra {

namespace {

std::string labels_text(const std::vector<std::string>& labels) {
    std::string s = "{";
    for (size_t k = 0; k < labels.size(); ++k) s += (k ? ", " : "") + labels[k];
    return s + "}";
}

std::string kind_name(const Value& v) {
    switch (v.kind) {
        case Value::Kind::Bool: return "a Boolean";
        case Value::Kind::Int: return v.labels ? "a value of " + labels_text(*v.labels) : "an integer";
        case Value::Kind::Label: return "the constant '" + v.label + "'";
        case Value::Kind::Array: return "an array";
    }
    return "?";
}

CmpOp flipped(CmpOp op) {
    switch (op) {
        case CmpOp::Lt: return CmpOp::Gt;
        case CmpOp::Le: return CmpOp::Ge;
        case CmpOp::Gt: return CmpOp::Lt;
        case CmpOp::Ge: return CmpOp::Le;
        default: return op;
    }
}

std::optional<int32_t> index_of(const std::vector<std::string>& labels, const std::string& label) {
    const auto it = std::find(labels.begin(), labels.end(), label);
    if (it == labels.end()) return std::nullopt;
    return static_cast<int32_t>(it - labels.begin());
}

const IntTerm& integer(const Value& v, const Expr& at) {
    if (v.kind != Value::Kind::Int || v.labels)
        throw SourceError(at.pos, "expected an integer expression, found " + kind_name(v));
    return v.t;
}

void flatten(const Value& v, std::vector<const Value*>& out) {
    if (v.kind != Value::Kind::Array) {
        out.push_back(&v);
        return;
    }
    for (const Value& e : v.elements) flatten(e, out);
}

}  // namespace

Translator::Deeper::Deeper(Translator& t, const Expr& e) : t_(t) {
    if (++t_.depth_ <= kMaxEvalDepth) return;
    for (const std::string* p : t_.expanding_)
        if (std::count_if(t_.expanding_.begin(), t_.expanding_.end(), [&](const std::string* q) { return *q == *p; }) >
            1)
            throw SourceError(e.pos, "the predicate '" + *p + "' calls itself");
    throw SourceError(e.pos, "the expression is nested too deeply once its predicates are expanded (more than " +
                                 std::to_string(kMaxEvalDepth) + " levels)");
}

Formula Translator::eval_bool(const Expr& e, const Scope& s, bool next) {
    const Value v = eval(e, s, next);
    if (v.kind != Value::Kind::Bool) throw SourceError(e.pos, "expected a Boolean expression, found " + kind_name(v));
    return v.f;
}

Value Translator::eval(const Expr& e, const Scope& s, bool next) {
    // Predicates are expanded where they are used: their bodies nest inside the use.
    const Deeper deeper(*this, e);
    switch (e.kind) {
        case ExprKind::Bool: return Value::boolean(Formula::constant(e.value != 0));
        case ExprKind::Int: return Value::integer(IntTerm::constant(e.value));
        case ExprKind::Name: return eval_name(e, s, next);
        case ExprKind::Index: return eval_index(e, s, next);
        case ExprKind::Call: return eval_call(e, s, next);
        case ExprKind::Next:
            if (next) throw SourceError(e.pos, "'next' inside 'next'", "a formula can only look one step ahead");
            return eval(e.args[0], s, true);
        case ExprKind::Past: return eval_past(e, s, next);
        case ExprKind::Not: return Value::boolean(!eval_bool(e.args[0], s, next));
        case ExprKind::And:
        case ExprKind::Or: {
            std::vector<Formula> fs;
            for (const Expr& a : e.args) fs.push_back(eval_bool(a, s, next));
            return Value::boolean(e.kind == ExprKind::And ? Formula::conj(std::move(fs))
                                                          : Formula::disj(std::move(fs)));
        }
        case ExprKind::Xor:
            return Value::boolean(Formula::exclusive_or(eval_bool(e.args[0], s, next), eval_bool(e.args[1], s, next)));
        case ExprKind::Implies:
            return Value::boolean(Formula::implies(eval_bool(e.args[0], s, next), eval_bool(e.args[1], s, next)));
        case ExprKind::Iff:
            return Value::boolean(Formula::iff(eval_bool(e.args[0], s, next), eval_bool(e.args[1], s, next)));
        case ExprKind::Compare:
            return Value::boolean(compare(eval(e.args[0], s, next), e.cmp, eval(e.args[1], s, next), e.pos));
        case ExprKind::Neg:
        case ExprKind::Add:
        case ExprKind::Sub:
        case ExprKind::Mul:
        case ExprKind::Div:
        case ExprKind::Mod: return eval_arithmetic(e, s, next);
        case ExprKind::In: {
            const Value lhs = eval(e.args[0], s, next);
            std::vector<Formula> any;
            for (size_t k = 1; k < e.args.size(); ++k) {
                const Expr& a = e.args[k];
                if (a.kind == ExprKind::Sub && a.args[0].kind == ExprKind::Int && a.args[1].kind == ExprKind::Int) {
                    any.push_back(compare(lhs, CmpOp::Ge, Value::integer(IntTerm::constant(a.args[0].value)), a.pos) &
                                  compare(lhs, CmpOp::Le, Value::integer(IntTerm::constant(a.args[1].value)), a.pos));
                } else {
                    any.push_back(compare(lhs, CmpOp::Eq, eval(a, s, next), a.pos));
                }
            }
            Formula f = Formula::disj(std::move(any));
            return Value::boolean(e.value != 0 ? !f : f);
        }
        case ExprKind::Quantifier: return eval_quantifier(e, s, next);
        case ExprKind::ArrayFunction: return eval_array_function(e, s, next);
    }
    throw std::logic_error("spectra: unknown expression kind");
}

Value Translator::variable_value(uint32_t first, const Type& t, bool next) const {
    if (t.dims.empty()) {
        const VarRef r{first, next};
        if (t.kind == Type::Kind::Bool) return Value::boolean(Formula::atom(r));
        return Value::integer(IntTerm::variable(r), t.kind == Type::Kind::Enum ? t.labels : nullptr);
    }
    Type inner = t;
    inner.dims.erase(inner.dims.begin());
    const uint32_t stride = inner.elements();
    Value v;
    v.kind = Value::Kind::Array;
    for (uint32_t k = 0; k < t.dims.front(); ++k) v.elements.push_back(variable_value(first + k * stride, inner, next));
    return v;
}

Value Translator::eval_name(const Expr& e, const Scope& s, bool next) {
    for (const Scope* sc = &s; sc != nullptr; sc = sc->parent) {
        const auto it = sc->names.find(e.name);
        if (it == sc->names.end()) continue;
        const Binding& b = it->second;
        switch (b.kind) {
            case Binding::Kind::Argument: return eval(*b.expr, *b.scope, next);
            case Binding::Kind::Constant: return b.value;
            case Binding::Kind::Variable: return variable_value(b.var, b.type, next);
        }
    }
    const auto it = symbols_.find(e.name);
    if (it != symbols_.end()) {
        const Symbol& sym = it->second;
        switch (sym.kind) {
            case Symbol::Kind::Variable: return variable_value(sym.var, sym.type, next);
            case Symbol::Kind::Define: {
                const auto key = std::make_pair(sym.define, next);
                if (const auto c = define_cache_.find(key); c != define_cache_.end()) return c->second;
                if (!defines_in_progress_.insert(sym.define).second)
                    throw SourceError(e.pos, "the define '" + e.name + "' refers to itself");
                Scope gs;
                gs.module = sym.module;
                Value v;
                if (sym.define->dimensions.empty()) {
                    v = eval(sym.define->elements.front(), gs, next);
                } else {
                    std::vector<uint32_t> dims;
                    for (const Expr& d : sym.define->dimensions) {
                        const int32_t n = constant_int(d, gs);
                        if (n <= 0) throw SourceError(d.pos, "an array's size must be positive");
                        dims.push_back(static_cast<uint32_t>(n));
                    }
                    uint32_t total = 1;
                    for (const uint32_t d : dims) total *= d;
                    if (total != sym.define->elements.size())
                        throw SourceError(sym.define->pos, "the define array '" + e.name + "' has " +
                                                               std::to_string(sym.define->elements.size()) +
                                                               " elements, its size says " + std::to_string(total));
                    std::vector<Value> flat;
                    for (const Expr& x : sym.define->elements) flat.push_back(eval(x, gs, next));
                    for (size_t d = dims.size(); d-- > 0;) {
                        std::vector<Value> grouped;
                        for (size_t k = 0; k < flat.size(); k += dims[d]) {
                            Value a;
                            a.kind = Value::Kind::Array;
                            a.elements.assign(flat.begin() + static_cast<std::ptrdiff_t>(k),
                                              flat.begin() + static_cast<std::ptrdiff_t>(k + dims[d]));
                            grouped.push_back(std::move(a));
                        }
                        flat = std::move(grouped);
                    }
                    v = std::move(flat.front());
                }
                defines_in_progress_.erase(sym.define);
                define_cache_[key] = v;
                return v;
            }
            case Symbol::Kind::Predicate:
                throw SourceError(e.pos, "the predicate '" + e.name + "' is used without its arguments",
                                  "write " + e.name + "(...)");
            case Symbol::Kind::Pattern:
                throw SourceError(e.pos, "the pattern '" + e.name + "' can only be a whole asm or gar");
            case Symbol::Kind::Type: throw SourceError(e.pos, "'" + e.name + "' is a type, not a value");
        }
    }
    if (labels_.count(e.name) > 0) {
        Value v;
        v.kind = Value::Kind::Label;
        v.label = e.name;
        return v;
    }
    std::vector<std::string> names(labels_.begin(), labels_.end());
    for (const auto& [n, sym] : symbols_) names.push_back(n);
    for (const Scope* sc = &s; sc != nullptr; sc = sc->parent)
        for (const auto& [n, b] : sc->names) names.push_back(n);
    const std::string near = nearest_name(e.name, names);
    throw SourceError(e.pos, "unknown name '" + e.name + "'", near.empty() ? "" : "did you mean '" + near + "'?");
}

Scope arguments_scope(const Module* module, const std::vector<Param>& params, const std::vector<Expr>& args,
                      const Scope& caller) {
    Scope out;
    out.module = module;
    for (size_t k = 0; k < params.size(); ++k) {
        Binding b;
        b.kind = Binding::Kind::Argument;
        b.expr = &args[k];
        b.scope = &caller;
        out.names[params[k].name] = b;
    }
    return out;
}

Value Translator::eval_call(const Expr& e, const Scope& s, bool next) {
    const auto it = symbols_.find(e.name);
    if (it == symbols_.end() ||
        (it->second.kind != Symbol::Kind::Predicate && it->second.kind != Symbol::Kind::Pattern)) {
        std::vector<std::string> names;
        for (const auto& [n, sym] : symbols_)
            if (sym.kind == Symbol::Kind::Predicate || sym.kind == Symbol::Kind::Pattern) names.push_back(n);
        const std::string near = nearest_name(e.name, names);
        throw SourceError(e.pos, "unknown predicate '" + e.name + "'",
                          near.empty() ? "" : "did you mean '" + near + "'?");
    }
    if (it->second.kind == Symbol::Kind::Pattern)
        throw SourceError(e.pos, "the pattern '" + e.name + "' can only be a whole asm or gar",
                          "Spectra instantiates a pattern once per asm/gar that is exactly the pattern's use");
    const PredicateDecl& p = *it->second.predicate;
    if (e.args.size() != p.params.size())
        throw SourceError(e.pos, "the predicate '" + e.name + "' takes " + std::to_string(p.params.size()) +
                                     " argument" + (p.params.size() == 1 ? "" : "s") + ", found " +
                                     std::to_string(e.args.size()));
    const Scope ps = arguments_scope(it->second.module, p.params, e.args, s);
    expanding_.push_back(&p.name);
    Value v = eval(p.body, ps, next);
    expanding_.pop_back();
    return v;
}

Value Translator::eval_index(const Expr& e, const Scope& s, bool next) {
    const Value base = eval(e.args[0], s, next);
    if (base.kind != Value::Kind::Array)
        throw SourceError(e.pos, "only an array can be indexed, found " + kind_name(base));
    const Value idx = eval(e.args[1], s, next);
    const IntTerm& i = integer(idx, e.args[1]);
    const auto n = static_cast<int64_t>(base.elements.size());
    if (const auto c = i.constant_value()) {
        if (*c < 0 || *c >= n)
            throw SourceError(e.args[1].pos, "the index " + std::to_string(*c) + " is outside the array (0.." +
                                                 std::to_string(n - 1) + ")");
        return base.elements[static_cast<size_t>(*c)];
    }
    // A variable index: a case split over its values (values outside the array select nothing).
    IntTerm cases;
    try {
        cases = i.expanded(spec_.variables);
    } catch (const std::length_error&) {
        throw SourceError(e.args[1].pos, "this index has too many values to expand");
    }
    const Value& first = base.elements.front();
    if (first.kind == Value::Kind::Bool) {
        std::vector<Formula> any;
        for (const IntCase& c : cases.cases())
            if (c.sum.constant >= 0 && c.sum.constant < n)
                any.push_back(c.guard & base.elements[static_cast<size_t>(c.sum.constant)].f);
        return Value::boolean(Formula::disj(std::move(any)));
    }
    if (first.kind != Value::Kind::Int)
        throw SourceError(e.pos, "a variable index is supported into arrays of Booleans and integers only");
    std::vector<IntCase> out;
    for (const IntCase& c : cases.cases()) {
        if (c.sum.constant < 0 || c.sum.constant >= n) continue;
        for (const IntCase& x : base.elements[static_cast<size_t>(c.sum.constant)].t.cases()) {
            Formula g = c.guard & x.guard;
            if (!g.is_false()) out.push_back(IntCase{std::move(g), x.sum});
        }
    }
    return Value::integer(IntTerm::of_cases(std::move(out)), first.labels);
}

uint32_t Translator::past_variable(const std::string& op, const std::vector<Formula>& now,
                                   const std::vector<Formula>& primed, const SourcePos& at) {
    for (const Past& p : past_)
        if (p.op == op && p.args == now) return p.var;
    std::string text = to_string(now[0], spec_.variables);
    if (now.size() == 2) text += " " + op + " " + to_string(now[1], spec_.variables);
    const std::string wanted =
        text.size() <= 48 ? (now.size() == 2 ? "(" + text + ")" : op + "(" + text + ")") : op + "_aux";
    Variable v = Variable::boolean(fresh_name(wanted), Player::Sys);
    v.declared_at = at;
    const uint32_t var = spec_.add_variable(std::move(v));
    past_.push_back(Past{op, now, var});
    const Formula a = Formula::atom({var, false});
    const Formula a1 = Formula::atom({var, true});
    Formula ini;
    Formula trans;
    if (op == "PREV") {
        ini = !a;
        trans = Formula::iff(a1, now[0]);
    } else if (op == "ONCE") {
        ini = Formula::iff(a, now[0]);
        trans = Formula::iff(a1, a | primed[0]);
    } else if (op == "HISTORICALLY") {
        ini = Formula::iff(a, now[0]);
        trans = Formula::iff(a1, a & primed[0]);
    } else {  // SINCE, TRIGGERED: args[0] S args[1]
        ini = Formula::iff(a, op == "SINCE" ? now[1] : now[0] | now[1]);
        trans = Formula::iff(a1, primed[1] | (a & primed[0]));
    }
    Provenance p = context_;
    p.origin = Origin::Generated;
    p.pos = at;
    p.index = 0;
    p.via = op + " (auxiliary variable " + spec_.variables[var].name + ")";
    add(Part::SysInit, ini, p);
    add(Part::SysTrans, trans, p);
    return var;
}

Value Translator::eval_past(const Expr& e, const Scope& s, bool next) {
    std::vector<Formula> now;
    std::vector<Formula> primed;
    for (const Expr& a : e.args) {
        Formula f = eval_bool(a, s, false);
        // PREV(p) is defined by next(aux) <-> p, so p may read next values (PREV(next(x)) is x);
        // the other operators prime their arguments.
        if (e.name != "PREV") {
            if (f.has_next()) throw SourceError(a.pos, "'next' inside " + e.name, "only PREV may contain next(...)");
            primed.push_back(f.primed());
        }
        now.push_back(std::move(f));
    }
    const uint32_t var = past_variable(e.name, now, primed, e.pos);
    return Value::boolean(Formula::atom({var, next}));
}

std::vector<Value> Translator::domain_values(const Type& t) const {
    std::vector<Value> out;
    switch (t.kind) {
        case Type::Kind::Bool:
            out.push_back(Value::boolean(Formula::constant(false)));
            out.push_back(Value::boolean(Formula::constant(true)));
            break;
        case Type::Kind::Int:
            for (int64_t k = t.lo; k <= t.hi; ++k) out.push_back(Value::integer(IntTerm::constant(k)));
            break;
        case Type::Kind::Enum:
            for (const std::string& l : *t.labels) {
                Value v;
                v.kind = Value::Kind::Label;
                v.label = l;
                out.push_back(std::move(v));
            }
            break;
    }
    return out;
}

Value Translator::eval_quantifier(const Expr& e, const Scope& s, bool next) {
    const Type t = resolve(*e.type, s);
    if (!t.dims.empty()) throw SourceError(e.type->pos, "a quantifier ranges over a scalar type, not an array");
    Scope qs;
    qs.module = s.module;
    qs.parent = &s;
    std::vector<Formula> fs;
    for (Value v : domain_values(t)) {
        Binding b;
        b.kind = Binding::Kind::Constant;
        b.value = std::move(v);
        qs.names[e.name] = std::move(b);
        fs.push_back(eval_bool(e.args[0], qs, next));
    }
    return Value::boolean(e.value != 0 ? Formula::conj(std::move(fs)) : Formula::disj(std::move(fs)));
}

Value Translator::eval_arithmetic(const Expr& e, const Scope& s, bool next) {
    try {
        const IntTerm a = integer(eval(e.args[0], s, next), e.args[0]);
        if (e.kind == ExprKind::Neg) return Value::integer(a.negated());
        const IntTerm b = integer(eval(e.args[1], s, next), e.args[1]);
        switch (e.kind) {
            case ExprKind::Add: return Value::integer(a + b);
            case ExprKind::Sub: return Value::integer(a - b);
            case ExprKind::Mul: return Value::integer(IntTerm::multiply(a, b, spec_.variables));
            case ExprKind::Div: return Value::integer(IntTerm::divide(a, b, spec_.variables));
            default: return Value::integer(IntTerm::modulo(a, b, spec_.variables));
        }
    } catch (const std::length_error&) {
        throw SourceError(e.pos, "this arithmetic expression has too many cases to expand over its variables' domains");
    } catch (const std::domain_error&) {
        throw SourceError(e.pos, "this division or modulo can divide by zero");
    }
}

Value Translator::eval_array_function(const Expr& e, const Scope& s, bool next) {
    const Value base = eval(e.args[0], s, next);
    if (base.kind != Value::Kind::Array)
        throw SourceError(e.pos, "." + e.name + " applies to an array, found " + kind_name(base));
    std::vector<const Value*> xs;
    flatten(base, xs);
    if (e.name == "all" || e.name == "any") {
        std::vector<Formula> fs;
        for (const Value* x : xs) {
            if (x->kind != Value::Kind::Bool) throw SourceError(e.pos, "." + e.name + " needs an array of Booleans");
            fs.push_back(x->f);
        }
        return Value::boolean(e.name == "all" ? Formula::conj(std::move(fs)) : Formula::disj(std::move(fs)));
    }
    if (e.name != "sum" && e.name != "prod")
        throw SourceError(e.pos, "Spectra's ." + e.name + " is not supported by gr1x",
                          "gr1x reads .all, .any, .sum and .prod of arrays");
    try {
        IntTerm acc = IntTerm::constant(e.name == "sum" ? 0 : 1);
        for (const Value* x : xs) {
            if (x->kind != Value::Kind::Int || x->labels)
                throw SourceError(e.pos, "." + e.name + " needs an array of integers");
            acc = e.name == "sum" ? acc + x->t : IntTerm::multiply(acc, x->t, spec_.variables);
        }
        return Value::integer(std::move(acc));
    } catch (const std::length_error&) {
        throw SourceError(e.pos, "this ." + e.name + " has too many cases to expand");
    }
}

Formula Translator::compare(const Value& x, CmpOp op, const Value& y, const SourcePos& at) {
    const bool ordered = op != CmpOp::Eq && op != CmpOp::Ne;
    if (x.kind == Value::Kind::Array || y.kind == Value::Kind::Array)
        throw SourceError(at, "arrays cannot be compared", "compare their elements");
    if (x.kind == Value::Kind::Bool || y.kind == Value::Kind::Bool) {
        if (x.kind != y.kind) throw SourceError(at, "cannot compare " + kind_name(x) + " with " + kind_name(y));
        if (ordered) throw SourceError(at, "Booleans are compared with = and != only");
        return op == CmpOp::Eq ? Formula::iff(x.f, y.f) : Formula::exclusive_or(x.f, y.f);
    }
    if (x.kind == Value::Kind::Label && y.kind == Value::Kind::Label) {
        if (ordered) throw SourceError(at, "two constants cannot be ordered");
        return Formula::constant((x.label == y.label) == (op == CmpOp::Eq));
    }
    const bool swap = x.kind == Value::Kind::Label;
    const Value& a = swap ? y : x;
    const Value& b = swap ? x : y;
    if (swap) op = flipped(op);
    if (b.kind == Value::Kind::Label) {
        if (!a.labels) throw SourceError(at, "cannot compare " + kind_name(a) + " with the constant '" + b.label + "'");
        const auto k = index_of(*a.labels, b.label);
        if (!k) throw SourceError(at, "'" + b.label + "' is not a value of " + labels_text(*a.labels));
        return IntTerm::compare(a.t, op, IntTerm::constant(*k));
    }
    if (a.labels && b.labels) {
        if (*a.labels == *b.labels) return IntTerm::compare(a.t, op, b.t);
        if (ordered) throw SourceError(at, "values of two different enumerations cannot be ordered");
        std::vector<Formula> same;
        for (int32_t k = 0; k < static_cast<int32_t>(a.labels->size()); ++k)
            if (const auto j = index_of(*b.labels, (*a.labels)[static_cast<size_t>(k)]))
                same.push_back(IntTerm::compare(a.t, CmpOp::Eq, IntTerm::constant(k)) &
                               IntTerm::compare(b.t, CmpOp::Eq, IntTerm::constant(*j)));
        Formula f = Formula::disj(std::move(same));
        return op == CmpOp::Eq ? f : !f;
    }
    if (a.labels || b.labels) {
        // An enumeration of numbers, {0, 1, 2}, compared with a number.
        const Value& en = a.labels ? a : b;
        const Value& num = a.labels ? b : a;
        const auto c = num.t.constant_value();
        const auto k = c ? index_of(*en.labels, std::to_string(*c)) : std::nullopt;
        if (!k) throw SourceError(at, "cannot compare " + kind_name(en) + " with an integer");
        return a.labels ? IntTerm::compare(a.t, op, IntTerm::constant(*k))
                        : IntTerm::compare(IntTerm::constant(*k), op, b.t);
    }
    return IntTerm::compare(a.t, op, b.t);
}

}  // namespace gr1x::spectra
