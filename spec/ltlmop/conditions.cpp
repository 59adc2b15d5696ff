// Conditions (docs/LTLMOP.md 2.4): basic conditions introduced by tense phrases ("you are
// sensing", "you were in", "start of", ...) joined by and/or, and the conditional forms
// If/unless/if and only if with their requirement.
#include "spec/ltlmop/text_util.h"
#include "spec/ltlmop/translator.h"

namespace gr1x::ltlmop {

namespace {

enum class Tense : uint8_t { Past, Present, Rise, Fall };

struct PhraseDef {
    std::vector<std::string_view> words;
    Tense tense;
    bool negative;
};

// Every phrase of the table in 2.4; matched without regard to case, longest first.
std::vector<PhraseDef> make_phrases() {
    std::vector<PhraseDef> out;
    const auto add = [&](Tense t, bool neg, std::initializer_list<std::initializer_list<std::string_view>> list) {
        for (const auto& words : list) out.push_back({std::vector<std::string_view>(words), t, neg});
    };
    add(Tense::Past, false,
        {{"the", "robot", "was", "in"}, {"you", "were", "in"}, {"it", "was", "in"}, {"was", "in"}, {"were", "in"}});
    add(Tense::Past, true,
        {{"the", "robot", "was", "not", "in"},
         {"you", "were", "not", "in"},
         {"it", "was", "not", "in"},
         {"was", "not", "in"},
         {"were", "not", "in"}});
    add(Tense::Past, false,
        {{"the", "robot", "sensed"}, {"you", "sensed"}, {"it", "sensed"}, {"you", "were", "sensing"}, {"sensed"}});
    add(Tense::Past, true,
        {{"the", "robot", "did", "not", "sense"},
         {"you", "did", "not", "sense"},
         {"it", "did", "not", "sense"},
         {"you", "were", "not", "sensing"},
         {"did", "not", "sense"}});
    add(Tense::Past, false,
        {{"the", "robot", "activated"},
         {"you", "activated"},
         {"it", "activated"},
         {"activated"},
         {"you", "were", "activating"}});
    add(Tense::Past, true,
        {{"the", "robot", "did", "not", "activate"},
         {"you", "did", "not", "activate"},
         {"it", "did", "not", "activate"},
         {"did", "not", "activate"},
         {"you", "were", "not", "activating"}});
    add(Tense::Present, false,
        {{"the", "robot", "is", "in"}, {"you", "are", "in"}, {"it", "is", "in"}, {"is", "in"}, {"are", "in"}});
    add(Tense::Present, true,
        {{"the", "robot", "is", "not", "in"},
         {"you", "are", "not", "in"},
         {"it", "is", "not", "in"},
         {"is", "not", "in"},
         {"are", "not", "in"}});
    add(Tense::Present, false,
        {{"the", "robot", "is", "sensing"},
         {"you", "are", "sensing"},
         {"it", "is", "sensing"},
         {"are", "sensing"},
         {"is", "sensing"}});
    add(Tense::Present, true,
        {{"the", "robot", "is", "not", "sensing"},
         {"you", "are", "not", "sensing"},
         {"it", "is", "not", "sensing"},
         {"are", "not", "sensing"},
         {"is", "not", "sensing"}});
    add(Tense::Present, false,
        {{"the", "robot", "is", "activating"},
         {"you", "are", "activating"},
         {"it", "is", "activating"},
         {"are", "activating"},
         {"is", "activating"}});
    add(Tense::Present, true,
        {{"the", "robot", "is", "not", "activating"},
         {"you", "are", "not", "activating"},
         {"it", "is", "not", "activating"},
         {"are", "not", "activating"},
         {"is", "not", "activating"}});
    add(Tense::Rise, false, {{"start", "of"}, {"beginning", "of"}});
    add(Tense::Fall, false, {{"end", "of"}});
    return out;
}

struct Phrase {
    Tense tense = Tense::Past;
    bool negative = false;
    size_t length = 0;  // tokens
};

// The longest phrase at toks[i], if any.
std::optional<Phrase> phrase_at(Tokens toks, size_t i) {
    static const std::vector<PhraseDef> kPhrases = make_phrases();
    std::optional<Phrase> best;
    for (const auto& p : kPhrases) {
        if (i + p.words.size() > toks.size() || (best && best->length >= p.words.size())) continue;
        bool match = true;
        for (size_t k = 0; k < p.words.size() && match; ++k) match = is_word(toks[i + k], p.words[k]);
        if (match) best = Phrase{p.tense, p.negative, p.words.size()};
    }
    return best;
}

// Phrases written one after the other ("you were activating start of x") act as the last
// one, negated if any of them is negative.
Phrase merged_phrase(Tokens toks, size_t& i) {
    Phrase p = *phrase_at(toks, i);
    i += p.length;
    while (auto next = phrase_at(toks, i)) {
        const bool negative = p.negative != next->negative;
        p = *next;
        p.negative = negative;
        i += next->length;
    }
    return p;
}

// The end of a phrase's body: the next phrase at the same parenthesis depth, the ')' that
// closes the enclosing group, or the end.
size_t body_end(Tokens toks, size_t from) {
    int depth = 0;
    for (size_t k = from; k < toks.size(); ++k) {
        if (toks[k].kind == Tok::LParen) ++depth;
        if (toks[k].kind == Tok::RParen && depth-- == 0) return k;
        if (depth == 0 && phrase_at(toks, k)) return k;
    }
    return toks.size();
}

Timing timing_of(Tense tense, const ConditionRules& rules) {
    if (rules.liveness || tense == Tense::Past) return Timing::Current;
    return rules.env_part ? Timing::SensorsNextWarn : Timing::Next;
}

constexpr int kMaxDepth = 64;

}  // namespace

// Each phrase with its body becomes one Slot; what remains (propositions outside any
// phrase, operators, parentheses) is parsed as a formula read at `inherited` time.
Formula Translator::condition(Tokens toks, const ConditionRules& rules, Timing inherited, int depth) {
    if (toks.empty()) sentence().fail(sentence().end_column(), "expected a condition");
    if (depth > kMaxDepth) sentence().fail_at(toks[0], "the condition is nested too deeply");
    std::vector<Token> rest;
    size_t i = 0;
    while (i < toks.size()) {
        if (!phrase_at(toks, i)) {
            rest.push_back(toks[i++]);
            continue;
        }
        const Token& first = toks[i];
        const size_t start = i;
        const Phrase p = merged_phrase(toks, i);
        const size_t end = body_end(toks, i);
        size_t body_stop = end;
        while (body_stop > i && is_connective(toks[body_stop - 1])) --body_stop;
        const Tokens body = toks.subspan(i, body_stop - i);
        if (body.empty())
            sentence().fail(i < toks.size() ? toks[i].column : sentence().end_column(),
                            "expected a proposition after '" + text_of(toks.subspan(start, i - start)) + "'");
        Formula f = p.tense == Tense::Rise || p.tense == Tense::Fall
                        ? edge(body, p.tense == Tense::Rise, rules, toks[i - p.length])
                        : condition(body, rules, timing_of(p.tense, rules), depth + 1);
        if (p.negative) f = !f;
        rest.push_back(
            Token{Tok::Slot, text_of(toks.subspan(start, body_stop - start)), first.column, add_slot(std::move(f))});
        for (size_t k = body_stop; k < end; ++k) rest.push_back(toks[k]);
        i = end;
    }
    const AtomRules atoms{inherited, {true, true, true, true}, "a condition", "", true};
    return parse_formula(
        rest, [&](const Token& t) { return atom(t, atoms, nullptr); }, sentence(), sentence().end_column());
}

// start of p: !p & p'; end of p: p & !p'.
Formula Translator::edge(Tokens body, bool rising, const ConditionRules& rules, const Token& phrase) {
    if (rules.liveness)
        sentence().fail_at(phrase, "'" + phrase.text + " of' refers to the next step, so it cannot be used in a goal",
                           "edges may only be conditions of safeties ('always', 'do', 'stay there')");
    if (body.size() != 1 || body[0].kind != Tok::Word)
        sentence().fail_at(body[0], "'" + phrase.text + " of' takes exactly one proposition");
    const AtomRules any{Timing::Current, {true, true, true, true}, "", "", false};
    const Prop& p = lookup(body[0], any, sentence());
    if (rules.env_part && is_robot(p.kind))
        sentence().fail_at(body[0], "'" + p.name + "' is the robot's, so its '" + phrase.text +
                                        " of' cannot be used in an environment assumption");
    const Formula now = vocab_.formula(p, false);
    const Formula next = vocab_.formula(p, true);
    return rising ? Formula::conj({!now, next}) : Formula::conj({now, !next});
}

// The requirement R of `If C then R` (and of unless / if and only if), tried as a goal, a
// safety, then `stay there` (docs/LTLMOP.md 2.4, "Requirement part of a conditional").
void Translator::conditional_requirement(Connective op, Tokens cond, Tokens req, const Token& where) {
    if (cond.empty()) sentence().fail_at(where, "expected a condition next to '" + where.text + "'");
    if (req.empty()) sentence().fail(sentence().end_column(), "expected a requirement after '" + where.text + "'");
    if (const size_t k = liveness_keyword(req); k > 0) {
        const Tokens phi = req.subspan(k);
        if (find_words(phi, {"stay"}) != std::string::npos) return conditional_stay_goal(op, cond, phi, req[0]);
        if (phi.size() >= 3 && find_words(phi, {"at", "least", "once"}) == phi.size() - 3)
            return at_least_once(op, cond, phi.first(phi.size() - 3), req[0]);
        return for_each_member(phi, [&] {
            const Body b = body(phi, Timing::Current, req[0]);
            emit(goal_part(b), connect(op, condition(cond, {true, false}, Timing::Current), b.formula));
        });
    }
    if (const size_t k = safety_keyword(req); k > 0) {
        const std::vector<Token> plain = without_inner_keywords(req.subspan(k));
        const Tokens phi(plain);
        reject_any(phi, "a safety ('" + req[0].text + "')");
        return for_each_member(phi, [&] {
            const Body b = body(phi, Timing::Next, req[0]);
            const Part part = safety_part(b);
            const Formula c = condition(cond, {false, part == Part::EnvTrans}, Timing::Current);
            emit(part, connect(op, c, b.formula));
        });
    }
    // Stay there if and only if C: C' <-> stay, so the robot moves whenever C does not hold.
    if (is_word(req[0], "stay") && (req.size() == 1 || (req.size() == 2 && is_word(req[1], "there"))))
        return emit(Part::SysTrans, connect(op, condition(cond, {false, false}, Timing::Current), vocab_.stay()));
    sentence().fail_at(req[0], "cannot tell what kind of requirement '" + printable(text_of(req), 60) + "' is",
                       "a requirement starts with always/do/sense (safety), visit/go to/infinitely often (goal), "
                       "or is 'stay there'");
}

}  // namespace gr1x::ltlmop
