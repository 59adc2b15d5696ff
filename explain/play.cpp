#include "explain/play.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>
#include <stdexcept>

#include "encoder/mus.h"
#include "encoder/unroll.h"
#include "spec/text_file.h"

namespace gr1x {

std::string_view play_role_name(PlayRole r) { return r == PlayRole::Robot ? "robot" : "environment"; }

std::string_view end_kind_name(EndKind k) {
    switch (k) {
        case EndKind::Deadlock: return "deadlock";
        case EndKind::Livelock: return "livelock";
        case EndKind::TurnLimit: return "turn limit";
        case EndKind::GoalsReached: return "goals reached";
        case EndKind::EnvironmentStuck: return "environment stuck";
        case EndKind::NoStart: return "no start";
    }
    return "?";
}

namespace {

using Assignment = std::vector<std::pair<uint32_t, int32_t>>;

// The variables of one player, the region first: it is what a move is mostly about.
std::vector<uint32_t> vars_of(const Gr1Spec& spec, Player p) {
    std::vector<uint32_t> out;
    for (uint32_t k = 0; k < spec.variables.size(); ++k)
        if (spec.variables[k].player == p) out.push_back(k);
    std::stable_partition(out.begin(), out.end(),
                          [&](uint32_t k) { return spec.variables[k].role == VarRole::Location; });
    return out;
}

bool holds(const Formula& f, const Valuation& cur, const Valuation& nxt) {
    return evaluate(f, [&](VarRef r) { return r.next ? nxt[r.var] : cur[r.var]; });
}

std::string lower(std::string_view s) {
    std::string out(s);
    for (char& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return out;
}

std::string assignment_text(const Gr1Spec& spec, const Valuation& v, const std::vector<uint32_t>& vars) {
    std::vector<std::string> parts;
    for (const uint32_t k : vars) parts.push_back(spec.variables[k].name + "=" + spec.variables[k].value_name(v[k]));
    return join(parts, " ");
}

std::optional<uint32_t> location_var(const Gr1Spec& spec) {
    for (uint32_t k = 0; k < spec.variables.size(); ++k)
        if (spec.variables[k].role == VarRole::Location) return k;
    return std::nullopt;
}

std::string goal_words(const Gr1Spec& spec, uint32_t j) {
    const auto& goals = spec.part(Part::SysGoals);
    if (j >= goals.size()) return "its goal";
    const Provenance& p = goals[j].provenance;
    if (p.origin == Origin::User && p.pos.line > 0)
        return "'" + p.sentence + "' (line " + std::to_string(p.pos.line) + ")";
    return "'" + to_string(goals[j].formula, spec.variables) + "'";
}

bool goal_holds(const Formula& g, const Valuation& prev, const Valuation& next) {
    return g.has_next() ? holds(g, prev, next) : holds(g, next, next);
}

std::optional<int32_t> parse_value(const Variable& var, const std::string& text) {
    if (var.type == VarType::Boolean) {
        const std::string t = lower(text);
        if (t == "1" || t == "true" || t == "on" || t == "yes") return 1;
        if (t == "0" || t == "false" || t == "off" || t == "no") return 0;
        return std::nullopt;
    }
    if (var.type == VarType::Enum)
        if (auto v = var.value_of(text)) return v;
    try {
        size_t used = 0;
        const int v = std::stoi(text, &used);
        if (used == text.size() && var.contains(v)) return v;
    } catch (const std::exception&) {
    }
    return std::nullopt;
}

// Words separated by blanks or commas; `region = r2` is one word.
std::vector<std::string> tokens_of(std::string_view raw) {
    std::string text;
    for (const char c : raw) {
        const bool blank = std::isspace(static_cast<unsigned char>(c)) != 0;
        if (blank && !text.empty() && text.back() == '=') continue;
        if (c == '=')
            while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back())) != 0) text.pop_back();
        text += c;
    }
    std::vector<std::string> out;
    std::string cur;
    for (const char c : text) {
        if (std::isspace(static_cast<unsigned char>(c)) != 0 || c == ',') {
            if (!cur.empty()) out.push_back(cur);
            cur.clear();
        } else {
            cur += c;
        }
    }
    if (!cur.empty()) out.push_back(cur);
    return out;
}

// Reads `var=value`, `var`, `!var`, `not var` and bare region names; problems in words.
class MoveParser {
public:
    MoveParser(const Gr1Spec& spec, Player player) : spec_(spec), player_(player), loc_(location_var(spec)) {}

