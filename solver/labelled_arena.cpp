#include "solver/labelled_arena.h"

#include <algorithm>
#include <optional>
#include <set>
#include <stdexcept>
#include <string>

#include "solver/guard_index.h"
#include "solver/sys_fixpoint.h"

namespace gr1x {

namespace {

Gr1Spec without(const Gr1Spec& spec, const DroppableConjuncts& d) {
    Gr1Spec out = spec;
    for (const auto& [part, list] : {std::pair{Part::SysTrans, &d.sys_trans}, std::pair{Part::SysInit, &d.sys_init}}) {
        const std::set<uint32_t> drop(list->begin(), list->end());
        auto& conjuncts = out.part(part);
        conjuncts.clear();
        for (uint32_t k = 0; k < spec.part(part).size(); ++k)
            if (drop.count(k) == 0) conjuncts.push_back(spec.part(part)[k]);
    }
    return out;
}

std::vector<CompiledFormula> compile(const Gr1Spec& spec, Part part, const std::vector<uint32_t>& which) {
    std::vector<CompiledFormula> out;
    const auto n = static_cast<uint32_t>(spec.variables.size());
    for (const uint32_t k : which) out.emplace_back(spec.part(part).at(k).formula, n);
    return out;
}

void check_size(const std::vector<bool>& keep, size_t n) {
    if (keep.size() != n) throw std::invalid_argument("LabelledArena: the kept flags do not match the droppable list");
}

constexpr uint32_t kNone = LabelledArena::kNoState;

// `bits` over old ids, re-indexed to the kept ids `kept` (old ids, ascending).
Bitset reindex(const Bitset& bits, const std::vector<uint32_t>& kept) {
    Bitset out(static_cast<uint32_t>(kept.size()));
    for (uint32_t k = 0; k < kept.size(); ++k)
        if (bits.test(kept[k])) out.set(k);
    return out;
}

}  // namespace

bool flags_within(const std::vector<bool>& a, const std::vector<bool>& b) {
    if (a.size() != b.size()) return false;
    for (size_t k = 0; k < a.size(); ++k)
        if (a[k] && !b[k]) return false;
    return true;
}

bool keeps_within(const KeptConjuncts& k, const KeptConjuncts& u) {
    return flags_within(k.sys_trans, u.sys_trans) && flags_within(k.sys_goals, u.sys_goals) && k.sys_init == u.sys_init;
}

LabelledArena::LabelledArena(const Gr1Spec& spec, DroppableConjuncts droppable, const ArenaOptions& options,
                             const ResourceBudget* outer)
    : droppable_(std::move(droppable)), num_goals_(static_cast<uint32_t>(spec.part(Part::SysGoals).size())) {
    for (const uint32_t g : droppable_.sys_goals)
        if (g >= num_goals_) throw std::out_of_range("LabelledArena: unknown system goal");
    const auto trans = compile(spec, Part::SysTrans, droppable_.sys_trans);
    const auto init = compile(spec, Part::SysInit, droppable_.sys_init);
    ResourceBudget budget = outer != nullptr ? outer->within(options.limits.max_states, options.limits.max_memory_bytes)
                                             : ResourceBudget(options.limits);
    base_ = build_arena(without(spec, droppable_), options, budget);
    by_valuation_ = StateIndex(base_);
    label_initial_states(init);
    label_edges(trans, budget);
    index_labels(static_cast<uint32_t>(trans.size()));
}

void LabelledArena::label_initial_states(const std::vector<CompiledFormula>& init) {
    init_satisfies_.assign(init.size(), Bitset(base_.num_states()));
    std::vector<int32_t> slots(2 * size_t{base_.num_vars}, 0);
    for (uint32_t s = 0; s < base_.num_states() && !init.empty(); ++s) {
        base_.codec.unpack(base_.packed.data() + size_t{s} * base_.codec.words(), slots.data());
        for (size_t k = 0; k < init.size(); ++k)
            if (init[k].eval(slots.data())) init_satisfies_[k].set(s);
    }
}

/*----------------------------------------------------------------------------------------
 | Pre: base_ built. Post: label_begin_/labels_ list, for every edge, the droppable safeties
 | it violates, ascending. A safety is evaluated per edge only at states where its value
 | depends on the move: where its guard fails, or its current-state part decides it, the
 | whole state's edges are labelled at once.
 *--------------------------------------------------------------------------------------*/
void LabelledArena::label_edges(const std::vector<CompiledFormula>& trans, const ResourceBudget& budget) {
    const Arena& b = base_;
    const uint32_t n = b.num_vars;
    GuardIndex guards;  // at a state only those whose guard holds (and the unguarded) can be violated
    for (uint32_t k = 0; k < trans.size(); ++k) guards.add(k, trans[k], [&](uint32_t slot) { return slot < n; });
    std::vector<bool> current(2 * size_t{n}, false);
    std::fill(current.begin(), current.begin() + n, true);
    std::vector<int32_t> slots(2 * size_t{n}, 0);
    std::vector<std::pair<uint32_t, uint32_t>> pairs;  // (edge, safety) violations of one state
    std::vector<uint32_t> open;                        // safeties that depend on the move
    label_begin_.assign(size_t{b.num_edges()} + 1, 0);
    const uint64_t base_bytes = by_valuation_.bytes() + label_begin_.bytes();  // beside the held arena
    for (uint32_t s = 0; s < b.num_states(); ++s) {
        const uint32_t e0 = b.edge_begin[b.move_begin[s]];
        const uint32_t e1 = b.edge_begin[b.move_begin[s + 1]];
        b.codec.unpack(b.packed.data() + size_t{s} * b.codec.words(), slots.data());
        pairs.clear();
        open.clear();
        guards.for_each(slots.data(), [&](uint32_t k) {
            const uint8_t v = trans[k].eval3(slots.data(), current);
            if (v == 0)
                for (uint32_t e = e0; e < e1; ++e) pairs.emplace_back(e, k);
            else if (v == 2)
                open.push_back(k);
            return true;
        });
        for (uint32_t e = e0; e < e1 && !open.empty(); ++e) {
            b.codec.unpack(b.packed.data() + size_t{b.edge_target[e]} * b.codec.words(), slots.data() + n);
            for (const uint32_t k : open)
                if (!trans[k].eval(slots.data())) pairs.emplace_back(e, k);
        }
        std::sort(pairs.begin(), pairs.end());
        size_t i = 0;
        for (uint32_t e = e0; e < e1; ++e) {
            label_begin_[e] = static_cast<uint32_t>(labels_.size());
            for (; i < pairs.size() && pairs[i].first == e; ++i) labels_.push_back(pairs[i].second);
        }
        if ((s & 0xff) == 0)
            budget.check(base_bytes + labels_.bytes(), [&] {
                return "while labelling the arena of the core's checks, after " + std::to_string(s) + " of " +
                       std::to_string(b.num_states()) + " states";
            });
    }
    label_begin_[b.num_edges()] = static_cast<uint32_t>(labels_.size());
}

// Post: violator_begin_/violators_ and free_begin_/free_edges_ from the labels.
void LabelledArena::index_labels(uint32_t num_conjuncts) {
    const Arena& b = base_;
    violator_begin_.assign(size_t{num_conjuncts} + 1, 0);
    for (const uint32_t k : labels_) ++violator_begin_[k + 1];
    for (uint32_t k = 0; k < num_conjuncts; ++k) violator_begin_[k + 1] += violator_begin_[k];
    violators_.resize(labels_.size());
    std::vector<uint32_t> fill(violator_begin_.begin(), violator_begin_.end() - 1);
    free_begin_.assign(size_t{b.num_moves()} + 1, 0);
    for (uint32_t m = 0; m < b.num_moves(); ++m) {
        free_begin_[m] = static_cast<uint32_t>(free_edges_.size());
        for (uint32_t e = b.edge_begin[m]; e < b.edge_begin[m + 1]; ++e) {
            if (label_begin_[e] == label_begin_[e + 1]) free_edges_.push_back(e);
            for (uint32_t l = label_begin_[e]; l < label_begin_[e + 1]; ++l) violators_[fill[labels_[l]]++] = e;
        }
    }
    free_begin_[b.num_moves()] = static_cast<uint32_t>(free_edges_.size());
}

std::optional<uint32_t> LabelledArena::find_state(const Valuation& v) const {
    if (v.size() != base_.num_vars) return std::nullopt;
    return by_valuation_.find(base_, v.data());
}

bool LabelledArena::allowed(const std::vector<bool>& keep, uint32_t edge) const {
    for (uint32_t l = label_begin_[edge]; l < label_begin_[edge + 1]; ++l)
        if (keep[labels_[l]]) return false;
    return true;
}

bool LabelledArena::same_input(uint32_t move, const Valuation& input) const {
    const size_t width = base_.env_vars.size();
    for (size_t k = 0; k < width; ++k)
        if (base_.inputs[size_t{base_.move_input[move]} * width + k] != input.at(base_.env_vars[k])) return false;
    return true;
}

std::optional<std::vector<Valuation>> LabelledArena::successors(const KeptConjuncts& keep, const Valuation& state,
                                                                const Valuation& input) const {
    check_size(keep.sys_trans, droppable_.sys_trans.size());
    const std::optional<uint32_t> s = find_state(state);
    if (!s) return std::nullopt;
    for (uint32_t m = base_.move_begin[*s]; m < base_.move_begin[*s + 1]; ++m) {
        if (!same_input(m, input)) continue;
        std::vector<Valuation> out;
        for (uint32_t e = base_.edge_begin[m]; e < base_.edge_begin[m + 1]; ++e)
            if (allowed(keep.sys_trans, e)) out.push_back(base_.state(base_.edge_target[e]));
        return out;
    }
    return std::nullopt;
}

std::vector<Valuation> LabelledArena::starts(const KeptConjuncts& keep, const Valuation& input) const {
    check_size(keep.sys_init, droppable_.sys_init.size());
    std::vector<Valuation> out;
    starts(keep.sys_init).for_each([&](uint32_t s) {
        Valuation v = base_.state(s);
        bool same = true;
        for (const uint32_t x : base_.env_vars) same = same && v[x] == input.at(x);
        if (same) out.push_back(std::move(v));
    });
    return out;
}

std::vector<uint32_t> LabelledArena::extra_edges(const std::vector<bool>& keep) const {
    std::vector<uint32_t> out;
    for (uint32_t k = 0; k < keep.size(); ++k) {
        if (keep[k]) continue;
        const auto mid = static_cast<std::ptrdiff_t>(out.size());
        for (uint32_t v = violator_begin_[k]; v < violator_begin_[k + 1]; ++v)
            if (allowed(keep, violators_[v])) out.push_back(violators_[v]);
        std::inplace_merge(out.begin(), out.begin() + mid, out.end());  // each safety's list is ascending
    }
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

template <class F>
void LabelledArena::for_each_allowed(uint32_t m, const std::vector<uint32_t>& extra, F&& f) const {
    const uint32_t* free = free_edges_.data() + free_begin_[m];
    const uint32_t* free_end = free_edges_.data() + free_begin_[m + 1];
    auto x = std::lower_bound(extra.begin(), extra.end(), base_.edge_begin[m]);
    const auto x_end = std::lower_bound(x, extra.end(), base_.edge_begin[m + 1]);
    while (free != free_end || x != x_end) {
        if (x == x_end || (free != free_end && *free < *x))
            f(*free++);
        else
            f(*x++);
    }
}

std::vector<Bitset> LabelledArena::kept_goals(const std::vector<bool>& keep) const {
    std::set<uint32_t> dropped;
    for (size_t k = 0; k < keep.size(); ++k)
        if (!keep[k]) dropped.insert(droppable_.sys_goals[k]);
    std::vector<Bitset> out;
    for (uint32_t g = 0; g < num_goals_; ++g)
        if (dropped.count(g) == 0) out.push_back(base_.sys_goals[g]);
    if (out.empty()) out.emplace_back(base_.num_edges(), true);  // no goal: one TRUE goal
    return out;
}

Bitset LabelledArena::starts(const std::vector<bool>& keep) const {
    Bitset start = base_.initial;
    for (size_t k = 0; k < keep.size(); ++k)
        if (keep[k]) start &= init_satisfies_[k];
    return start;
}

Arena LabelledArena::restrict(const KeptConjuncts& keep) const {
    std::vector<uint32_t> id;
    return filtered(keep, true, id);
}

Arena LabelledArena::restrict_ids(const KeptConjuncts& keep, std::vector<uint32_t>& id) const {
    return filtered(keep, false, id);
}

Arena LabelledArena::filtered(const KeptConjuncts& keep, bool with_states, std::vector<uint32_t>& id) const {
    check_size(keep.sys_trans, droppable_.sys_trans.size());
    check_size(keep.sys_init, droppable_.sys_init.size());
    check_size(keep.sys_goals, droppable_.sys_goals.size());
    const Arena& b = base_;
    const std::vector<uint32_t> extra = extra_edges(keep.sys_trans);
    const Bitset start = starts(keep.sys_init);
    // The states reachable from the kept starts over the allowed edges, renumbered in order.
    const uint32_t n = b.num_states();
    id.assign(n, kNone);
    std::vector<uint32_t> queue;
    auto reach = [&](uint32_t s) {
        if (id[s] != kNone) return;
        id[s] = 0;
        queue.push_back(s);
    };
    start.for_each(reach);
    for (size_t h = 0; h < queue.size(); ++h) {
        const uint32_t s = queue[h];
        for (uint32_t m = b.move_begin[s]; m < b.move_begin[s + 1]; ++m)
            for_each_allowed(m, extra, [&](uint32_t e) { reach(b.edge_target[e]); });
    }
    std::vector<uint32_t> order;  // new id -> base state
    order.reserve(queue.size());
    for (uint32_t s = 0; s < n; ++s)
        if (id[s] != kNone) {
            id[s] = static_cast<uint32_t>(order.size());
            order.push_back(s);
        }
    Arena a;
    a.codec = b.codec;
    a.num_vars = b.num_vars;
    a.env_vars = b.env_vars;
    a.sys_vars = b.sys_vars;
    a.inputs = b.inputs;
    const uint32_t words = b.codec.words();
    if (with_states) a.packed.reserve(size_t{words} * order.size());
    std::vector<uint32_t> kept;                              // new edge -> base edge
    const size_t bound = free_edges_.size() + extra.size();  // the allowed edges, reached or not
    kept.reserve(bound);
    a.edge_target.reserve(bound);
    a.edge_move.reserve(bound);
    a.move_begin.reserve(order.size() + 1);
    for (const uint32_t s : order) {
        if (with_states)
            a.packed.insert(a.packed.end(), b.packed.begin() + size_t{s} * words,
                            b.packed.begin() + size_t{s + 1} * words);
        a.move_begin.push_back(static_cast<uint32_t>(a.move_state.size()));
        for (uint32_t m = b.move_begin[s]; m < b.move_begin[s + 1]; ++m) {
            a.move_state.push_back(id[s]);
            a.move_input.push_back(b.move_input[m]);
            a.edge_begin.push_back(static_cast<uint32_t>(kept.size()));
            for_each_allowed(m, extra, [&](uint32_t e) {
                kept.push_back(e);
                a.edge_target.push_back(id[b.edge_target[e]]);
                a.edge_move.push_back(a.num_moves() - 1);
            });
        }
    }
    const auto reached = static_cast<uint32_t>(order.size());
    a.expanded = reached;
    a.move_begin.push_back(static_cast<uint32_t>(a.move_state.size()));
    a.edge_begin.push_back(static_cast<uint32_t>(kept.size()));
    a.rev_begin.assign(size_t{reached} + 1, 0);
    for (const uint32_t t : a.edge_target) ++a.rev_begin[t + 1];
    for (uint32_t t = 0; t < reached; ++t) a.rev_begin[t + 1] += a.rev_begin[t];
    a.rev_edge.resize(kept.size());
    std::vector<uint32_t> fill(a.rev_begin.begin(), a.rev_begin.end() - 1);
    for (uint32_t e = 0; e < a.num_edges(); ++e) a.rev_edge[fill[a.edge_target[e]]++] = e;
    for (const auto& g : b.env_goals) a.env_goals.push_back(reindex(g, kept));
    for (const auto& g : kept_goals(keep.sys_goals)) a.sys_goals.push_back(reindex(g, kept));
    a.initial = reindex(start, order);
    a.env_init = reindex(b.env_init, order);
    Bitset sys_init = b.sys_init;
    for (size_t k = 0; k < keep.sys_init.size(); ++k)
        if (keep.sys_init[k]) sys_init &= init_satisfies_[k];
    a.sys_init = reindex(sys_init, order);
    a.init_group_begin.push_back(0);
    for (uint32_t g = 0; g < b.num_init_groups(); ++g) {
        for (uint32_t k = b.init_group_begin[g]; k < b.init_group_begin[g + 1]; ++k)
            if (start.test(b.init_group_states[k])) a.init_group_states.push_back(id[b.init_group_states[k]]);
        a.init_group_begin.push_back(static_cast<uint32_t>(a.init_group_states.size()));
    }
    return a;
}

uint64_t LabelledArena::bytes() const {
    return base_.bytes() + by_valuation_.bytes() + label_begin_.bytes() + labels_.bytes() + violator_begin_.bytes() +
           violators_.bytes() + free_begin_.bytes() + free_edges_.bytes() +
           init_satisfies_.size() * Bitset(base_.num_states()).bytes();
}

bool LabelledArena::realizable(const KeptConjuncts& keep, InitSemantics init, const ResourceBudget* outer) const {
    std::vector<uint32_t> id;
    const Arena a = filtered(keep, false, id);
    std::optional<ResourceBudget> budget;
    if (outer != nullptr) {
        budget.emplace(*outer);
        budget->hold(a.bytes());  // the filtered arena, while its fixpoint runs
        budget->check(0, [] { return std::string("after filtering the labelled arena"); });
    }
    SysFixpointOptions o;
    o.budget = budget ? &*budget : nullptr;
    o.keep_going = [&](const Bitset& upper) { return initial_condition_holds(a, upper, init); };
    const SysFixpoint fp = solve_sys_fixpoint(a, o);
    return fp.complete && initial_condition_holds(a, fp.winning, init);
}

}  // namespace gr1x
