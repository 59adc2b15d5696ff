#include "spec/ltlmop/ltl_spec.h"

#include <bit>
#include <map>
#include <optional>
#include <set>

#include "spec/ltlmop/ltl_syntax.h"
#include "spec/ltlmop/text_util.h"

namespace gr1x::ltlmop {

namespace {

enum class Side : uint8_t { Env, Sys };
enum class Shape : uint8_t { Init, Trans, Goal };

Part part_of(Side side, Shape shape) {
    switch (shape) {
        case Shape::Init: return side == Side::Env ? Part::EnvInit : Part::SysInit;
        case Shape::Trans: return side == Side::Env ? Part::EnvTrans : Part::SysTrans;
        case Shape::Goal: break;
    }
    return side == Side::Env ? Part::EnvGoals : Part::SysGoals;
}

// The line without its `# comment` and without trailing blanks.
std::string_view uncommented(std::string_view text) {
    if (const size_t hash = text.find('#'); hash != std::string_view::npos) text = text.substr(0, hash);
    return trim(text);
}

bool is_dashes(std::string_view text) { return !text.empty() && text.find_first_not_of('-') == std::string::npos; }

bool is_follow_macro(const LtlNode& n) {
    return n.op == LtlOp::Name && (n.text == "FOLLOW_SENSOR_CONSTRAINTS" || n.text == "ENVIRONMENT TOPOLOGY");
}

// The top-level conjuncts of a line, left to right.
void conjuncts(const LtlNode& n, std::vector<const LtlNode*>& out) {
    if (n.op != LtlOp::And) {
        out.push_back(&n);
        return;
    }
    for (const auto& c : n.children) conjuncts(c, out);
}

// k in `bit<k>` (decimal, no leading zeros), if `name` has that form.
std::optional<uint32_t> bit_index(std::string_view name, std::string_view prefix) {
    if (!name.starts_with(prefix) || name.size() == prefix.size() || name.size() > prefix.size() + 4) return {};
    const std::string_view digits = name.substr(prefix.size());
    if (digits.size() > 1 && digits[0] == '0') return {};
    uint32_t k = 0;
    for (const char c : digits) {
        if (c < '0' || c > '9') return {};
        k = k * 10 + static_cast<uint32_t>(c - '0');
    }
    return k;
}

// What a conjunct may contain where it stands.
struct Context {
    Side side = Side::Sys;
    Shape shape = Shape::Init;
    bool next = false;  // inside next()
};

class LtlTranslator {
public:
    LtlTranslator(const std::string& path, const Vocabulary& vocab, const Workspace& ws, Gr1Spec& spec)
        : path_(path), vocab_(vocab), ws_(ws), spec_(spec) {
        const uint32_t regions = spec_.variables[vocab_.location_var()].domain_size();
        regions_ = regions;
        width_ = std::max(1U, domain_bits(0, int64_t{regions} - 1));
    }

    void run(const std::vector<SpecLine>& lines) {
        const SpecLine* dashes = find_dashes(lines);
        if (const SpecLine* macro = sensor_bit_macro(lines)) add_sensor_bits(*macro);
        Side side = Side::Env;
        for (const auto& line : lines) {
            const std::string_view text = uncommented(line.text);
            if (text.empty()) continue;
            if (&line == dashes) {
                side = Side::Sys;
                continue;
            }
            if (is_dashes(text))
                Sentence(path_, line)
                    .fail(line.indent + 1, "a second line of dashes",
                          "one line of dashes separates the environment's formulas from the robot's; it is on "
                          "Spec line " +
                              std::to_string(dashes->number));
            translate_line(line, text, side);
        }
        warn_unused(vocab_, used_, spec_);
    }

private:
    const SpecLine* find_dashes(const std::vector<SpecLine>& lines) const {
        for (const auto& line : lines)
            if (is_dashes(uncommented(line.text))) return &line;
        const SpecLine* first = nullptr;
        for (const auto& line : lines)
            if (first == nullptr && !uncommented(line.text).empty()) first = &line;
        const std::string message = "no line of dashes ('--') separates the environment's formulas from the robot's";
        const std::string hint =
            "with 'parser: ltl' the assumptions come first, then a line '--', then the guarantees (either part may "
            "be empty)";
        if (first == nullptr) throw SourceError(SourcePos{path_, 0, 0}, message, hint);
        Sentence(path_, *first).fail(first->indent + 1, message, hint);
    }

