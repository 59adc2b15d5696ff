#include "spec/spectra/parser.h"

#include <algorithm>
#include <array>

namespace gr1x::spectra {

namespace {

constexpr std::array<std::string_view, 10> kOwnerWords{"output", "out",    "sysvar", "sys",    "input",
                                                       "in",     "envvar", "env",    "auxvar", "aux"};
constexpr std::array<std::string_view, 13> kDeclWords{"type",    "define",    "predicate", "pattern",    "monitor",
                                                      "weight",  "guarantee", "gar",       "assumption", "asm",
                                                      "counter", "regexp",    "regtest"};

bool one_of(std::string_view w, std::initializer_list<std::string_view> ws) {
    return std::find(ws.begin(), ws.end(), w) != ws.end();
}

template <size_t N>
bool one_of(std::string_view w, const std::array<std::string_view, N>& ws) {
    return std::find(ws.begin(), ws.end(), w) != ws.end();
}

std::optional<Owner> owner_of(std::string_view w) {
    if (one_of(w, {"output", "out", "sysvar", "sys"})) return Owner::Sys;
    if (one_of(w, {"input", "in", "envvar", "env"})) return Owner::Env;
    if (one_of(w, {"auxvar", "aux"})) return Owner::Aux;
    return std::nullopt;
}

std::optional<Temporal> temporal_of(std::string_view w, bool justice_allowed) {
    if (one_of(w, {"ini", "initially"})) return Temporal::Ini;
    if (one_of(w, {"G", "trans"})) return Temporal::Safety;
    if (one_of(w, {"always", "alw"})) return Temporal::StateInvariant;
    if (justice_allowed && one_of(w, {"GF", "alwEv", "alwaysEventually"})) return Temporal::Justice;
    return std::nullopt;
}

// Bounds that keep the parser's and the translator's recursion within the stack.
constexpr uint32_t kMaxNesting = 200;  // brackets, prefix operators and right-nested '->' around one operand
constexpr uint32_t kMaxDepth = 500;    // operator levels of one expression (a chain of & or | is one level)

class Parser {
public:
    Parser(Module& m) : m_(m), t_(m.tokens) {}

    void run() {
        while (peek().is("import")) {
            const SourcePos at = pos();
            advance();
            if (peek().kind != TokenKind::String) fail("expected the imported file's name in quotes");
            m_.imports.push_back(Import{advance().text, at});
        }
        if (!peek().is("module") && !peek().is("spec")) fail("expected 'module' (or 'spec') and the module's name");
        advance();
        m_.name = word("the module's name");
        if (peek().kind == TokenKind::End) fail("the module declares nothing");
        while (peek().kind != TokenKind::End) declaration();
    }

private:
    // ---- tokens ----
    [[nodiscard]] const Token& peek(size_t k = 0) const { return t_[std::min(i_ + k, t_.size() - 1)]; }
    const Token& advance() { return t_[i_ < t_.size() - 1 ? i_++ : i_]; }
    [[nodiscard]] SourcePos pos_of(const Token& t) const { return SourcePos{m_.file, t.line, t.column}; }
    [[nodiscard]] SourcePos pos() const { return pos_of(peek()); }
    [[nodiscard]] uint32_t index() const { return static_cast<uint32_t>(i_); }

    static std::string shown(const Token& t) {
        if (t.kind == TokenKind::End) return "the end of the file";
        if (t.kind == TokenKind::String) return "\"" + t.text + "\"";
        return "'" + t.text + "'";
    }

    [[noreturn]] void fail(const std::string& what, const std::string& hint = {}) const {
        throw SourceError(pos(), what + ", found " + shown(peek()), hint);
    }

    bool accept(std::string_view s) {
        if (!peek().is(s)) return false;
        advance();
        return true;
    }

    void expect(std::string_view s, const std::string& context = {}) {
        if (accept(s)) return;
        fail("expected '" + std::string(s) + "'" + (context.empty() ? "" : " " + context),
             s == ";" ? "every declaration and constraint ends with ';'" : "");
    }

    std::string word(const std::string& what) {
        if (peek().kind != TokenKind::Word) fail("expected " + what);
        return advance().text;
    }

    [[noreturn]] void unsupported(const std::string& construct) const {
        throw SourceError(pos(), "Spectra's " + construct + " is not supported by gr1x",
                          "gr1x reads Spectra's GR(1) subset: see docs/FORMATS.md");
    }

