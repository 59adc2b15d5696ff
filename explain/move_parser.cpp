#include "explain/move_parser.h"

#include <algorithm>
#include <cctype>

#include "spec/source_error.h"
#include "spec/text_file.h"

namespace gr1x {

namespace {

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::optional<int32_t> parse_value(const Variable& var, const std::string& text) {
    if (var.type == VarType::Boolean) {
        const std::string t = lower(text);
        if (t == "1" || t == "true" || t == "on" || t == "yes") return 1;
        if (t == "0" || t == "false" || t == "off" || t == "no") return 0;
        return std::nullopt;
    }
    if (var.type == VarType::Enum)
        if (auto v = var.value_of(text)) return v;
    try {
        size_t used = 0;
        const int v = std::stoi(text, &used);
        if (used == text.size() && var.contains(v)) return v;
    } catch (const std::exception&) {
    }
    return std::nullopt;
}

void assign(uint32_t var, int32_t value, Assignment& out, std::vector<std::string>& problems) {
    for (const auto& [v, x] : out)
        if (v == var && x != value) return problems.push_back("two values for the same variable");
    out.emplace_back(var, value);
}

}  // namespace

std::vector<std::string> move_tokens(std::string_view raw) {
    std::string text;
    for (const char c : raw) {
        const bool blank = std::isspace(static_cast<unsigned char>(c)) != 0;
        if (blank && !text.empty() && text.back() == '=') continue;
        if (c == '=')
            while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())) != 0) text.pop_back();
        text += c;
    }
    std::vector<std::string> out;
    std::string cur;
    for (const char c : text) {
        if (std::isspace(static_cast<unsigned char>(c)) != 0 || c == ',') {
            if (!cur.empty()) out.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) out.push_back(cur);
    return out;
}

bool agrees(const Valuation& v, const Assignment& a) {
    return std::all_of(a.begin(), a.end(), [&](const auto& p) { return v[p.first] == p.second; });
}

MoveParser::MoveParser(const Gr1Spec& spec, Player player)
    : spec_(spec), player_(player), loc_(spec.location_variable()) {}

Assignment MoveParser::parse(std::string_view text, std::vector<std::string>& problems) const {
    Assignment out;
    const std::vector<std::string> toks = move_tokens(text);
    for (size_t k = 0; k < toks.size(); ++k) {
        std::string t = toks[k];
        bool negated = false;
        if (lower(t) == "not" && k + 1 < toks.size()) t = toks[++k], negated = true;
        if (t.size() > 1 && t[0] == '!') t = t.substr(1), negated = true;
        token(t, negated, out, problems);
    }
    return out;
}

void MoveParser::token(const std::string& t, bool negated, Assignment& out, std::vector<std::string>& problems) const {
    const size_t eq = t.find('=');
    const std::string name = t.substr(0, eq);
    const std::optional<uint32_t> var = spec_.find_variable(name);
    if (!var && eq == std::string::npos && loc_) {
        if (auto r = spec_.variables[*loc_].value_of(name)) return assign(*loc_, *r, out, problems);
        if (auto parts = pieces_of_region(name)) return problems.push_back(*parts);
    }
    if (!var) return problems.push_back(unknown(name));
    const Variable& v = spec_.variables[*var];
    if (v.player != player_)
        return problems.push_back("'" + name + "' belongs to the " +
                                  (v.player == Player::Env ? "environment" : "robot") + ", not to you");
    if (eq == std::string::npos) {
        if (v.type != VarType::Boolean)
            return problems.push_back("say which value of '" + name + "', e.g. " + name + "=" + v.value_name(v.lo));
        return assign(*var, negated ? 0 : 1, out, problems);
    }
    const std::optional<int32_t> value = parse_value(v, t.substr(eq + 1));
    if (!value || negated) return problems.push_back("'" + t.substr(eq + 1) + "' is not a value of '" + name + "'");
    assign(*var, *value, out, problems);
}

// For a region of a decomposed map that has several pieces: which to name instead.
std::optional<std::string> MoveParser::pieces_of_region(const std::string& name) const {
    if (!spec_.workspace) return std::nullopt;
    const int32_t r = spec_.workspace->find_region(name);
    if (r < 0) return std::nullopt;
    std::vector<std::string> labels;
    for (const uint32_t p : spec_.workspace->regions[static_cast<size_t>(r)].pieces)
        labels.push_back(spec_.workspace->pieces[p].label);
    return "'" + name + "' is made of " + std::to_string(labels.size()) +
           " pieces of the map; say which: " + join(labels, ", ");
}

std::string MoveParser::unknown(const std::string& name) const {
    std::vector<std::string> known;
    for (const Variable& v : spec_.variables)
        if (v.player == player_) known.push_back(v.name);
    if (loc_ && player_ == Player::Sys)
        known.insert(known.end(), spec_.variables[*loc_].labels.begin(), spec_.variables[*loc_].labels.end());
    const std::string near = nearest_name(name, known);
    return "unknown name '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)");
}

}  // namespace gr1x
