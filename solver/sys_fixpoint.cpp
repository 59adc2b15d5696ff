#include "solver/sys_fixpoint.h"

#include <algorithm>
#include <string>

#include "spec/invariant.h"

namespace gr1x {

namespace {

class SysSolver {
public:
    SysSolver(const Arena& a, const std::vector<Bitset>& env_goals, const std::vector<Bitset>& sys_goals,
              const SysFixpointOptions& o)
        : a_(a), env_goals_(env_goals), sys_goals_(sys_goals), o_(o) {
        const uint64_t n = a.num_states();
        const uint64_t ranks = o.ranks ? uint64_t{2} * sys_goals.size() * n * 4 : 0;
        // count_, queue_, state_count_, about six bitsets over the states, the ranks.
        working_ = uint64_t{a.num_moves()} * 4 + n * 8 + 6 * (n / 8 + 8) + a.num_edges() / 8 + ranks;
        if (o_.budget != nullptr) o_.budget->need(0, working_, [] { return std::string("before the fixpoint"); });
        count_.resize(a.num_moves());
        queue_.resize(n);
        state_count_.resize(n);
        env_goal_true_ = env_goals.size() == 1 && env_goals[0].all();
    }

    // Chaotic (Gauss-Seidel) iteration of nu Z: Z := Z & muY_j(Z) for j = 0, 1, ... in
    // turn, each goal using the Z its predecessors just shrank. Z stays a superset of W
    // (W & muY_j(W) = W, by monotonicity) and stops once every goal has confirmed the
    // current Z (Z within muY_j(Z) for all j: a post-fixpoint, hence within W). A goal
    // that already confirmed the current Z is not computed again.
    SysFixpoint run() {
        SysFixpoint out;
        const uint32_t n = a_.num_states();
        const auto goals = static_cast<uint32_t>(sys_goals_.size());
        // Start from the safety region nu Z. cox(Z), one linear pass: W lies within it,
        // and a deadlock the environment can force is found before any goal is looked at
        // (a safety game, every goal TRUE, is solved by it and one confirming pass).
        Bitset z = o_.safe_region != nullptr ? *o_.safe_region : safe_region();
        GR1X_ASSERT(z.size() == n);
        out.safe = z;
        if (o_.keep_going && !o_.keep_going(z)) {
            out.winning = std::move(z);
            out.complete = false;
            out.attractor_passes = passes_;
            return out;
        }
        if (o_.ranks) {
            out.rank.assign(goals, std::vector<uint32_t>(n, 0));
            out.cell.assign(goals, std::vector<uint32_t>(n, 0));
        }
        uint64_t version = 1;                       // bumped whenever Z shrinks
        std::vector<uint64_t> confirmed(goals, 0);  // the version goal j last confirmed
        uint32_t unconfirmed = goals;
        for (uint32_t j = 0; unconfirmed > 0; j = (j + 1) % goals) {
            if (j == 0) {
                ++out.iterations;
                if (o_.progress) o_.progress(Progress{"fixpoint", n, a_.num_edges(), out.iterations});
            }
            if (confirmed[j] == version) continue;
            Bitset shrunk = z;
            shrunk &= mu_y(z, j, o_.ranks ? &out.rank[j] : nullptr, o_.ranks ? &out.cell[j] : nullptr);
            out.attractor_passes = passes_;
            if (shrunk != z) {  // computed on the old Z: confirms nothing about the new one
                z = std::move(shrunk);
                ++version;
                unconfirmed = goals;
            } else {
                confirmed[j] = version;
                --unconfirmed;
            }
            if (o_.keep_going && !o_.keep_going(z)) {
                out.winning = std::move(z);
                out.complete = false;
                return out;
            }
        }
        out.winning = std::move(z);
        return out;
    }

private:
    // mu Y. OR_i nu X. cox((J^s_j & Z') | Y' | (!J^e_i & X')), Gauss-Seidel: each nu X
    // reads the Y its predecessors just grew (sound for a least fixpoint: every iterate
    // stays below it, and a round that adds nothing is a fixpoint). After every growth Y is
    // closed under the robot's attractor (saturate: mu Y holds cox(Y) and the goal edges,
    // so the iterate stays below it), which leaves to the nu X passes only what needs the
    // environment's goals avoided. Ranks number the passes and the attractor's layers in
    // the order states enter Y: a state first held by nu X_i at rank r has cell i, and
    // every good edge of it leads to the goal, to a lower rank, or (avoiding J^e_i) to rank
    // (r, i) again; every move of a state of a layer has a goal edge into Z or an edge into
    // a lower rank.
    // Stops as soon as Y covers Z: what lies beyond can only matter outside Z.
    Bitset mu_y(const Bitset& z, uint32_t j, std::vector<uint32_t>* rank, std::vector<uint32_t>* cell) {
        const uint32_t n = a_.num_states();
        Bitset y(n);
        if (rank != nullptr) std::fill(rank->begin(), rank->end(), 0);
        uint32_t last = saturate(y, z, sys_goals_[j], rank, cell, 1);  // the last rank given
        if (env_goal_true_ || z.subset_of(y)) return y;                // nu X would add nothing new
        for (;;) {
            bool grew = false;
            for (uint32_t i = 0; i < env_goals_.size(); ++i) {
                const Bitset x = nu_x(z, y, sys_goals_[j], env_goals_[i]);
                if (x == y) continue;
                if (rank != nullptr) {
                    x.for_each([&](uint32_t s) {
                        if (!y.test(s)) {
                            (*rank)[s] = last + 1;
                            (*cell)[s] = i;
                        }
                    });
                }
                y = x;  // x contains y
                grew = true;
                last = saturate(y, z, sys_goals_[j], rank, cell, last + 2);
                if (z.subset_of(y)) return y;  // Z & Y can grow no further: the goal confirms Z
            }
            if (!grew) return y;
        }
    }

