#include "solver/superset_winning.h"

#include <algorithm>
#include <stdexcept>

#include "solver/sys_fixpoint.h"

namespace gr1x {

SupersetWinning::SupersetWinning(const LabelledArena& family, KeptConjuncts u, InitSemantics init)
    : family_(&family), u_(std::move(u)), init_(init), arena_(family.restrict_ids(u_, id_)) {
    const SysFixpoint fp = solve_sys_fixpoint(arena_, SysFixpointOptions{});
    if (!fp.complete) throw std::logic_error("SupersetWinning: the fixpoint stopped early");
    winning_ = fp.winning;
    realizable_ = initial_condition_holds(arena_, winning_, init_);
    replied_ = Bitset(arena_.num_moves());
    open_.assign(arena_.num_states(), 0);
    for (uint32_t m = 0; m < arena_.num_moves(); ++m) {
        for (uint32_t e = arena_.edge_begin[m]; e < arena_.edge_begin[m + 1] && !replied_.test(m); ++e)
            if (winning_.test(arena_.edge_target[e])) replied_.set(m);
        if (!replied_.test(m)) ++open_[arena_.move_state[m]];
    }
    // Per state, the open moves with an edge into it (a move repeats once per such edge).
    open_pred_begin_.assign(size_t{arena_.num_states()} + 1, 0);
    for (uint32_t t = 0; t < arena_.num_states(); ++t) {
        for (uint32_t r = arena_.rev_begin[t]; r < arena_.rev_begin[t + 1]; ++r) {
            const uint32_t m = arena_.edge_move[arena_.rev_edge[r]];
            if (!replied_.test(m)) open_preds_.push_back(m);
        }
        open_pred_begin_[t + 1] = static_cast<uint32_t>(open_preds_.size());
    }
    group_of_.assign(arena_.num_states(), LabelledArena::kNoState);
    group_missing_.assign(arena_.num_init_groups(), false);
    for (uint32_t g = 0; g < arena_.num_init_groups(); ++g) {
        bool some = false;
        for (uint32_t k = arena_.init_group_begin[g]; k < arena_.init_group_begin[g + 1]; ++k) {
            const uint32_t s = arena_.init_group_states[k];
            group_of_[s] = g;
            some = some || winning_.test(s);
            missing_ += init_ == InitSemantics::All && !winning_.test(s) ? 1 : 0;
        }
        group_missing_[g] = init_ != InitSemantics::All && !some;
        missing_ += group_missing_[g] ? 1 : 0;
    }
}

uint64_t SupersetWinning::bytes() const {
    return arena_.bytes() + 4 * (uint64_t{id_.size()} + open_.size() + group_of_.size()) + winning_.bytes() +
           replied_.bytes() + open_pred_begin_.bytes() + open_preds_.bytes() + group_missing_.size() / 8;
}

bool SupersetWinning::covers(const KeptConjuncts& keep) const { return keeps_within(keep, u_); }

std::vector<uint32_t> SupersetWinning::moves_gaining_replies(const KeptConjuncts& keep) const {
    const Arena& b = family_->base();
    std::vector<uint32_t> out;
    for (uint32_t k = 0; k < keep.sys_trans.size(); ++k) {
        if (!u_.sys_trans[k] || keep.sys_trans[k]) continue;
        for (const uint32_t e : family_->violators(k)) {
            const uint32_t bm = b.edge_move[e];
            const uint32_t s = id_[b.move_state[bm]];
            const uint32_t t = id_[b.edge_target[e]];
            if (s == LabelledArena::kNoState || t == LabelledArena::kNoState || !winning_.test(t) ||
                !family_->allowed(keep.sys_trans, e))
                continue;
            // restrict() keeps every move of a reached state, in order.
            out.push_back(arena_.move_begin[s] + (bm - b.move_begin[b.move_state[bm]]));
        }
    }
    return out;
}

/*----------------------------------------------------------------------------------------
 | The robot's attractor of winning_ in the member's game, over arena_'s states: a state
 | joins when each of its moves has a reply into the set, by an edge of U or by a reply
 | into winning_ that only dropped safeties forbade. Sound because the member's robot has
 | every move U's robot has, the same environment and no more goals; incomplete (replies
 | into other states are not used), so false means "not proved". Stops as soon as the
 | initial condition holds.
 *--------------------------------------------------------------------------------------*/
bool SupersetWinning::proves_realizable(const KeptConjuncts& keep) const {
    if (realizable_) return true;
    const std::vector<uint32_t> gaining = moves_gaining_replies(keep);
    if (gaining.empty()) return false;
    Bitset in = winning_;
    Bitset replied = replied_;
    std::vector<uint32_t> open = open_;
    std::vector<bool> group_missing = group_missing_;
    uint32_t missing = missing_;
    std::vector<uint32_t> queue;
    auto join = [&](uint32_t s) {
        in.set(s);
        queue.push_back(s);
        const uint32_t g = group_of_[s];
        if (g == LabelledArena::kNoState) return;
        if (init_ == InitSemantics::All) {
            --missing;
        } else if (group_missing[g]) {
            group_missing[g] = false;
            --missing;
        }
    };
    auto reply = [&](uint32_t m) {
        if (replied.test(m)) return;
        replied.set(m);
        const uint32_t s = arena_.move_state[m];
        if (--open[s] == 0 && !in.test(s)) join(s);
    };
    for (const uint32_t m : gaining) reply(m);
    for (size_t h = 0; h < queue.size() && missing > 0; ++h) {
        const uint32_t t = queue[h];
        for (uint32_t r = open_pred_begin_[t]; r < open_pred_begin_[t + 1]; ++r) reply(open_preds_[r]);
    }
    return missing == 0;
}

}  // namespace gr1x
