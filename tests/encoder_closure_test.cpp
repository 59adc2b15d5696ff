// The closure query against brute force: on counterstrategies of small random
// unrealizable specs, for random subsets of the groups, the query is satisfiable exactly
// when some closed node has a reply the kept safeties allow that no successor has (or,
// under env-all-sys-exists, a start the kept initial conditions allow that no initial
// node has), and a model names such an escape. The group-MUS, asked case by case or as one
// query, is a minimal unsatisfiable set by the same brute force.
#include <gtest/gtest.h>

#include <numeric>
#include <random>
#include <set>

#include "encoder/case_cones.h"
#include "encoder/mus.h"
#include "encoder/sat.h"
#include "encoder/unroll_closure.h"
#include "solver/solve.h"
#include "tests/support/random_spec.h"

namespace gr1x::encoder {
namespace {

struct Case {
    Gr1Spec spec;
    InitSemantics init;
    Counterstrategy cs;
    ClosureQuery query;
};

std::vector<Case> cases(size_t wanted) {
    std::vector<Case> out;
    for (uint64_t seed = 1; out.size() < wanted && seed < 20000; ++seed) {
        test::RandomSpecOptions o;
        o.init = seed % 2 == 0 ? InitSemantics::All : InitSemantics::EnvAllSysExists;
        o.transition_goals = seed % 3 == 0;
        Gr1Spec spec = test::random_spec(seed, o);
        SolveOptions so;
        so.counterstrategy = true;
        SolveResult r = solve(spec, so);
        if (r.realizable || !r.counterstrategy || r.counterstrategy->nodes.empty()) continue;
        Case c{std::move(spec), o.init, std::move(*r.counterstrategy), {}};
        c.query.nodes.resize(c.cs.nodes.size());
        std::iota(c.query.nodes.begin(), c.query.nodes.end(), 0U);
        if (o.init == InitSemantics::EnvAllSysExists && !c.cs.initial.empty()) {
            c.query.initial = c.cs.initial;
            c.query.initial_input = c.cs.nodes[c.cs.initial.front()].state;
        }
        out.push_back(std::move(c));
    }
    return out;
}

// Every valuation of the variables of `player` into `v` (the others untouched), in turn.
template <class F>
void for_each_valuation(const Gr1Spec& spec, Player player, Valuation v, F&& f) {
    std::vector<uint32_t> vars;
    for (uint32_t k = 0; k < spec.variables.size(); ++k)
        if (spec.variables[k].player == player) vars.push_back(k);
    for (const uint32_t k : vars) v[k] = spec.variables[k].lo;
    for (;;) {
        f(v);
        size_t i = 0;
        for (; i < vars.size(); ++i) {
            if (v[vars[i]] < spec.variables[vars[i]].hi) {
                ++v[vars[i]];
                break;
            }
            v[vars[i]] = spec.variables[vars[i]].lo;
        }
        if (i == vars.size()) return;
    }
}

bool step_holds(const Formula& f, const Valuation& cur, const Valuation& next) {
    return evaluate(f, [&](VarRef r) { return r.next ? next[r.var] : cur[r.var]; });
}

// Brute force: an escape with the conjuncts `keep` marks (per SysTrans conjunct, then per
// SysInit conjunct; unmarked ones dropped, those without a group always kept).
bool escapes(const Case& c, const ClosureUnrolling& u, const std::set<GroupId>& kept) {
    auto on = [&](GroupId g) { return g == kHard || kept.count(g) > 0; };
    const auto& trans = c.spec.part(Part::SysTrans);
    for (const uint32_t q : c.query.nodes) {
        const CounterNode& node = c.cs.nodes[q];
        std::set<Valuation> answered;
        for (const uint32_t s : node.successors) answered.insert(c.cs.nodes[s].state);
        bool escape = false;
        for_each_valuation(c.spec, Player::Sys, node.input, [&](const Valuation& next) {
            for (uint32_t k = 0; k < trans.size(); ++k)
                if (on(u.unrolling.group_of_conjunct[k]) && !step_holds(trans[k].formula, node.state, next)) return;
            escape = escape || answered.count(next) == 0;
        });
        if (escape) return true;
    }
    if (!c.query.initial_input) return false;
    std::set<Valuation> answered;
    for (const uint32_t q : c.query.initial) answered.insert(c.cs.nodes[q].state);
    const auto& inits = c.spec.part(Part::SysInit);
    bool escape = false;
    for_each_valuation(c.spec, Player::Sys, *c.query.initial_input, [&](const Valuation& start) {
        for (uint32_t k = 0; k < inits.size(); ++k)
            if (on(u.init_group[k]) && !step_holds(inits[k].formula, start, start)) return;
        escape = escape || answered.count(start) == 0;
    });
    return escape;
}

bool sat_with(const Cnf& cnf, const std::set<GroupId>& groups) {
    SatSolver s = make_solver(cnf);
    const std::vector<GroupId> list(groups.begin(), groups.end());
    return s.solve(cnf.selectors(list));
}

TEST(ClosureQuery, SatisfiableExactlyWhenBruteForceFindsAnEscape) {
    std::mt19937 rng(11);
    size_t sat = 0, unsat = 0;
    for (const Case& c : cases(120)) {
        const ClosureUnrolling u = unroll_closure(c.spec, c.cs, c.query);
        const Cnf& cnf = u.unrolling.encoding.cnf();
        const std::vector<GroupId> every = cnf.all_groups();
        EXPECT_FALSE(sat_with(cnf, {every.begin(), every.end()}))
            << "the whole spec's counterstrategy answers every reply";
        for (int trial = 0; trial < 8; ++trial) {
            std::set<GroupId> kept;
            for (const GroupId g : cnf.all_groups())
                if (rng() % 3 != 0) kept.insert(g);
            const bool expected = escapes(c, u, kept);
            EXPECT_EQ(sat_with(cnf, kept), expected);
            (expected ? sat : unsat) += 1;
        }
    }
    EXPECT_GT(sat, 100U);
    EXPECT_GT(unsat, 100U);
}

TEST(ClosureQuery, TheMusByCasesAndAsOneQueryIsMinimal) {
    size_t nonempty = 0;
    for (const Case& c : cases(80)) {
        const ClosureUnrolling u = unroll_closure(c.spec, c.cs, c.query);
        const Cnf& cnf = u.unrolling.encoding.cnf();
        MusOptions by_cases;
        by_cases.cases = case_literals(u);
        for (const MusOptions& o : {MusOptions{}, by_cases}) {
            const MusResult m = group_mus(cnf, o);
            ASSERT_TRUE(m.unsat);
            EXPECT_TRUE(m.minimal);
            const std::set<GroupId> core(m.core.begin(), m.core.end());
            EXPECT_FALSE(escapes(c, u, core));
            for (const GroupId g : core) {
                std::set<GroupId> smaller = core;
                smaller.erase(g);
                EXPECT_TRUE(escapes(c, u, smaller)) << "group " << g << " is not needed";
            }
            nonempty += core.empty() ? 0 : 1;
        }
    }
    EXPECT_GT(nonempty, 60U);
}

// From random starting groups under which no node escapes, with the groups that every
// unsatisfiable subset of them needs given as necessary: the MUS by cases (each case asked
// of its cone first) is minimal by brute force and keeps the given groups.
TEST(ClosureQuery, TheMusByCasesFromSomeGroupsWithNecessaryOnesIsMinimal) {
    std::mt19937 rng(5);
    size_t asked = 0, given = 0;
    for (const Case& c : cases(80)) {
        const ClosureUnrolling u = unroll_closure(c.spec, c.cs, c.query);
        const Cnf& cnf = u.unrolling.encoding.cnf();
        for (int trial = 0; trial < 4; ++trial) {
            std::set<GroupId> kept;
            for (const GroupId g : cnf.all_groups())
                if (rng() % 4 != 0) kept.insert(g);
            if (escapes(c, u, kept)) continue;
            MusOptions o;
            o.cases = case_literals(u);
            o.groups = std::vector<GroupId>(kept.begin(), kept.end());
            for (const GroupId g : kept) {
                std::set<GroupId> without = kept;
                without.erase(g);
                if (escapes(c, u, without) && rng() % 2 == 0) o.necessary.push_back(g);
            }
            const MusResult m = group_mus(cnf, o);
            ASSERT_TRUE(m.unsat);
            EXPECT_TRUE(m.minimal);
            const std::set<GroupId> core(m.core.begin(), m.core.end());
            EXPECT_FALSE(escapes(c, u, core));
            for (const GroupId g : o.necessary) EXPECT_EQ(core.count(g), 1U) << "given group " << g << " dropped";
            for (const GroupId g : core) {
                std::set<GroupId> smaller = core;
                smaller.erase(g);
                EXPECT_TRUE(escapes(c, u, smaller)) << "group " << g << " is not needed";
                EXPECT_EQ(kept.count(g), 1U) << "group " << g << " was not among the starting groups";
            }
            ++asked;
            given += o.necessary.size();
        }
    }
    EXPECT_GT(asked, 100U);
    EXPECT_GT(given, 50U);
}

// Each case's cone is the least set of clauses that holds the clauses naming the negation
// of its literal and every clause naming a defined variable of a clause in it (computed
// here by a naive fixpoint), with the hard clauses without a case literal over the
// variables that set names. Of the cases that the whole formula refutes, CaseRefuter
// refutes nearly all on their cones, and what it names as failed is unsatisfiable with
// the whole formula.
TEST(CaseCones, AreTheLeastClosedSetsAndRefuteMostCases) {
    size_t cases_seen = 0, refuted = 0;
    for (const Case& c : cases(60)) {
        const ClosureUnrolling u = unroll_closure(c.spec, c.cs, c.query);
        const Cnf& cnf = u.unrolling.encoding.cnf();
        const std::vector<Lit> lits = case_literals(u);
        CaseCones cones(cnf, lits);
        CaseRefuter refuter(cnf, lits);
        SatSolver whole = make_solver(cnf);
        const auto clauses = cnf.clauses();
        for (size_t k = 0; k < lits.size(); ++k) {
            std::vector<char> in(clauses.size(), 0);
            for (size_t i = 0; i < clauses.size(); ++i)
                for (const Lit l : clauses[i].lits) in[i] = in[i] || l == -lits[k];
            for (bool grew = true; grew;) {
                grew = false;
                std::set<Var> read;
                for (size_t i = 0; i < clauses.size(); ++i)
                    if (in[i])
                        for (const Lit l : clauses[i].lits)
                            if (cnf.defined(var_of(l))) read.insert(var_of(l));
                for (size_t i = 0; i < clauses.size(); ++i)
                    for (const Lit l : clauses[i].lits)
                        if (!in[i] && read.count(var_of(l)) != 0) in[i] = 1, grew = true;
            }
            std::set<Var> named;
            for (size_t i = 0; i < clauses.size(); ++i)
                if (in[i])
                    for (const Lit l : clauses[i].lits) named.insert(var_of(l));
            for (size_t i = 0; i < clauses.size(); ++i)
                if (clauses[i].group == kHard && !clauses[i].lits.empty() &&
                    std::all_of(clauses[i].lits.begin(), clauses[i].lits.end(),
                                [&](Lit l) { return named.count(var_of(l)) != 0; }) &&
                    std::none_of(clauses[i].lits.begin(), clauses[i].lits.end(),
                                 [&](Lit l) { return std::find(lits.begin(), lits.end(), var_of(l)) != lits.end(); }))
                    in[i] = 1;
            std::vector<uint32_t> expected;
            for (uint32_t i = 0; i < clauses.size(); ++i)
                if (in[i]) expected.push_back(i);
            const std::vector<uint32_t> cone = cones.cone(k);
            EXPECT_EQ(cone, expected) << "case " << k;
            // Every group on, but one in five given and one in five free.
            const auto failed = refuter.refute(k, {}, [&](GroupId g) {
                return g % 5 == 0   ? CaseRefuter::Use::Given
                       : g % 5 == 1 ? CaseRefuter::Use::Free
                                    : CaseRefuter::Use::Assumed;
            });
            if (failed) {
                std::vector<Lit> with = *failed;
                for (const GroupId g : cnf.all_groups())
                    if (g % 5 == 0) with.push_back(cnf.group(g).selector);
                EXPECT_FALSE(whole.solve(with)) << "case " << k << ": the failed assumptions are satisfiable";
                for (const Lit l : *failed) {
                    const bool is_case = l == lits[k];
                    const bool assumed_selector = std::any_of(
                        cnf.groups().begin(), cnf.groups().end(),
                        [&](const Group& gr) { return gr.selector == l && (&gr - cnf.groups().data()) % 5 >= 2; });
                    EXPECT_TRUE(is_case || assumed_selector) << "case " << k << ": " << l << " was not assumed";
                }
                ++refuted;
            }
            std::vector<Lit> all{lits[k]};
            for (const GroupId g : cnf.all_groups())
                if (g % 5 != 1) all.push_back(cnf.group(g).selector);
            if (!whole.solve(all))
                ++cases_seen;
            else
                EXPECT_FALSE(failed) << "case " << k << " refuted on its cone but not on the whole formula";
        }
        EXPECT_THROW((void)cones.cone(lits.size()), std::out_of_range);
    }
    EXPECT_GT(cases_seen, 300U);  // the cases the whole formula refutes
    EXPECT_GT(refuted, cases_seen * 99 / 100) << refuted << " of " << cases_seen << " cases refuted by their cone";
}

TEST(ClosureQuery, RejectsWhatIsNotAClosedSetOfNodes) {
    const auto cs = cases(1);
    ASSERT_EQ(cs.size(), 1U);
    const Case& c = cs.front();
    ClosureQuery q;
    EXPECT_THROW((void)unroll_closure(c.spec, c.cs, q), std::invalid_argument);  // nothing to close
    q.nodes = {static_cast<uint32_t>(c.cs.nodes.size())};
    EXPECT_THROW((void)unroll_closure(c.spec, c.cs, q), std::invalid_argument);  // unknown node
    for (uint32_t n = 0; n < c.cs.nodes.size(); ++n)
        if (!c.cs.nodes[n].successors.empty() && c.cs.nodes[n].successors.front() != n) {
            q.nodes = {n};
            EXPECT_THROW((void)unroll_closure(c.spec, c.cs, q), std::invalid_argument);  // not closed
            break;
        }
}

TEST(SatSolver, APreferenceDecidesAnUnconstrainedVariable) {
    for (const Lit l : {Lit{3}, Lit{-3}}) {
        SatSolver s;
        const std::vector<Lit> c{1, 2};
        s.add_clause(c);
        s.prefer(l);
        s.prefer(-1);
        ASSERT_TRUE(s.solve());
        EXPECT_EQ(s.model_value_of(l), true);
        EXPECT_FALSE(s.model_value(1));
        EXPECT_TRUE(s.model_value(2));  // a hint, not a constraint: the clause still holds
    }
}

}  // namespace
}  // namespace gr1x::encoder
