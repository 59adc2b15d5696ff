#include "solver/labelled_arena.h"

#include <algorithm>
#include <set>
#include <stdexcept>

#include "solver/compiled_formula.h"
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

constexpr uint32_t kNone = 0xffffffffU;

bool packed_less(const uint64_t* a, const uint64_t* b, uint32_t words) {
    return std::lexicographical_compare(a, a + words, b, b + words);
}

// `bits` over old ids, re-indexed to the kept ids `kept` (old ids, ascending).
Bitset reindex(const Bitset& bits, const std::vector<uint32_t>& kept) {
    Bitset out(static_cast<uint32_t>(kept.size()));
    for (uint32_t k = 0; k < kept.size(); ++k)
        if (bits.test(kept[k])) out.set(k);
    return out;
}

}  // namespace

LabelledArena::LabelledArena(const Gr1Spec& spec, DroppableConjuncts droppable, const ArenaOptions& options)
    : droppable_(std::move(droppable)), num_goals_(static_cast<uint32_t>(spec.part(Part::SysGoals).size())) {
    for (const uint32_t g : droppable_.sys_goals)
        if (g >= num_goals_) throw std::out_of_range("LabelledArena: unknown system goal");
    const auto trans = compile(spec, Part::SysTrans, droppable_.sys_trans);
    const auto init = compile(spec, Part::SysInit, droppable_.sys_init);
    base_ = build_arena(without(spec, droppable_), options);
    const uint32_t n = base_.num_vars;
    satisfies_.assign(trans.size(), Bitset(base_.num_edges()));
    init_satisfies_.assign(init.size(), Bitset(base_.num_states()));
    by_valuation_.resize(base_.num_states());
    for (uint32_t s = 0; s < base_.num_states(); ++s) by_valuation_[s] = s;
    const uint32_t words = base_.codec.words();
    std::sort(by_valuation_.begin(), by_valuation_.end(), [&](uint32_t a, uint32_t b) {
        return packed_less(base_.packed.data() + size_t{a} * words, base_.packed.data() + size_t{b} * words, words);
    });
    std::vector<int32_t> slots(2 * size_t{n}, 0);
    for (uint32_t s = 0; s < base_.num_states(); ++s) {
        base_.codec.unpack(base_.packed.data() + size_t{s} * base_.codec.words(), slots.data());
        for (size_t k = 0; k < init.size(); ++k)
            if (init[k].eval(slots.data())) init_satisfies_[k].set(s);
        if (trans.empty()) continue;
        for (uint32_t e = base_.edge_begin[base_.move_begin[s]]; e < base_.edge_begin[base_.move_begin[s + 1]]; ++e) {
            const uint32_t t = base_.edge_target[e];
            base_.codec.unpack(base_.packed.data() + size_t{t} * base_.codec.words(), slots.data() + n);
            for (size_t k = 0; k < trans.size(); ++k)
                if (trans[k].eval(slots.data())) satisfies_[k].set(e);
        }
    }
}

std::optional<uint32_t> LabelledArena::find_state(const Valuation& v) const {
    const uint32_t words = base_.codec.words();
    std::vector<uint64_t> key(words, 0);
    if (v.size() != base_.num_vars) return std::nullopt;
    base_.codec.pack(v.data(), key.data());
    const uint64_t* packed = base_.packed.data();
    const auto it = std::lower_bound(by_valuation_.begin(), by_valuation_.end(), key, [&](uint32_t s, const auto& k) {
        return packed_less(packed + size_t{s} * words, k.data(), words);
    });
    if (it == by_valuation_.end() || !std::equal(key.begin(), key.end(), packed + size_t{*it} * words))
        return std::nullopt;
    return *it;
}

bool LabelledArena::allowed(const std::vector<bool>& keep, uint32_t edge) const {
    for (size_t k = 0; k < keep.size(); ++k)
        if (keep[k] && !satisfies_[k].test(edge)) return false;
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

Bitset LabelledArena::allowed_edges(const std::vector<bool>& keep) const {
    Bitset allowed(base_.num_edges(), true);
    for (size_t k = 0; k < keep.size(); ++k)
        if (keep[k]) allowed &= satisfies_[k];
    return allowed;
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

Arena LabelledArena::restrict(const KeptConjuncts& keep) const { return filtered(keep, true); }

Arena LabelledArena::filtered(const KeptConjuncts& keep, bool with_states) const {
    check_size(keep.sys_trans, droppable_.sys_trans.size());
    check_size(keep.sys_init, droppable_.sys_init.size());
    check_size(keep.sys_goals, droppable_.sys_goals.size());
    const Arena& b = base_;
    const Bitset allowed = allowed_edges(keep.sys_trans);
    const Bitset start = starts(keep.sys_init);
    // The states reachable from the kept starts over the allowed edges, renumbered in order.
    const uint32_t n = b.num_states();
    std::vector<uint32_t> id(n, kNone);
    std::vector<uint32_t> queue;
    auto reach = [&](uint32_t s) {
        if (id[s] != kNone) return;
        id[s] = 0;
        queue.push_back(s);
    };
    start.for_each(reach);
    for (size_t h = 0; h < queue.size(); ++h) {
        const uint32_t s = queue[h];
        for (uint32_t e = b.edge_begin[b.move_begin[s]]; e < b.edge_begin[b.move_begin[s + 1]]; ++e)
            if (allowed.test(e)) reach(b.edge_target[e]);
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
    std::vector<uint32_t> kept;  // new edge -> base edge
    kept.reserve(b.num_edges());
    a.edge_target.reserve(b.num_edges());
    a.edge_move.reserve(b.num_edges());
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
            for (uint32_t e = b.edge_begin[m]; e < b.edge_begin[m + 1]; ++e) {
                if (!allowed.test(e)) continue;
                kept.push_back(e);
                a.edge_target.push_back(id[b.edge_target[e]]);
                a.edge_move.push_back(a.num_moves() - 1);
            }
        }
    }
    const auto reached = static_cast<uint32_t>(order.size());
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

bool LabelledArena::realizable(const KeptConjuncts& keep, InitSemantics init) const {
    const Arena a = filtered(keep, false);
    SysFixpointOptions o;
    o.keep_going = [&](const Bitset& upper) { return initial_condition_holds(a, upper, init); };
    const SysFixpoint fp = solve_sys_fixpoint(a, o);
    return fp.complete && initial_condition_holds(a, fp.winning, init);
}

}  // namespace gr1x
