// Small text helpers shared by the LTLMoP readers: trimming, case folding, splitting,
// numbers, and reading a whole file.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "spec/source_error.h"

namespace gr1x::ltlmop {

[[nodiscard]] std::string_view trim(std::string_view s);
[[nodiscard]] std::string lower(std::string_view s);
[[nodiscard]] bool iequals(std::string_view a, std::string_view b);
// Word characters of LTLMoP names: ASCII letters, digits and '_'.
[[nodiscard]] bool is_word_char(char c);
[[nodiscard]] bool is_word(std::string_view s);
// Splits on runs of whitespace (tabs or spaces); the pieces carry their 1-based column.
struct Field {
    std::string text;
    uint32_t column = 0;
};
[[nodiscard]] std::vector<Field> split_fields(std::string_view line, uint32_t first_column = 1);
// A finite decimal number (integer or real), or nothing.
[[nodiscard]] std::optional<double> parse_number(std::string_view s);
// The text shown for an offending word: printable ASCII as is, other bytes as \xNN,
// cut to `max` characters.
[[nodiscard]] std::string printable(std::string_view s, size_t max = 40);

}  // namespace gr1x::ltlmop
