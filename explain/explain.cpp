// The analysis pipeline: solve, diagnose, extract the core, verify it, minimize it.
#include <algorithm>
#include <chrono>
#include <string>

#include "explain/closure_core.h"
#include "explain/core_check.h"
#include "explain/deadlock_core.h"
#include "explain/explanation.h"
#include "explain/livelock_core.h"
#include "solver/critical_guarantees.h"
#include "spec/text_file.h"

namespace gr1x {

namespace {

double seconds_since(std::chrono::steady_clock::time_point t) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}

// The caller's semantics and limits, for a verdict only (no machine, diagnosis or progress).
SolveOptions oracle_options(const SolveOptions& o) {
    SolveOptions s;
    s.init = o.init;
    s.max_states = o.max_states;
    s.max_memory_bytes = o.max_memory_bytes;
    s.deadline = o.deadline;
    return s;
}

// The earlier method's highlighting ([17] of the paper): every initial and safety
// condition of the robot, plus the culprit goal.
CoreSet coarse_core(const Gr1Spec& spec, const Diagnosis& d) {
    CoreSet c;
    for (uint32_t k = 0; k < spec.part(Part::SysTrans).size(); ++k)
        if (spec.part(Part::SysTrans)[k].provenance.origin == Origin::User) c.safety.push_back(k);
    if (d.culprit_goal) c.goals.push_back(*d.culprit_goal);
    return c;
}

// Minimization by realizability over every guarantee: always sound, used when no
// unrolling depth gives a verified core.
// A note when deletion kept lines whose checks reached their own cap (MinimalCore::undecided).
void note_undecided(const MinimalCore& m, Explanation& e) {
    if (m.undecided == 0) return;
    e.notes.push_back(std::to_string(m.undecided) +
                      " realizability check(s) reached the cap of a check's own arena (16 times the spec's states, or "
                      "its arena's memory times the number of guarantees and at least 64 times) or the run's "
                      "--max-states or --max-memory, where the part built did not decide: their lines are kept, so "
                      "the core is unrealizable but may not be minimal");
}

// The safety conjuncts of the deadlocks whose moves only generated constraints forbid.
std::vector<uint32_t> generated_only_safety(const Gr1Spec& spec, const Explanation& e) {
    std::vector<uint32_t> used;
    for (const DeadlockCase& d : e.deadlocks) {
        const bool user = std::any_of(d.safety.begin(), d.safety.end(), [&](uint32_t k) {
            return spec.part(Part::SysTrans)[k].provenance.origin == Origin::User;
        });
        if (!user) used.insert(used.end(), d.safety.begin(), d.safety.end());
    }
    return used;
}

// A note when the verified core names no guarantee of the user's: the assumptions with the
// fixed parts alone are unrealizable (in Spectra, often a monitor or counter that cannot
// follow the environment). The generated constraints named are those of the deadlocks that
// they alone forbid, or else those the SAT core used; at most kNamedSources.
void note_empty_core(const Gr1Spec& spec, Explanation& e) {
    constexpr size_t kNamedSources = 4;
    if (!e.verified || core_size(e.core) > 0) return;
    const std::vector<uint32_t> used = generated_only_safety(spec, e);
    std::vector<std::string> sources = generated_sources(spec, used.empty() ? e.sat_core.safety : used);
    const size_t more = sources.size() > kNamedSources ? sources.size() - kNamedSources : 0;
    sources.resize(sources.size() - more);
    if (more > 0) sources.push_back(std::to_string(more) + " more");
    e.notes.push_back("no guarantee you wrote is needed: the assumptions with " +
                      (sources.empty() ? std::string("the parts kept fixed (the map, the initial conditions)")
                                       : "the constraints of " + join(sources, ", ")) +
                      " are unrealizable alone");
}

void fall_back_to_realizability(RealizabilityOracle& oracle, Explanation& e) {
    const MinimalCore m = minimize_core(oracle, {});
    note_undecided(m, e);
    e.core = core_of(m.core);
    e.core_minimal = m.undecided == 0;
    e.method = "realizability";
    e.verified = true;
    e.verify_checks += m.realizability_checks;
    e.minimal = m;
}

// The unrolling's MUS may keep sentences that only close escapes the counterstrategy never
// needed; deletion inside the verified core (one solver call per member) removes them. The
// result is the deletion-minimal core seeded by the SAT core, which --minimize reports.
// `seed_unrealizable`: the core is unrealizable by construction (a closure), so it is
// checked only when deletion removes nothing (a removal's check shows the rest unrealizable).
// When a deadlock's moves are forbidden by generated constraints alone (a monitor that
// cannot follow the environment), the core may need no guarantee of the user's: the
// empty set is checked first (one check; deletion would make one per member), and is the
// core when it is unrealizable. The check counts in e.verify_checks either way.
std::optional<MinimalCore> empty_core(const Gr1Spec& spec, RealizabilityOracle& oracle, Explanation& e) {
    if (core_size(e.core) == 0 || generated_only_safety(spec, e).empty()) return std::nullopt;
    const std::vector<bool> none(oracle.groups().size(), false);
    const uint32_t before = oracle.checks();
    const std::optional<bool> r = oracle.try_realizable(none);
    MinimalCore m;
    m.realizability_checks = oracle.checks() - before;
    m.plain_deletion_checks = static_cast<uint32_t>(oracle.groups().size() + 1);
    e.verify_checks += m.realizability_checks;
    if (r.value_or(true)) return std::nullopt;
    return m;
}

MinimalCore trim(const Gr1Spec& spec, RealizabilityOracle& oracle, Explanation& e, bool seed_unrealizable) {
    if (const std::optional<MinimalCore> none = empty_core(spec, oracle, e)) {
        e.notes.push_back(
            "a deadlock's moves are forbidden by generated constraints alone, and without any guarantee of the "
            "SAT core the specification is still unrealizable: those guarantees were removed");
        e.core = core_of(none->core);
        e.core_minimal = true;
        return *none;
    }
    const std::vector<bool> seed = keep_vector(oracle.groups(), e.core);
    const MinimalCore m = minimize_core(oracle, seed, MinimizeMethod::Deletion, seed_unrealizable);
    e.verify_checks += m.realizability_checks;
    note_undecided(m, e);
    const CoreSet trimmed = core_of(m.core);
    if (seed_unrealizable && core_size(trimmed) == core_size(e.core)) {
        ++e.verify_checks;
        const std::optional<bool> r = oracle.try_realizable(seed);
        if (!r)
            e.notes.push_back(
                "the closure's core is unrealizable by construction; the check that confirms it "
                "reached the cap of a check's own arena or a limit of the run");
        e.verified = !r.value_or(false);
        if (!e.verified) {
            e.notes.push_back("the closure's core is realizable (internal inconsistency)");
            return m;
        }
    }
    if (core_size(trimmed) < core_size(e.core))
        e.notes.push_back(
            "realizability checks removed sentences of the SAT core that only closed escapes the "
            "counterstrategy never needs");
    e.core = trimmed;
    e.core_minimal = m.undecided == 0;
    return m;
}

// The SAT core of a deadlock or livelock by the chosen method; sets e.method and, for the
// unrollings (which verify as they deepen), e.verified.
ClosureOutcome find_sat_core(const Gr1Spec& spec, InitSemantics init, const ExplainOptions& options,
                             RealizabilityOracle& oracle, Explanation& e, ResourceBudget& budget) {
    const Diagnosis& d = *e.result.diagnosis;
    const bool closure = options.unroll == UnrollMethod::Closure;
    if (d.failure == Failure::Deadlock) {
        e.method = "deadlock";
        // The safety game's counterstrategy (SolveOptions::counterstrategy_for_failure):
        // without goals the environment wins only by forcing a deadlock, so every play of it
        // leads into one.
        const std::optional<Counterstrategy>& cs = e.result.counterstrategy;
        if (!cs) return {};
        if (closure) return explain_by_closure(spec, *cs, init, options, oracle, e, &budget);
        explain_deadlocks(spec, *cs, options, e, &budget);
        if (init == InitSemantics::EnvAllSysExists) e.core.init = user_initial_conditions(spec);
        ++e.verify_checks;
        e.verified = core_is_unrealizable(spec, e.core, options.solve, &budget);
        if (!e.verified) e.notes.push_back("the deadlock sentences alone are realizable: the trap needs more");
        return {};
    }
    if (closure) {
        e.method = "closure";
        return explain_by_closure(spec, *e.result.counterstrategy, init, options, oracle, e, &budget);
    }
    e.method = options.unroll == UnrollMethod::Reactive ? "reactive" : "paper";
    explain_livelock(spec, options, e, &budget);
    return {};
}

// Tells `oracle` what the spec's own arena proves (solver/critical_guarantees.h): the
// critical groups, and that a subset without goals is realizable when it is.
void prove_critical(const Gr1Spec& spec, const Arena& arena, InitSemantics init, RealizabilityOracle& oracle,
                    ResourceBudget& budget) {
    MemoryCharge held(&budget);
    held.set(arena.bytes(), [] { return "while proving guarantees critical"; });
    CriticalCandidates c;
    for (const GuaranteeRef& g : oracle.groups())
        (g.part == Part::SysTrans  ? c.sys_trans
         : g.part == Part::SysInit ? c.sys_init
                                   : c.sys_goals)
            .push_back(g.index);
    const CriticalProofs p = critical_guarantees(spec, arena, init, c, &budget);
    std::vector<bool> critical, no_goal;
    size_t t = 0, i = 0, k = 0;
    for (const GuaranteeRef& g : oracle.groups()) {
        critical.push_back(g.part == Part::SysTrans  ? p.sys_trans[t++]
                           : g.part == Part::SysInit ? p.sys_init[i++]
                                                     : p.sys_goals[k++]);
        no_goal.push_back(g.part != Part::SysGoals);
    }
    oracle.set_critical(std::move(critical));
    if (p.without_goals) oracle.record(no_goal, true);
}

}  // namespace

