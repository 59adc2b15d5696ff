// Internal: the structured-English translator's state and its sentence forms
// (docs/LTLMOP.md section 2). The public entry point is structured_english.h.
#pragma once

#include <array>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "spec/gr1_spec.h"
#include "spec/ltlmop/sentence.h"
#include "spec/ltlmop/vocabulary.h"

namespace gr1x::ltlmop {

// When a proposition is read: now, at the next step, or (events of set/reset) sensors at the
// next step and robot propositions now. SensorsNextWarn is the present tense in an
// environment assumption: robot propositions stay current, with a warning.
enum class Timing : uint8_t { Current, Next, SensorsNext, SensorsNextWarn };

enum class Connective : uint8_t { If, Unless, Iff };  // C -> R, R | C, C <-> R

struct Group {
    std::string name;
    std::vector<Token> members;  // one Word each
    SpecLine line;               // where it is defined
};

struct Quantifier {
    bool all = false;
    const Group* group = nullptr;
};

// What an atom may be where it occurs.
struct AtomRules {
    Timing timing = Timing::Current;
    std::array<bool, 4> allowed{true, true, true, true};  // by PropKind
    std::string where;                                    // for messages, e.g. "'Robot starts in'"
    std::string allowed_text;                             // e.g. "regions"
    bool quantifier_ok = true;
};

// How the propositions of a condition are read (docs/LTLMOP.md 2.4).
struct ConditionRules {
    bool liveness = false;  // no `next` at all, edges are errors
    bool env_part = false;  // present-tense robot propositions stay current; robot edges are errors
};

struct Seen {
    const Prop* prop = nullptr;
    uint32_t column = 0;
};

struct Body {
    Formula formula;
    std::vector<Seen> seen;  // the propositions in order of appearance
};

class Translator {
public:
    Translator(const std::string& path, const Vocabulary& vocab, Gr1Spec& spec,
               std::map<std::string, uint32_t> later_groups);

    void translate(const SpecLine& line);
    // Warnings for propositions that no sentence uses.
    void finish();

private:
    // structured_english.cpp: dispatch, groups, quantifiers, initial conditions, plain forms.
    void dispatch(std::vector<Token> toks);
    bool define_group(Tokens toks);
    void extract_quantifier(std::vector<Token>& toks);
    void env_init(Tokens rest, const Token& keyword);
    void sys_init(Tokens rest, const Token& keyword);
    void init_outputs(Tokens alpha);
    void safety(Tokens body, const Token& keyword);
    void liveness(Tokens body, const Token& keyword);
    bool conditional(Tokens toks);
    [[noreturn]] void unknown_form(Tokens toks) const;

    // atoms.cpp: propositions, bodies, parts, emission.
    const Prop& lookup(const Token& t, const AtomRules& rules, const Sentence& s);
    Formula atom(const Token& t, const AtomRules& rules, std::vector<Seen>* seen);
    Formula timed(const Prop& p, Timing timing, const Token& t);
    Formula quantified(const Token& t, const AtomRules& rules, std::vector<Seen>* seen);
    Body body(Tokens toks, Timing timing, const Token& keyword);
    Part safety_part(const Body& b) const;
    static Part goal_part(const Body& b);
    void require_sys_goal(const Body& b, const std::string& form) const;
    [[nodiscard]] bool has_quantifier(Tokens toks) const;
    void for_each_member(Tokens toks, const std::function<void()>& f);
    void reject_any(Tokens toks, const std::string& form) const;
    void emit(Part part, Formula f);
    uint32_t new_memory(const std::string& base);
    [[noreturn]] void unknown(const Token& t, const Sentence& s) const;

    // conditions.cpp: condition phrases, tenses and edges.
    Formula condition(Tokens toks, const ConditionRules& rules, Timing inherited, int depth = 0);
    Formula edge(Tokens body, bool rising, const ConditionRules& rules, const Token& phrase);
    void conditional_requirement(Connective op, Tokens cond, Tokens req, const Token& where);

    // macros.cpp: stay, set/reset, toggle, after each time, at least once.
    void go_and_stay(Tokens phi, const Token& keyword);
    void conditional_stay_goal(Connective op, Tokens cond, Tokens phi, const Token& keyword);
    void at_least_once(std::optional<Connective> op, Tokens cond, Tokens phi, const Token& keyword);
    bool set_reset(Tokens toks);
    bool toggle(Tokens toks);
    bool after_each_time(Tokens toks);
    void after_each_time_memory(Tokens cond, Tokens req);
    const Prop& memory_target(Tokens p, const std::string& form);

    [[nodiscard]] const Sentence& sentence() const { return *sentence_; }
    [[nodiscard]] Formula slot_formula(uint32_t slot) const { return *slots_[slot]; }
    uint32_t add_slot(std::optional<Formula> f);

    const std::string& path_;
    const Vocabulary& vocab_;
    Gr1Spec& spec_;
    std::map<std::string, Group> groups_;
    std::map<std::string, std::string> aliases_;    // singular -> group
    std::map<std::string, uint32_t> later_groups_;  // group name -> line of its definition
    std::set<uint32_t> used_;                       // variables some sentence reads
    std::set<std::string> warned_;

    // The sentence being translated.
    const Sentence* sentence_ = nullptr;
    uint32_t index_ = 0;
    std::vector<std::optional<Formula>> slots_;  // nullopt: the quantifier
    std::optional<Quantifier> quantifier_;
    const Token* member_ = nullptr;  // ALL expansion: the member standing for the quantifier
};

// A safety's body without the `do` and `sense` that repeat its keyword inside it ("Do a and
// do b", "do not sense c"): those that start it or follow and, or, not or '('.
[[nodiscard]] std::vector<Token> without_inner_keywords(Tokens toks);
// Tokens that start a requirement: the number of keyword tokens, or 0.
[[nodiscard]] size_t liveness_keyword(Tokens toks);
[[nodiscard]] size_t safety_keyword(Tokens toks);
// `Δ(C -> R)`, `Δ(R | C)`, `Δ(C <-> R)`.
[[nodiscard]] Formula connect(Connective op, Formula c, Formula r);

}  // namespace gr1x::ltlmop
