#include "spec/spectra/translator.h"

#include <stdexcept>

namespace gr1x::spectra {

uint32_t Type::elements() const {
    uint32_t n = 1;
    for (const uint32_t d : dims) n *= d;
    return n;
}

Value Value::boolean(Formula f) {
    Value v;
    v.kind = Kind::Bool;
    v.f = std::move(f);
    return v;
}

Value Value::integer(IntTerm t, std::shared_ptr<const std::vector<std::string>> labels) {
    Value v;
    v.kind = Kind::Int;
    v.t = std::move(t);
    v.labels = std::move(labels);
    return v;
}

Translator::Translator(const std::vector<Module>& modules, Gr1Spec& spec) : modules_(modules), spec_(spec) {
    globals_.module = &modules_.front();
}

void Translator::run() {
    collect_symbols();
    declare_variables();
    for (const Module& m : modules_)
        for (const MonitorDecl& d : m.monitors) add_monitor(d, m);
    for (const Module& m : modules_)
        for (const CounterDecl& d : m.counters) add_counter(d, m);
    for (const ConstraintDecl& c : modules_.front().constraints) add_constraint(c, modules_.front());
}

void Translator::declare(const std::string& name, Symbol s) {
    const auto [it, inserted] = symbols_.try_emplace(name, s);
    if (!inserted)
        throw SourceError(s.pos, "'" + name + "' is declared twice",
                          "the other declaration is at " + it->second.pos.to_string());
}

template <class Decl>
void Translator::declare_decl(const Module& m, const Decl& d, Symbol::Kind kind, const Decl* Symbol::*field) {
    Symbol s;
    s.kind = kind;
    s.module = &m;
    s.pos = d.pos;
    s.*field = &d;
    declare(d.name, s);
}

void Translator::declare_variable(const Module& m, const std::string& name, const SourcePos& pos, Player player,
                                  const Type& type) {
    Symbol s;
    s.kind = Symbol::Kind::Variable;
    s.module = &m;
    s.pos = pos;
    s.type = type;
    s.var = add_variables(name, player, s.type, pos);
    declare(name, s);
}

void Translator::collect_symbols() {
    for (const Module& m : modules_) {
        for (const TypeDecl& d : m.types) {
            // Spectra files sometimes repeat a type declaration word for word; an identical
            // repetition is accepted.
            const auto it = symbols_.find(d.name);
            if (it != symbols_.end() && it->second.kind == Symbol::Kind::Type &&
                it->second.type_decl->type.labels == d.type.labels && it->second.type_decl->type.kind == d.type.kind &&
                d.type.kind == TypeSpec::Kind::Enum && d.type.dimensions.empty())
                continue;
            declare_decl(m, d, Symbol::Kind::Type, &Symbol::type_decl);
        }
        for (const DefineDecl& d : m.defines) declare_decl(m, d, Symbol::Kind::Define, &Symbol::define);
        for (const PredicateDecl& d : m.predicates) declare_decl(m, d, Symbol::Kind::Predicate, &Symbol::predicate);
        for (const PatternDecl& d : m.patterns) declare_decl(m, d, Symbol::Kind::Pattern, &Symbol::pattern);
    }
    // Enumeration labels, wherever they are declared.
    const auto add_labels = [&](const TypeSpec& t) { labels_.insert(t.labels.begin(), t.labels.end()); };
    for (const Module& m : modules_) {
        for (const VarDecl& v : m.vars) add_labels(v.type);
        for (const TypeDecl& d : m.types) add_labels(d.type);
        for (const MonitorDecl& d : m.monitors) add_labels(d.type);
        for (const PatternDecl& d : m.patterns)
            for (const VarDecl& v : d.vars) add_labels(v.type);
        for (const PredicateDecl& d : m.predicates)
            for (const Param& p : d.params) add_labels(p.type);
    }
}

std::string Translator::fresh_name(const std::string& wanted) {
    std::string name = wanted;
    for (uint32_t k = 2; spec_.find_variable(name) || symbols_.count(name) > 0; ++k)
        name = wanted + "#" + std::to_string(k);
    return name;
}

uint32_t Translator::add_variables(const std::string& name, Player player, const Type& t, const SourcePos& at) {
    const uint32_t first = static_cast<uint32_t>(spec_.variables.size());
    const uint32_t n = t.elements();
    if (n == 0) throw SourceError(at, "the array '" + name + "' has no elements");
    for (uint32_t k = 0; k < n; ++k) {
        std::string element = name;
        uint32_t rest = k;
        uint32_t stride = n;
        for (const uint32_t d : t.dims) {
            stride /= d;
            element += "[" + std::to_string(rest / stride) + "]";
            rest %= stride;
        }
        Variable v;
        switch (t.kind) {
            case Type::Kind::Bool: v = Variable::boolean(element, player); break;
            case Type::Kind::Int: v = Variable::integer(element, player, t.lo, t.hi); break;
            case Type::Kind::Enum: v = Variable::enumeration(element, player, *t.labels); break;
        }
        v.declared_at = at;
        // An element's name (with its brackets) cannot be another declaration's: no search needed.
        if (t.dims.empty())
            spec_.add_variable(std::move(v));
        else
            spec_.variables.push_back(std::move(v));
    }
    return first;
}

void Translator::declare_variables() {
    for (const Module& m : modules_) {
        Scope scope;
        scope.module = &m;
        if (&m != &modules_.front() &&
            (!m.vars.empty() || !m.constraints.empty() || !m.monitors.empty() || !m.counters.empty())) {
            const SourcePos at = !m.vars.empty()          ? m.vars.front().pos
                                 : !m.constraints.empty() ? m.constraints.front().pos
                                 : !m.monitors.empty()    ? m.monitors.front().pos
                                                          : m.counters.front().pos;
            throw SourceError(at, "gr1x reads only patterns, predicates, defines and types from an imported file",
                              "move variables, monitors, counters and constraints into the main module");
        }
        for (const VarDecl& d : m.vars)
            declare_variable(m, d.name, d.pos, d.owner == Owner::Env ? Player::Env : Player::Sys,
                             resolve(d.type, scope));
        for (const MonitorDecl& d : m.monitors) declare_variable(m, d.name, d.pos, Player::Sys, resolve(d.type, scope));
        for (const CounterDecl& d : m.counters) {
            Type t;
            t.kind = Type::Kind::Int;
            t.lo = constant_int(d.range[0], scope);
            t.hi = constant_int(d.range[1], scope);
            if (t.lo > t.hi) throw SourceError(d.range[0].pos, "the counter's range is empty");
            declare_variable(m, d.name, d.pos, Player::Sys, t);
        }
    }
}

int32_t Translator::constant_int(const Expr& e, const Scope& scope) {
    const Value v = eval(e, scope, false);
    const auto c = v.kind == Value::Kind::Int && !v.labels ? v.t.constant_value() : std::nullopt;
    if (!c) throw SourceError(e.pos, "expected a constant integer");
    if (*c < INT32_MIN || *c > INT32_MAX)
        throw SourceError(e.pos, "the constant " + std::to_string(*c) + " is too large");
    return static_cast<int32_t>(*c);
}

Type Translator::resolve_named(const std::string& name, const SourcePos& at) {
    if (const auto it = resolved_types_.find(name); it != resolved_types_.end()) return it->second;
    const auto it = symbols_.find(name);
    if (it == symbols_.end() || it->second.kind != Symbol::Kind::Type) {
        std::vector<std::string> types;
        for (const auto& [n, s] : symbols_)
            if (s.kind == Symbol::Kind::Type) types.push_back(n);
        const std::string near = nearest_name(name, types);
        throw SourceError(at, "unknown type '" + name + "'", near.empty() ? "" : "did you mean '" + near + "'?");
    }
    if (!resolving_.insert(name).second) throw SourceError(at, "the type '" + name + "' is defined by itself");
    Scope scope;
    scope.module = it->second.module;
    Type t = resolve(it->second.type_decl->type, scope);
    resolving_.erase(name);
    resolved_types_[name] = t;
    return t;
}

Type Translator::resolve(const TypeSpec& spec, const Scope& scope) {
    Type t;
    switch (spec.kind) {
        case TypeSpec::Kind::Boolean: t.kind = Type::Kind::Bool; break;
        case TypeSpec::Kind::Int:
            t.kind = Type::Kind::Int;
            t.lo = constant_int(spec.range[0], scope);
            t.hi = constant_int(spec.range[1], scope);
            if (t.lo > t.hi)
                throw SourceError(spec.pos,
                                  "the range Int(" + std::to_string(t.lo) + ".." + std::to_string(t.hi) + ") is empty");
            break;
        case TypeSpec::Kind::Enum:
            t.kind = Type::Kind::Enum;
            t.lo = 0;
            t.hi = static_cast<int32_t>(spec.labels.size()) - 1;
            t.labels = std::make_shared<const std::vector<std::string>>(spec.labels);
            break;
        case TypeSpec::Kind::Named: t = resolve_named(spec.name, spec.pos); break;
    }
    std::vector<uint32_t> dims;
    for (const Expr& d : spec.dimensions) {
        const int32_t n = constant_int(d, scope);
        if (n <= 0) throw SourceError(d.pos, "an array's size must be positive");
        dims.push_back(static_cast<uint32_t>(n));
    }
    dims.insert(dims.end(), t.dims.begin(), t.dims.end());
    uint64_t elements = 1;
    for (const uint32_t d : dims)
        if ((elements *= d) > kMaxArrayElements)
            throw SourceError(spec.pos, "an array of more than " + std::to_string(kMaxArrayElements) +
                                            " elements is more than gr1x reads");
    t.dims = std::move(dims);
    return t;
}

}  // namespace gr1x::spectra
