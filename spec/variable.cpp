#include "spec/variable.h"

#include <bit>

namespace gr1x {

std::optional<int32_t> Variable::value_of(std::string_view label) const {
    for (size_t i = 0; i < labels.size(); ++i)
        if (labels[i] == label) return static_cast<int32_t>(i);
    return std::nullopt;
}

std::string Variable::value_name(int32_t value) const {
    if (type == VarType::Enum && value >= 0 && static_cast<size_t>(value) < labels.size())
        return labels[static_cast<size_t>(value)];
    return std::to_string(value);
}

Variable Variable::boolean(std::string name, Player player, VarRole role) {
    Variable v;
    v.name = std::move(name);
    v.player = player;
    v.role = role;
    return v;
}

Variable Variable::integer(std::string name, Player player, int32_t lo, int32_t hi) {
    Variable v;
    v.name = std::move(name);
    v.player = player;
    v.type = VarType::Integer;
    v.lo = lo;
    v.hi = hi;
    return v;
}

Variable Variable::enumeration(std::string name, Player player, std::vector<std::string> labels, VarRole role) {
    Variable v;
    v.name = std::move(name);
    v.player = player;
    v.type = VarType::Enum;
    v.role = role;
    v.lo = 0;
    v.hi = static_cast<int32_t>(labels.size()) - 1;
    v.labels = std::move(labels);
    return v;
}

std::vector<uint32_t> variables_of(const std::vector<Variable>& vars, Player player) {
    std::vector<uint32_t> out;
    for (uint32_t i = 0; i < vars.size(); ++i)
        if (vars[i].player == player) out.push_back(i);
    return out;
}

uint32_t domain_bits(int64_t lo, int64_t hi) {
    const auto span = static_cast<uint64_t>(hi - lo);
    return hi <= lo ? 0 : static_cast<uint32_t>(std::bit_width(span));
}

}  // namespace gr1x