    Assignment parse(std::string_view text, std::vector<std::string>& problems) const {
        Assignment out;
        const std::vector<std::string> toks = tokens_of(text);
        for (size_t k = 0; k < toks.size(); ++k) {
            std::string t = toks[k];
            bool negated = false;
            if (lower(t) == "not" && k + 1 < toks.size()) t = toks[++k], negated = true;
            if (t.size() > 1 && t[0] == '!') t = t.substr(1), negated = true;
            token(t, negated, out, problems);
        }
        return out;
    }

private:
    void token(const std::string& t, bool negated, Assignment& out, std::vector<std::string>& problems) const {
        const size_t eq = t.find('=');
        const std::string name = t.substr(0, eq);
        const std::optional<uint32_t> var = spec_.find_variable(name);
        if (!var && eq == std::string::npos && loc_) {
            if (auto r = spec_.variables[*loc_].value_of(name)) return assign(*loc_, *r, out, problems);
            if (auto parts = pieces_of_region(name)) return problems.push_back(*parts);
        }
        if (!var) return problems.push_back(unknown(name));
        const Variable& v = spec_.variables[*var];
        if (v.player != player_)
            return problems.push_back("'" + name + "' belongs to the " +
                                      (v.player == Player::Env ? "environment" : "robot") + ", not to you");
        if (eq == std::string::npos) {
            if (v.type != VarType::Boolean)
                return problems.push_back("say which value of '" + name + "', e.g. " + name + "=" + v.value_name(v.lo));
            return assign(*var, negated ? 0 : 1, out, problems);
        }
        const std::optional<int32_t> value = parse_value(v, t.substr(eq + 1));
        if (!value || negated) return problems.push_back("'" + t.substr(eq + 1) + "' is not a value of '" + name + "'");
        assign(*var, *value, out, problems);
    }

    static void assign(uint32_t var, int32_t value, Assignment& out, std::vector<std::string>& problems) {
        for (const auto& [v, x] : out)
            if (v == var && x != value) return problems.push_back("two values for the same variable");
        out.emplace_back(var, value);
    }

    // For a region of a decomposed map that has several pieces: which to name instead.
    [[nodiscard]] std::optional<std::string> pieces_of_region(const std::string& name) const {
        if (!spec_.workspace) return std::nullopt;
        const int32_t r = spec_.workspace->find_region(name);
        if (r < 0) return std::nullopt;
        std::vector<std::string> labels;
        for (const uint32_t p : spec_.workspace->regions[static_cast<size_t>(r)].pieces)
            labels.push_back(spec_.workspace->pieces[p].label);
        return "'" + name + "' is made of " + std::to_string(labels.size()) +
               " pieces of the map; say which: " + join(labels, ", ");
    }

    [[nodiscard]] std::string unknown(const std::string& name) const {
        std::vector<std::string> known;
        for (const Variable& v : spec_.variables)
            if (v.player == player_) known.push_back(v.name);
        if (loc_ && player_ == Player::Sys)
            known.insert(known.end(), spec_.variables[*loc_].labels.begin(), spec_.variables[*loc_].labels.end());
        const std::string near = nearest_name(name, known);
        return "unknown name '" + name + "'" + (near.empty() ? "" : " (did you mean '" + near + "'?)");
    }

    const Gr1Spec& spec_;
    Player player_;
    std::optional<uint32_t> loc_;
};

std::string ordinal(uint32_t n) {
    const uint32_t tens = n % 100;
    const char* suffix = tens >= 11 && tens <= 13 ? "th"
                         : n % 10 == 1            ? "st"
                         : n % 10 == 2            ? "nd"
                         : n % 10 == 3            ? "rd"
                                                  : "th";
    return std::to_string(n) + suffix;
}

bool agrees(const Valuation& v, const Assignment& a) {
    return std::all_of(a.begin(), a.end(), [&](const auto& p) { return v[p.first] == p.second; });
}

// The values of `vars` one after the other, the first being `start`'s; at most `limit`.
std::vector<Valuation> completions(const Gr1Spec& spec, const Valuation& start, const std::vector<uint32_t>& vars,
                                   size_t limit) {
    std::vector<Valuation> out{start};
    for (const uint32_t k : vars) {
        const Variable& var = spec.variables[k];
        std::vector<Valuation> grown;
        for (const Valuation& v : out) {
            grown.push_back(v);
            for (int32_t x = var.lo; x <= var.hi && grown.size() < limit; ++x) {
                if (x == v[k]) continue;
                grown.push_back(v);
                grown.back()[k] = x;
            }
        }
        out = std::move(grown);
    }
    return out;
}

}  // namespace

