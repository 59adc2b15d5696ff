// One arena for a family of specifications that differ only in which of some system
// guarantees they keep (the realizability checks of core minimization). It is built once
// from the specification without those guarantees; each edge is labelled with the
// droppable safety conjuncts it violates and each initial state with the droppable
// initial conjuncts it violates. The arena of a subset is a filter of it (the edges and
// starts that violate no kept conjunct, the kept goals), so a check costs a fixpoint, not
// a rebuild. The filtered arena keeps only the states reachable from its starts: it is the
// arena build_arena() would give for that spec, up to the numbering of states.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "solver/arena.h"
#include "solver/bitset.h"
#include "solver/compiled_formula.h"
#include "solver/pod_vector.h"
#include "solver/state_index.h"
#include "spec/gr1_spec.h"

namespace gr1x {

// Conjuncts of a specification, by index within their part.
struct DroppableConjuncts {
    std::vector<uint32_t> sys_trans;
    std::vector<uint32_t> sys_init;
    std::vector<uint32_t> sys_goals;
};

// Which droppable conjuncts a specification of the family keeps: one flag per entry of
// each list of DroppableConjuncts, in the same order.
struct KeptConjuncts {
    std::vector<bool> sys_trans;
    std::vector<bool> sys_init;
    std::vector<bool> sys_goals;
    friend bool operator==(const KeptConjuncts&, const KeptConjuncts&) = default;
};

// Are the flags of `a` set only where `b`'s are (same length)?
bool flags_within(const std::vector<bool>& a, const std::vector<bool>& b);
// Does `k` keep a subset of `u`'s safeties and goals, and exactly `u`'s initial conjuncts
// (so that both have the same starts)?
bool keeps_within(const KeptConjuncts& k, const KeptConjuncts& u);

class LabelledArena {
public:
    // Throws ResourceLimit when a limit of options.limits (or, with `budget`, of the budget
    // with those states at most and at most options.limits.max_memory_bytes beyond what it
    // holds: ResourceBudget::within) is reached,
    // std::out_of_range on an unknown index.
    LabelledArena(const Gr1Spec& spec, DroppableConjuncts droppable, const ArenaOptions& options,
                  const ResourceBudget* budget = nullptr);

    // The arena of the spec keeping, of the droppable conjuncts, exactly those of `keep`
    // (every other conjunct of the spec is kept). Throws std::invalid_argument when `keep`
    // does not match.
    [[nodiscard]] Arena restrict(const KeptConjuncts& keep) const;
    // restrict(), without the states' valuations, and per base state its id in that arena
    // (kNoState when it is not reachable there) in `id`.
    [[nodiscard]] Arena restrict_ids(const KeptConjuncts& keep, std::vector<uint32_t>& id) const;
    static constexpr uint32_t kNoState = 0xffffffffU;
    // Is that spec realizable under `init`? With `budget`, the filtered arena and the fixpoint
    // are checked against it.
    [[nodiscard]] bool realizable(const KeptConjuncts& keep, InitSemantics init,
                                  const ResourceBudget* budget = nullptr) const;

    // The successor states that spec allows from `state` when the environment picks the
    // environment part of `input` (full valuations); none when `state` is no state of the
    // arena or that input no legal move there.
    [[nodiscard]] std::optional<std::vector<Valuation>> successors(const KeptConjuncts& keep, const Valuation& state,
                                                                   const Valuation& input) const;
    // That spec's starts whose environment part is `input`'s.
    [[nodiscard]] std::vector<Valuation> starts(const KeptConjuncts& keep, const Valuation& input) const;

    [[nodiscard]] const Arena& base() const { return base_; }
    [[nodiscard]] const DroppableConjuncts& droppable() const { return droppable_; }
    // The edges of base() that violate droppable safety k, ascending.
    [[nodiscard]] std::span<const uint32_t> violators(uint32_t k) const {
        return {violators_.data() + violator_begin_[k], violators_.data() + violator_begin_[k + 1]};
    }
    // Does base edge `edge` violate none of the kept safeties (flags as KeptConjuncts::sys_trans)?
    [[nodiscard]] bool allowed(const std::vector<bool>& keep, uint32_t edge) const;
    // The bytes held: the base arena, its index by valuation, the labels and their indices.
    [[nodiscard]] uint64_t bytes() const;

private:
    void label_initial_states(const std::vector<CompiledFormula>& init);
    void label_edges(const std::vector<CompiledFormula>& trans, const ResourceBudget& budget);
    void index_labels(uint32_t num_conjuncts);
    // The labelled edges (violating some droppable safety) that violate no kept one, ascending.
    [[nodiscard]] std::vector<uint32_t> extra_edges(const std::vector<bool>& keep) const;
    // Calls f(edge) for each edge of move m in `extra` or violating nothing, ascending.
    template <class F>
    void for_each_allowed(uint32_t m, const std::vector<uint32_t>& extra, F&& f) const;
    [[nodiscard]] std::vector<Bitset> kept_goals(const std::vector<bool>& keep) const;
    [[nodiscard]] Bitset starts(const std::vector<bool>& keep) const;
    // restrict(); without the states' valuations unless `with_states` (a fixpoint needs none);
    // `id` as restrict_ids().
    [[nodiscard]] Arena filtered(const KeptConjuncts& keep, bool with_states, std::vector<uint32_t>& id) const;

    [[nodiscard]] std::optional<uint32_t> find_state(const Valuation& v) const;
    [[nodiscard]] bool same_input(uint32_t move, const Valuation& input) const;

    DroppableConjuncts droppable_;
    Arena base_;
    StateIndex by_valuation_;  // base_'s states by valuation
    // Per edge of base_, the droppable safeties (indices into droppable_.sys_trans) it
    // violates: CSR; per droppable safety the edges violating it, ascending: CSR; per move,
    // its edges violating none, ascending: CSR.
    PodVector<uint32_t> label_begin_, labels_;
    PodVector<uint32_t> violator_begin_, violators_;
    PodVector<uint32_t> free_begin_, free_edges_;
    std::vector<Bitset> init_satisfies_;  // per droppable initial conjunct: the states satisfying it
    uint32_t num_goals_ = 0;              // SysGoals of the spec (base_ labels every one)
};

}  // namespace gr1x
