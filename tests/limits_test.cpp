// Every resource is bounded (issue 15): the reproducers of integer overflow and of limits
// that did not hold inside one state's enumeration, each run through the gr1x program
// (with --exact-counts, which keeps every variable in the state, so that the state space
// really has 2^80 states; without it the unread variables are left out and it is solved):
// exit 3 with what was reached and how far the work got, stopping within 10 % of the
// limit (peak memory, checked when not under a sanitizer); option values are validated
// (exit 1); integer domains that end at INT32_MAX are solved, not overflowed.
#include <gtest/gtest.h>
#include <sys/resource.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "solver/solve.h"
#include "spec/slugs/structured_reader.h"
#include "tests/support/paths.h"

namespace gr1x {
namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr bool kSanitized = true;
#else
constexpr bool kSanitized = false;
#endif

std::string write_temp(const std::string& name, const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() / ("gr1x_limits_" + name);
    std::ofstream(path) << text;
    return path.string();
}

// The 40-input, 40-output spec with one trivial goal of issue 15.
std::string forty_by_forty() {
    std::string text = "[INPUT]\n";
    for (int k = 0; k < 40; ++k) text += "i" + std::to_string(k) + "\n";
    text += "[OUTPUT]\n";
    for (int k = 0; k < 40; ++k) text += "o" + std::to_string(k) + "\n";
    return text + "[SYS_LIVENESS]\no0 | i0 | !i0\n";
}

struct Outcome {
    test::CommandResult result;
    double seconds = 0;
    uint64_t peak_kb = 0;  // the run's peak resident set (wait4)
};

Outcome gr1x(const std::string& args) {
    const auto start = std::chrono::steady_clock::now();
    Outcome r;
    r.result = test::run_command(test::gr1x_binary() + " " + args);
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    r.peak_kb = r.result.peak_rss_kb;
    return r;
}

TEST(Limits, AMemoryLimitHoldsInsideOneStatesMoves) {
    const std::string spec = write_temp("forty.structuredslugs", forty_by_forty());
    const Outcome r = gr1x("check -q --exact-counts --max-memory 200M " + spec);
    EXPECT_EQ(r.result.exit_code, 3) << r.result.output;
    EXPECT_NE(r.result.output.find("beyond --max-memory 200 MiB"), std::string::npos) << r.result.output;
    EXPECT_NE(r.result.output.find("while building the arena, after 0 of"), std::string::npos) << r.result.output;
    // 10 % of the limit, and what any run takes (the program, its libraries, the parse).
    if (!kSanitized) {
        EXPECT_LT(r.peak_kb, 220U * 1024 + 16 * 1024) << r.result.output;
    }
}

TEST(Limits, AStateLimitHoldsInsideOneStatesMoves) {
    const std::string spec = write_temp("forty.structuredslugs", forty_by_forty());
    const Outcome r = gr1x("check -q --exact-counts --max-states 100000 " + spec);
    EXPECT_EQ(r.result.exit_code, 3) << r.result.output;
    EXPECT_NE(r.result.output.find("beyond --max-states 100000 while building the arena"), std::string::npos)
        << r.result.output;
}

// Without --exact-counts the 78 variables that nothing reads are left out: 4 states.
TEST(Limits, TheUnreadVariablesOfTheFortyByFortySpecAreLeftOut) {
    const std::string spec = write_temp("forty.structuredslugs", forty_by_forty());
    const Outcome r = gr1x("check -q --json --max-states 100 " + spec);
    EXPECT_EQ(r.result.exit_code, 10) << r.result.output;
    EXPECT_NE(r.result.output.find("\"states\": 4\n"), std::string::npos) << r.result.output;
}

TEST(Limits, ATimeoutStopsTheArenaWithExit3) {
    const std::string spec = write_temp("forty.structuredslugs", forty_by_forty());
    const Outcome r = gr1x("check -q --exact-counts --timeout 1 --max-memory 4G " + spec);
    EXPECT_EQ(r.result.exit_code, 3) << r.result.output;
    EXPECT_NE(r.result.output.find("--timeout 1 s reached while building the arena, after"), std::string::npos)
        << r.result.output;
    if (!kSanitized) {
        EXPECT_LT(r.seconds, 1.1 + 1.0);  // the limit, and starting the program
    }
}

// The fuzzing reproducer (1,818 states, 3.3 M moves; --max-memory 64M did not hold while the
// edges were listed), scaled up: 10,000 states, every one with 10,000 moves (100 M edges).
TEST(Limits, AMemoryLimitHoldsWhileTheEdgesAreListed) {
    const std::string spec =
        write_temp("edges.structuredslugs", "[INPUT]\na:0...99\n[OUTPUT]\nb:0...99\n[SYS_LIVENESS]\nb = a\n");
    for (const std::string command : {"check", "synth", "explain"}) {
        const Outcome r = gr1x(command + " -q --max-memory 64M " + spec);
        EXPECT_EQ(r.result.exit_code, 3) << command << ": " << r.result.output;
        EXPECT_NE(r.result.output.find("beyond --max-memory 64 MiB"), std::string::npos) << r.result.output;
        EXPECT_NE(r.result.output.find("while building the arena, after"), std::string::npos) << r.result.output;
    }
}

// The slugsin export of cinderella_stepmother_n5c2_7_by_4 ran past 20 s under
// --max-states 200000: it has fewer states (73,310) but about 40 M edges. The time and
// memory limits hold inside that work.
TEST(Limits, TheCinderellaSlugsinExportStopsAtTheTimeAndMemoryLimits) {
    GR1X_REQUIRE_SHARED();
    const std::string slugsin = write_temp("cinderella.slugsin", "");
    const std::string source = test::shared_path("benchmarks/slugs/cinderella_stepmother_n5c2_7_by_4.structuredslugs");
    ASSERT_EQ(gr1x("export " + source + " --to slugsin -o " + slugsin).result.exit_code, 0);
    const Outcome timed = gr1x("check -q --max-states 200000 --timeout 1 " + slugsin);
    EXPECT_EQ(timed.result.exit_code, 3) << timed.result.output;
    EXPECT_NE(timed.result.output.find("--timeout 1 s reached while building the arena"), std::string::npos)
        << timed.result.output;
    const Outcome memory = gr1x("check -q --max-states 200000 --max-memory 48M " + slugsin);
    EXPECT_EQ(memory.result.exit_code, 3) << memory.result.output;
    EXPECT_NE(memory.result.output.find("beyond --max-memory 48 MiB"), std::string::npos) << memory.result.output;
}

// A counter with 20 goals along it: a small arena (4,000 states, 4 moves each) and a
// controller of about 40,000 nodes (a state and the goal it pursues). A limit above the
// arena and below the controller stops the controller as it grows (exit 3), not after.
TEST(Limits, ATinyMemoryLimitStopsTheControllerAsItGrows) {
    std::string text = "[INPUT]\ne\n[OUTPUT]\nc:0...1999\n[SYS_TRANS]\nc' = c + 1 | c' = 0\n[SYS_LIVENESS]\n";
    for (int k = 0; k < 20; ++k) text += "c = " + std::to_string(100 * k) + "\n";
    const std::string spec = write_temp("counter.structuredslugs", text);
    const std::string out = write_temp("counter.json", "");
    EXPECT_EQ(gr1x("synth -q " + spec + " -o " + out).result.exit_code, 10);
    const Outcome r = gr1x("synth -q --max-memory 4M " + spec + " -o " + out);
    EXPECT_EQ(r.result.exit_code, 3) << r.result.output;
    EXPECT_NE(r.result.output.find("beyond --max-memory 4 MiB"), std::string::npos) << r.result.output;
    EXPECT_NE(r.result.output.find("while building the controller, after"), std::string::npos) << r.result.output;
}

// --max-memory M holds for every large structure of each command (issue 13), its output
// included: a run either stops with exit 3 saying where, or finishes within 10 % of M and
// what any run takes (the program, its libraries, the parse: 30 MiB). The counter's
// controller (95,000 nodes, about 20 MiB) is small beside what writing it takes (the JSON
// document tree, the text); the 16 x 16 grid livelock's explanation needs about 40 MiB.
TEST(Limits, AMemoryLimitHoldsForEachCommandUpToItsOutput) {
    std::string text = "[INPUT]\ne\n[OUTPUT]\nc:0...4999\n[SYS_TRANS]\nc' = c + 1 | c' = 0\n[SYS_LIVENESS]\n";
    for (int k = 0; k < 20; ++k) text += "c = " + std::to_string(250 * k) + "\n";
    const std::string counter = write_temp("counter5000.structuredslugs", text);
    const std::string dir = std::filesystem::temp_directory_path() / "gr1x_limits_grid";
    ASSERT_EQ(test::run_command("python3 " + test::source_path("benchmarks/families/robot_grid.py") +
                                " --size 16 --variant livelock --format structuredslugs -o " + dir)
                  .exit_code,
              0);
    const std::string grid = dir + "/robot_grid_n16_k2_a1_g2_livelock.structuredslugs";
    const std::string out = write_temp("counter5000.out", "");
    const uint64_t cap_mib = 24;
    for (const std::string& command :
         {"check " + counter, "synth " + counter + " -o " + out + ".json", "synth " + counter + " -o " + out + ".aut",
          "synth " + counter + " -o " + out + ".dot", "synth " + counter + " --html " + out + ".html",
          "counterstrategy " + grid + " -o " + out + ".json", "explain " + grid + " --minimize --fixes 0",
          "explain " + grid + " --html " + out + ".html --fixes 0"}) {
        const Outcome r = gr1x(command + " -q --max-memory " + std::to_string(cap_mib) + "M");
        SCOPED_TRACE(command + ": peak " + std::to_string(r.peak_kb) + " KiB: " + r.result.output);
        if (r.result.exit_code == 3) {
            EXPECT_NE(r.result.output.find("beyond --max-memory " + std::to_string(cap_mib) + " MiB"),
                      std::string::npos);
        } else {
            EXPECT_TRUE(r.result.exit_code == 10 || r.result.exit_code == 20);
            if (!kSanitized) {
                EXPECT_LT(r.peak_kb, cap_mib * 1024 * 11 / 10 + 30 * 1024);
            }
        }
    }
}

// x:2147483647...2147483647 overflowed the move search (UBSan; then unbounded memory).
TEST(Limits, AnIntegerAtInt32MaxIsSolved) {
    const std::string structured =
        write_temp("max.structuredslugs", "[INPUT]\ne\n[OUTPUT]\nx:2147483647...2147483647\n");
    EXPECT_EQ(gr1x("check -q " + structured).result.exit_code, 10);
    const std::string two = write_temp("max2.structuredslugs",
                                       "[INPUT]\ne\n[OUTPUT]\nx:2147483646...2147483647\n"
                                       "[SYS_TRANS]\nx' + 0 >= 2147483646\n[SYS_LIVENESS]\nx = 2147483647\n");
    EXPECT_EQ(gr1x("check -q " + two).result.exit_code, 10);
    const std::string slugsin =
        write_temp("max.slugsin",
                   "[INPUT]\ne\n\n[OUTPUT]\nx@0.2147483646.2147483647\n\n[SYS_LIVENESS]\nx@0.2147483646.2147483647\n");
    EXPECT_EQ(gr1x("check -q " + slugsin).result.exit_code, 10);
    const std::string one_value = write_temp("max1.slugsin", "[INPUT]\ne\n\n[OUTPUT]\nx@0.2147483647.2147483647\n");
    const auto r = gr1x("check -q " + one_value);
    EXPECT_TRUE(r.result.exit_code == 10 || r.result.exit_code == 2) << r.result.output;
}

// One integer with two billion values: the initial states alone exceed the limits.
TEST(Limits, AHugeDomainStopsAtEachLimit) {
    const std::string spec = write_temp("huge.structuredslugs", "[INPUT]\ne\n[OUTPUT]\nx:0...2000000000\n");
    const Outcome states = gr1x("check -q --exact-counts --max-states 100000 " + spec);
    EXPECT_EQ(states.result.exit_code, 3) << states.result.output;
    EXPECT_NE(states.result.output.find("max-states"), std::string::npos);
    const std::string big = write_temp("big.structuredslugs", "[INPUT]\ne\n[OUTPUT]\nx:0...100000000\n");
    const Outcome memory = gr1x("check -q --exact-counts --max-memory 100M " + big);
    EXPECT_EQ(memory.result.exit_code, 3) << memory.result.output;
    EXPECT_NE(memory.result.output.find("beyond --max-memory 100 MiB"), std::string::npos) << memory.result.output;
    EXPECT_EQ(gr1x("check -q --max-states 10 " + spec).result.exit_code, 10);  // x is read nowhere
}

TEST(Limits, OptionValuesAreValidated) {
    const std::string spec = write_temp("max.structuredslugs", "[INPUT]\ne\n[OUTPUT]\nx:0...3\n");
    for (const std::string bad : {"--max-memory 17179869184G", "--max-memory -1", "--max-memory 1X", "--max-memory ''",
                                  "--max-states -1", "--max-states 1e6", "--max-states 99999999999999999999",
                                  "--timeout 0", "--timeout -2", "--timeout abc", "--timeout inf"}) {
        const auto r = gr1x("check -q " + bad + " " + spec);
        EXPECT_EQ(r.result.exit_code, 1) << bad << ": " << r.result.output;
    }
    for (const std::string good :
         {"--max-memory 16383G", "--max-memory 1T", "--max-memory 4096", "--max-states 0", "--timeout 0.5"}) {
        const auto r = gr1x("check -q " + good + " " + spec);
        EXPECT_TRUE(r.result.exit_code == 10 || r.result.exit_code == 3) << good << ": " << r.result.output;
    }
}

// The library's deadline: solve() stops with ResourceLimit once it has passed.
TEST(Limits, SolveStopsAtAPassedDeadline) {
    const Gr1Spec spec = slugs::parse_structuredslugs(forty_by_forty(), "forty.structuredslugs");
    SolveOptions o;
    o.exact_counts = true;
    o.deadline = Deadline::after(0.2);
    const auto start = std::chrono::steady_clock::now();
    EXPECT_THROW(solve(spec, o), ResourceLimit);
    if (!kSanitized) {
        EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(), 0.2 * 1.1 + 0.5);
    }
}

