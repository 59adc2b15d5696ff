#include "explain/deadlock_core.h"

#include <algorithm>
#include <numeric>
#include <set>

#include "encoder/mus.h"
#include "encoder/unroll.h"
#include "explain/query_dump.h"

namespace gr1x {

DeadlockMus deadlock_mus(const Gr1Spec& spec, const Valuation& state, const Valuation& input, bool lost_replies_closed,
                         const std::optional<std::vector<uint32_t>>& within,
                         const std::function<void(const encoder::Cnf&, const std::vector<encoder::GroupId>&)>& on_core,
                         ResourceBudget* budget) {
    encoder::UnrollOptions uo;
    uo.lost_replies_closed = lost_replies_closed;
    const encoder::Unrolling u = encoder::unroll_deadlock(spec, state, input, uo, budget);
    encoder::MusOptions mo;
    if (within) {
        mo.groups.emplace();
        for (const uint32_t c : *within)
            if (u.group_of_conjunct.at(c) != encoder::kHard) mo.groups->push_back(u.group_of_conjunct[c]);
    }
    DeadlockMus d;
    d.clauses = u.encoding.cnf().clauses().size();
    const encoder::MusResult mus = encoder::group_mus(u.encoding.cnf(), mo, budget);
    d.sat_calls = mus.sat_calls;
    d.unsat = mus.unsat;
    if (!mus.unsat) return d;
    if (on_core) on_core(u.encoding.cnf(), mus.core);
    d.safety = encoder::conjuncts_of(u.encoding.cnf(), mus.core);
    std::sort(d.safety.begin(), d.safety.end());
    return d;
}

void explain_deadlock_cases(const Gr1Spec& spec, const Counterstrategy& cs, const std::vector<uint32_t>& nodes,
                            const std::optional<std::vector<uint32_t>>& within, const ExplainOptions& options,
                            Explanation& e, ResourceBudget* budget) {
    std::set<std::pair<Valuation, Valuation>> seen;
    for (const uint32_t q : nodes) {
        const CounterNode& node = cs.nodes.at(q);
        if (!node.deadlock || !seen.insert({node.state, node.input}).second) continue;
        if (e.deadlocks.size() >= options.max_deadlocks) {
            e.unexplained_deadlocks.push_back(DeadlockCase{node.state, node.input, {}});
            continue;
        }
        const std::string name = "deadlock" + std::to_string(e.deadlocks.size());
        DeadlockMus mus = in_phase(
            [&] {
                return "deadlock " + std::to_string(e.deadlocks.size() + 1) + " of the explanation, " +
                       std::to_string(e.sat_calls) + " SAT calls before it";
            },
            [&] {
                return deadlock_mus(
                    spec, node.state, node.input, cs.omits_lost_replies, within,
                    [&](const auto& cnf, const auto& core) { dump_query(options, cnf, name, core); }, budget);
            });
        count_query(e, mus.clauses);
        e.sat_calls += mus.sat_calls;
        if (!mus.unsat) {
            e.notes.push_back("a deadlock of the counterstrategy has a legal reply (internal inconsistency)");
            continue;
        }
        e.deadlocks.push_back(DeadlockCase{node.state, node.input, std::move(mus.safety)});
    }
}

void explain_deadlocks(const Gr1Spec& spec, const Counterstrategy& cs, const ExplainOptions& options, Explanation& e,
                       ResourceBudget* budget) {
    std::vector<uint32_t> all_nodes(cs.nodes.size());
    std::iota(all_nodes.begin(), all_nodes.end(), 0U);
    explain_deadlock_cases(spec, cs, all_nodes, std::nullopt, options, e, budget);
    std::set<uint32_t> all;
    for (const auto& d : e.deadlocks) all.insert(d.safety.begin(), d.safety.end());
    e.core.safety.assign(all.begin(), all.end());
}

}  // namespace gr1x
