// Enumerates the values of some slots (e.g. the environment's next inputs) that satisfy
// a list of conjuncts, given the values of the other slots they read. Backtracking over
// the slots in order; each conjunct is evaluated as soon as every slot it reads has a
// value, so a violated conjunct prunes the whole subtree. Results are cached by the
// values of the slots read but not assigned (the projection of the state that matters),
// unless the first lookups show that projection rarely repeats (a projection of at most
// 16 bits is looked up in a table, never switched off). A slot that a conjunct
// constrains alone (`region = r -> region' = a | region' = b`) is tried only on the values
// that conjunct allows, not over its whole domain. MoveProduct (move_product.h) splits a
// conjunction into the independent parts that each get one enumerator.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <unordered_map>
#include <vector>

#include "solver/compiled_formula.h"
#include "solver/guard_index.h"
#include "solver/pod_vector.h"
#include "solver/value_set.h"
#include "spec/gr1_spec.h"

namespace gr1x {

struct SlotDomain {
    int32_t lo = 0;
    int32_t hi = 1;
};

// Every slot's domain for `spec`: its variables' current values, then their next values.
std::vector<SlotDomain> slot_domains(const Gr1Spec& spec);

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
    // The first solution that solutions() would list, found by a search that stops there
    // (the others are not listed): assign().size() values, or nullptr when there is none.
    // Valid until the next call; the assigned slots of `slots` are scratch.
    const int32_t* first(int32_t* slots);
    [[nodiscard]] const std::vector<uint32_t>& assign() const { return assign_; }
    // The slots read but not assigned (the projection that keys the cache), sorted.
    [[nodiscard]] const std::vector<uint32_t>& key_slots() const { return key_slots_; }
    [[nodiscard]] uint64_t cache_bytes() const {
        return pool_.bytes() + scratch_.bytes() + cache_.size() * 40 + direct_.capacity() * 4 +
               entries_.capacity() * 12 + first_pool_.bytes() + first_cache_.size() * 32;
    }
    // Called about every 4096 search steps and solutions, so that a caller can stop a long
    // search (it throws): limits are checked inside one enumeration, not only between them.
    void set_poll(std::function<void()> poll) { poll_ = std::move(poll); }

private:
    // Appends the solutions below `level` to `out` (only the first when stop_at_first_).
    uint32_t search(uint32_t level, int32_t* slots, PodVector<int32_t>& out);
    // The number of solutions appended to `out`: all, or at most one (first()).
    uint32_t search_from(int32_t* slots, PodVector<int32_t>& out, bool stop_at_first);
    void step() {
        if ((++steps_ & 0xfff) == 0 && poll_) poll_();
    }
    // Drops the conjuncts the input slots already make true; false when one is already false.
    bool specialise(const int32_t* slots);
    // Sets candidates_ from the active conjuncts that constrain one slot alone.
    void narrow(const int32_t* slots);
    [[nodiscard]] bool holds_at(uint32_t level, const int32_t* slots) const;
    [[nodiscard]] uint64_t key(const int32_t* slots) const;
    void make_direct();

    std::vector<uint32_t> assign_;
    std::vector<SlotDomain> assign_domains_;
    std::vector<CompiledFormula> conjuncts_;
    std::vector<std::vector<uint32_t>> at_level_;  // level 0: before any slot; k: after slot k-1
    std::vector<std::vector<uint32_t>> active_;    // at_level_ less the conjuncts already true
    std::vector<bool> known_;                      // per slot: not assigned by this enumerator
    // Conjuncts `slot = value -> ...` on an input slot, by slot then value: only the bucket
    // of the slot's current value can be undecided.
    GuardIndex guards_;  // the conjuncts of levels >= 1, by their guard over a known slot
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
    // A cache's hit rate, judged once.
    struct HitRate {
        uint64_t lookups = 0;
        uint64_t hits = 0;
        // Counts one lookup; true at the kProbe-th when fewer than half of them hit (the
        // projection hardly repeats: caching costs more than it saves).
        bool poor_after(bool hit) {
            hits += hit ? 1 : 0;
            return ++lookups == kProbe && hits * 2 < lookups;
        }
    };
    HitRate hit_rate_;
    bool stop_at_first_ = false;
    struct CacheEntry {
        uint32_t offset;  // in pool_
        uint32_t count;
        uint32_t id;
    };
    std::unordered_map<uint64_t, CacheEntry> cache_;
    // Projections of at most kDirectBits bits: entry index + 1 by key, 0 when absent; made
    // from cache_ once that holds a 64th of the keys (so that an enumerator used for a few
    // states does not clear a table of every key).
    static constexpr uint32_t kDirectBits = 16;
    uint32_t key_bits_ = 0;
    std::vector<uint32_t> direct_;
    std::vector<CacheEntry> entries_;
    PodVector<int32_t> pool_;
    PodVector<int32_t> scratch_;
    // first() on projections of more than kDirectBits bits: the first solution's offset in
    // first_pool_ by key (kNoSolution: none), judged by its own hit rate like cache_.
    static constexpr uint32_t kNoSolution = UINT32_MAX;
    std::unordered_map<uint64_t, uint32_t> first_cache_;
    PodVector<int32_t> first_pool_;
    bool first_cacheable_ = true;
    HitRate first_hit_rate_;
    std::function<void()> poll_;
    uint64_t steps_ = 0;
};

}  // namespace gr1x
