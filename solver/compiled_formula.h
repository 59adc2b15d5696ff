// A formula flattened for fast evaluation over a slot array: slot v is variable v's
// current value, slot n + v its next value (n = number of variables).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "solver/value_set.h"
#include "spec/formula.h"
#include "spec/gr1_spec.h"

namespace gr1x {

class CompiledFormula {
public:
    CompiledFormula() = default;
    CompiledFormula(const Formula& f, uint32_t num_vars);

    [[nodiscard]] bool eval(const int32_t* slots) const { return eval_node(0, slots); }
    // Three-valued: 0 false, 1 true, 2 unknown, reading only the slots with known[slot].
    [[nodiscard]] uint8_t eval3(const int32_t* slots, const std::vector<bool>& known) const {
        return eval3_node(0, slots, known);
    }
    // The values of slot `target` (domain lo..hi) under which the formula can hold, every
    // other slot it reads having its value in `slots`. `exact`: each value of the set does
    // satisfy it (otherwise the set is only a superset). nullopt when its shape says nothing.
    struct SlotValues {
        ValueSet set;
        bool exact = true;
    };
    [[nodiscard]] std::optional<SlotValues> values_of(uint32_t target, const int32_t* slots, int32_t lo,
                                                      int32_t hi) const {
        return values_node(0, target, slots, lo, hi);
    }
    // For `slot = value -> ...` (the guard reads one slot): that slot and value.
    [[nodiscard]] bool guard(uint32_t& slot, int64_t& value) const;
    // The distinct slots read, sorted.
    [[nodiscard]] const std::vector<uint32_t>& slots() const { return slots_; }

private:
    struct Node {
        Kind kind;
        CmpOp op;
        uint32_t first;  // Atom: slot; Cmp: first term; junctions: first child
        uint32_t count;  // Cmp: terms; junctions: children
        int64_t constant;
    };
    struct Term {
        uint32_t slot;
        int32_t coeff;
    };
    uint32_t add(const Formula& f, uint32_t num_vars);
    // The children of junction `n` (only read for junctions: other nodes' `first` is a slot).
    [[nodiscard]] const uint32_t* children(const Node& n) const {
        const bool leaf = n.kind == Kind::Const || n.kind == Kind::Atom || n.kind == Kind::Cmp;
        return leaf ? nullptr : children_.data() + n.first;
    }
    [[nodiscard]] bool eval_node(uint32_t i, const int32_t* slots) const;
    [[nodiscard]] uint8_t eval3_node(uint32_t i, const int32_t* slots, const std::vector<bool>& known) const;
    [[nodiscard]] std::optional<SlotValues> values_node(uint32_t i, uint32_t target, const int32_t* slots, int32_t lo,
                                                        int32_t hi) const;
    [[nodiscard]] std::optional<SlotValues> cmp_values(const Node& n, uint32_t target, const int32_t* slots, int32_t lo,
                                                       int32_t hi) const;

    std::vector<Node> nodes_;
    std::vector<uint32_t> children_;
    std::vector<Term> terms_;
    std::vector<uint32_t> slots_;
};

// The next-value slots of `vars` (variable indices) when there are `num_vars` variables.
std::vector<uint32_t> next_slots(const std::vector<uint32_t>& vars, uint32_t num_vars);

// Each conjunct of `part` of `spec`, compiled, in order.
std::vector<CompiledFormula> compile_part(const Gr1Spec& spec, Part part);

}  // namespace gr1x
