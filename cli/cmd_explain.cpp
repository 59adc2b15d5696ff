// gr1x explain: why a specification has no controller, in the user's own sentences.
#include <unistd.h>

#include <chrono>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>

#include "cli/common.h"
#include "explain/explanation.h"
#include "explain/html_report.h"
#include "explain/repair.h"
#include "explain/report.h"

namespace gr1x::cli {

namespace {
struct ExplainCli {
    CommonOptions common;
    std::string unroll = "closure";
    uint32_t depth = 0;
    bool minimize = false;
    std::string minimize_method = "deletion";
    uint32_t all_cores = 0;
    bool coarse = false;
    std::string dump_cnf;
    std::string html;
    uint32_t fixes = 3;
    uint64_t grow_from = 0;
    bool one_reply_first = true;
};

// The --stats table of explain: the solve, the explanation (whatever was not the solve's
// phases up to `explained`), and the repair suggestions.
RunStats explain_stats(const Explanation& e, double parse_seconds, double explained_seconds,
                       const std::optional<RepairSearch>& fixes, const ResourceBudget& budget) {
    RunStats st = run_stats(parse_seconds, e.result.stats, "counterstrategy + diagnosis", budget);
    const SolveStats& v = e.result.stats;
    st.explanation_seconds =
        explained_seconds - parse_seconds - v.arena_seconds - v.fixpoint_seconds - v.extraction_seconds;
    const ExplainStats& x = e.stats;
    std::ostringstream detail;
    detail << std::fixed << std::setprecision(3) << "critical guarantees " << x.critical_seconds << " s ("
           << with_commas(x.critical_guarantees) << " proved on the spec's arena, " << with_commas(x.critical_answers)
           << " checks answered by them), SAT core " << x.core_seconds << " s (" << with_commas(e.sat_calls)
           << " SAT calls, " << with_commas(x.clauses) << " clauses, the largest query " << with_commas(x.largest_query)
           << "), checks " << x.check_seconds << " s ("
           << e.verify_checks + (e.minimal ? e.minimal->realizability_checks : 0) << " realizability checks, "
           << x.attraction_proofs << " of them by attraction, " << x.one_reply_wins << " keeping one reply per move, "
           << x.arena_builds << " arena builds)";
    st.explanation_detail = detail.str();
    if (fixes) {
        st.repair_seconds = fixes->seconds;
        st.repair_detail = std::to_string(fixes->repairs.size()) + " verified of " + std::to_string(fixes->candidates) +
                           " candidates checked" + (fixes->bounded ? " (bounded)" : "");
    }
    return st;
}
}  // namespace

Command add_explain(CLI::App& app) {
    auto* cmd = app.add_subcommand("explain", "Explain unrealizability: the core sentences, the goal, the trap");
    cmd->footer(
        "Example: gr1x explain examples/hallway/hallway_livelock.spec --minimize --html report.html\n"
        "Exit code 10 when realizable, 20 when unrealizable.");
    auto o = std::make_shared<ExplainCli>();
    add_common_options(*cmd, o->common);
    add_stats_option(*cmd, o->common);
    add_grow_option(*cmd, o->grow_from);
    cmd->add_flag("--one-reply-first,!--no-one-reply-first", o->one_reply_first,
                  "each realizability check first solves the game where the robot keeps one reply per move, a win "
                  "there deciding it (the default; --no-one-reply-first: the usual game only)");
    cmd->add_option("--unroll", o->unroll,
                    "how the core is found: closure (one step over the counterstrategy, the default), or a livelock "
                    "unrolling deepened until verified: reactive (follows the counterstrategy) or paper")
        ->check(CLI::IsMember({"closure", "reactive", "paper"}));
    cmd->add_option("--depth", o->depth,
                    "reactive, paper: fixed unrolling depth (default: deepen until the core is verified)");
    cmd->add_flag("--minimize", o->minimize, "also the realizability-minimal core (found with the solver)");
    cmd->add_option("--minimize-method", o->minimize_method,
                    "how --minimize searches: deletion (one check per sentence of the SAT core) or quickxplain "
                    "(divide and conquer, fewer checks when the core is small)")
        ->check(CLI::IsMember({"deletion", "quickxplain"}));
    cmd->add_option("--all-cores", o->all_cores,
                    "also enumerate up to N different minimal cores (cores are not unique); says when N stopped it");
    cmd->add_flag("--coarse", o->coarse, "also what the earlier method highlights (all safety, the goal)");
    cmd->add_option("--dump-cnf", o->dump_cnf, "write every SAT query as DIMACS into this folder");
    cmd->add_option("--html", o->html,
                    "also write a self-contained HTML report here: the map, the core, the trap step by step");
    cmd->add_option(
        "--fixes", o->fixes,
        "'How to fix it': show up to N verified repair suggestions, as gr1x repair gives them "
        "(default 3; at most 4 N candidates are checked, each about the cost of a gr1x check; 0 skips them)");
    return {cmd, [o] {
                const auto start = std::chrono::steady_clock::now();
                const Gr1Spec spec = load(o->common);
                const double parse_seconds = seconds_since(start);
                ExplainOptions eo;
                eo.solve = solve_options(o->common);
                eo.unroll = o->unroll == "paper"      ? UnrollMethod::Paper
                            : o->unroll == "reactive" ? UnrollMethod::Reactive
                                                      : UnrollMethod::Closure;
                if (o->depth > 0) eo.depth = o->depth;
                eo.minimize = o->minimize;
                eo.minimize_method =
                    o->minimize_method == "quickxplain" ? MinimizeMethod::QuickXplain : MinimizeMethod::Deletion;
                eo.all_cores = o->all_cores;
                eo.coarse = o->coarse;
                eo.dump_cnf_dir = o->dump_cnf;
                eo.every_variable = !o->html.empty();  // the report draws every value
                eo.grow_from_states = o->grow_from;
                eo.one_reply_first = o->one_reply_first;
                // One account for the explanation, its repair suggestions and its reports.
                ResourceBudget budget(limits_of(eo.solve));
                const Explanation e = explain(spec, eo, &budget);
                const double explained_seconds = seconds_since(start);
                RepairOptions ro;
                ro.solve = eo.solve;
                ro.max = o->fixes;
                ro.max_candidates = 4 * o->fixes;  // each check costs about one `gr1x check` of the file
                const std::optional<RepairSearch> fixes = how_to_fix(o->common.file, spec, e, ro, &budget);
                clear_progress(eo.solve);
                if (!o->html.empty()) write_file(o->html, html_report(spec, e, {}, fixes ? &*fixes : nullptr));
                if (o->common.json) {
                    nlohmann::json j = json_report(spec, e, fixes ? &*fixes : nullptr);
                    j["warnings"] = spec.warnings;
                    std::cout << json_text(j) << "\n";
                } else {
                    std::cout << text_report(spec, e, isatty(STDOUT_FILENO) != 0, fixes ? &*fixes : nullptr);
                }
                if (o->common.stats)
                    print_stats(std::cerr, explain_stats(e, parse_seconds, explained_seconds, fixes, budget));
                return e.result.realizable ? kRealizable : kUnrealizable;
            }};
}

}  // namespace gr1x::cli