std::string describe_conjunct(const Gr1Spec& spec, Part part, uint32_t index) {
    const Conjunct& c = spec.part(part)[index];
    const Provenance& p = c.provenance;
    if (p.origin == Origin::Topology && spec.workspace) {
        const int32_t r = spec.workspace->find(p.region);
        if (r >= 0) return "the map: " + spec.workspace->moves_text(static_cast<uint32_t>(r));
        return "the map: from " + p.region + " the robot can only stay or move to a neighbour";
    }
    if (p.origin == Origin::User) {
        std::string where = p.pos.file.empty() ? "" : p.pos.file + ":";
        if (p.pos.line > 0) where += std::to_string(p.pos.line) + ":";
        return where + " " + (p.sentence.empty() ? to_string(c.formula, spec.variables) : p.sentence);
    }
    return "(generated) " + to_string(c.formula, spec.variables);
}

PlayEngine::PlayEngine(Gr1Spec spec, const PlayOptions& options) : spec_(std::move(spec)), options_(options) {
    SolveOptions so = options.solve;
    so.strategy = true;
    so.counterstrategy = true;
    so.diagnose = true;
    SolveResult r = solve(spec_, so);
    realizable_ = r.realizable;
    role_ = options.role.value_or(realizable_ ? PlayRole::Environment : PlayRole::Robot);
    if (role_ == PlayRole::Robot && realizable_)
        throw std::invalid_argument(
            "the specification is realizable: there is no counterstrategy to play the robot "
            "against (play the environment against the controller instead)");
    if (role_ == PlayRole::Environment && !realizable_)
        throw std::invalid_argument(
            "the specification is unrealizable: there is no controller to play the "
            "environment against (play the robot instead)");
    goals_seen_.assign(spec_.part(Part::SysGoals).size(), false);
    if (role_ == PlayRole::Environment) {
        strategy_ = std::move(r.strategy);
        if (!strategy_ || strategy_->initial.empty()) {
            ending_ = Ending{EndKind::EnvironmentStuck, {"No initial state: the environment cannot start."}, {}};
            return;
        }
        enter(strategy_->initial[0]);
        return;
    }
    if (r.diagnosis && r.diagnosis->failure == Failure::Deadlock) {
        // As `gr1x explain` does: the counterstrategy of the safety game drives every play
        // into a deadlock (the full game's may prefer a livelock).
        Gr1Spec safety = spec_;
        safety.part(Part::EnvGoals).clear();
        safety.part(Part::SysGoals).clear();
        SolveOptions ss = options.solve;
        ss.counterstrategy = true;
        SolveResult rs = solve(safety, ss);
        if (rs.counterstrategy && !rs.counterstrategy->initial.empty()) {
            r.counterstrategy = std::move(rs.counterstrategy);
            safety_trap_ = true;
        }
    }
    cs_ = std::move(r.counterstrategy);
    if (!cs_ || cs_->initial.empty()) {
        ending_ = Ending{EndKind::NoStart,
                         {"The robot cannot even start: some initial input of the environment leaves it no allowed "
                          "initial state."},
                         {}};
        return;
    }
    enter(cs_->initial[0]);
}

const Valuation& PlayEngine::state() const {
    static const Valuation kNone;
    if (cs_ && node_ < cs_->nodes.size()) return cs_->nodes[node_].state;
    if (strategy_ && node_ < strategy_->nodes.size()) return strategy_->nodes[node_].state;
    return kNone;
}

std::optional<Valuation> PlayEngine::pending_input() const {
    if (!cs_ || !started_) return std::nullopt;
    return cs_->nodes[node_].input;
}

std::optional<uint32_t> PlayEngine::goal() const {
    if (!started_ || spec_.part(Part::SysGoals).empty() || safety_trap_) return std::nullopt;
    return cs_ ? cs_->nodes[node_].sys_goal : strategy_->nodes[node_].goal;
}

std::vector<uint32_t> PlayEngine::player_vars() const {
    return vars_of(spec_, role_ == PlayRole::Robot ? Player::Sys : Player::Env);
}

void PlayEngine::enter(uint32_t node) {
    node_ = node;
    started_ = true;
    ++visits_[node];
    history_.push_back(node);
    list_moves();
    check_end();
}

