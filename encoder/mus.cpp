#include "encoder/mus.h"

#include <algorithm>
#include <stdexcept>

#include "encoder/case_cones.h"
#include "encoder/sat.h"

namespace gr1x::encoder {
namespace {

uint32_t origin_rank(Origin o) {
    switch (o) {
        case Origin::User: return 0;
        case Origin::Generated: return 1;
        case Origin::Topology: return 2;
    }
    return 1;
}

size_t lit_index(Lit l) { return 2 * static_cast<size_t>(var_of(l)) + (l < 0 ? 1 : 0); }

class MusSearch {
public:
    MusSearch(const Cnf& cnf, const MusOptions& options, ResourceBudget* budget)
        : cnf_(cnf),
          options_(options),
          budget_(budget),
          charge_(budget),
          in_work_(cnf.groups().size(), 0),
          critical_(cnf.groups().size(), 0),
          given_(cnf.groups().size(), 0),
          fixed_(cnf.num_vars() + 1, 0),
          levels_(removal_levels(cnf, options.order)),
          group_of_selector_(cnf.num_vars() + 1, kHard) {
        for (GroupId g = 0; g < cnf.groups().size(); ++g) {
            group_of_selector_[static_cast<size_t>(cnf.group(g).selector)] = g;
            assume_order_.push_back(g);
        }
        std::stable_sort(assume_order_.begin(), assume_order_.end(),
                         [&](GroupId a, GroupId b) { return levels_[a] > levels_[b]; });
        for (const Lit l : options.assumptions)
            if (static_cast<uint32_t>(var_of(l)) <= cnf.num_vars()) fixed_[static_cast<size_t>(var_of(l))] = 1;
        for (const GroupId g : options.groups ? *options.groups : cnf.all_groups()) in_work_.at(g) = 1;
        // A group known necessary is never tried; its selector is a unit clause in every
        // solver (shared(), refute_case).
        for (const GroupId g : options.necessary) {
            critical_.at(g) = 1;
            given_.at(g) = 1;
        }
        if (options.model_rotation) index_clauses();
        if (!options.cases.empty()) refuter_.emplace(cnf, options.cases);
        charge_tables();
    }

    MusResult run() {
        result_.unsat = !solve_without(kHard);
        if (result_.unsat) {
            result_.minimal = true;
            const uint32_t top = levels_.empty() ? 0 : *std::max_element(levels_.begin(), levels_.end());
            for (uint32_t level = 0; level <= top && result_.minimal; ++level) minimize_level(level);
            for (GroupId g = 0; g < in_work_.size(); ++g)
                if (in_work_[g]) result_.core.push_back(g);
        }
        result_.sat_calls = sat_calls();
        return result_;
    }

private:
    [[nodiscard]] bool budget_left() const {
        return options_.max_sat_calls == 0 || sat_calls() < options_.max_sat_calls;
    }
    // The shared solver's calls and the cones' (refute_case).
    [[nodiscard]] uint64_t sat_calls() const {
        return (solver_ ? solver_->solve_calls() : 0) + (refuter_ ? refuter_->sat_calls() : 0);
    }

    // The solver of the whole formula, made on first use (with cases, only when a cone does
    // not refute its case). The groups known necessary are unit clauses there, so that no
    // query propagates them again (and no refutation names them); those refined away are
    // switched off.
    SatSolver& shared() {
        if (!solver_) {
            solver_ = make_solver(cnf_, budget_);
            for (GroupId g = 0; g < in_work_.size(); ++g)
                if (given_[g] || !in_work_[g])
                    solver_->add_clause(std::vector<Lit>{given_[g] ? cnf_.group(g).selector : -cnf_.group(g).selector});
        }
        return *solver_;
    }