    // The first line that uses a macro of the followed target, if any: its sensor bits are
    // made before any line is read, so that a formula may name them before the macro.
    static const SpecLine* sensor_bit_macro(const std::vector<SpecLine>& lines) {
        for (const auto& line : lines) {
            const std::string_view t = uncommented(line.text);
            for (const std::string_view m :
                 {"FOLLOW_SENSOR_CONSTRAINTS", "ENVIRONMENT TOPOLOGY", "TARGET_IS_STATIONARY"})
                if (t.find(m) != std::string_view::npos) return &line;
        }
        return nullptr;
    }

    // sbit0, sbit1, ...: the declared sensors, or new ones (as LTLMoP adds them).
    void add_sensor_bits(const SpecLine& where) {
        const Sentence s(path_, where);
        std::string added;
        for (uint32_t k = 0; k < width_; ++k) {
            const std::string name = "sbit" + std::to_string(k);
            if (const Prop* p = vocab_.find(name)) {
                if (p->kind != PropKind::Sensor)
                    s.fail(where.indent + 1,
                           "the macros of the followed target need a sensor '" + name + "', but '" + name + "' is " +
                               (p->kind == PropKind::Action ? "an " : "a ") + std::string(kind_name(p->kind)),
                           "rename it");
                sensor_bits_.push_back(p->var);
                continue;
            }
            Variable v = Variable::boolean(name, Player::Env, VarRole::Sensor);
            v.declared_at = s.pos(where.indent + 1);
            sensor_bits_.push_back(spec_.add_variable(std::move(v)));
            added_bits_.emplace(name, sensor_bits_.back());
            added += (added.empty() ? "" : ", ") + name;
        }
        for (const uint32_t v : sensor_bits_) used_.insert(v);
        if (!added.empty())
            spec_.warnings.push_back(s.pos(where.indent + 1).to_string() + ": warning: the sensors " + added +
                                     " (the followed target's region bits) are added, as LTLMoP adds them");
    }

    void translate_line(const SpecLine& line, std::string_view text, Side side) {
        const Sentence s(path_, line);
        sentence_ = &s;
        text_ = std::string(text);
        index_ = 0;
        const LtlNode root = parse_ltl_line(text, line.indent + 1, s, spec_.warnings);
        std::vector<const LtlNode*> parts;
        conjuncts(root, parts);
        for (const LtlNode* c : parts) conjunct(*c, side);
        sentence_ = nullptr;
    }

    void conjunct(const LtlNode& n, Side side) {
        if (is_follow_macro(n)) return follow_target(n, side);
        if (n.op == LtlOp::Eventually)
            fail(n, "'<>' alone is not GR(1)", "a goal is written []<>(...) and a safety [](...)");
        if (n.op != LtlOp::Always) return emit(part_of(side, Shape::Init), convert(n, {side, Shape::Init}), n);
        const LtlNode& body = n.children[0];
        if (body.op == LtlOp::Eventually)
            return emit(part_of(side, Shape::Goal), convert(body.children[0], {side, Shape::Goal}), n);
        emit(part_of(side, Shape::Trans), convert(body, {side, Shape::Trans}), n);
    }

