#include "cli/common.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string_view>
#include <thread>

#include "spec/load.h"
#include "spec/text_file.h"

namespace gr1x::cli {

namespace {

// A whole number of decimal digits that fits in 64 bits, or nullopt.
std::optional<uint64_t> whole_number(std::string_view text) {
    if (text.empty() || text.size() > 20) return std::nullopt;
    uint64_t value = 0;
    for (const char c : text) {
        if (c < '0' || c > '9') return std::nullopt;
        const auto digit = static_cast<uint64_t>(c - '0');
        if (value > (UINT64_MAX - digit) / 10) return std::nullopt;
        value = value * 10 + digit;
    }
    return value;
}

std::string check_whole_number(const std::string& text) {
    return whole_number(text) ? std::string() : "expected a whole number (0 to 2^64 - 1), got '" + text + "'";
}

std::string check_bytes(const std::string& text) {
    try {
        (void)parse_bytes(text);
    } catch (const CLI::ValidationError& e) {
        return e.what();
    }
    return {};
}

std::string check_seconds(const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    const bool ok = !text.empty() && end == text.c_str() + text.size() && std::isfinite(v) && v > 0 && v < 1e9;
    return ok ? std::string() : "expected a number of seconds above 0, got '" + text + "'";
}

// Ends the process once `o.timeout` has passed by a margin: the phases that check the
// deadline (arena, fixpoints, strategies) stop by themselves before that.
void arm_watchdog(const CommonOptions& o) {
    const double grace = std::max(1.0, o.timeout * 0.05);
    const auto at = o.start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                  std::chrono::duration<double>(o.timeout + grace));
    const double seconds = o.timeout;
    std::thread([at, seconds] {
        std::this_thread::sleep_until(at);
        std::fprintf(stderr,
                     "\ngr1x: resource limit: --timeout %g s reached (in a phase that does not stop by "
                     "itself: the SAT cores or the output)\n",
                     seconds);
        std::fflush(stderr);
        std::_Exit(kResourceLimit);
    }).detach();
}

}  // namespace

uint64_t parse_bytes(const std::string& text) {
    size_t digits = 0;
    while (digits < text.size() && text[digits] >= '0' && text[digits] <= '9') ++digits;
    const auto value = whole_number(std::string_view(text).substr(0, digits));
    if (!value) throw CLI::ValidationError("--max-memory", "expected a size such as 512M or 8G, got '" + text + "'");
    const std::string unit = text.substr(digits);
    int shift = -1;
    if (unit.empty() || unit == "B") shift = 0;
    if (unit == "K") shift = 10;
    if (unit == "M") shift = 20;
    if (unit == "G") shift = 30;
    if (unit == "T") shift = 40;
    if (shift < 0)
        throw CLI::ValidationError("--max-memory", "unknown unit '" + unit + "' in '" + text + "' (use K, M, G or T)");
    if (*value > (UINT64_MAX >> shift))
        throw CLI::ValidationError("--max-memory", "'" + text + "' is beyond 2^64 - 1 bytes");
    return *value << shift;
}

void add_limit_options(CLI::App& cmd, CommonOptions& o) {
    cmd.add_option("--max-states", o.max_states, "stop with exit code 3 beyond this many states")
        ->check(CLI::Validator(check_whole_number, "COUNT"))
        ->capture_default_str();
    cmd.add_option("--max-memory", o.max_memory,
                   "stop with exit code 3 beyond this much memory for the arena, the fixpoints, the strategy and "
                   "its output, the explanation (K, M, G, T)")
        ->check(CLI::Validator(check_bytes, "SIZE"))
        ->capture_default_str();
    cmd.add_option("--timeout", o.timeout, "stop with exit code 3 after this many seconds (default: none)")
        ->check(CLI::Validator(check_seconds, "SECONDS"));
}