    // ---- declarations ----
    void declaration() {
        const Token& t = peek();
        if (t.kind != TokenKind::Word) fail("expected a declaration (a variable, define, asm, gar, ...)");
        if (const auto owner = owner_of(t.text)) {
            advance();
            m_.vars.push_back(var_decl(*owner));
        } else if (t.is("type")) {
            const SourcePos at = pos();
            advance();
            TypeDecl d;
            d.pos = at;
            d.name = word("the type's name");
            expect("=", "after the type's name");
            d.type = type_spec();
            expect(";");
            m_.types.push_back(std::move(d));
        } else if (t.is("define")) {
            advance();
            do m_.defines.push_back(define_decl());
            while (starts_define());
        } else if (t.is("predicate")) {
            m_.predicates.push_back(predicate_decl());
        } else if (t.is("pattern")) {
            m_.patterns.push_back(pattern_decl());
        } else if (t.is("monitor")) {
            m_.monitors.push_back(monitor_decl());
        } else if (t.is("counter")) {
            m_.counters.push_back(counter_decl());
        } else if (t.is("weight")) {
            weight_decl();
        } else if (one_of(t.text, {"guarantee", "gar", "assumption", "asm"})) {
            m_.constraints.push_back(constraint_decl());
        } else if (t.is("regexp")) {
            unsupported("'regexp' (regular expression definitions)");
        } else if (t.is("regtest")) {
            unsupported("'regtest'");
        } else if (starts_define()) {
            throw SourceError(pos(), "a define outside a 'define' block", "write 'define' before '" + t.text + " :='");
        } else {
            fail("expected a declaration (a variable, type, define, predicate, pattern, monitor, counter, asm or gar)");
        }
    }

    [[nodiscard]] bool starts_define() const {
        return peek().kind == TokenKind::Word && !one_of(peek().text, kDeclWords) &&
               !one_of(peek().text, kOwnerWords) && (peek(1).is(":=") || peek(1).is("["));
    }

    VarDecl var_decl(Owner owner) {
        VarDecl v;
        v.owner = owner;
        v.type = type_spec();
        v.pos = pos();
        v.name = word("the variable's name");
        expect(";", "after the variable's name");
        return v;
    }

    TypeSpec type_spec() {
        TypeSpec s;
        s.pos = pos();
        if (accept("boolean")) {
            s.kind = TypeSpec::Kind::Boolean;
        } else if (accept("Int")) {
            s.kind = TypeSpec::Kind::Int;
            expect("(", "after Int");
            s.range = subrange();
            expect(")", "to close Int(lo..hi)");
        } else if (accept("{")) {
            s.kind = TypeSpec::Kind::Enum;
            do {
                if (peek().kind != TokenKind::Word && peek().kind != TokenKind::Number)
                    fail("expected a value of the enumeration");
                const SourcePos at = pos();
                std::string label = advance().text;
                if (std::find(s.labels.begin(), s.labels.end(), label) != s.labels.end())
                    throw SourceError(at, "the value '" + label + "' appears twice in this enumeration");
                s.labels.push_back(std::move(label));
            } while (accept(","));
            expect("}", "to close the enumeration");
        } else if (peek().kind == TokenKind::Word) {
            s.kind = TypeSpec::Kind::Named;
            s.name = advance().text;
        } else {
            fail("expected a type (boolean, Int(lo..hi), {A, B} or a type's name)");
        }
        while (accept("[")) {
            s.dimensions.push_back(size_expr());
            expect("]", "to close the array's size");
        }
        return s;
    }

    std::vector<Expr> subrange() {
        std::vector<Expr> r;
        r.push_back(size_expr());
        expect("..", "between the bounds of the range");
        r.push_back(size_expr());
        return r;
    }

    // A number, a define's name or a parenthesised expression (SizeDefineDecl).
    Expr size_expr() {
        if (peek().kind == TokenKind::Number || peek().kind == TokenKind::Word) return leaf();
        if (peek().is("(")) return primary();
        fail("expected a number, a define's name or (an expression)");
    }

    Expr leaf() {
        Expr e = start(peek().kind == TokenKind::Number ? ExprKind::Int : ExprKind::Name);
        const Token& t = advance();
        if (t.kind == TokenKind::Number) e.value = t.number;
        e.name = t.text;
        return finish(std::move(e));
    }

    DefineDecl define_decl() {
        DefineDecl d;
        d.pos = pos();
        d.name = word("the define's name");
        while (accept("[")) {
            d.dimensions.push_back(size_expr());
            expect("]", "to close the array's size");
        }
        expect(":=", "after the define's name");
        if (d.dimensions.empty())
            d.elements.push_back(expression());
        else
            define_array(d.elements);
        expect(";");
        return d;
    }

