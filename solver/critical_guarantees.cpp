#include "solver/critical_guarantees.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <optional>
#include <stdexcept>
#include <string>
#include <unordered_map>

#include "solver/compiled_formula.h"
#include "solver/guard_index.h"
#include "solver/lost_states.h"
#include "solver/move_enumerator.h"
#include "solver/state_index.h"
#include "solver/sys_fixpoint.h"

namespace gr1x {

namespace {

constexpr size_t kMaxStartClasses = 64;        // classes of the starts that need a proof
constexpr uint32_t kClassesPerSafety = 4096;   // classes tried as the escape of one safety
constexpr uint32_t kPollsPerEnumeration = 64;  // of 4096 search steps each: then not proved
constexpr size_t kEnumeratorsKept = 64;        // reply enumerators cached by conjunct set
constexpr size_t kMaxMissingGroups = 64;       // initial inputs without a start in W
constexpr uint32_t kOutsideTargets = 8;        // replies outside the arena looked at per move
constexpr uint32_t kOutsideInputs = 64;        // environment moves there, at most
constexpr size_t kGoalsTried = 8;              // goals proved by a fixpoint each, at most
// The safeties' proofs stop after this many moves examined and replies looked up, plus
// 4 per edge of the arena: a bounded multiple of what the arena cost.
constexpr uint64_t kBaseWork = uint64_t{1} << 20;

struct Abandoned {};  // an enumeration of replies took too long

class Prover {
public:
    Prover(const Gr1Spec& spec, const Arena& arena, InitSemantics init, const std::vector<uint32_t>& safeties,
           const ResourceBudget* budget);
    [[nodiscard]] bool goal(uint32_t g) const;
    [[nodiscard]] bool without_goals() const;
    // What the spec's fixpoint cost (attractor passes times the arena's size): each goal's
    // proof costs about as much.
    [[nodiscard]] uint64_t fixpoint_work() const { return fixpoint_work_; }
    [[nodiscard]] uint64_t max_work() const { return max_work_; }
    [[nodiscard]] bool initial(uint32_t c) const;
    [[nodiscard]] bool safety(uint32_t c);

private:
    struct Replies {
        MoveEnumerator enumerator;
        size_t hint = 0;  // the reply row that last led into W: tried first
    };
    void make_classes(const std::vector<uint32_t>& safeties);
    void make_needs();
    [[nodiscard]] bool escapes(uint32_t cls, uint32_t c);
    [[nodiscard]] bool reply_into_win(uint32_t m, uint32_t c, const std::vector<uint32_t>& active, int32_t* slots);
    [[nodiscard]] bool wins_in_one(const std::vector<int32_t>& state, uint32_t c);
    // The conjuncts that can fail at `slots` (current values), ascending, less c; `has_c`:
    // c was among them.
    [[nodiscard]] std::vector<uint32_t> active_at(const int32_t* slots, uint32_t c, bool& has_c) const;
    // The classes, ascending, whose value of proj_[*by] is `value` (all without `by`).
    [[nodiscard]] std::vector<uint32_t> classes_with(std::optional<size_t> by, int64_t value) const;
    // en.solutions(slots) within kPollsPerEnumeration polls; false when abandoned.
    [[nodiscard]] bool enumerate(MoveEnumerator& en, int32_t* slots, MoveEnumerator::Solutions& out);
    [[nodiscard]] bool in_win(const std::vector<int32_t>& values) const {
        const std::optional<uint32_t> t = index_.find(a_, values.data());
        return t && win_.test(*t);
    }
    Replies& enumerator(const std::vector<uint32_t>& active);
    // Checks the limits with what the proofs hold beside the arena (its indices, the
    // classes, the reply enumerators' caches).
    void check(const std::string& where) const {
        if (budget_ == nullptr) return;
        uint64_t held = tables_bytes_;
        for (const auto& [key, r] : enumerators_) held += r.enumerator.cache_bytes() + 4 * key.size();
        held += wins_memo_.size() * (64 + 4 * uint64_t{n_});
        budget_->check(held, [&] { return "while proving guarantees critical, " + where; });
    }

