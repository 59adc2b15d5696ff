// The HTML report (explain/html_report.h) checked against gr1x's own results: the regions
// of the map against the .regions file, the highlighted lines against the Explanation's core,
// the steps against the counterstrategy's trap; and the MDS layout (graph/mds_layout.h).
#include "explain/html_report.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <numeric>
#include <regex>
#include <set>

#include "explain/explanation.h"
#include "explain/html_parts.h"
#include "explain/repair.h"
#include "explain/report.h"
#include "graph/mds_layout.h"
#include "graph/preventing_cycles.h"
#include "graph/strategy_graph.h"
#include "spec/load.h"
#include "tests/support/paths.h"

namespace gr1x {
namespace {

std::string hallway(const std::string& name) { return test::source_path("examples/hallway/" + name); }

struct Explained {
    Gr1Spec spec;
    Explanation e;
};

Explained explained(const std::string& path, bool coarse = false) {
    Explained x{load_spec(path), {}};
    ExplainOptions o;
    o.coarse = coarse;
    o.every_variable = true;  // as `explain --html` asks: the report draws every value
    x.e = explain(x.spec, o);
    return x;
}

// The name -> "#rrggbb" of every region of a .regions file but the boundary, read from its JSON.
std::map<std::string, std::string> region_colours(const std::string& regions_file) {
    const std::string text = test::read_text(regions_file);
    const size_t start = text.find('[', text.find("Regions:"));
    const size_t end = text.find("\n]", start);
    const nlohmann::json regions = nlohmann::json::parse(text.substr(start, end + 2 - start));
    std::map<std::string, std::string> out;
    for (const auto& r : regions) {
        if (r["name"] == "boundary") continue;
        char buf[8];
        std::snprintf(buf, sizeof buf, "#%02x%02x%02x", r["color"][0].get<int>(), r["color"][1].get<int>(),
                      r["color"][2].get<int>());
        out[r["name"].get<std::string>()] = buf;
    }
    return out;
}

std::vector<std::smatch> all_matches(const std::string& text, const std::regex& re) {
    std::vector<std::smatch> out;
    for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
        out.push_back(*it);
    return out;
}
// The matches point into `text`, so it must outlive them.
std::vector<std::smatch> all_matches(std::string&& text, const std::regex& re) = delete;

// The text between the element with id="id" and the end of its section.
std::string part_of(const std::string& html, const std::string& id) {
    const size_t start = html.find("id=\"" + id + "\"");
    if (start == std::string::npos) return "";
    const size_t end = html.find("</section>", start);
    return html.substr(start, end - start);
}

// Lines carrying class `cls` in the column `column`.
std::set<uint32_t> lines_with_class(const std::string& html, const std::string& column, const std::string& cls) {
    std::string col = part_of(html, column);
    if (const size_t next = col.find("class=\"speccol\"", 1); next != std::string::npos) col = col.substr(0, next);
    std::set<uint32_t> out;
    for (const auto& m : all_matches(col, std::regex("<div class=\"line ([a-z]+)\" data-line=\"([0-9]+)\"")))
        if (m[1] == cls) out.insert(static_cast<uint32_t>(std::stoul(m[2])));
    return out;
}

std::set<uint32_t> user_lines(const Gr1Spec& spec, Part part, const std::vector<uint32_t>& idx) {
    std::set<uint32_t> out;
    for (const uint32_t k : idx) {
        const Provenance& p = spec.part(part)[k].provenance;
        if (p.origin == Origin::User) out.insert(p.pos.line);
    }
    return out;
}

std::string region_name(const Gr1Spec& spec, const Valuation& state) {
    return spec.workspace->pieces.at(static_cast<size_t>(state.at(spec.workspace->location_var))).label;
}

// The closed walk of the trap component, computed here from the graph API.
Cycle expected_walk(const Explanation& e) {
    const Counterstrategy& cs = *e.result.counterstrategy;
    for (const auto& c : preventing_cycles(cs, *e.goal).components)
        if (std::binary_search(c.nodes.begin(), c.nodes.end(), e.trap_nodes.front())) return c.walk;
    return {};
}

struct StepTag {
    std::string key;
    std::string node;
    std::string sensors;
};

std::vector<StepTag> steps_in(const std::string& html) {
    std::vector<StepTag> out;
    const std::regex re(
        "<li class=\"step\" data-key=\"([^\"]*)\" data-node=\"([0-9]*)\"[^>]*>[\\s\\S]*?sensors: <span "
        "class=\"vals\">([^<]*)</span>");
    for (const auto& m : all_matches(html, re)) out.push_back({m[1], m[2], m[3]});
    return out;
}

TEST(HtmlReport, IsOneFileWithNothingExternal) {
    const Explained x = explained(hallway("hallway_livelock.spec"));
    const std::string html = html_report(x.spec, x.e);
    EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
    EXPECT_NE(html.find("</html>"), std::string::npos);
    for (const char* bad : {"http:", "https:", "src=", "<link", "@import", "<iframe", "<object"})
        EXPECT_EQ(html.find(bad), std::string::npos) << bad;
    for (const auto& m : all_matches(html, std::regex("url\\(([^)]*)\\)"))) EXPECT_EQ(m[1].str().front(), '#');
    EXPECT_NE(html.find("<svg id=\"map\""), std::string::npos);
    EXPECT_NE(html.find("<script>"), std::string::npos);
}

TEST(HtmlReport, OnePolygonPerRegionInTheFilesColours) {
    const Explained x = explained(hallway("hallway_livelock.spec"));
    const std::string html = html_report(x.spec, x.e);
    const auto colours = region_colours(hallway("hallway.regions"));
    ASSERT_EQ(colours.size(), x.spec.workspace->regions.size());
    std::map<std::string, std::vector<std::string>> drawn;
    for (const auto& m : all_matches(html, std::regex("<(polygon|path) class=\"region[^\"]*\" data-key=\"([^\"]*)\" "
                                                      "fill=\"(#[0-9a-f]{6})\"")))
        drawn[m[2]].push_back(m[3]);
    EXPECT_EQ(drawn.size(), colours.size());
    for (const auto& [name, colour] : colours) {
        ASSERT_EQ(drawn[name].size(), 1u) << name;
        EXPECT_EQ(drawn[name].front(), colour) << name;
        EXPECT_NE(html.find("<text class=\"rname\""), std::string::npos);
        EXPECT_NE(html.find(">" + name + "</text>"), std::string::npos) << name;
    }
}

TEST(HtmlReport, MapKeepsTheFilesOrientation) {
    // dock is the leftmost region of the corridor, lab the rightmost (y grows downward in both).
    const Explained x = explained(hallway("hallway_livelock.spec"));
    const std::string html = html_report(x.spec, x.e);
    std::map<std::string, double> cx;
    for (const auto& m :
         all_matches(html, std::regex("data-key=\"([a-z_]+)\" fill=\"#[0-9a-f]{6}\" data-cx=\"([-0-9.]+)\"")))
        cx[m[1]] = std::stod(m[2]);
    ASSERT_TRUE(cx.count("dock") && cx.count("lab") && cx.count("door"));
    EXPECT_LT(cx["dock"], cx["door"]);
    EXPECT_LT(cx["door"], cx["lab"]);
    for (const auto& [name, x0] : cx) EXPECT_TRUE(x0 >= 0 && x0 <= 800) << name;
}

TEST(HtmlReport, CoreLinesCarryTheCoreClass) {
    for (const char* file : {"hallway_livelock.spec", "hallway_deadlock.spec"}) {
        const Explained x = explained(hallway(file), true);
        ASSERT_TRUE(x.e.explained) << file;
        const std::string html = html_report(x.spec, x.e);
        const auto core = user_lines(x.spec, Part::SysTrans, x.e.core.safety);
        EXPECT_FALSE(core.empty()) << file;
        EXPECT_EQ(lines_with_class(html, "spec-core", "core"), core) << file;
        EXPECT_EQ(lines_with_class(html, "spec-core", "goal"), user_lines(x.spec, Part::SysGoals, x.e.core.goals))
            << file;
        // Every robot start sentence is context.
        std::vector<uint32_t> inits(x.spec.part(Part::SysInit).size());
        for (uint32_t k = 0; k < inits.size(); ++k) inits[k] = k;
        for (const uint32_t l : user_lines(x.spec, Part::SysInit, inits))
            EXPECT_TRUE(lines_with_class(html, "spec-core", "context").count(l)) << file << " line " << l;
        // --coarse: every user safety sentence of the robot.
        ASSERT_TRUE(x.e.coarse.has_value());
        EXPECT_EQ(lines_with_class(html, "spec-coarse", "core"),
                  user_lines(x.spec, Part::SysTrans, x.e.coarse->safety));
    }
}

TEST(HtmlReport, LivelockStepsFollowTheCounterstrategysTrap) {
    const Explained x = explained(hallway("hallway_livelock.spec"));
    ASSERT_TRUE(x.e.explained);
    ASSERT_FALSE(x.e.trap_nodes.empty());
    const Cycle walk = expected_walk(x.e);
    ASSERT_GE(walk.size(), 2u);
    const std::string html = html_report(x.spec, x.e);
    const auto steps = steps_in(html);
    ASSERT_EQ(steps.size(), walk.size());
    const Counterstrategy& cs = *x.e.result.counterstrategy;
    const uint32_t crowd = *x.spec.find_variable("crowd");
    for (size_t k = 0; k < walk.size(); ++k) {
        EXPECT_EQ(steps[k].node, std::to_string(walk[k])) << k;
        EXPECT_EQ(steps[k].key, region_name(x.spec, cs.nodes[walk[k]].state)) << k;
        EXPECT_EQ(steps[k].sensors, cs.nodes[walk[k]].state[crowd] ? "crowd" : "none on") << k;
    }
    const Trap t = trap_of(x.spec, x.e);
    EXPECT_EQ(t.kind, "livelock");
    EXPECT_NE(html.find("id=\"prev\""), std::string::npos);
    EXPECT_NE(html.find("id=\"next\""), std::string::npos);
    EXPECT_NE(html.find("id=\"play\""), std::string::npos);
    // The regions of the trap are marked on the map.
    for (const uint32_t q : walk) {
        const std::string name = region_name(x.spec, cs.nodes[q].state);
        EXPECT_TRUE(std::regex_search(html, std::regex("class=\"region trap[^\"]*\" data-key=\"" + name + "\"")))
            << name;
    }
}

TEST(HtmlReport, DeadlockStepShowsTheRegionTheInputAndTheCollidingSentences) {
    const Explained x = explained(hallway("hallway_deadlock.spec"));
    ASSERT_TRUE(x.e.explained);
    ASSERT_FALSE(x.e.deadlocks.empty());
    const std::string html = html_report(x.spec, x.e);
    const auto steps = steps_in(html);
    ASSERT_EQ(steps.size(), x.e.deadlocks.size());
    const std::string trap = part_of(html, "trap");
    for (size_t k = 0; k < steps.size(); ++k) {
        const DeadlockCase& d = x.e.deadlocks[k];
        EXPECT_EQ(steps[k].key, region_name(x.spec, d.state));
        for (const uint32_t c : d.safety) {
            const Provenance& p = x.spec.part(Part::SysTrans)[c].provenance;
            if (p.origin == Origin::User) {
                EXPECT_NE(trap.find("line " + std::to_string(p.pos.line) + ": "), std::string::npos) << p.sentence;
            }
        }
    }
    EXPECT_NE(trap.find("deadlock"), std::string::npos);
}

// More than eight deadlocks (24 by hand: pos 4..15, flag on or off, each closed): the
// verdict's witness is the text report's, summarised by what they share; the trap still
// shows every deadlock as a step.
TEST(HtmlReport, ManyDeadlocksAreSummarisedInTheWitness) {
    const Gr1Spec spec = parse_spec(
        "[INPUT]\na:0...3\nb\n\n[OUTPUT]\npos:0...15\nflag\n\n[SYS_INIT]\npos >= 4\n\n[SYS_TRANS]\n"
        "pos >= 4 & pos <= 9 & a' >= 2 -> flag'\npos >= 4 & pos <= 9 & a' >= 2 -> !flag'\n"
        "pos >= 10 & b' -> pos' = 0\npos >= 10 & b' -> pos' = 1\n",
        "deadlocks.structuredslugs");
    ExplainOptions every;  // as `explain --html` asks
    every.every_variable = true;
    const Explanation e = explain(spec, every);
    ASSERT_TRUE(e.explained);
    const std::string html = html_report(spec, e);
    const std::string verdict = part_of(html, "verdict");
    const std::string list = verdict.substr(verdict.find("<ul class=\"witness\">"));
    std::vector<std::string> items;
    for (const auto& m : all_matches(list, std::regex("<li>([^<]*)</li>"))) items.push_back(m[1].str());
    EXPECT_EQ(items, witness(spec, e));
    EXPECT_NE(list.find("In 12 deadlocks: when the robot is in one of 12 situations (pos in 4..9; flag on or off)"),
              std::string::npos)
        << list;
    EXPECT_EQ(steps_in(html).size(), 24U);
}

// The keys of each "How to fix it" suggestion in the report, in list order.
std::vector<std::vector<std::string>> fix_keys(const std::string& html) {
    std::vector<std::vector<std::string>> out;
    const std::string fixes = part_of(html, "fixes");
    for (const auto& m : all_matches(fixes, std::regex("<li class=\"fix\" data-keys=\"([^\"]*)\"")))
        out.push_back(nlohmann::json::parse(std::regex_replace(m[1].str(), std::regex("&quot;"), "\"")));
    return out;
}

// The paper's Specification 2 deadlocks in r5 when the person appears: its first suggestion,
// "If you were in r5 then always not person", restricts the environment in r5 alone (the
// known answer), and every suggestion lists only pieces of the map.
TEST(HtmlReport, HowToFixOutlinesWhereTheChosenSuggestionActs) {
    GR1X_REQUIRE_SHARED();
    const std::string path = test::shared_path("examples/paper/spec2_deadlock.spec");
    const Explained x = explained(path);
    RepairOptions o;
    o.max = 3;
    const auto fixes = how_to_fix(path, x.spec, x.e, o);
    ASSERT_TRUE(fixes.has_value());
    ASSERT_FALSE(fixes->repairs.empty());
    ASSERT_EQ(fixes->repairs[0].edits.at(0).text, "If you were in r5 then always not person");
    const std::string html = html_report(x.spec, x.e, {}, &*fixes);
    const auto keys = fix_keys(html);
    ASSERT_EQ(keys.size(), fixes->repairs.size());
    EXPECT_EQ(keys[0], std::vector<std::string>{"r5"});
    std::set<std::string> pieces;
    for (const Piece& p : x.spec.workspace->pieces) pieces.insert(p.label);
    for (size_t k = 0; k < keys.size(); ++k) {
        for (const std::string& key : keys[k]) EXPECT_TRUE(pieces.count(key)) << key;
        if (fixes->repairs[k].kind == RepairKind::DropGuarantee) {
            EXPECT_EQ(keys[k].size(), pieces.size());
        }
        EXPECT_NE(part_of(html, "fixes").find(html::escape(fixes->repairs[k].summary)), std::string::npos);
    }
    EXPECT_EQ(part_of(html_report(x.spec, x.e), "fixes"), "");
}

TEST(HtmlReport, EscapesUserText) {
    Explained x = explained(hallway("hallway_livelock.spec"));
    for (auto& c : x.spec.part(Part::SysTrans))
        if (c.provenance.origin == Origin::User) c.provenance.sentence = "<script>alert(1)</script> & \"q\"";
    x.spec.workspace->regions[0].name = "<img onerror=x>";
    const std::string html = html_report(x.spec, x.e);
    EXPECT_EQ(html.find("<script>alert"), std::string::npos);
    EXPECT_EQ(html.find("<img"), std::string::npos);
    EXPECT_NE(html.find("&lt;script&gt;alert(1)&lt;/script&gt; &amp; &quot;q&quot;"), std::string::npos);
    EXPECT_NE(html.find("&lt;img onerror=x&gt;"), std::string::npos);
}

TEST(HtmlReport, ControllerReportDrawsEveryNodeGroupedByGoal) {
    const Gr1Spec spec = load_spec(hallway("hallway_patrol.spec"));
    SolveOptions so;
    so.strategy = true;
    const SolveResult r = solve(spec, so);
    ASSERT_TRUE(r.realizable && r.strategy);
    const std::string html = html_controller_report(spec, *r.strategy);
    EXPECT_EQ(html.find("http"), std::string::npos);
    std::set<std::string> nodes;
    for (const auto& m : all_matches(html, std::regex("<circle class=\"node[^\"]*\" data-node=\"([0-9]+)\"")))
        nodes.insert(m[1]);
    EXPECT_EQ(nodes.size(), r.strategy->nodes.size());
    std::set<uint32_t> goals;
    for (const auto& n : r.strategy->nodes) goals.insert(n.goal);
    EXPECT_EQ(all_matches(html, std::regex("<g class=\"group-box\"")).size(), goals.size());
    EXPECT_EQ(all_matches(html, std::regex("<polygon class=\"region")).size(), spec.workspace->pieces.size());
}

TEST(HtmlReport, LargeGraphsCollapseToTheGroupedView) {
    const Explained x = explained(hallway("hallway_livelock.spec"));
    const Counterstrategy& cs = *x.e.result.counterstrategy;
    ASSERT_GT(cs.nodes.size(), 2u);
    HtmlOptions o;
    o.max_drawn_nodes = 2;
    const std::string html = html_report(x.spec, x.e, o);
    EXPECT_EQ(html.find("<circle class=\"node"), std::string::npos);
    EXPECT_NE(html.find("has " + std::to_string(cs.nodes.size()) + " nodes: too many to draw"), std::string::npos);
    EXPECT_EQ(all_matches(html, std::regex("<tr class=\"group-row\"")).size(), prevented_goals(cs).size());
}

// A slugs livelock without a map: the robot walks 0..3 on a line and may not enter 3 when blocked.
std::string write_slugs_livelock() {
    const auto dir = std::filesystem::temp_directory_path() / ("gr1x_html_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto path = dir / "line.structuredslugs";
    std::ofstream(path) << "[INPUT]\nblocked\n[OUTPUT]\nx:0...3\n[SYS_INIT]\nx = 0\n[SYS_TRANS]\nx' <= x + 1\n"
                           "x' + 1 >= x\nblocked' -> !(x' = 3)\n[SYS_LIVENESS]\nx = 3\n";
    return path.string();
}

TEST(HtmlReport, WithoutAMapTheStatesAreLaidOutByMds) {
    const std::string path = write_slugs_livelock();
    const Explained x = explained(path);
    ASSERT_FALSE(x.e.result.realizable);
    ASSERT_TRUE(x.e.result.counterstrategy);
    const std::string html = html_report(x.spec, x.e);
    std::set<Valuation> states;
    for (const auto& n : x.e.result.counterstrategy->nodes) states.insert(n.state);
    for (const auto& d : x.e.deadlocks) states.insert(d.state);
    EXPECT_EQ(all_matches(html, std::regex("<circle class=\"state[^\"]*\" data-key=\"s[0-9]+\"")).size(),
              states.size());
    const auto steps = steps_in(html);
    EXPECT_EQ(steps.size(), trap_of(x.spec, x.e).steps.size());
    EXPECT_FALSE(steps.empty());
    for (const auto& s : steps)
        EXPECT_TRUE(
            std::regex_search(html, std::regex("<circle class=\"state trap[^\"]*\" data-key=\"" + s.key + "\"")))
            << s.key;
    // Beyond the cap: a summary listing the trap's states only.
    HtmlOptions o;
    o.max_drawn_nodes = 1;
    const std::string small = html_report(x.spec, x.e, o);
    EXPECT_EQ(small.find("<circle class=\"state"), std::string::npos);
    EXPECT_NE(small.find(std::to_string(states.size()) + " states: too many to draw"), std::string::npos);
    std::set<std::string> keys;
    for (const auto& s : steps) keys.insert(s.key);
    EXPECT_EQ(all_matches(small, std::regex("<tr class=\"state[^\"]*\" data-key=\"s[0-9]+\"")).size(), keys.size());
    std::filesystem::remove_all(std::filesystem::path(path).parent_path());
}

TEST(HtmlReport, CommandLineWritesTheReports) {
    const auto dir = std::filesystem::temp_directory_path() / ("gr1x_html_cli_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string explained_html = (dir / "explain.html").string();
    const std::string controller_html = (dir / "synth.html").string();
    const auto e = test::run_command(test::gr1x_binary() + " explain -q " + hallway("hallway_livelock.spec") +
                                         " --html " + explained_html + " >/dev/null",
                                     true);
    EXPECT_EQ(e.exit_code, 20) << e.output;
    EXPECT_NE(test::read_text(explained_html).find("<section id=\"trap\">"), std::string::npos);
    // --html alone: the report, and no controller on stdout.
    const auto s = test::run_command(
        test::gr1x_binary() + " synth -q " + hallway("hallway_patrol.spec") + " --html " + controller_html, false);
    EXPECT_EQ(s.exit_code, 10);
    EXPECT_EQ(s.output, "");
    const std::string html = test::read_text(controller_html);
    EXPECT_NE(html.find("<h2>The controller</h2>"), std::string::npos);
    const auto u = test::run_command(test::gr1x_binary() + " synth -q " + hallway("hallway_livelock.spec") +
                                     " --html " + (dir / "none.html").string());
    EXPECT_EQ(u.exit_code, 20);
    EXPECT_NE(u.output.find("gr1x explain"), std::string::npos);
    EXPECT_FALSE(std::filesystem::exists(dir / "none.html"));
    std::filesystem::remove_all(dir);
}

// ---- MDS -----------------------------------------------------------------------------

LayoutGraph path_graph(uint32_t n) {
    LayoutGraph g{n, {}};
    for (uint32_t k = 0; k + 1 < n; ++k) g.edges.emplace_back(k, k + 1);
    return g;
}

TEST(MdsLayout, HopDistancesOfAPathAndOfSeparateParts) {
    const Eigen::MatrixXd d = hop_distances(path_graph(5));
    for (int a = 0; a < 5; ++a)
        for (int b = 0; b < 5; ++b) EXPECT_EQ(d(a, b), std::abs(a - b));
    LayoutGraph two{4, {{0, 1}, {3, 2}}};
    const Eigen::MatrixXd e = hop_distances(two);
    EXPECT_EQ(e(0, 1), 1);
    EXPECT_EQ(e(0, 2), 2);  // unreachable: one more than the largest distance
    EXPECT_THROW((void)hop_distances(LayoutGraph{2, {{0, 2}}}), std::invalid_argument);
}

TEST(MdsLayout, RecoversThePathExactly) {
    const uint32_t n = 7;
    const auto pts = mds_layout(path_graph(n));
    ASSERT_EQ(pts.size(), n);
    for (uint32_t a = 0; a < n; ++a)
        for (uint32_t b = 0; b < n; ++b)
            EXPECT_NEAR((pts[a] - pts[b]).norm(), std::abs(static_cast<double>(a) - b), 1e-6) << a << "," << b;
}

TEST(MdsLayout, RecoversPlanarPointsUpToRotation) {
    const std::vector<Eigen::Vector2d> truth{{0, 0}, {3, 1}, {-1, 4}, {2, -2}, {5, 5}};
    Eigen::MatrixXd d(5, 5);
    for (int a = 0; a < 5; ++a)
        for (int b = 0; b < 5; ++b) d(a, b) = (truth[a] - truth[b]).norm();
    const auto pts = classical_mds(d);
    for (int a = 0; a < 5; ++a)
        for (int b = 0; b < 5; ++b) EXPECT_NEAR((pts[a] - pts[b]).norm(), d(a, b), 1e-6);
    EXPECT_THROW((void)classical_mds(Eigen::MatrixXd(2, 3)), std::invalid_argument);
}

TEST(MdsLayout, ACycleBecomesARing) {
    const uint32_t n = 10;
    LayoutGraph g = path_graph(n);
    g.edges.emplace_back(n - 1, 0);
    const auto pts = mds_layout(g);
    const Eigen::MatrixXd hops = hop_distances(g);
    // Pearson correlation between Euclidean and graph distances over all pairs.
    std::vector<double> xs, ys;
    for (uint32_t a = 0; a < n; ++a)
        for (uint32_t b = a + 1; b < n; ++b) xs.push_back((pts[a] - pts[b]).norm()), ys.push_back(hops(a, b));
    const double mx = std::accumulate(xs.begin(), xs.end(), 0.0) / static_cast<double>(xs.size());
    const double my = std::accumulate(ys.begin(), ys.end(), 0.0) / static_cast<double>(ys.size());
    double sxy = 0, sxx = 0, syy = 0;
    for (size_t k = 0; k < xs.size(); ++k)
        sxy += (xs[k] - mx) * (ys[k] - my), sxx += (xs[k] - mx) * (xs[k] - mx), syy += (ys[k] - my) * (ys[k] - my);
    EXPECT_GT(sxy / std::sqrt(sxx * syy), 0.97);
    // Every point lies on one circle around the centre, neighbours equally far apart.
    for (uint32_t k = 0; k < n; ++k) EXPECT_NEAR(pts[k].norm(), pts[0].norm(), 1e-6);
    for (uint32_t k = 0; k < n; ++k) EXPECT_NEAR((pts[k] - pts[(k + 1) % n]).norm(), (pts[0] - pts[1]).norm(), 1e-6);
}

TEST(MdsLayout, SmallInputs) {
    EXPECT_TRUE(mds_layout(LayoutGraph{}).empty());
    const auto one = mds_layout(LayoutGraph{1, {}});
    ASSERT_EQ(one.size(), 1u);
    EXPECT_EQ(one[0], Eigen::Vector2d::Zero());
}

}  // namespace
}  // namespace gr1x
