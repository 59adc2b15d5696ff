#include "explain/all_cores.h"

#include <algorithm>

#include "encoder/sat.h"

namespace gr1x {

namespace {

using encoder::Lit;

// Map variable of group g: g + 1 (true: g is in the seed).
Lit in(size_t g) { return static_cast<Lit>(g + 1); }

// A maximal unexplored subset: the map's model, extended group by group while the map
// allows (cheap SAT calls that save realizability checks).
std::vector<bool> maximal_seed(encoder::SatSolver& map, size_t n) {
    std::vector<bool> seed(n, false);
    std::vector<Lit> chosen;
    for (size_t g = 0; g < n; ++g) {
        seed[g] = map.model_value(in(g));
        if (seed[g]) chosen.push_back(in(g));
    }
    // A group that fails once fails for good (the set only grows), so at the end the last
    // model's true groups are exactly the chosen ones: the seed is a model of the map.
    for (size_t g = 0; g < n; ++g) {
        if (seed[g]) continue;
        chosen.push_back(in(g));
        seed[g] = map.solve(chosen);
        if (!seed[g]) chosen.pop_back();
    }
    return seed;
}

// Adds groups to the realizable `set` while it stays realizable.
void grow(RealizabilityOracle& oracle, std::vector<bool>& set) {
    for (size_t g = 0; g < set.size(); ++g) {
        if (set[g]) continue;
        set[g] = true;
        if (!oracle.realizable(set)) set[g] = false;
    }
}

}  // namespace

CoreEnumeration enumerate_cores(RealizabilityOracle& oracle, uint32_t max_cores, MinimizeMethod method) {
    const size_t n = oracle.groups().size();
    const uint32_t checks_before = oracle.checks();
    encoder::SatSolver map;
    map.charge_to(oracle.budget(), "the map of the core enumeration");
    CoreEnumeration out;
    while (true) {
        if (!map.solve()) {
            out.complete = true;
            break;
        }
        std::vector<bool> seed = maximal_seed(map, n);
        std::vector<Lit> block;
        if (oracle.realizable(seed)) {
            grow(oracle, seed);
            for (size_t g = 0; g < n; ++g)
                if (!seed[g]) block.push_back(in(g));  // some group outside the maximal set
        } else {
            if (out.cores.size() == max_cores) break;
            const MinimalCore m = minimize_core(oracle, seed, method);
            for (size_t g = 0; g < n; ++g)
                if (std::find(m.core.begin(), m.core.end(), oracle.groups()[g]) != m.core.end())
                    block.push_back(-in(g));
            out.cores.push_back(m.core);
        }
        map.add_clause(block);
    }
    out.realizability_checks = oracle.checks() - checks_before;
    return out;
}

}  // namespace gr1x
