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

    // Where a kept variable's bits go: pack() is the OR of its fields over a cleared key.
    struct Field {
        uint32_t var;
        uint32_t word;
        uint32_t shift;
        int32_t lo;
    };
    // The fields of the kept variables among `vars`.
    [[nodiscard]] std::vector<Field> fields(const std::vector<uint32_t>& vars) const;
    // ORs the bits of `fields` (values[var] each) into `out`, which is not cleared.
    static void pack_fields(const std::vector<Field>& fields, const int32_t* values, uint64_t* out) {
        for (const Field& f : fields) out[f.word] |= static_cast<uint64_t>(int64_t{values[f.var]} - f.lo) << f.shift;
    }

private:
    std::vector<uint32_t> offset_;
    std::vector<uint32_t> width_;
    std::vector<int32_t> lo_;
    std::vector<int32_t> hi_;
    std::vector<Field> kept_;  // the fields of every kept variable
    uint32_t bits_ = 0;
    uint32_t words_ = 1;
};

}  // namespace gr1x
