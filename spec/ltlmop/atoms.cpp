// Propositions in sentences: lookup with helpful errors, timing (`next`), quantified
// groups, requirement bodies and the part they belong to, and emission of conjuncts.
#include "spec/ltlmop/text_util.h"
#include "spec/ltlmop/translator.h"

namespace gr1x::ltlmop {

namespace {

bool is_keyword(std::string_view w) {
    static constexpr std::string_view kWords[] = {
        "if",        "then",       "unless", "when", "stay",        "there",   "visit",      "always", "do",   "sense",
        "after",     "each",       "time",   "set",  "reset",       "toggled", "at",         "least",  "once", "go",
        "to",        "infinitely", "often",  "is",   "are",         "you",     "the",        "robot",  "with", "in",
        "of",        "start",      "starts", "env",  "environment", "sensing", "activating", "was",    "were", "sensed",
        "activated", "did",        "it",     "on",   "only",        "group",   "all",        "any"};
    for (const auto k : kWords)
        if (iequals(w, k)) return true;
    return false;
}

// "a sensor", "an action", ...
std::string a_kind(PropKind k) { return (k == PropKind::Action ? "an " : "a ") + std::string(kind_name(k)); }

}  // namespace

void Translator::unknown(const Token& t, const Sentence& s) const {
    const std::string& name = t.text;
    if (const auto why = vocab_.unusable(name)) s.fail_at(t, "'" + name + "' " + why->what, why->hint);
    if (is_word(t, "near") || is_word(t, "within") || is_word(t, "between"))
        s.fail_at(t, "the locative phrase '" + name + " ...' is not supported yet",
                  "near, within and between need LTLMoP's geometric decomposition");
    if (groups_.count(name) != 0 || aliases_.count(name) != 0)
        s.fail_at(t, "'" + name + "' is a group, not a proposition", "write 'all " + name + "' or 'any " + name + "'");
    if (is_keyword(name))
        s.fail_at(t, "unexpected word '" + printable(name) + "': the sentence is not in a known form",
                  "see the sentence forms in docs/LTLMOP.md section 2");
    const std::string near = nearest_name(name, vocab_.names());
    if (!near.empty())
        s.fail_at(t, "unknown proposition '" + printable(name) + "'",
                  "did you mean '" + near + "'?" + (iequals(near, name) ? " (names are case-sensitive)" : ""));
    std::string known;
    for (const auto& n : vocab_.names()) known += (known.empty() ? "" : ", ") + n;
    s.fail_at(t, "unknown proposition '" + printable(name) + "'",
              "the known propositions are " + printable(known, 300));
}

const Prop& Translator::lookup(const Token& t, const AtomRules& rules, const Sentence& s) {
    const Prop* p = vocab_.find(t.text);
    if (p == nullptr) unknown(t, s);
    if (!rules.allowed[static_cast<size_t>(p->kind)])
        s.fail_at(t, "'" + p->name + "' is " + a_kind(p->kind) + ", but " + rules.where + " may only use " +
                         rules.allowed_text);
    used_.insert(p->var);
    return *p;
}

Formula Translator::timed(const Prop& p, Timing timing, const Token& t) {
    switch (timing) {
        case Timing::Current: return vocab_.formula(p, false);
        case Timing::Next: return vocab_.formula(p, true);
        case Timing::SensorsNext: return vocab_.formula(p, !is_robot(p.kind));
        case Timing::SensorsNextWarn:
            if (is_robot(p.kind) && warned_.insert(std::to_string(sentence().line().number) + p.name).second)
                spec_.warnings.push_back(sentence().pos(t.column).to_string() + ": warning: '" + p.name +
                                         "' is the robot's; in an environment assumption it is read at the "
                                         "current step ('you were in' rather than 'you are in')");
            return vocab_.formula(p, !is_robot(p.kind));
    }
    return vocab_.formula(p, false);
}

Formula Translator::atom(const Token& t, const AtomRules& rules, std::vector<Seen>* seen) {
    if (t.kind == Tok::Slot) {
        if (slots_[t.slot]) return *slots_[t.slot];
        return quantified(t, rules, seen);
    }
    const Prop& p = lookup(t, rules, sentence());
    if (seen != nullptr) seen->push_back({&p, t.column});
    return timed(p, rules.timing, t);
}

// `all G` / `any G`: the member being expanded, or the conjunction / disjunction.
Formula Translator::quantified(const Token& t, const AtomRules& rules, std::vector<Seen>* seen) {
    if (!rules.quantifier_ok) sentence().fail_at(t, "'" + t.text + "' cannot be used in " + rules.where);
    const Group& g = *quantifier_->group;
    const Sentence def(path_, g.line);
    const auto resolve = [&](const Token& m) {
        const Prop* p = vocab_.find(m.text);
        if (p == nullptr) {
            try {
                unknown(m, def);
            } catch (const SourceError& e) {
                throw SourceError(e.pos(),
                                  "group '" + g.name + "', used on line " + std::to_string(sentence().line().number) +
                                      ", has an unknown member: " + e.message(),
                                  e.hint());
            }
        }
        const Prop& q = lookup(m, rules, def);
        if (seen != nullptr) seen->push_back({&q, t.column});
        return timed(q, rules.timing, t);
    };
    if (member_ != nullptr) return resolve(*member_);
    std::vector<Formula> fs;
    for (const auto& m : g.members) fs.push_back(resolve(m));
    return quantifier_->all ? Formula::conj(std::move(fs)) : Formula::disj(std::move(fs));
}

Body Translator::body(Tokens toks, Timing timing, const Token& keyword) {
    if (toks.empty()) sentence().fail(sentence().end_column(), "expected a proposition after '" + keyword.text + "'");
    Body b;
    const AtomRules rules{timing, {true, true, true, true}, "", "", true};
    b.formula = parse_formula(
        toks, [&](const Token& t) { return atom(t, rules, &b.seen); }, sentence(), sentence().end_column());
    return b;
}

// The first proposition decides; a safety may not mix the two sides (LTLMoP's error 3).
Part Translator::safety_part(const Body& b) const {
    if (b.seen.empty()) return Part::SysTrans;
    const bool env = !is_robot(b.seen[0].prop->kind);
    for (const auto& s : b.seen)
        if (is_robot(s.prop->kind) == env)
            sentence().fail(s.column,
                            "a safety cannot mix the environment's and the robot's propositions: '" +
                                b.seen[0].prop->name + "' is " + a_kind(b.seen[0].prop->kind) + " but '" +
                                s.prop->name + "' is " + a_kind(s.prop->kind),
                            "make one side a condition, e.g. 'If you are sensing <sensor> then do <action>'");
    return env ? Part::EnvTrans : Part::SysTrans;
}

Part Translator::goal_part(const Body& b) {
    return !b.seen.empty() && !is_robot(b.seen[0].prop->kind) ? Part::EnvGoals : Part::SysGoals;
}

void Translator::require_sys_goal(const Body& b, const std::string& form) const {
    if (goal_part(b) == Part::EnvGoals)
        sentence().fail(b.seen[0].column,
                        "'" + b.seen[0].prop->name + "' is a sensor, but " + form + " needs a goal of the robot");
}

bool Translator::has_quantifier(Tokens toks) const {
    for (const auto& t : toks)
        if (t.kind == Tok::Slot && !slots_[t.slot]) return true;
    return false;
}

void Translator::reject_any(Tokens toks, const std::string& form) const {
    for (const auto& t : toks)
        if (t.kind == Tok::Slot && !slots_[t.slot] && !quantifier_->all)
            sentence().fail_at(t, "'" + t.text + "' cannot be used in " + form,
                               "use 'all' for one safety per member, or join the members with 'or'");
}

// Runs f once per member of an `all G` in toks (ALL expansion), otherwise once.
void Translator::for_each_member(Tokens toks, const std::function<void()>& f) {
    if (!quantifier_ || !quantifier_->all || !has_quantifier(toks)) return f();
    for (const auto& m : quantifier_->group->members) {
        member_ = &m;
        f();
    }
    member_ = nullptr;
}

void Translator::emit(Part part, Formula f) {
    Provenance p;
    p.part = part;
    p.origin = Origin::User;
    p.pos = sentence().pos(1);
    p.sentence = sentence().line().text;
    p.index = index_++;
    spec_.part(part).push_back(Conjunct{std::move(f), std::move(p)});
}

uint32_t Translator::new_memory(const std::string& base) {
    std::string name = lower(base);
    if (name.size() > 80) name.resize(80);
    std::string candidate = name;
    for (int k = 2; spec_.find_variable(candidate) || vocab_.find(candidate) != nullptr; ++k)
        candidate = name + "_" + std::to_string(k);
    Variable v = Variable::boolean(candidate, Player::Sys, VarRole::Memory);
    v.declared_at = sentence().pos(1);
    return spec_.add_variable(std::move(v));
}

void Translator::finish() { warn_unused(vocab_, used_, spec_); }

}  // namespace gr1x::ltlmop
