// Idle safeties (explain/idle_guarantees.h): found where they are by construction, not
// found where they constrain something, and never changing a verdict (the brute-force
// reference solver, both initial-condition semantics).
#include <gtest/gtest.h>

#include <algorithm>

#include "explain/idle_guarantees.h"
#include "tests/support/random_spec.h"
#include "tests/support/reference_solver.h"

namespace gr1x {
namespace {

void add(Gr1Spec& spec, Part p, Formula f) {
    Provenance prov;
    prov.part = p;
    spec.part(p).push_back(Conjunct{std::move(f), prov});
}

Gr1Spec beeping_robot() {
    Gr1Spec spec;
    spec.variables = {Variable::boolean("door", Player::Env), Variable::boolean("beep", Player::Sys),
                      Variable::integer("y", Player::Sys, 0, 2)};
    const Formula door_next = Formula::atom({0, true});
    const Formula beep_next = Formula::atom({1, true});
    add(spec, Part::SysTrans, Formula::iff(beep_next, door_next));                           // idle
    add(spec, Part::SysTrans, Formula::implies(door_next, !Formula::equals({2, true}, 2)));  // not: y is read
    add(spec, Part::SysInit, !Formula::atom({1, false}));
    add(spec, Part::SysGoals, Formula::equals({2, false}, 2));
    return spec;
}

TEST(IdleSafeties, AnOutputNobodyReadsIsIdle) {
    Gr1Spec spec = beeping_robot();
    EXPECT_EQ(idle_safeties(spec), std::vector<uint32_t>{0});
    Gr1Spec watched = spec;  // a goal reads beep: it matters now
    add(watched, Part::SysGoals, Formula::atom({1, false}));
    EXPECT_TRUE(idle_safeties(watched).empty());
    Gr1Spec impossible = spec;  // beep' & !beep' forbids every reply
    impossible.part(Part::SysTrans)[0].formula = Formula::atom({1, true}) & !Formula::atom({1, true});
    EXPECT_TRUE(idle_safeties(impossible).empty());
    Gr1Spec shared = spec;  // two sentences about beep: neither owns it
    add(shared, Part::SysTrans, Formula::implies(Formula::atom({1, true}), Formula::equals({2, true}, 0)));
    EXPECT_TRUE(idle_safeties(shared).empty());
}

// Random specs with one more system variable p and a safety about p built from one of the
// spec's own formulas g: p' <-> g, p' -> g and p' | g are idle; p' & g and !p' & g are idle
// only when g always holds. Whatever is called idle must not change the verdict.
TEST(IdleSafeties, DroppingOneNeverChangesTheVerdict) {
    size_t idle = 0, checked = 0;
    for (uint64_t seed = 1; seed <= 400; ++seed) {
        Gr1Spec spec = test::random_spec(seed, {});
        const auto& pool = spec.part(Part::EnvTrans).empty() ? spec.part(Part::SysTrans) : spec.part(Part::EnvTrans);
        if (pool.empty()) continue;
        const Formula g = pool[seed % pool.size()].formula;
        const auto p = static_cast<uint32_t>(spec.variables.size());
        spec.variables.push_back(Variable::boolean("p", Player::Sys));
        const Formula pn = Formula::atom({p, true});
        const Formula templates[] = {Formula::iff(pn, g), Formula::implies(pn, g), pn | g, pn & g, (!pn) & g};
        const Formula c = templates[seed % 5];
        add(spec, Part::SysTrans, c);
        const auto k = static_cast<uint32_t>(spec.part(Part::SysTrans).size() - 1);
        const auto found = idle_safeties(spec);
        const bool is_idle = std::find(found.begin(), found.end(), k) != found.end();
        const auto support = c.support();  // g may fold the template to a constant
        const bool reads_p = std::any_of(support.begin(), support.end(), [&](VarRef r) { return r.var == p; });
        if (seed % 5 < 3 && reads_p) {
            EXPECT_TRUE(is_idle) << "seed " << seed;
        }
        for (const uint32_t i : found) {
            Gr1Spec without = spec;
            without.part(Part::SysTrans).erase(without.part(Part::SysTrans).begin() + i);
            const auto a = test::reference_solve(spec);
            const auto b = test::reference_solve(without);
            for (const InitSemantics init : {InitSemantics::All, InitSemantics::EnvAllSysExists})
                EXPECT_EQ(a.realizable(init), b.realizable(init)) << "seed " << seed << " conjunct " << i;
            ++checked;
        }
        idle += is_idle ? 1 : 0;
    }
    EXPECT_GT(idle, 150U);
    EXPECT_GE(checked, idle);
}

}  // namespace
}  // namespace gr1x
