#include "solver/state_codec.h"

#include <algorithm>
#include <bit>

#include "spec/invariant.h"

namespace gr1x {

StateCodec::StateCodec(const std::vector<Variable>& vars, const std::vector<bool>& dropped) {
    for (size_t i = 0; i < vars.size(); ++i) {
        const Variable& v = vars[i];
        const bool kept = i >= dropped.size() || !dropped[i];
        const uint32_t w = kept ? domain_bits(v.lo, v.hi) : 0;
        // Keep every variable inside one word.
        if (w > 0 && bits_ / 64 != (bits_ + w - 1) / 64) bits_ = (bits_ / 64 + 1) * 64;
        offset_.push_back(bits_);
        width_.push_back(w);
        lo_.push_back(v.lo);
        hi_.push_back(kept ? v.hi : v.lo);
        bits_ += w;
    }
    words_ = std::max(1U, (bits_ + 63) / 64);
    std::vector<uint32_t> all(vars.size());
    for (uint32_t i = 0; i < all.size(); ++i) all[i] = i;
    kept_ = fields(all);
}

std::vector<StateCodec::Field> StateCodec::fields(const std::vector<uint32_t>& vars) const {
    std::vector<Field> out;
    for (const uint32_t v : vars)
        if (width_.at(v) > 0) out.push_back(Field{v, offset_[v] / 64, offset_[v] % 64, lo_[v]});
    return out;
}

void StateCodec::pack(const int32_t* values, uint64_t* out) const {
    std::fill(out, out + words_, 0);
#ifdef GR1X_ASSERTIONS
    for (const Field& f : kept_) GR1X_ASSERT(values[f.var] >= lo_[f.var] && values[f.var] <= hi_[f.var]);
#endif
    pack_fields(kept_, values, out);
}

void StateCodec::unpack(const uint64_t* in, int32_t* values) const {
    for (size_t i = 0; i < offset_.size(); ++i) {
        if (width_[i] == 0) {
            values[i] = lo_[i];
            continue;
        }
        const uint64_t mask = width_[i] == 64 ? ~uint64_t{0} : (uint64_t{1} << width_[i]) - 1;
        const uint64_t u = (in[offset_[i] / 64] >> (offset_[i] % 64)) & mask;
        values[i] = static_cast<int32_t>(static_cast<int64_t>(u) + lo_[i]);
        GR1X_ASSERT(values[i] <= hi_[i]);
    }
}

}  // namespace gr1x