    void define_array(std::vector<Expr>& out) {
        expect("{", "to open the define's array");
        do {
            if (peek().is("{"))
                define_array(out);
            else
                out.push_back(expression());
        } while (accept(","));
        expect("}", "to close the define's array");
    }

    std::vector<Param> typed_params(std::string_view close) {
        std::vector<Param> ps;
        do {
            Param p;
            p.type = type_spec();
            p.pos = pos();
            p.name = word("the parameter's name");
            ps.push_back(std::move(p));
        } while (accept(","));
        expect(close, "to close the parameters");
        return ps;
    }

    PredicateDecl predicate_decl() {
        PredicateDecl d;
        advance();
        d.pos = pos();
        d.name = word("the predicate's name");
        expect("(", "after the predicate's name");
        if (!accept(")")) d.params = typed_params(")");
        if (accept(":")) {
            d.body = expression();
            expect(";");
        } else if (accept("{")) {
            d.body = expression();
            expect("}", "to close the predicate's body");
        } else {
            fail("expected ':' or '{' before the predicate's body");
        }
        return d;
    }

    Clause clause(bool justice_allowed, bool ini_keyword_allowed) {
        Clause c;
        c.first_token = index();
        c.pos = pos();
        if (peek().kind == TokenKind::Word) {
            if (const auto k = temporal_of(peek().text, justice_allowed)) {
                if (*k == Temporal::Ini && !ini_keyword_allowed) fail("unexpected 'ini'");
                c.temporal = *k;
                c.keyword = true;
                advance();
            } else if (!justice_allowed && temporal_of(peek().text, true)) {
                throw SourceError(pos(), "a monitor cannot have a GF (justice) clause");
            }
        }
        c.body = expression();
        expect(";");
        c.end_token = index();
        return c;
    }

    PatternDecl pattern_decl() {
        PatternDecl d;
        advance();
        d.pos = pos();
        d.name = word("the pattern's name");
        if (accept("(")) {
            if (!accept(")")) {
                do {
                    Param p;
                    p.pos = pos();
                    p.name = word("the parameter's name");
                    d.params.push_back(std::move(p));
                } while (accept(","));
                expect(")", "to close the parameters");
            }
        }
        expect("{", "to open the pattern's body");
        while (accept("var")) {
            VarDecl v;
            v.owner = Owner::Aux;
            v.type = type_spec();
            v.pos = pos();
            v.name = word("the variable's name");
            expect(";", "after the variable's name");
            d.vars.push_back(std::move(v));
        }
        do d.clauses.push_back(clause(true, true));
        while (!peek().is("}") && peek().kind != TokenKind::End);
        expect("}", "to close the pattern");
        return d;
    }

    MonitorDecl monitor_decl() {
        MonitorDecl d;
        advance();
        d.type = type_spec();
        d.pos = pos();
        d.name = word("the monitor's name");
        expect("{", "to open the monitor's body");
        while (!peek().is("}") && peek().kind != TokenKind::End) d.clauses.push_back(clause(false, true));
        expect("}", "to close the monitor");
        return d;
    }

    OverflowMethod overflow_method() {
        if (accept("keep")) return OverflowMethod::Keep;
        if (accept("false")) return OverflowMethod::False;
        if (accept("modulo")) return OverflowMethod::Modulo;
        fail("expected keep, false or modulo");
    }

    CounterDecl counter_decl() {
        CounterDecl d;
        advance();
        d.pos = pos();
        d.name = word("the counter's name");
        expect("(", "after the counter's name");
        d.range = subrange();
        expect(")", "to close the counter's range");
        expect("{", "to open the counter's body");
        while (!peek().is("}") && peek().kind != TokenKind::End) {
            const bool labelled = peek().kind == TokenKind::Word && peek(1).is(":");
            const std::string label = labelled ? peek().text : "";
            if (labelled && one_of(label, {"reset", "inc", "dec", "overflow", "underflow"})) {
                advance(), advance();
                std::optional<Expr>* slot = label == "reset" ? &d.reset : label == "inc" ? &d.inc : &d.dec;
                if (label == "overflow") {
                    d.overflow = overflow_method();
                } else if (label == "underflow") {
                    d.underflow = overflow_method();
                } else {
                    if (slot->has_value()) throw SourceError(pos(), "the counter has two '" + label + ":' clauses");
                    *slot = expression();
                }
            } else {
                d.initial.push_back(expression());
            }
            expect(";");
        }
        expect("}", "to close the counter");
        return d;
    }