void PlayEngine::list_moves() {
    moves_.clear();
    move_node_.clear();
    const std::vector<uint32_t>& succ = cs_ ? cs_->nodes[node_].successors : strategy_->nodes[node_].successors;
    for (const uint32_t s : succ) {
        moves_.push_back({cs_ ? cs_->nodes[s].state : strategy_->nodes[s].state, {}});
        move_node_.push_back(s);
    }
    // Memory variables are shown only when the others do not tell the moves apart.
    std::vector<uint32_t> shown, all = player_vars();
    for (const uint32_t k : all)
        if (spec_.variables[k].role != VarRole::Memory) shown.push_back(k);
    std::set<std::string> texts;
    for (PlayMove& m : moves_) texts.insert(m.text = assignment_text(spec_, m.next, shown));
    if (texts.size() < moves_.size())
        for (PlayMove& m : moves_) m.text = assignment_text(spec_, m.next, all);
}

void PlayEngine::check_end() {
    if (role_ == PlayRole::Robot) {
        if (moves_.empty()) return end_deadlock();
        if (visits_[node_] >= options_.repeat_limit) return end_livelock();
        if (turn_ >= options_.max_turns) return end_turn_limit();
        return;
    }
    if (moves_.empty()) {
        ending_ = Ending{EndKind::EnvironmentStuck,
                         {"The environment has no input its assumptions allow: it cannot go on, and the robot wins."},
                         {}};
        return;
    }
    const bool all_goals =
        !goals_seen_.empty() && std::all_of(goals_seen_.begin(), goals_seen_.end(), [](bool b) { return b; });
    if (all_goals) {
        std::vector<std::string> names;
        for (uint32_t j = 0; j < goals_seen_.size(); ++j) names.push_back(goal_words(spec_, j));
        ending_ = Ending{EndKind::GoalsReached,
                         {"The robot reached every goal against your moves (" + join(names, ", ") +
                          ") without breaking a sentence: its controller can go on like this forever."},
                         {}};
        return;
    }
    if (turn_ >= options_.max_turns) end_turn_limit();
}

void PlayEngine::end_deadlock() {
    Ending e{EndKind::Deadlock, {}, {}};
    const CounterNode& n = cs_->nodes[node_];
    const encoder::Unrolling u = encoder::unroll_deadlock(spec_, n.state, n.input);
    const encoder::MusResult mus = encoder::group_mus(u.encoding.cnf());
    if (mus.unsat) e.colliding = encoder::conjuncts_of(u.encoding.cnf(), mus.core);
    std::sort(e.colliding.begin(), e.colliding.end());
    e.lines.push_back("The robot is trapped (deadlock): no move is legal.");
    e.lines.push_back("now:   " + situation_text(spec_, n.state));
    e.lines.push_back("the environment senses: " + assignment_text(spec_, n.input, vars_of(spec_, Player::Env)));
    e.lines.push_back("and these sentences together forbid every move:");
    std::set<std::string> seen;
    for (const uint32_t k : e.colliding) {
        const std::string d = describe_conjunct(spec_, Part::SysTrans, k);
        if (seen.insert(d).second) e.lines.push_back("  " + d);
    }
    ending_ = std::move(e);
}

void PlayEngine::end_livelock() {
    const auto first = std::find(history_.begin(), history_.end(), node_);
    std::vector<std::string> regions;
    const std::optional<uint32_t> loc = location_var(spec_);
    for (auto it = first; it != history_.end() && loc; ++it) {
        const std::string r = spec_.value_words(*loc, cs_->nodes[*it].state[*loc]);
        if (std::find(regions.begin(), regions.end(), r) == regions.end()) regions.push_back(r);
    }
    const std::optional<uint32_t> j = goal();
    std::string line = "The robot is trapped (livelock): it is in the same situation for the " +
                       ordinal(visits_[node_]) + " time (" + situation_text(spec_, state()) +
                       "), and the environment's counterstrategy answers the same way each time, so the play can ";
    if (regions.size() == 1)
        line += "stay in " + regions[0] + " forever";
    else
        line += "go round " + join(regions, ", ") + " forever";
    line += j ? " and " + goal_words(spec_, *j) + " is never reached." : ".";
    ending_ = Ending{EndKind::Livelock, {line}, {}};
}

