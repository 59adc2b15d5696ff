// explain (text, --json, --html), play and synth on Spectra input speak the user's asm/gar
// names and lines: the core is checked by the brute-force reference solver (the core alone is
// unrealizable, each part of it needed), lines against the file's own text, the controller by
// `gr1x verify`.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "spec/load.h"
#include "tests/support/paths.h"
#include "tests/support/reference_solver.h"

namespace gr1x {
namespace {

const std::string kDeadlock = "tests/data/spectra/door_deadlock.spectra";
const std::string kBasic = "tests/data/spectra/basic.spectra";

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string gr1x(const std::string& args) { return test::gr1x_binary() + " " + args; }

std::string temp_path(const std::string& name) {
    return (std::filesystem::temp_directory_path() / ("gr1x_spectra_" + std::to_string(getpid()) + "_" + name))
        .string();
}

// The line (from 1) of the file whose text starts with `prefix`; 0 when none does.
uint32_t line_of(const std::string& path, const std::string& prefix) {
    std::istringstream in(test::read_text(path));
    std::string line;
    for (uint32_t n = 1; std::getline(in, line); ++n)
        if (line.rfind(prefix, 0) == 0) return n;
    return 0;
}

// Is the spec realizable (reference solver) with only the named user guarantees?
bool realizable_with(const std::string& path, const std::set<std::string>& names) {
    Gr1Spec spec = load_spec(path);
    for (const Part p : {Part::SysInit, Part::SysTrans, Part::SysGoals}) {
        auto& part = spec.part(p);
        std::erase_if(part, [&](const Conjunct& c) {
            return c.provenance.origin == Origin::User && names.count(c.provenance.name) == 0;
        });
    }
    return test::reference_solve(spec).realizable(InitSemantics::EnvAllSysExists);
}

TEST(SpectraReports, MinimalCoreIsNamedByGarAndCheckedByTheReference) {
    const std::string f = test::source_path(kDeadlock);
    const auto r = test::run_command(gr1x("explain --json --minimize " + quoted(f)), false);
    ASSERT_EQ(r.exit_code, 20) << r.output;
    const auto j = nlohmann::json::parse(r.output);
    EXPECT_TRUE(j["core"]["verified"].get<bool>());
    EXPECT_TRUE(j["core"]["minimal"].get<bool>());  // and so it is, by the reference solver below
    EXPECT_TRUE(j["minimal_core"]["minimal"].get<bool>());
    EXPECT_EQ(j["minimal_core"]["undecided"].get<uint32_t>(), 0u);
    std::set<std::string> names;
    for (const auto& s : j["minimal_core"]["sentences"]) {
        const std::string name = s["name"].get<std::string>();
        names.insert(name);
        EXPECT_EQ(s["line"].get<uint32_t>(), line_of(f, "gar " + name + ":")) << name;
    }
    EXPECT_EQ(names, (std::set<std::string>{"stopNearPerson", "moveOnAlarm"}));
    EXPECT_FALSE(realizable_with(f, names));
    for (const std::string& n : names) {
        std::set<std::string> fewer = names;
        fewer.erase(n);
        EXPECT_TRUE(realizable_with(f, fewer)) << "without " << n;
    }
}

// `explain --json --fixes 0` of an unrealizable file; throws (failing the test) when the
// exit code is not 20.
nlohmann::json unrealizable_explanation(const std::string& f) {
    const auto r = test::run_command(gr1x("explain --json --fixes 0 " + quoted(f)), false);
    if (r.exit_code != 20) throw std::runtime_error("exit " + std::to_string(r.exit_code) + ": " + r.output);
    return nlohmann::json::parse(r.output);
}

// A monitor that cannot follow the environment: the verified core names no gar (the
// reference solver agrees: without every user guarantee the spec stays unrealizable, and
// without the monitor's clauses it is realizable), and the note and the witness name the
// monitor.
TEST(SpectraReports, AnEmptyCoreNamesTheMonitorThatCannotFollow) {
    const std::string f = test::source_path("tests/data/spectra/monitor_conflict.spectra");
    const auto j = unrealizable_explanation(f);
    EXPECT_TRUE(j["core"]["verified"].get<bool>());
    EXPECT_TRUE(j["core"]["sentences"].empty()) << j["core"]["sentences"].dump();
    const std::string notes = j["core"]["notes"].dump();
    EXPECT_NE(notes.find("no guarantee you wrote is needed: the assumptions with the constraints of monitor m"),
              std::string::npos)
        << notes;
    const std::string witness = j["core"]["witness"].dump();
    EXPECT_NE(witness.find("no move satisfies the constraints of monitor m."), std::string::npos) << witness;
    EXPECT_FALSE(realizable_with(f, {}));
    Gr1Spec without_monitor = load_spec(f);
    std::erase_if(without_monitor.part(Part::SysTrans),
                  [](const Conjunct& c) { return c.provenance.via == "monitor m"; });
    EXPECT_TRUE(test::reference_solve(without_monitor).realizable(InitSemantics::EnvAllSysExists));
}

// The names of a core's sentences (explain --json), all named gars.
std::set<std::string> core_names(const nlohmann::json& core) {
    std::set<std::string> names;
    for (const auto& s : core["sentences"]) {  // "gar name: ..."
        const std::string text = s["text"].get<std::string>();
        names.insert(text.substr(4, text.find(':') - 4));
    }
    return names;
}

// A deadlock that the monitor's clauses alone forbid: the empty set is checked first and
// is the core when the reference finds it unrealizable; when it is not (the second spec),
// deletion finds the minimal core as before.
TEST(SpectraReports, AMonitorsDeadlockTriesTheEmptyCoreFirst) {
    const std::string alone = test::source_path("tests/data/spectra/monitor_or_guarantees.spectra");
    const auto j = unrealizable_explanation(alone);
    EXPECT_TRUE(j["core"]["verified"].get<bool>());
    EXPECT_TRUE(j["core"]["minimal"].get<bool>());
    EXPECT_TRUE(j["core"]["sentences"].empty()) << j["core"]["sentences"].dump();
    EXPECT_NE(j["core"]["notes"].dump().find("forbidden by generated constraints alone"), std::string::npos)
        << j["core"]["notes"].dump();
    EXPECT_FALSE(realizable_with(alone, {}));
    const std::string both = test::source_path("tests/data/spectra/monitor_and_guarantees.spectra");
    const auto j2 = unrealizable_explanation(both);
    const std::set<std::string> names = core_names(j2["core"]);
    EXPECT_TRUE(j2["core"]["minimal"].get<bool>());
    EXPECT_FALSE(names.empty());
    EXPECT_TRUE(realizable_with(both, {}));
    EXPECT_FALSE(realizable_with(both, names));
    for (const std::string& n : names) {
        std::set<std::string> fewer = names;
        fewer.erase(n);
        EXPECT_TRUE(realizable_with(both, fewer)) << "without " << n;
    }
}

TEST(SpectraReports, HtmlMarksTheCoreLinesOfTheSpectraFile) {
    const std::string f = test::source_path(kDeadlock);
    const std::string html = temp_path("deadlock.html");
    const auto r = test::run_command(gr1x("explain -q " + quoted(f) + " --html " + quoted(html)));
    ASSERT_EQ(r.exit_code, 20) << r.output;
    const std::string text = test::read_text(html);
    const auto core_line = [&](const std::string& name) {
        return "class=\"line core\" data-line=\"" + std::to_string(line_of(f, "gar " + name + ":")) + "\"";
    };
    EXPECT_NE(text.find(core_line("stopNearPerson")), std::string::npos);
    EXPECT_NE(text.find(core_line("moveOnAlarm")), std::string::npos);
    EXPECT_EQ(text.find(core_line("keepCalm")), std::string::npos);
    EXPECT_NE(text.find("gar stopNearPerson: G next(person) -&gt; next(motor = STOP);"), std::string::npos);
    std::filesystem::remove(html);
}

TEST(SpectraReports, PlayEndsNamingTheCollidingGarsWithFileAndLine) {
    const std::string f = test::source_path(kDeadlock);
    const std::string script = temp_path("deadlock.moves");
    std::ofstream(script) << "motor=STOP\n";
    const auto r = test::run_command(gr1x("play -q " + quoted(f) + " --script " + quoted(script)));
    EXPECT_EQ(r.exit_code, 20) << r.output;
    EXPECT_NE(r.output.find("game over (deadlock)"), std::string::npos) << r.output;
    for (const std::string name : {"stopNearPerson", "moveOnAlarm"}) {
        const std::string at = f + ":" + std::to_string(line_of(f, "gar " + name + ":")) + ": gar " + name + ":";
        EXPECT_NE(r.output.find(at), std::string::npos) << at << "\n" << r.output;
    }
    std::filesystem::remove(script);
}

TEST(SpectraReports, PlayAsTheEnvironmentNamesTheRobotsGoal) {
    const std::string f = test::source_path(kBasic);
    const std::string script = temp_path("basic.moves");
    std::ofstream(script) << "request=1\nrequest=0\n";
    const auto r = test::run_command(
        gr1x("play -q --role environment --max-turns 4 " + quoted(f) + " --script " + quoted(script)));
    EXPECT_EQ(r.exit_code, 10) << r.output;
    const std::string goal = "'gar GF grant;' (line " + std::to_string(line_of(f, "gar GF grant;")) + ")";
    EXPECT_NE(r.output.find("goal reached: " + goal), std::string::npos) << r.output;
    std::filesystem::remove(script);
}

TEST(SpectraReports, SynthWritesAControllerThatVerifiesAndAReportInGarNames) {
    const std::string f = test::source_path(kBasic);
    const std::string json = temp_path("basic.json");
    const std::string html = temp_path("basic.html");
    const auto r = test::run_command(gr1x("synth -q " + quoted(f) + " -o " + quoted(json) + " --html " + quoted(html)));
    ASSERT_EQ(r.exit_code, 10) << r.output;
    const auto v = test::run_command(gr1x("verify " + quoted(f) + " --strategy " + quoted(json)));
    EXPECT_EQ(v.exit_code, 0) << v.output;
    const std::string text = test::read_text(html);
    EXPECT_NE(text.find("gar answer: G request -&gt; next(grant);"), std::string::npos);
    EXPECT_NE(text.find("grant"), std::string::npos);
    std::filesystem::remove(json);
    std::filesystem::remove(html);
}

}  // namespace
}  // namespace gr1x
