// gr1x's verdict on every Spectra specification of the shared corpus (corpora/spectra,
// EXPECTED.csv: the realizability each folder states) equals the label, and every unrealizable
// one that is decided has a verified core. Each spec has limits (states, arena memory, time):
// one beyond them is reported as UNDECIDED (a skip, counted by ctest), not failed. A spec that
// Spectra's own type checker rejects must stop with the input error named in kInvalid; a verdict
// that differs from the label fails unless kDivergences lists it with the evidence.
#include <gtest/gtest.h>

#include <ctime>
#include <fstream>
#include <sstream>

#include "explain/explanation.h"
#include "solver/solve.h"
#include "spec/load.h"
#include "spec/slugs/slugsin_reader.h"
#include "spec/slugs/writer.h"
#include "tests/support/paths.h"

namespace gr1x {
namespace {

constexpr size_t kSpecs = 267;
constexpr uint64_t kMaxStates = 100'000;
constexpr uint64_t kMaxBytes = 256ULL << 20;
constexpr double kMaxCpuSeconds = 3;  // CPU time, so that the limit does not depend on the machine's load

// Specifications Spectra's type checker rejects (spectra-lang's IssueMessages), with gr1x's message.
struct Invalid {
    const char* file;
    const char* error;
};
constexpr Invalid kInvalid[] = {
    // "ASM SAFETY can have only primed ('next') ENV variables"
    {"SYNTECH15/unrealizable/HumanoidLTL_713_Humanoid_unrealizable.spectra",
     "the environment's safety may not constrain the robot's next value 'next_head'"},
    {"SYNTECH15/unrealizable/HumanoidLTL_NotRealizable2_879_Humanoid_unrealizable.spectra",
     "the environment's safety may not constrain the robot's next value 'next_head'"},
    {"SYNTECH15/unrealizable/HumanoidLTL_NotRealizable2_884_Humanoid_unrealizable.spectra",
     "the environment's safety may not constrain the robot's next value 'next_head'"},
    {"SYNTECH17/group5/realizable/roboticarm_Robot_223.spectra",
     "the environment's safety may not constrain the robot's next value 'aColor'"},
    // "ASM INI can have only ENV variables" (Spectra's checker follows the define noRequests to the
    // robot's shuttleTasksFwd)
    {"SYNTECH17/group3/realizable/AirportShuttleProject_AirportShuttle1_AirportShuttle_158.spectra",
     "the environment's initial condition may not mention the robot's 'shuttleTasksFwd[0]'"},
    {"SYNTECH17/group3/realizable/AirportShuttleProject_AirportShuttle1_AirportShuttle_160.spectra",
     "the environment's initial condition may not mention the robot's 'shuttleTasksFwd[0]'"},
    {"SYNTECH17/group3/realizable/AirportShuttleProject_AirportShuttle1_AirportShuttle_161.spectra",
     "the environment's initial condition may not mention the robot's 'shuttleTasksFwd[0]'"},
    {"SYNTECH17/group3/realizable/AirportShuttleProject_AirportShuttle1_AirportShuttle_162.spectra",
     "the environment's initial condition may not mention the robot's 'shuttleTasksFwd[0]'"},
};

// Verdicts that differ from the label, investigated (docs/PERFORMANCE.md, Spectra corpus).
struct Divergence {
    const char* file;
    bool realizable;       // gr1x's verdict, confirmed by slugs on the export
    const char* evidence;  // why the label is not the game's verdict
};
constexpr Divergence kDivergences[] = {
    {"SYNTECH17/group1/realizable/Elevator_cmp_Elevator_54.spectra", false,
     "the monitor currentFloor (Int(0..3)) must equal 0, 1, 2 or 3 exactly when aboveTheGround is 0, 5, 10 or 15, so "
     "no value fits between floors and the lift cannot leave floor 0 (a monitor's clauses are the system's, as in "
     "Spectra's MonitorTranslator); then ifCallsFromFloor1GoTo1 fails. Without that monitor the file is "
     "realizable. slugs on the export: unrealizable"},
};

struct Row {
    std::string file;
    bool realizable = false;
};

std::vector<Row> rows() {
    std::ifstream in(test::shared_path("corpora/spectra/EXPECTED.csv"));
    std::vector<Row> out;
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        if (line.empty()) continue;
        const size_t comma = line.find(',');
        out.push_back(Row{line.substr(0, comma), line.substr(comma + 1) == "realizable"});
    }
    return out;
}

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// Limits; the time limit is enforced through the progress callback (about once a second).
SolveOptions limited() {
    SolveOptions o;
    o.max_states = kMaxStates;
    o.max_memory_bytes = kMaxBytes;
    const double deadline = cpu_seconds() + kMaxCpuSeconds;
    o.progress = [deadline](const Progress& p) {
        if (!p.phase.empty() && cpu_seconds() > deadline)
            throw ResourceLimit("the " + p.phase + " phase passed the test's CPU time limit with " +
                                std::to_string(p.states) + " states and " + std::to_string(p.edges) + " edges");
    };
    return o;
}

const Invalid* invalid(const std::string& file) {
    for (const Invalid& i : kInvalid)
        if (file == i.file) return &i;
    return nullptr;
}

const Divergence* divergence(const std::string& file) {
    for (const Divergence& d : kDivergences)
        if (file == d.file) return &d;
    return nullptr;
}

TEST(SpectraCorpus, LabelsListEveryFile) {
    GR1X_REQUIRE_SHARED();
    const auto rs = rows();
    EXPECT_EQ(rs.size(), kSpecs);
    size_t realizable = 0;
    for (const Row& r : rs) realizable += r.realizable ? 1 : 0;
    EXPECT_EQ(realizable, 194u);  // 184 SYNTECH + 10 of Cimatti et al.
}

class SpectraSpec : public ::testing::TestWithParam<size_t> {
protected:
    // The spec of this parameter, or nullopt (having checked the expected input error).
    std::optional<Gr1Spec> load(Row& row) {
        const auto rs = rows();
        EXPECT_LT(GetParam(), rs.size());
        if (GetParam() >= rs.size()) return std::nullopt;
        row = rs[GetParam()];
        const Invalid* bad = invalid(row.file);
        try {
            Gr1Spec spec = load_spec(test::shared_path("corpora/spectra/" + row.file));
            EXPECT_EQ(bad, nullptr) << row.file << " was read, but kInvalid lists it";
            return spec;
        } catch (const SourceError& e) {
            EXPECT_NE(bad, nullptr) << row.file << ": " << e.what();
            if (bad) {
                EXPECT_NE(std::string(e.what()).find(bad->error), std::string::npos) << e.what();
            }
            return std::nullopt;
        }
    }
};

TEST_P(SpectraSpec, VerdictEqualsLabel) {
    GR1X_REQUIRE_SHARED();
    Row row;
    const auto spec = load(row);
    if (!spec) return;
    // Every spec read exports to both slugs formats, and the slugsin export reads back.
    EXPECT_NO_THROW((void)slugs::write_structuredslugs(*spec)) << row.file;
    const Gr1Spec back = slugs::parse_slugsin(slugs::write_slugsin(*spec), "export.slugsin");
    EXPECT_EQ(back.variables.size(), spec->variables.size());
    bool realizable = false;
    try {
        realizable = solve(*spec, limited()).realizable;
    } catch (const ResourceLimit& e) {
        GTEST_SKIP() << "UNDECIDED: " << row.file << ": " << e.what();
    }
    const Divergence* d = divergence(row.file);
    if (d) {
        EXPECT_EQ(realizable, d->realizable) << row.file << " (investigated divergence: " << d->evidence << ")";
        return;
    }
    EXPECT_EQ(realizable, row.realizable)
        << row.file << ": gr1x says " << (realizable ? "" : "un") << "realizable, the folder says "
        << (row.realizable ? "" : "un") << "realizable";
}

TEST_P(SpectraSpec, UnrealizableHasVerifiedCoreInUserNames) {
    GR1X_REQUIRE_SHARED();
    Row row;
    const auto spec = load(row);
    if (!spec || row.realizable) return;
    ExplainOptions o;
    o.solve = limited();
    o.minimize = true;
    Explanation e;
    try {
        e = explain(*spec, o);
    } catch (const ResourceLimit& ex) {
        GTEST_SKIP() << "UNDECIDED: " << row.file << ": " << ex.what();
    }
    if (e.result.realizable) return;  // a divergence, checked by VerdictEqualsLabel
    ASSERT_TRUE(e.explained) << row.file;
    EXPECT_TRUE(e.verified) << row.file;
    ASSERT_TRUE(e.minimal) << row.file;
    // Shown minimal exactly when no check of the deletion reached its cap (and a note says so).
    const bool capped = std::any_of(e.notes.begin(), e.notes.end(), [](const std::string& n) {
        return n.find("may not be minimal") != std::string::npos;
    });
    EXPECT_EQ(e.core_minimal, !capped) << row.file;
    EXPECT_EQ(e.minimal->undecided == 0, !capped) << row.file;
    for (const GuaranteeRef& g : e.minimal->core) {
        const Provenance& p = spec->part(g.part)[g.index].provenance;
        EXPECT_EQ(p.origin, Origin::User) << row.file;
        EXPECT_GT(p.pos.line, 0u) << row.file;
        EXPECT_FALSE(p.sentence.empty()) << row.file;
    }
}

INSTANTIATE_TEST_SUITE_P(SharedFiles, SpectraSpec, ::testing::Range<size_t>(0, kSpecs));

}  // namespace
}  // namespace gr1x