void add_common_options(CLI::App& cmd, CommonOptions& o, bool solving) {
    cmd.add_option("FILE", o.file, "specification: LTLMoP .spec, .structuredslugs, .slugsin or Spectra .spectra")
        ->required();  // a missing file is an input error (exit 2), reported by the reader
    cmd.add_flag("--json", o.json, "machine-readable output on stdout");
    cmd.add_option(
           "--init", o.init,
           "initial-condition semantics: all (LTLMoP; every start allowed by both initial conditions must "
           "win) or env-all-sys-exists (slugs, Spectra; for every allowed input some allowed output wins); default: "
           "the input format's")
        ->check(CLI::IsMember({"all", "env-all-sys-exists"}));
    if (!solving) return;
    cmd.add_flag("--quiet,-q", o.quiet, "no progress lines on stderr");
    add_limit_options(cmd, o);
}

InitSemantics init_of(const Gr1Spec& spec, const CommonOptions& o) {
    if (o.init == "all") return InitSemantics::All;
    if (o.init == "env-all-sys-exists") return InitSemantics::EnvAllSysExists;
    return spec.init;
}

Gr1Spec load(const CommonOptions& o) {
    Gr1Spec spec = load_spec(o.file);
    spec.init = init_of(spec, o);
    for (const auto& w : spec.warnings) std::cerr << w << "\n";
    return spec;
}

SolveOptions solve_options(const CommonOptions& o) {
    SolveOptions s;
    s.max_states = o.max_states;
    s.max_memory_bytes = parse_bytes(o.max_memory);
    if (o.timeout > 0) {
        const auto span =
            std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(o.timeout));
        s.deadline = Deadline{o.start + span, o.timeout};
        arm_watchdog(o);
    }
    if (o.quiet || isatty(STDERR_FILENO) == 0) return s;
    const auto start = std::chrono::steady_clock::now();
    // An empty phase asks to erase the line, if one was shown.
    s.progress = [start, shown = std::make_shared<bool>(false)](const Progress& p) {
        if (p.phase.empty()) {
            if (*shown) std::cerr << "\r" << std::string(80, ' ') << "\r";
            *shown = false;
            return;
        }
        if (std::chrono::steady_clock::now() - start < std::chrono::seconds(1)) return;
        *shown = true;
        std::fprintf(stderr, "\r[gr1x] %-15s states %-10llu edges %-12llu iteration %u   ", p.phase.c_str(),
                     static_cast<unsigned long long>(p.states), static_cast<unsigned long long>(p.edges), p.iteration);
        std::fflush(stderr);
    };
    return s;
}

void clear_progress(const SolveOptions& s) {
    if (s.progress) s.progress(Progress{});
}

std::string json_text(const nlohmann::json& j, int indent) {
    return j.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
}

void write_file(const std::string& path, const std::string& text) {
    if (path == "-") {
        std::cout << text;
        return;
    }
    write_text_file(path, text);
}

void add_stats_option(CLI::App& cmd, CommonOptions& o) {
    cmd.add_flag("--stats", o.stats,
                 "print the phases (parse, arena build, fixpoint, strategy/counterstrategy/diagnosis) with their "
                 "times, the states, edges and fixpoint iterations, and the peak memory, on stderr");
}

void add_grow_option(CLI::App& cmd, uint64_t& states) {
    cmd.add_option("--grow-from", states,
                   "build the game to this many states first and, while the part built decides nothing, to four "
                   "times as many, up to --max-states (decides early the specs that a part of the game decides; on "
                   "the others the earlier builds cost a third to 1.3 times the last)")
        ->type_name("UINT:COUNT")
        ->check(CLI::Validator(check_whole_number, "COUNT"));
}

uint64_t peak_rss_kb() {
    rusage usage{};
    if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
    return static_cast<uint64_t>(usage.ru_maxrss);  // KiB on Linux
}

