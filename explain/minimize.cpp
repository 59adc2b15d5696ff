#include "explain/minimize.h"

#include <algorithm>
#include <span>
#include <stdexcept>

#include "explain/idle_guarantees.h"

namespace gr1x {

std::vector<GuaranteeRef> guarantee_groups(const Gr1Spec& spec, InitSemantics init) {
    std::vector<GuaranteeRef> out;
    std::vector<Part> parts{Part::SysTrans, Part::SysGoals};
    if (init == InitSemantics::EnvAllSysExists) parts.insert(parts.begin(), Part::SysInit);
    for (const Part p : parts)
        for (uint32_t k = 0; k < spec.part(p).size(); ++k)
            if (spec.part(p)[k].provenance.origin == Origin::User) out.push_back({p, k});
    return out;
}

Gr1Spec restrict_guarantees(const Gr1Spec& spec, const std::vector<GuaranteeRef>& groups,
                            const std::vector<bool>& keep) {
    std::set<GuaranteeRef> dropped;
    for (size_t g = 0; g < groups.size(); ++g)
        if (!keep[g]) dropped.insert(groups[g]);
    Gr1Spec out = spec;
    for (const Part p : kAllParts) {
        auto& list = out.part(p);
        list.clear();
        for (uint32_t k = 0; k < spec.part(p).size(); ++k)
            if (dropped.count({p, k}) == 0) list.push_back(spec.part(p)[k]);
    }
    return out;
}

RealizabilityOracle::RealizabilityOracle(const Gr1Spec& spec, std::vector<GuaranteeRef> groups, SolveOptions options,
                                         ResourceBudget* budget)
    : spec_(spec),
      groups_(std::move(groups)),
      options_(std::move(options)),
      idle_(groups_.size(), false),
      budget_(budget),
      labelled_charge_(budget) {
    const std::vector<uint32_t> idle = idle_safeties(spec);
    for (size_t g = 0; g < groups_.size(); ++g)
        idle_[g] = groups_[g].part == Part::SysTrans && std::binary_search(idle.begin(), idle.end(), groups_[g].index);
    options_.strategy = false;
    options_.counterstrategy = false;
    options_.diagnose = false;
    options_.exact_counts = false;
}

std::vector<bool> RealizabilityOracle::with_idle(std::vector<bool> keep) const {
    for (size_t g = 0; g < keep.size() && g < idle_.size(); ++g) keep[g] = keep[g] || idle_[g];
    return keep;
}

void RealizabilityOracle::set_critical(std::vector<bool> critical) {
    critical_ = std::move(critical);
    critical_list_.clear();
    for (size_t g = 0; g < critical_.size(); ++g) {
        if (g < idle_.size() && idle_[g]) critical_[g] = false;  // kept in every check: dropping one is never asked
        if (critical_[g]) critical_list_.push_back(g);
    }
}

std::optional<bool> RealizabilityOracle::known(const std::vector<bool>& asked) const {
    if (drops_critical(asked)) return true;
    return recorded(with_idle(asked));
}

std::optional<bool> RealizabilityOracle::recorded(const std::vector<bool>& keep) const {
    for (const auto& r : realizable_sets_)
        if (flags_within(keep, r)) return true;
    for (const auto& u : unrealizable_sets_)
        if (flags_within(u, keep)) return false;
    return std::nullopt;
}

bool RealizabilityOracle::drops_critical(const std::vector<bool>& asked) const {
    return std::any_of(critical_list_.begin(), critical_list_.end(),  // critical ones are never idle
                       [&](size_t g) { return g < asked.size() && !asked[g]; });
}

bool RealizabilityOracle::realizable(const std::vector<bool>& asked) {
    if (drops_critical(asked)) {
        ++critical_answers_;
        return true;
    }
    const std::vector<bool> keep = with_idle(asked);
    if (const std::optional<bool> answer = recorded(keep)) return *answer;
    ++checks_;
    // A check filters a copy of the labelled arena's base: without room for one beside it,
    // the labelled arena is dropped and the checks rebuild (each smaller than the base).
    if (labelled_ && budget_ != nullptr && budget_->room(0) < labelled_->base().bytes()) unfocus();
    const std::optional<KeptConjuncts> k = kept(keep);
    const bool result =
        in_phase([&] { return "realizability check " + std::to_string(checks_) + " of the explanation"; },
                 [&] { return k ? solve_labelled(*k) : solve_directly(keep); });
    record(keep, result);
    return result;
}

std::optional<bool> RealizabilityOracle::try_realizable(const std::vector<bool>& keep) {
    if (!check_cap_ || drops_critical(keep) || kept(keep)) return realizable(keep);  // no arena of its own
    struct Uncap {
        bool& capped;
        ~Uncap() { capped = false; }
    } uncap{capped_ = true};
    try {
        return realizable(keep);
    } catch (const OwnCapReached&) {  // the run's deadline still stops the explanation
        return std::nullopt;
    }
}

bool RealizabilityOracle::solve_labelled(const KeptConjuncts& keep) {
    const InitSemantics init = options_.init.value_or(spec_.init);
    if (superset_ && superset_->covers(keep) && superset_->proves_realizable(keep)) {
        ++attraction_proofs_;
        return true;
    }
    const bool result = labelled_->realizable(keep, init, budget_);
    // Solving the expected superset exactly pays once subsets of it turn out realizable
    // (deletion keeping members): after the second such check. An unrealizable set that
    // the solved one does not cover (deletion dropped an initial conjunct) is expected next.
    if (result && !superset_ && expected_ && keeps_within(keep, *expected_) && ++expected_realizable_ == 2) {
        superset_.emplace(*labelled_, *expected_, init);
        charge();
    }
    if (!result && !(superset_ && superset_->covers(keep))) {
        superset_.reset();
        expected_ = keep;
        expected_realizable_ = 0;
    }
    return result;
}

void RealizabilityOracle::expect_subsets_of(const std::vector<bool>& set) {
    std::optional<KeptConjuncts> k = kept(set);
    if (superset_ && k && superset_->member() == *k) return;
    superset_.reset();
    expected_ = std::move(k);
    expected_realizable_ = 0;
}

std::optional<KeptConjuncts> RealizabilityOracle::kept(const std::vector<bool>& asked) const {
    const std::vector<bool> keep = with_idle(asked);
    if (!in_focus(keep)) return std::nullopt;
    KeptConjuncts k;
    for (const size_t g : label_group_) {
        const Part p = groups_[g].part;
        auto& flags = p == Part::SysTrans ? k.sys_trans : p == Part::SysInit ? k.sys_init : k.sys_goals;
        flags.push_back(keep[g]);
    }
    return k;
}

bool RealizabilityOracle::solve_directly(const std::vector<bool>& keep) {
    ++arena_builds_;
    const Gr1Spec restricted = restrict_guarantees(spec_, groups_, keep);
    ResourceBudget budget = budget_ != nullptr ? *budget_ : ResourceBudget(limits_of(options_));
    if (capped_) budget = budget.within(check_cap_->states, check_cap_->bytes, true);
    const SolveResult r = solve(restricted, options_, budget);
    one_reply_wins_ += r.stats.decided_with_one_reply ? 1 : 0;
    return r.realizable;
}

void RealizabilityOracle::record(const std::vector<bool>& keep, bool realizable) {
    (realizable ? realizable_sets_ : unrealizable_sets_).push_back(with_idle(keep));
    charge();
}

void RealizabilityOracle::charge() {
    // Each answer remembered: a vector<bool> of one bit per group, its header and the allocator's.
    const uint64_t memo = (realizable_sets_.size() + unrealizable_sets_.size()) * (24 + 16 + 8 + groups_.size() / 8);
    const uint64_t held = (labelled_ ? labelled_->bytes() : 0) + (superset_ ? superset_->bytes() : 0);
    labelled_charge_.set(
        held + memo, [this] { return "in the explanation's realizability checks, after " + std::to_string(checks_); });
}

bool RealizabilityOracle::in_focus(const std::vector<bool>& keep) const {
    return labelled_ && flags_within(keep, universe_);
}

bool RealizabilityOracle::focus(const std::vector<bool>& asked, const FocusLimits& limits) {
    unfocus();
    const std::vector<bool> universe = with_idle(asked);
    universe_ = universe;
    label_group_.clear();
    // The spec without the groups outside the universe; the universe's groups are its
    // droppable conjuncts, at their indices after the removal.
    const Gr1Spec base = restrict_guarantees(spec_, groups_, universe);
    DroppableConjuncts d;
    for (const Part p : {Part::SysTrans, Part::SysInit, Part::SysGoals}) {
        auto& list = p == Part::SysTrans ? d.sys_trans : p == Part::SysInit ? d.sys_init : d.sys_goals;
        for (size_t g = 0; g < groups_.size(); ++g) {
            if (groups_[g].part != p || !universe[g] || idle_[g]) continue;  // idle ones stay fixed
            uint32_t removed_before = 0;
            for (size_t h = 0; h < groups_.size(); ++h)
                removed_before += groups_[h].part == p && !universe[h] && groups_[h].index < groups_[g].index ? 1 : 0;
            list.push_back(groups_[g].index - removed_before);
            label_group_.push_back(g);
        }
    }
    try {
        ++arena_builds_;
        ArenaOptions arena;
        arena.limits = {std::min(limits.states, options_.max_states), std::min(limits.bytes, options_.max_memory_bytes),
                        options_.deadline};
        arena.progress = options_.progress;
        labelled_.emplace(base, std::move(d), arena, budget_);
        charge();
    } catch (const ResourceLimit&) {
        unfocus();
        return false;
    }
    return true;
}

void RealizabilityOracle::unfocus() {
    superset_.reset();
    expected_.reset();
    labelled_.reset();
    label_group_.clear();
    charge();
}

namespace {

// Deletion inside `core`, which is unrealizable; returns how many members were kept
// because their check was undecided (RealizabilityOracle::try_realizable).
uint32_t delete_members(RealizabilityOracle& oracle, std::vector<bool>& core) {
    oracle.expect_subsets_of(core);
    uint32_t undecided = 0;
    for (size_t g = 0; g < core.size(); ++g) {
        if (!core[g] || oracle.answer_by_critical(g)) continue;  // a critical member is in every core
        core[g] = false;
        const std::optional<bool> r = oracle.try_realizable(core);
        undecided += r ? 0 : 1;
        if (!r || *r) core[g] = true;  // g is needed, or not known to be unneeded
    }
    return undecided;
}

// QuickXplain's recursion: `background` (a set of groups) plus some subset of `candidates`
// is unrealizable; returns a minimal such subset. `added` says whether the last call
// added groups to the background (if not, the background is known to be realizable).
std::vector<size_t> quickxplain(RealizabilityOracle& oracle, std::vector<bool>& background, bool added,
                                std::span<const size_t> candidates) {
    if (added && !oracle.realizable(background)) return {};
    if (candidates.size() == 1) return {candidates[0]};
    const auto half = candidates.size() / 2;
    const auto first = candidates.first(half);
    const auto second = candidates.subspan(half);
    auto with = [&](std::span<const size_t> gs, bool value) {
        for (const size_t g : gs) background[g] = value;
    };
    with(first, true);
    const std::vector<size_t> from_second = quickxplain(oracle, background, true, second);
    with(first, false);
    with(from_second, true);
    std::vector<size_t> from_first = quickxplain(oracle, background, !from_second.empty(), first);
    with(from_second, false);
    from_first.insert(from_first.end(), from_second.begin(), from_second.end());
    return from_first;
}

}  // namespace

MinimalCore minimize_core(RealizabilityOracle& oracle, const std::vector<bool>& seed, MinimizeMethod method,
                          bool seed_unrealizable) {
    const size_t n = oracle.groups().size();
    const uint32_t checks_before = oracle.checks();
    std::vector<bool> core(n, true);
    if (oracle.realizable(core)) throw std::logic_error("minimize_core: the specification is realizable");
    if (seed.size() == n && (seed_unrealizable || !oracle.realizable(seed)))
        core = seed;  // only the seed's members are tried
    MinimalCore out;
    if (method == MinimizeMethod::Deletion) {
        out.undecided = delete_members(oracle, core);
    } else {
        std::vector<size_t> candidates;
        for (size_t g = 0; g < n; ++g)
            if (core[g]) candidates.push_back(g);
        std::vector<bool> background(n, false);
        core.assign(n, false);
        if (!candidates.empty())
            for (const size_t g : quickxplain(oracle, background, true, candidates)) core[g] = true;
    }
    out.method = method;
    for (size_t g = 0; g < n; ++g)
        if (core[g]) out.core.push_back(oracle.groups()[g]);
    out.realizability_checks = oracle.checks() - checks_before;
    out.plain_deletion_checks = static_cast<uint32_t>(n + 1);
    return out;
}

}  // namespace gr1x
