#include "encoder/case_cones.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace gr1x::encoder {
namespace {

constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

// Counting sort of (key, clause) pairs into CSR lists of `keys` keys.
void fill_csr(uint32_t keys, const std::vector<std::pair<uint32_t, uint32_t>>& pairs, std::vector<uint32_t>& begin,
              std::vector<uint32_t>& items) {
    begin.assign(size_t{keys} + 1, 0);
    for (const auto& [k, clause] : pairs) ++begin[k + 1];
    for (uint32_t k = 0; k < keys; ++k) begin[k + 1] += begin[k];
    items.resize(pairs.size());
    std::vector<uint32_t> at(begin.begin(), begin.end() - 1);
    for (const auto& [k, clause] : pairs) items[at[k]++] = clause;
}

}  // namespace

CaseCones::CaseCones(const Cnf& cnf, std::span<const Lit> cases) : cnf_(&cnf) {
    const size_t vars = size_t{cnf.num_vars()} + 1;
    std::vector<uint32_t> case_of(2 * vars, kNone);  // by literal: 2v for v, 2v + 1 for -v
    auto index = [](Lit l) { return 2 * static_cast<size_t>(var_of(l)) + (l < 0 ? 1 : 0); };
    for (uint32_t c = 0; c < cases.size(); ++c)
        if (static_cast<uint32_t>(var_of(cases[c])) <= cnf.num_vars()) case_of[index(-cases[c])] = c;
    rank_.assign(vars, kNone);
    uint32_t defined = 0;
    for (Var v = 1; static_cast<uint32_t>(v) <= cnf.num_vars(); ++v)
        if (cnf.defined(v)) rank_[static_cast<size_t>(v)] = defined++;
    auto is_case = [&](Lit l) {  // a literal of a case's variable, either sign
        const size_t v = static_cast<size_t>(var_of(l));
        return case_of[2 * v] != kNone || case_of[2 * v + 1] != kNone;
    };
    std::vector<std::pair<uint32_t, uint32_t>> by_case, by_var, by_hard;
    const auto clauses = cnf.clauses();
    for (uint32_t i = 0; i < clauses.size(); ++i) {
        const auto& lits = clauses[i].lits;
        const bool domain =
            clauses[i].group == kHard && std::none_of(lits.begin(), lits.end(), [&](Lit l) { return is_case(l); });
        for (const Lit l : lits) {
            const auto v = static_cast<uint32_t>(var_of(l));
            if (const uint32_t c = case_of[index(l)]; c != kNone) by_case.emplace_back(c, i);
            if (const uint32_t r = rank_[v]; r != kNone)
                by_var.emplace_back(r, i);
            else if (domain)
                by_hard.emplace_back(v, i);
        }
    }
    fill_csr(static_cast<uint32_t>(cases.size()), by_case, case_begin_, case_clauses_);
    fill_csr(defined, by_var, var_begin_, var_clauses_);
    fill_csr(static_cast<uint32_t>(vars), by_hard, hard_begin_, hard_clauses_);
    clause_seen_.assign(clauses.size(), 0);
    var_seen_.assign(vars, 0);
}

std::vector<uint32_t> CaseCones::cone(size_t c) {
    if (c + 1 >= case_begin_.size()) throw std::out_of_range("CaseCones::cone: unknown case");
    if (++visit_ == 0) {  // the marks wrapped around
        std::fill(clause_seen_.begin(), clause_seen_.end(), 0);
        std::fill(var_seen_.begin(), var_seen_.end(), 0);
        visit_ = 1;
    }
    std::vector<uint32_t> out;
    auto add = [&](uint32_t clause) {
        if (clause_seen_[clause] == visit_) return;
        clause_seen_[clause] = visit_;
        out.push_back(clause);
    };
    const auto clauses = cnf_->clauses();
    std::vector<uint32_t> named;  // the undefined variables of the cone
    for (uint32_t k = case_begin_[c]; k < case_begin_[c + 1]; ++k) add(case_clauses_[k]);
    for (size_t h = 0; h < out.size(); ++h)
        for (const Lit l : clauses[out[h]].lits) {
            const auto v = static_cast<uint32_t>(var_of(l));
            if (var_seen_[v] == visit_) continue;
            var_seen_[v] = visit_;
            const uint32_t r = rank_[v];
            if (r == kNone)
                named.push_back(v);
            else
                for (uint32_t k = var_begin_[r]; k < var_begin_[r + 1]; ++k) add(var_clauses_[k]);
        }
    for (const uint32_t v : named)  // hard clauses over what the cone names: no new variable
        for (uint32_t k = hard_begin_[v]; k < hard_begin_[v + 1]; ++k) {
            const uint32_t i = hard_clauses_[k];
            if (clause_seen_[i] == visit_) continue;
            clause_seen_[i] = visit_;  // looked at once, taken or not
            const auto& lits = clauses[i].lits;
            if (std::all_of(lits.begin(), lits.end(),
                            [&](Lit l) { return var_seen_[static_cast<size_t>(var_of(l))] == visit_; }))
                out.push_back(i);
        }
    std::sort(out.begin(), out.end());
    return out;
}

