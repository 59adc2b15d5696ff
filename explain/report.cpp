#include "explain/report.h"

#include <algorithm>
#include <map>
#include <set>
#include <sstream>

#include "explain/core_check.h"
#include "explain/repair_report.h"
#include "explain/sentence_words.h"
#include "solver/export/strategy_export.h"
#include "spec/text_file.h"

namespace gr1x {

std::string_view line_role_name(LineRole r) {
    switch (r) {
        case LineRole::Core: return "core";
        case LineRole::Goal: return "goal";
        case LineRole::Context: return "context";
        case LineRole::Assumption: return "assumption";
        case LineRole::NotInvolved: return "not involved";
    }
    return "?";
}

namespace {

bool contains(const std::vector<uint32_t>& v, uint32_t x) { return std::find(v.begin(), v.end(), x) != v.end(); }

// Initial conditions are context: all of them under `all`, the core's under env-all-sys-exists.
LineRole role_of(const Gr1Spec& spec, Part p, uint32_t index, const CoreSet& core) {
    if (p == Part::SysTrans && contains(core.safety, index)) return LineRole::Core;
    if (p == Part::SysGoals && contains(core.goals, index)) return LineRole::Goal;
    if (p == Part::SysInit && (spec.init == InitSemantics::All || contains(core.init, index))) return LineRole::Context;
    if (is_env(p)) return LineRole::Assumption;
    return LineRole::NotInvolved;
}

// The stronger role wins when a sentence gives several conjuncts.
int strength(LineRole r) { return r == LineRole::Core || r == LineRole::Goal ? 2 : r == LineRole::NotInvolved ? 0 : 1; }

std::vector<std::string> topology_regions(const Gr1Spec& spec, const CoreSet& core) {
    std::vector<std::string> out;
    for (const uint32_t k : core.safety) {
        const auto& p = spec.part(Part::SysTrans)[k].provenance;
        if (p.origin == Origin::Topology) out.push_back(p.region);
    }
    return out;
}

std::vector<uint32_t> lines_of(const Gr1Spec& spec, Part part, const std::vector<uint32_t>& idx) {
    std::set<uint32_t> lines;
    for (const uint32_t k : idx) {
        const auto& p = spec.part(part)[k].provenance;
        if (p.origin == Origin::User && p.pos.line > 0) lines.insert(p.pos.line);
    }
    return {lines.begin(), lines.end()};
}

std::string_view method_name(MinimizeMethod m) { return m == MinimizeMethod::Deletion ? "deletion" : "quickxplain"; }

// "3 more realizability checks": more, because every search shares one memo.
std::string checks_text(uint32_t n) { return std::to_string(n) + " more realizability check" + (n == 1 ? "" : "s"); }

std::string lines_text(const std::vector<uint32_t>& lines) {
    std::vector<std::string> xs;
    for (const uint32_t l : lines) xs.push_back(std::to_string(l));
    if (lines.empty()) return "no sentence";
    return (lines.size() == 1 ? "line " : "lines ") + join(xs, ", ");
}

// "lines 12, 30" for the guarantees of a core, with their names when they have some (Spectra's
// asm/gar names): "lines 12 (initialState), 30".
std::string groups_text(const Gr1Spec& spec, const std::vector<GuaranteeRef>& groups) {
    std::map<uint32_t, std::vector<std::string>> lines;
    for (const GuaranteeRef& g : groups) {
        const Provenance& p = spec.part(g.part)[g.index].provenance;
        if (p.pos.line == 0) continue;
        auto& names = lines[p.pos.line];
        if (!p.name.empty() && std::find(names.begin(), names.end(), p.name) == names.end()) names.push_back(p.name);
    }
    if (lines.empty()) return "no sentence";
    std::vector<std::string> xs;
    for (const auto& [line, names] : lines)
        xs.push_back(std::to_string(line) + (names.empty() ? "" : " (" + join(names, ", ") + ")"));
    return (lines.size() == 1 ? "line " : "lines ") + join(xs, ", ");
}

// The variables whose value the counterstrategy's states do not carry (Counterstrategy::
// dropped_vars): a state's words leave them out.
std::vector<uint32_t> not_carried(const Explanation& e) {
    return e.result.counterstrategy ? e.result.counterstrategy->dropped_vars : std::vector<uint32_t>{};
}

bool shown(const std::vector<uint32_t>& hidden, size_t k) {
    return !std::binary_search(hidden.begin(), hidden.end(), static_cast<uint32_t>(k));
}

// "in porch, with radio" for a state ("with nothing on", or "in any state" when it shows
// no variable); the sensors that are on for an input. The `hidden` variables (sorted) are
// left out.
std::string situation(const Gr1Spec& spec, const Valuation& v, Player who, const std::vector<uint32_t>& hidden = {}) {
    std::string where;
    std::vector<std::string> on;
    bool any = false;  // some variable of `who` is shown
    for (size_t k = 0; k < spec.variables.size(); ++k) {
        const Variable& var = spec.variables[k];
        if (var.player != who || !shown(hidden, k)) continue;
        any = true;
        if (var.role == VarRole::Location)
            where = "in " + spec.value_words(static_cast<uint32_t>(k), v[k]);
        else if (var.type == VarType::Boolean && v[k] != 0)
            on.push_back(var.name);
        else if (var.type != VarType::Boolean)
            on.push_back(var.name + "=" + var.value_name(v[k]));
    }
    if (who == Player::Env) return on.empty() ? "senses nothing" : "senses " + join(on, " and ");
    if (where.empty() && on.empty()) return any ? "with nothing on" : "in any state";
    return where + (on.empty() ? "" : std::string(where.empty() ? "" : ", ") + "with " + join(on, ", "));
}

// Up to this many situations of a livelock trap, or deadlocks, are listed one by one; more are summarised.
constexpr size_t kListedPlaces = 8;

// "0..7, 16..23, 40" for the sorted values of an integer variable.
std::string ranges(const Variable& var, const std::vector<int32_t>& values) {
    std::vector<std::string> parts;
    for (size_t i = 0; i < values.size();) {
        size_t j = i;
        while (j + 1 < values.size() && values[j + 1] == values[j] + 1) ++j;
        parts.push_back(var.value_name(values[i]) + (j > i ? ".." + var.value_name(values[j]) : ""));
        i = j + 1;
    }
    return join(parts, ", ");
}

// What the valuations share, variable by variable: "in r1, r2 or r3 (and 40 more), beep0
// on or off" (only `who`'s variables; a variable that never changes is said once).
std::string summary(const Gr1Spec& spec, const std::vector<Valuation>& vs, Player who,
                    const std::vector<uint32_t>& hidden) {
    constexpr size_t kNamed = 12;
    std::vector<std::string> parts;
    for (size_t k = 0; k < spec.variables.size(); ++k) {
        const Variable& var = spec.variables[k];
        if (var.player != who || !shown(hidden, k)) continue;
        std::set<int32_t> seen;
        for (const Valuation& v : vs) seen.insert(v[k]);
        const std::vector<int32_t> values(seen.begin(), seen.end());
        if (var.type == VarType::Boolean) {
            parts.push_back(var.name + (values.size() == 2 ? " on or off" : values[0] != 0 ? " on" : " off"));
        } else if (var.role == VarRole::Location) {
            std::vector<std::string> names;
            for (size_t i = 0; i < values.size() && i < kNamed; ++i)
                names.push_back(spec.value_words(static_cast<uint32_t>(k), values[i]));
            const size_t more = values.size() > kNamed ? values.size() - kNamed : 0;
            parts.push_back("in " + join(names, ", ") + (more > 0 ? " and " + std::to_string(more) + " more" : ""));
        } else if (var.type == VarType::Integer) {
            parts.push_back(var.name + " in " + ranges(var, values));
        } else {
            std::vector<std::string> names;
            for (const int32_t x : values) names.push_back(var.value_name(x));
            parts.push_back(var.name + " in {" + join(names, ", ") + "}");
        }
    }
    return join(parts, "; ");
}

// "24 situations (pos in 4..15; flag on or off)": `count` distinct situations (inputs for
// the environment) of `vs`, by what they share.
std::string summarised(const Gr1Spec& spec, const std::vector<Valuation>& vs, size_t count, Player who,
                       const std::vector<uint32_t>& hidden = {}) {
    return std::to_string(count) + (who == Player::Sys ? " situations (" : " inputs (") +
           summary(spec, vs, who, hidden) + ")";
}

// What forbids every move at a deadlock: the user lines and what generated the other
// conjuncts (a Spectra monitor, counter, PREV, ...), from its group-MUS.
struct Forbidding {
    std::vector<uint32_t> lines;
    std::vector<std::string> sources;
    static Forbidding of(const Gr1Spec& spec, const std::vector<uint32_t>& safety) {
        return {lines_of(spec, Part::SysTrans, safety), generated_sources(spec, safety)};
    }
    // "lines 12, 13", "line 160 and the constraints of monitor m", "the constraints of monitor m".
    [[nodiscard]] std::string text() const {
        if (sources.empty()) return lines_text(lines);
        const std::string generated = "the constraints of " + join(sources, ", ");
        return lines.empty() ? generated : lines_text(lines) + " and " + generated;
    }
    [[nodiscard]] bool several() const { return lines.size() + sources.size() > 1; }
    auto operator<=>(const Forbidding&) const = default;
};

// The distinct situations of one player, in words (sorted) and one valuation each (in the order met).
struct Situations {
    std::vector<uint32_t> hidden;  // variables left out of the words
    std::set<std::string> words;
    std::vector<Valuation> valuations;
    void add(const Gr1Spec& spec, const Valuation& v, Player who) {
        if (words.insert(situation(spec, v, who, hidden)).second) valuations.push_back(v);
    }
    // The one situation in words, or "in one of 24 situations (...)" / "gives one of 3 inputs (...)".
    [[nodiscard]] std::string text(const Gr1Spec& spec, Player who) const {
        if (words.size() == 1) return *words.begin();
        return (who == Player::Sys ? "in one of " : "gives one of ") +
               summarised(spec, valuations, words.size(), who, hidden);
    }
};

// Deadlocks that share what forbids the moves: their situations, counted.
struct DeadlockGroup {
    Situations robot, environment;
    size_t count = 0;
    // An empty group of `e`'s deadlocks (their states' words without the variables not carried).
    static DeadlockGroup of(const Explanation& e) {
        DeadlockGroup g;
        g.robot.hidden = not_carried(e);
        return g;
    }
    void add(const Gr1Spec& spec, const DeadlockCase& d) {
        robot.add(spec, d.state, Player::Sys);
        environment.add(spec, d.input, Player::Env);
        ++count;
    }
    // "When the robot is ... and the environment ..., no move satisfies <forbidding> together."
    // ("... satisfies line 7." for one line), after "In 12 deadlocks: " when there are several.
    [[nodiscard]] std::string sentence(const Gr1Spec& spec, const Forbidding& f) const {
        return (count > 1 ? "In " + std::to_string(count) + " deadlocks: w" : "W") + "hen the robot is " +
               robot.text(spec, Player::Sys) + " and the environment " + environment.text(spec, Player::Env) +
               ", no move satisfies " + f.text() + (f.several() ? " together." : ".");
    }
};

// Every deadlock in a sentence of its own when there are at most kListedPlaces of them;
// otherwise one sentence per set of lines that forbid the moves, summarising its
// situations by what they share, and one for the deadlocks not explained one by one.
std::vector<std::string> deadlock_witness(const Gr1Spec& spec, const Explanation& e) {
    std::vector<std::string> out;
    if (e.deadlocks.size() + e.unexplained_deadlocks.size() <= kListedPlaces) {
        for (const auto& d : e.deadlocks) {
            DeadlockGroup one = DeadlockGroup::of(e);
            one.add(spec, d);
            const std::string sentence = one.sentence(spec, Forbidding::of(spec, d.safety));
            if (std::find(out.begin(), out.end(), sentence) == out.end()) out.push_back(sentence);
        }
        if (!e.unexplained_deadlocks.empty())
            out.push_back("(" + std::to_string(e.unexplained_deadlocks.size()) + " more deadlocks are not listed)");
        return out;
    }
    std::map<Forbidding, DeadlockGroup> by_lines;
    for (const auto& d : e.deadlocks)
        by_lines.try_emplace(Forbidding::of(spec, d.safety), DeadlockGroup::of(e)).first->second.add(spec, d);
    for (const auto& [forbidding, group] : by_lines) out.push_back(group.sentence(spec, forbidding));
    if (!e.unexplained_deadlocks.empty()) {
        DeadlockGroup rest = DeadlockGroup::of(e);
        for (const auto& d : e.unexplained_deadlocks) rest.add(spec, d);
        out.push_back("No move is legal either in " + std::to_string(rest.count) +
                      " more deadlocks, not explained one by one: the robot is " + rest.robot.text(spec, Player::Sys) +
                      " and the environment " + rest.environment.text(spec, Player::Env) + ".");
    }
    return out;
}

std::string fixes_text(const RepairSearch* fixes) {
    return fixes ? "\nHow to fix it: " + repair_list_text(*fixes) : "";
}

}  // namespace

std::vector<MarkedLine> marked_lines(const Gr1Spec& spec, const CoreSet& core) {
    std::map<uint32_t, MarkedLine> by_line;
    for (const Part p : kAllParts) {
        for (uint32_t k = 0; k < spec.part(p).size(); ++k) {
            const auto& pr = spec.part(p)[k].provenance;
            if (pr.origin != Origin::User || pr.pos.line == 0) continue;
            const LineRole r = role_of(spec, p, k, core);
            auto [it, inserted] = by_line.try_emplace(pr.pos.line, MarkedLine{pr.pos.line, pr.sentence, p, r});
            if (!inserted && strength(r) > strength(it->second.role)) it->second.role = r, it->second.part = p;
        }
    }
    std::vector<MarkedLine> out;
    for (auto& [line, m] : by_line) out.push_back(std::move(m));
    return out;
}

TrapSituations trap_situations(const Gr1Spec& spec, const Explanation& e) {
    TrapSituations t;
    if (!e.result.counterstrategy) return t;
    const Counterstrategy& cs = *e.result.counterstrategy;
    Situations robot, environment;
    robot.hidden = not_carried(e);
    for (const uint32_t q : e.trap_nodes) {
        robot.add(spec, cs.nodes[q].state, Player::Sys);
        environment.add(spec, cs.nodes[q].input, Player::Env);
    }
    t.places.assign(robot.words.begin(), robot.words.end());
    t.inputs.assign(environment.words.begin(), environment.words.end());
    t.robot = std::move(robot.valuations);
    t.environment = std::move(environment.valuations);
    return t;
}

std::vector<std::string> witness(const Gr1Spec& spec, const Explanation& e) {
    std::vector<std::string> out = deadlock_witness(spec, e);
    if (!e.trap_nodes.empty() && e.result.counterstrategy) {
        const TrapSituations t = trap_situations(spec, e);
        std::string goal;
        if (e.goal) goal = " from reaching '" + spec.part(Part::SysGoals)[*e.goal].provenance.sentence + "'";
        const std::string places = t.places.size() <= kListedPlaces ? join(t.places, "; ")
                                                                    : "in " + summarised(spec, t.robot, t.places.size(),
                                                                                         Player::Sys, not_carried(e));
        const std::string inputs = t.inputs.size() <= kListedPlaces
                                       ? join(t.inputs, " or ")
                                       : "gives " + summarised(spec, t.environment, t.inputs.size(), Player::Env);
        out.push_back("The environment keeps the robot" + goal + ": the robot stays " + places +
                      ", while the environment " + inputs + ".");
    }
    for (const std::string& r : topology_regions(spec, e.core)) {
        std::string moves = topology_words(spec, r);
        moves[0] = 'F';
        out.push_back(moves + " (the map).");
    }
    return out;
}

std::string text_report(const Gr1Spec& spec, const Explanation& e, bool colour, const RepairSearch* fixes) {
    std::ostringstream out;
    const Diagnosis& d = *e.result.diagnosis;
    out << d.summary << "\n";
    for (const auto& f : d.findings) out << "  analysis: " << f << "\n";
    if (!e.explained) return out.str() + fixes_text(fixes);
    const char* red = colour ? "\033[1;31m" : "";
    const char* yellow = colour ? "\033[1;33m" : "";
    const char* dim = colour ? "\033[2m" : "";
    const char* off = colour ? "\033[0m" : "";
    out << "\n";
    for (const auto& m : marked_lines(spec, e.core)) {
        const char* c = m.role == LineRole::Core ? red : m.role == LineRole::Goal ? yellow : dim;
        const char* tag = m.role == LineRole::Core         ? "  <- core"
                          : m.role == LineRole::Goal       ? "  <- goal that cannot be reached"
                          : m.role == LineRole::Context    ? "  (context: where the trap springs)"
                          : m.role == LineRole::Assumption ? "  (assumption)"
                                                           : "";
        out << c << (m.role == LineRole::Core || m.role == LineRole::Goal ? "* " : "  ") << m.line << ": " << m.text
            << off << tag << "\n";
    }
    out << "\n";
    for (const auto& w : witness(spec, e)) out << w << "\n";
    out << "\nCore found by the " << e.method << " method";
    if (e.method == "reactive" || e.method == "paper") out << " at depth " << e.depth;
    out << (e.verified ? ", verified by realizability" : ", NOT verified") << " (" << e.sat_calls << " SAT calls, "
        << e.verify_checks << " realizability checks).\n";
    if (e.minimal) {
        out << "Realizability-minimal core (" << method_name(e.minimal->method)
            << "): " << groups_text(spec, e.minimal->core) << " (" << checks_text(e.minimal->realizability_checks)
            << "; a plain deletion over all guarantees needs " << e.minimal->plain_deletion_checks << ").\n";
    }
    if (e.all_cores) {
        out << (e.all_cores->complete ? "Every minimal core" : "The first minimal cores (the bound stopped the search)")
            << " (" << e.all_cores->cores.size() << ", " << checks_text(e.all_cores->realizability_checks) << "):\n";
        for (const auto& core : e.all_cores->cores) out << "  " << groups_text(spec, core) << "\n";
    }
    if (e.coarse)
        out << "The earlier method would highlight " << lines_text(lines_of(spec, Part::SysTrans, e.coarse->safety))
            << " plus the goal.\n";
    for (const auto& n : e.notes) out << dim << "note: " << n << off << "\n";
    return out.str() + fixes_text(fixes);
}

nlohmann::json failure_kind_json(Failure f) {
    return f == Failure::None ? nlohmann::json(nullptr) : nlohmann::json(std::string(failure_name(f)));
}

nlohmann::json deadlocks_json(const Gr1Spec& spec, const Explanation& e) {
    nlohmann::json list = nlohmann::json::array();
    const std::vector<uint32_t> hidden = not_carried(e);
    auto add = [&](const DeadlockCase& d, nlohmann::json lines) {
        nlohmann::json state = valuation_json(spec, d.state, std::nullopt);
        for (const uint32_t v : hidden) state.erase(spec.variables[v].name);
        list.push_back({{"robot", situation(spec, d.state, Player::Sys, hidden)},
                        {"environment", situation(spec, d.input, Player::Env)},
                        {"state", std::move(state)},
                        {"input", valuation_json(spec, d.input, Player::Env)},
                        {"lines", std::move(lines)}});
    };
    for (const auto& d : e.deadlocks) add(d, lines_of(spec, Part::SysTrans, d.safety));
    for (const auto& d : e.unexplained_deadlocks) add(d, nullptr);
    return list;
}

nlohmann::json json_report(const Gr1Spec& spec, const Explanation& e, const RepairSearch* fixes) {
    const Diagnosis& d = *e.result.diagnosis;
    auto sentences = [&](const CoreSet& c) {
        nlohmann::json list = nlohmann::json::array();
        for (const auto& m : marked_lines(spec, c))
            if (m.role == LineRole::Core || m.role == LineRole::Goal)
                list.push_back({{"line", m.line}, {"text", m.text}, {"part", part_name(m.part)}});
        return list;
    };
    nlohmann::json j{{"verdict", e.result.realizable ? "realizable" : "unrealizable"},
                     {"unsatisfiable", d.unsatisfiable},
                     {"vacuous", d.vacuous},
                     {"kind", failure_kind_json(d.failure)},
                     {"summary", d.summary},
                     {"findings", d.findings}};
    j["goal"] = nullptr;
    const std::optional<uint32_t> goal = e.goal ? e.goal : d.culprit_goal;
    if (goal) {
        const auto& p = spec.part(Part::SysGoals)[*goal].provenance;
        j["goal"] = {{"line", p.pos.line}, {"text", p.sentence}};
    }
    j["core"] = nullptr;
    if (e.explained) {
        nlohmann::json context = nlohmann::json::array();
        for (const auto& m : marked_lines(spec, e.core))
            if (m.role == LineRole::Context) context.push_back({{"line", m.line}, {"text", m.text}});
        j["core"] = {{"sentences", sentences(e.core)},
                     {"sat_sentences", sentences(e.sat_core)},
                     {"topology", topology_regions(spec, e.core)},
                     {"context", context},
                     {"depth", e.depth},
                     {"verified", e.verified},
                     {"minimal", e.core_minimal},
                     {"method", e.method},
                     {"sat_calls", e.sat_calls},
                     {"realizability_checks", e.verify_checks},
                     {"witness", witness(spec, e)},
                     {"notes", e.notes}};
        if (!e.trap_nodes.empty()) {
            const TrapSituations t = trap_situations(spec, e);
            j["core"]["trap"] = {{"robot", t.places}, {"environment", t.inputs}};
        }
        if (!e.deadlocks.empty() || !e.unexplained_deadlocks.empty()) j["core"]["deadlocks"] = deadlocks_json(spec, e);
    }
    // A core given as guarantee groups: every group (initial conditions too), with its name when it has one.
    auto group_sentences = [&](const std::vector<GuaranteeRef>& core) {
        nlohmann::json list = nlohmann::json::array();
        for (const GuaranteeRef& g : core) {
            const auto& p = spec.part(g.part)[g.index].provenance;
            list.push_back({{"line", p.pos.line}, {"text", p.sentence}, {"part", part_name(g.part)}});
            if (!p.name.empty()) list.back()["name"] = p.name;
        }
        return list;
    };
    if (e.minimal) {
        j["minimal_core"] = {{"sentences", group_sentences(e.minimal->core)},
                             {"method", method_name(e.minimal->method)},
                             {"realizability_checks", e.minimal->realizability_checks},
                             {"plain_deletion_checks", e.minimal->plain_deletion_checks},
                             {"undecided", e.minimal->undecided},
                             {"minimal", e.minimal->undecided == 0}};
    }
    if (e.all_cores) {
        nlohmann::json cores = nlohmann::json::array();
        for (const auto& core : e.all_cores->cores) cores.push_back({{"sentences", group_sentences(core)}});
        j["all_cores"] = {{"cores", cores},
                          {"complete", e.all_cores->complete},
                          {"realizability_checks", e.all_cores->realizability_checks}};
    }
    if (e.coarse) j["coarse"] = {{"sentences", sentences(*e.coarse)}};
    if (fixes) j["how_to_fix"] = repair_json(*fixes);
    return j;
}

}  // namespace gr1x
