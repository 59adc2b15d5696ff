// Assumptions, guarantees, pattern instances, monitors and counters as conjuncts (part of Translator).
#include "spec/spectra/translator.h"

namespace gr1x::spectra {

void Translator::add(Part part, Formula f, Provenance p) {
    p.part = part;
    spec_.part(part).push_back(Conjunct{std::move(f), std::move(p)});
}

// `alw p` is Spectra's state invariant: initially p and always next(p), unless p reads next
// values (then it is G p), or it is an assumption about system variables (kept as G p, as
// Spectra's StateInvTranslator keeps it).
void Translator::add_clause(Temporal t, Formula f, Part ini, Part trans, Part goals, Provenance p, bool assumption) {
    switch (t) {
        case Temporal::Ini: add(ini, std::move(f), std::move(p)); return;
        case Temporal::Safety: add(trans, std::move(f), std::move(p)); return;
        case Temporal::Justice: add(goals, std::move(f), std::move(p)); return;
        case Temporal::StateInvariant: {
            bool mentions_sys = false;
            for (const VarRef r : f.support())
                mentions_sys = mentions_sys || spec_.variables[r.var].player == Player::Sys;
            if (f.has_next() || (assumption && mentions_sys)) {
                add(trans, std::move(f), std::move(p));
                return;
            }
            add(ini, f, p);
            ++p.index;
            add(trans, f.primed(), std::move(p));
            return;
        }
    }
}

void Translator::add_constraint(const ConstraintDecl& c, const Module& m) {
    Scope scope;
    scope.module = &m;
    if (c.params.empty()) {
        add_instance(c, m, scope, "");
        return;
    }
    // gar name{Int(0..2) i, boolean b}: one constraint per combination of values, as Spectra does.
    std::vector<std::vector<Value>> domains;
    for (const Param& p : c.params) {
        const Type t = resolve(p.type, scope);
        if (!t.dims.empty()) throw SourceError(p.pos, "a constraint's parameter ranges over a scalar type");
        domains.push_back(domain_values(t));
    }
    std::vector<size_t> at(domains.size(), 0);
    while (true) {
        Scope inst = scope;
        std::string suffix = " {";
        for (size_t k = 0; k < domains.size(); ++k) {
            Binding b;
            b.kind = Binding::Kind::Constant;
            b.value = domains[k][at[k]];
            const Value& v = b.value;
            const std::string shown = v.kind == Value::Kind::Label  ? v.label
                                      : v.kind == Value::Kind::Bool ? (v.f.is_true() ? "true" : "false")
                                                                    : std::to_string(*v.t.constant_value());
            suffix += (k ? ", " : "") + c.params[k].name + " = " + shown;
            inst.names[c.params[k].name] = std::move(b);
        }
        add_instance(c, m, inst, suffix + "}");
        size_t k = 0;
        while (k < at.size() && ++at[k] == domains[k].size()) at[k++] = 0;
        if (k == at.size()) return;
    }
}

void Translator::add_instance(const ConstraintDecl& c, const Module& m, const Scope& scope, const std::string& suffix) {
    Provenance p;
    p.origin = Origin::User;
    p.pos = c.pos;
    p.sentence = m.text(c.clause.first_token, c.clause.end_token) + suffix;
    p.name = c.name.empty() ? "" : c.name + suffix;
    context_ = p;
    const Expr& body = c.clause.body;
    if (body.kind == ExprKind::Call) {
        const auto it = symbols_.find(body.name);
        if (it != symbols_.end() && it->second.kind == Symbol::Kind::Pattern) {
            add_pattern_instance(c, scope, it->second, p);
            return;
        }
    }
    const bool a = c.assumption;
    add_clause(c.clause.temporal, eval_bool(body, scope, false), a ? Part::EnvInit : Part::SysInit,
               a ? Part::EnvTrans : Part::SysTrans, a ? Part::EnvGoals : Part::SysGoals, std::move(p), a);
}

// Spectra's PatternConstraintTranslator: the pattern's variables are fresh system variables,
// its initial and safety clauses join the system (AUX) side, its justice the side that uses it.
void Translator::add_pattern_instance(const ConstraintDecl& c, const Scope& scope, const Symbol& pattern,
                                      const Provenance& use) {
    const PatternDecl& pd = *pattern.pattern;
    const Expr& call = c.clause.body;
    if (call.args.size() != pd.params.size())
        throw SourceError(call.pos, "the pattern '" + pd.name + "' takes " + std::to_string(pd.params.size()) +
                                        " argument" + (pd.params.size() == 1 ? "" : "s") + ", found " +
                                        std::to_string(call.args.size()));
    if (c.clause.keyword)
        spec_.warnings.push_back(use.pos.to_string() + ": the temporal operator before the pattern '" + pd.name +
                                 "' is ignored (Spectra instantiates a pattern as it is written)");
    Scope ps = arguments_scope(pattern.module, pd.params, call.args, scope);
    for (const VarDecl& v : pd.vars) {
        Binding b;
        b.kind = Binding::Kind::Variable;
        b.type = resolve(v.type, ps);
        b.var = add_variables(fresh_name(pd.name + "@" + std::to_string(use.pos.line) + "." + v.name), Player::Sys,
                              b.type, use.pos);
        ps.names[v.name] = b;
    }
    for (size_t k = 0; k < pd.clauses.size(); ++k) {
        const Clause& cl = pd.clauses[k];
        Provenance p = use;
        p.index = static_cast<uint32_t>(k);
        p.via = "pattern " + pd.name + " (" + cl.pos.to_string() + ")";
        if (cl.temporal != Temporal::Justice) p.origin = Origin::Generated;
        add_clause(cl.temporal, eval_bool(cl.body, ps, false), Part::SysInit, Part::SysTrans,
                   c.assumption ? Part::EnvGoals : Part::SysGoals, std::move(p), false);
    }
}

// Spectra's MonitorTranslator: the monitor is a system variable, its clauses system conjuncts.
void Translator::add_monitor(const MonitorDecl& d, const Module& m) {
    Scope scope;
    scope.module = &m;
    for (size_t k = 0; k < d.clauses.size(); ++k) {
        const Clause& cl = d.clauses[k];
        Provenance p;
        p.origin = Origin::Generated;
        p.pos = cl.pos;
        p.sentence = "monitor " + d.name + ": " + m.text(cl.first_token, cl.end_token);
        p.index = static_cast<uint32_t>(k);
        p.via = "monitor " + d.name;
        context_ = p;
        add_clause(cl.temporal, eval_bool(cl.body, scope, false), Part::SysInit, Part::SysTrans, Part::SysGoals,
                   std::move(p), false);
    }
}

// Spectra's CounterTranslator: inc, dec and reset move the counter; otherwise it keeps its value.
void Translator::add_counter(const CounterDecl& d, const Module& m) {
    Scope scope;
    scope.module = &m;
    const Symbol& sym = symbols_.at(d.name);
    const IntTerm c = IntTerm::variable({sym.var, false});
    const IntTerm c1 = IntTerm::variable({sym.var, true});
    const IntTerm lo = IntTerm::constant(sym.type.lo);
    const IntTerm hi = IntTerm::constant(sym.type.hi);
    const auto eq = [](const IntTerm& a, const IntTerm& b) { return IntTerm::compare(a, CmpOp::Eq, b); };
    Provenance p;
    p.origin = Origin::Generated;
    p.pos = d.pos;
    p.sentence = "counter " + d.name;
    p.via = "counter " + d.name;
    context_ = p;
    for (const Expr& e : d.initial) add(Part::SysInit, eval_bool(e, scope, false), p);
    const auto flow = [&](OverflowMethod method, const IntTerm& at, const IntTerm& wrap) {
        switch (method) {
            case OverflowMethod::False: return Formula::constant(false);
            case OverflowMethod::Keep: return eq(c, at) & eq(c1, at);
            case OverflowMethod::Modulo: return eq(c, at) & eq(c1, wrap);
        }
        return Formula::constant(false);
    };
    std::vector<Formula> still;
    if (d.inc) {
        const Formula inc = eval_bool(*d.inc, scope, false);
        add(Part::SysTrans, Formula::implies(inc, eq(c1, c + IntTerm::constant(1)) | flow(d.overflow, hi, lo)), p);
        still.push_back(!inc);
    }
    if (d.dec) {
        const Formula dec = eval_bool(*d.dec, scope, false);
        add(Part::SysTrans, Formula::implies(dec, eq(c1, c - IntTerm::constant(1)) | flow(d.underflow, lo, hi)), p);
        still.push_back(!dec);
    }
    if (d.reset) {
        const Formula reset = eval_bool(*d.reset, scope, false);
        add(Part::SysTrans, Formula::implies(reset, eq(c1, lo)), p);
        still.push_back(!reset);
    }
    add(Part::SysTrans, Formula::implies(Formula::conj(std::move(still)), eq(c1, c)), p);
}

}  // namespace gr1x::spectra