    void weight_decl() {
        const SourcePos at = pos();
        advance();
        std::string name;
        if (peek().kind == TokenKind::Word && peek(1).is(":")) {
            name = advance().text;
            advance();
        }
        accept("-");
        if (peek().kind != TokenKind::Number) fail("expected the weight's value");
        advance();
        expression();
        expect(";");
        m_.warnings.push_back(at.to_string() + ": warning: weight" + (name.empty() ? "" : " '" + name + "'") +
                              " ignored (gr1x solves the GR(1) game without weights)");
    }

    ConstraintDecl constraint_decl() {
        ConstraintDecl d;
        d.pos = pos();
        const uint32_t first = index();
        d.assumption = one_of(advance().text, {"assumption", "asm"});
        if (peek().kind == TokenKind::Word && (peek(1).is(":") || peek(1).is("{")) && !temporal_of(peek().text, true)) {
            d.name = advance().text;
            if (accept("{")) d.params = typed_params("}");
            expect(":", "after the constraint's name");
        }
        if (peek().is("trig")) unsupported("'trig' (trigger constraints)");
        if (peek().is("GE") || peek().is("GEF")) unsupported("'" + peek().text + "' (existential guarantees)");
        d.clause = clause(true, true);
        d.clause.first_token = first;
        return d;
    }

    // ---- expressions (Spectra's precedence, loosest first) ----
    Expr start(ExprKind k) const {
        Expr e;
        e.kind = k;
        e.pos = pos();
        e.first_token = index();
        return e;
    }
    Expr finish(Expr e) const {
        e.end_token = index();
        for (const Expr& a : e.args) e.depth = std::max(e.depth, a.depth + 1);
        if (e.depth > kMaxDepth)
            throw SourceError(e.pos, "the expression is nested too deeply (more than " + std::to_string(kMaxDepth) +
                                         " operator levels)");
        return e;
    }
    // Counts one level of recursion into an operand for as long as it lives.
    struct Nested {
        Parser& p;
        explicit Nested(Parser& parser) : p(parser) {
            if (++p.nesting_ > kMaxNesting)
                p.fail("the expression is nested too deeply (more than " + std::to_string(kMaxNesting) +
                       " brackets or prefix operators)");
        }
        Nested(const Nested&) = delete;
        Nested& operator=(const Nested&) = delete;
        ~Nested() { --p.nesting_; }
    };
    // lhs op rhs, or rhs appended to lhs when lhs is a chain of the same operator built here.
    Expr chained(ExprKind k, Expr lhs, Expr rhs, bool& chain) const {
        if (!chain || lhs.kind != k) {
            chain = true;
            return binary(k, std::move(lhs), std::move(rhs));
        }
        lhs.args.push_back(std::move(rhs));
        return finish(std::move(lhs));
    }
    Expr binary(ExprKind k, Expr lhs, Expr rhs) const {
        Expr e;
        e.kind = k;
        e.pos = lhs.pos;
        e.first_token = lhs.first_token;
        e.args.push_back(std::move(lhs));
        e.args.push_back(std::move(rhs));
        return finish(std::move(e));
    }

    bool quantifier_ahead() const {
        return (peek().is("forall") || peek().is("exists")) && peek(1).kind == TokenKind::Word && peek(2).is("in");
    }

    Expr expression() {
        const Nested nested(*this);
        if (!quantifier_ahead()) return in_expr();
        Expr e = start(ExprKind::Quantifier);
        e.value = advance().is("forall") ? 1 : 0;
        e.name = advance().text;
        advance();  // in
        e.type = std::make_shared<const TypeSpec>(type_spec());
        expect(".", "after the quantifier's domain");
        e.args.push_back(expression());
        return finish(std::move(e));
    }

