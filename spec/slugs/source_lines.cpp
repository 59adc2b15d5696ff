#include "spec/slugs/source_lines.h"

#include <array>

namespace gr1x::slugs {

namespace {

constexpr std::array<std::pair<Section, std::string_view>, 8> kHeaders{{
    {Section::Input, "[INPUT]"},
    {Section::Output, "[OUTPUT]"},
    {Section::EnvInit, "[ENV_INIT]"},
    {Section::SysInit, "[SYS_INIT]"},
    {Section::EnvTrans, "[ENV_TRANS]"},
    {Section::SysTrans, "[SYS_TRANS]"},
    {Section::EnvLiveness, "[ENV_LIVENESS]"},
    {Section::SysLiveness, "[SYS_LIVENESS]"},
}};

constexpr std::string_view kKnownHeaders =
    "[INPUT] [OUTPUT] [ENV_INIT] [SYS_INIT] [ENV_TRANS] [SYS_TRANS] [ENV_LIVENESS] [SYS_LIVENESS]";

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r'; }

bool is_control(unsigned char c) { return (c < 0x20 && c != '\t' && c != '\r') || c == 0x7F; }

std::string hex_byte(unsigned char c) {
    constexpr std::string_view digits = "0123456789abcdef";
    return std::string("0x") + digits[c >> 4] + digits[c & 15];
}

void check_printable(std::string_view raw, const SourcePos& at) {
    for (size_t i = 0; i < raw.size(); ++i) {
        const auto c = static_cast<unsigned char>(raw[i]);
        if (!is_control(c)) continue;
        throw SourceError(SourcePos{at.file, at.line, static_cast<uint32_t>(i + 1)},
                          "unexpected control character " + hex_byte(c) + " (is this a binary file?)",
                          "slugs specifications are plain text files");
    }
}

SourceLine make_line(std::string_view raw, uint32_t number) {
    size_t begin = 0;
    while (begin < raw.size() && is_blank(raw[begin])) ++begin;
    size_t end = raw.size();
    while (end > begin && is_blank(raw[end - 1])) --end;
    SourceLine line;
    line.number = number;
    line.column = static_cast<uint32_t>(begin + 1);
    line.text = raw.substr(begin, end - begin);
    line.comment = !line.text.empty() && line.text.front() == '#';
    return line;
}

std::optional<Section> known_header(std::string_view text) {
    for (const auto& [section, name] : kHeaders)
        if (name == text) return section;
    return std::nullopt;
}

bool looks_like_structured_header(std::string_view text) {
    if (text.size() < 3 || text.front() != '[' || text.back() != ']') return false;
    for (const char c : text.substr(1, text.size() - 2))
        if (!((c >= 'A' && c <= 'Z') || c == '_')) return false;
    return true;
}

[[noreturn]] void unknown_header(std::string_view text, const SourcePos& at, HeaderStyle style) {
    const bool plugin =
        text == "[OBSERVABLE_INPUT]" || text == "[UNOBSERVABLE_INPUT]" || text == "[CONTROLLABLE_INPUT]";
    if (style == HeaderStyle::Structured && plugin)
        throw SourceError(
            at, "section " + std::string(text) + " is read only by some slugs plug-ins; gr1x does not support it",
            "declare the variable in [INPUT] or [OUTPUT]");
    throw SourceError(at, "Sorry. Didn't recognize category " + std::string(text),
                      "the sections are " + std::string(kKnownHeaders));
}

// The section a header line opens, or nullopt when the line is not a header.
std::optional<Section> header_of(const SourceLine& line, const std::string& filename, HeaderStyle style) {
    const std::string_view text = line.text;
    if (text.empty() || text.front() != '[') return std::nullopt;
    if (style == HeaderStyle::Structured && !looks_like_structured_header(text)) return std::nullopt;
    if (auto s = known_header(text)) return s;
    unknown_header(text, SourcePos{filename, line.number, line.column}, style);
}

}  // namespace

std::vector<SectionLine> split_sections(std::string_view text, const std::string& filename, HeaderStyle style) {
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 byte order mark
    std::vector<SectionLine> out;
    std::optional<Section> current;
    uint32_t number = 0;
    size_t start = 0;
    while (start <= text.size()) {
        const size_t nl = text.find('\n', start);
        const size_t stop = nl == std::string_view::npos ? text.size() : nl;
        const std::string_view raw = text.substr(start, stop - start);
        ++number;
        start = stop + 1;
        check_printable(raw, SourcePos{filename, number, 0});
        const SourceLine line = make_line(raw, number);
        if (line.text.empty()) continue;
        if (line.comment) {
            if (current) out.push_back(SectionLine{*current, line});
            continue;
        }
        if (auto s = header_of(line, filename, style)) {
            current = s;
            continue;
        }
        if (!current)
            throw SourceError(SourcePos{filename, line.number, line.column}, "this line is not inside any section",
                              "put a section header such as [INPUT], [OUTPUT] or [SYS_TRANS] before it");
        out.push_back(SectionLine{*current, line});
    }
    if (!current)
        throw SourceError(SourcePos{filename, 1, 0}, "the file has no sections: it is empty or only has comments",
                          "a slugs specification has the sections " + std::string(kKnownHeaders));
    return out;
}

std::string_view section_header(Section s) { return kHeaders[static_cast<size_t>(s)].second; }

bool is_variable_section(Section s) { return s == Section::Input || s == Section::Output; }

Part part_of(Section s) {
    switch (s) {
        case Section::EnvInit: return Part::EnvInit;
        case Section::SysInit: return Part::SysInit;
        case Section::EnvTrans: return Part::EnvTrans;
        case Section::SysTrans: return Part::SysTrans;
        case Section::EnvLiveness: return Part::EnvGoals;
        default: return Part::SysGoals;
    }
}

Section section_of(Part p) {
    switch (p) {
        case Part::EnvInit: return Section::EnvInit;
        case Part::SysInit: return Section::SysInit;
        case Part::EnvTrans: return Section::EnvTrans;
        case Part::SysTrans: return Section::SysTrans;
        case Part::EnvGoals: return Section::EnvLiveness;
        case Part::SysGoals: return Section::SysLiveness;
    }
    return Section::SysTrans;
}

bool is_env_section(Section s) {
    return s == Section::Input || s == Section::EnvInit || s == Section::EnvTrans || s == Section::EnvLiveness;
}

std::optional<std::string> disallowed_variable(Section s, const Variable& v, bool next) {
    const std::string name = "'" + v.name + (next ? "''" : "'");
    const std::string head = "The variable " + name + " is not allowed for this type of expression: ";
    const bool init = s == Section::EnvInit || s == Section::SysInit;
    if (init && next) return head + "an initial condition speaks about the first state only (no primes, no X)";
    if (s == Section::EnvInit && v.player == Player::Sys) return head + "[ENV_INIT] may mention only [INPUT] variables";
    if (s == Section::EnvTrans && next && v.player == Player::Sys)
        return head + "in [ENV_TRANS] the environment moves first and cannot see the system's next outputs";
    return std::nullopt;
}

InitSemantics initial_semantics(std::string_view text) {
    return text.starts_with(kRoboticsSemanticsMarker) ? InitSemantics::All : InitSemantics::EnvAllSysExists;
}

}  // namespace gr1x::slugs