void count_query(Explanation& e, uint64_t clauses) {
    e.stats.clauses += clauses;
    e.stats.largest_query = std::max(e.stats.largest_query, clauses);
}

bool core_is_unrealizable(const Gr1Spec& spec, const CoreSet& core, const SolveOptions& options,
                          const ResourceBudget* budget) {
    const auto groups = guarantee_groups(spec, options.init.value_or(spec.init));
    const Gr1Spec restricted = restrict_guarantees(spec, groups, keep_vector(groups, core));
    const SolveOptions o = oracle_options(options);
    return !(budget != nullptr ? solve(restricted, o, *budget) : solve(restricted, o)).realizable;
}

SolveResult solve_for_explanation(const Gr1Spec& spec, SolveOptions options, ResourceBudget* budget) {
    options.counterstrategy = true;
    options.diagnose = true;
    options.counterstrategy_for_failure = true;
    if (budget == nullptr) return solve(spec, options);
    SolveResult r = solve(spec, options, *budget);
    if (r.counterstrategy) budget->hold(bytes_of(*r.counterstrategy));
    return r;
}

Explanation explain(const Gr1Spec& spec, const ExplainOptions& options, ResourceBudget* outer) {
    ResourceBudget own(limits_of(options.solve));
    ResourceBudget& budget = outer != nullptr ? *outer : own;
    Explanation e;
    SolveOptions so = options.solve;
    // The closure and deadlock queries read the replies into lost states as closed: the
    // arena can leave them out (most of the states of specs with `G p` guarantees).
    so.counterstrategy_without_lost_replies = options.unroll == UnrollMethod::Closure;
    // Likewise the variables no formula reads currently: states that differ only there are one.
    so.counterstrategy_without_unread = options.unroll == UnrollMethod::Closure && !options.every_variable;
    so.keep_arena = true;
    // At --max-states, a part of the arena where the environment wins still gives its
    // counterstrategy (it stays among the states expanded).
    so.counterstrategy_on_part = true;
    so.grow_from_states = options.grow_from_states;
    e.result = solve_for_explanation(spec, so, &budget);
    std::optional<Arena> arena = std::move(e.result.arena);
    e.result.arena.reset();
    if (e.result.realizable) return e;
    const InitSemantics init = options.solve.init.value_or(spec.init);
    if (options.coarse) e.coarse = coarse_core(spec, *e.result.diagnosis);
    // One memo for every realizability question below: later searches reuse earlier answers.
    SolveOptions oo = oracle_options(options.solve);
    oo.init = init;
    oo.grow_from_states = options.grow_from_states;
    oo.one_reply_first = options.one_reply_first;
    RealizabilityOracle oracle(spec, guarantee_groups(spec, init), oo, &budget);
    oracle.set_check_cap(check_cap(e, oracle.groups().size()));
    const std::vector<bool> all(oracle.groups().size(), true);
    oracle.record(all, false);
    auto t0 = std::chrono::steady_clock::now();
    if (arena) prove_critical(spec, *arena, init, oracle, budget);
    arena.reset();  // the checks below build their own
    e.stats.critical_seconds = seconds_since(t0);
    for (size_t g = 0; g < oracle.groups().size(); ++g) e.stats.critical_guarantees += oracle.critical(g) ? 1 : 0;
    t0 = std::chrono::steady_clock::now();
    const ClosureOutcome closure = find_sat_core(spec, init, options, oracle, e, budget);
    e.stats.core_seconds = seconds_since(t0) - e.stats.check_seconds;
    e.sat_core = e.core;
    if (closure.closed && core_size(*closure.closed) < core_size(e.core)) {
        e.core = *closure.closed;
        e.notes.push_back(
            "the closure still holds without some sentences of the SAT core (they only closed escapes "
            "the counterstrategy never needs): they were removed");
    }
    t0 = std::chrono::steady_clock::now();
    if (closure.found) e.verified = true;  // by construction; the arena or the trimming confirms it
    std::optional<MinimalCore> trimmed;
    if (e.verified) {
        // The deletion checks the members not known critical, on the core's labelled arena.
        const std::vector<bool> keep = keep_vector(oracle.groups(), e.core);
        bool open = false;
        for (size_t g = 0; g < keep.size() && !open; ++g) {
            if (!keep[g] || oracle.critical(g)) continue;
            std::vector<bool> without = keep;
            without[g] = false;
            open = !oracle.known(without);
        }
        if (open && !oracle.focus(keep, focus_limits(e, core_size(e.core))))
            e.notes.push_back("the core's arena is too large to label: each check builds its own");
        trimmed = trim(spec, oracle, e, closure.found && !closure.checked);
    }
    if (!e.verified) {
        e.notes.push_back("falling back to minimization by realizability over every guarantee");
        oracle.focus(all, focus_limits(e, all.size()));
        fall_back_to_realizability(oracle, e);
    } else if (options.minimize && options.minimize_method == MinimizeMethod::Deletion) {
        e.minimal = trimmed;
        e.minimal->realizability_checks = 0;  // already counted among the core's checks
    }
    if (options.minimize && !e.minimal) {
        e.minimal = minimize_core(oracle, keep_vector(oracle.groups(), e.sat_core), options.minimize_method);
        note_undecided(*e.minimal, e);
    }
    if (options.all_cores > 0) {
        oracle.focus(all, focus_limits(e, all.size()));
        e.all_cores = enumerate_cores(oracle, options.all_cores);
    }
    e.stats.check_seconds += seconds_since(t0);
    e.stats.arena_builds = oracle.arena_builds();
    e.stats.one_reply_wins = oracle.one_reply_wins();
    e.stats.attraction_proofs = oracle.attraction_proofs();
    e.stats.critical_answers = oracle.critical_answers();
    note_empty_core(spec, e);
    e.explained = true;
    return e;
}

}  // namespace gr1x
