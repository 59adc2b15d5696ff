// Packs a valuation of some variables into machine words and back: each variable takes the
// bits of its value minus its lowest value, inside one word. A variable left out (dropped)
// takes no bits and unpacks to its lowest value.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "spec/variable.h"

namespace gr1x {

class StateCodec {
public:
    StateCodec() = default;
    // dropped[i]: variable i is left out (an empty vector drops none).
    explicit StateCodec(const std::vector<Variable>& vars, const std::vector<bool>& dropped = {});

    [[nodiscard]] uint32_t words() const { return words_; }
    [[nodiscard]] uint32_t num_vars() const { return static_cast<uint32_t>(offset_.size()); }
    [[nodiscard]] uint32_t total_bits() const { return bits_; }
    [[nodiscard]] uint32_t width(uint32_t var) const { return width_[var]; }
    [[nodiscard]] int32_t lo(uint32_t var) const { return lo_[var]; }
    // The highest value kept: the variable's, or its lowest when it is dropped.
    [[nodiscard]] int32_t hi(uint32_t var) const { return hi_[var]; }
    // values: one per variable (current slots 0..n-1); out: words() words.
    void pack(const int32_t* values, uint64_t* out) const;
    void unpack(const uint64_t* in, int32_t* values) const;

private:
    std::vector<uint32_t> offset_;
    std::vector<uint32_t> width_;
    std::vector<int32_t> lo_;
    std::vector<int32_t> hi_;
    uint32_t bits_ = 0;
    uint32_t words_ = 1;
};

}  // namespace gr1x