    // Tries every working group of `level` for removal; the groups of later levels stay.
    void minimize_level(uint32_t level) {
        std::vector<GroupId> todo;
        for (GroupId g = 0; g < in_work_.size(); ++g)
            if (in_work_[g] && !critical_[g] && levels_[g] == level) todo.push_back(g);
        if (todo.empty()) return;
        if (!have_core_ && solve_without(kHard))
            throw std::logic_error("group_mus: the working set became satisfiable");
        refine(level);
        for (const GroupId g : todo) {
            if (!in_work_[g] || critical_[g]) continue;
            if (!budget_left()) {
                result_.minimal = false;
                return;
            }
            if (!solve_without(g)) {
                refine(level);
                continue;
            }
            critical_[g] = 1;
            if (options_.model_rotation) rotate(g);
        }
    }

    // Solves with the working groups except `skip` (kHard: skip none), the groups of the
    // latest levels first among the assumptions so that conflicts tend to use them. After
    // UNSAT, failed_ holds the groups of the final conflict.
    bool solve_without(GroupId skip) {
        std::vector<Lit> assumptions = options_.assumptions;
        for (const GroupId g : assume_order_)
            if (in_work_[g] && g != skip && !given_[g]) assumptions.push_back(cnf_.group(g).selector);
        const bool sat = options_.cases.empty() ? solve_whole(assumptions) : solve_cases(assumptions, skip);
        have_core_ = !sat;
        if (sat) save_model();
        return sat;
    }

    bool solve_whole(const std::vector<Lit>& assumptions) {
        if (shared().solve(assumptions)) return true;
        failed_ = groups_of(shared().failed_assumptions());
        return false;
    }

    // Case by case, the last satisfiable case first; a case refuted before with groups
    // that are all still working, `skip` not among them, is refuted still.
    bool solve_cases(std::vector<Lit> assumptions, GroupId skip) {
        const size_t n = options_.cases.size();
        case_core_.resize(n);
        case_refuted_.resize(n, 0);
        std::vector<char> in_core(in_work_.size(), 0);
        assumptions.push_back(0);
        for (size_t k = 0; k < n; ++k) {
            const size_t c = (last_case_ + k) % n;
            if (!still_refuted(c, skip)) {
                assumptions.back() = options_.cases[c];
                if (!refute_case(c, skip)) {
                    if (shared().solve(assumptions)) {
                        last_case_ = c;
                        return true;
                    }
                    case_core_[c] = groups_of(shared().failed_assumptions());
                }
                case_refuted_[c] = 1;
            }
            for (const GroupId g : case_core_[c]) in_core[g] = 1;
        }
        failed_.clear();
        for (GroupId g = 0; g < in_core.size(); ++g)
            if (in_core[g]) failed_.push_back(g);
        return false;
    }

    // Case c on its cone (case_cones.h) under the working groups less `skip`. True:
    // unsatisfiable, case_core_[c] set; false proves nothing (the caller asks the whole formula).
    bool refute_case(size_t c, GroupId skip) {
        using Use = CaseRefuter::Use;
        const std::optional<std::vector<Lit>> failed = refuter_->refute(c, options_.assumptions, [&](GroupId g) {
            if (given_[g]) return Use::Given;
            return in_work_[g] && g != skip ? Use::Assumed : Use::Free;
        });
        if (failed) case_core_[c] = groups_of(*failed);
        if (refuter_->sat_calls() % CaseRefuter::kCasesPerSolver == 0) charge_tables();  // its solver grew
        return failed.has_value();
    }

    [[nodiscard]] bool still_refuted(size_t c, GroupId skip) const {
        if (!case_refuted_[c]) return false;
        return std::all_of(case_core_[c].begin(), case_core_[c].end(),
                           [&](GroupId g) { return g != skip && in_work_[g]; });
    }

    [[nodiscard]] std::vector<GroupId> groups_of(const std::vector<Lit>& failed) const {
        std::vector<GroupId> out;
        for (const Lit l : failed)
            if (const GroupId g = group_of(l); g != kHard) out.push_back(g);
        return out;
    }

