#include "spec/ltlmop/spec_file.h"

#include <filesystem>
#include <map>
#include <string_view>
#include <utility>

#include "spec/ltlmop/text_util.h"
#include "spec/text_file.h"

namespace gr1x::ltlmop {

namespace {

SourcePos at(const SectionFile& file, const DataLine& d, uint32_t column = 1) {
    return SourcePos{file.path, d.line, d.indent + column};
}

bool is_reserved(std::string_view name) {
    static constexpr std::string_view kWords[] = {"and", "or", "not", "implies", "iff", "true", "false"};
    for (const auto w : kWords)
        if (iequals(name, w)) return true;
    return false;
}

void check_name(const SectionFile& file, const DataLine& d, const std::string& name, std::string_view what) {
    if (!is_word(name))
        throw SourceError(at(file, d), std::string(what) + " name '" + printable(name) +
                                           "' is not a word (letters, digits and '_' only)");
    if (is_reserved(name))
        throw SourceError(at(file, d), "'" + name + "' cannot be a " + std::string(what) + " name",
                          "and, or, not, implies, iff, true and false are words of the structured-English grammar");
    if (name == "region")
        throw SourceError(at(file, d), "the name 'region' is reserved",
                          "gr1x calls the robot's location variable 'region'; rename this " + std::string(what));
}

// `name, 0` or `name, 1`.
Proposition flagged(const SectionFile& file, const DataLine& d, std::string_view what) {
    const size_t comma = d.text.find(',');
    if (comma == std::string::npos || d.text.find(',', comma + 1) != std::string::npos)
        throw SourceError(at(file, d), "expected '<name>, 0' or '<name>, 1', found '" + printable(d.text) + "'",
                          "1 enables the " + std::string(what) + ", 0 disables it");
    const std::string name(trim(std::string_view(d.text).substr(0, comma)));
    const std::string flag(trim(std::string_view(d.text).substr(comma + 1)));
    if (flag != "0" && flag != "1")
        throw SourceError(at(file, d, static_cast<uint32_t>(comma + 2)),
                          "the flag of " + std::string(what) + " '" + printable(name) + "' must be 0 or 1, not '" +
                              printable(flag) + "'");
    check_name(file, d, name, what);
    return Proposition{name, flag == "1", at(file, d)};
}

std::vector<Proposition> propositions(const SectionFile& file, const Header* h, std::string_view what, bool flags) {
    std::vector<Proposition> out;
    if (h == nullptr) return out;
    for (const auto& d : h->data) {
        if (flags) {
            out.push_back(flagged(file, d, what));
        } else {
            check_name(file, d, d.text, what);
            out.push_back(Proposition{d.text, true, at(file, d)});
        }
    }
    return out;
}

bool truthy(std::string_view value) {
    const std::string v = lower(trim(value));
    return v == "true" || v == "t" || v == "1";
}

void set_option(CompileOptions& o, const std::string& key, std::string_view value, const SourcePos& pos) {
    if (key == "convexify") o.convexify = truthy(value);
    if (key == "fastslow") o.fastslow = truthy(value);
    if (key == "symbolic") o.symbolic = truthy(value);
    if (key == "decompose") o.decompose = truthy(value);
    if (key == "use_region_bit_encoding") o.use_region_bit_encoding = truthy(value);
    if (key == "synthesizer") o.synthesizer = lower(trim(value));
    if (key == "parser") {
        o.parser = lower(trim(value));
        o.parser_pos = pos;
    }
}

CompileOptions compile_options(const SectionFile& file, const Header* h) {
    CompileOptions o;
    if (h == nullptr) return o;
    for (const auto& d : h->data) {
        const size_t colon = d.text.find(':');
        if (colon == std::string::npos) continue;
        const std::string key = lower(trim(std::string_view(d.text).substr(0, colon)));
        set_option(o, key, std::string_view(d.text).substr(colon + 1), at(file, d));
    }
    return o;
}

MappingEntry mapping_entry(const SectionFile& file, const DataLine& d) {
    const size_t eq = d.text.find('=');
    if (eq == std::string::npos)
        throw SourceError(at(file, d),
                          "expected '<region> = <pieces>' in RegionMapping, found '" + printable(d.text) + "'");
    MappingEntry e{std::string(trim(std::string_view(d.text).substr(0, eq))), {}, at(file, d)};
    std::string_view rest = std::string_view(d.text).substr(eq + 1);
    while (!rest.empty()) {
        const size_t comma = rest.find(',');
        const std::string_view item = trim(rest.substr(0, comma));
        if (!item.empty()) e.pieces.emplace_back(item);
        rest = comma == std::string_view::npos ? std::string_view() : rest.substr(comma + 1);
    }
    return e;
}

std::vector<SpecLine> spec_lines(const Header& h) {
    std::vector<SpecLine> out;
    for (const auto& d : h.data) out.push_back(SpecLine{d.text, d.line - h.line, d.line, d.indent});
    return out;
}

const Section& required_section(const SectionFile& file, std::string_view title) {
    const Section* s = file.find(title);
    if (s == nullptr)
        throw SourceError(SourcePos{file.path, 0, 0},
                          "this is not an LTLMoP specification: it has no '" + std::string(title) + "' section",
                          "a .spec file has a '======== SETTINGS ========' and a "
                          "'======== SPECIFICATION ========' section");
    return *s;
}

// Reports the later of two declarations of one name, with the positions of both.
void check_unique(const SpecFile& spec) {
    struct Declared {
        const Proposition* prop;
        std::string_view kind;
    };
    std::map<std::string, Declared> seen;
    const std::pair<const std::vector<Proposition>*, std::string_view> lists[] = {
        {&spec.sensors, "a sensor"}, {&spec.actions, "an action"}, {&spec.customs, "a custom proposition"}};
    for (const auto& [list, kind] : lists)
        for (const auto& p : *list) {
            const auto [it, fresh] = seen.emplace(p.name, Declared{&p, kind});
            if (fresh) continue;
            Declared first = it->second;
            Declared second{&p, kind};
            if (first.prop->pos.line > second.prop->pos.line) std::swap(first, second);
            throw SourceError(second.prop->pos,
                              "proposition '" + p.name + "' is declared twice: as " + std::string(first.kind) + " at " +
                                  first.prop->pos.to_string() + " and as " + std::string(second.kind) + " at " +
                                  second.prop->pos.to_string(),
                              "a name can stand for one proposition only; remove or rename one of them");
        }
}

void warn_on_extra_headers(const Section& s, SpecFile& spec) {
    bool after_spec = false;
    for (const auto& h : s.headers) {
        if (after_spec && h.name != "RegionMapping")
            spec.warnings.push_back(SourcePos{spec.path, h.line, 1}.to_string() + ": warning: the line '" + h.name +
                                    ":' looks like a header, so it ends the Spec block");
        if (h.name == "Spec") after_spec = true;
    }
}

void read_region_file(const SectionFile& file, SpecFile& spec) {
    const Header* h = file.find_header("RegionFile");
    if (h == nullptr || h->data.empty())
        throw SourceError(SourcePos{file.path, h == nullptr ? 0 : h->line, 0}, "the spec names no region file",
                          "add 'RegionFile:' to SETTINGS, followed by the path of the .regions file");
    spec.region_file = h->data.front().text;
    spec.region_file_pos = at(file, h->data.front());
}

}  // namespace

SpecFile parse_spec_file(std::string_view text, const std::string& path) {
    if (trim(text).empty()) throw SourceError(SourcePos{path, 0, 0}, "the file is empty");
    const SectionFile file = parse_section_file(text, path);
    const Section& settings = required_section(file, "SETTINGS");
    const Section& specification = required_section(file, "SPECIFICATION");
    SpecFile spec;
    spec.path = path;
    spec.sensors = propositions(file, settings.find("Sensors"), "sensor", true);
    spec.actions = propositions(file, settings.find("Actions"), "action", true);
    spec.customs = propositions(file, settings.find("Customs"), "custom proposition", false);
    check_unique(spec);
    read_region_file(file, spec);
    spec.options = compile_options(file, settings.find("CompileOptions"));
    if (const Header* m = specification.find("RegionMapping")) {
        spec.has_region_mapping = true;
        for (const auto& d : m->data) spec.region_mapping.push_back(mapping_entry(file, d));
    }
    const Header* s = specification.find("Spec");
    if (s == nullptr)
        throw SourceError(SourcePos{path, specification.line, 1}, "the SPECIFICATION section has no 'Spec:' block",
                          "the sentences of the specification follow a line 'Spec:' inside this section");
    spec.spec = spec_lines(*s);
    warn_on_extra_headers(specification, spec);
    return spec;
}

std::string region_file_path(const SpecFile& spec) {
    std::string relative = spec.region_file;
    for (char& c : relative)
        if (c == '\\') c = '/';
    const std::filesystem::path p(relative);
    if (p.is_absolute()) return p.string();
    return (std::filesystem::path(spec.path).parent_path() / p).lexically_normal().string();
}

std::string moved_spec_text(std::string_view text, const std::string& path, const std::string& new_path) {
    const SectionFile file = parse_section_file(text, path);
    SpecFile spec;
    spec.path = path;
    read_region_file(file, spec);
    namespace fs = std::filesystem;
    const fs::path target = fs::absolute(region_file_path(spec)).lexically_normal();
    const fs::path folder = fs::absolute(new_path).parent_path();
    const std::string relative = target.lexically_relative(folder).generic_string();
    const uint32_t line = spec.region_file_pos.line;
    std::string out;
    uint32_t number = 0;
    for (const std::string_view l : split_lines(text)) out += (++number == line ? relative : std::string(l)) + "\n";
    return out;
}

}  // namespace gr1x::ltlmop
