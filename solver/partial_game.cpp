#include "solver/partial_game.h"

#include "spec/invariant.h"

namespace gr1x {

namespace {

// Arena::expanded as built, while the unexpanded states count as lost (they are then
// "expanded" with their one move, so that the diagnosis reads a whole game).
uint32_t lose_unexpanded(Arena& a) {
    const uint32_t built = a.expanded;
    const uint32_t n = a.num_states();
    const uint32_t moves = a.num_moves();
    GR1X_ASSERT(a.move_begin[built] == moves);
    const uint32_t edges = a.num_edges();
    for (uint32_t s = built; s < n; ++s) {
        a.move_begin[s] = moves + (s - built);
        a.move_state.push_back(s);
        a.move_input.push_back(0);  // no input: these moves are read by fixpoints only
        a.edge_begin.push_back(edges);
    }
    a.move_begin[n] = a.num_moves();
    a.expanded = n;
    return built;
}

void win_unexpanded(Arena& a, uint32_t built) {
    const uint32_t moves = a.move_begin[built];
    for (uint32_t s = built; s <= a.num_states(); ++s) a.move_begin[s] = moves;
    a.move_state.resize(moves);
    a.move_input.resize(moves);
    a.edge_begin.resize(size_t{moves} + 1);
    a.expanded = built;
}

struct Solved {
    bool realizable = false;
    SysFixpoint fp;
};

Solved solve_on(const Arena& a, InitSemantics init, const ResourceBudget& budget, PartialVerdict& v) {
    SysFixpointOptions fo;
    fo.budget = &budget;
    fo.keep_going = [&](const Bitset& upper) { return initial_condition_holds(a, upper, init); };
    Solved s{false, solve_sys_fixpoint(a, fo)};
    s.realizable = s.fp.complete && initial_condition_holds(a, s.fp.winning, init);
    v.fixpoint_iterations += s.fp.iterations;
    v.attractor_passes += s.fp.attractor_passes;
    return s;
}

// The classification both bounds give, when they give the same (see the header).
bool same_classification(const Diagnosis& a, const Diagnosis& b) {
    return a.vacuous == b.vacuous && a.unsatisfiable == b.unsatisfiable && a.failure == b.failure &&
           a.culprit_goal == b.culprit_goal;
}

}  // namespace

bool system_wins_on_part(Arena& a, InitSemantics init, const ResourceBudget& budget, PartialVerdict& v) {
    budget.need(0, uint64_t{a.num_states() - a.expanded} * 12, [&] { return "before solving on the part built"; });
    const uint32_t built = lose_unexpanded(a);
    const bool wins = solve_on(a, init, budget, v).realizable;
    win_unexpanded(a, built);
    return wins;
}

std::optional<PartialVerdict> decide_on_part(const Gr1Spec& spec, Arena& a, InitSemantics init, bool diagnose_it,
                                             const ResourceBudget& budget) {
    GR1X_ASSERT(!a.complete());
    PartialVerdict v;
    const uint32_t n = a.num_states();
    budget.need(0, uint64_t{n - a.expanded} * 12, [&] { return "before deciding on the part built"; });
    const Solved won = solve_on(a, init, budget, v);  // the states not expanded won by the system
    const uint32_t built = lose_unexpanded(a);
    const Solved lost = won.realizable ? solve_on(a, init, budget, v) : Solved{};
    std::optional<Diagnosis> d_lost;
    if (diagnose_it && won.realizable == lost.realizable)
        d_lost = diagnose(spec, a, init, lost.realizable, &budget, won.realizable ? &lost.fp.safe : nullptr);
    win_unexpanded(a, built);
    if (won.realizable != lost.realizable) return std::nullopt;  // the part does not decide
    v.realizable = won.realizable;
    if (!diagnose_it) return v;
    // diagnose() on the part as built needs its satisfiability decided there.
    if (!v.realizable && !cooperatively_satisfiable(a, init).has_value()) return std::nullopt;
    Diagnosis d_won = diagnose(spec, a, init, v.realizable, &budget, &won.fp.safe);
    if (v.realizable && d_won.vacuous && !d_lost->vacuous) {
        // Where the part ends the environment is stuck, which counts as breaking its
        // assumptions: only the whole arena could tell whether the robot can force that.
        d_lost->vacuity_unknown = true;
        d_lost->summary =
            "Realizable: a controller exists (decided on a part of the game, which cannot tell whether the robot "
            "could also win by forcing the environment to break its assumptions).";
        v.diagnosis = std::move(d_lost);
        return v;
    }
    if (!same_classification(d_won, *d_lost) || d_won.vacuous) return std::nullopt;
    v.diagnosis = std::move(d_won);
    return v;
}

}  // namespace gr1x