void PlayEngine::end_turn_limit() {
    std::string line = std::to_string(turn_) + " turns played. ";
    if (role_ == PlayRole::Robot) {
        const std::optional<uint32_t> j = goal();
        line += (j ? goal_words(spec_, *j) + " is still out of reach" : std::string("The robot is still held")) +
                ": the environment's counterstrategy can keep this up forever.";
    } else {
        std::vector<std::string> names;
        for (uint32_t k = 0; k < goals_seen_.size(); ++k)
            if (goals_seen_[k]) names.push_back(goal_words(spec_, k));
        line += "The controller answered every move legally; goals reached so far: " +
                (names.empty() ? std::string("none") : join(names, ", ")) + ".";
    }
    ending_ = Ending{EndKind::TurnLimit, {line}, {}};
}

std::vector<uint32_t> PlayEngine::violated(const Valuation& next) const {
    const Part part = role_ == PlayRole::Robot ? Part::SysTrans : Part::EnvTrans;
    std::vector<uint32_t> out;
    const auto& cs = spec_.part(part);
    for (uint32_t k = 0; k < cs.size(); ++k)
        if (!holds(cs[k].formula, state(), next)) out.push_back(k);
    return out;
}

MoveVerdict PlayEngine::accept(size_t index) {
    MoveVerdict v;
    v.accepted = true;
    v.move = moves_[index].text;
    const Valuation prev = state();
    const Valuation after = moves_[index].next;
    const uint32_t next = move_node_[index];
    const auto& goals = spec_.part(Part::SysGoals);
    for (uint32_t j = 0; j < goals.size(); ++j)
        if (goal_holds(goals[j].formula, prev, after)) v.goals_reached.push_back(j);
    for (const uint32_t j : v.goals_reached) goals_seen_[j] = true;
    ++turn_;
    enter(next);
    return v;
}

MoveVerdict PlayEngine::refuse(Assignment assigned, std::string move) const {
    MoveVerdict v;
    v.move = std::move(move);
    Valuation start = state();
    if (cs_)
        for (uint32_t k = 0; k < spec_.variables.size(); ++k)
            if (spec_.variables[k].player == Player::Env) start[k] = cs_->nodes[node_].input[k];
    for (const auto& [k, x] : assigned) start[k] = x;
    std::vector<uint32_t> free;
    for (const uint32_t k : player_vars())
        if (std::none_of(assigned.begin(), assigned.end(), [&](const auto& p) { return p.first == k; }))
            free.push_back(k);
    std::optional<std::pair<Valuation, std::vector<uint32_t>>> best;
    for (const Valuation& c : completions(spec_, start, free, 4096)) {
        std::vector<uint32_t> bad = violated(c);
        if (!best || bad.size() < best->second.size()) best.emplace(c, std::move(bad));
    }
    v.move = assignment_text(spec_, best->first, player_vars());
    v.violated = best->second;
    if (v.violated.empty())
        v.problems.push_back("this move breaks no sentence, but the " +
                             std::string(cs_ ? "counterstrategy" : "controller") +
                             " has no successor for it (internal inconsistency)");
    return v;
}

MoveVerdict PlayEngine::apply(std::string_view text) {
    MoveVerdict v;
    if (ending_) {
        v.problems.push_back("the game is over");
        return v;
    }
    const std::vector<std::string> toks = tokens_of(text);
    if (toks.empty()) {
        v.problems.push_back("type the number of a move, or a move such as region=r2");
        return v;
    }
    if (toks.size() == 1 && std::all_of(toks[0].begin(), toks[0].end(),
                                        [](char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; })) {
        const unsigned long n = toks[0].size() > 6 ? 0 : std::stoul(toks[0]);
        if (n >= 1 && n <= moves_.size()) return accept(n - 1);
        v.problems.push_back("there is no move " + toks[0] + " (choose 1 to " + std::to_string(moves_.size()) + ")");
        return v;
    }
    const MoveParser parser(spec_, role_ == PlayRole::Robot ? Player::Sys : Player::Env);
    const Assignment a = parser.parse(text, v.problems);
    if (!v.problems.empty()) return v;
    std::vector<size_t> match;
    for (size_t k = 0; k < moves_.size(); ++k)
        if (agrees(moves_[k].next, a)) match.push_back(k);
    if (match.size() > 1) {
        // Variables left out keep their current values, when that singles out one move.
        std::vector<size_t> keep;
        for (const size_t k : match) {
            bool same = true;
            for (const uint32_t var : player_vars())
                if (std::none_of(a.begin(), a.end(), [&](const auto& p) { return p.first == var; }))
                    same = same && moves_[k].next[var] == state()[var];
            if (same) keep.push_back(k);
        }
        if (keep.size() == 1) match = keep;
    }
    if (match.size() == 1) return accept(match[0]);
    if (match.empty()) return refuse(a, std::string(text));
    std::vector<std::string> numbers;
    for (const size_t k : match) numbers.push_back(std::to_string(k + 1));
    v.problems.push_back("several legal moves match (" + join(numbers, ", ") + "): say more, or type a number");
    return v;
}

