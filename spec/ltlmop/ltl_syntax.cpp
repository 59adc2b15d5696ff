#include "spec/ltlmop/ltl_syntax.h"

#include "spec/ltlmop/text_util.h"

namespace gr1x::ltlmop {

namespace {

enum class Lex : uint8_t {
    Name,
    True,
    False,
    Next,
    Not,
    And,
    Or,
    Xor,
    Implies,
    Iff,
    Always,
    Eventually,
    Open,
    Close,
    End
};

struct Lexeme {
    Lex kind = Lex::End;
    std::string text;
    uint32_t column = 0;
};

struct Symbol {
    std::string_view text;
    Lex kind;
};

// Longest first where one symbol starts another.
constexpr Symbol kSymbols[] = {
    {"<-->", Lex::Iff},      {"<->", Lex::Iff}, {"-->", Lex::Implies}, {"->", Lex::Implies}, {"[]", Lex::Always},
    {"<>", Lex::Eventually}, {"&&", Lex::And},  {"||", Lex::Or},       {"/\\", Lex::And},    {"\\/", Lex::Or},
    {"&", Lex::And},         {"|", Lex::Or},    {"*", Lex::And},       {"+", Lex::Or},       {"!", Lex::Not},
    {"~", Lex::Not},         {"^", Lex::Xor},   {"=", Lex::Iff},       {"(", Lex::Open},     {")", Lex::Close}};

bool name_char(char c) { return is_word_char(c) || c == '.'; }

const char* const kSyntax = "LTLMoP's LTL uses names, TRUE, FALSE, ! & | ^ -> <-> = next() [] <> and parentheses";

[[noreturn]] void bad_character(std::string_view text, size_t i, uint32_t column, const Sentence& s) {
    const char c = text[i];
    if (c == '\'') s.fail(column, "a prime (') is not LTLMoP's syntax", "write next(x) for the next value of x");
    if (c == '[' || c == ']')
        s.fail(column, "unexpected '" + std::string(1, c) + "'", "'[]' is always; parentheses group");
    s.fail(column, "unexpected character '" + printable(text.substr(i, 1)) + "'", kSyntax);
}

std::vector<Lexeme> lex_ltl(std::string_view text, uint32_t first_column, const Sentence& s) {
    std::vector<Lexeme> out;
    size_t i = 0;
    while (i < text.size()) {
        const auto column = static_cast<uint32_t>(first_column + i);
        if (text[i] == ' ' || text[i] == '\t' || text[i] == '\r' || text[i] == '\f' || text[i] == '\v') {
            ++i;
            continue;
        }
        if (name_char(text[i])) {
            const size_t start = i;
            while (i < text.size() && name_char(text[i])) ++i;
            const std::string word(text.substr(start, i - start));
            const Lex kind = word == "next"           ? Lex::Next
                             : iequals(word, "true")  ? Lex::True
                             : iequals(word, "false") ? Lex::False
                                                      : Lex::Name;
            out.push_back({kind, word, column});
            continue;
        }
        const Symbol* match = nullptr;
        for (const auto& sym : kSymbols)
            if (text.substr(i).starts_with(sym.text)) {
                match = &sym;
                break;
            }
        if (match == nullptr) bad_character(text, i, column, s);
        out.push_back({match->kind, std::string(match->text), column});
        i += match->text.size();
    }
    out.push_back({Lex::End, "", static_cast<uint32_t>(first_column + text.size())});
    return out;
}

constexpr int kMaxDepth = 64;

LtlOp binary_op(Lex k) {
    switch (k) {
        case Lex::And: return LtlOp::And;
        case Lex::Or: return LtlOp::Or;
        case Lex::Xor: return LtlOp::Xor;
        case Lex::Implies: return LtlOp::Implies;
        default: return LtlOp::Iff;
    }
}

LtlOp unary_op(Lex k) {
    switch (k) {
        case Lex::Not: return LtlOp::Not;
        case Lex::Next: return LtlOp::Next;
        case Lex::Always: return LtlOp::Always;
        default: return LtlOp::Eventually;
    }
}

bool is_until(const Lexeme& t) { return t.kind == Lex::Name && (t.text == "U" || t.text == "W"); }

// Recursive descent; each binary level collects its operands, so a chain of one operator
// is one node whose children are read from left to right.
class Parser {
public:
    Parser(std::vector<Lexeme> toks, const Sentence& s, std::vector<std::string>& warnings)
        : toks_(std::move(toks)), s_(s), warnings_(warnings) {}

    LtlNode run() {
        if (peek().kind == Lex::End) s_.fail(peek().column, "expected a formula");
        LtlNode f = level(0, 0);
        if (peek().kind != Lex::End) unexpected(peek());
        return f;
    }

private:
    // Levels from loosest to tightest.
    static constexpr Lex kLevels[] = {Lex::Iff, Lex::Implies, Lex::Xor, Lex::Or, Lex::And};

