// The syntax tree of a Spectra module, as the parser reads it (before names are resolved).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "spec/formula.h"
#include "spec/source_error.h"
#include "spec/spectra/lexer.h"

namespace gr1x::spectra {

enum class ExprKind : uint8_t {
    Bool,           // TRUE / FALSE (value 1 / 0)
    Int,            // a number (value)
    Name,           // a variable, define, monitor, counter, constant, parameter, or enum label (name)
    Index,          // args[0][args[1]]
    Call,           // name(args...): a predicate or pattern
    Next,           // next(args[0])
    Past,           // name = "PREV", "ONCE", "HISTORICALLY" (args[0]); "SINCE", "TRIGGERED" (args[0], args[1])
    Not,            // !args[0]
    Neg,            // -args[0]
    And,            // args[0] & args[1] & ...
    Or,             // args[0] | args[1] | ...
    Xor,            // args[0] xor args[1]
    Implies,        // args[0] -> args[1]
    Iff,            // args[0] <-> args[1]
    Compare,        // args[0] cmp args[1]
    Add,            // args[0] + args[1]
    Sub,            // args[0] - args[1]
    Mul,            // args[0] * args[1]
    Div,            // args[0] / args[1]
    Mod,            // args[0] mod args[1]
    In,             // args[0] in {args[1], ...} (negated when `value` is 1)
    Quantifier,     // forall (value 1) / exists (value 0) name in type . args[0]
    ArrayFunction,  // args[0].name (all, any, sum, prod, min, max)
};

struct TypeSpec;

struct Expr {
    ExprKind kind = ExprKind::Bool;
    SourcePos pos;
    std::string name;
    int64_t value = 0;
    CmpOp cmp = CmpOp::Eq;
    std::vector<Expr> args;                // And/Or: two or more operands; other operators: their operands in order
    uint32_t depth = 1;                    // 1 + the deepest operand's depth
    std::shared_ptr<const TypeSpec> type;  // Quantifier: the domain
    uint32_t first_token = 0;              // the tokens [first_token, end_token) of the module
    uint32_t end_token = 0;
};

// A type as written: boolean, Int(lo..hi), {A, B}, or the name of a `type`, with array dimensions.
struct TypeSpec {
    enum class Kind : uint8_t { Boolean, Int, Enum, Named };
    Kind kind = Kind::Boolean;
    std::vector<Expr> range;          // Int: lo, hi (numbers, define names or (expressions))
    std::vector<std::string> labels;  // Enum
    std::string name;                 // Named
    std::vector<Expr> dimensions;     // [n][m]...
    SourcePos pos;
};

enum class Owner : uint8_t { Env, Sys, Aux };

struct VarDecl {
    Owner owner = Owner::Sys;
    TypeSpec type;
    std::string name;
    SourcePos pos;
};

struct TypeDecl {
    std::string name;
    TypeSpec type;
    SourcePos pos;
};

struct DefineDecl {
    std::string name;
    std::vector<Expr> dimensions;  // empty: a plain define
    std::vector<Expr> elements;    // a plain define: one; an array: row-major
    SourcePos pos;
};

struct Param {
    TypeSpec type;  // predicates and parameterised constraints only
    std::string name;
    SourcePos pos;
};

struct PredicateDecl {
    std::string name;
    std::vector<Param> params;
    Expr body;
    SourcePos pos;
};

// What a clause or constraint says about time: initially, always (G), state invariant
// (alw: initially and always), infinitely often (GF).
enum class Temporal : uint8_t { Ini, Safety, StateInvariant, Justice };

struct Clause {
    Temporal temporal = Temporal::Ini;
    bool keyword = false;  // the temporal operator was written (G, GF, ini, ...)
    Expr body;
    SourcePos pos;
    uint32_t first_token = 0;
    uint32_t end_token = 0;  // one past the ';'
};

struct PatternDecl {
    std::string name;
    std::vector<Param> params;
    std::vector<VarDecl> vars;
    std::vector<Clause> clauses;
    SourcePos pos;
};

struct MonitorDecl {
    TypeSpec type;
    std::string name;
    std::vector<Clause> clauses;
    SourcePos pos;
};

enum class OverflowMethod : uint8_t { Keep, False, Modulo };

struct CounterDecl {
    std::string name;
    std::vector<Expr> range;  // lo, hi
    std::vector<Expr> initial;
    std::optional<Expr> reset, inc, dec;
    OverflowMethod overflow = OverflowMethod::False;
    OverflowMethod underflow = OverflowMethod::False;
    SourcePos pos;
};

struct ConstraintDecl {
    bool assumption = false;
    std::string name;           // empty when unnamed
    std::vector<Param> params;  // gar name{Int(0..3) i}: ...
    Clause clause;
    SourcePos pos;  // of the asm/gar keyword
};

struct Import {
    std::string path;  // as written, relative to the importing file
    SourcePos pos;
};

struct Module {
    std::string file;
    std::string name;
    std::vector<Token> tokens;
    std::vector<Import> imports;
    std::vector<VarDecl> vars;
    std::vector<TypeDecl> types;
    std::vector<DefineDecl> defines;
    std::vector<PredicateDecl> predicates;
    std::vector<PatternDecl> patterns;
    std::vector<MonitorDecl> monitors;
    std::vector<CounterDecl> counters;
    std::vector<ConstraintDecl> constraints;  // in the order written
    std::vector<std::string> warnings;        // e.g. weights, which gr1x ignores

    // The tokens [first, end) as one line of text, blanks normalised.
    [[nodiscard]] std::string text(uint32_t first, uint32_t end) const;
};

}  // namespace gr1x::spectra
