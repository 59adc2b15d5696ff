#include "explain/repair_spectra.h"

#include <regex>

#include "spec/text_file.h"

namespace gr1x {

namespace {

// A name Spectra reads back: the reader's own fresh names (`x#2`) are not.
bool spellable(const Variable& v) { return v.role != VarRole::Memory && v.name.find('#') == std::string::npos; }

// "x", "!x", "next(x)", "x = 3", "next(mode = idle)".
std::string literal(const Gr1Spec& spec, const Literal& l, bool next) {
    const Variable& v = spec.variables[l.var];
    if (v.type == VarType::Boolean) {
        const std::string name = next ? "next(" + v.name + ")" : v.name;
        return l.value ? name : "!" + name;
    }
    const std::string eq = v.name + " = " + v.value_name(l.value);
    return next ? "next(" + eq + ")" : eq;
}

// The situation's values joined by &, or empty when one cannot be spelled.
std::string conjunction(const Gr1Spec& spec, const Situation& s, bool input_next) {
    std::vector<std::string> parts;
    for (const Literal& l : s.state) parts.push_back(literal(spec, l, false));
    for (const Literal& l : s.input) parts.push_back(literal(spec, l, input_next));
    for (const auto* ls : {&s.state, &s.input})
        for (const Literal& l : *ls)
            if (!spellable(spec.variables[l.var])) return "";
    return join(parts, " & ");
}

struct Span {
    uint32_t first = 0, last = 0;  // file lines, 1-based
    std::string text;              // the statement, its lines joined by spaces
};

// The statement that starts at `pos` and ends at the next ';' outside comments, when it has
// its lines to itself (nothing before it on its first line, only a comment after it).
std::optional<Span> statement_at(std::string_view text, const SourcePos& pos) {
    const std::vector<std::string_view> lines = split_lines(text);
    if (pos.line == 0 || pos.line > lines.size() || pos.column == 0) return std::nullopt;
    const std::string_view first = lines[pos.line - 1];
    if (first.find_first_not_of(" \t") != pos.column - 1) return std::nullopt;
    Span s{pos.line, pos.line, {}};
    for (uint32_t l = pos.line; l <= lines.size(); ++l) {
        std::string_view line = lines[l - 1].substr(l == pos.line ? pos.column - 1 : 0);
        line = line.substr(0, line.find("//"));
        if (line.find("/*") != std::string_view::npos) return std::nullopt;
        const size_t semi = line.find(';');
        s.text += (s.text.empty() ? "" : " ") +
                  std::string(line.substr(0, semi == std::string_view::npos ? line.size() : semi + 1));
        s.last = l;
        if (semi == std::string_view::npos) continue;
        if (line.find_first_not_of(" \t\r", semi + 1) != std::string_view::npos) return std::nullopt;
        return s;
    }
    return std::nullopt;
}

// "gar name: G (s1) | (s2) | (body);" for "gar name: G body;" (or alw, always, trans).
std::string weakened_statement(const Gr1Spec& spec, const std::string& statement, const std::vector<Situation>& ss) {
    static const std::regex form(R"(^\s*(gar|guarantee)\s+(\w+\s*:\s*)?(G|alw|always|trans)\s+([\s\S]*\S)\s*;\s*$)");
    std::smatch m;
    if (!std::regex_match(statement, m, form)) return "";
    std::string out = m[1].str() + " " + m[2].str() + "G ";
    for (const Situation& s : ss) {
        const std::string c = conjunction(spec, s, true);
        if (c.empty()) return "";
        out += "(" + c + ") | ";
    }
    return out + "(" + m[4].str() + ");";
}

}  // namespace

std::string spectra_assumption(const Gr1Spec& spec, RepairKind kind, const Situation& s) {
    const std::string c = conjunction(spec, s, kind == RepairKind::EnvSafety);
    if (c.empty()) return "";
    const bool one = s.state.size() + s.input.size() == 1;
    std::string negated =
        one && spec.variables[s.input.empty() ? s.state[0].var : s.input[0].var].type == VarType::Boolean
            ? (c[0] == '!' ? c.substr(1) : "!" + c)
            : "!(" + c + ")";
    const char* op = kind == RepairKind::EnvGoal ? "alwEv" : kind == RepairKind::EnvInit ? "ini" : "G";
    return std::string("asm ") + op + " " + negated + ";";
}

std::optional<FileEdit> spectra_statement_edit(const Gr1Spec& spec, std::string_view text, const RepairCandidate& c) {
    const Provenance& p = spec.part(c.part)[c.index].provenance;
    const std::optional<Span> s = statement_at(text, p.pos);
    if (!s) return std::nullopt;
    FileEdit ed{true, s->first, c.part, s->text, {}, s->last};
    if (c.kind == RepairKind::WeakenGuarantee) {
        ed.replacement = weakened_statement(spec, s->text, c.situations);
        if (ed.replacement.empty()) return std::nullopt;
    }
    return ed;
}

}  // namespace gr1x
