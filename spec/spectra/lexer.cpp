#include "spec/spectra/lexer.h"

#include <array>

namespace gr1x::spectra {

namespace {

bool word_start(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }
bool digit(char c) { return c >= '0' && c <= '9'; }
bool word_char(char c) { return word_start(c) || digit(c); }

// Longest first where one symbol is a prefix of another.
constexpr std::array<std::string_view, 34> kSymbols{
    "<->", "|=>", "->", "!=", "<=", ">=", ":=", "..", "(", ")", "{", "}", "[", "]", ",", ";", ":",
    ".",   "=",   "<",  ">",  "!",  "&",  "|",  "+",  "-", "*", "/", "%", "?", "~", "@", "#", "$"};

std::string shown(char c) {
    const auto u = static_cast<unsigned char>(c);
    if (u >= 0x20 && u < 0x7F) return std::string(1, c);
    constexpr std::string_view hex = "0123456789abcdef";
    return std::string("\\x") + hex[u >> 4] + hex[u & 15];
}

class Lexer {
public:
    Lexer(std::string_view text, const std::string& filename) : text_(text), file_(filename) {}

    std::vector<Token> run() {
        while (skip_blanks_and_comments(), i_ < text_.size()) out_.push_back(next());
        Token end;
        end.line = line_;
        end.column = column();
        out_.push_back(std::move(end));
        return std::move(out_);
    }

private:
    [[nodiscard]] uint32_t column() const { return static_cast<uint32_t>(i_ - line_start_ + 1); }
    [[nodiscard]] SourcePos here() const { return SourcePos{file_, line_, column()}; }
    [[nodiscard]] bool at(std::string_view s) const { return text_.substr(i_, s.size()) == s; }

    void advance() {
        if (text_[i_] == '\n') {
            ++line_;
            line_start_ = i_ + 1;
        }
        ++i_;
    }

    void skip_blanks_and_comments() {
        while (i_ < text_.size()) {
            const char c = text_[i_];
            if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\f') {
                advance();
            } else if (at("//") || at("--")) {
                while (i_ < text_.size() && text_[i_] != '\n') advance();
            } else if (at("/*")) {
                const SourcePos start = here();
                advance(), advance();
                while (i_ < text_.size() && !at("*/")) advance();
                if (i_ >= text_.size()) throw SourceError(start, "this comment is not closed", "close it with */");
                advance(), advance();
            } else {
                return;
            }
        }
    }

    Token next() {
        Token t;
        t.line = line_;
        t.column = column();
        const char c = text_[i_];
        if (word_start(c) || (c == '^' && i_ + 1 < text_.size() && word_start(text_[i_ + 1]))) {
            if (c == '^') advance();
            const size_t b = i_;
            while (i_ < text_.size() && word_char(text_[i_])) advance();
            t.kind = TokenKind::Word;
            t.text = std::string(text_.substr(b, i_ - b));
        } else if (digit(c)) {
            const size_t b = i_;
            while (i_ < text_.size() && digit(text_[i_])) advance();
            t.kind = TokenKind::Number;
            t.text = std::string(text_.substr(b, i_ - b));
            if (t.text.size() > 10 || std::stoll(t.text) > INT32_MAX)
                throw SourceError(SourcePos{file_, t.line, t.column}, "the number " + t.text + " is too large",
                                  "numbers go up to 2147483647");
            t.number = std::stoll(t.text);
        } else if (c == '"') {
            advance();
            const size_t b = i_;
            while (i_ < text_.size() && text_[i_] != '"' && text_[i_] != '\n') advance();
            if (i_ >= text_.size() || text_[i_] != '"')
                throw SourceError(SourcePos{file_, t.line, t.column}, "this string is not closed",
                                  "close it with \" on the same line");
            t.kind = TokenKind::String;
            t.text = std::string(text_.substr(b, i_ - b));
            advance();
        } else {
            for (const std::string_view s : kSymbols) {
                if (!at(s)) continue;
                t.kind = TokenKind::Symbol;
                t.text = std::string(s);
                for (size_t k = 0; k < s.size(); ++k) advance();
                return t;
            }
            throw SourceError(here(), "unexpected character '" + shown(c) + "'");
        }
        return t;
    }

    std::string_view text_;
    const std::string& file_;
    size_t i_ = 0;
    size_t line_start_ = 0;
    uint32_t line_ = 1;
    std::vector<Token> out_;
};

}  // namespace

std::vector<Token> lex_spectra(std::string_view text, const std::string& filename) {
    return Lexer(text, filename).run();
}

}  // namespace gr1x::spectra