    // Drops the working groups of `level` that the last refutation did not use.
    void refine(uint32_t level) {
        std::vector<char> in_core(in_work_.size(), 0);
        for (const GroupId g : failed_) in_core[g] = 1;
        for (GroupId g = 0; g < in_work_.size(); ++g) {
            if (!in_work_[g] || in_core[g] || levels_[g] != level || given_[g]) continue;
            in_work_[g] = 0;
            const std::vector<Lit> off{-cnf_.group(g).selector};
            if (solver_) solver_->add_clause(off);  // never assumed again
        }
    }

    [[nodiscard]] GroupId group_of(Lit selector) const {
        if (selector <= 0 || static_cast<size_t>(selector) >= group_of_selector_.size()) return kHard;
        return group_of_selector_[static_cast<size_t>(selector)];
    }

    void save_model() {
        model_.assign(cnf_.num_vars() + 1, 0);
        for (Var v = 1; static_cast<uint32_t>(v) <= cnf_.num_vars(); ++v)
            model_[static_cast<size_t>(v)] = solver_->model_value(v) ? 1 : 0;
    }

    // The search's own tables: per variable, per literal, per group, per case; the cones' solver.
    void charge_tables() {
        uint64_t b = heap_bytes(in_work_) + heap_bytes(critical_) + heap_bytes(given_) + heap_bytes(fixed_) +
                     heap_bytes(levels_) + heap_bytes(group_of_selector_) + heap_bytes(assume_order_) +
                     2 * (cnf_.num_vars() + uint64_t{1}) + heap_bytes(occurs_) + heap_bytes(group_clauses_) +
                     options_.cases.size() * (sizeof(std::vector<GroupId>) + 1) + (refuter_ ? refuter_->bytes() : 0);
        for (const auto& list : occurs_) b += heap_bytes(list);
        for (const auto& list : group_clauses_) b += heap_bytes(list);
        charge_.set(b, [this] {
            return "in the group-MUS of " + cnf_.what() + ", after " + std::to_string(sat_calls()) + " SAT calls";
        });
    }

    void index_clauses() {
        occurs_.assign(2 * (static_cast<size_t>(cnf_.num_vars()) + 1), {});
        group_clauses_.assign(cnf_.groups().size(), {});
        const auto clauses = cnf_.clauses();
        for (uint32_t i = 0; i < clauses.size(); ++i) {
            for (const Lit l : clauses[i].lits) occurs_[lit_index(l)].push_back(i);
            if (clauses[i].group != kHard) group_clauses_[clauses[i].group].push_back(i);
        }
    }

    [[nodiscard]] bool lit_true(const std::vector<char>& m, Lit l) const {
        return (m[static_cast<size_t>(var_of(l))] != 0) == (l > 0);
    }
    [[nodiscard]] bool falsified(const std::vector<char>& m, const Clause& c) const {
        return std::none_of(c.lits.begin(), c.lits.end(), [&](Lit l) { return lit_true(m, l); });
    }
    [[nodiscard]] bool relevant(const Clause& c) const { return c.group == kHard || in_work_[c.group]; }

    // One step of model rotation: group g, the clauses of g the model falsifies, the next
    // literal of the first of them to try, and the variable flipped to get here (0: none).
    struct RotationStep {
        GroupId group;
        std::vector<uint32_t> broken;
        size_t next_lit = 0;
        Var flipped = 0;
    };

    // Recursive model rotation: from a model falsifying only group g, flip one variable
    // that satisfies g; when that falsifies exactly one other working group, it is necessary
    // too. Depth first on one model, each flip undone on the way back: the memory is one
    // model and the path (at most one step per group), not a model per step.
    void rotate(GroupId first) {
        std::vector<char> m = model_;
        auto flip = [&](Var v) { m[static_cast<size_t>(v)] = m[static_cast<size_t>(v)] != 0 ? 0 : 1; };
        std::vector<RotationStep> path;
        path.push_back({first, broken_clauses(m, first)});
        while (!path.empty()) {
            RotationStep& step = path.back();
            const std::vector<Lit>* lits = step.broken.empty() ? nullptr : &cnf_.clauses()[step.broken.front()].lits;
            if (lits == nullptr || step.next_lit >= lits->size()) {
                if (step.flipped != 0) flip(step.flipped);
                path.pop_back();
                continue;
            }
            const Lit l = (*lits)[step.next_lit++];
            const auto next = flip_result(m, l, step.broken);
            if (!next) continue;
            critical_[*next] = 1;
            ++result_.rotated;
            flip(var_of(l));
            path.push_back({*next, broken_clauses(m, *next), 0, var_of(l)});
        }
    }

