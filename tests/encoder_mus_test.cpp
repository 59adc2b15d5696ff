// Group-MUS, SAT wrapper and DIMACS export. Every MUS is checked independently: the
// minisat program (and picosat) must find the exported query UNSAT with all core groups
// and SAT when any one of them is left out.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <random>

#include "encoder/dimacs.h"
#include "encoder/mus.h"
#include "encoder/sat.h"
#include "tests/support/paths.h"

namespace gr1x::encoder {
namespace {

// Runs SAT programs on DIMACS text in a scratch folder of its own.
class ExternalSolver {
public:
    ExternalSolver() {
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        dir_ =
            std::filesystem::temp_directory_path() / ("gr1x-encoder-" + std::to_string(getpid()) + "-" + info->name());
        std::filesystem::create_directories(dir_);
    }
    ~ExternalSolver() {
        std::error_code ec;
        std::filesystem::remove_all(dir_, ec);
    }
    ExternalSolver(const ExternalSolver&) = delete;
    ExternalSolver& operator=(const ExternalSolver&) = delete;

    static bool available(const std::string& program) { return std::filesystem::exists("/usr/bin/" + program); }

    // The program's exit code: 10 SAT, 20 UNSAT.
    int run(const std::string& program, const std::string& dimacs) {
        const auto path = dir_ / ("q" + std::to_string(count_++) + ".cnf");
        std::ofstream(path) << dimacs;
        const std::string quiet = program == "minisat" ? " -verb=0 " : " ";
        return test::run_command("/usr/bin/" + program + quiet + path.string()).exit_code;
    }

private:
    std::filesystem::path dir_;
    int count_ = 0;
};

Provenance prov(Origin origin, uint32_t line, std::string text) {
    Provenance p;
    p.part = Part::SysTrans;
    p.origin = origin;
    p.pos.line = line;
    p.sentence = std::move(text);
    return p;
}

// A random CNF: `groups` groups of 2..4 random 3-clauses over `vars` variables, plus a few hard clauses.
Cnf random_cnf(std::mt19937& rng, int vars, int groups, int hard) {
    Cnf cnf;
    for (int v = 0; v < vars; ++v) (void)cnf.new_var();
    auto pick = [&](int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); };
    auto clause = [&] {
        std::vector<Lit> c;
        c.reserve(3);
        for (int k = 0; k < 3; ++k) c.push_back(pick(1, vars) * (pick(0, 1) == 0 ? 1 : -1));
        return c;
    };
    for (int g = 0; g < groups; ++g) {
        const auto origin = pick(0, 2) == 0 ? Origin::Topology : Origin::User;
        const GroupId id = cnf.add_group(prov(origin, static_cast<uint32_t>(g + 1), "sentence " + std::to_string(g)),
                                         static_cast<uint32_t>(g));
        for (int k = pick(2, 4); k > 0; --k) cnf.add_clause(clause(), id, static_cast<uint32_t>(k));
    }
    for (int k = 0; k < hard; ++k) cnf.add_clause(clause());
    return cnf;
}

int exit_code_with(ExternalSolver& ext, const std::string& program, const Cnf& cnf, std::vector<GroupId> groups) {
    DimacsQuery q;
    q.groups = std::move(groups);
    return ext.run(program, to_dimacs(cnf, q));
}

// UNSAT with every core group, SAT without any one of them (checked by the program).
void expect_minimal_core(ExternalSolver& ext, const Cnf& cnf, const std::vector<GroupId>& core) {
    ASSERT_EQ(exit_code_with(ext, "minisat", cnf, core), 20);
    for (size_t i = 0; i < core.size(); ++i) {
        auto less = core;
        less.erase(less.begin() + static_cast<std::ptrdiff_t>(i));
        EXPECT_EQ(exit_code_with(ext, "minisat", cnf, less), 10) << "group " << core[i] << " is not needed";
    }
}

// The priority levels: the user groups of the core are a minimal set that is UNSAT together
// with every topology group (checked on a fresh solver).
void expect_user_part_minimal_given_all_topology(const Cnf& cnf, const std::vector<GroupId>& core) {
    std::vector<GroupId> user;
    std::vector<GroupId> topology;
    for (const GroupId g : cnf.all_groups()) {
        const bool is_user = cnf.group(g).provenance.origin == Origin::User;
        if (!is_user)
            topology.push_back(g);
        else if (std::find(core.begin(), core.end(), g) != core.end())
            user.push_back(g);
    }
    SatSolver s = make_solver(cnf);
    auto with_topology = [&](std::vector<GroupId> gs) {
        gs.insert(gs.end(), topology.begin(), topology.end());
        return cnf.selectors(gs);
    };
    ASSERT_FALSE(s.solve(with_topology(user)));
    for (size_t i = 0; i < user.size(); ++i) {
        auto less = user;
        less.erase(less.begin() + static_cast<std::ptrdiff_t>(i));
        EXPECT_TRUE(s.solve(with_topology(less))) << "user group " << user[i] << " could go, the topology suffices";
    }
}

TEST(EncoderSat, SolvesUnderAssumptionsAndReportsTheFailedOnes) {
    SatSolver s;
    const std::vector<Lit> c1{1, 2};
    const std::vector<Lit> c2{-1, 3};
    s.add_clause(c1);
    s.add_clause(c2);
    const std::vector<Lit> ok{-2};
    ASSERT_TRUE(s.solve(ok));
    EXPECT_TRUE(s.model_value(1));
    EXPECT_TRUE(s.model_value(3));
    EXPECT_FALSE(s.model_value_of(2));
    const std::vector<Lit> bad{4, -2, -3};
    ASSERT_FALSE(s.solve(bad));
    auto failed = s.failed_assumptions();
    std::sort(failed.begin(), failed.end());
    EXPECT_EQ(failed, (std::vector<Lit>{-3, -2})) << "4 plays no part in the conflict";
    EXPECT_EQ(s.solve_calls(), 2U);
}

TEST(EncoderSat, SelectorsSwitchGroupsOnAndOff) {
    Cnf cnf;
    const Var x = cnf.new_var();
    const GroupId g = cnf.add_group(prov(Origin::User, 1, "x"), 0);
    const GroupId h = cnf.add_group(prov(Origin::User, 2, "not x"), 1);
    cnf.add_clause({x}, g);
    cnf.add_clause({-x}, h);
    SatSolver s = make_solver(cnf);
    EXPECT_FALSE(s.solve(cnf.selectors(cnf.all_groups())));
    const std::vector<GroupId> only_g{g};
    EXPECT_TRUE(s.solve(cnf.selectors(only_g)));
    EXPECT_TRUE(s.model_value(x));
}

TEST(EncoderDimacs, ExportsAgreeWithMinisatAndPicosat) {
    if (!ExternalSolver::available("minisat") || !ExternalSolver::available("picosat"))
        GTEST_SKIP() << "SKIPPED: /usr/bin/minisat or /usr/bin/picosat not installed";
    ExternalSolver ext;
    std::mt19937 rng(11);
    int unsat = 0;
    for (int i = 0; i < 40; ++i) {
        const Cnf cnf = random_cnf(rng, 6, 8, 3);
        std::vector<GroupId> subset;
        for (GroupId g = 0; g < cnf.groups().size(); ++g)
            if (rng() % 3 != 0) subset.push_back(g);
        SatSolver s = make_solver(cnf);
        const bool sat = s.solve(cnf.selectors(subset));
        unsat += sat ? 0 : 1;
        const int expected = sat ? 10 : 20;
        EXPECT_EQ(exit_code_with(ext, "minisat", cnf, subset), expected);
        EXPECT_EQ(exit_code_with(ext, "picosat", cnf, subset), expected);
    }
    EXPECT_GT(unsat, 3) << "the random instances should include unsatisfiable queries";
}

TEST(EncoderDimacs, NamesGroupsSelectorsAndVariables) {
    Cnf cnf;
    const Var x = cnf.new_var();
    cnf.set_name(x, "b@0");
    const GroupId g = cnf.add_group(prov(Origin::User, 4, "If you are sensing person\nthen do not r5"), 2);
    cnf.add_clause({-x}, g);
    cnf.add_clause({x});
    DimacsQuery q;
    q.groups = std::vector<GroupId>{};
    q.comments.push_back("deadlock of state 3");
    const std::string text = to_dimacs(cnf, q);
    EXPECT_NE(text.find("c deadlock of state 3\n"), std::string::npos) << text;
    EXPECT_NE(text.find("c group 0 sys_trans line 4 If you are sensing person then do not r5\n"), std::string::npos)
        << text;
    EXPECT_NE(text.find("c selector 0 2\n"), std::string::npos) << text;
    EXPECT_NE(text.find("c var 1 b@0\n"), std::string::npos) << text;
    EXPECT_NE(text.find("p cnf 2 3\n-1 -2 0\n1 0\n-2 0\n"), std::string::npos) << text;
}

TEST(EncoderMus, RandomCoresAreMinimalByAnIndependentSolver) {
    if (!ExternalSolver::available("minisat")) GTEST_SKIP() << "SKIPPED: /usr/bin/minisat not installed";
    ExternalSolver ext;
    std::mt19937 rng(5);
    int cores = 0;
    for (int i = 0; i < 30; ++i) {
        const Cnf cnf = random_cnf(rng, 7, 10, 2);
        for (const bool rotation : {true, false}) {
            MusOptions o;
            o.model_rotation = rotation;
            const MusResult r = group_mus(cnf, o);
            EXPECT_EQ(r.unsat, exit_code_with(ext, "minisat", cnf, cnf.all_groups()) == 20);
            if (!r.unsat) continue;
            EXPECT_TRUE(r.minimal);
            EXPECT_GE(r.sat_calls, 1U);
            EXPECT_LE(r.sat_calls, cnf.groups().size() + 4) << "one call per group, one per level, one at the start";
            expect_minimal_core(ext, cnf, r.core);
            expect_user_part_minimal_given_all_topology(cnf, r.core);
            ++cores;
        }
    }
    EXPECT_GT(cores, 10);
}

TEST(EncoderMus, ManyRandomCoresAreMinimal) {
    // Wider coverage than the test above, checked on fresh in-process solvers.
    std::mt19937 rng(99);
    uint64_t rotated = 0;
    for (int i = 0; i < 400; ++i) {
        const int groups = 4 + static_cast<int>(rng() % 12);
        const Cnf cnf = random_cnf(rng, 4 + static_cast<int>(rng() % 5), groups, static_cast<int>(rng() % 3));
        const MusResult r = group_mus(cnf);
        if (!r.unsat) continue;
        rotated += r.rotated;
        SatSolver s = make_solver(cnf);
        ASSERT_FALSE(s.solve(cnf.selectors(r.core)));
        for (size_t k = 0; k < r.core.size(); ++k) {
            auto less = r.core;
            less.erase(less.begin() + static_cast<std::ptrdiff_t>(k));
            ASSERT_TRUE(s.solve(cnf.selectors(less))) << "instance " << i << ": group " << r.core[k] << " not needed";
        }
        expect_user_part_minimal_given_all_topology(cnf, r.core);
    }
    EXPECT_GT(rotated, 50U);
}

// Groups in every core (those a first MUS found necessary with all groups present: each is
// needed by every unsatisfiable subset) given as necessary: the core is still unsatisfiable
// and minimal (checked on a fresh solver), keeps them, and needs fewer SAT calls in all
// (not always: refinement and model rotation take other paths).
TEST(EncoderMus, NecessaryGroupsStayAndAreNotTried) {
    std::mt19937 rng(17);
    uint64_t calls = 0, calls_given = 0;
    for (int i = 0; i < 300; ++i) {
        const Cnf cnf = random_cnf(rng, 4 + static_cast<int>(rng() % 5), 4 + static_cast<int>(rng() % 10), 1);
        const MusResult first = group_mus(cnf);
        if (!first.unsat) continue;
        SatSolver s = make_solver(cnf);
        std::vector<GroupId> necessary;  // needed by every unsatisfiable subset: UNSAT fails without it
        for (const GroupId g : cnf.all_groups()) {
            std::vector<GroupId> rest;
            for (const GroupId h : cnf.all_groups())
                if (h != g) rest.push_back(h);
            if (s.solve(cnf.selectors(rest))) necessary.push_back(g);
        }
        MusOptions o;
        o.necessary = necessary;
        const MusResult r = group_mus(cnf, o);
        ASSERT_TRUE(r.unsat);
        ASSERT_FALSE(s.solve(cnf.selectors(r.core))) << "instance " << i;
        for (size_t k = 0; k < r.core.size(); ++k) {
            auto less = r.core;
            less.erase(less.begin() + static_cast<std::ptrdiff_t>(k));
            ASSERT_TRUE(s.solve(cnf.selectors(less))) << "instance " << i << ": group " << r.core[k] << " not needed";
        }
        for (const GroupId g : necessary) EXPECT_TRUE(std::binary_search(r.core.begin(), r.core.end(), g));
        calls += first.sat_calls;
        calls_given += r.sat_calls;
    }
    EXPECT_LT(calls_given * 5, calls * 4) << calls_given << " SAT calls against " << calls;
}

TEST(EncoderMus, TopologyIsKeptWhenAUserSentenceWouldDoAsWell) {
    for (const bool topology_first : {true, false}) {
        Cnf cnf;
        const Var x = cnf.new_var();
        cnf.add_clause({x});  // hard: the situation
        const auto user = prov(Origin::User, 3, "Always not porch");
        const auto topo = prov(Origin::Topology, 0, "");
        const GroupId a = cnf.add_group(topology_first ? topo : user, 0);
        const GroupId b = cnf.add_group(topology_first ? user : topo, 1);
        cnf.add_clause({-x}, a);
        cnf.add_clause({-x}, b);
        const MusResult r = group_mus(cnf);
        ASSERT_TRUE(r.unsat);
        EXPECT_EQ(r.core, std::vector<GroupId>{topology_first ? a : b});
        MusOptions o;  // an explicit order overrides the origins
        o.order = {topology_first ? a : b};
        EXPECT_EQ(group_mus(cnf, o).core, std::vector<GroupId>{topology_first ? b : a});
    }
}

TEST(EncoderMus, HardClausesAreNeverBlamed) {
    Cnf cnf;
    const Var x = cnf.new_var();
    const GroupId g = cnf.add_group(prov(Origin::User, 1, "x"), 0);
    cnf.add_clause({x}, g);
    cnf.add_clause({x});
    cnf.add_clause({-x});
    const MusResult r = group_mus(cnf);
    EXPECT_TRUE(r.unsat);
    EXPECT_TRUE(r.core.empty());
}

TEST(EncoderMus, RespectsAssumptionsAndStartingGroups) {
    Cnf cnf;
    const Var x = cnf.new_var();
    const Var y = cnf.new_var();
    const GroupId gx = cnf.add_group(prov(Origin::User, 1, "not x"), 0);
    const GroupId gy = cnf.add_group(prov(Origin::User, 2, "not y"), 1);
    const GroupId gxy = cnf.add_group(prov(Origin::User, 3, "x or y"), 2);
    cnf.add_clause({-x}, gx);
    cnf.add_clause({-y}, gy);
    cnf.add_clause({x, y}, gxy);
    EXPECT_EQ(group_mus(cnf).core, (std::vector<GroupId>{gx, gy, gxy}));
    MusOptions o;
    o.assumptions = {x};
    EXPECT_EQ(group_mus(cnf, o).core, std::vector<GroupId>{gx});
    MusOptions start;
    start.groups = std::vector<GroupId>{gx, gxy};
    EXPECT_FALSE(group_mus(cnf, start).unsat);
}

TEST(EncoderMus, ModelRotationSavesSatCalls) {
    // A chain x1, x1 -> x2, ..., x(n-1) -> xn, !xn: every group is necessary.
    Cnf cnf;
    const int n = 12;
    for (int i = 0; i < n; ++i) (void)cnf.new_var();
    auto group = [&](std::vector<Lit> c, uint32_t i) {
        cnf.add_clause(std::move(c), cnf.add_group(prov(Origin::User, i + 1, "link"), i));
    };
    group({1}, 0);
    for (int i = 1; i < n; ++i) group({-i, i + 1}, static_cast<uint32_t>(i));
    group({-n}, static_cast<uint32_t>(n));
    MusOptions plain;
    plain.model_rotation = false;
    const MusResult without = group_mus(cnf, plain);
    const MusResult with = group_mus(cnf);
    EXPECT_EQ(without.core.size(), static_cast<size_t>(n + 1));
    EXPECT_EQ(with.core, without.core);
    EXPECT_LT(with.sat_calls, without.sat_calls);
    EXPECT_GT(with.rotated, 0U);
}

}  // namespace
}  // namespace gr1x::encoder
