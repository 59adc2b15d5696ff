#include "spec/ltlmop/text_util.h"

#include <cctype>
#include <charconv>
#include <cmath>

namespace gr1x::ltlmop {

namespace {

// std::isspace in the "C" locale (gr1x never sets another), without its call per character.
bool is_space(char c) { return c == ' ' || (c >= '\t' && c <= '\r'); }

}  // namespace

std::string_view trim(std::string_view s) {
    size_t begin = 0;
    size_t end = s.size();
    while (begin < end && is_space(s[begin])) ++begin;
    while (end > begin && is_space(s[end - 1])) --end;
    return s.substr(begin, end - begin);
}

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

bool iequals(std::string_view a, std::string_view b) {
    if (a.size() != b.size()) return false;
    for (size_t i = 0; i < a.size(); ++i)
        if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
            return false;
    return true;
}

bool is_word_char(char c) {
    const auto u = static_cast<unsigned char>(c);
    return u < 128 && (std::isalnum(u) != 0 || c == '_');
}

bool is_word(std::string_view s) {
    if (s.empty()) return false;
    for (char c : s)
        if (!is_word_char(c)) return false;
    return true;
}

std::vector<Field> split_fields(std::string_view line, uint32_t first_column) {
    std::vector<Field> out;
    size_t i = 0;
    while (i < line.size()) {
        while (i < line.size() && is_space(line[i])) ++i;
        const size_t start = i;
        while (i < line.size() && !is_space(line[i])) ++i;
        if (i > start)
            out.push_back({std::string(line.substr(start, i - start)), first_column + static_cast<uint32_t>(start)});
    }
    return out;
}

std::optional<double> parse_number(std::string_view s) {
    if (s.empty()) return std::nullopt;
    if (s.front() == '+') s.remove_prefix(1);
    double value = 0;
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (ec != std::errc() || end != s.data() + s.size() || !std::isfinite(value)) return std::nullopt;
    return value;
}

std::string printable(std::string_view s, size_t max) {
    std::string out;
    for (size_t i = 0; i < s.size() && i < max; ++i) {
        const auto u = static_cast<unsigned char>(s[i]);
        if (u >= 32 && u < 127) {
            out += s[i];
        } else {
            constexpr const char* kHex = "0123456789abcdef";
            out += "\\x";
            out += kHex[u >> 4];
            out += kHex[u & 15];
        }
    }
    if (s.size() > max) out += "...";
    return out;
}
}  // namespace gr1x::ltlmop
