// The gr1x program itself: exit codes, error positions, and synth/counterstrategy output
// that the independent checker (gr1x verify) accepts.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <set>

#include "tests/support/paths.h"

namespace gr1x {
namespace {

test::CommandResult gr1x(const std::string& args) { return test::run_command(test::gr1x_binary() + " " + args); }

std::string example(const std::string& name) { return test::source_path("examples/hallway/" + name); }

std::string temp(const std::string& name) { return (std::filesystem::temp_directory_path() / name).string(); }

TEST(Cli, VersionAndHelpWithExamples) {
    const auto version = gr1x("--version");
    EXPECT_EQ(version.exit_code, 0);
    EXPECT_EQ(version.output.rfind("gr1x ", 0), 0U) << version.output;
    for (const char* cmd : {"parse", "export", "check", "explain", "synth", "counterstrategy", "verify", "play"}) {
        const auto r = gr1x(std::string(cmd) + " --help");
        EXPECT_EQ(r.exit_code, 0) << cmd;
        EXPECT_NE(r.output.find("Example: gr1x"), std::string::npos) << cmd;
    }
    EXPECT_EQ(gr1x("").exit_code, 1);
    EXPECT_EQ(gr1x("frobnicate").exit_code, 1);
}

// gr1x parse --json: the variables, the six parts, and every conjunct with its whole provenance.
TEST(Cli, ParseJsonGivesEveryConjunctItsProvenance) {
    const auto r = test::run_command(test::gr1x_binary() + " parse --json " + example("hallway_livelock.spec"), false);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto j = nlohmann::json::parse(r.output);
    EXPECT_EQ(j["format"], "ltlmop");
    EXPECT_EQ(j["init"], "all");
    EXPECT_EQ(j["source"], example("hallway_livelock.spec"));
    ASSERT_EQ(j["variables"].size(), 3U);
    EXPECT_EQ(j["variables"][0], (nlohmann::json{{"name", "crowd"}, {"player", "env"}, {"domain", "boolean"}}));
    EXPECT_EQ(j["variables"][1], (nlohmann::json{{"name", "horn"}, {"player", "sys"}, {"domain", "boolean"}}));
    EXPECT_EQ(j["variables"][2]["domain"], "{dock, hall_west, door, hall_east, lab}");
    const std::map<std::string, size_t> sizes = {{"env_init", 1},  {"sys_init", 2},  {"env_trans", 0},
                                                 {"sys_trans", 7}, {"env_goals", 0}, {"sys_goals", 2}};
    ASSERT_EQ(j["parts"].size(), sizes.size());
    for (const auto& [part, n] : sizes) {
        ASSERT_EQ(j["parts"][part].size(), n) << part;
        for (const auto& c : j["parts"][part]) EXPECT_EQ(c["part"], part);
    }
    const auto& horn = j["parts"]["sys_init"][1];
    EXPECT_EQ(horn["formula"], "!horn");
    EXPECT_EQ(horn["origin"], "user");
    EXPECT_EQ(horn["file"], example("hallway_livelock.spec"));
    EXPECT_EQ(horn["line"], 4);
    EXPECT_EQ(horn["column"], 1);
    EXPECT_EQ(horn["sentence"], "Robot starts in dock with false");
    EXPECT_EQ(horn["index"], 1);
    const auto& topology = j["parts"]["sys_trans"][2];
    EXPECT_EQ(topology["origin"], "topology");
    EXPECT_EQ(topology["region"], "dock");
    EXPECT_EQ(topology["formula"], "region = dock -> region' = dock | region' = hall_west");
    EXPECT_EQ(std::filesystem::path(topology["file"].get<std::string>()).filename(), "hallway.regions");
    EXPECT_EQ(topology["line"], 31);
}

TEST(Cli, ParseTextShowsPartsAndProvenance) {
    const auto r = test::run_command(test::gr1x_binary() + " parse " + example("hallway_livelock.spec"), false);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_EQ(
        r.output.rfind("source: " + example("hallway_livelock.spec") + "\nformat: ltlmop, initial semantics: all\n", 0),
        0U)
        << r.output;
    EXPECT_NE(r.output.find("variables:\n  env crowd : boolean\n  sys horn : boolean\n"
                            "  sys region : {dock, hall_west, door, hall_east, lab}\n"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("sys_init (2):\n"
                            "  [user, line 4:1, #0] region = dock    # Robot starts in dock with false\n"
                            "  [user, line 4:1, #1] !horn    # Robot starts in dock with false\n"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("hallway.regions:31:9] region = dock -> region' = dock | region' = hall_west\n"),
              std::string::npos)
        << r.output;
    EXPECT_NE(r.output.find("  [topology of dock, "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("env_trans (0):\n"), std::string::npos) << r.output;

    const std::string slugs = temp("gr1x_cli_parse.structuredslugs");
    std::ofstream(slugs) << "[INPUT]\na\n[OUTPUT]\nb\nx:0...3\n[SYS_TRANS]\n# a comment\nb' -> a\n";
    const auto s = test::run_command(test::gr1x_binary() + " parse " + slugs, false);
    ASSERT_EQ(s.exit_code, 0) << s.output;
    EXPECT_NE(s.output.find("format: structuredslugs, initial semantics: env-all-sys-exists\n"), std::string::npos);
    EXPECT_NE(s.output.find("  sys x : 0...3\n"), std::string::npos) << s.output;
    EXPECT_NE(s.output.find("sys_trans (1):\n  [user, line 8:1, #0] b' -> a    # b' -> a\n"), std::string::npos)
        << s.output;
}

// gr1x export: both slugs formats, on stdout or into a file; LTLMoP input says that slugs needs
// --sysInitRoboticsSemantics, and gr1x reads the exported file back with the same verdict.
TEST(Cli, ExportWritesBothSlugsFormats) {
    const std::string spec = example("hallway_livelock.spec");
    const auto st = test::run_command(test::gr1x_binary() + " export " + spec + " --to structuredslugs", false);
    ASSERT_EQ(st.exit_code, 0) << st.output;
    EXPECT_EQ(st.output.rfind("# Run slugs with --sysInitRoboticsSemantics", 0), 0U) << st.output;
    EXPECT_NE(st.output.find("[INPUT]\ncrowd\n[OUTPUT]\nhorn\n"
                             "# region: 0 = dock, 1 = hall_west, 2 = door, 3 = hall_east, 4 = lab\nregion:0...4\n"),
              std::string::npos)
        << st.output;
    EXPECT_NE(st.output.find("[SYS_LIVENESS]\n# " + spec + ":9:1: Visit lab\nregion = 4\n"), std::string::npos)
        << st.output;

    const std::string out = temp("gr1x_cli_export.slugsin");
    std::filesystem::remove(out);
    const auto sl = gr1x("export " + spec + " --to slugsin -o " + out);
    ASSERT_EQ(sl.exit_code, 0) << sl.output;
    EXPECT_EQ(sl.output, "");
    const std::string text = test::read_text(out);
    EXPECT_EQ(text.rfind("# Run slugs with --sysInitRoboticsSemantics", 0), 0U) << text;
    EXPECT_NE(text.find("[OUTPUT]\nhorn\n# region: 0 = dock, 1 = hall_west, 2 = door, 3 = hall_east, 4 = lab\n"
                        "region@0.0.4\nregion@1\nregion@2\n"),
              std::string::npos)
        << text;
    EXPECT_NE(text.find("[SYS_INIT]\n"), std::string::npos);
    EXPECT_EQ(gr1x("check -q " + out).exit_code, 20);
    const auto back = test::run_command(test::gr1x_binary() + " parse " + out, false);
    EXPECT_NE(back.output.find("format: slugsin, initial semantics: all\n"), std::string::npos) << back.output;

    // slugs input keeps slugs' default semantics: no note.
    const std::string slugs = temp("gr1x_cli_export.structuredslugs");
    std::ofstream(slugs) << "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\nb' -> a\n";
    const auto plain = test::run_command(test::gr1x_binary() + " export " + slugs + " --to slugsin", false);
    ASSERT_EQ(plain.exit_code, 0) << plain.output;
    EXPECT_EQ(plain.output.find("sysInitRoboticsSemantics"), std::string::npos) << plain.output;
    EXPECT_NE(plain.output.find("[SYS_TRANS]\n| ! b' a\n"), std::string::npos) << plain.output;

    EXPECT_EQ(gr1x("export " + spec + " --to smv").exit_code, 1);
    EXPECT_EQ(gr1x("export " + spec).exit_code, 1);  // --to is required
}

TEST(Cli, ParseAndExportRejectBadInputWithExit2) {
    const std::string bad = test::source_path("tests/data/ltlmop/malformed/unknown_proposition.spec");
    for (const std::string args : {"parse ", "parse --json ", "export --to slugsin "}) {
        const auto r = gr1x(args + bad);
        EXPECT_EQ(r.exit_code, 2) << args << r.output;
        EXPECT_NE(r.output.find(bad + ":2:7: error: unknown proposition 'porhc'"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("did you mean 'porch'?"), std::string::npos) << r.output;
    }
    const std::string empty = test::source_path("tests/data/slugs/malformed/empty.structuredslugs");
    EXPECT_EQ(gr1x("parse " + empty).exit_code, 2);
}

// The JSON of --minimize-method quickxplain and --all-cores agrees with itself: the
// minimal core is one of the enumerated cores, and no enumerated core contains another.
TEST(Cli, ExplainAllCoresJson) {
    const auto r = test::run_command(test::gr1x_binary() +
                                         " explain -q --json --minimize --minimize-method quickxplain"
                                         " --all-cores 4 " +
                                         example("hallway_livelock.spec"),
                                     false);
    ASSERT_EQ(r.exit_code, 20) << r.output;
    const auto j = nlohmann::json::parse(r.output);
    EXPECT_EQ(j["minimal_core"]["method"], "quickxplain");
    auto lines = [](const nlohmann::json& sentences) {
        std::set<int> out;
        for (const auto& s : sentences) out.insert(s["line"].get<int>());
        return out;
    };
    const auto& all = j["all_cores"];
    EXPECT_TRUE(all["complete"].get<bool>());
    ASSERT_GE(all["cores"].size(), 1U);
    std::vector<std::set<int>> cores;
    for (const auto& c : all["cores"]) cores.push_back(lines(c["sentences"]));
    EXPECT_NE(std::find(cores.begin(), cores.end(), lines(j["minimal_core"]["sentences"])), cores.end());
    for (size_t a = 0; a < cores.size(); ++a) {
        for (size_t b = 0; b < cores.size(); ++b) {
            if (a != b) {
                EXPECT_FALSE(std::includes(cores[a].begin(), cores[a].end(), cores[b].begin(), cores[b].end()));
            }
        }
    }
    EXPECT_EQ(gr1x("explain -q --minimize-method bogus " + example("hallway_livelock.spec")).exit_code, 1);
}

TEST(Cli, VerdictExitCodes) {
    EXPECT_EQ(gr1x("check -q " + example("hallway_livelock.spec")).exit_code, 20);
    EXPECT_EQ(gr1x("check -q " + example("hallway_deadlock.spec")).exit_code, 20);
    EXPECT_EQ(gr1x("explain -q " + example("hallway_livelock.spec")).exit_code, 20);
}

// Every command prints the warnings made while reading, as parse does: on stderr, once each;
// check --json and explain --json also carry them. The spec is in LTLMoP's raw LTL.
TEST(Cli, ReadingWarningsArePrintedByEveryCommand) {
    const std::string spec = test::source_path("tests/data/ltlmop/ltl_patrol.spec");
    const std::string warning = spec + ":16:1: warning: sensor 'person' is never used\n";
    const std::string strategy = temp("gr1x_cli_warnings.json");
    for (const std::string& cmd :
         std::vector<std::string>{"parse ", "parse --json ", "check -q ", "check -q --json ", "explain -q ",
                                  "explain -q --json ", "synth -q -o " + strategy + " "}) {
        const auto err = test::run_command(test::gr1x_binary() + " " + cmd + spec + " 2>&1 >/dev/null", false);
        size_t times = 0;
        for (size_t at = err.output.find(warning); at != std::string::npos; at = err.output.find(warning, at + 1))
            ++times;
        EXPECT_EQ(times, 1U) << cmd << err.output;
        const auto out = test::run_command(test::gr1x_binary() + " " + cmd + spec + " 2>/dev/null", false);
        EXPECT_EQ(out.exit_code, cmd.starts_with("parse") ? 0 : 10) << cmd << out.output;
        if (cmd.find("--json") == std::string::npos) continue;
        const auto j = nlohmann::json::parse(out.output);
        EXPECT_EQ(j["warnings"], nlohmann::json::array({warning.substr(0, warning.size() - 1)})) << cmd;
    }
}

// check --stop-at-deadlock: the robot must count y round 0..3 and the environment may not
// set a twice in a row at y = 3 without leaving it no reply, so the environment forces a
// deadlock (a at y = 2 and again at y = 3). The build stops after the cycle of y is
// expanded (the cooperative question is then settled) and before the state (y = 0, a),
// with the verdict, kind and summary of the whole game.
TEST(Cli, StopAtDeadlockKeepsTheVerdictAndSaysHowFarItBuilt) {
    const std::string spec = temp("gr1x_cli_stop.structuredslugs");
    std::ofstream(spec) << "[INPUT]\na\n[OUTPUT]\ny:0...3\n[ENV_INIT]\n!a\n[SYS_INIT]\ny = 0\n[SYS_TRANS]\n"
                           "y' = y + 1 | (y = 3 & y' = 0)\n!(a & a' & y = 3)\n";
    const auto whole = gr1x("check -q --json " + spec);
    const auto early = gr1x("check -q --json --stop-at-deadlock " + spec);
    ASSERT_EQ(whole.exit_code, 20) << whole.output;
    ASSERT_EQ(early.exit_code, 20) << early.output;
    const auto w = nlohmann::json::parse(whole.output);
    const auto e = nlohmann::json::parse(early.output);
    EXPECT_EQ(e["kind"], "deadlock");
    for (const char* key : {"verdict", "kind", "unsatisfiable", "summary"}) EXPECT_EQ(e[key], w[key]) << key;
    EXPECT_EQ(w["stats"]["expanded_states"], 8);
    EXPECT_EQ(w["stats"]["states"], 8);
    EXPECT_EQ(e["stats"]["expanded_states"], 7) << early.output;
    const auto text =
        test::run_command(test::gr1x_binary() + " check --stats --stop-at-deadlock " + spec + " 2>&1", false);
    EXPECT_NE(text.output.find("(stopped at a forced deadlock after expanding 7 states)"), std::string::npos)
        << text.output;
}

// A robot that may step y up by one from 0 to `top`, with the goal y = `goal`, written to
// the temporary file `name`; returns its path.
std::string walk_spec(const std::string& name, int top, int goal) {
    const std::string path = temp(name);
    std::ofstream(path) << "[INPUT]\na\n[OUTPUT]\ny:0..." << top << "\n[SYS_INIT]\ny = 0\n[SYS_TRANS]\n"
                        << "y' = y | y' = y + 1\n[SYS_LIVENESS]\ny = " << goal << "\n";
    return path;
}

// A part of the game decides: the robot counts y up from 0 at will (100 states), and its
// goal y = 0 is won by staying. Growing from 1 state, or stopping at 50, the part built
// decides with the whole game's verdict; whether the robot could win vacuously stays
// unknown (it can walk to where the part ends). With the goal y = 99 no part without
// y = 99 decides, and --max-states stops.
TEST(Cli, APartOfTheGameDecidesOrTheLimitSaysItDoesNot) {
    const std::string stay = walk_spec("gr1x_cli_part_stay.structuredslugs", 99, 0);
    const auto whole = gr1x("check -q --json " + stay);
    ASSERT_EQ(whole.exit_code, 10) << whole.output;
    const auto w = nlohmann::json::parse(whole.output);
    EXPECT_EQ(w["stats"]["states"], 100);  // a is read by nothing: left out of the state
    EXPECT_EQ(w["stats"]["decided_on_part"], false);
    for (const std::string how : {"--grow-from 1", "--max-states 50"}) {
        const auto part = gr1x("check -q --json " + how + " " + stay);
        ASSERT_EQ(part.exit_code, 10) << how << part.output;
        const auto p = nlohmann::json::parse(part.output);
        EXPECT_EQ(p["stats"]["decided_on_part"], true) << how;
        EXPECT_LT(p["stats"]["expanded_states"], p["stats"]["states"]) << how;
        EXPECT_LE(p["stats"]["states"], 60) << how;
        EXPECT_EQ(p["verdict"], w["verdict"]) << how;
        // The robot could walk to where the part ends, where the environment is stuck.
        EXPECT_TRUE(p["vacuous"].is_null()) << how;
        EXPECT_NE(p["summary"].get<std::string>().find("decided on a part of the game"), std::string::npos);
    }
    EXPECT_GT(nlohmann::json::parse(gr1x("check -q --json --grow-from 1 " + stay).output)["stats"]["arena_builds"], 1);
    const std::string reach = walk_spec("gr1x_cli_part_reach.structuredslugs", 99, 99);
    EXPECT_EQ(gr1x("check -q --grow-from 1 " + reach).exit_code, 10);
    const auto stopped = gr1x("check -q --max-states 50 " + reach);
    EXPECT_EQ(stopped.exit_code, 3) << stopped.output;
    EXPECT_NE(stopped.output.find("the part built does not decide the game"), std::string::npos) << stopped.output;
    const auto bad = gr1x("check -q --grow-from 1e3 " + stay);  // a usage error, as for --max-states
    EXPECT_EQ(bad.exit_code, 1) << bad.output;
    EXPECT_NE(bad.output.find("expected a whole number (0 to 2^64 - 1), got '1e3'"), std::string::npos) << bad.output;
}

// Where the build would pass 45 % of --max-memory, the part built is decided as at
// --max-states; when it decides nothing, the build goes on to the limit, whose message says
// where it stopped.
TEST(Cli, APartOfTheGameWithinTheMemoryLimitDecidesOrTheLimitSaysWhere) {
    const std::string stay = walk_spec("gr1x_cli_memory_stay.structuredslugs", 999999, 0);
    const auto whole = gr1x("check -q --json " + stay);
    ASSERT_EQ(whole.exit_code, 10) << whole.output;
    EXPECT_EQ(nlohmann::json::parse(whole.output)["stats"]["states"], 1000000);
    const auto part = gr1x("check -q --json --max-memory 16M " + stay);
    ASSERT_EQ(part.exit_code, 10) << part.output;
    const auto p = nlohmann::json::parse(part.output);
    EXPECT_EQ(p["stats"]["decided_on_part"], true);
    EXPECT_EQ(p["stats"]["arena_builds"], 1);
    EXPECT_LT(p["stats"]["states"], 1000000);
    EXPECT_LT(p["stats"]["expanded_states"], p["stats"]["states"]);
    const std::string reach = walk_spec("gr1x_cli_memory_reach.structuredslugs", 999999, 999999);
    EXPECT_EQ(gr1x("check -q " + reach).exit_code, 10);
    const auto stopped = gr1x("check -q --max-memory 16M " + reach);
    EXPECT_EQ(stopped.exit_code, 3) << stopped.output;
    EXPECT_NE(stopped.output.find("beyond --max-memory 16 MiB"), std::string::npos) << stopped.output;
}

// check --one-reply-first: the robot's win keeping one reply per move is the answer;
// where it loses there, the usual solve follows and gives the verdict.
TEST(Cli, OneReplyFirstDecidesWhereTheFirstReplyWinsAndOtherwiseSolves) {
    const std::string text = "[INPUT]\na\n[OUTPUT]\ny:0...99\n[SYS_INIT]\ny = 0\n[SYS_TRANS]\n";
    const std::string free = temp("gr1x_cli_one_reply_free.structuredslugs");
    std::ofstream(free) << text << "[SYS_LIVENESS]\ny = 0\n";
    const auto won = gr1x("check -q --json --one-reply-first " + free);
    ASSERT_EQ(won.exit_code, 10) << won.output;
    const auto w = nlohmann::json::parse(won.output);
    EXPECT_EQ(w["stats"]["decided_with_one_reply"], true);
    EXPECT_EQ(w["stats"]["edges"], 1);  // y' = 0, the first of 100 replies
    EXPECT_TRUE(w["vacuous"].is_null());
    const auto usual = gr1x("check -q --json --one-reply-first --no-one-reply-first " + free);
    ASSERT_EQ(usual.exit_code, 10) << usual.output;
    EXPECT_EQ(nlohmann::json::parse(usual.output)["stats"]["decided_with_one_reply"], false);
    const auto stats = gr1x("check -q --stats --one-reply-first " + free);
    EXPECT_NE(stats.output.find("decided where the robot keeps one reply per move"), std::string::npos) << stats.output;
    const std::string walk = walk_spec("gr1x_cli_one_reply_walk.structuredslugs", 99, 99);  // the first reply stays
    const auto solved = gr1x("check -q --json --one-reply-first " + walk);
    ASSERT_EQ(solved.exit_code, 10) << solved.output;
    const auto s = nlohmann::json::parse(solved.output);
    EXPECT_EQ(s["stats"]["decided_with_one_reply"], false);
    EXPECT_EQ(s["stats"]["arena_builds"], 2);
    EXPECT_EQ(s["stats"]["states"], 100);
    EXPECT_EQ(s["vacuous"], false);
}

TEST(Cli, BadInputNamesFileAndLineWithExitCode2) {
    const std::string bad = temp("gr1x_cli_bad.structuredslugs");
    std::ofstream(bad) << "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\nb' -> nope\n";
    const auto r = gr1x("check " + bad);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find(bad + ":6"), std::string::npos) << r.output;
    for (const std::string missing :
         {"/nonexistent/file.spec", "/nonexistent/file.structuredslugs", "/nonexistent/file.slugsin"}) {
        const auto m = gr1x("check " + missing);
        EXPECT_EQ(m.exit_code, 2) << missing;
        EXPECT_NE(m.output.find(missing + ": error: cannot read '" + missing + "': no such file"), std::string::npos)
            << m.output;
    }
    const std::string dir = temp("gr1x_cli_dir.structuredslugs");
    std::filesystem::create_directories(dir);
    const auto d = gr1x("parse " + dir);
    EXPECT_EQ(d.exit_code, 2);
    EXPECT_NE(d.output.find("it is a directory"), std::string::npos) << d.output;
}

TEST(Cli, ADeviceAsMainInputIsRefusedNotReadForever) {
    for (const std::string ext : {".spec", ".structuredslugs", ".slugsin"}) {
        const std::string link = temp("gr1x_cli_zero" + ext);
        std::filesystem::remove(link);
        std::filesystem::create_symlink("/dev/zero", link);
        const auto r = gr1x("check " + link);
        EXPECT_EQ(r.exit_code, 2) << ext;
        EXPECT_NE(r.output.find("it is not a regular file"), std::string::npos) << r.output;
    }
}

// A slugsin name in another encoding (Latin-1 'a\xe9'), the same spec's exports and outputs.
TEST(Cli, NamesThatAreNotUtf8StillGiveJson) {
    const std::string spec = temp("gr1x_cli_latin1.slugsin");
    std::ofstream(spec) << "[INPUT]\nx\n[OUTPUT]\na\xe9\n[SYS_TRANS]\n| ! x' a\xe9'\n[SYS_LIVENESS]\na\xe9\n";
    const std::string ctrl = temp("gr1x_cli_latin1_ctrl.json");
    for (const std::string& cmd :
         std::vector<std::string>{"parse --json ", "check --json -q ", "synth -q -o " + ctrl + " "}) {
        const auto r = test::run_command(test::gr1x_binary() + " " + cmd + spec, false);
        EXPECT_TRUE(r.exit_code == 0 || r.exit_code == 10) << cmd << r.output;
        const std::string text = cmd.rfind("synth", 0) == 0 ? test::read_text(ctrl) : r.output;
        EXPECT_TRUE(nlohmann::json::accept(text)) << cmd;
        if (cmd.rfind("check", 0) != 0) {                                             // check --json names no variable
            EXPECT_NE(text.find("a\xef\xbf\xbd"), std::string::npos) << cmd << text;  // U+FFFD
        }
    }
    for (const std::string to : {"structuredslugs", "slugsin"}) {
        const auto r = gr1x("export " + spec + " --to " + to);
        EXPECT_EQ(r.exit_code, 0) << r.output;
    }
}

// A strategy file that is not JSON, or a gr1x document with a field of the wrong type, is an
// input error at its position, never the JSON library's text nor an internal error.
TEST(Cli, BadStrategyFilesAreInputErrorsWithPositions) {
    const std::string spec = example("hallway_patrol.spec");
    const std::string ctrl = temp("gr1x_cli_patrol_ctrl.json");
    ASSERT_EQ(gr1x("synth -q " + spec + " -o " + ctrl).exit_code, 10);
    const std::string bad = temp("gr1x_cli_bad_ctrl.json");
    std::ofstream(bad) << "{\n  \"schema\": \"gr1x-strategy/1\",\n  \"nodes\": [1, tru]\n}\n";
    const auto syntax = gr1x("verify " + spec + " --strategy " + bad);
    EXPECT_EQ(syntax.exit_code, 2);
    EXPECT_NE(syntax.output.find(bad + ":3:19: error: the strategy file is not valid JSON: invalid literal"),
              std::string::npos)
        << syntax.output;
    EXPECT_EQ(syntax.output.find("json.exception"), std::string::npos) << syntax.output;
    auto doc = nlohmann::json::parse(test::read_text(ctrl));
    doc["nodes"][0]["goal"] = "first";
    std::ofstream(bad) << doc.dump();
    const auto typed = gr1x("verify " + spec + " --strategy " + bad);
    EXPECT_EQ(typed.exit_code, 2) << typed.output;
    EXPECT_NE(typed.output.find("'goal' must be a whole number"), std::string::npos) << typed.output;
}

// A 1 MB token is quoted in a few hundred bytes, not echoed whole.
TEST(Cli, AHugeTokenIsNotEchoedWhole) {
    const std::string spec = temp("gr1x_cli_huge_token.structuredslugs");
    std::ofstream(spec) << "[INPUT]\nx\n[OUTPUT]\ny\n[SYS_TRANS]\ny' -> " << std::string(1 << 20, 'q') << "\n";
    const auto r = gr1x("check " + spec);
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_LT(r.output.size(), 2000u) << r.output.substr(0, 2000);
}

// An LTLMoP sensor named X, an action F and a custom W (names the LTLMoP reader accepts,
// operators in structuredslugs) are exported renamed (export exited 4 on them), and the
// exports read back give the patrol's verdict (realizable, argued in the example's comment).
TEST(Cli, LtlmopNamesThatAreTemporalOperatorsAreExportedRenamed) {
    const std::filesystem::path dir = temp("gr1x_cli_xfw");
    std::filesystem::create_directories(dir);
    std::filesystem::copy_file(example("hallway.regions"), dir / "hallway.regions",
                               std::filesystem::copy_options::overwrite_existing);
    std::string text = test::read_text(example("hallway_patrol.spec"));
    for (const auto& [from, to] : {std::pair{"crowd", "X"}, {"horn", "F"}, {"parcel", "W"}})
        text = std::regex_replace(text, std::regex(std::string("\\b") + from + "\\b"), to);
    const std::string spec = (dir / "xfw.spec").string();
    std::ofstream(spec) << text;
    ASSERT_EQ(gr1x("check -q " + spec).exit_code, 10);
    for (const std::string to : {"structuredslugs", "slugsin"}) {
        const std::string out = (dir / ("xfw." + to)).string();
        const auto r = gr1x("export " + spec + " --to " + to + " -o " + out);
        ASSERT_EQ(r.exit_code, 0) << r.output;
        EXPECT_EQ(gr1x("check -q " + out).exit_code, 10) << to;
    }
    EXPECT_NE(test::read_text((dir / "xfw.structuredslugs").string()).find("# renamed: 'X' is written as"),
              std::string::npos);
}

// An output the program cannot write is the user's mistake (exit 2) with the path and the
// reason, not an internal error (exit 4): /dev/null is no folder, so nothing goes inside it.
TEST(Cli, AnUnwritableOutputIsAnInputErrorWithThePathAndTheReason) {
    const std::string livelock = example("hallway_livelock.spec");
    const std::string patrol = example("hallway_patrol.spec");
    for (const std::string& args :
         {"explain -q " + livelock + " --dump-cnf /dev/null/cnf", "explain -q " + livelock + " --html /dev/null/r.html",
          "synth -q " + patrol + " -o /dev/null/c.json", "counterstrategy -q " + livelock + " -o /dev/null/cs.aut",
          "export " + livelock + " --to slugsin -o /dev/null/x.slugsin"}) {
        const auto r = gr1x(args);
        EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.output;
        EXPECT_NE(r.output.find("/dev/null/"), std::string::npos) << r.output;
        EXPECT_NE(r.output.find("Not a directory"), std::string::npos) << r.output;
        EXPECT_EQ(r.output.find("internal error"), std::string::npos) << r.output;
    }
}

TEST(Cli, ResourceLimitExitCode3) {
    const auto r = gr1x("check -q --max-states 2 " + example("hallway_livelock.spec"));
    EXPECT_EQ(r.exit_code, 3);
    EXPECT_NE(r.output.find("max-states"), std::string::npos) << r.output;
}

TEST(Cli, CounterstrategyPassesTheChecker) {
    const std::string out = temp("gr1x_cli_cs.json");
    EXPECT_EQ(gr1x("counterstrategy -q " + example("hallway_livelock.spec") + " -o " + out).exit_code, 20);
    const auto v = gr1x("verify " + example("hallway_livelock.spec") + " --counterstrategy " + out);
    EXPECT_EQ(v.exit_code, 0) << v.output;
}

TEST(Cli, StrategyPassesTheCheckerAndTamperingIsCaught) {
    GR1X_REQUIRE_SHARED();
    const std::string spec = test::shared_path("examples/ltlmop/firefighting/firefighting.spec");
    const std::string out = temp("gr1x_cli_strategy.json");
    EXPECT_EQ(gr1x("synth -q " + spec + " -o " + out).exit_code, 10);
    EXPECT_EQ(gr1x("verify " + spec + " --strategy " + out).exit_code, 0);
    // Drop every successor of node 0: the checker must reject it.
    std::string text = test::read_text(out);
    const std::regex first_successors(R"("successors":\s*\[[^\]]*\])");
    text = std::regex_replace(text, first_successors, R"("successors": [])", std::regex_constants::format_first_only);
    std::ofstream(out) << text;
    const auto v = gr1x("verify " + spec + " --strategy " + out);
    EXPECT_EQ(v.exit_code, 5) << v.output;
}

TEST(Cli, AutOutputHasLtlmopsShape) {
    GR1X_REQUIRE_SHARED();
    const std::string spec = test::shared_path("examples/ltlmop/firefighting/firefighting.spec");
    const std::string out = temp("gr1x_cli.aut");
    EXPECT_EQ(gr1x("synth -q " + spec + " -o " + out).exit_code, 10);
    const std::string text = test::read_text(out);
    ASSERT_EQ(text.rfind("\n\n", 0), 0U) << "two blank lines first";
    const std::regex state(R"(State \d+ with rank [\d(),-]+ -> <(\w+:\d)(, \w+:\d)*>)");
    const std::regex succ(R"(\tWith (successors : \d+(, \d+)*|no successors\.))");
    std::istringstream lines(text.substr(2));
    std::string a, b;
    int states = 0;
    while (std::getline(lines, a) && !a.empty()) {
        ASSERT_TRUE(std::getline(lines, b));
        EXPECT_TRUE(std::regex_match(a, state)) << a;
        EXPECT_TRUE(std::regex_match(b, succ)) << b;
        ++states;
    }
    EXPECT_GT(states, 0);
    EXPECT_NE(text.find("bit0:"), std::string::npos);
}

}  // namespace
}  // namespace gr1x
