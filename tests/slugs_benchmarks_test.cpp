// gr1x's verdict on every shared slugs benchmark equals slugs' (SLUGS_REFERENCE.csv),
// under the format's default semantics (env-all-sys-exists). Instances beyond explicit
// reach (more than kMaxStates reachable states) are skipped, saying so: that is where the
// symbolic solvers win (docs/PERFORMANCE.md), not a pass.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/solve.h"
#include "spec/load.h"
#include "spec/slugs/slugsin_reader.h"
#include "spec/slugs/writer.h"
#include "tests/support/paths.h"
#include "tests/support/slugs_reference.h"

namespace gr1x {
namespace {

constexpr uint64_t kMaxStates = 700'000;
constexpr uint64_t kMaxBytes = 1ULL << 30;

using Reference = test::SlugsReference;
std::vector<Reference> references() { return test::slugs_references(); }

TEST(SlugsBenchmarks, ReferenceListsEveryFile) {
    GR1X_REQUIRE_SHARED();
    size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(test::shared_path("benchmarks/slugs")))
        files += e.path().extension() == ".structuredslugs" ? 1 : 0;
    EXPECT_EQ(references().size(), files);
    EXPECT_EQ(files, 20U);
}

class SlugsBenchmark : public ::testing::TestWithParam<size_t> {};

TEST_P(SlugsBenchmark, VerdictEqualsSlugs) {
    GR1X_REQUIRE_SHARED();
    const auto refs = references();
    ASSERT_LT(GetParam(), refs.size());
    const Reference& ref = refs[GetParam()];
    const Gr1Spec spec = load_spec(test::shared_path("benchmarks/slugs/" + ref.file));
    SolveOptions o;
    o.max_states = kMaxStates;
    o.max_memory_bytes = kMaxBytes;
    try {
        const SolveResult r = solve(spec, o);
        EXPECT_EQ(r.realizable ? "realizable" : "unrealizable", ref.verdict) << ref.file;
    } catch (const ResourceLimit& e) {
        GTEST_SKIP() << "SKIPPED: " << ref.file << " is beyond explicit-state reach here: " << e.what();
    }
}

// An invariant: the slugsin form that gr1x writes (integers as bits, sums and comparisons as
// circuits) is the same game once read back, integers recovered: the same verdict, states and
// edges as the structuredslugs file.
TEST_P(SlugsBenchmark, SlugsinFormIsTheSameGame) {
    GR1X_REQUIRE_SHARED();
    const auto refs = references();
    ASSERT_LT(GetParam(), refs.size());
    const Reference& ref = refs[GetParam()];
    const Gr1Spec spec = load_spec(test::shared_path("benchmarks/slugs/" + ref.file));
    const Gr1Spec back = slugs::parse_slugsin(slugs::write_slugsin(spec), ref.file + ".slugsin");
    SolveOptions o;
    o.max_states = kMaxStates;
    o.max_memory_bytes = kMaxBytes;
    // The whole reachable arena: both shortcuts depend on how a conjunct is written (the writer
    // folds factory_assembly's `movingcounter' = 0`, one value, to TRUE, which leaves a
    // current-state guarantee that lets the lost replies be left out of the slugsin form only).
    o.drop_unread_variables = false;
    o.prune_lost_states = false;
    SolveResult direct;
    try {
        direct = solve(spec, o);
    } catch (const ResourceLimit& e) {
        GTEST_SKIP() << "SKIPPED: " << ref.file << " is beyond explicit-state reach here: " << e.what();
    }
    const SolveResult read_back = solve(back, o);
    EXPECT_EQ(read_back.realizable, direct.realizable) << ref.file;
    EXPECT_EQ(read_back.stats.states, direct.stats.states) << ref.file;
    EXPECT_EQ(read_back.stats.env_moves, direct.stats.env_moves) << ref.file;
    EXPECT_EQ(read_back.stats.edges, direct.stats.edges) << ref.file;
}

INSTANTIATE_TEST_SUITE_P(SharedFiles, SlugsBenchmark, ::testing::Range<size_t>(0, 20));

}  // namespace
}  // namespace gr1x
