#include "explain/play_text.h"

#include <set>
#include <sstream>

#include "explain/sentence_words.h"

namespace gr1x {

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
            out << "the environment now senses: " << assignment_text(spec, *x, player_variables(spec, Player::Env))
                << "\n";
    } else if (j) {
        out << "goal:  the robot is heading for " << goal_words(spec, *j) << "\n";
    }
    out << "legal moves:\n";
    const std::optional<uint32_t> loc = spec.location_variable();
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
            out << "the robot answers: " << assignment_text(spec, game.state(), player_variables(spec, Player::Sys))
                << "\n";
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
