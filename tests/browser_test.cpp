// The HTML report in a real browser: headless Chromium (Debian's `chromium`) takes a
// screenshot of the report, and runs its self-test (the page opened with #selftest clicks
// "next" and writes what it saw into <pre id="selftest">); the result is compared with the
// trap gr1x's own API computes. Skipped, loudly, when chromium is not installed.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <set>

#include "explain/explanation.h"
#include "graph/preventing_cycles.h"
#include "spec/load.h"
#include "tests/support/paths.h"

namespace gr1x {
namespace {

namespace fs = std::filesystem;

bool have_chromium() { return test::run_command("command -v chromium >/dev/null").exit_code == 0; }

#define REQUIRE_CHROMIUM()                                                                                    \
    do {                                                                                                      \
        if (!have_chromium())                                                                                 \
            GTEST_SKIP() << "\n*** SKIPPED: `chromium` is not on PATH, so the HTML report was NOT tested in " \
                            "a browser (apt-get install chromium) ***\n";                                     \
    } while (0)

class Scratch {
public:
    explicit Scratch(const std::string& name)
        : dir_(fs::temp_directory_path() / ("gr1x_browser_" + name + "_" + std::to_string(::getpid()))) {
        fs::remove_all(dir_);
        fs::create_directories(dir_);
    }
    ~Scratch() { fs::remove_all(dir_); }
    Scratch(const Scratch&) = delete;
    Scratch& operator=(const Scratch&) = delete;
    [[nodiscard]] fs::path operator/(const std::string& f) const { return dir_ / f; }
    [[nodiscard]] const fs::path& dir() const { return dir_; }

private:
    fs::path dir_;
};

std::string shell_quote(const fs::path& p) { return "'" + p.string() + "'"; }

std::string chromium(const Scratch& s, const std::string& args) {
    return "timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-dev-shm-usage --user-data-dir=" +
           shell_quote(s / "profile") + " " + args;
}

std::string unescape(std::string s) {
    const std::pair<const char*, const char*> entities[] = {
        {"&quot;", "\""}, {"&lt;", "<"}, {"&gt;", ">"}, {"&#39;", "'"}, {"&amp;", "&"}};
    for (const auto& [from, to] : entities)
        for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + 1))
            s.replace(at, std::string(from).size(), to);
    return s;
}

// What the self-test wrote, parsed; null when the dump holds no result.
nlohmann::json selftest_of(const std::string& dom) {
    const size_t open = dom.find("<pre id=\"selftest\"");
    if (open == std::string::npos) return nullptr;
    const size_t start = dom.find('>', open) + 1;
    const size_t end = dom.find("</pre>", start);
    const std::string text = unescape(dom.substr(start, end - start));
    return text.empty() ? nlohmann::json(nullptr) : nlohmann::json::parse(text, nullptr, false);
}

// The number of keys of each "How to fix it" suggestion, read from the report's markup.
std::vector<size_t> fix_key_counts(const std::string& html) {
    std::vector<size_t> out;
    const std::string tag = "<li class=\"fix\" data-keys=\"";
    for (size_t at = html.find(tag); at != std::string::npos; at = html.find(tag, at + 1)) {
        const size_t start = at + tag.size();
        out.push_back(nlohmann::json::parse(unescape(html.substr(start, html.find('"', start) - start))).size());
    }
    return out;
}

struct Expected {
    size_t steps = 0;
    std::string first_region;
    std::string second_region;
    size_t regions = 0;
    size_t core_lines = 0;
};