    Formula convert(const LtlNode& n, const Context& c) {
        switch (n.op) {
            case LtlOp::Constant: return Formula::constant(n.value);
            case LtlOp::Name: return atom(n, c);
            case LtlOp::Not: return !convert(n.children[0], c);
            case LtlOp::Next: return next(n, c);
            case LtlOp::Always:
            case LtlOp::Eventually:
                fail(n, "'" + n.text + "' inside a formula is not GR(1)",
                     "[] and []<> may only start a conjunct: [] f is a safety, []<> f a goal");
            default: return junction(n, c);
        }
    }

    Formula junction(const LtlNode& n, const Context& c) {
        if (n.op == LtlOp::And) return conjunction(n, c);
        std::vector<Formula> fs;
        for (const auto& child : n.children) fs.push_back(convert(child, c));
        if (n.op == LtlOp::Or) return Formula::disj(std::move(fs));
        Formula f = fs[0];
        for (size_t i = 1; i < fs.size(); ++i)
            f = n.op == LtlOp::Xor       ? Formula::exclusive_or(f, fs[i])
                : n.op == LtlOp::Implies ? Formula::implies(f, fs[i])
                                         : Formula::iff(f, fs[i]);
        return f;
    }

    // The region bits among the operands (`!s.bit0 & s.bit1`) become the regions whose code
    // has those bits, so that a code reads as its region.
    Formula conjunction(const LtlNode& n, const Context& c) {
        std::vector<Formula> fs;
        std::vector<char> allowed(regions_, 1);
        bool bits = false;
        for (const auto& child : n.children) {
            const LtlNode& name = child.op == LtlOp::Not ? child.children[0] : child;
            const std::optional<uint32_t> k = name.op == LtlOp::Name ? region_bit_of(name.text) : std::nullopt;
            if (!k) {
                fs.push_back(convert(child, c));
                continue;
            }
            robot_next(name, c);
            bits = true;
            for (uint32_t i = 0; i < regions_; ++i)
                if (has_bit(i, *k) == (child.op == LtlOp::Not)) allowed[i] = 0;
        }
        if (bits) fs.push_back(regions_where(allowed, c.next));
        return Formula::conj(std::move(fs));
    }

    // k when `name` is s.bit<k>, a region bit (and no proposition of that name).
    [[nodiscard]] std::optional<uint32_t> region_bit_of(std::string_view name) const {
        if (!name.starts_with("s.") || vocab_.find(name.substr(2)) != nullptr) return std::nullopt;
        const auto k = bit_index(name.substr(2), "bit");
        return k && *k < width_ ? k : std::nullopt;
    }

    [[nodiscard]] bool has_bit(uint32_t region, uint32_t k) const { return ((region >> (width_ - 1 - k)) & 1U) != 0; }

    // `region = i | ...` over the regions marked in `allowed`.
    [[nodiscard]] Formula regions_where(const std::vector<char>& allowed, bool next) const {
        std::vector<Formula> fs;
        for (uint32_t i = 0; i < regions_; ++i)
            if (allowed[i] != 0) fs.push_back(Formula::equals({vocab_.location_var(), next}, static_cast<int32_t>(i)));
        return Formula::disj(std::move(fs));
    }

    Formula next(const LtlNode& n, const Context& c) {
        if (c.shape != Shape::Trans)
            fail(n,
                 std::string("'next' cannot be used in ") +
                     (c.shape == Shape::Init ? "an initial condition" : "a goal ([]<>)"),
                 "next() may only be used inside [] (a safety)");
        if (c.next) fail(n, "'next' inside 'next'", "a safety relates this step to the next one only");
        Context inner = c;
        inner.next = true;
        return convert(n.children[0], inner);
    }

