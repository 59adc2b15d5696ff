// The solutions of a conjunction over some slots (a player's next values), kept as the
// product of the solutions of its independent parts: conjuncts that share an assigned
// slot are one part, searched by one MoveEnumerator with its own cache (keyed by the few
// slots that part reads); a slot that no conjunct reads ranges over its whole domain; the
// conjuncts that read no assigned slot are a condition. The product is never listed:
// for_each visits it, so that its size costs no memory.
#pragma once

#include <algorithm>
#include <cstdint>
#include <functional>
#include <vector>

#include "solver/move_enumerator.h"

namespace gr1x {

class MoveProduct {
public:
    MoveProduct() = default;
    // `assign`: the slots to enumerate. `domains`: every slot's domain.
    MoveProduct(const std::vector<uint32_t>& assign, const std::vector<CompiledFormula>& conjuncts,
                const std::vector<SlotDomain>& domains);

    // One factor of the product: the solutions of a part over its slots, or (free) a slot's
    // whole domain.
    struct Factor {
        const uint32_t* slots = nullptr;  // the slots it assigns
        uint32_t width = 0;
        const int32_t* data = nullptr;  // count rows of width values; nullptr when free
        uint32_t count = 0;
        SlotDomain domain;  // free only
    };

    // Computes the factors for the current values of the other slots in `slots` (the
    // assigned slots are scratch). False when there is no solution.
    bool solve(int32_t* slots);
    [[nodiscard]] const std::vector<Factor>& factors() const { return factors_; }
    // The number of solutions of the last solve(), saturated at 2^64 - 1.
    [[nodiscard]] uint64_t count() const;
    // Sets the assigned slots of `slots` to each solution of the last solve() in turn and
    // calls f() (which may throw to stop).
    template <class F>
    void for_each(int32_t* slots, F&& f) const {
        if (!solved_) return;
        if (factors_.empty()) {
            f();
            return;
        }
        visit(0, slots, f);
    }
    // Sets the assigned slots of `slots` to one solution of the last solve() (which succeeded).
    void first(int32_t* slots) const;
    // Sets the assigned slots of `slots` to the solution that solve() then first() would
    // give, searching each part only up to its first solution; false when there is none.
    // Forgets the last solve() (for_each visits nothing until the next).
    bool solve_first(int32_t* slots);

    // A key linear in the assigned slots: key[word] += (value - lo) * mult for each term
    // (a mixed-radix number, or bit fields packed by StateCodec). A slot without a term
    // adds nothing.
    struct KeyTerm {
        uint32_t slot;
        uint32_t word;
        uint64_t mult;
        int32_t lo;
    };
    // Sets the key that for_each_key() computes (`words` words, at least 1). False, and no
    // key, when a free slot has more than kMaxFreeValues values (its keys would be listed).
    bool set_key(const std::vector<KeyTerm>& terms, uint32_t words);
    static constexpr uint64_t kMaxFreeValues = uint64_t{1} << 16;
    // Calls f(key) for each solution of the last solve(), key = `base` plus the solution's
    // part of the key (set_key), in for_each()'s order; the slots are not written. Each
    // row's part is computed once per cached solution list. Pre: set_key() returned true.
    template <class F>
    void for_each_key(const uint64_t* base, F&& f) {
        if (!solved_) return;
        prepare_keys(base);
        if (visited_.empty()) {
            f(static_cast<const uint64_t*>(acc_.data()));
            return;
        }
        visit_key(0, f);
    }
    // The number of independent parts (constrained and free), the condition not counted.
    [[nodiscard]] size_t parts() const { return parts_.size() - (has_condition_ ? 1 : 0) + free_.size(); }
    [[nodiscard]] uint64_t cache_bytes() const;
    void set_poll(const std::function<void()>& poll);

private:
    template <class F>
    void visit(size_t k, int32_t* slots, F& f) const {
        const Factor& fa = factors_[k];
        const bool last = k + 1 == factors_.size();
        if (fa.data == nullptr) {
            for (int64_t v = fa.domain.lo; v <= fa.domain.hi; ++v) {
                slots[fa.slots[0]] = static_cast<int32_t>(v);
                last ? f() : visit(k + 1, slots, f);
            }
            return;
        }
        for (uint32_t r = 0; r < fa.count; ++r) {
            const int32_t* row = fa.data + size_t{r} * fa.width;
            for (uint32_t w = 0; w < fa.width; ++w) slots[fa.slots[w]] = row[w];
            last ? f() : visit(k + 1, slots, f);
        }
    }

    // Per factor of the last solve(): its rows' parts of the key (count x words_); the
    // factors of one row added to `base` in acc_, the others listed in visited_.
    void prepare_keys(const uint64_t* base);
    // Level k of the product over visited_.
    template <class F>
    void visit_key(size_t k, F& f) {
        const uint32_t count = factors_[visited_[k]].count;
        const uint64_t* keys = factor_keys_[visited_[k]];
        const bool last = k + 1 == visited_.size();
        if (words_ == 1) {  // the usual key: one word
            uint64_t* out = acc_.data() + k + 1;
            const uint64_t in = out[-1];
            if (last) {
                for (uint32_t r = 0; r < count; ++r) {
                    *out = in + keys[r];
                    f(static_cast<const uint64_t*>(out));
                }
            } else {
                for (uint32_t r = 0; r < count; ++r) {
                    *out = in + keys[r];
                    visit_key(k + 1, f);
                }
            }
            return;
        }
        const uint64_t* in = acc_.data() + k * words_;
        uint64_t* out = acc_.data() + (k + 1) * words_;
        for (uint32_t r = 0; r < count; ++r) {
            for (uint32_t w = 0; w < words_; ++w) out[w] = in[w] + keys[size_t{r} * words_ + w];
            last ? f(static_cast<const uint64_t*>(out)) : visit_key(k + 1, f);
        }
    }

    std::vector<MoveEnumerator> parts_;  // one per constrained part, then (last) the condition
    bool has_condition_ = false;
    std::vector<uint32_t> free_;  // slots no conjunct reads
    std::vector<SlotDomain> free_domains_;
    std::vector<Factor> factors_;
    bool solved_ = false;
    // set_key(): per constrained part, per slot it assigns, its term (mult 0: none); per free
    // slot its term.
    uint32_t words_ = 0;
    std::vector<std::vector<KeyTerm>> part_terms_;
    std::vector<KeyTerm> free_terms_;
    // Per constrained part, by cached solution id: the offset of its rows' keys in key_pool_
    // + 1 (0: not computed).
    std::vector<std::vector<uint64_t>> key_at_;
    PodVector<uint64_t> key_pool_;
    std::vector<PodVector<uint64_t>> scratch_keys_;          // per factor: rows' keys not cached
    std::vector<const uint64_t*> factor_keys_;               // per factor of the last solve()
    std::vector<uint32_t> visited_;                          // the factors of more than one row
    std::vector<size_t> key_offset_;                         // prepare_keys(): per factor, in key_pool_
    std::vector<MoveEnumerator::Solutions> part_solutions_;  // per constrained part, of the last solve()
    std::vector<uint64_t> acc_;                              // (factors + 1) x words_ partial keys
};

}  // namespace gr1x
