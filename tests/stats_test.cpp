// gr1x check --stats: the phases with their times, the arena's size, the fixpoint
// iterations and the peak memory, as a table on stderr and inside the JSON.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "tests/support/paths.h"

namespace gr1x {
namespace {

namespace fs = std::filesystem;

std::string example(const std::string& name) { return test::source_path("examples/hallway/" + name); }

std::string temp(const std::string& name) {
    return (fs::temp_directory_path() / ("gr1x_stats_" + std::to_string(getpid()) + "_" + name)).string();
}

struct Streams {
    int exit_code = -1;
    std::string out;
    std::string err;
};

Streams gr1x(const std::string& args) {
    const std::string err_file = temp("stderr.txt");
    const auto r = test::run_command(test::gr1x_binary() + " " + args + " 2> '" + err_file + "'", false);
    Streams s{r.exit_code, r.output, test::read_text(err_file)};
    fs::remove(err_file);
    return s;
}

uint64_t number_before(const std::string& text, const std::string& word) {
    std::smatch m;
    const std::regex pattern("([0-9,]+) " + word);
    if (!std::regex_search(text, m, pattern)) return 0;
    std::string digits = m[1].str();
    std::erase(digits, ',');
    return std::stoull(digits);
}

// hallway.regions is a corridor of 5 regions; the crowd sensor closes the door, the horn
// follows the crowd. So the reachable states are (crowd, region) with the robot not in the
// door while it senses a crowd: 2 * 5 - 1 = 9 (with --exact-counts, which keeps every
// variable in the state; by default the crowd and the horn, which are read only primed,
// are left out: 5 states).
TEST(CheckStats, TableOnStderrNamesEveryPhase) {
    const Streams reduced = gr1x("check --quiet --stats " + example("hallway_livelock.spec"));
    EXPECT_EQ(number_before(reduced.err, "states"), 5U) << reduced.err;
    EXPECT_NE(reduced.err.find("(2 variables that no transition or goal reads currently left out of the state)"),
              std::string::npos)
        << reduced.err;
    const Streams s = gr1x("check --quiet --stats --exact-counts " + example("hallway_livelock.spec"));
    EXPECT_EQ(s.exit_code, 20) << s.err;
    for (const char* phase : {"parse", "arena build", "fixpoint", "diagnosis", "total", "peak memory"})
        EXPECT_NE(s.err.find(phase), std::string::npos) << phase << " missing from:\n" << s.err;
    EXPECT_EQ(number_before(s.err, "states"), 9U) << s.err;
    EXPECT_GT(number_before(s.err, "edges"), 0U) << s.err;
    EXPECT_GE(number_before(s.err, "iterations"), 1U) << s.err;
    EXPECT_GT(number_before(s.err, "KiB"), 0U) << s.err;
    EXPECT_EQ(s.out.find("gr1x stats"), std::string::npos) << "the table belongs on stderr";
}

// The other solving commands time their own phases: the strategy, the counterstrategy, and
// for explain the explanation after the solve. The counterstrategy keeps every variable
// (9 states, as check --exact-counts); explain leaves out the two read only primed, as
// check does (5 states).
TEST(CheckStats, SynthCounterstrategyAndExplainTimeTheirPhases) {
    const Streams synth = gr1x("synth -q --stats -o " + temp("c.json") + " " + example("hallway_patrol.spec"));
    EXPECT_EQ(synth.exit_code, 10) << synth.err;
    EXPECT_NE(synth.err.find("  strategy "), std::string::npos) << synth.err;
    const Streams counter =
        gr1x("counterstrategy -q --stats -o " + temp("cs.json") + " " + example("hallway_livelock.spec"));
    EXPECT_EQ(counter.exit_code, 20) << counter.err;
    EXPECT_NE(counter.err.find("  counterstrategy "), std::string::npos) << counter.err;
    EXPECT_EQ(number_before(counter.err, "states"), 9U) << counter.err;
    const Streams explain = gr1x("explain -q --stats " + example("hallway_livelock.spec"));
    EXPECT_EQ(explain.exit_code, 20) << explain.err;
    for (const char* phase :
         {"parse", "arena build", "fixpoint", "counterstrategy + diagnosis", "explanation", "total"})
        EXPECT_NE(explain.err.find(phase), std::string::npos) << phase << " missing from:\n" << explain.err;
    EXPECT_EQ(number_before(explain.err, "states"), 5U) << explain.err;
    EXPECT_NE(explain.err.find("(2 variables that no transition or goal reads currently left out of the state)"),
              std::string::npos)
        << explain.err;
    EXPECT_NE(explain.out.find("core"), std::string::npos);  // the report itself still on stdout
    fs::remove(temp("c.json"));
    fs::remove(temp("cs.json"));
}

TEST(CheckStats, JsonCarriesThePhasesOnlyWithStats) {
    const Streams with = gr1x("check --quiet --json --stats " + example("hallway_patrol.spec"));
    const Streams without = gr1x("check --quiet --json " + example("hallway_patrol.spec"));
    ASSERT_EQ(with.exit_code, 10) << with.err;
    const auto j = nlohmann::json::parse(with.out);
    const auto plain = nlohmann::json::parse(without.out);
    const auto& st = j["stats"];
    EXPECT_GE(st["parse_seconds"].get<double>(), 0.0);
    EXPECT_GT(st["peak_rss_kb"].get<uint64_t>(), 0U);
    // The --max-memory account holds the arena at least.
    EXPECT_GE(st["accounted_peak_bytes"].get<uint64_t>(), st["arena_bytes"].get<uint64_t>());
    EXPECT_GE(st["attractor_passes"].get<uint64_t>(), st["fixpoint_iterations"].get<uint64_t>());
    EXPECT_EQ(st["states"], plain["stats"]["states"]);
    EXPECT_EQ(st["edges"], plain["stats"]["edges"]);
    EXPECT_FALSE(plain["stats"].contains("peak_rss_kb"));
    EXPECT_FALSE(plain["stats"].contains("accounted_peak_bytes"));
    EXPECT_FALSE(plain["stats"].contains("parse_seconds"));
    // The table agrees with the JSON.
    EXPECT_EQ(number_before(with.err, "states"), st["states"].get<uint64_t>()) << with.err;
    EXPECT_EQ(number_before(with.err, "edges"), st["edges"].get<uint64_t>()) << with.err;
}

TEST(CheckStats, HelpMentionsStats) {
    const Streams s = gr1x("check --help");
    EXPECT_EQ(s.exit_code, 0);
    EXPECT_NE(s.out.find("--stats"), std::string::npos) << s.out;
}

}  // namespace
}  // namespace gr1x
