// Propositional formulas over finite-domain variables, with `next` on variables.
//
// A Formula is an immutable value (cheap to copy, shares its subtrees). Variables are
// referred to by their index in the specification's variable table; printing needs that
// table. Constructors fold constants: and/or drop neutral elements, !!f is f, a comparison
// without variables is its truth value.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "spec/variable.h"

namespace gr1x {

// A variable in the current state, or (next == true) in the next state.
struct VarRef {
    uint32_t var = 0;
    bool next = false;
    friend bool operator==(const VarRef&, const VarRef&) = default;
    friend auto operator<=>(const VarRef&, const VarRef&) = default;
};

// sum(coefficient * value(var)) + constant, an integer term.
struct LinearSum {
    std::vector<std::pair<VarRef, int32_t>> terms;  // sorted by VarRef, no zero coefficient
    int64_t constant = 0;

    static LinearSum of(VarRef v) { return LinearSum{{{v, 1}}, 0}; }
    static LinearSum of(int64_t c) { return LinearSum{{}, c}; }
    friend LinearSum operator+(LinearSum a, const LinearSum& b);
    friend LinearSum operator-(LinearSum a, const LinearSum& b);
    friend bool operator==(const LinearSum&, const LinearSum&) = default;
};

enum class CmpOp : uint8_t { Eq, Ne, Lt, Le, Gt, Ge };
// The operator as both printers write it, with a space each side: " = ", " != ", " < ", ...
const char* cmp_symbol(CmpOp op);

enum class Kind : uint8_t {
    Const,    // TRUE or FALSE
    Atom,     // a Boolean variable
    Cmp,      // sum() cmp_op() 0, over integer/enum variables (also `var = value`)
    Not,      // one child
    And,      // two or more children
    Or,       // two or more children
    Implies,  // two children
    Iff,      // two children
    Xor,      // two children
};

class Formula {
public:
    Formula();  // TRUE

    static Formula constant(bool value);
    static Formula atom(VarRef v);
    // lhs op rhs, normalised to (lhs - rhs) op 0.
    static Formula compare(const LinearSum& lhs, CmpOp op, const LinearSum& rhs);
    static Formula equals(VarRef v, int32_t value);
    static Formula negate(Formula f);
    static Formula conj(std::vector<Formula> fs);
    static Formula disj(std::vector<Formula> fs);
    static Formula implies(Formula a, Formula b);
    static Formula iff(Formula a, Formula b);
    static Formula exclusive_or(Formula a, Formula b);

    [[nodiscard]] Kind kind() const;
    [[nodiscard]] bool is_true() const;
    [[nodiscard]] bool is_false() const;
    [[nodiscard]] bool value() const;            // Const only
    [[nodiscard]] VarRef var() const;            // Atom only
    [[nodiscard]] const LinearSum& sum() const;  // Cmp only
    [[nodiscard]] CmpOp cmp_op() const;          // Cmp only
    [[nodiscard]] std::span<const Formula> children() const;

    // Every variable of this formula moved to the next state. Throws std::logic_error
    // when a variable is already primed (callers validate first: see has_next()).
    [[nodiscard]] Formula primed() const;
    // Replace each variable reference by f(ref) (a total map on VarRef).
    template <class F>
    [[nodiscard]] Formula map_vars(F&& f) const;
    [[nodiscard]] bool has_next() const;
    // The distinct variable references read, sorted.
    [[nodiscard]] std::vector<VarRef> support() const;

    // Structural equality (same tree).
    friend bool operator==(const Formula& a, const Formula& b);

    struct Node;  // implementation detail

private:
    explicit Formula(std::shared_ptr<const Node> n) : node_(std::move(n)) {}
    static Formula junction(Kind kind, std::vector<Formula> fs);
    static Formula junction_node(Kind kind, std::vector<Formula> children);
    [[nodiscard]] Formula map_refs(const std::function<VarRef(VarRef)>& f) const;
    std::shared_ptr<const Node> node_;
};

Formula operator!(Formula f);
Formula operator&(Formula a, Formula b);
Formula operator|(Formula a, Formula b);

// Infix text in structuredslugs syntax: `!`, `&`, `|`, `->`, `<->`, `^`, postfix `'` for
// next, `x = 3`, `region = porch` (enum labels), `y' = y + x'`.
std::string to_string(const Formula& f, const std::vector<Variable>& vars);

// `f` with every reference that `known` gives a value for replaced by that value, the
// constants folded (a result that reads no reference is TRUE or FALSE).
Formula partially_evaluate(const Formula& f, const std::function<std::optional<int32_t>(VarRef)>& known);

// Appends the pieces of `f` to `out`: `a & b` as a and b, `a -> b & c` as a -> b and a -> c,
// `!(a | b)` as !a and !b (recursively); their conjunction is `f`.
void split_conjuncts(const Formula& f, std::vector<Formula>& out);

// Evaluate under a total valuation: value(VarRef) -> int32_t.
template <class V>
bool evaluate(const Formula& f, V&& value);

// `f` on the step from `cur` to `next` (values by variable index): VarRef::next reads `next`.
bool holds(const Formula& f, const std::vector<int32_t>& cur, const std::vector<int32_t>& next);

}  // namespace gr1x

#include "spec/formula_impl.h"
