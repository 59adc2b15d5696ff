#include "explain/repair_text.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdio>

#include "explain/repair_spectra.h"
#include "spec/ltlmop/section_file.h"
#include "spec/text_file.h"

namespace gr1x {

namespace {

bool is_ltlmop(const Gr1Spec& spec) { return spec.format == InputFormat::Ltlmop; }
bool is_spectra(const Gr1Spec& spec) { return spec.format == InputFormat::Spectra; }

// The rooms a location lies in (none for free space); its label without a workspace.
std::vector<std::string> rooms_of(const Gr1Spec& spec, const Literal& l) {
    const Variable& v = spec.variables[l.var];
    if (!spec.workspace || static_cast<size_t>(l.value) >= spec.workspace->pieces.size())
        return {v.value_name(l.value)};
    const Workspace& ws = *spec.workspace;
    std::vector<std::string> out;
    for (const uint32_t r : ws.pieces[static_cast<size_t>(l.value)].regions)
        if (ws.regions[r].kind == RegionKind::Room) out.push_back(ws.regions[r].name);
    return out;
}

// A current value in LTLMoP's past tense: "you were in kitchen", "you did not sense fire".
// A location is said by its rooms ("you were in kitchen and you were in hall").
std::string past_words(const Gr1Spec& spec, const Literal& l) {
    const Variable& v = spec.variables[l.var];
    if (v.role == VarRole::Location) {
        std::vector<std::string> ws;
        for (const std::string& room : rooms_of(spec, l)) ws.push_back("you were in " + room);
        return join(ws, " and ");
    }
    if (v.player == Player::Env) return l.value ? "you sensed " + v.name : "you did not sense " + v.name;
    return l.value ? "you activated " + v.name : "you did not activate " + v.name;
}

// A value as a proposition of a sentence: "person", "not person", "x = 3".
std::string value_words(const Gr1Spec& spec, const Literal& l) {
    const Variable& v = spec.variables[l.var];
    if (v.type == VarType::Boolean) return l.value ? v.name : "not " + v.name;
    return v.name + " = " + v.value_name(l.value);
}

// A value in the summary: "person on", "the robot in r5", "x = 3".
std::string summary_words(const Gr1Spec& spec, const Literal& l) {
    const Variable& v = spec.variables[l.var];
    if (v.role == VarRole::Location)
        return "the robot in " +
               (spec.workspace ? spec.workspace->describe(static_cast<uint32_t>(l.value)) : v.value_name(l.value));
    if (v.type == VarType::Boolean) return v.name + (l.value ? " on" : " off");
    return v.name + " = " + v.value_name(l.value);
}

enum class Words : uint8_t { Past, Value, Summary };

std::vector<std::string> words(const Gr1Spec& spec, const std::vector<Literal>& ls, Words w) {
    std::vector<std::string> out;
    for (const Literal& l : ls)
        if (w != Words::Past || spec.variables[l.var].role != VarRole::Location || !rooms_of(spec, l).empty())
            out.push_back(w == Words::Past    ? past_words(spec, l)
                          : w == Words::Value ? value_words(spec, l)
                                              : summary_words(spec, l));
    return out;
}

Formula literal(const Gr1Spec& spec, const Literal& l, bool next) {
    const VarRef r{l.var, next};
    if (spec.variables[l.var].type == VarType::Boolean) return l.value ? Formula::atom(r) : !Formula::atom(r);
    return Formula::equals(r, l.value);
}

// The structuredslugs line of one situation: !(state & input') for a safety, !(input) for a goal or a start.
std::string formula_line(const Gr1Spec& spec, RepairKind kind, const Situation& s) {
    std::vector<Formula> fs;
    for (const Literal& l : s.state) fs.push_back(literal(spec, l, false));
    for (const Literal& l : s.input) fs.push_back(literal(spec, l, kind == RepairKind::EnvSafety));
    return to_string(!Formula::conj(std::move(fs)), spec.variables);
}

// "not (a and not b)" for the situation's inputs; one input alone is simply negated.
std::string negated_inputs(const Gr1Spec& spec, const Situation& s) {
    if (s.input.size() == 1 && spec.variables[s.input[0].var].type == VarType::Boolean)
        return value_words(spec, Literal{s.input[0].var, 1 - s.input[0].value});
    return "not (" + join(words(spec, s.input, Words::Value), " and ") + ")";
}

// The structured-English sentence of one situation.
std::string sentence(const Gr1Spec& spec, RepairKind kind, const Situation& s) {
    if (kind == RepairKind::EnvGoal) return "Infinitely often " + negated_inputs(spec, s);
    if (kind == RepairKind::EnvInit) return "Env starts with " + negated_inputs(spec, s);
    const std::vector<std::string> state = words(spec, s.state, Words::Past);  // free space cannot be named
    if (state.empty()) return "Always " + negated_inputs(spec, s);
    return "If " + join(state, " and ") + " then always " + negated_inputs(spec, s);
}

// The file line of a conjunct's sentence (LTLMoP numbers lines inside the Spec block).
uint32_t file_line(const Gr1Spec& spec, std::string_view text, const Provenance& p) {
    if (!is_ltlmop(spec)) return p.pos.line;
    const ltlmop::SectionFile f = ltlmop::parse_section_file(text, spec.source);
    const ltlmop::Header* h = f.find_header("Spec");
    return h == nullptr ? 0 : h->line + p.pos.line;
}

// Where lines added to `part` go: after this many lines of the file (appending the
// section's header first when `header` is set).
size_t insertion_point(const Gr1Spec& spec, std::string_view text, const std::vector<std::string>& lines, Part part,
                       std::string& header) {
    if (is_spectra(spec)) return lines.size();
    if (is_ltlmop(spec)) {
        const ltlmop::SectionFile f = ltlmop::parse_section_file(text, spec.source);
        const ltlmop::Header* h = f.find_header("Spec");
        if (h == nullptr) return lines.size();
        return h->data.empty() ? h->line : h->data.back().line;
    }
    const std::string wanted = part == Part::EnvGoals  ? "[ENV_LIVENESS]"
                               : part == Part::EnvInit ? "[ENV_INIT]"
                                                       : "[ENV_TRANS]";
    for (size_t k = 0; k < lines.size(); ++k) {
        const size_t b = lines[k].find_first_not_of(" \t"), e = lines[k].find_last_not_of(" \t\r");
        if (b != std::string::npos && lines[k].substr(b, e - b + 1) == wanted) return k + 1;
    }
    header = wanted;
    return lines.size();
}

// A next input in LTLMoP's present tense: "you are sensing person", "you are not sensing person".
std::string present_words(const Gr1Spec& spec, const Literal& l) {
    const Variable& v = spec.variables[l.var];
    return (l.value ? "you are sensing " : "you are not sensing ") + v.name;
}

// "not (you were in deck and you are sensing person)"; one value alone is said negated
// ("you were not in deck"). Empty when a place cannot be named (free space).
std::string negated_situation(const Gr1Spec& spec, const Situation& s) {
    std::vector<std::string> ws;
    for (const Literal& l : s.state) {
        if (spec.variables[l.var].role == VarRole::Location && rooms_of(spec, l).empty()) return "";
        ws.push_back(past_words(spec, l));
    }
    for (const Literal& l : s.input) ws.push_back(present_words(spec, l));
    if (ws.size() == 1 && s.input.empty()) {
        const Literal& l = s.state[0];
        if (spec.variables[l.var].type == VarType::Boolean) return past_words(spec, Literal{l.var, 1 - l.value});
        if (spec.variables[l.var].role == VarRole::Location && rooms_of(spec, l).size() == 1)
            return "you were not in " + rooms_of(spec, l)[0];
    }
    return "not (" + join(ws, " and ") + ")";
}

std::string lower(std::string_view t) {
    std::string out(t);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

// Sentence `line` kept only where `condition` holds: "If C then R" becomes "If C and
// <condition> then R", a plain requirement "If <condition> then r". Forms with unless or
// if and only if are left alone (nothing returned).
std::string conditioned_sentence(std::string_view line, const std::string& condition) {
    const size_t b = line.find_first_not_of(" \t"), e = line.find_last_not_of(" \t\r");
    if (b == std::string_view::npos || condition.empty()) return "";
    const std::string text(line.substr(b, e - b + 1)), low = " " + lower(text) + " ";
    if (low.find(" unless ") != std::string::npos || low.find(" if and only if ") != std::string::npos) return "";
    const size_t then = low.rfind(" then ");
    if (low.rfind(" if ", 0) == 0 && then != std::string::npos) {
        std::string c = text.substr(3, then - 4);
        if (lower(c).find(" or ") != std::string::npos) c = "(" + c + ")";
        return "If " + c + " and " + condition + " then " + text.substr(then + 5);
    }
    if (low.find(" if ") != std::string::npos) return "";
    return "If " + condition + " then " + lower(text.substr(0, 1)) + text.substr(1);
}

// The structuredslugs line `line` kept only outside the situations: "s1 | s2 | (line)".
std::string relaxed_line(const Gr1Spec& spec, std::string_view line, const std::vector<Situation>& ss) {
    std::string_view body = line.substr(0, line.find('#'));
    const size_t b = body.find_first_not_of(" \t"), e = body.find_last_not_of(" \t\r");
    if (b == std::string_view::npos) return "";
    std::vector<Formula> where;
    for (const Situation& s : ss) {
        std::vector<Formula> fs;
        for (const Literal& l : s.state) fs.push_back(literal(spec, l, false));
        for (const Literal& l : s.input) fs.push_back(literal(spec, l, true));
        where.push_back(Formula::conj(std::move(fs)));
    }
    return to_string(Formula::disj(std::move(where)), spec.variables) + " | (" +
           std::string(body.substr(b, e - b + 1)) + ")";
}

// The weakened line of guarantee sentence `line`, in the input's syntax; empty when it
// cannot be written.
std::string weakened_line(const Gr1Spec& spec, std::string_view line, const std::vector<Situation>& ss) {
    if (!is_ltlmop(spec)) return relaxed_line(spec, line, ss);
    std::vector<std::string> conditions;
    for (const Situation& s : ss) {
        conditions.push_back(negated_situation(spec, s));
        if (conditions.back().empty()) return "";
    }
    return conditioned_sentence(line, join(conditions, " and "));
}

// "right after a state with the robot in deck, when the environment gives person on; or ..."
std::string situations_words(const Gr1Spec& spec, const std::vector<Situation>& ss) {
    std::vector<std::string> out;
    for (const Situation& s : ss) {
        std::vector<std::string> w;
        if (!s.state.empty())
            w.push_back("right after a state with " + join(words(spec, s.state, Words::Summary), " and "));
        if (!s.input.empty())
            w.push_back("when the environment gives " + join(words(spec, s.input, Words::Summary), " and "));
        out.push_back(join(w, ", "));
    }
    return join(out, "; or ");
}

// How each situation of an added assumption is said: the words before and after its input,
// for an environment goal, start or move (a move with a state adds "right after a state with").
struct Wording {
    std::array<const char*, 2> goal, init, move;
};

std::vector<std::string> situation_phrases(const Gr1Spec& spec, const RepairCandidate& c, const Wording& w) {
    const auto& around = c.kind == RepairKind::EnvGoal ? w.goal : c.kind == RepairKind::EnvInit ? w.init : w.move;
    std::vector<std::string> out;
    for (const Situation& s : c.situations) {
        std::string p = around[0] + join(words(spec, s.input, Words::Summary), " and ") + around[1];
        if (c.kind == RepairKind::EnvSafety && !s.state.empty())
            p += " right after a state with " + join(words(spec, s.state, Words::Summary), " and ");
        out.push_back(std::move(p));
    }
    return out;
}

std::string percent(double share) {
    char buf[32];
    std::snprintf(buf, sizeof buf, share >= 0.01 ? "%.0f%%" : "%.2g%%", 100 * share);
    return buf;
}

}  // namespace

std::vector<FileEdit> repair_edits(const Gr1Spec& spec, std::string_view text, const RepairCandidate& c) {
    const bool guarantee = c.kind == RepairKind::DropGuarantee || c.kind == RepairKind::WeakenGuarantee;
    if (guarantee && is_spectra(spec)) {
        std::optional<FileEdit> ed = spectra_statement_edit(spec, text, c);
        if (!ed) return {};
        return {std::move(*ed)};
    }
    if (guarantee) {
        const Provenance& p = spec.part(c.part)[c.index].provenance;
        const uint32_t line = file_line(spec, text, p);
        const std::vector<std::string_view> lines = split_lines(text);
        if (line == 0 || line > lines.size()) return {};
        FileEdit ed{true, line, c.part, std::string(lines[line - 1]), {}, 0, p.pos.line != line ? p.pos.line : 0};
        if (c.kind == RepairKind::WeakenGuarantee) {
            ed.replacement = weakened_line(spec, lines[line - 1], c.situations);
            if (ed.replacement.empty()) return {};
        }
        return {std::move(ed)};
    }
    const Part part = c.kind == RepairKind::EnvGoal   ? Part::EnvGoals
                      : c.kind == RepairKind::EnvInit ? Part::EnvInit
                                                      : Part::EnvTrans;
    std::vector<FileEdit> out;
    for (const Situation& s : c.situations) {
        std::string line = is_ltlmop(spec)    ? sentence(spec, c.kind, s)
                           : is_spectra(spec) ? spectra_assumption(spec, c.kind, s)
                                              : formula_line(spec, c.kind, s);
        if (line.empty()) return {};
        out.push_back(FileEdit{false, 0, part, std::move(line), {}, 0, 0});
    }
    return out;
}

std::string repair_summary(const Gr1Spec& spec, const RepairCandidate& c) {
    if (c.kind == RepairKind::DropGuarantee) {
        const Provenance& p = spec.part(c.part)[c.index].provenance;
        return "remove '" + p.sentence + "' (line " + std::to_string(p.pos.line) + ")";
    }
    if (c.kind == RepairKind::WeakenGuarantee) {
        const Provenance& p = spec.part(c.part)[c.index].provenance;
        return "keep '" + p.sentence + "' (line " + std::to_string(p.pos.line) + ") except " +
               situations_words(spec, c.situations);
    }
    const Wording w{{"the environment does not keep ", " forever"},
                    {"the environment does not start with ", ""},
                    {"the environment never has ", ""}};
    return "assume that " + join(situation_phrases(spec, c, w), "; and that ");
}

std::string repair_cost(const Gr1Spec& spec, const RepairCandidate& c) {
    if (c.kind == RepairKind::DropGuarantee) {
        const Provenance& p = spec.part(c.part)[c.index].provenance;
        const std::string what = "'" + p.sentence + "'";
        return c.part == Part::SysGoals
                   ? "the robot no longer has to reach " + what + ": runs that never do are allowed"
               : c.part == Part::SysInit ? "the robot may also start where " + what + " does not hold"
                                         : "the robot no longer has to keep " + what + ", anywhere";
    }
    if (c.kind == RepairKind::WeakenGuarantee)
        return "the robot no longer has to keep '" + spec.part(c.part)[c.index].provenance.sentence + "' " +
               situations_words(spec, c.situations) + " (" + percent(c.restriction) +
               " of the situations: a state and the next input); everywhere else it still must";
    const Wording w{{"the environment keeps ", " from some point on"},
                    {"the environment starts with ", ""},
                    {"the environment gives ", ""}};
    const std::string ruled_out = "runs in which " + join(situation_phrases(spec, c, w), ", or ") + " are ruled out";
    if (c.kind == RepairKind::EnvInit)
        return ruled_out + " (" + percent(c.restriction) + " of the environment's starts)";
    if (c.kind == RepairKind::EnvGoal)
        return ruled_out + "; no single move is (" + percent(c.restriction) + " of the environment's inputs give it)";
    return ruled_out + " (" + percent(c.restriction) + " of the environment's moves: a state and the next input)";
}

std::string apply_edits(std::string_view text, const Gr1Spec& spec, const std::vector<FileEdit>& edits,
                        const std::string& why) {
    std::vector<std::string> lines;
    for (const std::string_view l : split_lines(text)) lines.emplace_back(l);
    std::vector<std::pair<size_t, std::vector<std::string>>> inserts;  // after line, the lines
    const std::string comment = is_spectra(spec) ? "// " : "# ";
    for (const Part part : {Part::EnvInit, Part::EnvTrans, Part::EnvGoals}) {
        std::vector<std::string> add;
        for (const FileEdit& ed : edits)
            if (!ed.remove && ed.part == part) add.insert(add.end(), {comment + "gr1x repair: " + why, ed.text});
        if (add.empty()) continue;
        std::string header;
        const size_t at = insertion_point(spec, text, lines, part, header);
        if (!header.empty()) add.insert(add.begin(), {"", header});
        inserts.emplace_back(at, std::move(add));
    }
    for (const FileEdit& ed : edits) {
        const size_t last = std::max(ed.line, ed.last_line);
        if (!ed.remove || ed.line < 1 || last > lines.size()) continue;
        for (size_t l = ed.line; l <= last; ++l)
            lines[l - 1] = comment + "gr1x repair " + (ed.replacement.empty() ? "removed" : "replaced") +
                           " this line (" + why + "): " + lines[l - 1];
        if (!ed.replacement.empty()) inserts.push_back({last, {ed.replacement}});
    }
    std::stable_sort(inserts.begin(), inserts.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (auto& [at, add] : inserts) lines.insert(lines.begin() + static_cast<long>(at), add.begin(), add.end());
    std::string out;
    for (const std::string& l : lines) out += l + "\n";
    return out;
}

}  // namespace gr1x
