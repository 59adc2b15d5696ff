// gr1x check: the verdict and, in a sentence or two, why.
#include <chrono>
#include <cstdint>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/common.h"
#include "explain/report.h"

namespace gr1x::cli {

namespace {

nlohmann::json goal_json(const Gr1Spec& spec, const Diagnosis& d) {
    if (!d.culprit_goal) return nullptr;
    const auto& p = spec.part(Part::SysGoals)[*d.culprit_goal].provenance;
    return {{"index", *d.culprit_goal}, {"line", p.pos.line}, {"text", p.sentence}};
}

nlohmann::json result_json(const Gr1Spec& spec, const SolveResult& r, const RunStats* run) {
    const Diagnosis& d = *r.diagnosis;
    nlohmann::json j{{"verdict", r.realizable ? "realizable" : "unrealizable"},
                     {"init", init_semantics_name(spec.init)},
                     {"unsatisfiable", d.unsatisfiable},
                     {"vacuous", d.vacuity_unknown ? nlohmann::json(nullptr) : nlohmann::json(d.vacuous)},
                     {"kind", failure_kind_json(d.failure)},
                     {"goal", goal_json(spec, d)},
                     {"summary", d.summary},
                     {"findings", d.findings},
                     {"warnings", spec.warnings}};
    j["counts"] = {{"reachable", r.counts.reachable},
                   {"winning", r.counts.winning},
                   {"winning_env_init", r.counts.winning_env_init},
                   {"winning_sys_init", r.counts.winning_sys_init},
                   {"winning_both", r.counts.winning_both},
                   {"exact", r.counts.exact}};
    j["stats"] = {{"states", r.stats.states},
                  {"dropped_variables", r.stats.dropped_variables},
                  {"lost_states_pruned", r.stats.lost_states_pruned},
                  {"expanded_states", r.stats.expanded_states},
                  {"decided_on_part", r.stats.decided_on_part},
                  {"arena_builds", r.stats.arena_builds},
                  {"decided_with_one_reply", r.stats.decided_with_one_reply},
                  {"env_moves", r.stats.env_moves},
                  {"edges", r.stats.edges},
                  {"arena_bytes", r.stats.arena_bytes},
                  {"fixpoint_iterations", r.stats.fixpoint_iterations},
                  {"arena_seconds", r.stats.arena_seconds},
                  {"fixpoint_seconds", r.stats.fixpoint_seconds},
                  {"analysis_seconds", r.stats.extraction_seconds}};
    if (run != nullptr) {
        j["stats"]["parse_seconds"] = run->parse_seconds;
        j["stats"]["attractor_passes"] = run->solve.attractor_passes;
        j["stats"]["peak_rss_kb"] = run->peak_rss_kb;
        j["stats"]["accounted_peak_bytes"] = run->accounted_peak_bytes;
    }
    return j;
}

void print_text(const Gr1Spec& spec, const SolveResult& r) {
    const Diagnosis& d = *r.diagnosis;
    std::cout << d.summary << "\n";
    for (const auto& f : d.findings) std::cout << "  analysis: " << f << "\n";
    for (const uint32_t g : d.unreachable_goals) {
        const auto& p = spec.part(Part::SysGoals)[g].provenance;
        std::cout << "  note: goal '" << p.sentence << "' (line " << p.pos.line << ") holds on no reachable move\n";
    }
}

// check's own options.
struct CheckOptions {
    bool exact = false;
    bool stop_at_deadlock = false;
    uint64_t grow_from = 0;
    bool one_reply_first = false;
};

int run_check(const CommonOptions& o, const CheckOptions& c) {
    const auto start = std::chrono::steady_clock::now();
    const Gr1Spec spec = load(o);
    RunStats run;
    run.parse_seconds = seconds_since(start);
    SolveOptions so = solve_options(o);
    so.diagnose = true;
    so.exact_counts = c.exact;
    so.stop_at_forced_deadlock = c.stop_at_deadlock;
    so.grow_from_states = c.grow_from;
    so.one_reply_first = c.one_reply_first;
    ResourceBudget budget(limits_of(so));
    const SolveResult r = solve(spec, so, budget);
    clear_progress(so);
    run.solve = r.stats;
    run.extraction_phase = "diagnosis";
    run.peak_rss_kb = peak_rss_kb();
    run.accounted_peak_bytes = budget.peak();
    if (o.stats) print_stats(std::cerr, run);
    if (o.json)
        std::cout << json_text(result_json(spec, r, o.stats ? &run : nullptr)) << "\n";
    else
        print_text(spec, r);
    return r.realizable ? kRealizable : kUnrealizable;
}

}  // namespace

Command add_check(CLI::App& app) {
    auto* cmd = app.add_subcommand("check", "Decide realizability and say why, in a sentence or two");
    cmd->footer(
        "Example: gr1x check examples/hallway/hallway_livelock.spec --stats\n"
        "Exit code 10 when realizable (also vacuously), 20 when unrealizable.");
    auto o = std::make_shared<CommonOptions>();
    auto c = std::make_shared<CheckOptions>();
    add_common_options(*cmd, *o);
    add_stats_option(*cmd, *o);
    cmd->add_flag("--exact-counts", c->exact,
                  "compute the whole winning region (no early exit) so that the counts equal slugs' "
                  "--analyzeInitialPositions --restrictToReachableStates");
    cmd->add_flag("--stop-at-deadlock", c->stop_at_deadlock,
                  "stop building the game as soon as the environment can force a deadlock from the start "
                  "on the part built (decides such specs early; costs up to about 1.6x on others)");
    add_grow_option(*cmd, c->grow_from);
    cmd->add_flag("--one-reply-first,!--no-one-reply-first", c->one_reply_first,
                  "first solve the game where the robot keeps one reply per move (a win there is a controller "
                  "of the whole game; otherwise the usual solve follows); --no-one-reply-first: not (the default)");
    return {cmd, [o, c] { return run_check(*o, *c); }};
}

}  // namespace gr1x::cli
