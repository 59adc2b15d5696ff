// The game engine of `gr1x play`, in the spirit of LTLMoP's Mopsy: the user plays the robot
// against the environment's counterstrategy of an unrealizable specification (Definition 1
// of Raman & Kress-Gazit: the environment's inputs come from the counterstrategy), or the
// environment against the synthesized controller of a realizable one.
//
// The engine knows nothing about terminals: it holds the current state, lists the legal
// moves, and applies a move typed by the user (a number or `region=r2 camera=1`), accepting
// it or refusing it with the sentences it breaks (the conjuncts of the player's safety that
// are false on the chosen transition, each with its provenance: a one-step set of the
// conflicting sentences). The game ends when the robot is trapped (deadlock: no legal move;
// livelock: the same situation comes back again and again with the goal never reached), when
// the robot has reached all its goals against the user, or after a number of turns.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "explain/move_parser.h"
#include "solver/solve.h"
#include "spec/gr1_spec.h"

namespace gr1x {

enum class PlayRole : uint8_t { Robot, Environment };
std::string_view play_role_name(PlayRole r);  // "robot", "environment"

struct PlayOptions {
    SolveOptions solve;            // limits and progress
    std::optional<PlayRole> role;  // default: robot when unrealizable, environment when realizable
    uint32_t max_turns = 100;      // the game ends after this many accepted moves
    uint32_t repeat_limit = 3;     // robot: meeting one situation this many times ends the game (livelock)
};

// A legal move: the state after it, and how the user may type it.
struct PlayMove {
    Valuation next;    // robot: (the environment's input, the robot's reply); environment: (input, controller's reply)
    std::string text;  // the player's variables, e.g. "region=r2 camera=1"
};

// What became of a move the user typed.
struct MoveVerdict {
    bool accepted = false;
    std::string move;                     // the move understood (canonical text), when it could be read
    std::vector<std::string> problems;    // why it was not understood or not accepted, in words
    std::vector<uint32_t> violated;       // conjuncts of the player's safety part false on the chosen move
    std::vector<uint32_t> goals_reached;  // system goals that hold after an accepted move
};

enum class EndKind : uint8_t {
    Deadlock,          // the robot has no legal move
    Livelock,          // the robot came back to the same situation repeat_limit times
    TurnLimit,         // max_turns accepted moves
    GoalsReached,      // environment role: the robot reached every goal against the user
    EnvironmentStuck,  // environment role: the assumptions allow the environment no input
    NoStart,           // robot role: the environment wins before the first move
};
std::string_view end_kind_name(EndKind k);

struct Ending {
    EndKind kind = EndKind::TurnLimit;
    std::vector<std::string> lines;   // what to tell the player
    std::vector<uint32_t> colliding;  // deadlock: the SysTrans conjuncts that together forbid every reply
};

class PlayEngine {
public:
    // Solves `spec`; throws std::invalid_argument when `options.role` is not playable (the
    // robot on a realizable spec has no counterstrategy to face, the environment on an
    // unrealizable one no controller), and ResourceLimit like solve(). With `budget` (which
    // must outlive the engine), the solve and the deadlock's query at the end run within it,
    // and the machine played against stays held there.
    PlayEngine(Gr1Spec spec, const PlayOptions& options, ResourceBudget* budget = nullptr);

    [[nodiscard]] PlayRole role() const { return role_; }
    [[nodiscard]] bool realizable() const { return realizable_; }
    [[nodiscard]] const Gr1Spec& spec() const { return spec_; }
    [[nodiscard]] uint32_t turn() const { return turn_; }  // accepted moves so far
    [[nodiscard]] const Valuation& state() const;
    // Robot role: the input the environment has chosen for this turn (the robot answers it).
    [[nodiscard]] std::optional<Valuation> pending_input() const;
    // Robot role: the system goal the counterstrategy prevents here (none in a safety trap);
    // environment role: the goal the controller pursues.
    [[nodiscard]] std::optional<uint32_t> goal() const;
    [[nodiscard]] bool steering_to_deadlock() const { return safety_trap_; }
    [[nodiscard]] const std::vector<PlayMove>& legal_moves() const { return moves_; }
    [[nodiscard]] const std::optional<Ending>& ending() const { return ending_; }

    // A 1-based number of legal_moves(), or assignments `var=value` (also `var`, `!var`,
    // `not var` for Booleans, and a bare region name) of the player's variables; variables
    // left out are completed from the legal moves (or, for a refused move, in the way that
    // breaks the fewest sentences). No effect once the game has ended.
    MoveVerdict apply(std::string_view text);

private:
    void enter(uint32_t node);
    void list_moves();
    void check_end();
    [[nodiscard]] MoveVerdict accept(size_t index);
    [[nodiscard]] MoveVerdict refuse(const Assignment& assigned, std::string move) const;
    [[nodiscard]] std::vector<uint32_t> violated(const Valuation& next) const;
    [[nodiscard]] std::vector<uint32_t> player_vars() const;
    void end_deadlock();
    void end_livelock();
    void end_turn_limit();

    Gr1Spec spec_;
    PlayRole role_ = PlayRole::Robot;
    bool realizable_ = false;
    bool safety_trap_ = false;  // the counterstrategy of the safety game (every play ends in a deadlock)
    PlayOptions options_;
    ResourceBudget* budget_;
    std::optional<Counterstrategy> cs_;
    std::optional<Strategy> strategy_;
    uint32_t node_ = 0;
    bool started_ = false;
    uint32_t turn_ = 0;
    std::map<uint32_t, uint32_t> visits_;
    std::vector<uint32_t> history_;  // nodes entered, in order
    std::vector<bool> goals_seen_;   // environment role: system goals the robot reached
    std::vector<PlayMove> moves_;
    std::vector<uint32_t> move_node_;  // node of each legal move
    std::optional<Ending> ending_;
};

}  // namespace gr1x
