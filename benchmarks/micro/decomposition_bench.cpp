// LTLMoP's map decomposition (spec/ltlmop/map_workspace.h) on every .regions file of LTLMoP's
// example corpus and on the bundled apartment: the pieces of the regions, the locative areas
// the spec names, the convex cuts and the adjacency, from the parsed files (the parsing is
// not timed). A map is decomposed with the options and sentences of a spec of its folder
// that uses it, or with LTLMoP's defaults when none does.
// Reproduce: build/benchmarks/bench_decomposition_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>
#include <filesystem>

#include "spec/ltlmop/map_workspace.h"
#include "spec/text_file.h"

namespace gr1x::bench {
namespace {

using namespace gr1x::ltlmop;

namespace fs = std::filesystem;

struct Input {
    RegionsFile map;
    SpecFile spec;
};

std::string text_of(const fs::path& p) { return read_text_file(p.string(), SourcePos{p.string(), 0, 0}); }

// The map and a spec of its folder that names it (or default settings).
Input load(const fs::path& regions) {
    Input in;
    in.map = parse_regions_file(text_of(regions), regions.string());
    in.spec.path = (regions.parent_path() / "none.spec").string();
    for (const auto& e : fs::directory_iterator(regions.parent_path())) {
        if (e.path().extension() != ".spec") continue;
        const SpecFile s = parse_spec_file(text_of(e.path()), e.path().string());
        if (fs::equivalent(region_file_path(s), regions)) in.spec = s;
    }
    return in;
}

void BM_Decompose(benchmark::State& state, const fs::path& regions) {
    const Input in = load(regions);
    const RobotRegions robot = robot_regions(in.map);
    size_t pieces = 0;
    for (auto _ : state) {
        std::vector<std::string> warnings;
        const MapWorkspace mw = build_workspace(in.map, robot, in.spec, warnings);
        pieces = mw.workspace.pieces.size();
        benchmark::DoNotOptimize(pieces);
    }
    state.counters["pieces"] = static_cast<double>(pieces);
}

int register_all() {
    std::vector<fs::path> maps;
    const fs::path corpus = fs::path(GR1X_SHARED_DIR) / "corpora/ltlmop-examples";
    if (fs::exists(corpus))
        for (const auto& e : fs::recursive_directory_iterator(corpus))
            if (e.path().extension() == ".regions") maps.push_back(e.path());
    std::sort(maps.begin(), maps.end());
    maps.push_back(fs::path(GR1X_SOURCE_DIR) / "examples/apartment/apartment.regions");
    for (const fs::path& m : maps)
        benchmark::RegisterBenchmark(fs::relative(m, m.parent_path().parent_path()).string().c_str(), BM_Decompose, m)
            ->Unit(benchmark::kMillisecond);
    return 0;
}

const int kRegistered = register_all();

}  // namespace
}  // namespace gr1x::bench

BENCHMARK_MAIN();
