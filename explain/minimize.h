// Minimal unrealizable cores by realizability (Cimatti et al. 2008): deletion or
// QuickXplain over the robot's guarantee conjuncts with the explicit solver as the oracle
// (realizability is monotone: dropping guarantees never hurts the robot), memoized on subsets
// (a subset of a realizable set is realizable) and supersets (a superset of an
// unrealizable set is unrealizable).
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <set>
#include <vector>

#include "solver/labelled_arena.h"
#include "solver/solve.h"
#include "solver/superset_winning.h"
#include "spec/gr1_spec.h"

namespace gr1x {

// A guarantee conjunct that minimization may remove: a SysTrans or SysGoals conjunct of
// origin User (and SysInit ones under env-all-sys-exists). Initial conditions under `all`,
// the topology and generated conjuncts stay fixed.
struct GuaranteeRef {
    Part part;
    uint32_t index;  // within the part
    friend auto operator<=>(const GuaranteeRef&, const GuaranteeRef&) = default;
};

std::vector<GuaranteeRef> guarantee_groups(const Gr1Spec& spec, InitSemantics init);

// The spec with only the `keep` guarantees among `groups` (the fixed ones all stay).
Gr1Spec restrict_guarantees(const Gr1Spec& spec, const std::vector<GuaranteeRef>& groups,
                            const std::vector<bool>& keep);

// The most a labelled arena of the checks may hold (RealizabilityOracle::focus).
struct FocusLimits {
    uint64_t states = 0;
    uint64_t bytes = 0;
};

// Realizability of subsets of `groups`, memoized. After focus(), the subsets of the focus
// are checked on one labelled arena (solver/labelled_arena.h): a fixpoint each, not a rebuild;
// once two subsets of the expected set (named by expect_subsets_of, or the last unrealizable
// one) were realizable, that set is solved exactly and its later subsets are first tried by
// attraction to its winning region (solver/superset_winning.h), one backward pass, and solved
// only when that proves nothing. Idle safeties (explain/idle_guarantees.h) are kept in every
// check: they change no verdict, and dropping them would only enlarge the arena. With a
// budget, each check runs within it (beside what the caller holds there) and the labelled
// arena stays charged to it while focused.
class RealizabilityOracle {
public:
    RealizabilityOracle(const Gr1Spec& spec, std::vector<GuaranteeRef> groups, SolveOptions options,
                        ResourceBudget* budget = nullptr);
    // Is the spec restricted to `keep` realizable?
    bool realizable(const std::vector<bool>& keep);
    // The same, or nullopt when the check's own arena would exceed the check cap
    // (set_check_cap) or the run's --max-states or --max-memory; the deadline of the run
    // (--timeout) still throws ResourceLimit.
    std::optional<bool> try_realizable(const std::vector<bool>& keep);
    // The most a check's own arena may hold for try_realizable (default: no cap of its own).
    void set_check_cap(const FocusLimits& cap) { check_cap_ = cap; }
    // The answer without a check (from what is recorded and the critical groups), if any.
    [[nodiscard]] std::optional<bool> known(const std::vector<bool>& keep) const;
    // Records an answer known otherwise (e.g. the whole spec, already solved).
    void record(const std::vector<bool>& keep, bool realizable);
    // Per group: proved critical (solver/critical_guarantees.h), so that every subset
    // without it is realizable; such questions are answered without a check.
    void set_critical(std::vector<bool> critical);
    [[nodiscard]] bool critical(size_t g) const { return g < critical_.size() && critical_[g]; }
    // critical(g), counted as a question answered by the critical groups when true ("is the
    // set without g realizable?" of a set that holds every critical group).
    [[nodiscard]] bool answer_by_critical(size_t g) {
        if (!critical(g)) return false;
        ++critical_answers_;
        return true;
    }
    // Questions answered so.
    [[nodiscard]] uint32_t critical_answers() const { return critical_answers_; }
    // Builds the labelled arena for the subsets of `universe` (the groups outside it
    // dropped); later checks of such subsets use it. Returns false, and checks keep
    // rebuilding, when that arena would exceed `limits` or the memory limit.
    bool focus(const std::vector<bool>& universe, const FocusLimits& limits);
    // The next checks will mostly be of subsets of `set` (deletion inside a core): solve it
    // exactly once, so that their realizability can be proved by attraction.
    void expect_subsets_of(const std::vector<bool>& set);
    // The labelled arena of the focus and the flags of `keep` on it; none without a focus
    // or when `keep` is outside it.
    [[nodiscard]] const LabelledArena* labelled() const { return labelled_ ? &*labelled_ : nullptr; }
    [[nodiscard]] std::optional<KeptConjuncts> kept(const std::vector<bool>& keep) const;
    [[nodiscard]] uint32_t checks() const { return checks_; }  // solver calls made
    // Of those, the ones answered by attraction to a superset's winning region.
    [[nodiscard]] uint32_t attraction_proofs() const { return attraction_proofs_; }
    [[nodiscard]] uint32_t arena_builds() const { return arena_builds_; }
    // Of the checks, the ones a win keeping one reply per move decided (SolveOptions::one_reply_first).
    [[nodiscard]] uint32_t one_reply_wins() const { return one_reply_wins_; }
    [[nodiscard]] const std::vector<GuaranteeRef>& groups() const { return groups_; }
    // `keep` with the idle safeties (explain/idle_guarantees.h) kept: what a check solves.
    [[nodiscard]] std::vector<bool> with_idle(std::vector<bool> keep) const;
    [[nodiscard]] const SolveOptions& options() const { return options_; }
    [[nodiscard]] ResourceBudget* budget() const { return budget_; }

private:
    [[nodiscard]] bool in_focus(const std::vector<bool>& keep) const;
    [[nodiscard]] bool drops_critical(const std::vector<bool>& asked) const;
    // The memo's answer for `keep` (idle safeties already kept), if any.
    [[nodiscard]] std::optional<bool> recorded(const std::vector<bool>& keep) const;
    [[nodiscard]] bool solve_directly(const std::vector<bool>& keep);
    [[nodiscard]] bool solve_labelled(const KeptConjuncts& keep);
    void charge();
    void unfocus();