    // An edge is good when it reaches the goal into Z, lands in Y, or avoids J^e_i and
    // lands in X. X starts full and loses states whose some move has no good edge. States
    // of Y stay (each of their moves has an edge into the goal or into Y, as Y is the union
    // of earlier X's), so their moves are neither counted nor revisited.
    Bitset nu_x(const Bitset& z, const Bitset& y, const Bitset& js, const Bitset& je) {
        const uint32_t n = a_.num_states();
        ++passes_;
        check_limits();
        Bitset x(n, true);
        uint32_t tail = 0;
        for (uint32_t s = 0; s < n; ++s) {
            if ((s & 0xffff) == 0xffff) check_limits();
            const uint32_t first = a_.move_begin[s];
            const uint32_t last = a_.move_begin[s + 1];
            if (y.test(s)) {
                std::fill(count_.begin() + first, count_.begin() + last, kHeld);
                continue;
            }
            for (uint32_t m = first; m < last; ++m) {
                uint32_t c = 0;
                for (uint32_t e = a_.edge_begin[m]; e < a_.edge_begin[m + 1]; ++e) {
                    const uint32_t t = a_.edge_target[e];
                    c += static_cast<uint32_t>((js.test(e) && z.test(t)) || y.test(t) || !je.test(e));
                }
                count_[m] = c;
                if (c == 0 && x.test(s)) {
                    x.reset(s);
                    queue_[tail++] = s;
                }
            }
        }
        // Goal edges into Z are good without X, and edges of J^e_i only through Y: neither
        // was counted through X.
        remove_unsupported(x, tail, [&](uint32_t e, uint32_t t) { return (js.test(e) && z.test(t)) || je.test(e); });
        return x;
    }

    // nu Z. cox(Z): every edge is good through Z alone, so a move's count is its number of
    // edges and no edge needs reading before a state leaves.
    Bitset safe_region() {
        const uint32_t n = a_.num_states();
        ++passes_;
        check_limits();
        Bitset x(n, true);
        uint32_t tail = 0;
        for (uint32_t s = 0; s < n; ++s) {
            if ((s & 0xffff) == 0xffff) check_limits();
            for (uint32_t m = a_.move_begin[s]; m < a_.move_begin[s + 1]; ++m) {
                count_[m] = a_.edge_begin[m + 1] - a_.edge_begin[m];
                if (count_[m] == 0 && x.test(s)) {
                    x.reset(s);
                    queue_[tail++] = s;
                }
            }
        }
        remove_unsupported(x, tail, [](uint32_t, uint32_t) { return false; });
        return x;
    }

    // Pre: queue_[0, tail) holds the states just removed from x; count_ per move its good
    // edges into x. Post: every state with a move whose good edges all lead out of x is
    // removed too. `not_through_x(e, t)`: edge e into t is good whatever x holds (never
    // counted down).
    template <class NotThroughX>
    void remove_unsupported(Bitset& x, uint32_t tail, NotThroughX&& not_through_x) {
        for (uint32_t head = 0; head < tail;) {
            if ((head & 0xffff) == 0xffff) check_limits();
            const uint32_t t = queue_[head++];
            for (uint32_t k = a_.rev_begin[t]; k < a_.rev_begin[t + 1]; ++k) {
                const uint32_t e = a_.rev_edge[k];
                if (not_through_x(e, t)) continue;
                const uint32_t m = a_.edge_move[e];
                if (--count_[m] == 0) {
                    const uint32_t s = a_.move_state[m];
                    if (x.test(s)) {
                        x.reset(s);
                        queue_[tail++] = s;
                    }
                }
            }
        }
    }

