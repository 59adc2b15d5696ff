#include "solver/move_product.h"

#include <algorithm>
#include <numeric>

#include "spec/invariant.h"

namespace gr1x {

namespace {

// Union-find over the positions of the assigned slots.
uint32_t root(std::vector<uint32_t>& parent, uint32_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
}

}  // namespace

MoveProduct::MoveProduct(const std::vector<uint32_t>& assign, const std::vector<CompiledFormula>& conjuncts,
                         const std::vector<SlotDomain>& domains) {
    const auto k = static_cast<uint32_t>(assign.size());
    std::vector<uint32_t> position(domains.size(), k);  // slot -> its position in `assign`, k when not assigned
    for (uint32_t i = 0; i < k; ++i) position[assign[i]] = i;
    std::vector<uint32_t> parent(k);
    std::iota(parent.begin(), parent.end(), 0U);
    std::vector<bool> read(k, false);
    for (const auto& c : conjuncts) {
        uint32_t first = k;
        for (const uint32_t s : c.slots()) {
            const uint32_t p = position[s];
            if (p == k) continue;
            read[p] = true;
            if (first == k)
                first = p;
            else
                parent[root(parent, p)] = root(parent, first);
        }
    }
    // Parts in the order of their first slot; each lists its slots in `assign` order.
    std::vector<uint32_t> part_of(k, k);
    std::vector<std::vector<uint32_t>> part_slots;
    for (uint32_t i = 0; i < k; ++i) {
        if (!read[i]) {
            free_.push_back(assign[i]);
            free_domains_.push_back(domains[assign[i]]);
            continue;
        }
        const uint32_t r = root(parent, i);
        if (part_of[r] == k) {
            part_of[r] = static_cast<uint32_t>(part_slots.size());
            part_slots.emplace_back();
        }
        part_slots[part_of[r]].push_back(assign[i]);
    }
    std::vector<std::vector<CompiledFormula>> part_conjuncts(part_slots.size());
    std::vector<CompiledFormula> condition;
    for (const auto& c : conjuncts) {
        uint32_t p = k;
        for (const uint32_t s : c.slots())
            if (position[s] != k) {
                p = part_of[root(parent, position[s])];
                break;
            }
        (p == k ? condition : part_conjuncts[p]).push_back(c);
    }
    for (size_t p = 0; p < part_slots.size(); ++p)
        parts_.emplace_back(part_slots[p], std::move(part_conjuncts[p]), domains);
    has_condition_ = !condition.empty();
    if (has_condition_) parts_.emplace_back(std::vector<uint32_t>{}, std::move(condition), domains);
}

bool MoveProduct::solve(int32_t* slots) {
    factors_.clear();
    solved_ = false;
    // The condition first: when it fails, no part needs searching.
    if (has_condition_ && parts_.back().solutions(slots).count == 0) return false;
    const size_t constrained = parts_.size() - (has_condition_ ? 1 : 0);
    part_solutions_.resize(constrained);
    for (size_t p = 0; p < constrained; ++p) {
        const auto sol = parts_[p].solutions(slots);
        if (sol.count == 0) {
            factors_.clear();
            return false;
        }
        part_solutions_[p] = sol;
        factors_.push_back(Factor{parts_[p].assign().data(), sol.width, sol.data, sol.count, {}});
    }
    for (size_t f = 0; f < free_.size(); ++f) {
        const SlotDomain d = free_domains_[f];
        const auto size = static_cast<uint64_t>(int64_t{d.hi} - d.lo + 1);
        factors_.push_back(
            Factor{&free_[f], 1, nullptr, static_cast<uint32_t>(std::min<uint64_t>(size, UINT32_MAX)), d});
    }
    solved_ = true;
    return true;
}

void MoveProduct::first(int32_t* slots) const {
    for (const Factor& f : factors_)
        for (uint32_t w = 0; w < f.width; ++w) slots[f.slots[w]] = f.data == nullptr ? f.domain.lo : f.data[w];
}

bool MoveProduct::solve_first(int32_t* slots) {
    factors_.clear();
    solved_ = false;
    if (has_condition_ && parts_.back().solutions(slots).count == 0) return false;
    const size_t constrained = parts_.size() - (has_condition_ ? 1 : 0);
    for (size_t p = 0; p < constrained; ++p) {
        const int32_t* row = parts_[p].first(slots);
        if (row == nullptr) return false;
        // The parts assign disjoint slots, and none reads another's: the later searches
        // leave this row in place.
        const auto& assign = parts_[p].assign();
        for (size_t w = 0; w < assign.size(); ++w) slots[assign[w]] = row[w];
    }
    for (size_t f = 0; f < free_.size(); ++f) slots[free_[f]] = free_domains_[f].lo;
    return true;
}

uint64_t MoveProduct::count() const {
    if (!solved_) return 0;
    uint64_t n = 1;
    for (const auto& f : factors_) {
        const uint64_t c = f.data == nullptr ? static_cast<uint64_t>(int64_t{f.domain.hi} - f.domain.lo + 1) : f.count;
        if (c != 0 && n > UINT64_MAX / c) return UINT64_MAX;
        n *= c;
    }
    return n;
}

uint64_t MoveProduct::cache_bytes() const {
    uint64_t b = key_pool_.bytes();
    for (const auto& p : parts_) b += p.cache_bytes();
    for (const auto& at : key_at_) b += at.capacity() * 8;
    for (const auto& k : scratch_keys_) b += k.bytes();
    return b;
}

bool MoveProduct::set_key(const std::vector<KeyTerm>& terms, uint32_t words) {
    GR1X_ASSERT(words > 0);
    for (const SlotDomain d : free_domains_)
        if (static_cast<uint64_t>(int64_t{d.hi} - d.lo + 1) > kMaxFreeValues) return false;
    words_ = words;
    std::vector<const KeyTerm*> by_slot;
    for (const KeyTerm& t : terms) {
        if (t.slot >= by_slot.size()) by_slot.resize(size_t{t.slot} + 1, nullptr);
        by_slot[t.slot] = &t;
    }
    const auto term_of = [&](uint32_t slot) {
        KeyTerm t{slot, 0, 0, 0};
        if (slot < by_slot.size() && by_slot[slot] != nullptr) t = *by_slot[slot];
        GR1X_ASSERT(t.mult == 0 || t.word < words);
        return t;
    };
    const size_t constrained = parts_.size() - (has_condition_ ? 1 : 0);
    part_terms_.assign(constrained, {});
    for (size_t p = 0; p < constrained; ++p)
        for (const uint32_t slot : parts_[p].assign()) part_terms_[p].push_back(term_of(slot));
    free_terms_.clear();
    for (const uint32_t slot : free_) free_terms_.push_back(term_of(slot));
    key_at_.assign(constrained, {});
    key_pool_ = {};
    scratch_keys_.assign(constrained + free_.size(), {});
    for (size_t f = 0; f < free_.size(); ++f) {
        const KeyTerm& t = free_terms_[f];
        const SlotDomain d = free_domains_[f];
        auto& keys = scratch_keys_[constrained + f];
        keys.assign(static_cast<size_t>(int64_t{d.hi} - d.lo + 1) * words, 0);
        if (t.mult == 0) continue;
        for (int64_t v = d.lo; v <= d.hi; ++v)
            keys[static_cast<size_t>(v - d.lo) * words + t.word] = static_cast<uint64_t>(v - t.lo) * t.mult;
    }
    acc_.assign((constrained + free_.size() + 1) * size_t{words}, 0);
    return true;
}

namespace {

// Appends the keys of `count` rows of `width` values (`terms` per column) to `out`.
void append_row_keys(const int32_t* data, uint32_t count, const std::vector<MoveProduct::KeyTerm>& terms,
                     uint32_t words, PodVector<uint64_t>& out) {
    const size_t width = terms.size();
    for (uint32_t r = 0; r < count; ++r) {
        const size_t at = out.size();
        out.resize(at + words, 0);
        for (size_t w = 0; w < width; ++w) {
            const auto& t = terms[w];
            if (t.mult != 0) out[at + t.word] += static_cast<uint64_t>(int64_t{data[r * width + w]} - t.lo) * t.mult;
        }
    }
}

}  // namespace

void MoveProduct::prepare_keys(const uint64_t* base) {
    const size_t constrained = part_terms_.size();
    GR1X_ASSERT(words_ > 0 && acc_.size() == (factors_.size() + 1) * size_t{words_});
    std::copy(base, base + words_, acc_.begin());
    visited_.clear();
    // Offsets first: key_pool_ may move while later parts append to it.
    std::vector<size_t>& offset = key_offset_;
    offset.assign(factors_.size(), SIZE_MAX);
    for (size_t k = 0; k < factors_.size(); ++k) {
        if (k >= constrained) continue;  // set_key() computed them
        const auto& sol = part_solutions_[k];
        if (sol.id == 0) {
            scratch_keys_[k].clear();
            append_row_keys(sol.data, sol.count, part_terms_[k], words_, scratch_keys_[k]);
            continue;
        }
        auto& at = key_at_[k];
        if (sol.id >= at.size()) at.resize(size_t{sol.id} + 1, 0);
        if (at[sol.id] == 0) {
            at[sol.id] = key_pool_.size() + 1;
            append_row_keys(sol.data, sol.count, part_terms_[k], words_, key_pool_);
        }
        offset[k] = at[sol.id] - 1;
    }
    factor_keys_.resize(factors_.size());
    for (size_t k = 0; k < factors_.size(); ++k) {
        factor_keys_[k] = offset[k] == SIZE_MAX ? scratch_keys_[k].data() : key_pool_.data() + offset[k];
        if (factors_[k].count != 1) {
            visited_.push_back(static_cast<uint32_t>(k));
            continue;
        }
        for (uint32_t w = 0; w < words_; ++w) acc_[w] += factor_keys_[k][w];
    }
}

void MoveProduct::set_poll(const std::function<void()>& poll) {
    for (auto& p : parts_) p.set_poll(poll);
}

}  // namespace gr1x
