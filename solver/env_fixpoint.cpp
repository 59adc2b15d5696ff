#include "solver/env_fixpoint.h"

#include <string>

namespace gr1x {

namespace {

class EnvSolver {
public:
    EnvSolver(const Arena& a, bool witnesses, const ResourceBudget* budget)
        : a_(a), witnesses_(witnesses), budget_(budget) {
        const uint64_t n = a.num_states();
        const uint64_t goals = uint64_t{a.sys_goals.size()} * a.env_goals.size();
        // count_, dead_, queue_, level, prevented, a few bitsets; the witnesses and one
        // nu Y's moves per environment goal.
        working_ = uint64_t{a.num_moves()} * 4 + a.num_moves() / 8 + n * 12 + 6 * (n / 8 + 8) +
                   (witnesses ? (goals + a.env_goals.size()) * n * 4 : 0);
        if (budget_ != nullptr)
            budget_->need(0, working_, [] { return std::string("before the counterstrategy's fixpoint"); });
        count_.resize(a.num_moves());
        dead_ = Bitset(a.num_moves());
        queue_.resize(n);
        one_true_env_goal_ = a.env_goals.size() == 1 && a.env_goals[0].all();
    }

    EnvFixpoint run() {
        const uint32_t n = a_.num_states();
        const auto sys_goals = static_cast<uint32_t>(a_.sys_goals.size());
        const auto env_goals = static_cast<uint32_t>(a_.env_goals.size());
        EnvFixpoint out;
        out.level.assign(n, 0);
        out.prevented.assign(n, 0);
        if (witnesses_)
            out.witness.assign(sys_goals, std::vector<std::vector<uint32_t>>(
                                              env_goals, std::vector<uint32_t>(n, EnvFixpoint::kNoMove)));
        // Gauss-Seidel over the goals: each nu Y_j reads the Z its predecessors just grew
        // (sound for a least fixpoint), and a state's level is the step (round, j) that
        // added it, so that every edge a witness move allows leaves for a lower level or
        // stays in the same nu Y_j.
        Bitset z(n);
        uint32_t step = 0;
        for (bool grew = true; grew;) {
            grew = false;
            for (uint32_t j = 0; j < sys_goals; ++j) {
                ++step;
                std::vector<std::vector<uint32_t>> moves;
                const Bitset y = one_true_env_goal_ ? nu_y_safe(z, j, moves) : nu_y(z, j, moves);
                bool added = false;
                y.for_each([&](uint32_t s) {
                    if (z.test(s)) return;
                    added = true;
                    out.level[s] = step;
                    out.prevented[s] = j;
                    if (witnesses_)
                        for (uint32_t i = 0; i < env_goals; ++i) out.witness[j][i][s] = moves[i][s];
                });
                if (!added) continue;
                z |= y;
                grew = true;
            }
        }
        out.losing = std::move(z);
        return out;
    }

private:
    // nu Y. AND_i mu X. ecox(...); `moves[i]` receives the witness moves of the last round.
    Bitset nu_y(const Bitset& z, uint32_t j, std::vector<std::vector<uint32_t>>& moves) {
        const uint32_t n = a_.num_states();
        Bitset y(n, true);
        moves.assign(a_.env_goals.size(), std::vector<uint32_t>(witnesses_ ? n : 0, EnvFixpoint::kNoMove));
        for (;;) {
            Bitset next(n, true);
            for (uint32_t i = 0; i < a_.env_goals.size(); ++i) next &= mu_x(z, y, j, i, moves[i]);
            if (next == y) return y;
            y = std::move(next);
        }
    }

