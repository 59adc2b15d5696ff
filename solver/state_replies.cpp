#include "solver/state_replies.h"

namespace gr1x {

namespace {

std::vector<CompiledFormula> compile(const Gr1Spec& spec, std::initializer_list<Part> parts) {
    std::vector<CompiledFormula> out;
    for (const Part p : parts)
        for (auto& f : compile_part(spec, p)) out.push_back(std::move(f));
    return out;
}

}  // namespace

StateReplies::StateReplies(const Gr1Spec& spec)
    : n_(static_cast<uint32_t>(spec.variables.size())),
      env_vars_(variables_of(spec.variables, Player::Env)),
      sys_vars_(variables_of(spec.variables, Player::Sys)),
      env_trans_(compile(spec, {Part::EnvTrans})),
      replies_(next_slots(sys_vars_, n_), compile(spec, {Part::SysTrans}), slot_domains(spec)),
      initial_(sys_vars_, compile(spec, {Part::EnvInit, Part::SysInit}), slot_domains(spec)) {}

std::optional<std::vector<Valuation>> StateReplies::successors(const Valuation& state, const Valuation& input) {
    std::vector<int32_t> slots(2 * size_t{n_}, 0);
    for (uint32_t v = 0; v < n_; ++v) slots[v] = state.at(v);
    for (const uint32_t v : env_vars_) slots[n_ + v] = input.at(v);
    for (const auto& f : env_trans_)
        if (!f.eval(slots.data())) return std::nullopt;
    return states(replies_.solutions(slots.data()), input);
}

std::vector<Valuation> StateReplies::states(const MoveEnumerator::Solutions& sol, const Valuation& input) const {
    std::vector<Valuation> out;
    for (uint32_t j = 0; j < sol.count; ++j) {
        Valuation v(n_, 0);
        for (const uint32_t e : env_vars_) v[e] = input[e];
        for (size_t k = 0; k < sys_vars_.size(); ++k) v[sys_vars_[k]] = sol[j][k];
        out.push_back(std::move(v));
    }
    return out;
}

std::vector<Valuation> StateReplies::starts(const Valuation& input) {
    std::vector<int32_t> slots(2 * size_t{n_}, 0);
    for (const uint32_t v : env_vars_) slots[v] = input.at(v);
    return states(initial_.solutions(slots.data()), input);
}

}  // namespace gr1x