    /*------------------------------------------------------------------------------------
     | Adds to Y the robot's attractor of Y and of the goal edges into Z, one linear pass in
     | breadth-first layers: a state each of whose moves has a good edge (into Y, or a goal
     | edge into Z) joins, with rank `first` plus its layer and cell 0. When the only
     | environment goal is TRUE this alone is mu Y (nu X adds one layer per round). Pre: every
     | move of a state of Y has a good edge. Returns the last rank given (first - 1: none).
     *----------------------------------------------------------------------------------*/
    uint32_t saturate(Bitset& y, const Bitset& z, const Bitset& js, std::vector<uint32_t>* rank,
                      std::vector<uint32_t>* cell, uint32_t first) {
        const uint32_t n = a_.num_states();
        ++passes_;
        check_limits();
        uint32_t tail = 0;
        for (uint32_t s = 0; s < n; ++s) {  // count_[m]: kHeld once m has a good edge
            if (y.test(s)) continue;
            uint32_t open = 0;
            for (uint32_t m = a_.move_begin[s]; m < a_.move_begin[s + 1]; ++m) {
                bool good = false;
                for (uint32_t e = a_.edge_begin[m]; e < a_.edge_begin[m + 1] && !good; ++e) {
                    const uint32_t t = a_.edge_target[e];
                    good = y.test(t) || (js.test(e) && z.test(t));
                }
                count_[m] = good ? kHeld : 0;
                open += good ? 0 : 1;
            }
            state_count_[s] = open;
        }
        for (uint32_t s = 0; s < n; ++s)  // joined after the counts: y.test above saw the old Y
            if (!y.test(s) && state_count_[s] == 0) attract(y, s, first, rank, cell, tail);
        uint32_t last = tail > 0 ? first : first - 1;
        for (uint32_t head = 0; head < tail; ++head) {
            if ((head & 0xffff) == 0xffff) check_limits();
            const uint32_t t = queue_[head];
            const uint32_t layer = rank != nullptr ? (*rank)[t] : first;
            for (uint32_t k = a_.rev_begin[t]; k < a_.rev_begin[t + 1]; ++k) {
                const uint32_t m = a_.edge_move[a_.rev_edge[k]];
                const uint32_t s = a_.move_state[m];
                if (count_[m] == kHeld || y.test(s)) continue;
                count_[m] = kHeld;
                if (--state_count_[s] == 0) {
                    attract(y, s, layer + 1, rank, cell, tail);
                    last = std::max(last, layer + 1);
                }
            }
        }
        return last;
    }

    void attract(Bitset& y, uint32_t s, uint32_t layer, std::vector<uint32_t>* rank, std::vector<uint32_t>* cell,
                 uint32_t& tail) {
        y.set(s);
        if (rank != nullptr) {
            (*rank)[s] = layer;
            (*cell)[s] = 0;
        }
        queue_[tail++] = s;
    }

    void check_limits() const {
        if (o_.budget == nullptr) return;
        o_.budget->check(working_, [this] {
            return "in the fixpoint, after " + std::to_string(passes_) + " attractor passes over " +
                   std::to_string(a_.num_states()) + " states";
        });
    }

    // The count of a move of a state in Y: no pass decrements it to 0 (an arena has < 2^31 edges).
    static constexpr uint32_t kHeld = 1U << 31;

    const Arena& a_;
    const std::vector<Bitset>& env_goals_;
    const std::vector<Bitset>& sys_goals_;
    const SysFixpointOptions& o_;
    std::vector<uint32_t> count_;
    std::vector<uint32_t> queue_;
    std::vector<uint32_t> state_count_;  // saturate(): per state, its moves without a good edge
    bool env_goal_true_ = false;         // one environment goal, TRUE: mu_y is an attractor
    uint64_t passes_ = 0;
    uint64_t working_ = 0;
};

}  // namespace

SysFixpoint solve_sys_fixpoint(const Arena& arena, const SysFixpointOptions& options) {
    return SysSolver(arena, arena.env_goals, arena.sys_goals, options).run();
}

SysFixpoint solve_sys_fixpoint(const Arena& arena, const GoalSets& goals, const SysFixpointOptions& options) {
    return SysSolver(arena, goals.env, goals.sys, options).run();
}

}  // namespace gr1x
