// What the gr1x subcommands share: options, loading, progress lines, exit codes.
#pragma once

#include <CLI/CLI.hpp>
#include <chrono>
#include <functional>
#include <iosfwd>
#include <nlohmann/json.hpp>
#include <string>

#include "solver/solve.h"
#include "spec/gr1_spec.h"

namespace gr1x::cli {

// SYNTCOMP exit codes and ours (DESIGN section 5).
enum ExitCode : int {
    kOk = 0,
    kUsage = 1,
    kInputError = 2,
    kResourceLimit = 3,
    kInternalError = 4,
    kRejected = 5,  // `verify`: the strategy does not satisfy the specification
    kRealizable = 10,
    kUnrealizable = 20,
};

struct CommonOptions {
    std::string file;
    std::string init;  // "", "all", "env-all-sys-exists"
    bool json = false;
    bool quiet = false;
    uint64_t max_states = 20'000'000;
    std::string max_memory = "16G";
    double timeout = 0;  // seconds from `start`; 0: none
    std::chrono::steady_clock::time_point start = std::chrono::steady_clock::now();
    bool stats = false;  // --stats: the phases' times and sizes and the peak memory, on stderr
};

// Adds FILE, --init, --json, and for a solving command --quiet and the limits, to `cmd`.
void add_common_options(CLI::App& cmd, CommonOptions& o, bool solving = true);
// Adds --max-states, --max-memory and --timeout to `cmd`, each validated (exit 1).
void add_limit_options(CLI::App& cmd, CommonOptions& o);
// The bytes of a --max-memory value: a whole number with an optional unit K, M, G or T
// (powers of 1024). Throws CLI::ValidationError on anything else, or beyond 2^64 - 1.
uint64_t parse_bytes(const std::string& text);
// Loads and validates the spec, applying --init; prints its warnings on stderr (every
// subcommand loads once, so they are printed once).
Gr1Spec load(const CommonOptions& o);
// SolveOptions from the common options, with a progress line on stderr (on a terminal,
// unless --quiet) once the work has taken more than a second. With --timeout, also arms a
// watchdog that ends the process (exit 3) if a phase that does not check the deadline
// runs well past it.
SolveOptions solve_options(const CommonOptions& o);
// Erases the progress line, if solve_options() set one up.
void clear_progress(const SolveOptions& s);
InitSemantics init_of(const Gr1Spec& spec, const CommonOptions& o);
// The JSON document as text; bytes of the input that are not UTF-8 (a name in another
// encoding) are written as U+FFFD, never an error.
std::string json_text(const nlohmann::json& j, int indent = 2);
// Writes `text` to `path` ("-" = stdout); throws SourceError when it cannot.
void write_file(const std::string& path, const std::string& text);

// What --stats reports about one run: the time of each phase, the arena's size and the
// process's peak memory.
struct RunStats {
    double parse_seconds = 0;
    SolveStats solve;
    // The phase timed by solve.extraction_seconds: "strategy", "counterstrategy",
    // "diagnosis" or a combination such as "counterstrategy + diagnosis"; "" when none ran.
    std::string extraction_phase;
    uint64_t peak_rss_kb = 0;           // getrusage(RUSAGE_SELF) ru_maxrss
    uint64_t accounted_peak_bytes = 0;  // the --max-memory account at its peak (ResourceBudget::peak)
    double explanation_seconds = -1;    // explain: cores, their verification, minimization (< 0: none)
    std::string explanation_detail;     // explain: what the explanation's time went to
    double repair_seconds = -1;         // explain: the "How to fix it" suggestions and their checks (< 0: none)
    std::string repair_detail;
};
// RunStats of a solve that took `parse_seconds` to load; peak memory and the peak of `budget` read now.
RunStats run_stats(double parse_seconds, const SolveStats& solve, std::string extraction_phase,
                   const ResourceBudget& budget);
// Adds --stats to `cmd`.
void add_stats_option(CLI::App& cmd, CommonOptions& o);
// --grow-from N (SolveOptions::grow_from_states), for check and explain.
void add_grow_option(CLI::App& cmd, uint64_t& states);
// The peak resident set size of this process so far, in KiB.
uint64_t peak_rss_kb();
// Seconds elapsed since `start` on the steady clock.
double seconds_since(std::chrono::steady_clock::time_point start);
// 1234567 as "1,234,567".
std::string with_commas(uint64_t n);
// The --stats table: one line per phase, then the peak memory.
void print_stats(std::ostream& out, const RunStats& s);

// Each subcommand registers itself and returns the function that runs it.
struct Command {
    CLI::App* app;
    std::function<int()> run;
};
Command add_parse(CLI::App& app);
Command add_export(CLI::App& app);
Command add_check(CLI::App& app);
Command add_synth(CLI::App& app);
Command add_counterstrategy(CLI::App& app);
Command add_verify(CLI::App& app);
Command add_explain(CLI::App& app);
Command add_play(CLI::App& app);
Command add_repair(CLI::App& app);

}  // namespace gr1x::cli
