// gr1x synth / gr1x counterstrategy: the controller, or the environment's winning plan.
#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "cli/common.h"
#include "explain/html_report.h"
#include "solver/export/strategy_export.h"

namespace gr1x::cli {

namespace {

struct SynthOptions {
    CommonOptions common;
    std::string output;  // empty: stdout, unless only an HTML report is asked for
    std::string format;  // json, dot, aut; default from the extension, else json
    std::string html;    // synth: also a self-contained HTML report here
};

// Where the strategy goes: -o, else stdout; nowhere when only --html was given.
std::string output_of(const SynthOptions& o) {
    if (!o.output.empty()) return o.output;
    return o.html.empty() ? "-" : "";
}

std::string format_of(const SynthOptions& o) {
    if (!o.format.empty()) return o.format;
    const std::string ext = std::filesystem::path(o.output).extension().string();
    if (ext == ".dot" || ext == ".gv") return "dot";
    if (ext == ".aut") return "aut";
    return "json";
}

void add_synth_options(CLI::App& cmd, SynthOptions& o) {
    add_common_options(cmd, o.common);
    add_stats_option(cmd, o.common);
    cmd.add_option("-o,--output", o.output,
                   "output file (default: stdout); the format follows its extension (.json, .dot, .aut)");
    cmd.add_option("--format", o.format, "json, dot or aut (overrides the extension)")
        ->check(CLI::IsMember({"json", "dot", "aut"}));
}

int run(const SynthOptions& o, bool counter) {
    const auto start = std::chrono::steady_clock::now();
    const Gr1Spec spec = load(o.common);
    const double parse_seconds = seconds_since(start);
    SolveOptions so = solve_options(o.common);
    so.strategy = !counter;
    so.counterstrategy = counter;
    ResourceBudget budget(limits_of(so));
    const SolveResult r = solve(spec, so, budget);
    clear_progress(so);
    const std::string fmt = format_of(o);
    const std::string out = output_of(o);
    // The machine, held while it is written, and what writing it takes (checked before).
    MemoryCharge machine(&budget);
    MemoryCharge writing(&budget);
    const auto before_writing = [&](uint64_t nodes, const char* what) {
        return [nodes, what] {
            return "before writing the " + std::string(what) + " (" + std::to_string(nodes) + " nodes)";
        };
    };
    if (!counter && r.strategy) {
        const Strategy& s = *r.strategy;
        const auto where = before_writing(s.nodes.size(), "controller");
        machine.set(bytes_of(s), where);
        writing.set(std::max(out.empty() ? 0 : export_bytes(spec, s, fmt),
                             o.html.empty() ? 0 : html_controller_report_bytes(spec, s)),
                    where);
        if (!out.empty())
            write_file(out, fmt == "aut"   ? strategy_to_aut(spec, s)
                            : fmt == "dot" ? strategy_to_dot(spec, s)
                                           : json_text(strategy_to_json(spec, s), 1) + "\n");
        if (!o.html.empty()) write_file(o.html, html_controller_report(spec, s));
    } else if (counter && r.counterstrategy) {
        const Counterstrategy& c = *r.counterstrategy;
        const auto where = before_writing(c.nodes.size(), "counterstrategy");
        machine.set(bytes_of(c), where);
        writing.set(export_bytes(spec, c, fmt), where);
        write_file(out, fmt == "aut"   ? counterstrategy_to_aut(spec, c)
                        : fmt == "dot" ? counterstrategy_to_dot(spec, c)
                                       : json_text(counterstrategy_to_json(spec, c), 1) + "\n");
    } else {
        std::cerr << (r.realizable ? "gr1x: realizable: there is no counterstrategy (try gr1x synth)\n"
                                   : "gr1x: unrealizable: there is no controller (try gr1x counterstrategy or "
                                     "gr1x check)\n");
    }
    if (!r.realizable && !o.html.empty())
        std::cerr << "gr1x: no HTML report of a controller that does not exist; gr1x explain FILE --html " << o.html
                  << " shows why\n";
    if (!out.empty() && out != "-") {
        const size_t nodes = r.strategy          ? r.strategy->nodes.size()
                             : r.counterstrategy ? r.counterstrategy->nodes.size()
                                                 : 0;
        if (nodes > 0) std::cerr << "gr1x: wrote " << nodes << " nodes to " << out << "\n";
    }
    if (o.common.stats)
        print_stats(std::cerr, run_stats(parse_seconds, r.stats, counter ? "counterstrategy" : "strategy", budget));
    return r.realizable ? kRealizable : kUnrealizable;
}

}  // namespace

Command add_synth(CLI::App& app) {
    auto* cmd = app.add_subcommand("synth", "Synthesize the controller (a Mealy machine with goal memory)");
    cmd->footer(
        "Example: gr1x synth examples/hallway/hallway_patrol.spec -o controller.aut\n"
        "         gr1x synth examples/hallway/hallway_patrol.spec --html controller.html");
    auto o = std::make_shared<SynthOptions>();
    add_synth_options(*cmd, *o);
    cmd->add_option("--html", o->html, "also write a self-contained HTML report (map, specification, controller)");
    return {cmd, [o] { return run(*o, false); }};
}

Command add_counterstrategy(CLI::App& app) {
    auto* cmd = app.add_subcommand("counterstrategy",
                                   "Extract the environment's counterstrategy of an unrealizable spec (Definition 1)");
    cmd->footer("Example: gr1x counterstrategy examples/hallway/hallway_livelock.spec -o trap.dot");
    auto o = std::make_shared<SynthOptions>();
    add_synth_options(*cmd, *o);
    return {cmd, [o] { return run(*o, true); }};
}

}  // namespace gr1x::cli
