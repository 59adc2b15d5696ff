#include "spec/ltlmop/locatives.h"

#include <algorithm>

#include "spec/ltlmop/text_util.h"

namespace gr1x::ltlmop {

namespace {

constexpr uint32_t kNearDistance = 50;  // LTLMoP's distance of "near"

// The words of a line: runs of word characters.
std::vector<std::string> words_of(std::string_view line) {
    std::vector<std::string> out;
    std::string cur;
    for (const char c : line) {
        if (is_word_char(c)) {
            cur += c;
        } else if (!cur.empty()) {
            out.push_back(cur);
            cur.clear();
        }
    }
    if (!cur.empty()) out.push_back(cur);
    return out;
}

std::optional<uint32_t> distance_of(std::string_view w) {
    if (w.empty() || w.size() > 9 || !std::all_of(w.begin(), w.end(), [](char c) { return c >= '0' && c <= '9'; }))
        return std::nullopt;
    return static_cast<uint32_t>(std::stoul(std::string(w)));
}

// The locative starting at word i, if any: its area and how many words it takes.
std::optional<std::pair<Locative, size_t>> locative_at(const std::vector<std::string>& w, size_t i) {
    const auto word = [&w](size_t k) -> std::string_view { return k < w.size() ? w[k] : std::string_view(); };
    if (iequals(word(i), "near") && !word(i + 1).empty())
        return std::pair(Locative{Locative::Kind::Near, w[i + 1], "", kNearDistance}, size_t{2});
    if (iequals(word(i), "within") && (iequals(word(i + 2), "of") || iequals(word(i + 2), "from")) &&
        !word(i + 3).empty())
        if (const auto d = distance_of(word(i + 1)))
            return std::pair(Locative{Locative::Kind::Near, w[i + 3], "", *d}, size_t{4});
    if (iequals(word(i), "between") && iequals(word(i + 2), "and") && !word(i + 1).empty() && !word(i + 3).empty())
        return std::pair(Locative{Locative::Kind::Between, w[i + 1], w[i + 3], 0}, size_t{4});
    return std::nullopt;
}

bool same_area(const Locative& x, const Locative& y) {
    if (x.kind != y.kind) return false;
    if (x.kind == Locative::Kind::Near) return x.a == y.a && x.distance == y.distance;
    return (x.a == y.a && x.b == y.b) || (x.a == y.b && x.b == y.a);
}

std::vector<std::string> token_words(Tokens toks, size_t from, size_t n) {
    std::vector<std::string> out;
    for (size_t k = from; k < toks.size() && k < from + n; ++k)
        out.push_back(toks[k].kind == Tok::Word ? toks[k].text : "");
    return out;
}

}  // namespace

std::string Locative::key() const {
    if (kind == Kind::Near) return "near$" + a + "$" + std::to_string(distance);
    return "between$" + a + "$and$" + b + "$";
}

std::string Locative::phrase() const {
    if (kind == Kind::Between) return "between " + a + " and " + b;
    if (distance == kNearDistance) return "near " + a;
    return "within " + std::to_string(distance) + " of " + a;
}

std::vector<std::string> Locative::phrases() const {
    if (kind == Kind::Between) return {phrase(), "between " + b + " and " + a};
    if (distance == kNearDistance) return {phrase(), "within 50 of " + a};
    return {phrase()};
}

std::vector<Locative> find_locatives(const std::vector<SpecLine>& lines, const std::vector<std::string>& regions) {
    const auto known = [&regions](const std::string& n) {
        return std::find(regions.begin(), regions.end(), n) != regions.end();
    };
    std::vector<Locative> out;
    for (const SpecLine& line : lines) {
        if (trim(line.text).starts_with('#')) continue;
        const std::vector<std::string> w = words_of(line.text);
        for (size_t i = 0; i < w.size(); ++i) {
            const auto found = locative_at(w, i);
            if (!found) continue;
            const Locative& l = found->first;
            if (!known(l.a) || (l.kind == Locative::Kind::Between && !known(l.b))) continue;
            if (std::none_of(out.begin(), out.end(), [&l](const Locative& o) { return same_area(o, l); }))
                out.push_back(l);
        }
    }
    return out;
}

std::vector<Token> merge_locatives(std::vector<Token> toks, const Vocabulary& vocab, const Sentence& s) {
    std::vector<Token> out;
    for (size_t i = 0; i < toks.size(); ++i) {
        const std::vector<std::string> w = token_words(toks, i, 4);
        const auto found = toks[i].kind == Tok::Word ? locative_at(w, 0) : std::nullopt;
        if (!found) {
            out.push_back(std::move(toks[i]));
            continue;
        }
        const Locative& l = found->first;
        const Prop* a = vocab.find(l.a);
        const Prop* b = l.kind == Locative::Kind::Between ? vocab.find(l.b) : nullptr;
        const Prop* area = vocab.find(l.phrase());
        const bool names_regions = a != nullptr && a->kind == PropKind::Region &&
                                   (l.kind == Locative::Kind::Near || (b != nullptr && b->kind == PropKind::Region));
        if (area == nullptr) {
            if (names_regions)
                s.fail_at(toks[i], "the locative phrase '" + l.phrase() + "' needs LTLMoP's decomposition of the map",
                          "set 'decompose: True' in CompileOptions; the map needs a 'boundary' region and polygons");
            out.push_back(std::move(toks[i]));
            continue;
        }
        Token merged{Tok::Word, area->name, toks[i].column, 0};
        out.push_back(std::move(merged));
        i += found->second - 1;
    }
    return out;
}

}  // namespace gr1x::ltlmop