double seconds_since(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

std::string with_commas(uint64_t n) {
    std::string digits = std::to_string(n);
    for (size_t i = digits.size(); i > 3; i -= 3) digits.insert(i - 3, ",");
    return digits;
}

namespace {

void stats_line(std::ostream& out, const std::string& phase, double seconds, const std::string& detail) {
    std::ostringstream line;
    line << "  " << std::left << std::setw(30) << phase << std::right << std::setw(10) << std::fixed
         << std::setprecision(3) << seconds << " s";
    if (!detail.empty()) line << "   " << detail;
    out << line.str() << "\n";
}

// What the arena line adds in parentheses: the reductions applied and where the build stopped.
std::string arena_notes(const SolveStats& v) {
    std::string out;
    if (v.dropped_variables > 0)
        out += " (" + std::to_string(v.dropped_variables) + (v.dropped_variables == 1 ? " variable" : " variables") +
               " that no transition or goal reads currently left out of the state)";
    if (v.lost_states_pruned) out += " (replies into states lost by a current-state guarantee left out)";
    if (v.decided_on_part)
        out += " (decided on the part built: " + with_commas(v.expanded_states) +
               " states expanded, the others counted as won and as lost; " + std::to_string(v.arena_builds) +
               (v.arena_builds == 1 ? " build)" : " builds)");
    else if (v.decided_with_one_reply)
        out += " (decided where the robot keeps one reply per move" +
               (v.expanded_states < v.states
                    ? ": " + with_commas(v.expanded_states) + " states expanded, the others counted as lost)"
                    : std::string(")"));
    else if (v.expanded_states < v.states)
        out += " (stopped at a forced deadlock after expanding " + with_commas(v.expanded_states) + " states)";
    return out;
}

}  // namespace

RunStats run_stats(double parse_seconds, const SolveStats& solve, std::string extraction_phase,
                   const ResourceBudget& budget) {
    RunStats r;
    r.parse_seconds = parse_seconds;
    r.solve = solve;
    r.extraction_phase = std::move(extraction_phase);
    r.peak_rss_kb = peak_rss_kb();
    r.accounted_peak_bytes = budget.peak();
    return r;
}

void print_stats(std::ostream& out, const RunStats& s) {
    const SolveStats& v = s.solve;
    out << "gr1x stats:\n";
    stats_line(out, "parse", s.parse_seconds, "");
    stats_line(out, "arena build", v.arena_seconds,
               with_commas(v.states) + " states, " + with_commas(v.env_moves) + " env moves, " + with_commas(v.edges) +
                   " edges, " + with_commas(v.arena_bytes) + " bytes" + arena_notes(v));
    stats_line(out, "fixpoint", v.fixpoint_seconds,
               std::to_string(v.fixpoint_iterations) + " iterations, " + with_commas(v.attractor_passes) +
                   " attractor passes");
    if (!s.extraction_phase.empty()) stats_line(out, s.extraction_phase, v.extraction_seconds, "");
    const double explanation = std::max(0.0, s.explanation_seconds);
    if (s.explanation_seconds >= 0) stats_line(out, "explanation", explanation, s.explanation_detail);
    const double repairs = std::max(0.0, s.repair_seconds);
    if (s.repair_seconds >= 0) stats_line(out, "repair suggestions", repairs, s.repair_detail);
    stats_line(out, "total",
               s.parse_seconds + v.arena_seconds + v.fixpoint_seconds + v.extraction_seconds + explanation + repairs,
               "");
    out << "  peak memory " << std::fixed << std::setprecision(1) << static_cast<double>(s.peak_rss_kb) / 1024.0
        << " MiB (" << with_commas(s.peak_rss_kb) << " KiB, getrusage ru_maxrss); --max-memory account at its peak "
        << byte_size(s.accounted_peak_bytes);
    if (v.edges > 0)
        out << "; arena " << std::setprecision(1) << static_cast<double>(v.arena_bytes) / static_cast<double>(v.edges)
            << " bytes per edge";
    out << "\n";
}

}  // namespace gr1x::cli
