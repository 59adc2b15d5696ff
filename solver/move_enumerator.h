// Enumerates the values of some slots (e.g. the environment's next inputs) that satisfy
// a list of conjuncts, given the values of the other slots they read. Backtracking over
// the slots in order; each conjunct is evaluated as soon as every slot it reads has a
// value, so a violated conjunct prunes the whole subtree. Results are cached by the
// values of the slots read but not assigned (the projection of the state that matters),
// unless the first lookups show that projection rarely repeats. A slot that a conjunct
// constrains alone (`region = r -> region' = a | region' = b`) is tried only on the values
// that conjunct allows, not over its whole domain.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <unordered_map>
#include <vector>

#include "solver/compiled_formula.h"
#include "solver/value_set.h"

namespace gr1x {

struct SlotDomain {
    int32_t lo = 0;
    int32_t hi = 1;
};

class MoveEnumerator {
public:
    // `assign`: the slots to enumerate, in order. `domains`: every slot's domain.
    MoveEnumerator(std::vector<uint32_t> assign, std::vector<CompiledFormula> conjuncts,
                   const std::vector<SlotDomain>& domains);

    // A list of solutions: count() of them, assign().size() values each.
    struct Solutions {
        const int32_t* data = nullptr;
        uint32_t count = 0;
        uint32_t width = 0;
        // Nonzero when the list came from the cache: the same id, the same list (for this
        // enumerator's lifetime).
        uint32_t id = 0;
        [[nodiscard]] const int32_t* operator[](uint32_t k) const { return data + size_t{k} * width; }
    };
    // The solutions for the current values of the input slots in `slots`. Valid until the
    // next call. The assigned slots of `slots` are overwritten (scratch).
    Solutions solutions(int32_t* slots);
    // From now on, a call that finds more than `n` solutions throws ResourceLimit(message)
    // instead of listing them (the initial states of a huge initial condition).
    void limit_solutions(uint64_t n, std::string message);
    [[nodiscard]] const std::vector<uint32_t>& assign() const { return assign_; }
    [[nodiscard]] uint64_t cache_bytes() const { return pool_.size() * sizeof(int32_t) + cache_.size() * 40; }

private:
    uint32_t search(uint32_t level, int32_t* slots, std::vector<int32_t>& out) const;
    // Drops the conjuncts the input slots already make true; false when one is already false.
    bool specialise(const int32_t* slots);
    // Sets candidates_ from the active conjuncts that constrain one slot alone.
    void narrow(const int32_t* slots);
    [[nodiscard]] bool holds_at(uint32_t level, const int32_t* slots) const;
    [[nodiscard]] uint64_t key(const int32_t* slots) const;

    std::vector<uint32_t> assign_;
    uint64_t max_solutions_ = UINT64_MAX;
    std::string limit_message_;
    mutable size_t call_begin_ = 0;  // where this call's solutions start in the output
    std::vector<SlotDomain> assign_domains_;
    std::vector<CompiledFormula> conjuncts_;
    std::vector<std::vector<uint32_t>> at_level_;  // level 0: before any slot; k: after slot k-1
    std::vector<std::vector<uint32_t>> active_;    // at_level_ less the conjuncts already true
    std::vector<bool> known_;                      // per slot: not assigned by this enumerator
    // Conjuncts `slot = value -> ...` on an input slot, by slot then value: only the bucket
    // of the slot's current value can be undecided.
    struct GuardIndex {
        uint32_t slot;
        std::unordered_map<int64_t, std::vector<uint32_t>> by_value;
    };
    std::vector<GuardIndex> guarded_;
    std::vector<uint32_t> unguarded_;  // the other conjuncts of levels >= 1
    std::vector<uint32_t> level_of_;
    std::vector<bool> alone_;  // per conjunct: reads one assigned slot, its level's
    // Per level: the values to try for its slot (narrowed by specialise()), or all.
    std::vector<ValueSet> candidates_;
    std::vector<bool> narrowed_;
    std::vector<uint32_t> key_slots_;  // inputs: slots read and not assigned
    std::vector<SlotDomain> key_domains_;
    std::vector<uint32_t> key_shift_;
    bool cacheable_ = true;
    static constexpr uint64_t kProbe = 1U << 16;  // lookups before the hit rate is judged
    uint64_t lookups_ = 0;
    uint64_t hits_ = 0;
    struct CacheEntry {
        uint32_t offset;  // in pool_
        uint32_t count;
        uint32_t id;
    };
    std::unordered_map<uint64_t, CacheEntry> cache_;
    std::vector<int32_t> pool_;
    std::vector<int32_t> scratch_;
};

}  // namespace gr1x