    const Gr1Spec& spec_;
    std::vector<GuaranteeRef> groups_;
    SolveOptions options_;
    std::vector<std::vector<bool>> realizable_sets_, unrealizable_sets_;
    uint32_t checks_ = 0;
    uint32_t arena_builds_ = 0;
    uint32_t one_reply_wins_ = 0;
    uint32_t attraction_proofs_ = 0;
    uint32_t critical_answers_ = 0;
    std::vector<bool> critical_;         // per group, set_critical's
    std::vector<size_t> critical_list_;  // the groups of critical_, ascending
    std::vector<bool> universe_;
    std::optional<LabelledArena> labelled_;
    std::optional<KeptConjuncts> expected_;    // expect_subsets_of's set, on labelled_
    uint32_t expected_realizable_ = 0;         // its subsets found realizable by solving
    std::optional<SupersetWinning> superset_;  // expected_, solved exactly
    std::vector<size_t> label_group_;          // per droppable entry (sys_trans, sys_init, sys_goals order): its group
    std::vector<bool> idle_;                   // per group: an idle safety (explain/idle_guarantees.h), always kept
    std::optional<FocusLimits> check_cap_;     // try_realizable's
    bool capped_ = false;                      // a try_realizable check is running
    ResourceBudget* budget_;
    MemoryCharge labelled_charge_;  // the labelled arena, the solved superset and the memo of answers
};

enum class MinimizeMethod : uint8_t {
    Deletion,     // drop each group in turn, keep it when the rest turns realizable: n checks
    QuickXplain,  // Junker's divide and conquer: about 2k log(n/k) checks for a core of k
};

struct MinimalCore {
    std::vector<GuaranteeRef> core;
    MinimizeMethod method = MinimizeMethod::Deletion;
    uint32_t realizability_checks = 0;   // solver calls this minimization made (memo hits are free)
    uint32_t plain_deletion_checks = 0;  // what a plain deletion over all guarantees needs: one per group
    // Deletion only: members kept because their check reached the oracle's check cap (the
    // result is then unrealizable but maybe not minimal).
    uint32_t undecided = 0;
};

// A minimal unrealizable subset of the groups, trying `seed` first: groups outside the
// seed are dropped in one check when the seed alone is unrealizable. The spec must be
// unrealizable with all groups. `seed_unrealizable`: the caller knows the seed is
// unrealizable (it is not checked); the result is then minimal and unrealizable if the
// seed is, and the caller must check the seed when the result is the whole seed.
MinimalCore minimize_core(RealizabilityOracle& oracle, const std::vector<bool>& seed,
                          MinimizeMethod method = MinimizeMethod::Deletion, bool seed_unrealizable = false);

}  // namespace gr1x