    [[nodiscard]] const Lexeme& peek() const { return toks_[pos_]; }

    LtlNode level(size_t k, int depth) {
        if (k == std::size(kLevels)) return unary(depth);
        LtlNode first = level(k + 1, depth);
        if (peek().kind != kLevels[k]) return first;
        LtlNode node;
        node.op = binary_op(kLevels[k]);
        node.text = peek().text;
        node.column = peek().column;
        node.start = first.start;
        node.children.push_back(std::move(first));
        while (peek().kind == kLevels[k]) {
            if (node.op == LtlOp::Implies && node.children.size() == 2) warn_chain(peek());
            ++pos_;
            node.children.push_back(level(k + 1, depth));
        }
        return node;
    }

    void warn_chain(const Lexeme& second) {
        warnings_.push_back(s_.pos(second.column).to_string() +
                            ": warning: 'a -> b -> c' is read as (a -> b) -> c, as LTLMoP's grammar reads it; "
                            "add parentheses if you mean a -> (b -> c)");
    }

    LtlNode unary(int depth) {
        const Lexeme& t = peek();
        if (t.kind != Lex::Not && t.kind != Lex::Next && t.kind != Lex::Always && t.kind != Lex::Eventually) {
            LtlNode p = primary(depth);
            if (is_until(peek()))
                s_.fail(peek().column, "'" + peek().text + "' (until) is not a GR(1) operator",
                        "GR(1) formulas are initial conditions, [] safeties and []<> goals");
            return p;
        }
        if (depth >= kMaxDepth) s_.fail(t.column, "the formula is nested too deeply");
        ++pos_;
        LtlNode node;
        node.op = unary_op(t.kind);
        node.text = t.text;
        node.column = node.start = t.column;
        node.children.push_back(unary(depth + 1));
        return node;
    }

    LtlNode primary(int depth) {
        const Lexeme& t = peek();
        switch (t.kind) {
            case Lex::Open: return group(depth);
            case Lex::True:
            case Lex::False: {
                ++pos_;
                LtlNode c;
                c.value = t.kind == Lex::True;
                c.text = t.text;
                c.column = c.start = t.column;
                return c;
            }
            case Lex::Name: return name();
            case Lex::End: s_.fail(t.column, "expected a formula at the end of the line");
            case Lex::Close: s_.fail(t.column, "unbalanced parenthesis: ')' has no matching '('");
            default: s_.fail(t.column, "expected a formula before '" + t.text + "'");
        }
    }

    LtlNode name() {
        LtlNode n;
        n.op = LtlOp::Name;
        n.text = peek().text;
        n.column = n.start = peek().column;
        ++pos_;
        // LTLMoP's old name of FOLLOW_SENSOR_CONSTRAINTS is two words.
        if (n.text == "ENVIRONMENT" && peek().kind == Lex::Name && peek().text == "TOPOLOGY") {
            n.text = "ENVIRONMENT TOPOLOGY";
            ++pos_;
        }
        return n;
    }

    LtlNode group(int depth) {
        const Lexeme& open = peek();
        if (depth >= kMaxDepth) s_.fail(open.column, "parentheses are nested too deeply");
        ++pos_;
        LtlNode f = level(0, depth + 1);
        if (peek().kind != Lex::Close) {
            if (peek().kind == Lex::End) s_.fail(open.column, "unbalanced parenthesis: '(' is never closed");
            unexpected(peek());
        }
        ++pos_;
        f.start = open.column;
        return f;
    }

    [[noreturn]] void unexpected(const Lexeme& t) const {
        if (t.kind == Lex::Close) s_.fail(t.column, "unbalanced parenthesis: ')' has no matching '('");
        if (const Lexeme& before = toks_[pos_ - 1];
            before.kind == Lex::Name && (before.text == "X" || before.text == "G" || before.text == "F"))
            s_.fail(before.column, "'" + before.text + "' is not an operator of LTLMoP's LTL",
                    "write next(...) for X, [] for G and <> for F");
        if (t.kind == Lex::Name || t.kind == Lex::True || t.kind == Lex::False || t.kind == Lex::Open ||
            t.kind == Lex::Next || t.kind == Lex::Not || t.kind == Lex::Always || t.kind == Lex::Eventually)
            s_.fail(t.column, "expected an operator before '" + t.text + "'",
                    "two formulas must be joined by an operator such as & or |; a line is one formula");
        s_.fail(t.column, "unexpected '" + t.text + "'");
    }

    std::vector<Lexeme> toks_;
    const Sentence& s_;
    std::vector<std::string>& warnings_;
    size_t pos_ = 0;
};

}  // namespace

LtlNode parse_ltl_line(std::string_view text, uint32_t first_column, const Sentence& s,
                       std::vector<std::string>& warnings) {
    return Parser(lex_ltl(text, first_column, s), s, warnings).run();
}

}  // namespace gr1x::ltlmop
