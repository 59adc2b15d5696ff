#include "solver/strategy_builder.h"

#include <stdexcept>
#include <string>
#include <unordered_map>

namespace gr1x {

namespace {

constexpr uint32_t kNone = UINT32_MAX;

// What a machine under construction holds, checked against the budget as it grows.
class MachineAccount {
public:
    MachineAccount(const ResourceBudget* budget, const char* what, uint64_t fixed)
        : budget_(budget), what_(what), bytes_(fixed) {
        if (budget_ != nullptr) budget_->need(0, fixed, [this] { return std::string("before building the ") + what_; });
    }
    // A node of `values` values; successors are added by successors().
    void node(size_t values, size_t node_size) {
        // The node (twice: the vector grows), its valuation, its entry in the id map.
        bytes_ += 2 * node_size + values * 4 + 16 + 48;
        if ((++nodes_ & 0x3ff) == 0) check();
    }
    void successors(size_t count) { bytes_ += count * 4 + 16; }
    void check() const {
        if (budget_ == nullptr) return;
        budget_->check(bytes_, [this] {
            return std::string("while building the ") + what_ + ", after " + std::to_string(nodes_) + " nodes";
        });
    }

private:
    const ResourceBudget* budget_;
    const char* what_;
    uint64_t bytes_;
    uint64_t nodes_ = 0;
};

class StrategyBuilder {
public:
    StrategyBuilder(const Arena& a, const SysFixpoint& fp, const ResourceBudget* budget)
        : a_(a), fp_(fp), goals_(static_cast<uint32_t>(a.sys_goals.size())), account_(budget, "controller", 0) {}

    Strategy build(InitSemantics init) {
        for (uint32_t g = 0; g < a_.num_init_groups(); ++g) {
            for (uint32_t k = a_.init_group_begin[g]; k < a_.init_group_begin[g + 1]; ++k) {
                const uint32_t s = a_.init_group_states[k];
                if (!fp_.winning.test(s)) continue;
                out_.initial.push_back(node(s, 0));
                if (init == InitSemantics::EnvAllSysExists) break;
            }
        }
        for (uint32_t q = 0; q < out_.nodes.size(); ++q) expand(q);
        return std::move(out_);
    }

private:
    uint32_t node(uint32_t s, uint32_t j) {
        uint32_t& id = ids_.try_emplace(uint64_t{s} * goals_ + j, kNone).first->second;
        if (id == kNone) {
            id = static_cast<uint32_t>(out_.nodes.size());
            out_.nodes.push_back(StrategyNode{a_.state(s), j, {}});
            states_.push_back(s);
            account_.node(a_.num_vars, sizeof(StrategyNode));
        }
        return id;
    }

    // Lexicographic (Y iterate, X cell) of t for goal j.
    std::pair<uint32_t, uint32_t> rank(uint32_t j, uint32_t t) const { return {fp_.rank[j][t], fp_.cell[j][t]}; }

    uint32_t choose(uint32_t s, uint32_t j, uint32_t m, bool& reached) const {
        const Bitset& js = a_.sys_goals[j];
        const auto here = rank(j, s);
        uint32_t best = UINT32_MAX;
        std::pair<uint32_t, uint32_t> best_rank = here;
        uint32_t stay = UINT32_MAX;
        for (uint32_t e = a_.edge_begin[m]; e < a_.edge_begin[m + 1]; ++e) {
            const uint32_t t = a_.edge_target[e];
            if (js.test(e) && fp_.winning.test(t)) {
                reached = true;
                return e;
            }
            const auto r = rank(j, t);
            if (r.first == 0) continue;
            if (r < best_rank) {
                best_rank = r;
                best = e;
            } else if (r == here && !a_.env_goals[here.second].test(e) && stay == UINT32_MAX) {
                stay = e;
            }
        }
        reached = false;
        if (best != UINT32_MAX) return best;
        if (stay != UINT32_MAX) return stay;
        throw std::logic_error("strategy extraction: no winning reply at a winning state");
    }

    uint32_t next_goal(uint32_t j, uint32_t e) const {
        const auto goals = static_cast<uint32_t>(a_.sys_goals.size());
        uint32_t k = (j + 1) % goals;
        for (uint32_t steps = 1; steps < goals && a_.sys_goals[k].test(e); ++steps) k = (k + 1) % goals;
        return k;
    }

