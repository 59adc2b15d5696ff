// Translating parsed Spectra modules into a Gr1Spec (internal to the Spectra reader).
//
// Names are resolved lexically: a predicate's or pattern's body sees its parameters (bound by
// name to the caller's argument expressions, as Spectra substitutes them), a pattern's own
// variables, quantified variables, and the global declarations of every module read.
// Auxiliary variables follow Spectra's translation (spectra-synt's gameinputtrans): a monitor,
// a counter, each pattern instance's variables and each past-time subformula (PREV/Y, ONCE,
// HISTORICALLY, SINCE, TRIGGERED) is a system variable whose defining constraints are system
// conjuncts of origin Generated, so they are kept in every core, as Spectra keeps its AUX module.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "spec/gr1_spec.h"
#include "spec/spectra/ast.h"
#include "spec/spectra/int_term.h"

namespace gr1x::spectra {

struct Type {
    enum class Kind : uint8_t { Bool, Int, Enum };
    Kind kind = Kind::Bool;
    int32_t lo = 0;
    int32_t hi = 1;
    std::shared_ptr<const std::vector<std::string>> labels;  // Enum
    std::vector<uint32_t> dims;                              // array dimensions, outermost first

    [[nodiscard]] uint32_t elements() const;
};

// The value of an expression.
struct Value {
    enum class Kind : uint8_t { Bool, Int, Label, Array };
    Kind kind = Kind::Bool;
    Formula f;                                               // Bool
    IntTerm t;                                               // Int
    std::shared_ptr<const std::vector<std::string>> labels;  // Int: the enumeration's labels, if any
    std::string label;                                       // Label: an enumeration constant
    std::vector<Value> elements;                             // Array: the first dimension

    static Value boolean(Formula f);
    static Value integer(IntTerm t, std::shared_ptr<const std::vector<std::string>> labels = nullptr);
};

struct Scope;

// What a local name stands for.
struct Binding {
    enum class Kind : uint8_t { Argument, Constant, Variable };
    Kind kind = Kind::Constant;
    const Expr* expr = nullptr;  // Argument: evaluated in `scope` where it is used
    const Scope* scope = nullptr;
    Value value;       // Constant: a quantified variable's value or a constraint parameter
    uint32_t var = 0;  // Variable: the first variable index (a pattern's variable)
    Type type;
};

struct Scope {
    const Module* module = nullptr;
    const Scope* parent = nullptr;  // lexical parent; nullptr: only the globals remain
    std::map<std::string, Binding> names;
};

// The scope of a predicate's or pattern's body in `module`: each parameter bound by name to its
// argument, evaluated in `caller` (Spectra substitutes arguments as written).
Scope arguments_scope(const Module* module, const std::vector<Param>& params, const std::vector<Expr>& args,
                      const Scope& caller);

// A global name.
struct Symbol {
    enum class Kind : uint8_t { Type, Variable, Define, Predicate, Pattern };
    Kind kind = Kind::Variable;
    const Module* module = nullptr;
    SourcePos pos;
    const TypeDecl* type_decl = nullptr;
    const DefineDecl* define = nullptr;
    const PredicateDecl* predicate = nullptr;
    const PatternDecl* pattern = nullptr;
    uint32_t var = 0;  // Variable (also monitors and counters): the first variable index
    Type type;         // Variable
};

class Translator {
public:
    // `modules` (the main module first) must outlive the translator.
    Translator(const std::vector<Module>& modules, Gr1Spec& spec);
    // Declares the variables and translates every constraint, monitor, counter and pattern use.
    void run();

private:
    // declarations (translator.cpp)
    void declare(const std::string& name, Symbol s);
    // Declares `d` (a type, define, predicate or pattern of module `m`) as a symbol of `kind`.
    template <class Decl>
    void declare_decl(const Module& m, const Decl& d, Symbol::Kind kind, const Decl* Symbol::*field);
    // Declares a variable (also a monitor's or counter's) of module `m` and adds its slots.
    void declare_variable(const Module& m, const std::string& name, const SourcePos& pos, Player player,
                          const Type& type);
    void collect_symbols();
    void declare_variables();
    Type resolve(const TypeSpec& t, const Scope& scope);
    Type resolve_named(const std::string& name, const SourcePos& at);
    int32_t constant_int(const Expr& e, const Scope& scope);
    uint32_t add_variables(const std::string& name, Player player, const Type& t, const SourcePos& at);
    std::string fresh_name(const std::string& wanted);

    // expressions (expressions.cpp)
    Value eval(const Expr& e, const Scope& s, bool next);
    Formula eval_bool(const Expr& e, const Scope& s, bool next);
    Value eval_name(const Expr& e, const Scope& s, bool next);
    Value eval_call(const Expr& e, const Scope& s, bool next);
    Value eval_index(const Expr& e, const Scope& s, bool next);
    Value eval_past(const Expr& e, const Scope& s, bool next);
    Value eval_quantifier(const Expr& e, const Scope& s, bool next);
    Value eval_arithmetic(const Expr& e, const Scope& s, bool next);
    Value eval_array_function(const Expr& e, const Scope& s, bool next);
    Formula compare(const Value& a, CmpOp op, const Value& b, const SourcePos& at);
    Value variable_value(uint32_t first, const Type& t, bool next) const;
    std::vector<Value> domain_values(const Type& t) const;
    uint32_t past_variable(const std::string& op, const std::vector<Formula>& now, const std::vector<Formula>& primed,
                           const SourcePos& at);

    // constraints (constraints.cpp)
    void add_constraint(const ConstraintDecl& c, const Module& m);
    void add_instance(const ConstraintDecl& c, const Module& m, const Scope& scope, const std::string& suffix);
    void add_pattern_instance(const ConstraintDecl& c, const Scope& scope, const Symbol& pattern,
                              const Provenance& use);
    void add_monitor(const MonitorDecl& d, const Module& m);
    void add_counter(const CounterDecl& d, const Module& m);
    void add_clause(Temporal t, Formula f, Part ini, Part trans, Part goals, Provenance p, bool assumption);
    void add(Part part, Formula f, Provenance p);

    const std::vector<Module>& modules_;
    Gr1Spec& spec_;
    Scope globals_;
    std::map<std::string, Symbol> symbols_;
    std::set<std::string> labels_;
    std::map<std::string, Type> resolved_types_;
    std::set<std::string> resolving_;
    std::map<std::pair<const DefineDecl*, bool>, Value> define_cache_;
    std::set<const DefineDecl*> defines_in_progress_;
    // The predicates whose bodies are being evaluated, innermost last, and the depth of eval():
    // at most kMaxEvalDepth, so that a predicate calling itself is an error, not a stack overflow.
    static constexpr uint32_t kMaxEvalDepth = 500;
    static constexpr uint64_t kMaxArrayElements = 65'536;
    std::vector<const std::string*> expanding_;
    uint32_t depth_ = 0;
    struct Deeper {
        Deeper(Translator& t, const Expr& e);
        Deeper(const Deeper&) = delete;
        Deeper& operator=(const Deeper&) = delete;
        ~Deeper() { --t_.depth_; }
        Translator& t_;
    };
    struct Past {
        std::string op;
        std::vector<Formula> args;
        uint32_t var;
    };
    std::vector<Past> past_;
    Provenance context_;  // the constraint being translated (for the auxiliary constraints it creates)
};

}  // namespace gr1x::spectra
