#include "solver/state_index.h"

#include <algorithm>

namespace gr1x {

namespace {

bool packed_less(const uint64_t* a, const uint64_t* b, uint32_t words) {
    return std::lexicographical_compare(a, a + words, b, b + words);
}

}  // namespace

StateIndex::StateIndex(const Arena& arena) : sorted_(arena.num_states()) {
    for (uint32_t s = 0; s < arena.num_states(); ++s) sorted_[s] = s;
    const uint32_t words = arena.codec.words();
    const uint64_t* packed = arena.packed.data();
    std::sort(sorted_.begin(), sorted_.end(), [&](uint32_t a, uint32_t b) {
        return packed_less(packed + size_t{a} * words, packed + size_t{b} * words, words);
    });
}

std::optional<uint32_t> StateIndex::find(const Arena& arena, const int32_t* values) const {
    const uint32_t words = arena.codec.words();
    std::vector<uint64_t> key(words, 0);
    arena.codec.pack(values, key.data());
    const uint64_t* packed = arena.packed.data();
    const auto it = std::lower_bound(sorted_.begin(), sorted_.end(), key, [&](uint32_t s, const auto& k) {
        return packed_less(packed + size_t{s} * words, k.data(), words);
    });
    if (it == sorted_.end() || !std::equal(key.begin(), key.end(), packed + size_t{*it} * words)) return std::nullopt;
    return *it;
}

}  // namespace gr1x