    Formula atom(const LtlNode& n, const Context& c) {
        if (is_follow_macro(n))
            fail(n, "'" + n.text + "' must be a conjunct of its own",
                 "write it on a line of its own in the environment's part");
        if (n.text == "STAY_THERE") return stay_macro(n, c);
        if (n.text == "TARGET_IS_STATIONARY") return stationary_macro(n, c);
        const std::string_view name = n.text;
        const bool env_prefix = name.starts_with("e.");
        const bool sys_prefix = name.starts_with("s.");
        const std::string rest(env_prefix || sys_prefix ? name.substr(2) : name);
        if (rest.empty() || rest.find('.') != std::string::npos)
            fail(n, "'" + printable(name) + "' is not a proposition",
                 "propositions are e.<sensor>, s.<action or custom proposition>, and regions (bare or s.<region>)");
        if (env_prefix) return sensor(n, rest, c);
        return robot(n, rest, sys_prefix, c);
    }

    Formula sensor(const LtlNode& n, const std::string& name, const Context& c) {
        if (const auto bit = added_bits_.find(name); bit != added_bits_.end())
            return Formula::atom({bit->second, c.next});
        const Prop* p = vocab_.find(name);
        if (p != nullptr && p->kind == PropKind::Sensor) {
            used_.insert(p->var);
            return vocab_.formula(*p, c.next);
        }
        if (p != nullptr && p->kind == PropKind::Region)
            fail(n, "'" + name + "' is a region, not a sensor", "write " + name + " or s." + name);
        if (p != nullptr)
            fail(n, "'" + name + "' is the robot's " + std::string(kind_name(p->kind)) + ", not a sensor",
                 "write s." + name);
        unknown(n);
    }

    Formula robot(const LtlNode& n, const std::string& name, bool prefixed, const Context& c) {
        const Prop* p = vocab_.find(name);
        if (p != nullptr && p->kind == PropKind::Sensor) fail(n, "'" + name + "' is a sensor", "write e." + name);
        if (p != nullptr && !prefixed && p->kind != PropKind::Region)
            fail(n,
                 "'" + name + "' is " + (p->kind == PropKind::Action ? "an " : "a ") + std::string(kind_name(p->kind)) +
                     ": write s." + name,
                 "only regions may be written without a prefix");
        if (p != nullptr) {
            robot_next(n, c);
            used_.insert(p->var);
            return vocab_.formula(*p, c.next);
        }
        if (const auto k = bit_index(name, "bit"); k && *k < width_) {
            if (!prefixed) fail(n, "the region bit '" + name + "' must be written s." + name);
            robot_next(n, c);
            return region_bit(*k, c.next);
        }
        unknown(n);
    }

    // The robot moves after the environment: an assumption cannot read its next value.
    void robot_next(const LtlNode& n, const Context& c) const {
        if (c.next && c.side == Side::Env)
            fail(n, "'" + n.text + "' is the robot's, so an environment assumption cannot read its next value",
                 "the environment moves first; read it at the current step, or move the formula below the '--'");
    }

    Formula stay_macro(const LtlNode& n, const Context& c) {
        if (c.shape != Shape::Trans || c.next)
            fail(n, "STAY_THERE refers to the next step, so it may only be used inside [] (and not in next())");
        if (c.side == Side::Env)
            fail(n, "STAY_THERE is the robot's next move, so an environment assumption cannot use it",
                 "move the formula below the '--'");
        return vocab_.stay();
    }

    Formula stationary_macro(const LtlNode& n, const Context& c) {
        if (c.shape != Shape::Trans || c.next)
            fail(n,
                 "TARGET_IS_STATIONARY refers to the next step, so it may only be used inside [] (and not in "
                 "next())");
        if (sensor_bits_.empty()) add_sensor_bits(sentence_->line());
        std::vector<Formula> same;
        for (const uint32_t v : sensor_bits_)
            same.push_back(Formula::iff(Formula::atom({v, true}), Formula::atom({v, false})));
        return Formula::conj(std::move(same));
    }

    // s.bit<k>: the regions whose index has bit k set (bit 0 the most significant).
    [[nodiscard]] Formula region_bit(uint32_t k, bool next) const {
        std::vector<char> allowed(regions_);
        for (uint32_t i = 0; i < regions_; ++i) allowed[i] = has_bit(i, k) ? 1 : 0;
        return regions_where(allowed, next);
    }

