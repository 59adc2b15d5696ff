#include "spec/slugs/structured_reader.h"

#include <unordered_map>

#include "spec/slugs/infix_parser.h"
#include "spec/slugs/prefix_names.h"
#include "spec/slugs/prefix_parser.h"
#include "spec/slugs/source_lines.h"
#include "spec/slugs/variable_syntax.h"
#include "spec/text_file.h"

namespace gr1x::slugs {

namespace {

void declare(Gr1Spec& spec, const SectionLine& sl, const std::string& filename) {
    const Player player = sl.section == Section::Input ? Player::Env : Player::Sys;
    Variable v = parse_declaration(sl.line, player, filename);
    if (const auto old = spec.find_variable(v.name))
        throw SourceError(v.declared_at, "variable '" + v.name + "' is declared twice",
                          "it is first declared at line " + std::to_string(spec.variables[*old].declared_at.line));
    // A negative lower bound is fine here (values are plain integers); slugs' compiler.py loops
    // forever on one, so say so.
    if (v.type == VarType::Integer && v.lo < 0)
        spec.warnings.push_back(
            v.declared_at.to_string() + ": warning: '" + v.name +
            "' has a negative lower bound; gr1x reads it, but slugs' compiler.py loops forever on it");
    spec.add_variable(std::move(v));
}

// One formula line: prefix notation when slugs' compiler would pass it through unchanged
// (it reads as prefix over known Boolean names, or it contains '$'), infix otherwise.
Formula formula_of(const SectionLine& sl, const std::string& filename, const InfixScope& scope, PrefixNames& names) {
    const SourcePos at{filename, sl.line.number, sl.line.column};
    const std::string_view text = sl.line.text;
    const auto is_boolean = [&](std::string_view t) { return names.is_boolean(t); };
    if (text.find('$') != std::string_view::npos || reads_as_prefix(text, is_boolean))
        return parse_prefix(text, at, [&](std::string_view t) { return names.resolve(t, sl.section); });
    return parse_infix(text, at, scope);
}

}  // namespace

Gr1Spec parse_structuredslugs(std::string_view text, const std::string& filename) {
    const std::vector<SectionLine> lines = split_sections(text, filename, HeaderStyle::Structured);
    Gr1Spec spec;
    spec.format = InputFormat::StructuredSlugs;
    spec.init = initial_semantics(text);
    spec.source = filename;
    for (const auto& sl : lines)
        if (is_variable_section(sl.section) && !sl.line.comment) declare(spec, sl, filename);

    std::unordered_map<std::string, uint32_t> by_name;
    for (uint32_t i = 0; i < spec.variables.size(); ++i) by_name.emplace(spec.variables[i].name, i);
    PrefixNames names(spec.variables);
    for (const auto& sl : lines) {
        if (is_variable_section(sl.section) || sl.line.comment) continue;
        const InfixScope scope{spec.variables, by_name, sl.section};
        Formula f = formula_of(sl, filename, scope, names);
        const Part part = part_of(sl.section);
        Provenance p{part, Origin::User, SourcePos{filename, sl.line.number, 1}, std::string(sl.line.text), 0, {}, {},
                     {}};
        spec.part(part).push_back(Conjunct{std::move(f), std::move(p)});
    }
    return spec;
}

Gr1Spec read_structuredslugs(const std::string& path) {
    return parse_structuredslugs(read_text_file(path, SourcePos{path, 0, 0}), path);
}

}  // namespace gr1x::slugs
