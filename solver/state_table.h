// The distinct value tuples met so far (the arena's states, or its inputs), with dense
// 32-bit ids in the order they were met. A tuple is looked up by its mixed-radix number in
// an array when the product of the domains is small enough, and by its packed words in a
// hash table (PackedTable) otherwise; either way its packed words are kept.
#pragma once

#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "solver/packed_table.h"
#include "solver/pod_vector.h"
#include "solver/state_codec.h"

namespace gr1x {

class StateTable {
public:
    // `codec` packs the tuples (a variable of width 0 has one value, or is left out);
    // the array is used when it has at most `max_dense` entries.
    StateTable(const StateCodec& codec, uint64_t max_dense);

    [[nodiscard]] bool dense() const { return dense_ != nullptr; }
    [[nodiscard]] uint32_t size() const { return size_; }
    [[nodiscard]] const uint64_t* key(uint32_t id) const { return keys().data() + size_t{id} * codec_.words(); }
    [[nodiscard]] const PodVector<uint64_t>& keys() const { return dense() ? keys_ : hashed_.keys(); }
    [[nodiscard]] PodVector<uint64_t> take_keys() { return dense() ? std::move(keys_) : hashed_.take_keys(); }
    // The bytes it holds, and may hold after `more` insertions.
    [[nodiscard]] uint64_t bytes() const { return bytes_after(0); }
    [[nodiscard]] uint64_t bytes_after(uint64_t more) const;

    // The mixed-radix number of `values` restricted to the variables `vars` (dense only):
    // the numbers of disjoint variable sets add up.
    [[nodiscard]] uint64_t number(const int32_t* values, const std::vector<uint32_t>& vars) const {
        uint64_t n = 0;
        for (const uint32_t v : vars) n += static_cast<uint64_t>(int64_t{values[v]} - lo_[v]) * stride_[v];
        return n;
    }
    // The variables that count in number() (width > 0).
    [[nodiscard]] const std::vector<uint32_t>& numbered() const { return numbered_; }

    // The id of the tuple packed as `key` (hashed only), inserted if new; second: inserted.
    std::pair<uint32_t, bool> insert_packed(const uint64_t* key) {
        const auto r = hashed_.insert(key);
        size_ = hashed_.size();
        return r;
    }

    // The id of `values` (one per codec variable), inserted if new; second: inserted.
    std::pair<uint32_t, bool> insert(const int32_t* values) {
        return dense() ? insert_numbered(number(values, numbered_), values) : insert_hashed(values);
    }
    // The stride of variable v in number() (dense only; v numbered).
    [[nodiscard]] uint64_t stride(uint32_t v) const { return stride_[v]; }
    // The id of the tuple whose number() is `number` (dense only), inserted if new.
    std::pair<uint32_t, bool> insert_number(uint64_t number) {
        if (dense_[number] != 0) return {dense_[number] - 1, false};
        for (const uint32_t v : numbered_) {
            const auto size = static_cast<uint64_t>(int64_t{codec_.hi(v)} - codec_.lo(v) + 1);
            scratch_values_[v] =
                static_cast<int32_t>(int64_t{lo_[v]} + static_cast<int64_t>(number / stride_[v] % size));
        }
        return insert_numbered(number, scratch_values_.data());
    }
    // The same when number(values) is known (dense only).
    std::pair<uint32_t, bool> insert_numbered(uint64_t number, const int32_t* values) {
        uint32_t& at = dense_[number];
        if (at != 0) return {at - 1, false};
        at = size_ + 1;
        const size_t k = keys_.size();
        keys_.resize(k + codec_.words());
        codec_.pack(values, keys_.data() + k);
        return {size_++, true};
    }

private:
    std::pair<uint32_t, bool> insert_hashed(const int32_t* values) {
        codec_.pack(values, scratch_.data());
        return insert_packed(scratch_.data());
    }

    struct Free {
        void operator()(uint32_t* p) const;
    };
    StateCodec codec_;
    std::vector<int32_t> lo_;
    std::vector<uint64_t> stride_;
    std::vector<uint32_t> numbered_;
    uint64_t entries_ = 0;
    std::unique_ptr<uint32_t[], Free> dense_;  // id + 1 by number; 0: not met (zero pages until written)
    PodVector<uint64_t> keys_;                 // dense only
    PackedTable hashed_;
    std::vector<uint64_t> scratch_;
    std::vector<int32_t> scratch_values_;  // insert_number(): the tuple of a number
    uint32_t size_ = 0;
};

}  // namespace gr1x
