#include "solver/lost_states.h"

#include <algorithm>

#include "solver/move_product.h"

namespace gr1x {

namespace {

// Does rho_e's part over next values (`moves`) allow a move from every valuation of the other
// slots it reads? Enumerates them all, unless there are more than `max_checks`.
bool always_moves(const std::vector<Formula>& moves, const std::vector<uint32_t>& env_vars,
                  const std::vector<SlotDomain>& domains, uint64_t max_checks) {
    const auto n = static_cast<uint32_t>(domains.size() / 2);
    const std::vector<uint32_t> assign = next_slots(env_vars, n);
    std::vector<CompiledFormula> compiled;
    std::vector<uint32_t> read;
    for (const auto& f : moves) {
        compiled.emplace_back(f, n);
        for (const uint32_t s : compiled.back().slots())
            if (std::find(assign.begin(), assign.end(), s) == assign.end()) read.push_back(s);
    }
    std::sort(read.begin(), read.end());
    read.erase(std::unique(read.begin(), read.end()), read.end());
    uint64_t total = 1;
    for (const uint32_t s : read) {
        const auto size = static_cast<uint64_t>(int64_t{domains[s].hi} - domains[s].lo + 1);
        if (total > max_checks / size) return false;
        total *= size;
    }
    MoveProduct product(assign, compiled, domains);
    std::vector<int32_t> slots(domains.size(), 0);
    for (const uint32_t s : read) slots[s] = domains[s].lo;
    while (true) {
        if (!product.solve(slots.data())) return false;
        size_t k = 0;
        for (; k < read.size() && slots[read[k]] == domains[read[k]].hi; ++k) slots[read[k]] = domains[read[k]].lo;
        if (k == read.size()) return true;
        ++slots[read[k]];
    }
}

}  // namespace

bool reads_current_state_only(const Formula& f) { return !f.has_next() && !f.support().empty(); }

Formula current_state_part(const Formula& f) {
    std::vector<Formula> pieces;
    split_conjuncts(f, pieces);
    std::erase_if(pieces, [](const Formula& p) { return !reads_current_state_only(p); });
    return Formula::conj(std::move(pieces));
}

LostStates lost_states(const std::vector<Formula>& env_trans, const std::vector<Formula>& sys_trans,
                       const std::vector<uint32_t>& env_vars, const std::vector<SlotDomain>& domains,
                       uint64_t max_checks) {
    LostStates out;
    std::vector<Formula> stuck;  // c: current-state system conjuncts
    for (const auto& f : sys_trans)
        if (reads_current_state_only(f)) stuck.push_back(f);
    std::vector<Formula> env_now;
    std::vector<Formula> env_moves;
    for (const auto& f : env_trans) (reads_current_state_only(f) ? env_now : env_moves).push_back(f);
    if (stuck.empty() || !always_moves(env_moves, env_vars, domains, max_checks)) return out;
    out.applies = true;
    const Formula e = Formula::conj(env_now);
    out.kept = env_now;
    out.kept.insert(out.kept.end(), stuck.begin(), stuck.end());
    if (!env_now.empty()) out.won.push_back(!e);
    for (const auto& c : stuck) out.lost.push_back(e & !c);
    return out;
}

}  // namespace gr1x
