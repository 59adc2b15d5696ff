#include "spec/formula.h"

#include <gtest/gtest.h>

#include <random>

#include "spec/gr1_spec.h"
#include "tests/support/random_spec.h"

namespace gr1x {
namespace {

std::vector<Variable> vars() {
    return {Variable::boolean("a", Player::Env), Variable::boolean("b", Player::Sys),
            Variable::integer("x", Player::Env, 0, 7),
            Variable::enumeration("region", Player::Sys, {"porch", "deck", "kitchen"}, VarRole::Location)};
}

Formula a(bool next = false) { return Formula::atom({0, next}); }
Formula b(bool next = false) { return Formula::atom({1, next}); }

TEST(Formula, FoldsConstants) {
    EXPECT_TRUE((a() | Formula::constant(true)).is_true());
    EXPECT_TRUE((a() & Formula::constant(false)).is_false());
    EXPECT_EQ(a() & Formula::constant(true), a());
    EXPECT_EQ(!!a(), a());
    EXPECT_TRUE(Formula::implies(Formula::constant(false), b()).is_true());
    EXPECT_EQ(Formula::iff(Formula::constant(false), b()), !b());
    EXPECT_TRUE(Formula::compare(LinearSum::of(3), CmpOp::Lt, LinearSum::of(4)).is_true());
    // x - x = 0 has no variable left: it folds to TRUE.
    EXPECT_TRUE(Formula::compare(LinearSum::of(VarRef{2}), CmpOp::Eq, LinearSum::of(VarRef{2})).is_true());
}

TEST(Formula, PrintsInStructuredSlugsSyntax) {
    const auto v = vars();
    EXPECT_EQ(to_string(Formula::implies(a(), b(true)), v), "a -> b'");
    EXPECT_EQ(to_string(!(a() & b()), v), "!(a & b)");
    EXPECT_EQ(to_string((a() | b()) & !a(true), v), "(a | b) & !a'");
    EXPECT_EQ(to_string(Formula::equals({3, true}, 1), v), "region' = deck");
    const LinearSum x{{{VarRef{2, true}, 1}}, 1};
    EXPECT_EQ(to_string(Formula::compare(x, CmpOp::Le, LinearSum::of(VarRef{2})), v), "x' + 1 <= x");
    EXPECT_EQ(to_string(Formula::implies(Formula::implies(a(), b()), a()), v), "(a -> b) -> a");
}

TEST(Formula, PrimesAndSupport) {
    const Formula f = a() & Formula::equals({3, false}, 2);
    const Formula g = f.primed();
    EXPECT_TRUE(g.has_next());
    EXPECT_FALSE(f.has_next());
    EXPECT_EQ(g.support(), (std::vector<VarRef>{{0, true}, {3, true}}));
    EXPECT_THROW((void)g.primed(), std::logic_error);
}

TEST(Formula, Evaluates) {
    const LinearSum lhs{{{VarRef{2, true}, 1}}, 1};
    const Formula f = Formula::compare(lhs, CmpOp::Le, LinearSum::of(VarRef{2}));  // x' + 1 <= x
    auto val = [](int cur, int nxt) { return [=](VarRef r) { return r.next ? nxt : cur; }; };
    EXPECT_TRUE(evaluate(f, val(5, 4)));
    EXPECT_FALSE(evaluate(f, val(5, 5)));
    EXPECT_TRUE(evaluate(Formula::exclusive_or(a(), b()), [](VarRef r) { return r.var == 0 ? 1 : 0; }));
}

// ---- validate(): the GR(1) shape of a specification ----------------------------------

Gr1Spec spec_with(Part part, Formula f) {
    Gr1Spec s;
    for (auto& v : vars()) s.add_variable(std::move(v));
    Provenance p{part, Origin::User, SourcePos{"v.spec", 4, 9}, "the sentence", 0, {}, {}, {}};
    s.part(part).push_back(Conjunct{std::move(f), std::move(p)});
    return s;
}

// The message of validate()'s error, "" when it accepts; the position must be the conjunct's.
std::string rejection(const Gr1Spec& s, bool goals_may_use_next = false) {
    try {
        validate(s, goals_may_use_next);
    } catch (const SourceError& e) {
        EXPECT_EQ(e.pos().file, "v.spec");
        EXPECT_EQ(e.pos().line, 4u);
        EXPECT_EQ(e.pos().column, 9u);
        return e.message();
    }
    return "";
}

// slugs' rule, 2^nb > hi - lo, counted by hand: one value needs no bit, 2 values one, 3 and 4 two.
TEST(Variable, DomainBits) {
    EXPECT_EQ(domain_bits(5, 5), 0U);
    EXPECT_EQ(domain_bits(0, 1), 1U);
    EXPECT_EQ(domain_bits(0, 2), 2U);
    EXPECT_EQ(domain_bits(-2, 1), 2U);
    EXPECT_EQ(domain_bits(0, 4), 3U);
    EXPECT_EQ(domain_bits(1, 256), 8U);
    EXPECT_EQ(domain_bits(1, 257), 9U);
    EXPECT_EQ(domain_bits(INT32_MIN, INT32_MAX), 32U);
    for (int64_t size = 2; size < 5000; ++size) {
        const uint32_t nb = domain_bits(0, size - 1);
        EXPECT_TRUE((int64_t{1} << nb) >= size && (int64_t{1} << (nb - 1)) < size) << size;
    }
}

TEST(Validate, NoNextInInitialConditions) {
    EXPECT_EQ(rejection(spec_with(Part::SysInit, b(true))),
              "'next' (a primed variable) is not allowed in sys_init: 'the sentence'");
    EXPECT_EQ(rejection(spec_with(Part::EnvInit, a(true))),
              "'next' (a primed variable) is not allowed in env_init: 'the sentence'");
    EXPECT_EQ(rejection(spec_with(Part::SysInit, a() & b())), "");
}

TEST(Validate, NoNextInGoalsUnlessTheFormatAllowsIt) {
    EXPECT_EQ(rejection(spec_with(Part::SysGoals, a(true))),
              "'next' is not allowed in a goal in sys_goals: 'the sentence'");
    EXPECT_EQ(rejection(spec_with(Part::EnvGoals, Formula::equals({3, true}, 1))),
              "'next' is not allowed in a goal in env_goals: 'the sentence'");
    EXPECT_EQ(rejection(spec_with(Part::SysGoals, a(true)), true), "");  // slugs: goals over transitions
    EXPECT_EQ(rejection(spec_with(Part::SysGoals, a() | Formula::equals({3, false}, 2))), "");
}

TEST(Validate, NoSystemVariableUnderNextInEnvironmentSafety) {
    EXPECT_EQ(rejection(spec_with(Part::EnvTrans, Formula::implies(a(), b(true)))),
              "the environment's safety may not constrain the robot's next value 'b' in env_trans: 'the sentence'");
    EXPECT_EQ(rejection(spec_with(Part::EnvTrans, Formula::implies(b(), a(true)))), "");  // current sys is fine
    EXPECT_EQ(rejection(spec_with(Part::SysTrans, Formula::implies(a(true), Formula::equals({3, true}, 0)))), "");
}

TEST(Validate, EnvironmentInitMayNotMentionTheRobot) {
    EXPECT_EQ(rejection(spec_with(Part::EnvInit, a() & Formula::equals({3, false}, 0))),
              "the environment's initial condition may not mention the robot's 'region' in env_init: 'the sentence'");
}

TEST(Validate, NoUnknownNames) {
    EXPECT_EQ(rejection(spec_with(Part::SysTrans, Formula::atom({9, true}))),
              "unknown variable index in sys_trans: 'the sentence'");
}

// Partial evaluation agrees with evaluation: for random conjuncts of random specs, random
// values, and a random half of the references known, the residue evaluated on the rest
// gives the formula's own value, and a residue that reads nothing is a constant.
TEST(Formula, PartialEvaluationAgreesWithEvaluation) {
    std::mt19937 rng(7);
    size_t folded = 0, checked = 0;
    for (uint64_t seed = 1; seed <= 200; ++seed) {
        test::RandomSpecOptions o;
        o.transition_goals = true;
        const Gr1Spec spec = test::random_spec(seed, o);
        const auto n = spec.variables.size();
        for (const Part p : kAllParts)
            for (const auto& c : spec.part(p)) {
                std::vector<int32_t> value(2 * n), known(2 * n);
                for (size_t k = 0; k < 2 * n; ++k) {
                    const Variable& v = spec.variables[k % n];
                    value[k] = std::uniform_int_distribution<int32_t>(v.lo, v.hi)(rng);
                    known[k] = static_cast<int32_t>(rng() % 2);
                }
                auto slot = [&](VarRef r) { return (r.next ? n : 0) + r.var; };
                const Formula residue = partially_evaluate(c.formula, [&](VarRef r) {
                    return known[slot(r)] != 0 ? std::optional<int32_t>(value[slot(r)]) : std::nullopt;
                });
                const auto all = [&](VarRef r) { return value[slot(r)]; };
                EXPECT_EQ(evaluate(residue, all), evaluate(c.formula, all)) << to_string(c.formula, spec.variables);
                for (const VarRef r : residue.support()) EXPECT_EQ(known[slot(r)], 0) << "a known reference is left";
                folded += residue.kind() == Kind::Const ? 1 : 0;
                ++checked;
            }
    }
    EXPECT_GT(checked, 500U);
    EXPECT_GT(folded, 50U);  // the sample folds formulas to constants, too
}

}  // namespace
}  // namespace gr1x
