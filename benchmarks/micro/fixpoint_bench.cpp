// Micro-benchmarks of the GR(1) fixpoint on fixed arenas of the grid family
// (benchmarks/families/grid_family.h): one attractor pass, and the whole fixpoint of the
// realizable and the livelock variants (no early exit).
// Reproduce: build/benchmarks/bench_fixpoint_bench --benchmark_counters_tabular=true
#include <benchmark/benchmark.h>

#include <algorithm>

#include "benchmarks/families/grid_family.h"
#include "solver/arena.h"
#include "solver/sys_fixpoint.h"

namespace gr1x::bench {
namespace {

Arena grid_arena(const benchmark::State& state, GridVariant variant) {
    GridParams p;
    p.n = static_cast<uint32_t>(state.range(0));
    p.doors = static_cast<uint32_t>(state.range(1));
    p.goals = 2;
    p.variant = variant;
    return build_arena(make_grid_spec(p));
}

void set_edge_counters(benchmark::State& state, const Arena& a, uint64_t passes) {
    state.counters["states"] = static_cast<double>(a.num_states());
    state.counters["edges"] = static_cast<double>(a.num_edges());
    state.counters["passes"] = static_cast<double>(passes);
    // Seconds per iteration / (edges * passes), shown in ns.
    state.counters["ns_per_edge_pass"] = benchmark::Counter(
        static_cast<double>(a.num_edges()) * static_cast<double>(std::max<uint64_t>(1, passes)),
        benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
}

// solver/ has no entry point for a single attractor, so this is a fixpoint made of two
// attractor passes only: with no system goal (FALSE) and the environment goal "door 0 is
// open", nu X (the states where the robot could wait forever while door 0 stays shut) loses
// every state, since the environment can always open door 0; so each pass counts every edge,
// removes every state and walks the reverse edges. Z is empty after the first outer iteration
// and stable after the second: two passes, each the worst case of an attractor (everything
// touched). s_per_pass is the benchmark's time / passes.
void BM_AttractorPass(benchmark::State& state) {
    const Arena a = grid_arena(state, GridVariant::Realizable);
    GoalSets goals;
    goals.env = {a.env_goals.at(0)};
    goals.sys = {Bitset(a.num_edges())};
    uint64_t passes = 0;
    for (auto _ : state) {
        const SysFixpoint fp = solve_sys_fixpoint(a, goals, SysFixpointOptions{});
        passes = fp.attractor_passes;
        benchmark::DoNotOptimize(fp.winning.count());
    }
    set_edge_counters(state, a, passes);
    state.counters["s_per_pass"] =
        benchmark::Counter(static_cast<double>(std::max<uint64_t>(1, passes)),
                           benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// The whole fixpoint W on the arena's own goals, to the end (no early exit).
void full_fixpoint(benchmark::State& state, GridVariant variant) {
    const Arena a = grid_arena(state, variant);
    uint64_t passes = 0;
    uint32_t iterations = 0;
    for (auto _ : state) {
        const SysFixpoint fp = solve_sys_fixpoint(a, SysFixpointOptions{});
        passes = fp.attractor_passes;
        iterations = fp.iterations;
        benchmark::DoNotOptimize(fp.winning.count());
    }
    set_edge_counters(state, a, passes);
    state.counters["z_iterations"] = static_cast<double>(iterations);
}

void BM_FullFixpointRealizable(benchmark::State& state) { full_fixpoint(state, GridVariant::Realizable); }
void BM_FullFixpointLivelock(benchmark::State& state) { full_fixpoint(state, GridVariant::Livelock); }

BENCHMARK(BM_AttractorPass)->Args({8, 2})->Args({16, 3})->Args({32, 4})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullFixpointRealizable)->Args({8, 2})->Args({16, 3})->Args({32, 4})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FullFixpointLivelock)->Args({8, 2})->Args({16, 3})->Args({32, 4})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace gr1x::bench

BENCHMARK_MAIN();
