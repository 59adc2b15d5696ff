#include "encoder/unroll_paper.h"

#include <stdexcept>
#include <string>

namespace gr1x::encoder {

Unrolling unroll_paper(const Gr1Spec& spec, const Counterstrategy& cs, std::span<const uint32_t> cycle, uint32_t goal,
                       uint32_t depth, const UnrollOptions& options, ResourceBudget* budget) {
    if (cycle.empty()) throw std::invalid_argument("unroll_paper: empty cycle");
    for (const uint32_t q : cycle)
        if (q >= cs.nodes.size()) throw std::invalid_argument("unroll_paper: unknown counterstrategy node");
    const Formula k = system_goal(spec, goal);
    Unrolling u{Encoding(spec.variables), {}, depth};
    Encoding& enc = u.encoding;
    enc.cnf().charge_to(budget, "the paper's unrolling at depth " + std::to_string(depth));
    enc.ensure_step(depth);
    enc.fix(cs.nodes[cycle[0]].state, all_variables(spec.variables), 0);
    const auto env = variables_of(spec.variables, Player::Env);
    for (uint32_t t = 1; t <= depth; ++t) enc.fix(cs.nodes[cycle[t % cycle.size()]].state, env, t);
    u.group_of_conjunct = add_safety_groups(enc.cnf(), spec, options);
    const auto& conjuncts = spec.part(Part::SysTrans);
    for (uint32_t t = 0; t < depth; ++t)
        for (uint32_t i = 0; i < conjuncts.size(); ++i) enc.add(conjuncts[i].formula, t, u.group_of_conjunct[i]);
    const uint32_t last = k.has_next() ? depth : depth + 1;  // the goal may hold at steps [0, last)
    std::vector<Lit> reached;
    for (uint32_t t = 0; t < last; ++t) reached.push_back(enc.literal(k, t));
    enc.cnf().add_clause(std::move(reached), kHard, depth);
    return u;
}

}  // namespace gr1x::encoder
