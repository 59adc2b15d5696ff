// The graph module on counterstrategies the solver extracts for the paper's examples: the
// trap of each livelock is where the paper's explanations say the robot is kept.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "graph/preventing_cycles.h"
#include "graph/workspace_graph.h"
#include "solver/solve.h"
#include "spec/load.h"
#include "tests/support/paths.h"

namespace gr1x {
namespace {

struct Solved {
    Gr1Spec spec;
    Counterstrategy cs;
};

Solved solve_example(const std::string& relative) {
    Solved s{load_spec(test::shared_path(relative)), {}};
    SolveOptions o;
    o.counterstrategy = true;
    SolveResult r = solve(s.spec, o);
    EXPECT_FALSE(r.realizable) << relative;
    if (r.counterstrategy) s.cs = std::move(*r.counterstrategy);
    return s;
}

// The region names where the nodes of a component are.
std::set<std::string> regions_of(const Solved& s, const PreventingComponent& c) {
    std::set<std::string> out;
    const Workspace& ws = *s.spec.workspace;
    for (const uint32_t q : c.nodes) out.insert(ws.pieces[s.cs.nodes[q].state[ws.location_var]].label);
    return out;
}

void expect_one_trap_in(const Solved& s, const std::set<std::string>& regions) {
    ASSERT_TRUE(s.spec.workspace);
    EXPECT_TRUE(deadlock_nodes(s.cs).empty());
    ASSERT_EQ(prevented_goals(s.cs), std::vector<uint32_t>{0});
    const PreventingCycles pc = preventing_cycles(s.cs, 0);
    EXPECT_FALSE(pc.truncated);
    ASSERT_EQ(pc.traps().size(), 1U);
    const PreventingComponent& trap = pc.components[pc.traps()[0]];
    EXPECT_EQ(regions_of(s, trap), regions);
    EXPECT_FALSE(trap.cycles.empty());
}

TEST(GraphExamples, Spec1TrapsTheRobotBeforeTheDoor) {
    GR1X_REQUIRE_SHARED();
    const Solved s = solve_example("examples/paper/spec1_livelock.spec");
    expect_one_trap_in(s, {"start", "r2", "r3", "r4"});
    const WorkspaceGraph w(*s.spec.workspace);
    EXPECT_EQ(w.diameter(), 8U);
    EXPECT_EQ(w.shortest_path("start", "goal").size(), 9U);
}

TEST(GraphExamples, Fig4KeepsTheRobotInDeckAndBedroom) {
    GR1X_REQUIRE_SHARED();
    expect_one_trap_in(solve_example("examples/paper/fig4_livelock.spec"), {"deck", "bedroom"});
}

TEST(GraphExamples, Spec2IsADeadlockWithoutCycles) {
    GR1X_REQUIRE_SHARED();
    const Solved s = solve_example("examples/paper/spec2_deadlock.spec");
    EXPECT_FALSE(deadlock_nodes(s.cs).empty());
    for (const uint32_t k : prevented_goals(s.cs)) EXPECT_TRUE(preventing_cycles(s.cs, k).components.empty());
}

TEST(GraphExamples, FirefightingFloorplanAsLoaded) {
    GR1X_REQUIRE_SHARED();
    const Gr1Spec spec = load_spec(test::shared_path("examples/paper/fig4_livelock.spec"));
    ASSERT_TRUE(spec.workspace);
    const WorkspaceGraph w(*spec.workspace);
    const auto adjacent = [&w](const char* a, const char* b) { return w.shortest_path(a, b).size() == 2; };
    EXPECT_TRUE(adjacent("porch", "living"));
    EXPECT_TRUE(adjacent("porch", "kitchen"));
    EXPECT_TRUE(adjacent("kitchen", "deck"));
    EXPECT_TRUE(adjacent("kitchen", "dining"));
    EXPECT_TRUE(adjacent("dining", "living"));
    EXPECT_TRUE(adjacent("living", "bedroom"));
    EXPECT_TRUE(adjacent("bedroom", "deck"));
    EXPECT_FALSE(adjacent("deck", "porch"));
    EXPECT_EQ(w.shortest_path("deck", "porch"), (std::vector<std::string>{"deck", "kitchen", "porch"}));
    EXPECT_EQ(w.diameter(), 2U);
    EXPECT_TRUE(w.connected());
}

}  // namespace
}  // namespace gr1x
