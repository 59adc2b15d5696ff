// An append-only set of fixed-width packed keys with dense 32-bit ids (open addressing).
#pragma once

#include <cstdint>
#include <limits>
#include <utility>

#include "solver/pod_vector.h"

namespace gr1x {

class PackedTable {
public:
    explicit PackedTable(uint32_t words) : words_(words), slots_(1024, kEmpty) {}

    [[nodiscard]] uint32_t size() const { return size_; }
    [[nodiscard]] uint32_t words() const { return words_; }
    [[nodiscard]] const uint64_t* key(uint32_t id) const { return keys_.data() + size_t{id} * words_; }
    [[nodiscard]] const PodVector<uint64_t>& keys() const { return keys_; }
    [[nodiscard]] PodVector<uint64_t> take_keys() { return std::move(keys_); }
    [[nodiscard]] uint64_t bytes() const { return keys_.bytes() + slots_.bytes(); }
    // The bytes it may hold after `more` insertions (the table doubles when half full, and
    // holds the old table while it rehashes).
    [[nodiscard]] uint64_t bytes_after(uint64_t more) const {
        uint64_t slots = slots_.size();
        uint64_t peak = 0;
        while ((uint64_t{size_} + more) * 2 >= slots) {
            peak = std::max(peak, slots * 4 * 3);  // old and new slot arrays at once
            slots *= 2;
        }
        return std::max(peak, slots * 4) + (uint64_t{size_} + more) * words_ * 8;
    }

    // The id of `key`, inserting it if new; second is true when it was inserted.
    std::pair<uint32_t, bool> insert(const uint64_t* key) {
        if (uint64_t{size_} * 2 >= slots_.size()) grow();
        const size_t mask = slots_.size() - 1;
        for (size_t i = hash(key) & mask;; i = (i + 1) & mask) {
            const uint32_t id = slots_[i];
            if (id == kEmpty) {
                slots_[i] = size_;
                keys_.insert(keys_.end(), key, key + words_);
                return {size_++, true};
            }
            if (equal(id, key)) return {id, false};
        }
    }

    // The id of `key`, or kEmpty.
    [[nodiscard]] uint32_t find(const uint64_t* key) const {
        const size_t mask = slots_.size() - 1;
        for (size_t i = hash(key) & mask;; i = (i + 1) & mask) {
            const uint32_t id = slots_[i];
            if (id == kEmpty || equal(id, key)) return id;
        }
    }

    static constexpr uint32_t kEmpty = std::numeric_limits<uint32_t>::max();

private:
    [[nodiscard]] uint64_t hash(const uint64_t* key) const {
        uint64_t h = 0x9e3779b97f4a7c15ULL;
        for (uint32_t w = 0; w < words_; ++w) {
            h ^= key[w] + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
            h *= 0xff51afd7ed558ccdULL;
            h ^= h >> 33;
        }
        return h;
    }
    [[nodiscard]] bool equal(uint32_t id, const uint64_t* key) const {
        const uint64_t* k = keys_.data() + size_t{id} * words_;
        for (uint32_t w = 0; w < words_; ++w)
            if (k[w] != key[w]) return false;
        return true;
    }
    void grow() {
        PodVector<uint32_t> bigger(slots_.size() * 2, kEmpty);
        const size_t mask = bigger.size() - 1;
        for (uint32_t id = 0; id < size_; ++id) {
            size_t i = hash(key(id)) & mask;
            while (bigger[i] != kEmpty) i = (i + 1) & mask;
            bigger[i] = id;
        }
        slots_.swap(bigger);
    }

    uint32_t words_;
    uint32_t size_ = 0;
    PodVector<uint64_t> keys_;
    PodVector<uint32_t> slots_;
};

}  // namespace gr1x
