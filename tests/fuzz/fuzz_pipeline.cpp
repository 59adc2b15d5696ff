// libFuzzer target: the whole pipeline on tiny specs. A structuredslugs text is read, solved
// with small limits (also first keeping one reply per move, for the same verdict), and
// explained (or its controller model-checked); every strategy and counterstrategy gr1x
// produces must pass gr1x's own checker, and an explanation's core must be verified.
#include <cstdlib>

#include "explain/explanation.h"
#include "solver/verify.h"
#include "spec/slugs/structured_reader.h"
#include "tests/fuzz/fuzz_input.h"

namespace {

using namespace gr1x;

// The product of the domain sizes: the arena has at most this many states.
double state_space(const Gr1Spec& spec) {
    double n = 1;
    for (const auto& v : spec.variables) n *= static_cast<double>(v.domain_size());
    return n;
}

void check(bool ok) {
    if (!ok) std::abort();
}

void run(const Gr1Spec& spec) {
    SolveOptions solve;
    solve.max_states = 4096;
    solve.max_memory_bytes = 64ULL << 20;
    solve.strategy = true;
    solve.counterstrategy = true;
    const SolveResult r = gr1x::solve(spec, solve);
    // The verdict alone, first keeping one reply per move: the same verdict.
    SolveOptions one;
    one.max_states = solve.max_states;
    one.max_memory_bytes = solve.max_memory_bytes;
    one.diagnose = true;
    one.one_reply_first = true;
    check(gr1x::solve(spec, one).realizable == r.realizable);
    if (r.realizable) {
        check(r.strategy.has_value() && verify_strategy(spec, *r.strategy, spec.init).ok);
        return;
    }
    check(r.counterstrategy.has_value() && verify_counterstrategy(spec, *r.counterstrategy, spec.init).ok);
    // The same from parts of the arena (1, 4, 16, ... states), as explain takes it.
    SolveOptions part = solve;
    part.strategy = false;
    part.diagnose = true;
    part.counterstrategy_on_part = true;
    part.grow_from_states = 1;
    const SolveResult p = gr1x::solve(spec, part);
    check(!p.realizable && p.counterstrategy.has_value() &&
          verify_counterstrategy(spec, *p.counterstrategy, spec.init).ok);
    ExplainOptions options;
    options.solve = solve;
    options.max_depth = 8;
    options.minimize = true;
    const Explanation e = explain(spec, options);
    check(!e.result.realizable);
    if (e.explained) check(e.verified);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    if (size > 4096) return 0;
    fuzz::expect_clean([&] {
        const Gr1Spec spec = slugs::parse_structuredslugs(fuzz::as_text(data, size), "f.structuredslugs");
        validate(spec, true);
        // Up to 128 states, so at most 128 * 128 moves and edges: the arena's limits are
        // another target's concern, this one is about the answers.
        if (state_space(spec) > 128) return;
        run(spec);
    });
    return 0;
}