CaseRefuter::CaseRefuter(const Cnf& cnf, std::span<const Lit> cases)
    : cnf_(&cnf),
      cases_(cases.begin(), cases.end()),
      cones_(cnf, cases),
      local_of_(cnf.num_vars() + size_t{1}, 0),
      loaded_(cnf.clauses().size(), 0),
      unit_of_(cnf.groups().size(), 0) {}

void CaseRefuter::reset() {
    for (size_t v = 1; v < global_of_.size(); ++v) local_of_[static_cast<size_t>(global_of_[v])] = 0;
    global_of_.assign(1, 0);
    solver_.emplace();
    asked_ = 0;
    if (++generation_ == 0) {  // the generations wrapped around
        std::fill(loaded_.begin(), loaded_.end(), 0);
        std::fill(unit_of_.begin(), unit_of_.end(), 0);
        generation_ = 1;
    }
}

Lit CaseRefuter::local(Lit l) {
    int32_t& v = local_of_[static_cast<size_t>(var_of(l))];
    if (v == 0) {
        v = static_cast<int32_t>(global_of_.size());
        global_of_.push_back(var_of(l));
    }
    return l < 0 ? -v : v;
}

std::optional<std::vector<Lit>> CaseRefuter::refute(size_t c, std::span<const Lit> extra,
                                                    const std::function<Use(GroupId)>& use) {
    if (!solver_ || asked_ >= kCasesPerSolver) reset();
    ++asked_;
    ++calls_;
    std::vector<Lit> assumptions;
    std::vector<Lit> buf;
    std::vector<GroupId> groups;
    for (const uint32_t i : cones_.cone(c)) {
        const Clause& clause = cnf_->clauses()[i];
        if (clause.group != kHard) groups.push_back(clause.group);
        if (loaded_[i] == generation_) continue;
        loaded_[i] = generation_;
        buf.clear();
        for (const Lit l : clause.lits) buf.push_back(local(l));
        if (clause.group != kHard) buf.push_back(-local(cnf_->group(clause.group).selector));
        solver_->add_clause(buf);
    }
    std::sort(groups.begin(), groups.end());
    groups.erase(std::unique(groups.begin(), groups.end()), groups.end());
    for (const GroupId g : groups) {
        const Use u = use(g);
        const Lit sel = local(cnf_->group(g).selector);
        if (u == Use::Assumed) assumptions.push_back(sel);
        if (u == Use::Given && unit_of_[g] != generation_) {
            unit_of_[g] = generation_;
            solver_->add_clause(std::vector<Lit>{sel});
        }
    }
    for (const Lit l : extra)
        if (static_cast<size_t>(var_of(l)) < local_of_.size() && local_of_[static_cast<size_t>(var_of(l))] != 0)
            assumptions.push_back(local(l));
    assumptions.push_back(local(cases_.at(c)));  // last: its refutation's learnt clause asserts its negation
    if (solver_->solve(assumptions)) return std::nullopt;
    std::vector<Lit> failed;
    for (const Lit l : solver_->failed_assumptions())
        failed.push_back(l < 0 ? -global_of_[static_cast<size_t>(-l)] : global_of_[static_cast<size_t>(l)]);
    return failed;
}

uint64_t CaseRefuter::bytes() const {
    return cones_.bytes() +
           4 * (uint64_t{local_of_.capacity()} + global_of_.capacity() + loaded_.capacity() + unit_of_.capacity()) +
           (solver_ ? solver_->bytes() : 0);
}

uint64_t CaseCones::bytes() const {
    return 4 * (uint64_t{case_begin_.capacity()} + case_clauses_.capacity() + rank_.capacity() + var_begin_.capacity() +
                var_clauses_.capacity() + hard_begin_.capacity() + hard_clauses_.capacity() + clause_seen_.capacity() +
                var_seen_.capacity());
}

}  // namespace gr1x::encoder