std::string situation_text(const Gr1Spec& spec, const Valuation& v) {
    std::vector<std::string> where, sensors, actions, memory, outputs;
    for (uint32_t k = 0; k < spec.variables.size(); ++k) {
        const Variable& var = spec.variables[k];
        const std::string a = var.name + "=" + var.value_name(v[k]);
        if (var.role == VarRole::Location)
            where.push_back(a);
        else if (var.player == Player::Env)
            sensors.push_back(a);
        else if (var.role == VarRole::Action)
            actions.push_back(a);
        else if (var.role == VarRole::Custom || var.role == VarRole::Memory)
            memory.push_back(a);
        else
            outputs.push_back(a);
    }
    std::vector<std::string> parts;
    if (!where.empty()) parts.push_back(join(where, " "));
    if (!sensors.empty()) parts.push_back("sensors: " + join(sensors, " "));
    if (!actions.empty()) parts.push_back("actions: " + join(actions, " "));
    if (!memory.empty()) parts.push_back("memory: " + join(memory, " "));
    if (!outputs.empty()) parts.push_back("outputs: " + join(outputs, " "));
    return join(parts, " | ");
}

std::string turn_text(const PlayEngine& game) {
    const Gr1Spec& spec = game.spec();
    std::ostringstream out;
    out << "--- turn " << game.turn() + 1 << " (you are the " << play_role_name(game.role()) << ") ---\n";
    out << "now:   " << situation_text(spec, game.state()) << "\n";
    const std::optional<uint32_t> j = game.goal();
    if (game.role() == PlayRole::Robot) {
        if (game.steering_to_deadlock())
            out << "goal:  the environment is steering you into a deadlock\n";
        else if (j)
            out << "goal:  reach " << goal_words(spec, *j) << "; the environment is preventing it\n";
        if (auto x = game.pending_input())
            out << "the environment now senses: " << assignment_text(spec, *x, vars_of(spec, Player::Env)) << "\n";
    } else if (j) {
        out << "goal:  the robot is heading for " << goal_words(spec, *j) << "\n";
    }
    out << "legal moves:\n";
    const std::optional<uint32_t> loc = location_var(spec);
    for (size_t k = 0; k < game.legal_moves().size(); ++k) {
        const PlayMove& m = game.legal_moves()[k];
        const bool stay = game.role() == PlayRole::Robot && loc && m.next[*loc] == game.state()[*loc];
        out << "  " << k + 1 << ") " << m.text << (stay ? "  (stay)" : "") << "\n";
    }
    return out.str();
}

std::string verdict_text(const PlayEngine& game, const MoveVerdict& v) {
    const Gr1Spec& spec = game.spec();
    std::ostringstream out;
    if (v.accepted) {
        out << (game.role() == PlayRole::Robot ? "you move: " : "you set the inputs: ") << v.move << "\n";
        if (game.role() == PlayRole::Environment)
            out << "the robot answers: " << assignment_text(spec, game.state(), vars_of(spec, Player::Sys)) << "\n";
        for (const uint32_t j : v.goals_reached) out << "goal reached: " << goal_words(spec, j) << "\n";
        return out.str();
    }
    if (!v.violated.empty()) {
        out << "refused: " << v.move << " breaks\n";
        std::set<std::string> seen;
        const Part part = game.role() == PlayRole::Robot ? Part::SysTrans : Part::EnvTrans;
        for (const uint32_t k : v.violated) {
            const std::string d = describe_conjunct(spec, part, k);
            if (seen.insert(d).second) out << "  " << d << "\n";
        }
    }
    for (const auto& p : v.problems) out << (v.violated.empty() ? "not accepted: " : "  note: ") << p << "\n";
    return out.str();
}

std::string ending_text(const Ending& e) {
    std::string s = "*** game over (" + std::string(end_kind_name(e.kind)) + ") ***\n";
    for (const auto& l : e.lines) s += l + "\n";
    return s;
}

}  // namespace gr1x
