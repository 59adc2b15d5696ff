// The memory account of the phases after the arena (issue 15): `explain`'s SAT queries,
// their solvers and group-MUSes and the realizability checks of its core are charged to
// the same --max-memory as the solve. Each test runs one command at growing limits (x 1.2 from 64 KiB): some limit lets
// the solve through and stops in the phase named (exit 3, the phase and how far in the
// message) or, for the realizability checks, makes them give up (their lines kept, the core
// then not shown minimal), and the smallest limit that lets the command finish with every
// check decided gives the answer of the command without a limit (the account does not
// change answers).
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "tests/support/paths.h"

namespace gr1x {
namespace {

struct Run {
    uint64_t limit = 0;
    test::CommandResult result;
};

std::string example(const std::string& relative) { return test::source_path("examples/" + relative); }

// The robot grid livelock and deadlock of benchmarks/families/robot_grid.py at 8 x 8.
std::string grid(const std::string& variant) {
    const auto dir = std::filesystem::temp_directory_path() / "gr1x_explain_limits_grid";
    const std::string file = (dir / ("robot_grid_n8_k2_a1_g2_" + variant + ".structuredslugs")).string();
    if (!std::filesystem::exists(file)) {
        const auto r =
            test::run_command("python3 " + test::source_path("benchmarks/families/robot_grid.py") +
                              " --size 8 --variant " + variant + " --format structuredslugs -o " + dir.string());
        EXPECT_EQ(r.exit_code, 0) << r.output;
    }
    return file;
}

// `args` at --max-memory 64 KiB, x 1.2, ... up to 16 MiB (stderr only: the answer is not read).
std::vector<Run> scan(const std::string& args) {
    std::vector<Run> runs;
    for (uint64_t limit = 64 << 10; limit <= (16 << 20); limit = limit * 6 / 5)
        runs.push_back({limit, test::run_command(test::gr1x_binary() + " " + args + " --max-memory " +
                                                     std::to_string(limit) + " 2>&1 >/dev/null",
                                                 false)});
    return runs;
}

// Every run is exit 3 or `answer`; some exit 3 names `phase`. Returns that run's message.
std::string stop_in(const std::vector<Run>& runs, const std::string& phase, int answer) {
    std::string found;
    for (const Run& r : runs) {
        EXPECT_TRUE(r.result.exit_code == 3 || r.result.exit_code == answer)
            << r.limit << " bytes: exit " << r.result.exit_code << "\n"
            << r.result.output;
        if (r.result.exit_code == 3 && found.empty() && r.result.output.find(phase) != std::string::npos)
            found = r.result.output;
    }
    EXPECT_FALSE(found.empty()) << "no limit stopped the command in '" << phase << "'";
    return found;
}

// What an answer says: explain's core (its sentences, context, topology, whether verified)
// and verdict; for other commands their whole output. The notes and the counts of checks
// may differ: a limit may keep the core's checks from sharing one labelled arena.
std::string answer_of(const std::string& output) {
    const auto j = nlohmann::json::parse(output, nullptr, false);
    if (j.is_discarded() || !j.contains("core")) return output;
    nlohmann::json a;
    for (const char* key : {"sentences", "context", "topology", "verified", "sat_sentences"}) a[key] = j["core"][key];
    a["verdict"] = j["verdict"];
    return a.dump(1);
}

// Whether explain's JSON says its core is not shown minimal (a check gave up at a limit).
bool not_shown_minimal(const std::string& output) {
    const auto j = nlohmann::json::parse(output, nullptr, false);
    return !j.is_discarded() && j.contains("core") && j["core"].is_object() && j["core"].contains("minimal") &&
           !j["core"]["minimal"].get<bool>();
}

// The command's answer at the smallest limit that lets it finish (with every check of the
// core decided), and without a limit.
void same_answer(const std::vector<Run>& runs, const std::string& args) {
    for (const Run& r : runs) {
        if (r.result.exit_code == 3) continue;
        const auto limited =
            test::run_command(test::gr1x_binary() + " " + args + " --max-memory " + std::to_string(r.limit), false);
        if (not_shown_minimal(limited.output)) continue;
        const auto unlimited = test::run_command(test::gr1x_binary() + " " + args, false);
        EXPECT_EQ(limited.exit_code, unlimited.exit_code);
        EXPECT_EQ(answer_of(limited.output), answer_of(unlimited.output)) << "at " << r.limit << " bytes";
        return;
    }
    ADD_FAILURE() << "no limit let the command finish";
}

// The realizability checks that trim or minimize a core give up at the run's --max-memory
// (the line is kept, and a note and core.minimal say so): some limit lets the command
// finish that way, its core still verified. Every run is exit 3 or `answer`.
void checks_give_up(const std::vector<Run>& runs, const std::string& args, int answer) {
    bool found = false;
    for (const Run& r : runs) {
        EXPECT_TRUE(r.result.exit_code == 3 || r.result.exit_code == answer)
            << r.limit << " bytes: exit " << r.result.exit_code << "\n"
            << r.result.output;
        if (found || r.result.exit_code != answer) continue;
        const auto out =
            test::run_command(test::gr1x_binary() + " " + args + " --max-memory " + std::to_string(r.limit), false);
        if (!not_shown_minimal(out.output)) continue;
        found = true;
        const auto j = nlohmann::json::parse(out.output);
        EXPECT_TRUE(j["core"]["verified"].get<bool>()) << out.output;
        EXPECT_NE(out.output.find("or the run's --max-states or --max-memory"), std::string::npos) << out.output;
    }
    EXPECT_TRUE(found) << "no limit made a realizability check give up";
}

TEST(ExplainLimits, TheReactiveUnrollingItsSolverAndItsMusAreCounted) {
    const std::string args = "explain --json --unroll reactive --depth 64 " + example("hallway/hallway_livelock.spec");
    const auto runs = scan(args);
    const std::string encoding = stop_in(runs, "while encoding the reactive unrolling at depth 64, after", 20);
    EXPECT_NE(encoding.find("clauses"), std::string::npos) << encoding;
    const std::string solver = stop_in(runs, "in the SAT solver of the reactive unrolling at depth 64, after", 20);
    EXPECT_NE(solver.find("SAT calls"), std::string::npos) << solver;
    stop_in(runs, "in the group-MUS of the reactive unrolling at depth 64", 20);
    same_answer(runs, args);
}

TEST(ExplainLimits, TheRealizabilityChecksOfMinimizeAreCounted) {
    // The deadlock variant: in the livelock every member of the core is proved critical on
    // the spec's own arena (solver/critical_guarantees.h), so minimizing it needs no check.
    // The usual game only: keeping one reply per move, the realizable checks fit everywhere.
    const std::string args = "explain --json --minimize --no-one-reply-first " + grid("deadlock");
    const auto runs = scan(args);
    checks_give_up(runs, args, 20);
    same_answer(runs, args);
}

TEST(ExplainLimits, TheDeadlockExplanationsChecksAreCounted) {
    const std::string args = "explain --json --fixes 0 --no-one-reply-first " + grid("deadlock");
    const auto runs = scan(args);
    checks_give_up(runs, args, 20);
    same_answer(runs, args);
}

// At a --max-memory where the core's checks cannot share one labelled arena, each builds
// its own, and the realizable one is decided keeping one reply per move (the default):
// the same core as with the usual game only.
TEST(ExplainLimits, ChecksOutsideTheSharedArenaFirstKeepOneReply) {
    const std::string args = "explain --json --stats --minimize --fixes 0 --max-memory 1000000 " + grid("deadlock");
    const auto one = test::run_command(test::gr1x_binary() + " " + args + " 2>/dev/null", false);
    const auto usual = test::run_command(test::gr1x_binary() + " " + args + " --no-one-reply-first 2>/dev/null", false);
    ASSERT_EQ(one.exit_code, 20) << one.output;
    ASSERT_EQ(usual.exit_code, 20) << usual.output;
    EXPECT_EQ(answer_of(one.output), answer_of(usual.output));
    const auto stats = test::run_command(test::gr1x_binary() + " " + args + " 2>&1 >/dev/null", false);
    EXPECT_NE(stats.output.find(", 1 keeping one reply per move,"), std::string::npos) << stats.output;
    const auto off =
        test::run_command(test::gr1x_binary() + " " + args + " --no-one-reply-first 2>&1 >/dev/null", false);
    EXPECT_NE(off.output.find(", 0 keeping one reply per move,"), std::string::npos) << off.output;
}

TEST(ExplainLimits, ATimeoutStopsTheDeepeningUnrolling) {
    // Depth 64 of the grid's trap: the timeout comes while encoding or solving, not after.
    const auto r = test::run_command(test::gr1x_binary() + " explain --unroll reactive --depth 64 --timeout 0.05 " +
                                     grid("livelock"));
    EXPECT_EQ(r.exit_code, 3) << r.output;
    EXPECT_NE(r.output.find("--timeout 0.05 s reached"), std::string::npos) << r.output;
    EXPECT_EQ(r.output.find("in a phase that does not stop by itself"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace gr1x
