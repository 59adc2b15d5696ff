#include "spec/slugs/prefix_names.h"

#include "spec/slugs/integer_bits.h"

namespace gr1x::slugs {

PrefixNames::PrefixNames(const std::vector<Variable>& vars) : vars_(vars) {
    for (uint32_t i = 0; i < vars.size(); ++i) {
        const Variable& v = vars[i];
        if (v.type == VarType::Boolean) {
            names_.emplace(v.name, Entry{i, false, 0});
            continue;
        }
        if (int64_t{v.hi} - v.lo + 1 > kMaxBitDecodedDomain) continue;
        const uint32_t nb = domain_bits(v.lo, v.hi);
        for (uint32_t k = 0; k < nb; ++k) names_.emplace(bit_name(v, k), Entry{i, true, k});
    }
}

ResolvedName PrefixNames::resolve(std::string_view token, Section s) {
    const bool next = token.size() > 1 && token.back() == '\'';
    const auto it = names_.find(std::string(next ? token.substr(0, token.size() - 1) : token));
    ResolvedName out;
    if (it == names_.end()) return out;
    const Entry& e = it->second;
    if (auto why = disallowed_variable(s, vars_[e.var], next)) {
        out.status = ResolvedName::Status::NotAllowed;
        out.reason = *why;
        return out;
    }
    out.status = ResolvedName::Status::Found;
    const VarRef ref{e.var, next};
    if (!e.is_bit) {
        out.formula = Formula::atom(ref);
        return out;
    }
    auto [slot, fresh] = bits_.try_emplace({e.var, next, e.bit});
    if (fresh) {
        slot->second.formula = bit_formula(ref, vars_[e.var], e.bit);
        slot->second.size = tree_size(slot->second.formula);
    }
    out.formula = slot->second.formula;
    out.size = slot->second.size;
    return out;
}

bool PrefixNames::is_boolean(std::string_view token) const {
    const bool next = token.size() > 1 && token.back() == '\'';
    const auto it = names_.find(std::string(next ? token.substr(0, token.size() - 1) : token));
    return it != names_.end() && !it->second.is_bit;
}

}  // namespace gr1x::slugs
