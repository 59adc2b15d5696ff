#include "solver/state_table.h"

#include <algorithm>
#include <cstdlib>
#include <new>

#include "spec/invariant.h"

namespace gr1x {

void StateTable::Free::operator()(uint32_t* p) const { std::free(p); }

StateTable::StateTable(const StateCodec& codec, uint64_t max_dense)
    : codec_(codec), hashed_(codec.words()), scratch_(codec.words(), 0), scratch_values_(codec.num_vars(), 0) {
    uint64_t entries = 1;
    bool small = true;
    for (uint32_t v = 0; v < codec_.num_vars(); ++v) {
        lo_.push_back(codec_.lo(v));
        stride_.push_back(entries);
        if (codec_.width(v) == 0) continue;
        numbered_.push_back(v);
        const auto size = static_cast<uint64_t>(int64_t{codec_.hi(v)} - codec_.lo(v) + 1);
        if (entries > max_dense / size) {
            small = false;
            break;
        }
        entries *= size;
    }
    if (!small || entries > max_dense) return;
    // calloc: a large block comes as fresh zero pages that take memory only once written.
    dense_.reset(static_cast<uint32_t*>(std::calloc(entries, sizeof(uint32_t))));
    if (dense_ == nullptr) throw std::bad_alloc();
    entries_ = entries;
}

uint64_t StateTable::bytes_after(uint64_t more) const {
    if (!dense()) return hashed_.bytes_after(more);
    return entries_ * sizeof(uint32_t) + std::max(keys_.bytes(), (uint64_t{size_} + more) * codec_.words() * 8);
}

}  // namespace gr1x
