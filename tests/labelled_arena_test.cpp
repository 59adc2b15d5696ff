// The labelled arena against arenas built directly and against the brute-force reference
// solver: on small random specs, for every subset of the droppable guarantees, the
// filtered arena has the states and edges build_arena() gives the restricted spec, the same
// successors from every move and the same starts, and the verdict is the reference
// solver's, under both initial-condition semantics.
#include "solver/labelled_arena.h"

#include <gtest/gtest.h>

#include <set>

#include "explain/minimize.h"
#include "tests/support/guarantee_family.h"
#include "tests/support/random_spec.h"
#include "tests/support/reference_solver.h"

namespace gr1x {
namespace {

std::set<Valuation> starts_of(const Arena& a) {
    std::set<Valuation> out;
    for (const uint32_t s : a.init_group_states) out.insert(a.state(s));
    return out;
}

TEST(LabelledArena, EverySubsetIsTheArenaAndTheVerdictOfTheRestrictedSpec) {
    size_t families = 0, subsets = 0, realizable = 0;
    for (uint64_t seed = 1; families < 60 && seed < 5000; ++seed) {
        const test::GuaranteeFamily f = test::guarantee_family(test::random_spec(seed, {}));
        if (f.groups.empty() || f.groups.size() > 6) continue;
        ++families;
        const LabelledArena labelled(f.spec, f.droppable, ArenaOptions{});
        for (uint32_t bits = 0; bits < (1U << f.groups.size()); ++bits) {
            const std::vector<bool> keep = test::flags_of(f, bits);
            const KeptConjuncts k = test::kept_of(f, bits);
            const Gr1Spec restricted = restrict_guarantees(f.spec, f.groups, keep);
            const Arena direct = build_arena(restricted, ArenaOptions{});
            const Arena filtered = labelled.restrict(k);
            ASSERT_EQ(filtered.num_states(), direct.num_states()) << "seed " << seed << " subset " << bits;
            EXPECT_EQ(filtered.num_edges(), direct.num_edges()) << "seed " << seed << " subset " << bits;
            EXPECT_EQ(starts_of(filtered), starts_of(direct)) << "seed " << seed;
            for (uint32_t s = 0; s < direct.num_states(); ++s)
                for (uint32_t m = direct.move_begin[s]; m < direct.move_begin[s + 1]; ++m) {
                    std::set<Valuation> expected;
                    for (uint32_t e = direct.edge_begin[m]; e < direct.edge_begin[m + 1]; ++e)
                        expected.insert(direct.state(direct.edge_target[e]));
                    const auto got = labelled.successors(k, direct.state(s), direct.input(direct.move_input[m]));
                    ASSERT_TRUE(got.has_value()) << "seed " << seed;
                    EXPECT_EQ(std::set<Valuation>(got->begin(), got->end()), expected) << "seed " << seed;
                }
            const test::ReferenceResult ref = test::reference_solve(restricted);
            for (const InitSemantics init : {InitSemantics::All, InitSemantics::EnvAllSysExists}) {
                EXPECT_EQ(labelled.realizable(k, init), ref.realizable(init))
                    << "seed " << seed << " subset " << bits << " " << init_semantics_name(init);
                realizable += ref.realizable(init) ? 1 : 0;
            }
            ++subsets;
        }
    }
    EXPECT_EQ(families, 60U);
    EXPECT_GT(subsets, 500U);
    EXPECT_GT(realizable, subsets / 4);  // both verdicts are exercised
    EXPECT_LT(realizable, 2 * subsets - subsets / 4);
}

TEST(LabelledArena, RejectsFlagsThatDoNotMatch) {
    const test::GuaranteeFamily f = test::guarantee_family(test::random_spec(3, {}));
    const LabelledArena labelled(f.spec, f.droppable, ArenaOptions{});
    KeptConjuncts k;
    k.sys_trans.assign(f.droppable.sys_trans.size() + 1, true);
    k.sys_init.assign(f.droppable.sys_init.size(), true);
    k.sys_goals.assign(f.droppable.sys_goals.size(), true);
    EXPECT_THROW((void)labelled.restrict(k), std::invalid_argument);
    DroppableConjuncts bad = f.droppable;
    bad.sys_goals.push_back(static_cast<uint32_t>(f.spec.part(Part::SysGoals).size()));
    EXPECT_THROW(LabelledArena(f.spec, bad, ArenaOptions{}), std::out_of_range);
}

TEST(LabelledArena, ALimitStopsTheBuild) {
    const test::GuaranteeFamily f = test::guarantee_family(test::random_spec(5, {}));
    ArenaOptions o;
    o.limits = ResourceLimits{1, 1ULL << 30, {}};
    EXPECT_THROW(LabelledArena(f.spec, f.droppable, o), ResourceLimit);
}

}  // namespace
}  // namespace gr1x