// A nested phase's caps (ResourceBudget::within): a cap below the run's limit throws
// OwnCapReached, the run's own limit ResourceLimit; with run_limits_too the run's limits of
// states and memory are caps as well, and only the deadline still stops the run.
TEST(Limits, ANestedPhaseGivesUpAtItsCapsAndWithRunLimitsTooAtTheRunsToo) {
    const auto how_far = [] { return std::string("in the test"); };
    const auto thrown = [&](const ResourceBudget& b, uint64_t states, uint64_t bytes) -> std::string {
        try {
            b.check_states(states, how_far);
            b.check(bytes, how_far);
        } catch (const OwnCapReached&) {
            return "cap";
        } catch (const ResourceLimit&) {
            return "limit";
        }
        return "none";
    };
    const ResourceBudget run(ResourceLimits{100, 1000, std::nullopt});
    EXPECT_EQ(thrown(run.within(10, 100), 11, 0), "cap");
    EXPECT_EQ(thrown(run.within(10, 100), 0, 101), "cap");
    EXPECT_EQ(thrown(run.within(10, 100), 10, 100), "none");
    EXPECT_EQ(thrown(run.within(1000, 1U << 20), 101, 0), "limit");  // caps above the run's limits
    EXPECT_EQ(thrown(run.within(1000, 1U << 20), 0, 1001), "limit");
    EXPECT_EQ(thrown(run.within(1000, 1U << 20, true), 101, 0), "cap");
    EXPECT_EQ(thrown(run.within(1000, 1U << 20, true), 0, 1001), "cap");
    EXPECT_EQ(thrown(run.within(1000, 1U << 20, true), 100, 1000), "none");
    ResourceBudget holding(ResourceLimits{100, 1000, std::nullopt});
    holding.hold(900);  // the room left is 100 bytes
    EXPECT_EQ(thrown(holding.within(1000, 1U << 20, true), 0, 101), "cap");
    EXPECT_EQ(thrown(holding.within(1000, 1U << 20, true), 0, 100), "none");
    const ResourceBudget late(ResourceLimits{100, 1000, Deadline::after(0)});
    EXPECT_EQ(thrown(late.within(10, 100, true), 0, 0), "limit");
}

}  // namespace
}  // namespace gr1x
