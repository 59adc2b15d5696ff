// The values the move search tries for a slot (CompiledFormula::values_of) against plain
// evaluation: an exact set holds exactly the values that satisfy the formula, a superset
// at least those. Random formulas of the differential tests plus wide integer ranges.
#include "solver/value_set.h"

#include <gtest/gtest.h>

#include <random>

#include "solver/compiled_formula.h"
#include "tests/support/random_spec.h"

namespace gr1x {
namespace {

// Checks values_of against eval for every value of `target`; returns whether it said anything.
bool agrees(const CompiledFormula& f, uint32_t target, std::vector<int32_t> slots, int32_t lo, int32_t hi) {
    const auto v = f.values_of(target, slots.data(), lo, hi);
    if (!v) return false;
    for (int32_t x = lo; x <= hi; ++x) {
        slots[target] = x;
        const bool holds = f.eval(slots.data());
        if (v->exact) {
            EXPECT_EQ(v->set.contains(x), holds) << "value " << x;
        } else if (holds) {
            EXPECT_TRUE(v->set.contains(x)) << "value " << x << " satisfies but is not offered";
        }
    }
    return true;
}

// Every pair of sets over {0..3}, each finite or co-finite: & and | against membership.
TEST(ValueSet, AllShapesOfSmallSets) {
    auto make = [](uint32_t mask, bool complement) {
        ValueSet s;
        s.complement = complement;
        for (int32_t v = 0; v < 4; ++v)
            if (((mask >> v) & 1U) != 0) s.values.push_back(v);
        return s;
    };
    for (uint32_t ma = 0; ma < 16; ++ma)
        for (uint32_t mb = 0; mb < 16; ++mb)
            for (const bool ca : {false, true})
                for (const bool cb : {false, true}) {
                    const ValueSet a = make(ma, ca);
                    const ValueSet b = make(mb, cb);
                    for (int32_t x = -1; x < 6; ++x) {
                        ASSERT_EQ((a & b).contains(x), a.contains(x) && b.contains(x));
                        ASSERT_EQ((a | b).contains(x), a.contains(x) || b.contains(x));
                    }
                }
}

TEST(ValueSet, OperationsMatchSetSemantics) {
    const ValueSet a{false, {1, 3, 5}};
    const ValueSet not_b{true, {3, 4}};
    for (int32_t x = 0; x < 8; ++x) {
        EXPECT_EQ((a & not_b).contains(x), a.contains(x) && not_b.contains(x)) << x;
        EXPECT_EQ((a | not_b).contains(x), a.contains(x) || not_b.contains(x)) << x;
        EXPECT_EQ(a.negated().contains(x), !a.contains(x)) << x;
        EXPECT_EQ((not_b & not_b.negated()).contains(x), false);
    }
}

TEST(ValuesOf, AgreesWithEvaluationOnRandomFormulas) {
    std::mt19937 rng(7);
    uint32_t said = 0;
    for (uint64_t seed = 1; seed <= 400; ++seed) {
        const Gr1Spec spec = test::random_spec(seed);
        const auto n = static_cast<uint32_t>(spec.variables.size());
        for (const Part part : {Part::EnvTrans, Part::SysTrans, Part::SysGoals}) {
            for (const auto& c : spec.part(part)) {
                const CompiledFormula f(c.formula, n);
                for (const uint32_t target : f.slots()) {
                    std::vector<int32_t> slots(2 * size_t{n});
                    for (uint32_t s = 0; s < 2 * n; ++s) {
                        const auto& var = spec.variables[s % n];
                        slots[s] = std::uniform_int_distribution<int32_t>(var.lo, var.hi)(rng);
                    }
                    const auto& var = spec.variables[target % n];
                    said += agrees(f, target, slots, var.lo, var.hi) ? 1 : 0;
                }
            }
        }
    }
    EXPECT_GT(said, 500U);  // the shapes are recognised often, not only vacuously
}

TEST(ValuesOf, WideIntegerComparisons) {
    // x' + 1 <= x + m, x' >= 2 * x - 150, !(x' = 7) over 0..199, and a topology-shaped implication.
    std::vector<Variable> vars{Variable::integer("x", Player::Env, 0, 199), Variable::integer("m", Player::Sys, 0, 2)};
    const VarRef x{0, false}, xn{0, true}, m{1, false};
    const LinearSum lhs{{{xn, 1}}, 1};
    const LinearSum rhs{{{x, 1}, {m, 1}}, 0};
    const std::vector<Formula> fs{
        Formula::compare(lhs, CmpOp::Le, rhs),
        Formula::compare(LinearSum::of(xn), CmpOp::Ge, LinearSum{{{x, 2}}, -150}),
        !Formula::equals(xn, 7),
        Formula::implies(Formula::equals(x, 5), Formula::disj({Formula::equals(xn, 4), Formula::equals(xn, 6)})),
        Formula::compare(LinearSum{{{xn, 3}}, 0}, CmpOp::Gt, LinearSum{{{x, 1}}, 0}),
    };
    for (const auto& formula : fs) {
        const CompiledFormula f(formula, 2);
        for (const int32_t xv : {0, 5, 60, 100, 199}) {
            for (const int32_t mv : {0, 2}) {
                EXPECT_TRUE(agrees(f, 2, {xv, mv, 0, 0}, 0, 199)) << to_string(formula, vars);
            }
        }
    }
}

}  // namespace
}  // namespace gr1x