    void expand(uint32_t q) {
        const uint32_t s = states_[q];
        const uint32_t j = out_.nodes[q].goal;
        account_.successors(a_.move_begin[s + 1] - a_.move_begin[s]);
        for (uint32_t m = a_.move_begin[s]; m < a_.move_begin[s + 1]; ++m) {
            bool reached = false;
            const uint32_t e = choose(s, j, m, reached);
            const uint32_t succ = node(a_.edge_target[e], reached ? next_goal(j, e) : j);
            out_.nodes[q].successors.push_back(succ);
        }
    }

    const Arena& a_;
    const SysFixpoint& fp_;
    uint32_t goals_;
    MachineAccount account_;
    Strategy out_;
    std::vector<uint32_t> states_;
    std::unordered_map<uint64_t, uint32_t> ids_;  // node id by (state, goal)
};

class CounterstrategyBuilder {
public:
    CounterstrategyBuilder(const Arena& a, const EnvFixpoint& fp, const ResourceBudget* budget)
        : a_(a), fp_(fp), account_(budget, "counterstrategy", 0) {}

    Counterstrategy build(InitSemantics init) {
        for (uint32_t g = 0; g < a_.num_init_groups(); ++g) {
            bool all_lose = true;
            for (uint32_t k = a_.init_group_begin[g]; k < a_.init_group_begin[g + 1]; ++k)
                all_lose = all_lose && fp_.losing.test(a_.init_group_states[k]);
            for (uint32_t k = a_.init_group_begin[g]; k < a_.init_group_begin[g + 1]; ++k) {
                const uint32_t s = a_.init_group_states[k];
                if (fp_.losing.test(s) && (init == InitSemantics::All || all_lose))
                    out_.initial.push_back(node(s, 0, fp_.prevented[s]));
            }
            if (init == InitSemantics::EnvAllSysExists && all_lose) break;
        }
        for (uint32_t q = 0; q < out_.nodes.size(); ++q) expand(q);
        return std::move(out_);
    }

private:
    uint32_t node(uint32_t s, uint32_t i, uint32_t j) {
        uint32_t& id =
            ids_.try_emplace((uint64_t{s} * a_.sys_goals.size() + j) * a_.env_goals.size() + i, kNone).first->second;
        if (id == kNone) {
            id = static_cast<uint32_t>(out_.nodes.size());
            const uint32_t m = fp_.witness[j][i][s];
            if (m == EnvFixpoint::kNoMove) throw std::logic_error("counterstrategy extraction: no witness move");
            CounterNode c;
            c.state = a_.state(s);
            c.env_goal = i;
            c.sys_goal = j;
            c.input = a_.input(a_.move_input[m]);
            c.deadlock = a_.edge_begin[m] == a_.edge_begin[m + 1];
            out_.nodes.push_back(std::move(c));
            pending_.push_back({s, m});
            account_.node(2 * size_t{a_.num_vars}, sizeof(CounterNode));
        }
        return id;
    }

    void expand(uint32_t q) {
        const auto [s, m] = pending_[q];
        const uint32_t i = out_.nodes[q].env_goal;
        const uint32_t j = out_.nodes[q].sys_goal;
        const auto env_goals = static_cast<uint32_t>(a_.env_goals.size());
        account_.successors(a_.edge_begin[m + 1] - a_.edge_begin[m]);
        for (uint32_t e = a_.edge_begin[m]; e < a_.edge_begin[m + 1]; ++e) {
            const uint32_t t = a_.edge_target[e];
            uint32_t succ = 0;
            if (fp_.level[t] < fp_.level[s]) {
                succ = node(t, i, fp_.prevented[t]);
            } else {
                succ = node(t, a_.env_goals[i].test(e) ? (i + 1) % env_goals : i, j);
            }
            out_.nodes[q].successors.push_back(succ);
        }
    }

    const Arena& a_;
    const EnvFixpoint& fp_;
    MachineAccount account_;
    Counterstrategy out_;
    std::vector<std::pair<uint32_t, uint32_t>> pending_;
    std::unordered_map<uint64_t, uint32_t> ids_;  // node id by (state, j, i)
};

}  // namespace

Strategy build_strategy(const Arena& arena, const SysFixpoint& fp, InitSemantics init, const ResourceBudget* budget) {
    return StrategyBuilder(arena, fp, budget).build(init);
}

Counterstrategy build_counterstrategy(const Arena& arena, const EnvFixpoint& fp, InitSemantics init,
                                      const ResourceBudget* budget) {
    return CounterstrategyBuilder(arena, fp, budget).build(init);
}

}  // namespace gr1x