    const Gr1Spec& spec_;
    const Arena& a_;
    InitSemantics init_;
    const ResourceBudget* budget_;
    uint32_t n_;
    Bitset win_;
    std::vector<CompiledFormula> trans_;
    GuardIndex guards_;                // trans_ by their guards over the current state
    StateIndex index_;                 // the arena's states by valuation
    std::vector<SlotDomain> domains_;  // every slot's
    std::vector<uint32_t> sys_next_;   // the slots a reply assigns
    std::vector<uint32_t> proj_;       // the system variables that classes agree on
    std::vector<uint32_t> class_of_;   // per state
    // Per variable of proj_: (value, class) for every class, ascending.
    std::vector<std::vector<std::pair<int32_t, uint32_t>>> by_value_;
    std::vector<uint32_t> class_begin_, class_states_;  // per class its states outside W (CSR)
    std::vector<std::vector<uint32_t>> sure_;           // per class: the classes it surely reaches next
    // Each requirement: one of these start classes must reach an escape (a start outside W
    // under `all`; an initial input without a start in W otherwise).
    std::vector<std::vector<uint32_t>> needs_;
    std::vector<Bitset> reach_;  // per start class (indices in needs_): the classes it surely reaches
    bool classes_ok_ = false;
    std::map<std::vector<uint32_t>, Replies> enumerators_;
    std::map<std::vector<int32_t>, bool> wins_memo_;  // wins_in_one's answers for the safety being proved
    std::optional<MoveEnumerator> env_moves_;         // the environment's next values under rho_e
    uint32_t polls_ = 0;
    uint64_t tables_bytes_ = 0;  // the index and the classes
    uint64_t work_ = 0;          // moves examined and replies looked up by the safeties' proofs
    uint64_t max_work_ = 0;
    uint64_t fixpoint_work_ = 0;
};

Prover::Prover(const Gr1Spec& spec, const Arena& arena, InitSemantics init, const std::vector<uint32_t>& safeties,
               const ResourceBudget* budget)
    : spec_(spec),
      a_(arena),
      init_(init),
      budget_(budget),
      n_(arena.num_vars),
      trans_(compile_part(spec, Part::SysTrans)) {
    SysFixpointOptions fo;
    fo.budget = budget;
    const SysFixpoint fp = solve_sys_fixpoint(a_, fo);
    win_ = fp.winning;
    fixpoint_work_ = fp.attractor_passes * (uint64_t{a_.num_edges()} + a_.num_states());
    for (uint32_t k = 0; k < trans_.size(); ++k) guards_.add(k, trans_[k], [&](uint32_t slot) { return slot < n_; });
    index_ = StateIndex(a_);
    domains_ = slot_domains(spec);
    sys_next_ = next_slots(a_.sys_vars, n_);
    max_work_ = kBaseWork + 4 * uint64_t{a_.num_edges()};
    env_moves_.emplace(next_slots(a_.env_vars, n_), compile_part(spec, Part::EnvTrans), domains_);
    env_moves_->set_poll([this] {
        if (++polls_ > kPollsPerEnumeration) throw Abandoned{};
    });
    make_classes(safeties);
}

/*----------------------------------------------------------------------------------------
 | Post: classes_ok_ when the states split into classes by the guard variables of the
 | safeties, with each class's states outside W, its sure successors, and per start class
 | the classes it surely reaches; otherwise no safety is tried.
 *--------------------------------------------------------------------------------------*/
void Prover::make_classes(const std::vector<uint32_t>& safeties) {
    for (const uint32_t c : safeties) {
        uint32_t slot = 0;
        int64_t value = 0;
        if (c < trans_.size() && trans_[c].guard(slot, value) && slot < n_ &&
            spec_.variables[slot].player == Player::Sys)
            proj_.push_back(slot);
    }
    std::sort(proj_.begin(), proj_.end());
    proj_.erase(std::unique(proj_.begin(), proj_.end()), proj_.end());
    uint64_t radix = 1;
    for (const uint32_t v : proj_) {
        const uint64_t size = spec_.variables[v].domain_size();
        if (radix > (uint64_t{1} << 62) / size) return;
        radix *= size;
    }
    if (proj_.empty()) return;
    std::unordered_map<uint64_t, uint32_t> id;
    by_value_.assign(proj_.size(), {});
    std::vector<int32_t> values(n_);
    class_of_.resize(a_.num_states());
    for (uint32_t s = 0; s < a_.num_states(); ++s) {
        a_.codec.unpack(a_.packed.data() + size_t{s} * a_.codec.words(), values.data());
        uint64_t key = 0;
        for (const uint32_t v : proj_)
            key = key * spec_.variables[v].domain_size() +
                  static_cast<uint64_t>(int64_t{values[v]} - spec_.variables[v].lo);
        const auto [it, added] = id.emplace(key, static_cast<uint32_t>(id.size()));
        if (added)
            for (size_t i = 0; i < proj_.size(); ++i) by_value_[i].emplace_back(values[proj_[i]], it->second);
        class_of_[s] = it->second;
    }
    const auto classes = static_cast<uint32_t>(id.size());
    for (auto& list : by_value_) std::sort(list.begin(), list.end());
    class_begin_.assign(size_t{classes} + 1, 0);
    for (uint32_t s = 0; s < a_.num_states(); ++s)
        if (!win_.test(s)) ++class_begin_[class_of_[s] + 1];
    for (uint32_t k = 0; k < classes; ++k) class_begin_[k + 1] += class_begin_[k];
    class_states_.resize(class_begin_[classes]);
    std::vector<uint32_t> fill(class_begin_.begin(), class_begin_.end() - 1);
    for (uint32_t s = 0; s < a_.num_states(); ++s)
        if (!win_.test(s)) class_states_[fill[class_of_[s]]++] = s;
    sure_.assign(classes, {});
    std::vector<uint32_t> targets, kept;
    for (uint32_t k = 0; k < classes; ++k) {
        bool first = true;
        for (uint32_t i = class_begin_[k]; i < class_begin_[k + 1] && (first || !sure_[k].empty()); ++i) {
            const uint32_t s = class_states_[i];
            for (uint32_t m = a_.move_begin[s]; m < a_.move_begin[s + 1] && (first || !sure_[k].empty()); ++m) {
                targets.clear();
                for (uint32_t e = a_.edge_begin[m]; e < a_.edge_begin[m + 1]; ++e)
                    targets.push_back(class_of_[a_.edge_target[e]]);
                std::sort(targets.begin(), targets.end());
                targets.erase(std::unique(targets.begin(), targets.end()), targets.end());
                if (first) {
                    sure_[k] = targets;
                    first = false;
                } else {
                    kept.clear();
                    std::set_intersection(sure_[k].begin(), sure_[k].end(), targets.begin(), targets.end(),
                                          std::back_inserter(kept));
                    sure_[k].swap(kept);
                }
            }
        }
        if ((k & 0xff) == 0) check("after " + std::to_string(k) + " classes of states");
    }
    tables_bytes_ = index_.bytes() + 4 * (uint64_t{class_of_.capacity()} + class_states_.capacity());
    for (const auto& t : sure_) tables_bytes_ += 24 + 4 * uint64_t{t.capacity()};
    for (const auto& t : by_value_) tables_bytes_ += 24 + 8 * uint64_t{t.capacity()};
    make_needs();
}

// Post: needs_ and reach_, or classes_ok_ stays false.
void Prover::make_needs() {
    std::vector<uint32_t> start_classes;
    for (uint32_t g = 0; g < a_.num_init_groups(); ++g) {
        const uint32_t b = a_.init_group_begin[g], e = a_.init_group_begin[g + 1];
        if (b == e) return;  // an input with no start at all stays one without a safety
        std::vector<uint32_t> need;
        bool won = false;
        for (uint32_t k = b; k < e; ++k) {
            const uint32_t s = a_.init_group_states[k];
            if (init_ == InitSemantics::All) {
                if (!win_.test(s)) needs_.push_back({class_of_[s]});
            } else {
                won = won || win_.test(s);
                need.push_back(class_of_[s]);
            }
        }
        if (init_ != InitSemantics::All && !won) needs_.push_back(std::move(need));
    }
    for (auto& need : needs_) {
        std::sort(need.begin(), need.end());
        need.erase(std::unique(need.begin(), need.end()), need.end());
        start_classes.insert(start_classes.end(), need.begin(), need.end());
    }
    std::sort(needs_.begin(), needs_.end());
    needs_.erase(std::unique(needs_.begin(), needs_.end()), needs_.end());
    std::sort(start_classes.begin(), start_classes.end());
    start_classes.erase(std::unique(start_classes.begin(), start_classes.end()), start_classes.end());
    if (needs_.empty() || start_classes.size() > kMaxStartClasses) return;
    // Start classes become indices into reach_.
    for (auto& need : needs_)
        for (uint32_t& k : need)
            k = static_cast<uint32_t>(std::lower_bound(start_classes.begin(), start_classes.end(), k) -
                                      start_classes.begin());
    const auto classes = static_cast<uint32_t>(sure_.size());
    for (const uint32_t start : start_classes) {
        Bitset seen(classes);
        std::vector<uint32_t> queue{start};
        seen.set(start);
        for (size_t h = 0; h < queue.size(); ++h)
            for (const uint32_t next : sure_[queue[h]])
                if (!seen.test(next)) {
                    seen.set(next);
                    queue.push_back(next);
                }
        reach_.push_back(std::move(seen));
    }
    classes_ok_ = true;
}

Prover::Replies& Prover::enumerator(const std::vector<uint32_t>& active) {
    const auto it = enumerators_.find(active);
    if (it != enumerators_.end()) return it->second;
    if (enumerators_.size() >= kEnumeratorsKept) enumerators_.clear();
    std::vector<CompiledFormula> conjuncts;
    for (const uint32_t k : active) conjuncts.push_back(trans_[k]);
    Replies& r = enumerators_.emplace(active, Replies{MoveEnumerator(sys_next_, std::move(conjuncts), domains_), 0})
                     .first->second;
    r.enumerator.set_poll([this] {
        if (++polls_ > kPollsPerEnumeration) throw Abandoned{};
    });
    return r;
}

bool Prover::enumerate(MoveEnumerator& en, int32_t* slots, MoveEnumerator::Solutions& out) {
    polls_ = 0;
    try {
        out = en.solutions(slots);
        return true;
    } catch (const Abandoned&) {
        return false;
    }
}

std::vector<uint32_t> Prover::active_at(const int32_t* slots, uint32_t c, bool& has_c) const {
    std::vector<uint32_t> out;
    has_c = false;
    guards_.for_each(slots, [&](uint32_t k) {
        if (k == c)
            has_c = true;
        else
            out.push_back(k);
        return true;
    });
    std::sort(out.begin(), out.end());
    return out;
}

// Does move m (slots: the state's current values) have a reply into W under `active`, the
// conjuncts that can fail at the state less c? A reply to a state outside the arena (only
// c forbade reaching it) counts when that state has, under every environment move, a
// reply into W.
bool Prover::reply_into_win(uint32_t m, uint32_t c, const std::vector<uint32_t>& active, int32_t* slots) {
    const size_t width = a_.env_vars.size();
    for (size_t k = 0; k < width; ++k) slots[n_ + a_.env_vars[k]] = a_.inputs[size_t{a_.move_input[m]} * width + k];
    Replies& r = enumerator(active);
    MoveEnumerator::Solutions sol;
    if (!enumerate(r.enumerator, slots, sol)) {
        enumerators_.erase(active);
        return false;
    }
    std::vector<int32_t> target(n_);
    for (const uint32_t v : a_.env_vars) target[v] = slots[n_ + v];
    std::vector<std::vector<int32_t>> outside;  // replies to states outside the arena, a few
    for (uint32_t i = 0; i < sol.count; ++i) {
        const uint32_t j = static_cast<uint32_t>((r.hint + i) % sol.count);
        for (size_t k = 0; k < a_.sys_vars.size(); ++k) target[a_.sys_vars[k]] = sol[j][k];
        const std::optional<uint32_t> t = index_.find(a_, target.data());
        if (++work_ > max_work_) return false;
        if (t && win_.test(*t)) {
            r.hint = j;
            return true;
        }
        if (!t && outside.size() < kOutsideTargets) outside.push_back(target);
    }
    // wins_in_one enumerates again (sol and r are then stale). Many moves of the class reply
    // into the same few states outside: each is judged once per safety.
    return std::any_of(outside.begin(), outside.end(), [&](const auto& v) {
        const auto [it, added] = wins_memo_.try_emplace(v, false);
        if (added) it->second = wins_in_one(v, c);
        return it->second;
    });
}

// Does the system, at `state` (a valuation outside the arena), have under every environment
// move a reply into W that keeps every safety but c?
bool Prover::wins_in_one(const std::vector<int32_t>& state, uint32_t c) {
    std::vector<int32_t> slots(2 * size_t{n_}, 0);
    std::copy(state.begin(), state.end(), slots.begin());
    bool has_c = false;
    const std::vector<uint32_t> active = active_at(slots.data(), c, has_c);
    // The environment's moves there (none: it cannot move, the system wins); their list
    // stays valid below, where only the replies' enumerator runs.
    MoveEnumerator::Solutions inputs;
    if (!enumerate(*env_moves_, slots.data(), inputs) || inputs.count > kOutsideInputs) return false;
    Replies& r = enumerator(active);
    const size_t sys = a_.sys_vars.size();
    std::vector<int32_t> target(n_);
    for (uint32_t i = 0; i < inputs.count; ++i) {
        for (size_t k = 0; k < a_.env_vars.size(); ++k)
            slots[n_ + a_.env_vars[k]] = target[a_.env_vars[k]] = inputs[i][k];
        MoveEnumerator::Solutions sol;
        if (!enumerate(r.enumerator, slots.data(), sol)) {
            enumerators_.erase(active);
            return false;
        }
        bool replied = false;
        for (uint32_t j = 0; sys > 0 && j < sol.count && !replied; ++j) {
            for (size_t k = 0; k < sys; ++k) target[a_.sys_vars[k]] = sol[j][k];
            replied = in_win(target);
        }
        if (!replied) return false;
    }
    return true;
}

// Does every state of class `cls` outside W, under every move, have a reply into W once
// safety c is dropped?
bool Prover::escapes(uint32_t cls, uint32_t c) {
    std::vector<int32_t> slots(2 * size_t{n_}, 0);
    for (uint32_t i = class_begin_[cls]; i < class_begin_[cls + 1]; ++i) {
        const uint32_t s = class_states_[i];
        a_.codec.unpack(a_.packed.data() + size_t{s} * a_.codec.words(), slots.data());
        bool dropped_here = false;
        const std::vector<uint32_t> active = active_at(slots.data(), c, dropped_here);
        for (uint32_t m = a_.move_begin[s]; m < a_.move_begin[s + 1]; ++m) {
            if (++work_ > max_work_) return false;
            bool replied = false;
            for (uint32_t e = a_.edge_begin[m]; e < a_.edge_begin[m + 1] && !replied; ++e)
                replied = win_.test(a_.edge_target[e]);
            if (replied) continue;
            if (!dropped_here || !reply_into_win(m, c, active, slots.data())) return false;
        }
    }
    return true;
}

bool Prover::safety(uint32_t c) {
    if (c >= trans_.size()) throw std::out_of_range("critical_guarantees: unknown system safety");
    check("safety " + std::to_string(c));
    if (!classes_ok_ || work_ > max_work_) return false;
    wins_memo_.clear();
    if (a_.pruned && !current_state_part(spec_.part(Part::SysTrans)[c].formula).is_true()) return false;
    uint32_t slot = 0;
    int64_t value = 0;
    std::optional<size_t> by;  // the class value that c's guard reads, if any
    if (trans_[c].guard(slot, value) && slot < n_) {
        const auto it = std::lower_bound(proj_.begin(), proj_.end(), slot);
        if (it != proj_.end() && *it == slot) by = static_cast<size_t>(it - proj_.begin());
    }
    std::vector<bool> met(needs_.size(), false);
    size_t left = needs_.size();
    uint32_t tried = 0;
    std::vector<size_t> helps;
    for (const uint32_t cls : classes_with(by, value)) {
        if (++work_ > max_work_) return false;
        helps.clear();
        for (size_t r = 0; r < needs_.size(); ++r)
            if (!met[r] &&
                std::any_of(needs_[r].begin(), needs_[r].end(), [&](uint32_t k) { return reach_[k].test(cls); }))
                helps.push_back(r);
        if (helps.empty()) continue;
        if (++tried > kClassesPerSafety) return false;
        if ((tried & 0xff) == 0) check("safety " + std::to_string(c) + ", after " + std::to_string(tried) + " classes");
        if (!escapes(cls, c)) continue;
        for (const size_t r : helps) met[r] = true;
        left -= helps.size();
        if (left == 0) return true;
    }
    return false;
}

std::vector<uint32_t> Prover::classes_with(std::optional<size_t> by, int64_t value) const {
    std::vector<uint32_t> out;
    if (!by) {
        out.resize(sure_.size());
        std::iota(out.begin(), out.end(), 0U);
        return out;
    }
    const auto& list = by_value_[*by];
    auto it = std::lower_bound(list.begin(), list.end(), value,
                               [](const std::pair<int32_t, uint32_t>& e, int64_t v) { return e.first < v; });
    for (; it != list.end() && it->first == value; ++it) out.push_back(it->second);
    return out;
}

bool Prover::goal(uint32_t g) const {
    if (g >= spec_.part(Part::SysGoals).size()) throw std::out_of_range("critical_guarantees: unknown system goal");
    if (a_.sys_goals.size() != spec_.part(Part::SysGoals).size()) return false;
    GoalSets goals{a_.env_goals, {}};
    for (uint32_t j = 0; j < a_.sys_goals.size(); ++j)
        if (j != g) goals.sys.push_back(a_.sys_goals[j]);
    if (goals.sys.empty()) goals.sys.emplace_back(a_.num_edges(), true);
    SysFixpointOptions fo;
    fo.budget = budget_;
    fo.keep_going = [&](const Bitset& upper) { return initial_condition_holds(a_, upper, init_); };
    const SysFixpoint fp = solve_sys_fixpoint(a_, goals, fo);
    return fp.complete && initial_condition_holds(a_, fp.winning, init_);
}

bool Prover::without_goals() const {
    if (spec_.part(Part::SysGoals).empty()) return false;
    GoalSets goals{a_.env_goals, {Bitset(a_.num_edges(), true)}};
    SysFixpointOptions fo;
    fo.budget = budget_;
    fo.keep_going = [&](const Bitset& upper) { return initial_condition_holds(a_, upper, init_); };
    const SysFixpoint fp = solve_sys_fixpoint(a_, goals, fo);
    return fp.complete && initial_condition_holds(a_, fp.winning, init_);
}

bool Prover::initial(uint32_t c) const {
    const auto& part = spec_.part(Part::SysInit);
    if (c >= part.size()) throw std::out_of_range("critical_guarantees: unknown system initial condition");
    if (init_ != InitSemantics::EnvAllSysExists) return false;
    std::vector<CompiledFormula> others;
    for (uint32_t k = 0; k < part.size(); ++k)
        if (k != c) others.emplace_back(part[k].formula, n_);
    std::vector<int32_t> x(n_), v(n_);
    size_t missing = 0;
    for (uint32_t g = 0; g < a_.num_init_groups(); ++g) {
        const uint32_t b = a_.init_group_begin[g], e = a_.init_group_begin[g + 1];
        if (b == e) return false;
        bool won = false;
        for (uint32_t k = b; k < e && !won; ++k) won = win_.test(a_.init_group_states[k]);
        if (won) continue;
        if (++missing > kMaxMissingGroups) return false;
        a_.codec.unpack(a_.packed.data() + size_t{a_.init_group_states[b]} * a_.codec.words(), x.data());
        bool found = false;
        for (uint32_t s = 0; s < a_.num_states() && !found; ++s) {
            if (!win_.test(s)) continue;
            a_.codec.unpack(a_.packed.data() + size_t{s} * a_.codec.words(), v.data());
            found =
                std::all_of(a_.env_vars.begin(), a_.env_vars.end(), [&](uint32_t u) { return v[u] == x[u]; }) &&
                std::all_of(others.begin(), others.end(), [&](const CompiledFormula& f) { return f.eval(v.data()); });
        }
        if (!found) return false;
    }
    return true;
}

}  // namespace

CriticalProofs critical_guarantees(const Gr1Spec& spec, const Arena& arena, InitSemantics init,
                                   const CriticalCandidates& candidates, const ResourceBudget* budget) {
    CriticalProofs out;
    out.sys_trans.assign(candidates.sys_trans.size(), false);
    out.sys_init.assign(candidates.sys_init.size(), false);
    out.sys_goals.assign(candidates.sys_goals.size(), false);
    if (!arena.complete() || arena.num_vars != spec.variables.size()) return out;
    // A dropped variable unpacks to a placeholder, which only the initial conditions may
    // read. The starts come from real inputs (one group each); a system initial condition
    // must not read an input's placeholder, or a start could not be read off its state.
    const std::vector<uint32_t> droppable = unread_but_initial_inputs(spec);
    if (!std::includes(droppable.begin(), droppable.end(), arena.dropped_vars.begin(), arena.dropped_vars.end()))
        return out;
    Prover prover(spec, arena, init, candidates.sys_trans, budget);
    out.without_goals = prover.without_goals();
    // Goals while their fixpoints stay within the safeties' budget (a spec whose fixpoint
    // takes many passes gets none: its checks are cheaper than its proofs would be).
    uint64_t spent = 0;
    for (size_t k = 0; k < candidates.sys_goals.size() && k < kGoalsTried; ++k) {
        spent += prover.fixpoint_work();
        if (spent > prover.max_work()) break;
        out.sys_goals[k] = prover.goal(candidates.sys_goals[k]);
    }
    for (size_t k = 0; k < candidates.sys_init.size(); ++k) out.sys_init[k] = prover.initial(candidates.sys_init[k]);
    for (size_t k = 0; k < candidates.sys_trans.size(); ++k) out.sys_trans[k] = prover.safety(candidates.sys_trans[k]);
    return out;
}

}  // namespace gr1x
