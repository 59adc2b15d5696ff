// The spec-family generators of benchmarks/families/ (Python) and the comparison harness
// benchmarks/compare. Expected answers come from the families' design (a variant is
// realizable, deadlocked or livelocked by construction; the grid's states and edges follow
// from counting cells), from games small enough to solve by hand, from slugs' reference
// verdicts, and from the shared files themselves: never from earlier gr1x runs.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>
#include <vector>

#include "solver/solve.h"
#include "spec/load.h"
#include "tests/support/paths.h"
#include "tests/support/slugs_reference.h"

namespace gr1x {
namespace {

namespace fs = std::filesystem;

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string generator(const std::string& family) { return test::source_path("benchmarks/families/" + family + ".py"); }

// A fresh folder, removed at the end of the test.
class TempDir {
public:
    explicit TempDir(const std::string& tag)
        : path_(fs::temp_directory_path() / ("gr1x_families_" + tag + "_" + std::to_string(getpid()))) {
        fs::remove_all(path_);
        fs::create_directories(path_);
    }
    ~TempDir() {
        std::error_code ignored;
        fs::remove_all(path_, ignored);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
    [[nodiscard]] std::string str() const { return path_.string(); }
    [[nodiscard]] std::string file(const std::string& name) const { return (path_ / name).string(); }

private:
    fs::path path_;
};

// Runs a generator; fails the test when it does not exit 0.
void generate(const std::string& family, const std::string& args, const TempDir& out) {
    const auto r = test::run_command("python3 " + quoted(generator(family)) + " " + args + " -o " + quoted(out.str()));
    ASSERT_EQ(r.exit_code, 0) << family << " " << args << ":\n" << r.output;
}

// Runs several generator command lines in one Python process (Python starts slowly here):
// each through the generator's own main(), exactly as on the command line.
void generate_many(const std::vector<std::pair<std::string, std::string>>& calls, const TempDir& out) {
    std::ostringstream py;
    py << "import importlib, sys\nsys.path.insert(0, " << quoted(test::source_path("benchmarks/families"))
       << ")\nimport familylib\n";
    for (const auto& [family, args] : calls)
        py << "familylib.main(importlib.import_module('" << family << "'), '" << args << "'.split() + ['-o', "
           << quoted(out.str()) << "])\n";
    const std::string script = out.file("generate_many.py");
    std::ofstream(script) << py.str();
    const auto r = test::run_command("python3 " + quoted(script));
    ASSERT_EQ(r.exit_code, 0) << py.str() << r.output;
}

nlohmann::json check_json(const std::string& path, const std::string& extra = "") {
    const auto r =
        test::run_command(test::gr1x_binary() + " check --json --quiet " + extra + " " + quoted(path), false);
    EXPECT_TRUE(r.exit_code == 10 || r.exit_code == 20) << path << " exit " << r.exit_code;
    return nlohmann::json::parse(r.output, nullptr, false);
}

TEST(FamilyGenerators, EveryGeneratorHasHelpWithAnExample) {
    for (const char* family : {"robot_grid", "moving_obstacle", "factory_assembly", "cinderella_stepmother"}) {
        const auto r = test::run_command("python3 " + quoted(generator(family)) + " --help");
        EXPECT_EQ(r.exit_code, 0) << family;
        EXPECT_NE(r.output.find("usage:"), std::string::npos) << family;
        EXPECT_NE(r.output.find("Example:"), std::string::npos) << family;
    }
    const auto bad = test::run_command("python3 " + quoted(generator("robot_grid")) + " --size 0");
    EXPECT_NE(bad.exit_code, 0) << bad.output;
}

TEST(FamilyGenerators, OutputIsDeterministic) {
    const TempDir a("det_a");
    const TempDir b("det_b");
    generate("robot_grid", "--size 5 --doors 2 --variant livelock", a);
    generate("robot_grid", "--size 5 --doors 2 --variant livelock", b);
    size_t files = 0;
    for (const auto& e : fs::directory_iterator(a.str())) {
        const std::string name = e.path().filename().string();
        EXPECT_EQ(test::read_text(e.path().string()), test::read_text(b.file(name))) << name;
        ++files;
    }
    EXPECT_EQ(files, 3U);  // .spec, .regions, .structuredslugs
}

// ---- the robot grid ---------------------------------------------------------------------------------

struct GridCase {
    uint32_t n;
    uint32_t doors;
    std::string variant;
};

std::string grid_base(const GridCase& c) {
    return "robot_grid_n" + std::to_string(c.n) + "_k" + std::to_string(c.doors) + "_a1_g2_" + c.variant;
}

void generate_grid(const GridCase& c, const TempDir& out) {
    generate("robot_grid",
             "--size " + std::to_string(c.n) + " --doors " + std::to_string(c.doors) + " --variant " + c.variant, out);
}

class RobotGridVariant : public ::testing::TestWithParam<GridCase> {};

// Realizable: every door opens infinitely often, so the robot can wait beside one. Livelock:
// nothing makes a door open, the goals are behind the middle column. Deadlock: the robot is
// parked in door 0's cell and must both stay and leave when door 0 closes.
TEST_P(RobotGridVariant, EachFormHasTheVariantsVerdict) {
    const GridCase& c = GetParam();
    const TempDir out("variant_" + grid_base(c));
    generate_grid(c, out);
    for (const char* ext : {".spec", ".structuredslugs"}) {
        const nlohmann::json j = check_json(out.file(grid_base(c) + ext));
        ASSERT_TRUE(j.is_object()) << ext;
        EXPECT_EQ(j["verdict"], c.variant == "realizable" ? "realizable" : "unrealizable") << ext;
        if (c.variant == "realizable") {
            EXPECT_TRUE(j["kind"].is_null()) << ext;
        } else {
            EXPECT_EQ(j["kind"], c.variant) << ext;
        }
        EXPECT_FALSE(j["vacuous"].get<bool>()) << ext;
    }
}

INSTANTIATE_TEST_SUITE_P(SmallGrids, RobotGridVariant,
                         ::testing::Values(GridCase{3, 1, "realizable"}, GridCase{3, 1, "livelock"},
                                           GridCase{3, 1, "deadlock"}, GridCase{5, 2, "realizable"},
                                           GridCase{5, 2, "livelock"}, GridCase{5, 2, "deadlock"},
                                           GridCase{6, 3, "realizable"}, GridCase{6, 3, "livelock"},
                                           GridCase{6, 3, "deadlock"}));

// Counted by hand from the family's definition: a state is (door valuation v, cell r) with r
// not closed by v; from it the environment may pick any v', and the robot any cell of r's
// closed neighbourhood that v' does not close (the actions follow the doors).
struct GridCounts {
    uint64_t states = 0;
    uint64_t env_moves = 0;
    uint64_t edges = 0;
};

GridCounts count_grid(uint32_t n, uint32_t doors) {
    const uint32_t mid = n / 2;
    auto closed = [&](uint32_t v, uint32_t row, uint32_t col) { return col == mid && ((v >> (row % doors)) & 1U); };
    auto replies = [&](uint32_t v2, uint32_t row, uint32_t col) {
        uint64_t k = closed(v2, row, col) ? 0 : 1;
        if (row > 0) k += closed(v2, row - 1, col) ? 0 : 1;
        if (row + 1 < n) k += closed(v2, row + 1, col) ? 0 : 1;
        if (col > 0) k += closed(v2, row, col - 1) ? 0 : 1;
        if (col + 1 < n) k += closed(v2, row, col + 1) ? 0 : 1;
        return k;
    };
    GridCounts c;
    const uint32_t valuations = 1U << doors;
    for (uint32_t v = 0; v < valuations; ++v)
        for (uint32_t row = 0; row < n; ++row)
            for (uint32_t col = 0; col < n; ++col) {
                if (closed(v, row, col)) continue;
                ++c.states;
                c.env_moves += valuations;
                for (uint32_t v2 = 0; v2 < valuations; ++v2) c.edges += replies(v2, row, col);
            }
    return c;
}

class RobotGridSize : public ::testing::TestWithParam<GridCase> {};

TEST_P(RobotGridSize, ArenaHasTheCountedSizeInBothForms) {
    const GridCase& c = GetParam();
    const TempDir out("size_" + grid_base(c));
    generate_grid(c, out);
    const GridCounts want = count_grid(c.n, c.doors);
    std::map<std::string, nlohmann::json> counts;
    for (const char* ext : {".spec", ".structuredslugs"}) {
        const nlohmann::json j = check_json(out.file(grid_base(c) + ext), "--exact-counts");
        ASSERT_TRUE(j.is_object()) << ext;
        EXPECT_EQ(j["stats"]["states"].get<uint64_t>(), want.states) << ext;
        EXPECT_EQ(j["stats"]["env_moves"].get<uint64_t>(), want.env_moves) << ext;
        EXPECT_EQ(j["stats"]["edges"].get<uint64_t>(), want.edges) << ext;
        if (c.variant == "realizable") {
            EXPECT_EQ(j["counts"]["winning"].get<uint64_t>(), want.states) << ext;
        }
        counts[ext] = j["counts"];
    }
    EXPECT_EQ(counts[".spec"], counts[".structuredslugs"]);
}

INSTANTIATE_TEST_SUITE_P(SmallGrids, RobotGridSize,
                         ::testing::Values(GridCase{2, 1, "realizable"}, GridCase{4, 2, "realizable"},
                                           GridCase{4, 2, "livelock"}, GridCase{7, 3, "realizable"},
                                           GridCase{6, 6, "livelock"}));

// ---- the families of ../shared/benchmarks/slugs ---------------------------------------------------------

using Reference = test::SlugsReference;
std::vector<Reference> references() { return test::slugs_references(); }

// The generator and its arguments for a shared file name, from the name alone.
std::pair<std::string, std::string> generator_call(const std::string& file) {
    std::smatch m;
    if (std::regex_match(file, m, std::regex(R"(moving_obstacle_(\d+)x\1_(\d+)glitches\.structuredslugs)")))
        return {"moving_obstacle", "--size " + m[1].str() + " --glitches " + m[2].str()};
    if (std::regex_match(file, m, std::regex(R"(factory_assembly_(\d+)x(\d+)_(\d+)_(\d+)errors\.structuredslugs)")))
        return {"factory_assembly", "--stages " + m[1].str() + " --ops " + m[2].str() + " --period " + m[3].str() +
                                        " --errors " + m[4].str()};
    if (std::regex_match(file, m, std::regex(R"(cinderella_stepmother_n(\d+)c(\d+)_(\d+)_by_(\d+)\.structuredslugs)")))
        return {"cinderella_stepmother", "--buckets " + m[1].str() + " --empty " + m[2].str() + " --capacity " +
                                             m[3].str() + " --pour " + m[4].str()};
    return {"", ""};
}

TEST(SlugsFamilies, SharedParametersGiveTheSharedFiles) {
    GR1X_REQUIRE_SHARED();
    const auto refs = references();
    ASSERT_EQ(refs.size(), 20U);
    const TempDir out("shared_text");
    std::vector<std::pair<std::string, std::string>> calls;
    for (const Reference& r : refs) {
        calls.push_back(generator_call(r.file));
        ASSERT_FALSE(calls.back().first.empty()) << "no generator for " << r.file;
    }
    generate_many(calls, out);
    for (const Reference& r : refs) {
        const auto [family, args] = generator_call(r.file);
        EXPECT_EQ(test::read_text(out.file(r.file)), test::read_text(test::shared_path("benchmarks/slugs/" + r.file)))
            << r.file << " generated by " << family << " " << args;
    }
}

class SharedParameters : public ::testing::TestWithParam<std::string> {};

// The generated file at the shared file's parameters has slugs' verdict: the four with fewer
// than 700,000 reachable states (112,824 at most, and factory 4x3 with 333,396); the others
// are beyond explicit reach in a test (docs/PERFORMANCE.md).
TEST_P(SharedParameters, GeneratedSpecHasSlugsVerdict) {
    GR1X_REQUIRE_SHARED();
    std::string want;
    for (const Reference& r : references())
        if (r.file == GetParam()) want = r.verdict;
    ASSERT_FALSE(want.empty()) << GetParam() << " is not in SLUGS_REFERENCE.csv";
#ifdef __SANITIZE_ADDRESS__
    if (GetParam().starts_with("factory_assembly_4x3"))
        GTEST_SKIP() << "SKIPPED under AddressSanitizer: " << GetParam() << " has 333,396 states (10 s without it)";
#endif
    const TempDir out("shared_verdict");
    const auto [family, args] = generator_call(GetParam());
    generate(family, args, out);
    SolveOptions o;
    o.max_states = 700'000;
    o.max_memory_bytes = 1ULL << 30;
    const SolveResult r = solve(load_spec(out.file(GetParam())), o);
    EXPECT_EQ(r.realizable ? "realizable" : "unrealizable", want) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(SmallSharedFiles, SharedParameters,
                         ::testing::Values("moving_obstacle_8x8_0glitches.structuredslugs",
                                           "moving_obstacle_8x8_1glitches.structuredslugs",
                                           "factory_assembly_3x3_1_1errors.structuredslugs",
                                           "factory_assembly_4x3_1_1errors.structuredslugs"));

bool realizable(const std::string& path) {
    const SolveResult r = solve(load_spec(path));
    return r.realizable;
}

// When Cinderella empties every bucket each round, a bucket holds at most what was just poured:
// she wins exactly when a bucket holds the whole pour.
TEST(SlugsFamilies, CinderellaEmptyingEveryBucketWinsIffCapacityHoldsThePour) {
    const TempDir out("cinderella_all");
    std::vector<std::pair<std::string, std::string>> calls;
    for (uint32_t capacity = 1; capacity <= 4; ++capacity)
        calls.emplace_back("cinderella_stepmother",
                           "--buckets 3 --empty 3 --pour 3 --capacity " + std::to_string(capacity));
    generate_many(calls, out);
    for (uint32_t capacity = 1; capacity <= 4; ++capacity) {
        const std::string name = "cinderella_stepmother_n3c3_" + std::to_string(capacity) + "_by_3.structuredslugs";
        EXPECT_EQ(realizable(out.file(name)), capacity >= 3) << name;
    }
}

// A larger budget only helps the side that spends it: more glitches help the environment,
// more errors help the environment, more capacity helps Cinderella.
TEST(SlugsFamilies, VerdictsAreMonotoneInTheBudgets) {
    const TempDir out("monotone");
    std::vector<std::pair<std::string, std::string>> calls;
    for (uint32_t g = 0; g <= 3; ++g) calls.emplace_back("moving_obstacle", "--size 5 --glitches " + std::to_string(g));
    for (uint32_t capacity = 1; capacity <= 5; ++capacity)
        calls.emplace_back("cinderella_stepmother",
                           "--buckets 3 --empty 1 --pour 2 --capacity " + std::to_string(capacity));
    generate_many(calls, out);
    std::vector<bool> obstacle;
    for (uint32_t g = 0; g <= 3; ++g)
        obstacle.push_back(
            realizable(out.file("moving_obstacle_5x5_" + std::to_string(g) + "glitches.structuredslugs")));
    std::vector<bool> buckets;
    for (uint32_t capacity = 1; capacity <= 5; ++capacity)
        buckets.push_back(
            realizable(out.file("cinderella_stepmother_n3c1_" + std::to_string(capacity) + "_by_2.structuredslugs")));
    for (size_t i = 1; i < obstacle.size(); ++i) EXPECT_TRUE(!obstacle[i] || obstacle[i - 1]) << "glitches " << i;
    for (size_t i = 1; i < buckets.size(); ++i) EXPECT_TRUE(!buckets[i - 1] || buckets[i]) << "capacity " << i + 1;
    EXPECT_FALSE(buckets.front()) << "a bucket of 1 cannot hold a pour of 2";
}

// ---- the harness ------------------------------------------------------------------------------------

std::vector<std::vector<std::string>> read_csv(const std::string& path) {
    std::vector<std::vector<std::string>> rows;
    std::ifstream in(path);
    std::string line;
    while (std::getline(in, line)) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        std::vector<std::string> cells;
        std::istringstream fields(line);
        std::string cell;
        while (std::getline(fields, cell, ',')) cells.push_back(cell);
        if (!line.empty() && line.back() == ',') cells.emplace_back();
        rows.push_back(cells);
    }
    return rows;
}

std::map<std::string, std::string> row_of(const std::vector<std::vector<std::string>>& csv, const std::string& spec) {
    std::map<std::string, std::string> row;
    for (size_t r = 1; r < csv.size(); ++r) {
        if (csv[r].empty() || csv[r][0] != spec) continue;
        for (size_t c = 0; c < csv[0].size() && c < csv[r].size(); ++c) row[csv[0][c]] = csv[r][c];
    }
    return row;
}

// The harness, with the gr1x under test.
std::string compare_command() {
    return "python3 " + quoted(test::source_path("benchmarks/compare")) + " --gr1x " + quoted(test::gr1x_binary());
}

test::CommandResult run_compare(const std::string& slugs, const TempDir& out) {
    const std::string cmd = compare_command() + " --slugs " + quoted(slugs) + " --repetitions 1 --out " +
                            quoted(out.file("results")) + " " +
                            quoted(test::source_path("examples/hallway/hallway_patrol.spec")) + " " +
                            quoted(test::source_path("examples/hallway/hallway_livelock.spec"));
    return test::run_command(cmd);
}

TEST(CompareHarness, WithoutSlugsWritesGr1xOnlyTables) {
    const TempDir out("compare_alone");
    const auto r = run_compare("none", out);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("slugs not found"), std::string::npos) << r.output;
    const auto csv = read_csv(out.file("results/results.csv"));
    ASSERT_EQ(csv.size(), 3U);
    for (const char* column : {"spec", "states", "edges", "gr1x_verdict", "gr1x_median_s", "gr1x_peak_kb",
                               "slugs_verdict", "slugs_median_s", "slugs_peak_kb", "ratio", "agreement"})
        EXPECT_NE(std::find(csv[0].begin(), csv[0].end(), column), csv[0].end()) << column;
    auto patrol = row_of(csv, "hallway_patrol.spec");
    auto livelock = row_of(csv, "hallway_livelock.spec");
    EXPECT_EQ(patrol["gr1x_verdict"], "realizable");
    EXPECT_EQ(livelock["gr1x_verdict"], "unrealizable");
    EXPECT_EQ(livelock["gr1x_kind"], "livelock");
    EXPECT_EQ(patrol["agreement"], "gr1x only");
    EXPECT_EQ(patrol["slugs_verdict"], "");
    EXPECT_GT(std::stoul(patrol["states"]), 0U);
    EXPECT_GT(std::stoul(patrol["gr1x_peak_kb"]), 0U);
    const std::string md = test::read_text(out.file("results/results.md"));
    EXPECT_NE(md.find("| spec | states | edges |"), std::string::npos) << md;
    EXPECT_NE(md.find("slugs (not found)"), std::string::npos) << md;
}

// A stand-in for slugs that knows the answers (or lies), and records how it was called.
std::string fake_slugs(const TempDir& dir, bool lies) {
    const std::string path = dir.file(lies ? "lying_slugs" : "fake_slugs");
    std::ofstream(path) << "#!/usr/bin/env python3\n"
                           "import sys\n"
                           "open(sys.argv[0] + '.log', 'a').write(' '.join(sys.argv[1:]) + '\\n')\n"
                        << (lies ? "ok = True\n" : "ok = 'patrol' in sys.argv[-1]\n")
                        << "print('RESULT: Specification is ' + ('realizable.' if ok else 'unrealizable.'), "
                           "file=sys.stderr)\n";
    fs::permissions(path, fs::perms::owner_all);
    return path;
}

TEST(CompareHarness, ChecksTheVerdictOfEveryRunAgainstTheOtherSolver) {
    const TempDir out("compare_fake");
    const std::string honest = fake_slugs(out, false);
    const auto ok = run_compare(honest, out);
    EXPECT_EQ(ok.exit_code, 0) << ok.output;
    auto csv = read_csv(out.file("results/results.csv"));
    EXPECT_EQ(row_of(csv, "hallway_patrol.spec")["agreement"], "yes");
    EXPECT_EQ(row_of(csv, "hallway_livelock.spec")["agreement"], "yes");
    EXPECT_EQ(row_of(csv, "hallway_livelock.spec")["slugs_verdict"], "unrealizable");
    // LTLMoP input has the `all` semantics: slugs must be told so.
    const std::string log = test::read_text(honest + ".log");
    EXPECT_NE(log.find("--sysInitRoboticsSemantics"), std::string::npos) << log;
    EXPECT_NE(log.find(".slugsin"), std::string::npos) << log;

    const auto bad = run_compare(fake_slugs(out, true), out);
    EXPECT_EQ(bad.exit_code, 1) << bad.output;
    EXPECT_NE(bad.output.find("DISAGREEMENT"), std::string::npos) << bad.output;
    csv = read_csv(out.file("results/results.csv"));
    EXPECT_EQ(row_of(csv, "hallway_patrol.spec")["agreement"], "yes");
    EXPECT_EQ(row_of(csv, "hallway_livelock.spec")["agreement"], "DISAGREE");
}

// In a folder, the four exact counts are compared too. For the 4 x 4 grid with 2 doors
// (realizable) they follow from the family: every one of the 56 states wins; 16 have both
// doors shut (theta_e); 2 are in r0_0 with the beep off, so door 0 open (theta_s); 1 is both.
std::string counting_slugs(const TempDir& dir, uint32_t winning) {
    const std::string path = dir.file("counting_slugs_" + std::to_string(winning));
    std::ofstream(path) << "#!/usr/bin/env python3\n"
                           "import sys\n"
                           "if '--analyzeInitialPositions' in sys.argv:\n"
                           "    print('Number of winning positions: "
                        << winning
                        << " out of 56')\n"
                           "    print('Number of winning positions satisfying the initialization assumptions: 16 out "
                           "of 16')\n"
                           "    print('Number of winning positions satisfying the initialization guarantees: 2 out of "
                           "2')\n"
                           "    print('Number of winning positions satisfying the initialization assumptions and "
                           "guarantees: 1 out of 1')\n"
                           "print('RESULT: Specification is realizable.', file=sys.stderr)\n";
    fs::permissions(path, fs::perms::owner_all);
    return path;
}

TEST(CompareHarness, ComparesTheFourCountsOnAFolder) {
    const TempDir out("compare_counts");
    const TempDir specs("compare_counts_specs");
    generate("robot_grid", "--size 4 --doors 2 --format structuredslugs", specs);
    auto run = [&](uint32_t winning) {
        return test::run_command(compare_command() + " --slugs " + quoted(counting_slugs(out, winning)) +
                                 " --repetitions 1 --out " + quoted(out.file("results")) + " " + quoted(specs.str()));
    };
    const auto good = run(56);
    EXPECT_EQ(good.exit_code, 0) << good.output;
    auto row = row_of(read_csv(out.file("results/results.csv")), "robot_grid_n4_k2_a1_g2_realizable.structuredslugs");
    EXPECT_EQ(row["counts_agreement"], "yes");
    EXPECT_EQ(row["gr1x_counts"], "56 16 2 1");
    const auto bad = run(55);
    EXPECT_EQ(bad.exit_code, 1) << bad.output;
    row = row_of(read_csv(out.file("results/results.csv")), "robot_grid_n4_k2_a1_g2_realizable.structuredslugs");
    EXPECT_EQ(row["counts_agreement"], "DISAGREE");
    EXPECT_EQ(row["agreement"], "DISAGREE");
}

// slugs when it is on PATH (then the sweeps below check its verdicts and counts too), else `none`.
std::string slugs_on_path() {
    auto r = test::run_command("command -v slugs", false);
    while (!r.output.empty() && std::isspace(static_cast<unsigned char>(r.output.back())) != 0) r.output.pop_back();
    return r.exit_code == 0 && !r.output.empty() ? r.output : "none";
}

// The path of the part (of a --jobs sweep into `out`) whose name starts with `prefix`, or "".
std::string part_file(const TempDir& out, const std::string& prefix) {
    for (const auto& e : fs::directory_iterator(out.file("jobs/parts")))
        if (e.path().filename().string().starts_with(prefix)) return e.path().string();
    return "";
}

// --jobs writes one line per spec (the family generated beforehand); the lines, run by plain sh
// from another folder, and --merge give the table of a normal run of the same sweep: the same
// columns, rows, verdicts, sizes and counts; only the times differ. The family is realizable by
// design; --max-states 100 lies between its 60 (size 3) and 112 (size 4) states, so the lines must
// pass --gr1x-arg on for size 4 to stop at the limit. A deleted part, or one that lost its last
// stage, makes --merge exit 3 naming the spec and the stage; the other rows are still written.
TEST(CompareHarness, JobLinesAndTheirMergeGiveTheTableOfANormalRun) {
    const TempDir out("compare_jobs");
    const std::string sweep =
        compare_command() +
        " --family robot_grid --sizes 3,4 --repetitions 1 --counts --gr1x-arg=--max-states=100 --slugs " +
        quoted(slugs_on_path());
    const auto normal = test::run_command(sweep + " --out " + quoted(out.file("normal")));
    ASSERT_EQ(normal.exit_code, 0) << normal.output;
    const auto jobs =
        test::run_command(sweep + " --out " + quoted(out.file("jobs")) + " --jobs " + quoted(out.file("lines")));
    ASSERT_EQ(jobs.exit_code, 0) << jobs.output;
    EXPECT_TRUE(fs::exists(out.file("jobs/specs/robot_grid/robot_grid_n4_k3_a1_g2_realizable.structuredslugs")));
    EXPECT_FALSE(fs::exists(out.file("jobs/results.csv")));
    const std::string lines = test::read_text(out.file("lines"));
    EXPECT_EQ(std::count(lines.begin(), lines.end(), '\n'), 4) << lines;  // sizes 3 and 4, .spec and .structuredslugs
    const auto ran = test::run_command("cd / && sh " + quoted(out.file("lines")));
    ASSERT_EQ(ran.exit_code, 0) << ran.output;

    const std::string merge =
        "python3 " + quoted(test::source_path("benchmarks/compare")) + " --merge " + quoted(out.file("jobs"));
    const auto merged = test::run_command(merge);
    ASSERT_EQ(merged.exit_code, 0) << merged.output;
    const auto expected = read_csv(out.file("normal/results.csv"));
    auto csv = read_csv(out.file("jobs/results.csv"));
    ASSERT_EQ(expected.size(), 5U);
    ASSERT_EQ(csv.size(), expected.size());
    EXPECT_EQ(csv[0], expected[0]);
    for (size_t r = 1; r < expected.size(); ++r) {
        const std::string& spec = expected[r][0];
        auto want = row_of(expected, spec);
        auto got = row_of(csv, spec);
        EXPECT_EQ(want["gr1x_verdict"], want["size"] == "3" ? "realizable" : "limit") << spec;
        for (const char* column : {"family", "size", "format", "init", "states", "edges", "gr1x_verdict", "gr1x_runs",
                                   "gr1x_counts", "slugs_verdict", "slugs_counts", "counts_agreement", "agreement"})
            EXPECT_EQ(got[column], want[column]) << spec << " " << column;
        EXPECT_EQ(got["gr1x_median_s"].empty(), want["gr1x_median_s"].empty()) << spec;
        EXPECT_EQ(got["gr1x_parse_s"].empty(), want["gr1x_parse_s"].empty()) << spec;  // --stats
    }

    const std::string deleted = part_file(out, "002_");
    const std::string truncated = part_file(out, "001_");
    ASSERT_FALSE(deleted.empty());
    ASSERT_FALSE(truncated.empty());
    const std::string deleted_spec = nlohmann::json::parse(test::read_text(deleted))["spec"];
    fs::remove(deleted);
    auto part = nlohmann::json::parse(test::read_text(truncated));
    const std::string truncated_spec = part["spec"];
    ASSERT_EQ(part["stages"].erase("counts"), 1U);
    std::ofstream(truncated) << part.dump();
    const auto incomplete = test::run_command(merge);
    EXPECT_EQ(incomplete.exit_code, 3) << incomplete.output;
    EXPECT_NE(incomplete.output.find("INCOMPLETE " + deleted_spec + ": no part; no gr1x"), std::string::npos)
        << incomplete.output;
    EXPECT_NE(incomplete.output.find("INCOMPLETE " + truncated_spec + ": no counts result"), std::string::npos)
        << incomplete.output;
    csv = read_csv(out.file("jobs/results.csv"));
    ASSERT_EQ(csv.size(), expected.size());
    for (size_t r = 1; r < expected.size(); ++r) {
        const std::string& spec = expected[r][0];
        auto got = row_of(csv, spec);
        const bool gone = deleted_spec.ends_with("/" + spec);
        EXPECT_EQ(got["gr1x_verdict"], gone ? "missing" : row_of(expected, spec)["gr1x_verdict"]) << spec;
        EXPECT_EQ(got["counts_agreement"] == "missing", truncated_spec.ends_with("/" + spec)) << spec;
    }
}

}  // namespace
}  // namespace gr1x
