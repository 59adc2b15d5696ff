#include "solver/move_enumerator.h"

#include <algorithm>
#include <bit>
#include <cstddef>

namespace gr1x {

std::vector<SlotDomain> slot_domains(const Gr1Spec& spec) {
    std::vector<SlotDomain> d;
    for (int copy = 0; copy < 2; ++copy)
        for (const auto& v : spec.variables) d.push_back({v.lo, v.hi});
    return d;
}

namespace {
uint32_t width(const SlotDomain& d) { return domain_bits(d.lo, d.hi); }
}  // namespace

MoveEnumerator::MoveEnumerator(std::vector<uint32_t> assign, std::vector<CompiledFormula> conjuncts,
                               const std::vector<SlotDomain>& domains)
    : assign_(std::move(assign)), conjuncts_(std::move(conjuncts)), at_level_(assign_.size() + 1) {
    for (const uint32_t s : assign_) assign_domains_.push_back(domains[s]);
    for (uint32_t c = 0; c < conjuncts_.size(); ++c) {
        uint32_t level = 0;
        for (const uint32_t s : conjuncts_[c].slots()) {
            const auto it = std::find(assign_.begin(), assign_.end(), s);
            if (it != assign_.end()) {
                level = std::max(level, static_cast<uint32_t>(it - assign_.begin()) + 1);
            } else if (std::find(key_slots_.begin(), key_slots_.end(), s) == key_slots_.end()) {
                key_slots_.push_back(s);
            }
        }
        at_level_[level].push_back(c);
    }
    std::sort(key_slots_.begin(), key_slots_.end());
    known_.assign(domains.size(), true);
    for (const uint32_t s : assign_) known_[s] = false;
    active_ = at_level_;
    level_of_.assign(conjuncts_.size(), 0);
    for (uint32_t level = 1; level < at_level_.size(); ++level) {
        for (const uint32_t c : at_level_[level]) {
            level_of_[c] = level;
            guards_.add(c, conjuncts_[c], [&](uint32_t slot) { return known_[slot]; });
        }
    }
    alone_.assign(conjuncts_.size(), false);
    for (uint32_t level = 1; level < at_level_.size(); ++level) {
        for (const uint32_t c : at_level_[level]) {
            const auto& read = conjuncts_[c].slots();
            alone_[c] = std::count_if(read.begin(), read.end(), [&](uint32_t s) { return !known_[s]; }) == 1;
        }
    }
    candidates_.assign(assign_.size(), ValueSet::all());
    narrowed_.assign(assign_.size(), false);
    uint32_t bits = 0;
    for (const uint32_t s : key_slots_) {
        key_domains_.push_back(domains[s]);
        key_shift_.push_back(bits);
        bits += width(domains[s]);
    }
    cacheable_ = first_cacheable_ = bits <= 64;
    key_bits_ = bits;
}

// Pre: cacheable_, key_bits_ <= kDirectBits, direct_ empty. Post: direct_ and entries_
// hold cache_'s entries (entries_[id - 1] has id), cache_ is empty.
void MoveEnumerator::make_direct() {
    direct_.assign(size_t{1} << key_bits_, 0);
    entries_.resize(cache_.size());
    for (const auto& [k, e] : cache_) {
        entries_[e.id - 1] = e;
        direct_[k] = e.id;
    }
    cache_ = {};
}

bool MoveEnumerator::specialise(const int32_t* slots) {
    for (auto& a : active_) a.clear();
    auto consider = [&](uint32_t c) {
        const uint8_t v = conjuncts_[c].eval3(slots, known_);
        if (v == 2) active_[level_of_[c]].push_back(c);
        return v != 0;
    };
    if (!guards_.for_each(slots, consider)) return false;
    for (auto& a : active_) std::sort(a.begin(), a.end());
    narrow(slots);
    return true;
}

void MoveEnumerator::narrow(const int32_t* slots) {
    for (uint32_t k = 0; k < assign_.size(); ++k) {
        candidates_[k] = ValueSet::all();
        narrowed_[k] = false;
        for (const uint32_t c : active_[k + 1]) {
            if (!alone_[c]) continue;
            const SlotDomain d = assign_domains_[k];
            const auto v = conjuncts_[c].values_of(assign_[k], slots, d.lo, d.hi);
            if (!v) continue;
            candidates_[k] = candidates_[k] & v->set;
            narrowed_[k] = true;
        }
    }
}

bool MoveEnumerator::holds_at(uint32_t level, const int32_t* slots) const {
    for (const uint32_t c : active_[level])
        if (!conjuncts_[c].eval(slots)) return false;
    return true;
}

uint32_t MoveEnumerator::search(uint32_t level, int32_t* slots, PodVector<int32_t>& out) {
    step();
    if (level == 0) {
        for (const uint32_t c : at_level_[0])
            if (!conjuncts_[c].eval(slots)) return 0;
    } else if (!holds_at(level, slots)) {
        return 0;
    }
    if (level == assign_.size()) {
        for (const uint32_t s : assign_) out.push_back(slots[s]);
        return 1;
    }
    const SlotDomain d = assign_domains_[level];
    const ValueSet& only = candidates_[level];
    uint32_t found = 0;
    if (narrowed_[level] && !only.complement) {
        for (const int32_t v : only.values) {
            if (v < d.lo || v > d.hi) continue;
            slots[assign_[level]] = v;
            found += search(level + 1, slots, out);
            if (found != 0 && stop_at_first_) return found;
        }
        return found;
    }
    // 64-bit: the domain may end at INT32_MAX.
    for (int64_t v = d.lo; v <= d.hi; ++v) {
        if (narrowed_[level] && !only.contains(static_cast<int32_t>(v))) continue;
        slots[assign_[level]] = static_cast<int32_t>(v);
        found += search(level + 1, slots, out);
        if (found != 0 && stop_at_first_) return found;
    }
    return found;
}

uint32_t MoveEnumerator::search_from(int32_t* slots, PodVector<int32_t>& out, bool stop_at_first) {
    stop_at_first_ = stop_at_first;  // set on every call: a poll may have thrown out of the last
    if (!specialise(slots)) return 0;
    const uint32_t found = search(0, slots, out);
    GR1X_ASSERT(!stop_at_first || found <= 1);
    return found;
}

uint64_t MoveEnumerator::key(const int32_t* slots) const {
    uint64_t k = 0;
    for (size_t i = 0; i < key_slots_.size(); ++i)
        if (key_shift_[i] < 64)
            k |= static_cast<uint64_t>(static_cast<int64_t>(slots[key_slots_[i]]) - key_domains_[i].lo)
                 << key_shift_[i];
    return k;
}

MoveEnumerator::Solutions MoveEnumerator::solutions(int32_t* slots) {
    const auto width = static_cast<uint32_t>(assign_.size());
    if (direct_.empty() && cacheable_ && key_bits_ <= kDirectBits && 64 * cache_.size() >= (size_t{1} << key_bits_))
        make_direct();
    if (!direct_.empty()) {
        const uint64_t k = key(slots);
        GR1X_ASSERT(k < direct_.size());
        uint32_t& at = direct_[k];
        if (at == 0) {
            const auto offset = static_cast<uint32_t>(pool_.size());
            const uint32_t count = search_from(slots, pool_, false);
            entries_.push_back(CacheEntry{offset, count, static_cast<uint32_t>(entries_.size() + 1)});
            at = static_cast<uint32_t>(entries_.size());
        }
        const CacheEntry& e = entries_[at - 1];
        return {pool_.data() + e.offset, e.count, width, e.id};
    }
    if (!cacheable_) {
        scratch_.clear();
        const uint32_t count = search_from(slots, scratch_, false);
        return {scratch_.data(), count, width};
    }
    const uint64_t k = key(slots);
    auto it = cache_.find(k);
    if (hit_rate_.poor_after(it != cache_.end()) && key_bits_ > kDirectBits) {
        cacheable_ = false;
        cache_ = {};
        pool_ = {};
        return solutions(slots);
    }
    if (it == cache_.end()) {
        const auto offset = static_cast<uint32_t>(pool_.size());
        const uint32_t count = search_from(slots, pool_, false);
        const auto id = static_cast<uint32_t>(cache_.size() + 1);
        it = cache_.emplace(k, CacheEntry{offset, count, id}).first;
    }
    return {pool_.data() + it->second.offset, it->second.count, width, it->second.id};
}

const int32_t* MoveEnumerator::first(int32_t* slots) {
    if (!direct_.empty() || (cacheable_ && key_bits_ <= kDirectBits)) {  // whole lists, by a table
        const Solutions s = solutions(slots);
        return s.count == 0 ? nullptr : s[0];
    }
    if (!first_cacheable_) {
        scratch_.clear();
        return search_from(slots, scratch_, true) == 0 ? nullptr : scratch_.data();
    }
    const uint64_t k = key(slots);
    auto it = first_cache_.find(k);
    if (first_hit_rate_.poor_after(it != first_cache_.end())) {
        first_cacheable_ = false;
        first_cache_ = {};
        first_pool_ = {};
        return first(slots);
    }
    if (it == first_cache_.end()) {
        const auto offset = static_cast<uint32_t>(first_pool_.size());
        const bool found = search_from(slots, first_pool_, true) != 0;
        it = first_cache_.emplace(k, found ? offset : kNoSolution).first;
    }
    return it->second == kNoSolution ? nullptr : first_pool_.data() + it->second;
}

}  // namespace gr1x