// The trap's closed walk and the core, from gr1x's API.
Expected expected_for(const std::string& spec_path) {
    const Gr1Spec spec = load_spec(spec_path);
    ExplainOptions every;  // as `explain --html` asks
    every.every_variable = true;
    const Explanation e = explain(spec, every);
    Expected x;
    if (!e.explained || !e.goal || e.trap_nodes.empty()) return x;
    const Counterstrategy& cs = *e.result.counterstrategy;
    Cycle walk;
    for (const auto& c : preventing_cycles(cs, *e.goal).components)
        if (std::binary_search(c.nodes.begin(), c.nodes.end(), e.trap_nodes.front())) walk = c.walk;
    auto region = [&](uint32_t q) {
        return spec.workspace->pieces.at(static_cast<size_t>(cs.nodes[q].state[spec.workspace->location_var])).label;
    };
    x.steps = walk.size();
    if (walk.size() >= 2) x.first_region = region(walk[0]), x.second_region = region(walk[1]);
    x.regions = spec.workspace->pieces.size();
    std::set<uint32_t> lines;
    for (const uint32_t k : e.core.safety) {
        const Provenance& p = spec.part(Part::SysTrans)[k].provenance;
        if (p.origin == Origin::User) lines.insert(p.pos.line);
    }
    x.core_lines = lines.size();
    return x;
}

void check_in_browser(const std::string& spec_path, const std::string& name) {
    const Scratch s(name);
    const fs::path report = s / "report.html";
    const auto run = test::run_command(test::gr1x_binary() + " explain " + shell_quote(spec_path) + " --quiet --html " +
                                       shell_quote(report) + " >/dev/null");
    ASSERT_EQ(run.exit_code, 20) << run.output;
    ASSERT_TRUE(fs::exists(report));

    // The screenshot: a real PNG of some substance.
    const fs::path png = s / "out.png";
    const auto shot = test::run_command(
        "cd " + shell_quote(s.dir()) + " && " +
        chromium(s, "--screenshot=" + shell_quote(png) + " --window-size=1200,900 'file://" + report.string() + "'"));
    ASSERT_TRUE(fs::exists(png)) << shot.output;
    EXPECT_GT(fs::file_size(png), 10'000u);
    const std::string bytes = test::read_text(png.string());
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));

    // The self-test: the map, the highlighted lines and the buttons are there, and next works.
    const auto dump = test::run_command(
        chromium(s, "--virtual-time-budget=3000 --dump-dom 'file://" + report.string() + "#selftest' 2>/dev/null"),
        false);
    const nlohmann::json st = selftest_of(dump.output);
    ASSERT_TRUE(st.is_object()) << "no self-test result in the dumped DOM:\n" << dump.output.substr(0, 2000);
    const Expected x = expected_for(spec_path);
    ASSERT_GE(x.steps, 2u);
    EXPECT_TRUE(st["map"].get<bool>());
    EXPECT_EQ(st["regions"].get<size_t>(), x.regions);
    EXPECT_EQ(st["core_lines"].get<size_t>(), x.core_lines);
    EXPECT_GE(st["goal_lines"].get<size_t>(), 1u);
    EXPECT_EQ(st["buttons"].get<int>(), 3);
    EXPECT_EQ(st["steps"].get<size_t>(), x.steps);
    EXPECT_EQ(st["step_after"].get<int>(), 2);
    EXPECT_EQ(st["before"].get<std::string>(), x.first_region);
    EXPECT_EQ(st["after"].get<std::string>(), x.second_region);
    if (x.first_region != x.second_region) {
        EXPECT_NE(st["before"], st["after"]);
    }
    // "How to fix it": choosing a suggestion outlines on the map the places its data-keys name.
    const std::string html = test::read_text(report.string());
    const std::vector<size_t> keys = fix_key_counts(html);
    ASSERT_FALSE(keys.empty());
    EXPECT_EQ(st["fixes"].get<size_t>(), keys.size());
    EXPECT_EQ(st["restricted_first"].get<size_t>(), keys.front());
    EXPECT_EQ(st["restricted_last"].get<size_t>(), keys.back());
}

TEST(Browser, HallwayLivelockReportWorksInChromium) {
    REQUIRE_CHROMIUM();
    check_in_browser(test::source_path("examples/hallway/hallway_livelock.spec"), "hallway");
}

TEST(Browser, PaperFigure4ReportWorksInChromium) {
    REQUIRE_CHROMIUM();
    GR1X_REQUIRE_SHARED();
    check_in_browser(test::shared_path("examples/paper/fig4_livelock.spec"), "fig4");
}

}  // namespace
}  // namespace gr1x
