#include "solver/move_product.h"

#include <algorithm>
#include <numeric>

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
    for (size_t p = 0; p < constrained; ++p) {
        const auto sol = parts_[p].solutions(slots);
        if (sol.count == 0) {
            factors_.clear();
            return false;
        }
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
    uint64_t b = 0;
    for (const auto& p : parts_) b += p.cache_bytes();
    return b;
}

void MoveProduct::set_poll(const std::function<void()>& poll) {
    for (auto& p : parts_) p.set_poll(poll);
}

}  // namespace gr1x