    [[nodiscard]] std::vector<uint32_t> broken_clauses(const std::vector<char>& m, GroupId g) const {
        std::vector<uint32_t> broken;
        for (const uint32_t c : group_clauses_[g])
            if (falsified(m, cnf_.clauses()[c])) broken.push_back(c);
        return broken;
    }

    // The one working group, not yet known necessary, that flipping var(l) breaks, if the
    // flip repairs every clause of `broken` and breaks no hard clause nor two groups.
    std::optional<GroupId> flip_result(const std::vector<char>& m, Lit l, const std::vector<uint32_t>& broken) {
        if (fixed_[static_cast<size_t>(var_of(l))]) return std::nullopt;
        const auto clauses = cnf_.clauses();
        for (const uint32_t c : broken) {
            const auto& lits = clauses[c].lits;
            if (std::find(lits.begin(), lits.end(), l) == lits.end()) return std::nullopt;
        }
        std::optional<GroupId> hit;
        for (const uint32_t c : occurs_[lit_index(-l)]) {
            const Clause& clause = clauses[c];
            if (!relevant(clause)) continue;
            const bool still =
                std::any_of(clause.lits.begin(), clause.lits.end(), [&](Lit x) { return x != -l && lit_true(m, x); });
            if (still) continue;
            if (clause.group == kHard || (hit && *hit != clause.group)) return std::nullopt;
            hit = clause.group;
        }
        if (!hit || critical_[*hit]) return std::nullopt;
        return hit;
    }

    const Cnf& cnf_;
    const MusOptions& options_;
    ResourceBudget* budget_;
    std::optional<SatSolver> solver_;  // shared()
    MemoryCharge charge_;              // the tables below
    std::vector<char> in_work_;
    std::vector<char> critical_;
    std::vector<char> given_;                           // MusOptions::necessary
    std::vector<char> fixed_;                           // variables of the extra assumptions: never flipped
    std::vector<char> model_;                           // index: variable
    std::vector<std::vector<uint32_t>> occurs_;         // literal index -> clauses
    std::vector<std::vector<uint32_t>> group_clauses_;  // group -> clauses
    std::vector<uint32_t> levels_;                      // group -> removal level
    std::vector<GroupId> group_of_selector_;            // variable -> group, kHard for other variables
    std::vector<GroupId> assume_order_;                 // latest levels first
    bool have_core_ = false;                            // the last answer was UNSAT: failed_ is valid
    std::vector<GroupId> failed_;                       // the groups of the last refutation
    std::vector<std::vector<GroupId>> case_core_;       // per case: the groups of its last refutation
    std::vector<char> case_refuted_;                    // per case: case_core_ holds a refutation
    std::optional<CaseRefuter> refuter_;                // with cases
    size_t last_case_ = 0;                              // the case of the last model
    MusResult result_;
};

}  // namespace

std::vector<uint32_t> removal_levels(const Cnf& cnf, const std::vector<GroupId>& order) {
    const auto n = static_cast<uint32_t>(order.size());
    std::vector<uint32_t> levels(cnf.groups().size(), 0);
    for (GroupId g = 0; g < levels.size(); ++g) levels[g] = n + origin_rank(cnf.group(g).provenance.origin);
    for (uint32_t i = 0; i < n; ++i) levels.at(order[i]) = i;
    return levels;
}

MusResult group_mus(const Cnf& cnf, const MusOptions& options, ResourceBudget* budget) {
    return MusSearch(cnf, options, budget).run();
}

}  // namespace gr1x::encoder
