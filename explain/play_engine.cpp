#include "explain/play_engine.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>
#include <stdexcept>

#include "explain/deadlock_core.h"
#include "explain/explanation.h"
#include "explain/sentence_words.h"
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

bool goal_holds(const Formula& g, const Valuation& prev, const Valuation& next) {
    return g.has_next() ? holds(g, prev, next) : holds(g, next, next);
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

PlayEngine::PlayEngine(Gr1Spec spec, const PlayOptions& options, ResourceBudget* budget)
    : spec_(std::move(spec)), options_(options), budget_(budget) {
    SolveOptions so = options.solve;
    so.strategy = true;  // the environment role plays against the controller
    SolveResult r = solve_for_explanation(spec_, so, budget);
    if (budget != nullptr && r.strategy) budget->hold(bytes_of(*r.strategy));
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
    // The counterstrategy `gr1x explain` explains: for a deadlock the safety game's, which
    // drives every play into a deadlock (the full game's may prefer a livelock).
    safety_trap_ = r.diagnosis && r.diagnosis->failure == Failure::Deadlock;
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
    return player_variables(spec_, role_ == PlayRole::Robot ? Player::Sys : Player::Env);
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
    e.colliding =
        in_phase(
            [] { return std::string("the deadlock's query at the end of the game"); },
            [&] { return deadlock_mus(spec_, n.state, n.input, cs_->omits_lost_replies, std::nullopt, {}, budget_); })
            .safety;
    e.lines.push_back("The robot is trapped (deadlock): no move is legal.");
    e.lines.push_back("now:   " + situation_text(spec_, n.state));
    e.lines.push_back("the environment senses: " +
                      assignment_text(spec_, n.input, player_variables(spec_, Player::Env)));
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
    const std::optional<uint32_t> loc = spec_.location_variable();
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

MoveVerdict PlayEngine::refuse(const Assignment& assigned, std::string move) const {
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
    const std::vector<std::string> toks = move_tokens(text);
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

}  // namespace gr1x
