// Micro-benchmarks of the explicit solver on the grid family (benchmarks/families):
// arena build throughput and bytes per edge, and fixpoint time per edge per attractor pass.
// Reproduce: build/benchmarks/bench_solver_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include "benchmarks/families/grid_family.h"
#include "solver/arena.h"
#include "solver/sys_fixpoint.h"

namespace gr1x::bench {
namespace {

GridParams params(const benchmark::State& state) {
    GridParams p;
    p.n = static_cast<uint32_t>(state.range(0));
    p.doors = static_cast<uint32_t>(state.range(1));
    p.goals = 2;
    return p;
}

void BM_ArenaBuild(benchmark::State& state) {
    const Gr1Spec spec = make_grid_spec(params(state));
    uint64_t edges = 0;
    uint64_t bytes = 0;
    uint64_t states = 0;
    for (auto _ : state) {
        const Arena a = build_arena(spec);
        edges = a.num_edges();
        bytes = a.bytes();
        states = a.num_states();
        benchmark::DoNotOptimize(a.edge_target.data());
    }
    state.counters["states"] = static_cast<double>(states);
    state.counters["edges"] = static_cast<double>(edges);
    state.counters["edges_per_s"] =
        benchmark::Counter(static_cast<double>(edges), benchmark::Counter::kIsIterationInvariantRate);
    state.counters["bytes_per_edge"] = static_cast<double>(bytes) / static_cast<double>(std::max<uint64_t>(1, edges));
}

void BM_Fixpoint(benchmark::State& state) {
    const Gr1Spec spec = make_grid_spec(params(state));
    const Arena a = build_arena(spec);
    uint64_t passes = 0;
    for (auto _ : state) {
        const SysFixpoint fp = solve_sys_fixpoint(a, SysFixpointOptions{});
        passes = fp.attractor_passes;
        benchmark::DoNotOptimize(fp.winning.count());
    }
    state.counters["edges"] = static_cast<double>(a.num_edges());
    state.counters["passes"] = static_cast<double>(passes);
    // Seconds per iteration / (edges * passes), shown in ns.
    state.counters["ns_per_edge_pass"] = benchmark::Counter(
        static_cast<double>(a.num_edges()) * static_cast<double>(passes),
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}

BENCHMARK(BM_ArenaBuild)->Args({8, 2})->Args({16, 3})->Args({32, 4})->Args({48, 5})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Fixpoint)->Args({8, 2})->Args({16, 3})->Args({32, 4})->Args({48, 5})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gr1x::bench

BENCHMARK_MAIN();
