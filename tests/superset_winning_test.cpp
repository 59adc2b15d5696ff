// Realizability proofs by attraction to a superset's winning region, against the
// brute-force reference solver: on small random specs, for every solved member U of a
// labelled family and every member keeping a subset of U's safeties and goals (and U's
// initial conjuncts), a proof is only ever given for a realizable member, under both
// initial-condition semantics, and U's own verdict is the reference solver's.
#include "solver/superset_winning.h"

#include <gtest/gtest.h>

#include "explain/minimize.h"
#include "tests/support/guarantee_family.h"
#include "tests/support/random_spec.h"
#include "tests/support/reference_solver.h"

namespace gr1x {
namespace {

uint32_t init_bits(const test::GuaranteeFamily& f) {
    uint32_t out = 0;
    for (size_t g = 0; g < f.groups.size(); ++g)
        if (f.groups[g].part == Part::SysInit) out |= 1U << g;
    return out;
}

TEST(SupersetWinning, ProvesOnlyRealizableMembers) {
    size_t families = 0, pairs = 0, proofs = 0, attracted = 0, realizable_unproved = 0;
    for (uint64_t seed = 1; families < 200 && seed < 50000; ++seed) {
        const test::GuaranteeFamily f = test::guarantee_family(test::random_spec(seed, {}));
        if (f.groups.empty() || f.groups.size() > 6) continue;
        ++families;
        const LabelledArena labelled(f.spec, f.droppable, ArenaOptions{});
        const uint32_t all = (1U << f.groups.size()) - 1;
        std::vector<test::ReferenceResult> ref;
        for (uint32_t bits = 0; bits <= all; ++bits)
            ref.push_back(test::reference_solve(restrict_guarantees(f.spec, f.groups, test::flags_of(f, bits))));
        for (const InitSemantics init : {InitSemantics::All, InitSemantics::EnvAllSysExists}) {
            for (uint32_t u = 0; u <= all; ++u) {
                const SupersetWinning solved(labelled, test::kept_of(f, u), init);
                ASSERT_EQ(solved.realizable(), ref[u].realizable(init)) << "seed " << seed << " set " << u;
                // Every subset of u with u's initial conjuncts.
                for (uint32_t sub = u;; sub = (sub - 1) & u) {
                    const uint32_t keep = sub | (u & init_bits(f));
                    const KeptConjuncts k = test::kept_of(f, keep);
                    ASSERT_TRUE(solved.covers(k));
                    ++pairs;
                    if (solved.proves_realizable(k)) {
                        ++proofs;
                        attracted += solved.realizable() ? 0 : 1;
                        EXPECT_TRUE(ref[keep].realizable(init)) << "seed " << seed << " set " << u << " subset " << keep
                                                                << " " << init_semantics_name(init);
                    } else if (ref[keep].realizable(init)) {
                        ++realizable_unproved;
                    }
                    if (sub == 0) break;
                }
            }
        }
    }
    EXPECT_EQ(families, 200U);
    EXPECT_GT(pairs, 20000U);
    // Proofs from unrealizable supersets (by attraction, not U's own verdict) happen often,
    // and not every realizable subset is proved (the proof is incomplete by design).
    EXPECT_GT(attracted, 500U);
    EXPECT_GT(realizable_unproved, 0U);
    std::cout << pairs << " pairs, " << proofs << " proofs (" << attracted << " by attraction), " << realizable_unproved
              << " realizable not proved\n";
}

TEST(SupersetWinning, CoversOnlySubsetsWithTheSameInitialConjuncts) {
    for (uint64_t seed = 1; seed < 5000; ++seed) {
        const test::GuaranteeFamily f = test::guarantee_family(test::random_spec(seed, {}));
        if (f.droppable.sys_trans.empty() || f.droppable.sys_init.empty()) continue;
        const LabelledArena labelled(f.spec, f.droppable, ArenaOptions{});
        KeptConjuncts u = test::kept_of(f, 0);
        const SupersetWinning none(labelled, u, InitSemantics::All);
        KeptConjuncts more = u;
        more.sys_trans[0] = true;
        EXPECT_FALSE(none.covers(more));
        KeptConjuncts other_init = u;
        other_init.sys_init[0] = true;
        EXPECT_FALSE(none.covers(other_init));
        EXPECT_TRUE(none.covers(u));
        return;
    }
    FAIL() << "no random spec with a system safety and an initial condition";
}

}  // namespace
}  // namespace gr1x
