#include "solver/state_replies.h"

namespace gr1x {

namespace {

std::vector<CompiledFormula> compile(const Gr1Spec& spec, std::initializer_list<Part> parts) {
    std::vector<CompiledFormula> out;
    const auto n = static_cast<uint32_t>(spec.variables.size());
    for (const Part p : parts)
        for (const auto& c : spec.part(p)) out.emplace_back(c.formula, n);
    return out;
}

std::vector<SlotDomain> domains(const Gr1Spec& spec) {
    std::vector<SlotDomain> d;
    for (int copy = 0; copy < 2; ++copy)
        for (const auto& v : spec.variables) d.push_back({v.lo, v.hi});
    return d;
}

std::vector<uint32_t> shifted(std::vector<uint32_t> vars, uint32_t by) {
    for (uint32_t& v : vars) v += by;
    return vars;
}

}  // namespace

StateReplies::StateReplies(const Gr1Spec& spec)
    : n_(static_cast<uint32_t>(spec.variables.size())),
      env_vars_(variables_of(spec.variables, Player::Env)),
      sys_vars_(variables_of(spec.variables, Player::Sys)),
      env_trans_(compile(spec, {Part::EnvTrans})),
      replies_(shifted(sys_vars_, n_), compile(spec, {Part::SysTrans}), domains(spec)),
      initial_(sys_vars_, compile(spec, {Part::EnvInit, Part::SysInit}), domains(spec)) {}

std::optional<std::vector<Valuation>> StateReplies::successors(const Valuation& state, const Valuation& input) {
    std::vector<int32_t> slots(2 * size_t{n_}, 0);
    for (uint32_t v = 0; v < n_; ++v) slots[v] = state.at(v);
    for (const uint32_t v : env_vars_) slots[n_ + v] = input.at(v);
    for (const auto& f : env_trans_)
        if (!f.eval(slots.data())) return std::nullopt;
    const MoveEnumerator::Solutions sol = replies_.solutions(slots.data());
    std::vector<Valuation> out;
    for (uint32_t j = 0; j < sol.count; ++j) {
        Valuation next(n_, 0);
        for (const uint32_t v : env_vars_) next[v] = input[v];
        for (size_t k = 0; k < sys_vars_.size(); ++k) next[sys_vars_[k]] = sol[j][k];
        out.push_back(std::move(next));
    }
    return out;
}

std::vector<Valuation> StateReplies::starts(const Valuation& input) {
    std::vector<int32_t> slots(2 * size_t{n_}, 0);
    for (const uint32_t v : env_vars_) slots[v] = input.at(v);
    const MoveEnumerator::Solutions sol = initial_.solutions(slots.data());
    std::vector<Valuation> out;
    for (uint32_t j = 0; j < sol.count; ++j) {
        Valuation start(n_, 0);
        for (const uint32_t v : env_vars_) start[v] = input[v];
        for (size_t k = 0; k < sys_vars_.size(); ++k) start[sys_vars_[k]] = sol[j][k];
        out.push_back(std::move(start));
    }
    return out;
}

}  // namespace gr1x
