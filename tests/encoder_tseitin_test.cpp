// The Tseitin encoding against gr1x::evaluate: every assignment of a random formula's
// support, decided by MiniSat under unit assumptions, agrees with the evaluator.
#include <gtest/gtest.h>

#include <map>
#include <random>
#include <tuple>

#include "encoder/sat.h"
#include "encoder/tseitin.h"

namespace gr1x::encoder {
namespace {

std::vector<Variable> vars() {
    return {Variable::boolean("a", Player::Env), Variable::boolean("b", Player::Sys),
            Variable::enumeration("r", Player::Sys, {"porch", "deck", "hall"}),
            Variable::integer("n", Player::Env, 0, 11),  // 12 values: the sequential at-most-one
            Variable::integer("m", Player::Sys, -1, 2)};
}

class RandomFormula {
public:
    explicit RandomFormula(uint32_t seed) : rng_(seed) {}

    // A formula whose support has at most `max_assignments` assignments.
    Formula small(int depth, const std::vector<Variable>& vs, size_t max_assignments = 400) {
        for (;;) {
            Formula f = make(depth);
            size_t n = 1;
            for (const VarRef r : f.support()) n *= vs[r.var].domain_size();
            if (n <= max_assignments) return f;
        }
    }

    Formula make(int depth) {
        const int pick = depth <= 0 ? below(3) : below(10);
        switch (pick) {
            case 0: return Formula::atom(ref(below(2)));
            case 1: return Formula::equals(ref(2 + below(3)), below(14) - 2);  // some values outside the domain
            case 2: return comparison();
            case 3: return !make(depth - 1);
            case 4: return Formula::conj({make(depth - 1), make(depth - 1), make(depth - 1)});
            case 5: return Formula::disj({make(depth - 1), make(depth - 1)});
            case 6: return Formula::implies(make(depth - 1), make(depth - 1));
            case 7: return Formula::iff(make(depth - 1), make(depth - 1));
            case 8: return Formula::exclusive_or(make(depth - 1), make(depth - 1));
            default: return Formula::constant(below(2) == 1) | make(depth - 1);
        }
    }

private:
    int below(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng_); }
    VarRef ref(int var) { return VarRef{static_cast<uint32_t>(var), below(2) == 1}; }
    Formula comparison() {
        LinearSum lhs = LinearSum::of(ref(below(5)));
        if (below(2) == 1) lhs = lhs + LinearSum{{{ref(below(5)), below(5) - 2 == 0 ? 1 : below(5) - 2}}, 0};
        const auto op = static_cast<CmpOp>(below(6));
        return Formula::compare(lhs, op, LinearSum::of(int64_t{below(9) - 2}));
    }
    std::mt19937 rng_;
};

// Every assignment of `refs` (values within each domain), as a map.
std::vector<std::map<VarRef, int32_t>> assignments(const std::vector<VarRef>& refs, const std::vector<Variable>& vs) {
    std::vector<std::map<VarRef, int32_t>> out{{}};
    for (const VarRef r : refs) {
        std::vector<std::map<VarRef, int32_t>> next;
        for (const auto& a : out)
            for (int32_t v = vs[r.var].lo; v <= vs[r.var].hi; ++v) {
                auto b = a;
                b[r] = v;
                next.push_back(std::move(b));
            }
        out = std::move(next);
    }
    return out;
}

// Unit assumptions fixing `a` at `step`.
std::vector<Lit> fixing(Encoding& enc, const std::map<VarRef, int32_t>& a, uint32_t step) {
    std::vector<Lit> out;
    out.reserve(a.size());
    for (const auto& [r, v] : a) out.push_back(enc.value_literal(r.var, v, r.next ? step + 1 : step));
    return out;
}

// fixing() of each assignment.
std::vector<std::vector<Lit>> fixings(Encoding& enc, const std::vector<std::map<VarRef, int32_t>>& all,
                                      uint32_t step) {
    std::vector<std::vector<Lit>> out;
    for (const auto& a : all) out.push_back(fixing(enc, a, step));
    return out;
}

bool eval(const Formula& f, const std::map<VarRef, int32_t>& a) {
    return evaluate(f, [&](VarRef r) { return a.at(r); });
}

TEST(EncoderTseitin, LiteralsAgreeWithTheEvaluatorOnRandomFormulas) {
    const auto vs = vars();
    RandomFormula gen(20240613);
    int checked = 0;
    for (int i = 0; i < 300; ++i) {
        const Formula f = gen.small(3, vs);
        Encoding enc(vs);
        const uint32_t step = static_cast<uint32_t>(i % 3);
        const Lit x = enc.literal(f, step);
        const auto refs = f.support();
        std::vector<std::vector<Lit>> fixes;
        for (const auto& a : assignments(refs, vs)) fixes.push_back(fixing(enc, a, step));
        SatSolver s = make_solver(enc.cnf());
        size_t k = 0;
        for (const auto& a : assignments(refs, vs)) {
            std::vector<Lit> with = fixes[k++];
            const bool truth = eval(f, a);
            with.push_back(x);
            ASSERT_EQ(s.solve(with), truth) << to_string(f, vs);
            with.back() = -x;
            ASSERT_EQ(s.solve(with), !truth) << to_string(f, vs);
            ++checked;
        }
    }
    EXPECT_GT(checked, 1000);
}

TEST(EncoderTseitin, AddedConstraintsAgreeWithTheEvaluatorWithAndWithoutAGuard) {
    const auto vs = vars();
    RandomFormula gen(7);
    for (int i = 0; i < 300; ++i) {
        const Formula f = gen.small(3, vs);
        Encoding enc(vs);
        enc.add(f, 1);
        Encoding guarded(vs);
        const Lit g = guarded.cnf().new_var();
        guarded.add(f, 1, kHard, g);
        const auto all = assignments(f.support(), vs);
        const auto fixes = fixings(enc, all, 1);
        const auto guarded_fixes = fixings(guarded, all, 1);
        SatSolver s = make_solver(enc.cnf());
        SatSolver sg = make_solver(guarded.cnf());
        for (size_t k = 0; k < all.size(); ++k) {
            const bool truth = eval(f, all[k]);
            ASSERT_EQ(s.solve(fixes[k]), truth) << to_string(f, vs);
            auto with = guarded_fixes[k];
            with.push_back(g);
            ASSERT_EQ(sg.solve(with), truth) << to_string(f, vs);
            with.back() = -g;
            ASSERT_TRUE(sg.solve(with)) << "an off guard leaves the formula free: " << to_string(f, vs);
        }
    }
}

TEST(EncoderTseitin, OneHotValuesAreExactlyOneAndDecode) {
    const auto vs = vars();
    Encoding enc(vs);
    enc.ensure_step(0);
    SatSolver s = make_solver(enc.cnf());
    for (const uint32_t v : {2U, 3U, 4U}) {
        for (int32_t x = vs[v].lo; x <= vs[v].hi; ++x) {
            const std::vector<Lit> only{enc.value_literal(v, x, 0)};
            ASSERT_TRUE(s.solve(only));
            EXPECT_EQ(enc.decode(s, 0)[v], x);
            for (int32_t y = x + 1; y <= vs[v].hi; ++y) {
                const std::vector<Lit> two{enc.value_literal(v, x, 0), enc.value_literal(v, y, 0)};
                EXPECT_FALSE(s.solve(two)) << vs[v].name << " = " << x << " and " << y;
            }
        }
        std::vector<Lit> none;
        for (int32_t x = vs[v].lo; x <= vs[v].hi; ++x) none.push_back(-enc.value_literal(v, x, 0));
        EXPECT_FALSE(s.solve(none)) << vs[v].name << " must take some value";
    }
}

TEST(EncoderTseitin, AtomsNameTheValueLiterals) {
    const auto vs = vars();
    Encoding enc(vs);
    const Lit l = enc.value_literal(2, 1, 4);
    ASSERT_GT(l, 0);
    const auto atom = enc.atom(l);
    ASSERT_TRUE(atom.has_value());
    EXPECT_EQ(atom->var, 2U);
    EXPECT_EQ(atom->value, 1);
    EXPECT_EQ(atom->step, 4U);
    EXPECT_EQ(enc.cnf().name(l), "r=deck@4");
    EXPECT_FALSE(enc.atom(enc.true_literal()).has_value());
    EXPECT_EQ(enc.value_literal(2, 7, 0), -enc.true_literal()) << "a value outside the domain is FALSE";
}

// Comparisons of two variables over more than kPairTableFrom value combinations (encoded
// per value of the first variable) agree with the evaluator, as literals of either sign
// and as added constraints, on every assignment.
TEST(EncoderTseitin, LargeTwoVariableComparisonsAgreeWithTheEvaluator) {
    const std::vector<Variable> vs{Variable::integer("p", Player::Sys, 0, 39),
                                   Variable::integer("q", Player::Env, -3, 36)};
    ASSERT_GT(uint64_t{40} * 40, kPairTableFrom);
    const VarRef p{0, true};
    const VarRef q{1, false};
    std::vector<Formula> fs;
    for (const CmpOp op : {CmpOp::Eq, CmpOp::Ne, CmpOp::Lt, CmpOp::Le, CmpOp::Gt, CmpOp::Ge})
        for (const auto& [cp, cq, k] : std::vector<std::tuple<int32_t, int32_t, int64_t>>{
                 {1, -1, 0}, {1, 2, -30}, {3, -1, 5}, {-2, -1, 40}, {1, 1, 100}})
            fs.push_back(Formula::compare(LinearSum{{{p, cp}, {q, cq}}, k}, op, LinearSum::of(int64_t{0})));
    const auto all = assignments({p, q}, vs);
    for (const Formula& f : fs) {
        Encoding enc(vs);
        const Lit x = enc.literal(f, 2);
        Encoding added(vs);
        added.add(f, 2);
        const auto fixes = fixings(enc, all, 2);
        const auto added_fixes = fixings(added, all, 2);
        SatSolver s = make_solver(enc.cnf());
        SatSolver sa = make_solver(added.cnf());
        for (size_t k = 0; k < all.size(); ++k) {
            const bool truth = eval(f, all[k]);
            auto with = fixes[k];
            with.push_back(x);
            ASSERT_EQ(s.solve(with), truth) << to_string(f, vs);
            with.back() = -x;
            ASSERT_EQ(s.solve(with), !truth) << to_string(f, vs);
            ASSERT_EQ(sa.solve(added_fixes[k]), truth) << to_string(f, vs);
        }
        EXPECT_LT(enc.cnf().clauses().size(), size_t{40} * 40) << "encoded per value, not per combination";
    }
}

TEST(EncoderTseitin, TooManyValueCombinationsIsAClearError) {
    std::vector<Variable> vs;
    LinearSum sum;
    for (uint32_t i = 0; i < 5; ++i) {
        vs.push_back(Variable::integer("x" + std::to_string(i), Player::Sys, 0, 15));
        sum = sum + LinearSum::of(VarRef{i});
    }
    Encoding enc(vs);
    const Formula f = Formula::compare(sum, CmpOp::Eq, LinearSum::of(int64_t{7}));
    try {
        enc.add(f, 0);
        FAIL() << "expected ResourceLimit";
    } catch (const ResourceLimit& e) {
        EXPECT_NE(std::string(e.what()).find("value combinations"), std::string::npos) << e.what();
    }
    EXPECT_THROW((void)enc.literal(f, 0), ResourceLimit);
}

}  // namespace
}  // namespace gr1x::encoder
