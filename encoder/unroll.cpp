#include "encoder/unroll.h"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "solver/lost_states.h"

namespace gr1x::encoder {

std::vector<GroupId> add_safety_groups(Cnf& cnf, const Gr1Spec& spec, const UnrollOptions& options) {
    const auto& conjuncts = spec.part(Part::SysTrans);
    std::vector<GroupId> groups;
    groups.reserve(conjuncts.size());
    for (uint32_t i = 0; i < conjuncts.size(); ++i) {
        const Provenance& p = conjuncts[i].provenance;
        const bool hard =
            std::find(options.hard_origins.begin(), options.hard_origins.end(), p.origin) != options.hard_origins.end();
        groups.push_back(hard ? kHard : cnf.add_group(p, i));
    }
    return groups;
}

std::vector<uint32_t> conjuncts_of(const Cnf& cnf, const std::vector<GroupId>& groups) {
    std::vector<uint32_t> out;
    out.reserve(groups.size());
    for (const GroupId g : groups) out.push_back(cnf.group(g).conjunct);
    return out;
}

std::vector<std::optional<Formula>> lost_reply_closures(const Gr1Spec& spec) {
    std::vector<Formula> env_now;
    for (const auto& c : spec.part(Part::EnvTrans)) env_now.push_back(current_state_part(c.formula));
    const Formula env_moves = Formula::conj(std::move(env_now));
    std::vector<std::optional<Formula>> out;
    for (const auto& c : spec.part(Part::SysTrans)) {
        const Formula now = current_state_part(c.formula);
        out.push_back(now.is_true() ? std::nullopt : std::optional<Formula>(Formula::negate(env_moves) | now));
    }
    return out;
}

Formula system_goal(const Gr1Spec& spec, uint32_t k) {
    const auto& goals = spec.part(Part::SysGoals);
    if (goals.empty() && k == 0) return Formula::constant(true);
    if (k >= goals.size())
        throw std::out_of_range("system goal " + std::to_string(k) + " does not exist (the spec has " +
                                std::to_string(goals.size()) + ")");
    return goals[k].formula;
}

Unrolling unroll_deadlock(const Gr1Spec& spec, const Valuation& state, const Valuation& input,
                          const UnrollOptions& options, ResourceBudget* budget) {
    if (state.size() != spec.variables.size() || input.size() != spec.variables.size())
        throw std::invalid_argument("unroll_deadlock: a valuation does not match the spec's variables");
    Unrolling u{Encoding(spec.variables), {}, 1};
    Encoding& enc = u.encoding;
    enc.cnf().charge_to(budget, "a deadlock query");
    enc.ensure_step(1);
    enc.fix(state, all_variables(spec.variables), 0);
    enc.fix(input, variables_of(spec.variables, Player::Env), 1);
    u.group_of_conjunct = add_safety_groups(enc.cnf(), spec, options);
    const auto& conjuncts = spec.part(Part::SysTrans);
    for (uint32_t i = 0; i < conjuncts.size(); ++i) enc.add(conjuncts[i].formula, 0, u.group_of_conjunct[i]);
    if (options.lost_replies_closed) {
        const auto closures = lost_reply_closures(spec);
        for (uint32_t i = 0; i < conjuncts.size(); ++i)
            if (closures[i]) enc.add(*closures[i], 1, u.group_of_conjunct[i]);
    }
    return u;
}

}  // namespace gr1x::encoder
