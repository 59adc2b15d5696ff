#include "solver/forced_deadlock.h"

#include <algorithm>

#include "spec/invariant.h"

namespace gr1x {

void ForcedDeadlock::start(const Arena& a, uint32_t done) {
    for (uint32_t g = 0; g < a.num_init_groups(); ++g) {
        alive_.push_back(a.init_group_begin[g + 1] - a.init_group_begin[g]);
        for (uint32_t k = a.init_group_begin[g]; k < a.init_group_begin[g + 1]; ++k)
            initial_.emplace_back(a.init_group_states[k], g);
    }
    // With no state lost the initial condition fails only for an input without initial state.
    const bool empty_group = std::find(alive_.begin(), alive_.end(), 0U) != alive_.end();
    if (initial_.empty() || (init_ == InitSemantics::EnvAllSysExists && empty_group)) return;
    std::sort(initial_.begin(), initial_.end());
    watching_ = true;
    for (const auto& [state, group] : initial_) {
        grow(state);
        lost_[state] = kInitial;
    }
    const uint32_t moves = a.num_moves();
    const auto edges = static_cast<uint32_t>(a.edge_target.size());
    for (uint32_t m = 0; m < moves; ++m) {
        add_move();
        const uint32_t last = m + 1 < moves ? a.edge_begin[m + 1] : edges;
        for (uint32_t e = a.edge_begin[m]; e < last; ++e) add_edge(m, a.edge_target[e]);
    }
    for (uint32_t s = 0; s < done; ++s) expanded(a, s, a.move_begin[s], s + 1 < done ? a.move_begin[s + 1] : moves);
}

void ForcedDeadlock::add_move() { open_.push_back(0); }

void ForcedDeadlock::add_edge(uint32_t move, uint32_t target) {
    grow(target);
    if ((lost_[target] & kLost) != 0) return;  // not counted, and never decremented
    const auto k = static_cast<uint32_t>(links_.size());
    links_.push_back(Link{head_[target], move});
    head_[target] = k;
    ++open_[move];
}

void ForcedDeadlock::expanded(const Arena& a, uint32_t s, uint32_t first, uint32_t last) {
    grow(s);
    for (uint32_t m = first; m < last; ++m) {
        if (open_[m] != 0) continue;
        lose(a, s);
        return;
    }
}

// Marks s lost, then every state with a move whose replies are all lost now, backward.
void ForcedDeadlock::lose(const Arena& a, uint32_t s) {
    if ((lost_[s] & kLost) != 0) return;
    lost_[s] |= kLost;
    queue_.assign(1, s);
    while (!queue_.empty()) {
        const uint32_t t = queue_.back();
        queue_.pop_back();
        if ((lost_[t] & kInitial) != 0) lose_initial(t);
        for (uint32_t k = head_[t]; k != kNone; k = links_[k].next) {
            const uint32_t m = links_[k].move;
            GR1X_ASSERT(open_[m] > 0);
            const uint32_t source = a.move_state[m];
            if (--open_[m] == 0 && (lost_[source] & kLost) == 0) {
                lost_[source] |= kLost;
                queue_.push_back(source);
            }
        }
        head_[t] = kNone;
    }
}

void ForcedDeadlock::lose_initial(uint32_t t) {
    const auto [from, to] = std::equal_range(initial_.begin(), initial_.end(), std::pair<uint32_t, uint32_t>(t, 0),
                                             [](const auto& x, const auto& y) { return x.first < y.first; });
    for (auto it = from; it != to; ++it)
        if (init_ == InitSemantics::All || --alive_[it->second] == 0) initial_lost_ = true;
}

void ForcedDeadlock::grow(uint32_t state) {
    if (state < head_.size()) return;
    const size_t size = std::max<size_t>(size_t{state} + 1, head_.size() * 2);
    head_.resize(size, kNone);
    lost_.resize(size, 0);
}

uint64_t ForcedDeadlock::bytes() const {
    return head_.bytes() + links_.bytes() + open_.bytes() + lost_.bytes() + initial_.capacity() * 8 +
           alive_.capacity() * 4 + queue_.capacity() * 4;
}

}  // namespace gr1x