    Expr in_expr() {
        Expr lhs = implies_expr();
        const bool negated = peek().is("not") && peek(1).is("in");
        if (!negated && !peek().is("in")) return lhs;
        if (negated) advance();
        advance();
        Expr e;
        e.kind = ExprKind::In;
        e.pos = lhs.pos;
        e.first_token = lhs.first_token;
        e.value = negated ? 1 : 0;
        e.args.push_back(std::move(lhs));
        expect("{", "after 'in'");
        do {
            if (peek().kind == TokenKind::Number && peek(1).is("-") && peek(2).kind == TokenKind::Number) {
                Expr r = start(ExprKind::Sub);  // a range lo-hi
                r.args.push_back(leaf());
                advance();
                r.args.push_back(leaf());
                e.args.push_back(finish(std::move(r)));
            } else if (peek().kind == TokenKind::Word && one_of(peek().text, {"TRUE", "FALSE", "true", "false"})) {
                e.args.push_back(primary());
            } else if (peek().kind == TokenKind::Word || peek().kind == TokenKind::Number) {
                e.args.push_back(leaf());
            } else {
                fail("expected a value after 'in {'");
            }
        } while (accept(","));
        expect("}", "to close the values");
        return finish(std::move(e));
    }

    Expr implies_expr() {
        Expr lhs = iff_expr();
        if (!accept("->") && !accept("implies")) return lhs;
        const Nested nested(*this);
        return binary(ExprKind::Implies, std::move(lhs), implies_expr());
    }

    Expr iff_expr() {
        Expr e = or_expr();
        while (accept("<->") || accept("iff")) e = binary(ExprKind::Iff, std::move(e), or_expr());
        return e;
    }

    Expr or_expr() {
        Expr e = and_expr();
        bool chain = false;
        while (true) {
            if (accept("|") || accept("or")) {
                e = chained(ExprKind::Or, std::move(e), and_expr(), chain);
            } else if (accept("xor")) {
                e = binary(ExprKind::Xor, std::move(e), and_expr());
                chain = false;
            } else {
                return e;
            }
        }
    }

    Expr and_expr() {
        Expr e = relational_expr();
        bool chain = false;
        while (accept("&") || accept("and")) e = chained(ExprKind::And, std::move(e), relational_expr(), chain);
        return e;
    }

    std::optional<CmpOp> cmp_ahead() const {
        const Token& t = peek();
        if (t.kind != TokenKind::Symbol) return std::nullopt;
        if (t.text == "=") return CmpOp::Eq;
        if (t.text == "!=") return CmpOp::Ne;
        if (t.text == "<") return CmpOp::Lt;
        if (t.text == "<=") return CmpOp::Le;
        if (t.text == ">") return CmpOp::Gt;
        if (t.text == ">=") return CmpOp::Ge;
        return std::nullopt;
    }

    Expr relational_expr() {
        Expr lhs = remainder_expr();
        const auto op = cmp_ahead();
        if (!op) return lhs;
        advance();
        Expr e = binary(ExprKind::Compare, std::move(lhs), remainder_expr());
        e.cmp = *op;
        if (cmp_ahead()) fail("comparisons do not chain", "write (a < b) & (b < c)");
        return e;
    }

    Expr remainder_expr() {
        Expr lhs = additive_expr();
        if (!accept("mod") && !accept("%")) return lhs;
        return binary(ExprKind::Mod, std::move(lhs), additive_expr());
    }

    Expr additive_expr() {
        Expr e = multiplicative_expr();
        while (true) {
            if (accept("+"))
                e = binary(ExprKind::Add, std::move(e), multiplicative_expr());
            else if (accept("-"))
                e = binary(ExprKind::Sub, std::move(e), multiplicative_expr());
            else
                return e;
        }
    }

    Expr multiplicative_expr() {
        Expr e = past_binary_expr();
        while (true) {
            if (accept("*"))
                e = binary(ExprKind::Mul, std::move(e), past_binary_expr());
            else if (accept("/"))
                e = binary(ExprKind::Div, std::move(e), past_binary_expr());
            else
                return e;
        }
    }

    Expr past_binary_expr() {
        Expr e = unary_expr();
        while (peek().kind == TokenKind::Word && one_of(peek().text, {"S", "SINCE", "T", "TRIGGERED"})) {
            const bool since = one_of(advance().text, {"S", "SINCE"});
            e = binary(ExprKind::Past, std::move(e), unary_expr());
            e.name = since ? "SINCE" : "TRIGGERED";
        }
        return e;
    }

    Expr unary_expr() {
        const Token& t = peek();
        if (t.kind == TokenKind::Word && one_of(t.text, {"Y", "PREV", "H", "HISTORICALLY", "O", "ONCE"})) {
            Expr e = start(ExprKind::Past);
            const std::string& w = advance().text;
            e.name = one_of(w, {"Y", "PREV"}) ? "PREV" : one_of(w, {"H", "HISTORICALLY"}) ? "HISTORICALLY" : "ONCE";
            const Nested nested(*this);
            e.args.push_back(unary_expr());
            return finish(std::move(e));
        }
        return primary();
    }

