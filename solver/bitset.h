// A fixed-size set of 32-bit ids as a bit vector.
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace gr1x {

class Bitset {
public:
    Bitset() = default;
    explicit Bitset(uint32_t size, bool value = false)
        : size_(size), words_((size + 63) / 64, value ? ~uint64_t{0} : 0) {
        trim();
    }

    [[nodiscard]] uint32_t size() const { return size_; }
    [[nodiscard]] bool test(uint32_t i) const { return (words_[i >> 6] >> (i & 63)) & 1U; }
    void set(uint32_t i) { words_[i >> 6] |= uint64_t{1} << (i & 63); }
    void reset(uint32_t i) { words_[i >> 6] &= ~(uint64_t{1} << (i & 63)); }
    void assign(uint32_t i, bool v) { v ? set(i) : reset(i); }
    // Adds [begin, end).
    void set_range(uint32_t begin, uint32_t end) {
        if (begin >= end) return;
        const uint32_t first = begin >> 6;
        const uint32_t last = (end - 1) >> 6;
        const uint64_t head = ~uint64_t{0} << (begin & 63);
        const uint64_t tail = ~uint64_t{0} >> (63 - ((end - 1) & 63));
        if (first == last) {
            words_[first] |= head & tail;
            return;
        }
        words_[first] |= head;
        for (uint32_t k = first + 1; k < last; ++k) words_[k] = ~uint64_t{0};
        words_[last] |= tail;
    }

    [[nodiscard]] uint64_t count() const {
        uint64_t c = 0;
        for (const uint64_t w : words_) c += static_cast<uint64_t>(std::popcount(w));
        return c;
    }
    [[nodiscard]] bool all() const { return count() == size(); }
    [[nodiscard]] bool none() const {
        for (const uint64_t w : words_)
            if (w != 0) return false;
        return true;
    }
    Bitset& operator&=(const Bitset& o) {
        for (size_t k = 0; k < words_.size(); ++k) words_[k] &= o.words_[k];
        return *this;
    }
    Bitset& operator|=(const Bitset& o) {
        for (size_t k = 0; k < words_.size(); ++k) words_[k] |= o.words_[k];
        return *this;
    }
    // Is every element of this set in `o`?
    [[nodiscard]] bool subset_of(const Bitset& o) const {
        for (size_t k = 0; k < words_.size(); ++k)
            if ((words_[k] & ~o.words_[k]) != 0) return false;
        return true;
    }
    friend bool operator==(const Bitset&, const Bitset&) = default;

    // Calls f(i) for every member, in increasing order.
    template <class F>
    void for_each(F&& f) const {
        for (size_t k = 0; k < words_.size(); ++k) {
            uint64_t w = words_[k];
            while (w != 0) {
                f(static_cast<uint32_t>(k * 64 + static_cast<size_t>(std::countr_zero(w))));
                w &= w - 1;
            }
        }
    }

    [[nodiscard]] uint64_t bytes() const { return words_.size() * sizeof(uint64_t); }

private:
    void trim() {
        if (size_ % 64 != 0 && !words_.empty()) words_.back() &= (uint64_t{1} << (size_ % 64)) - 1;
    }
    uint32_t size_ = 0;
    std::vector<uint64_t> words_;
};

}  // namespace gr1x
