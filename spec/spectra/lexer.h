// Tokens of the Spectra language (SpectraSynthesizer's Xtext grammar): words, numbers,
// strings and operator symbols, with comments (// and -- to the end of the line, /* */)
// skipped.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "spec/source_error.h"

namespace gr1x::spectra {

enum class TokenKind : uint8_t {
    Word,    // an identifier or a keyword (the parser tells them apart); a leading '^' is dropped
    Number,  // a non-negative decimal literal
    String,  // "..." without the quotes
    Symbol,  // an operator or punctuation: -> <-> |=> != <= >= := .. ( ) { } [ ] , ; : . = < > ! & | + - * / % ? ~
    End,     // after the last token
};

struct Token {
    TokenKind kind = TokenKind::End;
    std::string text;  // as written (Word without '^', String without quotes)
    uint32_t line = 0;
    uint32_t column = 0;
    int64_t number = 0;  // Number

    [[nodiscard]] bool is(std::string_view s) const { return kind != TokenKind::String && text == s; }
};

// All tokens of a file, ending with an End token. Throws SourceError at an unknown character,
// an unterminated string or comment, or a number above 2^31-1.
std::vector<Token> lex_spectra(std::string_view text, const std::string& filename);

}  // namespace gr1x::spectra