    Expr primary() {
        const Token& t = peek();
        if (t.is("(")) {
            advance();
            Expr e = expression();
            expect(")", "to close the parenthesis");
            return e;
        }
        if (t.is("!") || t.is("-")) {
            Expr e = start(t.is("!") ? ExprKind::Not : ExprKind::Neg);
            advance();
            const Nested nested(*this);
            e.args.push_back(primary());
            return finish(std::move(e));
        }
        if (t.kind == TokenKind::Number) return leaf();
        if (t.kind != TokenKind::Word) fail("expected an expression");
        if (one_of(t.text, {"TRUE", "true", "FALSE", "false"})) {
            Expr e = start(ExprKind::Bool);
            e.value = one_of(advance().text, {"TRUE", "true"}) ? 1 : 0;
            return finish(std::move(e));
        }
        if (t.is("next")) {
            Expr e = start(ExprKind::Next);
            advance();
            expect("(", "after next");
            e.args.push_back(expression());
            expect(")", "to close next(...)");
            return finish(std::move(e));
        }
        if (t.is("regexp")) unsupported("'regexp' (regular expressions)");
        // Spectra's grammar puts past operators above `!`; gr1x also reads !PREV(x).
        if (one_of(t.text, {"Y", "PREV", "H", "HISTORICALLY", "O", "ONCE"})) return unary_expr();
        if (quantifier_ahead()) return expression();
        if (peek(1).is("(")) {
            Expr e = start(ExprKind::Call);
            e.name = advance().text;
            advance();
            if (!accept(")")) {
                do e.args.push_back(expression());
                while (accept(","));
                expect(")", "to close the arguments");
            }
            return finish(std::move(e));
        }
        Expr e = leaf();
        while (peek().is("[")) {
            advance();
            Expr idx = expression();
            expect("]", "to close the index");
            e = binary(ExprKind::Index, std::move(e), std::move(idx));
        }
        if (peek().is(".") && peek(1).kind == TokenKind::Word &&
            one_of(peek(1).text, {"all", "any", "sum", "prod", "min", "max"})) {
            advance();
            Expr f;
            f.kind = ExprKind::ArrayFunction;
            f.pos = e.pos;
            f.first_token = e.first_token;
            f.name = advance().text;
            f.args.push_back(std::move(e));
            return finish(std::move(f));
        }
        return e;
    }

    Module& m_;
    const std::vector<Token>& t_;
    size_t i_ = 0;
    uint32_t nesting_ = 0;
};

}  // namespace

std::string Module::text(uint32_t first, uint32_t end) const {
    // A call or index hugs its name; keywords keep their blank: `G (a)`, `f(a)`, `x[0]`.
    const auto keyword = [](const Token& t) {
        return t.kind == TokenKind::Word &&
               one_of(t.text,
                      {"G",   "GF",       "ini", "initially", "trans", "alw", "always",  "alwEv", "alwaysEventually",
                       "and", "or",       "xor", "not",       "in",    "iff", "implies", "S",     "SINCE",
                       "T",   "TRIGGERED"});
    };
    std::string out;
    end = std::min<uint32_t>(end, static_cast<uint32_t>(tokens.size()));
    for (uint32_t k = first; k < end; ++k) {
        const Token& t = tokens[k];
        if (t.kind == TokenKind::End) break;
        const Token* prev = k > first ? &tokens[k - 1] : nullptr;
        const bool hug_prev = t.is(")") || t.is("]") || t.is(",") || t.is(";") || t.is(":") || t.is(".") ||
                              t.is("..") || t.is("[") ||
                              (t.is("(") && prev && prev->kind == TokenKind::Word && !keyword(*prev));
        const bool hug_next =
            prev && (prev->is("(") || prev->is("[") || prev->is("!") || prev->is(".") || prev->is("..") ||
                     (prev->is("-") && k >= first + 2 && !tokens[k - 2].is(")") &&
                      tokens[k - 2].kind != TokenKind::Word && tokens[k - 2].kind != TokenKind::Number));
        if (!out.empty() && !hug_prev && !hug_next) out += ' ';
        out += t.kind == TokenKind::String ? "\"" + t.text + "\"" : t.text;
    }
    return out;
}

Module parse_module(std::string_view text, const std::string& filename) {
    Module m;
    m.file = filename;
    m.tokens = lex_spectra(text, filename);
    Parser(m).run();
    return m;
}

}  // namespace gr1x::spectra
