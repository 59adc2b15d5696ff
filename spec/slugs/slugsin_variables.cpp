#include "spec/slugs/slugsin_variables.h"

#include <map>
#include <set>

#include "spec/slugs/integer_bits.h"
#include "spec/slugs/variable_syntax.h"

namespace gr1x::slugs {

namespace {

struct Declared {
    std::string name;
    Player player = Player::Env;
    SourcePos at;
};

struct Group {
    BitName bit0;
    Player player = Player::Env;
    SourcePos at;
    uint32_t bits = 0;
    std::set<uint32_t> seen;
};

void check_token(const std::string& name, const SourcePos& at) {
    if (name.find_first_of(" \t") != std::string::npos)
        throw SourceError(at, "one variable name per line: '" + name + "' has blanks in it");
    const bool op = name == "!" || name == "&" || name == "|" || name == "^" || name == "$" || name == "?" ||
                    name == "0" || name == "1";
    if (op) throw SourceError(at, "'" + name + "' is an operator of prefix notation and cannot be a variable name");
    if (name.back() == '\'') throw SourceError(at, "'" + name + "': a variable name cannot end with a prime");
}

std::map<std::string, Group> find_groups(const std::vector<Declared>& names) {
    std::map<std::string, Group> groups;
    for (const auto& d : names) {
        const auto bit = parse_bit_name(d.name);
        if (!bit || bit->index != 0) continue;
        if (int64_t{bit->hi} - bit->lo + 1 > kMaxBitDecodedDomain)
            throw SourceError(d.at, "the integer '" + bit->base + "' has more than " +
                                        std::to_string(kMaxBitDecodedDomain) +
                                        " values; gr1x reads larger ones only from structuredslugs");
        Group g{*bit, d.player, d.at, domain_bits(bit->lo, bit->hi), {}};
        if (!groups.emplace(bit->base, std::move(g)).second)
            throw SourceError(d.at, "the integer '" + bit->base + "' has a second bit 0 ('" + d.name + "')");
    }
    return groups;
}

// True when `d` is a bit k >= 1 of a group (checked and recorded there).
bool claim_bit(const Declared& d, std::map<std::string, Group>& groups) {
    const auto bit = parse_bit_name(d.name);
    if (!bit || bit->index == 0) return false;
    const auto it = groups.find(bit->base);
    if (it == groups.end()) return false;
    Group& g = it->second;
    const std::string range = std::to_string(g.bit0.lo) + "..." + std::to_string(g.bit0.hi);
    if (bit->index >= g.bits)
        throw SourceError(d.at, "'" + d.name + "' is beyond the " + std::to_string(g.bits) + " bit(s) of '" +
                                    g.bit0.base + "' (" + range + ")");
    if (d.player != g.player)
        throw SourceError(d.at, "'" + d.name + "' is in another section than bit 0 of '" + g.bit0.base + "'");
    if (!g.seen.insert(bit->index).second) throw SourceError(d.at, "variable '" + d.name + "' is declared twice");
    return true;
}

void check_complete(const std::map<std::string, Group>& groups) {
    for (const auto& [base, g] : groups)
        for (uint32_t k = 1; k < g.bits; ++k)
            if (!g.seen.contains(k))
                throw SourceError(g.at, "the integer '" + base + "' (" + std::to_string(g.bit0.lo) + "..." +
                                            std::to_string(g.bit0.hi) + ") needs " + std::to_string(g.bits) +
                                            " bits, but '" + base + "@" + std::to_string(k) + "' is not declared");
}

void add(std::vector<Variable>& vars, Variable v) {
    for (const auto& old : vars)
        if (old.name == v.name)
            throw SourceError(v.declared_at, "variable '" + v.name + "' is declared twice",
                              "it is first declared at line " + std::to_string(old.declared_at.line));
    vars.push_back(std::move(v));
}

// `## Integer without bits: name:lo...lo` in a variable section, or nullopt for other comments.
std::optional<Variable> no_bits_variable(const SectionLine& sl, Player player, const std::string& filename) {
    const std::string_view text = sl.line.text;
    if (!text.starts_with(kNoBitsComment)) return std::nullopt;
    SourceLine rest = sl.line;
    rest.text = text.substr(kNoBitsComment.size());
    while (!rest.text.empty() && rest.text.front() == ' ') rest.text.remove_prefix(1);
    rest.column += static_cast<uint32_t>(text.size() - rest.text.size());
    Variable v = parse_declaration(rest, player, filename);
    if (v.type != VarType::Integer || v.lo != v.hi)
        throw SourceError(v.declared_at,
                          "'" + std::string(kNoBitsComment) + "' declares integers with a single value only");
    return v;
}

}  // namespace

std::vector<Variable> read_slugsin_variables(const std::vector<SectionLine>& lines, const std::string& filename) {
    std::vector<Declared> names;
    for (const auto& sl : lines) {
        if (!is_variable_section(sl.section) || sl.line.comment) continue;
        const Player player = sl.section == Section::Input ? Player::Env : Player::Sys;
        names.push_back(
            Declared{std::string(sl.line.text), player, SourcePos{filename, sl.line.number, sl.line.column}});
        check_token(names.back().name, names.back().at);
    }
    auto groups = find_groups(names);
    std::vector<Variable> vars;
    size_t next_name = 0;
    for (const auto& sl : lines) {
        if (!is_variable_section(sl.section)) continue;
        const Player player = sl.section == Section::Input ? Player::Env : Player::Sys;
        if (sl.line.comment) {
            if (auto v = no_bits_variable(sl, player, filename)) add(vars, std::move(*v));
            continue;
        }
        const Declared& d = names[next_name++];
        if (claim_bit(d, groups)) continue;
        const auto bit = parse_bit_name(d.name);
        Variable v = bit && bit->index == 0 && groups.contains(bit->base)
                         ? Variable::integer(bit->base, player, bit->lo, bit->hi)
                         : Variable::boolean(d.name, player);
        v.declared_at = d.at;
        add(vars, std::move(v));
    }
    check_complete(groups);
    return vars;
}

}  // namespace gr1x::slugs
