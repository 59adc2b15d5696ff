#include "spec/slugs/writer.h"

#include <functional>
#include <optional>

#include "spec/slugs/export_names.h"
#include "spec/slugs/infix_printer.h"
#include "spec/slugs/integer_bits.h"
#include "spec/slugs/slugsin_encoder.h"
#include "spec/slugs/slugsin_variables.h"
#include "spec/slugs/source_lines.h"
#include "spec/slugs/variable_syntax.h"

namespace gr1x::slugs {

namespace {

std::string header(const Gr1Spec& spec, std::string_view format, const ExportNames& names) {
    std::string out;
    if (spec.init == InitSemantics::All)
        out += std::string(kRoboticsSemanticsMarker) +
               ": every start allowed by both initial conditions must be winning (LTLMoP's convention).\n";
    out += "# Written by gr1x from " + (spec.source.empty() ? std::string("a specification") : spec.source) + " (" +
           std::string(input_format_name(spec.format)) + ") as " + std::string(format) + ".\n";
    for (const auto& r : names.renamed) out += "# renamed: " + r + " (not a legal " + std::string(format) + " name)\n";
    return out;
}

std::string one_line(std::string s) {
    for (char& c : s)
        if (c == '\n' || c == '\r') c = ' ';
    return s;
}

std::string labels_comment(const Variable& v) {
    std::string out = "# " + v.name + ":";
    for (size_t i = 0; i < v.labels.size(); ++i) out += (i == 0 ? " " : ", ") + std::to_string(i) + " = " + v.labels[i];
    return out + "\n";
}

// The variable sections in declaration order, a new header whenever the player changes.
std::string variable_sections(const std::vector<Variable>& variables,
                              const std::function<std::string(const Variable&)>& declare) {
    std::string out;
    bool env = false;
    bool sys = false;
    std::optional<Player> current;
    for (const auto& v : variables) {
        if (current != v.player) out += v.player == Player::Env ? "[INPUT]\n" : "[OUTPUT]\n";
        current = v.player;
        (v.player == Player::Env ? env : sys) = true;
        if (v.type == VarType::Enum) out += labels_comment(v);
        out += declare(v);
    }
    if (!sys) out += "\n[OUTPUT]\n";
    if (!env) out = "[INPUT]\n\n" + out;
    return out;
}

// A comment naming where a conjunct came from, when its text is not the formula itself.
std::string provenance_comment(const Gr1Spec& spec, const Conjunct& c, std::string& last) {
    const Provenance& p = c.provenance;
    std::string text;
    if (p.origin != Origin::User)
        text = std::string(origin_name(p.origin)) + (p.region.empty() ? "" : " (" + p.region + ")");
    if ((spec.format == InputFormat::Ltlmop || spec.format == InputFormat::Spectra) && !p.sentence.empty())
        text += (text.empty() ? "" : ": ") + p.pos.to_string() + ": " + one_line(p.sentence);
    if (text.empty() || text == last) return {};
    last = text;
    return "# " + text + "\n";
}

std::string structured_declaration(const Variable& v) {
    if (v.type == VarType::Boolean) return v.name + "\n";
    std::string out;
    if (v.lo < 0) out += "# note: slugs' compiler.py loops forever on a negative lower bound; gr1x reads it\n";
    return out + v.name + ":" + std::to_string(v.lo) + "..." + std::to_string(v.hi) + "\n";
}

// A name slugs reads back as one variable in prefix notation: no blank, prime or '@' (the
// bit marker), not an operator, a constant, a comment or a section header.
bool is_slugsin_name(std::string_view n) {
    return !n.empty() && n.find_first_of(" \t\r\n'@") == std::string_view::npos && n != "!" && n != "&" && n != "|" &&
           n != "^" && n != "$" && n != "?" && n != "0" && n != "1" && n.front() != '#' && n.front() != '[';
}

std::string slugsin_declaration(const Variable& v) {
    if (v.type == VarType::Boolean) return v.name + "\n";
    const uint32_t nb = domain_bits(v.lo, v.hi);
    if (nb == 0)
        return std::string(kNoBitsComment) + " " + v.name + ":" + std::to_string(v.lo) + "..." + std::to_string(v.hi) +
               "\n";
    std::string out;
    for (uint32_t k = 0; k < nb; ++k) out += bit_token(v, k, false) + "\n";
    return out;
}

// The compiler's range limits of one formula section: unprimed in INIT, primed in TRANS.
std::string range_limits(const std::vector<Variable>& variables, Part part) {
    const bool trans = part == Part::EnvTrans || part == Part::SysTrans;
    if (!trans && part != Part::EnvInit && part != Part::SysInit) return {};
    const Player player = is_env(part) ? Player::Env : Player::Sys;
    std::string out;
    for (uint32_t i = 0; i < variables.size(); ++i) {
        const Variable& v = variables[i];
        if (v.player != player || v.type == VarType::Boolean || fills_its_bits(v.lo, v.hi)) continue;
        out += "## Variable limits: " + std::to_string(v.lo) + "<=" + v.name + (trans ? "'" : "") +
               "<=" + std::to_string(v.hi) + "\n";
        out += encode_range_limit(VarRef{i, trans}, variables) + "\n";
    }
    return out;
}

std::string formula_sections(const Gr1Spec& spec, const std::vector<Variable>& variables,
                             const std::function<std::string(const Formula&)>& print, bool limits) {
    std::string out;
    std::string last;
    for (const Part part : kAllParts) {
        out += "\n" + std::string(section_header(section_of(part))) + "\n";
        for (const auto& c : spec.part(part)) out += provenance_comment(spec, c, last) + print(c.formula) + "\n";
        if (limits) out += range_limits(variables, part);
    }
    return out;
}

}  // namespace

std::string write_structuredslugs(const Gr1Spec& spec) {
    const ExportNames names = export_names(spec.variables, is_structured_name);
    const auto print = [&](const Formula& f) { return print_infix(f, names.variables); };
    return header(spec, "structuredslugs", names) + variable_sections(names.variables, structured_declaration) +
           formula_sections(spec, names.variables, print, false);
}

std::string write_slugsin(const Gr1Spec& spec) {
    const ExportNames names = export_names(spec.variables, is_slugsin_name);
    const auto print = [&](const Formula& f) { return encode_prefix(f, names.variables); };
    return header(spec, "slugsin", names) + variable_sections(names.variables, slugsin_declaration) +
           formula_sections(spec, names.variables, print, true);
}

}  // namespace gr1x::slugs