    /*------------------------------------------------------------------------------------
     | nu_y() when the only environment goal is TRUE (every edge meets it): mu X then adds,
     | in one round, every state with a move whose edges are all allowed, so nu Y is the
     | environment's safety game (keep in Y; avoid J^s_j unless landing in Z). One pass with
     | counters: a move dies at its first edge not allowed, a state leaves with its last
     | live move. Post: the same Y and witness moves (each state's first live move) as nu_y.
     *----------------------------------------------------------------------------------*/
    Bitset nu_y_safe(const Bitset& z, uint32_t j, std::vector<std::vector<uint32_t>>& moves) {
        const uint32_t n = a_.num_states();
        const Bitset& js = a_.sys_goals[j];
        ++passes_;
        check_limits();
        Bitset y(n, true);
        std::vector<uint32_t>& live = count_;  // per state here: its moves not dead
        live.assign(n, 0);
        for (uint32_t m = 0; m < a_.num_moves(); ++m) {
            if ((m & 0xffff) == 0xffff) check_limits();
            bool dead = false;
            for (uint32_t e = a_.edge_begin[m]; e < a_.edge_begin[m + 1] && !dead; ++e)
                dead = js.test(e) && !z.test(a_.edge_target[e]);
            dead_.assign(m, dead);
            live[a_.move_state[m]] += dead ? 0 : 1;
        }
        uint32_t head = 0;
        uint32_t tail = 0;
        for (uint32_t s = 0; s < n; ++s)
            if (live[s] == 0) {
                y.reset(s);
                queue_[tail++] = s;
            }
        while (head < tail) {
            if ((head & 0xffff) == 0xffff) check_limits();
            const uint32_t t = queue_[head++];
            for (uint32_t k = a_.rev_begin[t]; k < a_.rev_begin[t + 1]; ++k) {
                const uint32_t m = a_.edge_move[a_.rev_edge[k]];
                if (dead_.test(m)) continue;
                dead_.set(m);
                const uint32_t s = a_.move_state[m];
                if (--live[s] == 0) {
                    y.reset(s);
                    queue_[tail++] = s;
                }
            }
        }
        moves.assign(1, std::vector<uint32_t>(witnesses_ ? n : 0, EnvFixpoint::kNoMove));
        if (witnesses_)
            y.for_each([&](uint32_t s) {
                uint32_t m = a_.move_begin[s];
                while (dead_.test(m)) ++m;
                moves[0][s] = m;
            });
        count_.resize(a_.num_moves());
        return y;
    }

    // An edge is allowed when it lands in Y and, unless it lands in Z, avoids J^s_j; it
    // is done when it also satisfies J^e_i, and otherwise needs its target in X. A state
    // joins X through a move whose edges are all allowed and done or into X (a move with
    // no edge at all, a deadlock, joins at once).
    Bitset mu_x(const Bitset& z, const Bitset& y, uint32_t j, uint32_t i, std::vector<uint32_t>& witness) {
        const Bitset& js = a_.sys_goals[j];
        const Bitset& je = a_.env_goals[i];
        ++passes_;
        check_limits();
        Bitset x(a_.num_states());
        uint32_t head = 0;
        uint32_t tail = 0;
        auto join = [&](uint32_t m) {
            const uint32_t s = a_.move_state[m];
            if (x.test(s)) return;
            x.set(s);
            if (witnesses_) witness[s] = m;
            queue_[tail++] = s;
        };
        for (uint32_t m = 0; m < a_.num_moves(); ++m) {
            if ((m & 0xffff) == 0xffff) check_limits();
            uint32_t pending = 0;
            bool dead = false;
            for (uint32_t e = a_.edge_begin[m]; e < a_.edge_begin[m + 1] && !dead; ++e) {
                const uint32_t t = a_.edge_target[e];
                const bool allowed = y.test(t) && (z.test(t) || !js.test(e));
                dead = !allowed;
                pending += static_cast<uint32_t>(allowed && !je.test(e));
            }
            dead_.assign(m, dead);
            count_[m] = pending;
            if (!dead && pending == 0) join(m);
        }
        while (head < tail) {
            if ((head & 0xffff) == 0xffff) check_limits();
            const uint32_t t = queue_[head++];
            if (!y.test(t)) continue;
            const bool t_in_z = z.test(t);
            for (uint32_t k = a_.rev_begin[t]; k < a_.rev_begin[t + 1]; ++k) {
                const uint32_t e = a_.rev_edge[k];
                if (je.test(e) || (!t_in_z && js.test(e))) continue;  // done, or not allowed
                const uint32_t m = a_.edge_move[e];
                if (!dead_.test(m) && --count_[m] == 0) join(m);
            }
        }
        return x;
    }

    void check_limits() const {
        if (budget_ == nullptr) return;
        budget_->check(working_, [this] {
            return "in the environment's fixpoint, after " + std::to_string(passes_) + " passes over " +
                   std::to_string(a_.num_states()) + " states";
        });
    }

    const Arena& a_;
    bool witnesses_;
    const ResourceBudget* budget_;
    uint64_t working_ = 0;
    uint64_t passes_ = 0;
    std::vector<uint32_t> count_;
    Bitset dead_;
    bool one_true_env_goal_ = false;
    std::vector<uint32_t> queue_;
};

}  // namespace

EnvFixpoint solve_env_fixpoint(const Arena& arena, bool witnesses, const ResourceBudget* budget) {
    return EnvSolver(arena, witnesses, budget).run();
}

}  // namespace gr1x
