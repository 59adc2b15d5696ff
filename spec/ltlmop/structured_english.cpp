// Dispatch of sentences to their forms (docs/LTLMOP.md 2.2), groups and quantifiers (2.5),
// initial conditions and the unconditional safety and liveness forms (2.3).
#include "spec/ltlmop/structured_english.h"

#include "spec/ltlmop/locatives.h"
#include "spec/ltlmop/text_util.h"
#include "spec/ltlmop/translator.h"

namespace gr1x::ltlmop {

namespace {

constexpr size_t kMaxSentence = 16384;

// The sentence without an inline `# comment` and without trailing periods (LTLMoP rejects
// both; gr1x reads what the sentence means, see docs/LTLMOP_DIVERGENCES.md).
std::string_view clean(std::string_view text) {
    if (const size_t hash = text.find('#'); hash != std::string_view::npos) text = text.substr(0, hash);
    text = trim(text);
    while (!text.empty() && text.back() == '.') text = trim(text.substr(0, text.size() - 1));
    return text;
}

std::vector<Token> without_commas(Tokens toks) {
    std::vector<Token> out;
    for (const auto& t : toks)
        if (t.kind != Tok::Comma) out.push_back(t);
    return out;
}

// `group NAME is|are` at position i.
bool group_header_at(Tokens toks, size_t i) {
    return i + 2 < toks.size() && is_word(toks[i], "group") && toks[i + 1].kind == Tok::Word &&
           (is_word(toks[i + 2], "is") || is_word(toks[i + 2], "are"));
}

bool is_locative(const Token& t) { return is_word(t, "near") || is_word(t, "within") || is_word(t, "between"); }

const char* const kForms =
    "known forms: 'Env starts with ...', 'Robot starts in <region> with ...', 'Always/Do/Sense ...', "
    "'Visit/Go to/Infinitely often ...', 'Go to <region> and stay there', 'If <condition> then <requirement>', "
    "'<requirement> unless <condition>', '<requirement> if and only if <condition>', 'Group <name> is a, b, c', "
    "'<p> is set on <event> and reset on <event>', '<p> is toggled when <event>', "
    "'After each time <condition>, visit <goal>'";

}  // namespace

Translator::Translator(const std::string& path, const Vocabulary& vocab, Gr1Spec& spec,
                       std::map<std::string, uint32_t> later_groups)
    : path_(path), vocab_(vocab), spec_(spec), later_groups_(std::move(later_groups)) {}

void Translator::translate(const SpecLine& line) {
    const std::string_view text = trim(line.text);
    if (text.empty() || text.front() == '#') return;
    const std::string_view cleaned = clean(text);
    if (cleaned.empty()) return;
    const Sentence s(path_, line);
    sentence_ = &s;
    index_ = 0;
    slots_.clear();
    quantifier_.reset();
    member_ = nullptr;
    if (cleaned.size() > kMaxSentence)
        s.fail(line.indent + 1, "the sentence is too long (" + std::to_string(cleaned.size()) +
                                    " characters; at most " + std::to_string(kMaxSentence) + ")");
    dispatch(merge_locatives(lex(cleaned, line.indent + 1, s), vocab_, s));
    sentence_ = nullptr;
}

void Translator::dispatch(std::vector<Token> toks) {
    if (define_group(toks)) return;
    extract_quantifier(toks);
    if (after_each_time(toks)) return;
    const std::vector<Token> plain = without_commas(toks);
    const Tokens t(plain);
    if (starts_with(t, {"env", "starts", "with"})) return env_init(t.subspan(3), t[0]);
    if (starts_with(t, {"environment", "starts", "with"})) return env_init(t.subspan(3), t[0]);
    for (const auto& kw : {std::initializer_list<std::string_view>{"robot", "starts"},
                           {"robot", "start"},
                           {"you", "start"},
                           {"you", "starts"}})
        if (starts_with(t, kw)) return sys_init(t.subspan(2), t[0]);
    if ((starts_with(t, {"starts"}) || starts_with(t, {"start"})) && t.size() > 1 &&
        (is_word(t[1], "in") || is_word(t[1], "with")))
        return sys_init(t.subspan(1), t[0]);
    if (conditional(t)) return;
    if (set_reset(t) || toggle(t)) return;
    if (const size_t k = liveness_keyword(t); k > 0) {
        const Tokens phi = t.subspan(k);
        if (find_words(phi, {"stay"}) != std::string::npos) return go_and_stay(phi, t[0]);
        if (phi.size() >= 3 && find_words(phi, {"at", "least", "once"}) == phi.size() - 3)
            return at_least_once(std::nullopt, {}, phi.first(phi.size() - 3), t[0]);
        return liveness(phi, t[0]);
    }
    if (const size_t k = safety_keyword(t); k > 0) return safety(t.subspan(k), t[0]);
    unknown_form(t);
}

void Translator::unknown_form(Tokens toks) const {
    if (toks.empty()) sentence().fail(sentence().line().indent + 1, "the sentence is empty");
    if (is_word(toks[0], "if") && find_words(toks, {"then"}) == std::string::npos)
        sentence().fail_at(toks[0], "'if' without 'then'", "write 'If <condition> then <requirement>'");
    sentence().fail_at(
        toks[0], "the sentence is not in a known form (it starts with '" + printable(toks[0].text) + "')", kForms);
}

// Group G is a, b, c: items split on commas; `empty` is dropped; a name ending in `s` also
// defines its singular.
bool Translator::define_group(Tokens toks) {
    size_t g = std::string::npos;
    for (size_t i = 0; i < toks.size() && g == std::string::npos; ++i)
        if (group_header_at(toks, i)) g = i;
    if (g == std::string::npos) return false;
    if (g > 0) sentence().fail_at(toks[0], "unexpected words before 'Group'", "write 'Group <name> is a, b, c'");
    const std::string name = toks[1].text;
    if (const auto old = groups_.find(name); old != groups_.end())
        sentence().fail_at(
            toks[1], "group '" + name + "' is already defined on line " + std::to_string(old->second.line.number));
    Group group{name, {}, sentence().line()};
    size_t i = 3;
    while (i < toks.size()) {
        size_t j = i;
        while (j < toks.size() && toks[j].kind != Tok::Comma) ++j;
        const Tokens item = toks.subspan(i, j - i);
        if (item.size() == 1 && item[0].kind == Tok::Word && !iequals(item[0].text, "empty"))
            group.members.push_back(item[0]);
        if (item.size() > 1 && is_locative(item[0]))
            sentence().fail_at(item[0], "the locative phrase '" + text_of(item) + "' is not supported yet",
                               "near, within and between need LTLMoP's geometric decomposition");
        if (item.size() > 1 || (item.size() == 1 && item[0].kind != Tok::Word))
            sentence().fail_at(
                item[0], "group members are single names separated by commas; '" + text_of(item) + "' is not one name");
        i = j + 1;
    }
    groups_.emplace(name, std::move(group));
    if (name.size() > 1 && name.back() == 's') aliases_[name.substr(0, name.size() - 1)] = name;
    return true;
}

// `all G` / `any G`: one per sentence, G defined on an earlier line; replaced by a Slot.
void Translator::extract_quantifier(std::vector<Token>& toks) {
    for (size_t i = 0; i + 1 < toks.size(); ++i) {
        if (!(is_word(toks[i], "all") || is_word(toks[i], "any")) || toks[i + 1].kind != Tok::Word) continue;
        const std::string& name = toks[i + 1].text;
        auto it = groups_.find(name);
        if (it == groups_.end())
            if (const auto a = aliases_.find(name); a != aliases_.end()) it = groups_.find(a->second);
        if (it == groups_.end()) {
            const auto later = later_groups_.find(name);
            std::vector<std::string> known;
            for (const auto& [n, g] : groups_) known.push_back(n);
            const std::string near = nearest_name(name, known);
            sentence().fail_at(toks[i + 1], "no group '" + printable(name) + "' is defined before this line",
                               later != later_groups_.end() && later->second > sentence().line().number
                                   ? "it is defined on line " + std::to_string(later->second) +
                                         "; move the definition above its first use"
                               : !near.empty() ? "did you mean '" + near + "'?"
                                               : "define it first: 'Group " + name + " is a, b, c'");
        }
        if (quantifier_) sentence().fail_at(toks[i], "only one 'all' or 'any' may be used in a sentence");
        quantifier_ = Quantifier{is_word(toks[i], "all"), &it->second};
        Token slot{Tok::Slot, toks[i].text + " " + name, toks[i].column, add_slot(std::nullopt)};
        toks[i] = slot;
        toks.erase(toks.begin() + static_cast<long>(i) + 1);
    }
}

// Env starts with φ | true | false.
void Translator::env_init(Tokens rest, const Token& keyword) {
    if (rest.size() == 1 && (is_word(rest[0], "true") || is_word(rest[0], "false"))) {
        const bool value = is_word(rest[0], "true");
        for (const Prop* p : vocab_.of_kind(PropKind::Sensor)) {
            used_.insert(p->var);
            const Formula f = vocab_.formula(*p, false);
            emit(Part::EnvInit, value ? f : !f);
        }
        return;
    }
    if (rest.empty()) sentence().fail(sentence().end_column(), "expected the sensors' initial values after 'with'");
    const AtomRules rules{Timing::Current,
                          {true, false, false, false},
                          "the environment's initial condition ('" + keyword.text + " starts with')",
                          "sensors",
                          false};
    emit(Part::EnvInit,
         parse_formula(
             rest, [&](const Token& t) { return atom(t, rules, nullptr); }, sentence(), sentence().end_column()));
}

// Robot starts [in ρ] [with α].
void Translator::sys_init(Tokens rest, const Token& keyword) {
    if (rest.empty() || !(is_word(rest[0], "in") || is_word(rest[0], "with")))
        sentence().fail(rest.empty() ? sentence().end_column() : rest[0].column,
                        "expected 'in <region>' or 'with <actions>' after '" + keyword.text + " starts'",
                        "for example 'Robot starts in porch with false'");
    if (is_word(rest[0], "with")) return init_outputs(rest.subspan(1));
    const size_t with = find_words(rest, {"with"});
    const Tokens rho = rest.subspan(1, with == std::string::npos ? rest.size() - 1 : with - 1);
    if (rho.empty()) sentence().fail_at(rest[0], "expected a region after 'in'");
    const AtomRules rules{Timing::Current, {false, false, false, true}, "'Robot starts in'", "regions", true};
    emit(Part::SysInit, parse_formula(
                            rho, [&](const Token& t) { return atom(t, rules, nullptr); }, sentence(),
                            with == std::string::npos ? sentence().end_column() : rest[with].column));
    if (with != std::string::npos) init_outputs(rest.subspan(with + 1));
}

void Translator::init_outputs(Tokens alpha) {
    if (alpha.size() == 1 && (is_word(alpha[0], "true") || is_word(alpha[0], "false"))) {
        const bool value = is_word(alpha[0], "true");
        for (const PropKind k : {PropKind::Action, PropKind::Custom})
            for (const Prop* p : vocab_.of_kind(k)) {
                used_.insert(p->var);
                const Formula f = vocab_.formula(*p, false);
                emit(Part::SysInit, value ? f : !f);
            }
        return;
    }
    if (alpha.empty()) sentence().fail(sentence().end_column(), "expected the robot's initial actions after 'with'");
    const AtomRules rules{
        Timing::Current, {false, true, true, false}, "'Robot starts with'", "actions and custom propositions", true};
    emit(Part::SysInit,
         parse_formula(
             alpha, [&](const Token& t) { return atom(t, rules, nullptr); }, sentence(), sentence().end_column()));
}

// Always φ: G(φ') with every proposition at the next step; `all G` gives one conjunct per
// member, `any G` is an error (LTLMoP's error 13).
void Translator::safety(Tokens requirement, const Token& keyword) {
    const std::vector<Token> plain = without_inner_keywords(requirement);
    const Tokens phi(plain);
    reject_any(phi, "a safety ('" + keyword.text + "')");
    for_each_member(phi, [&] {
        const Body b = body(phi, Timing::Next, keyword);
        emit(safety_part(b), b.formula);
    });
}

// Visit φ: GF(φ); `all G` gives one goal per member, `any G` one goal with the disjunction.
void Translator::liveness(Tokens phi, const Token& keyword) {
    for_each_member(phi, [&] {
        const Body b = body(phi, Timing::Current, keyword);
        emit(goal_part(b), b.formula);
    });
}

// If C then R | R unless C | R if and only if C.
bool Translator::conditional(Tokens t) {
    const size_t if_at = find_words(t, {"if"});
    const size_t then_at = rfind_words(t, {"then"});
    if (if_at != std::string::npos && then_at != std::string::npos && then_at > if_at &&
        find_words(t, {"if", "and", "only", "if"}) != if_at) {
        if (if_at > 0) sentence().fail_at(t[0], "unexpected words before 'if'", "write 'If <condition> then ...'");
        conditional_requirement(Connective::If, t.subspan(1, then_at - 1), t.subspan(then_at + 1), t[then_at]);
        return true;
    }
    if (const size_t u = find_words(t, {"unless"}); u != std::string::npos) {
        if (u == 0) sentence().fail_at(t[0], "expected a requirement before 'unless'");
        conditional_requirement(Connective::Unless, t.subspan(u + 1), t.first(u), t[u]);
        return true;
    }
    if (const size_t i = find_words(t, {"if", "and", "only", "if"}); i != std::string::npos) {
        if (i == 0) sentence().fail_at(t[0], "expected a requirement before 'if and only if'");
        conditional_requirement(Connective::Iff, t.subspan(i + 4), t.first(i), t[i]);
        return true;
    }
    // R if C (without 'then'): read as If C then R.
    if (if_at != std::string::npos && if_at > 0 && then_at == std::string::npos) {
        conditional_requirement(Connective::If, t.subspan(if_at + 1), t.first(if_at), t[if_at]);
        return true;
    }
    return false;
}

std::vector<Token> without_inner_keywords(Tokens toks) {
    std::vector<Token> out;
    for (size_t i = 0; i < toks.size(); ++i) {
        const bool keyword = is_word(toks[i], "do") || is_word(toks[i], "sense");
        const bool after_operator = i == 0 || is_connective(toks[i - 1]) || toks[i - 1].kind == Tok::Not ||
                                    is_word(toks[i - 1], "not") || toks[i - 1].kind == Tok::LParen;
        if (!(keyword && after_operator)) out.push_back(toks[i]);
    }
    return out;
}

size_t liveness_keyword(Tokens t) {
    if (starts_with(t, {"infinitely", "often", "do"}) || starts_with(t, {"infinitely", "often", "sense"})) return 3;
    if (starts_with(t, {"infinitely", "often"}) || starts_with(t, {"go", "to"})) return 2;
    if (starts_with(t, {"visit"})) return 1;
    return 0;
}

// `Always do` and `Always sense` are read as `Always` (LTLMoP rejects them).
size_t safety_keyword(Tokens t) {
    if (starts_with(t, {"always", "do"}) || starts_with(t, {"always", "sense"})) return 2;
    if (starts_with(t, {"always"}) || starts_with(t, {"do"}) || starts_with(t, {"sense"})) return 1;
    return 0;
}

Formula connect(Connective op, Formula c, Formula r) {
    switch (op) {
        case Connective::If: return Formula::implies(std::move(c), std::move(r));
        case Connective::Unless: return Formula::disj({std::move(r), std::move(c)});
        case Connective::Iff: return Formula::iff(std::move(c), std::move(r));
    }
    return r;
}

uint32_t Translator::add_slot(std::optional<Formula> f) {
    slots_.push_back(std::move(f));
    return static_cast<uint32_t>(slots_.size() - 1);
}

namespace {

// Group definitions of the whole block, found without parsing, so that a group used before
// its definition can be reported with the line that defines it.
std::map<std::string, uint32_t> group_lines(const std::vector<SpecLine>& lines) {
    std::map<std::string, uint32_t> out;
    for (const auto& l : lines) {
        std::vector<std::string> words;
        std::string w;
        for (const char c : l.text + " ") {
            if (is_word_char(c)) {
                w += c;
            } else if (!w.empty()) {
                words.push_back(w);
                w.clear();
            }
        }
        for (size_t i = 0; i + 2 < words.size(); ++i)
            if (iequals(words[i], "group") && (iequals(words[i + 2], "is") || iequals(words[i + 2], "are")))
                out.emplace(words[i + 1], l.number);
    }
    return out;
}

}  // namespace

void translate_structured_english(const std::vector<SpecLine>& lines, const std::string& path, const Vocabulary& vocab,
                                  Gr1Spec& spec) {
    Translator t(path, vocab, spec, group_lines(lines));
    for (const auto& line : lines) t.translate(line);
    t.finish();
}

}  // namespace gr1x::ltlmop