    // Region i encoded on the sensor bits.
    Formula sensor_code(uint32_t i, bool next) const {
        std::vector<Formula> bits;
        for (uint32_t k = 0; k < width_; ++k) {
            const Formula b = Formula::atom({sensor_bits_[k], next});
            bits.push_back(has_bit(i, k) ? b : !b);
        }
        return Formula::conj(std::move(bits));
    }

    // FOLLOW_SENSOR_CONSTRAINTS: from the target's region it stays or moves to a neighbour;
    // its bits always encode a region (when not every code is one).
    void follow_target(const LtlNode& n, Side side) {
        if (sensor_bits_.empty()) add_sensor_bits(sentence_->line());
        for (uint32_t i = 0; i < regions_; ++i) {
            std::vector<Formula> to{sensor_code(i, true)};
            for (const uint32_t j : ws_.neighbours(i)) to.push_back(sensor_code(j, true));
            emit(part_of(side, Shape::Trans), Formula::implies(sensor_code(i, false), Formula::disj(std::move(to))), n);
        }
        if (regions_ == (1U << width_)) return;
        std::vector<Formula> valid;
        for (uint32_t i = 0; i < regions_; ++i) valid.push_back(sensor_code(i, false));
        emit(part_of(side, Shape::Trans), Formula::disj(valid), n);
        emit(part_of(side, Shape::Init), Formula::disj(std::move(valid)), n);
    }

    [[noreturn]] void unknown(const LtlNode& n) const {
        const std::string_view full = n.text;
        const std::string bare(full.starts_with("e.") || full.starts_with("s.") ? full.substr(2) : full);
        if (const auto why = vocab_.unusable(bare)) fail(n, "'" + bare + "' " + why->what, why->hint);
        if (full == "X" || full == "G" || full == "F")
            fail(n, "unknown proposition '" + std::string(full) + "'",
                 "LTLMoP's LTL writes next(...) for X, [] for G and <> for F");
        std::vector<std::string> known;
        for (const auto& name : vocab_.names()) {
            const Prop* p = vocab_.find(name);
            known.push_back(p->kind == PropKind::Sensor   ? "e." + name
                            : p->kind == PropKind::Region ? name
                                                          : "s." + name);
        }
        const std::string near = nearest_name(std::string(full), known);
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        fail(n, "unknown proposition '" + printable(full) + "'",
             !near.empty() ? "did you mean '" + near + "'?" : "the known propositions are " + printable(list, 300));
    }

    void emit(Part part, Formula f, const LtlNode& at) {
        Provenance p;
        p.part = part;
        p.origin = Origin::User;
        p.pos = sentence_->pos(at.start);
        p.sentence = text_;
        p.index = index_++;
        spec_.part(part).push_back(Conjunct{std::move(f), std::move(p)});
    }

    [[noreturn]] void fail(const LtlNode& n, const std::string& message, const std::string& hint = {}) const {
        sentence_->fail(n.column, message, hint);
    }

    const std::string& path_;
    const Vocabulary& vocab_;
    const Workspace& ws_;
    Gr1Spec& spec_;
    uint32_t regions_ = 0;
    uint32_t width_ = 1;                          // bits of LTLMoP's region encoding
    std::vector<uint32_t> sensor_bits_;           // sbit0, sbit1, ... when a macro needs them
    std::map<std::string, uint32_t> added_bits_;  // those the spec did not declare
    std::set<uint32_t> used_;

    // The line being translated.
    const Sentence* sentence_ = nullptr;
    std::string text_;
    uint32_t index_ = 0;
};

}  // namespace

void translate_ltl(const std::vector<SpecLine>& lines, const std::string& path, const Vocabulary& vocab,
                   const Workspace& workspace, Gr1Spec& spec) {
    LtlTranslator(path, vocab, workspace, spec).run(lines);
}

}  // namespace gr1x::ltlmop
