// gr1x play: a terminal game in the spirit of LTLMoP's Mopsy. The user plays the robot
// against the environment's counterstrategy (unrealizable specs) or the environment against
// the synthesized controller (realizable ones); the game logic is explain/play_engine.h, its text explain/play_text.h.
#include <unistd.h>

#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>

#include "cli/common.h"
#include "explain/explanation.h"
#include "explain/play_engine.h"
#include "explain/play_text.h"
#include "explain/report.h"

namespace gr1x::cli {

namespace {

struct PlayCli {
    CommonOptions common;
    std::string script;
    std::string role;  // "", "robot", "environment"
    uint32_t max_turns = 100;
    uint32_t repeats = 3;
};

// Lines of the script file (echoed after the prompt) or of standard input.
class MoveSource {
public:
    explicit MoveSource(const std::string& script) {
        if (script.empty()) return;
        file_.emplace(script);
        if (!*file_) throw SourceError(SourcePos{script, 0, 0}, "cannot read this move script");
    }
    // The next line, or nullopt at the end. Script lines that are blank or start with '#'
    // are comments.
    std::optional<std::string> next() {
        std::string line;
        if (!file_) {
            if (!std::getline(std::cin, line)) return std::nullopt;
            return line;
        }
        while (std::getline(*file_, line)) {
            const size_t first = line.find_first_not_of(" \t\r");
            if (first == std::string::npos || line[first] == '#') continue;
            line = line.substr(first);
            while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
            std::cout << line << "\n";
            return line;
        }
        return std::nullopt;
    }
    [[nodiscard]] bool scripted() const { return file_.has_value(); }

private:
    std::optional<std::ifstream> file_;
};

std::string intro(const PlayEngine& game) {
    const std::string example =
        game.legal_moves().empty() ? std::string("region=r2 camera=1") : game.legal_moves().front().text;
    return std::string("gr1x play: the specification is ") + (game.realizable() ? "realizable" : "unrealizable") +
           ". You play the " + std::string(play_role_name(game.role())) +
           (game.role() == PlayRole::Robot ? "; the environment follows gr1x's counterstrategy (its winning plan)."
                                           : "; the robot follows the controller gr1x synthesized.") +
           "\nType the number of a move, or a move such as '" + example +
           "' (names you leave out are filled in), 'help' or 'quit'.\n";
}

constexpr const char* kHelp =
    "moves: a number from the list, or assignments of your variables: 'region=r2 camera=1', 'camera' (on),\n"
    "'!camera' or 'not camera' (off), or a region name alone. A move that breaks a sentence of the\n"
    "specification is refused, and the sentence is named. 'quit' ends the game.\n";

void print_explanation(const Gr1Spec& spec, const PlayCli& o, ResourceBudget& budget) {
    ExplainOptions eo;
    eo.solve = solve_options(o.common);
    const Explanation e = explain(spec, eo, &budget);
    clear_progress(eo.solve);
    std::cout << "\nWhy (gr1x explain):\n" << text_report(spec, e, isatty(STDOUT_FILENO) != 0);
}

// One turn: the board, the prompt, the user's line; false when the input ended or the user quit.
bool play_turn(PlayEngine& game, MoveSource& in) {
    std::cout << "\n" << turn_text(game);
    std::cout << "move> " << std::flush;
    const std::optional<std::string> line = in.next();
    if (!line) {
        std::cout << "\n(end of " << (in.scripted() ? "the script" : "input") << " before the end of the game)\n";
        return false;
    }
    if (*line == "quit" || *line == "q" || *line == "exit") return false;
    if (*line == "help" || *line == "?") {
        std::cout << kHelp;
        return true;
    }
    std::cout << verdict_text(game, game.apply(*line));
    return true;
}

int run(const PlayCli& o) {
    const Gr1Spec spec = load(o.common);
    PlayOptions po;
    po.solve = solve_options(o.common);
    if (o.role == "robot") po.role = PlayRole::Robot;
    if (o.role == "environment") po.role = PlayRole::Environment;
    po.max_turns = o.max_turns;
    po.repeat_limit = std::max<uint32_t>(o.repeats, 2);
    ResourceBudget budget(limits_of(po.solve));  // the game's machine, then the explanation beside it
    std::optional<PlayEngine> game;
    try {
        game.emplace(spec, po, &budget);
    } catch (const std::invalid_argument& e) {
        throw CLI::ValidationError("--role", e.what());
    }
    clear_progress(po.solve);
    MoveSource in(o.script);
    if (!o.common.quiet) std::cout << intro(*game);
    while (!game->ending() && play_turn(*game, in)) {
    }
    if (const auto& end = game->ending()) {
        std::cout << "\n" << ending_text(*end);
        if (game->role() == PlayRole::Robot) print_explanation(spec, o, budget);
    }
    return game->realizable() ? kRealizable : kUnrealizable;
}

}  // namespace

Command add_play(CLI::App& app) {
    auto* cmd = app.add_subcommand(
        "play", "A terminal game: the robot against the counterstrategy, or the environment against the controller");
    cmd->footer(
        "Example: gr1x play ../shared/examples/paper/spec1_livelock.spec\n"
        "         gr1x play examples/hallway/hallway_livelock.spec --script examples/hallway/hallway_livelock.moves\n"
        "Unrealizable specs: you are the robot and the environment follows gr1x's counterstrategy; realizable ones:\n"
        "you are the environment and the robot follows the synthesized controller. Moves that break a sentence are\n"
        "refused with that sentence's file:line. Exit code 10 when realizable, 20 when unrealizable.");
    auto o = std::make_shared<PlayCli>();
    cmd->add_option("FILE", o->common.file, "specification: LTLMoP .spec, .structuredslugs or .slugsin")
        ->required();  // a missing file is an input error (exit 2), reported by the reader
    cmd->add_option("--init", o->common.init, "initial-condition semantics: all or env-all-sys-exists")
        ->check(CLI::IsMember({"all", "env-all-sys-exists"}));
    cmd->add_option("--script", o->script, "read the moves from this file, one a line ('#' comments), echoing them")
        ->check(CLI::ExistingFile);
    cmd->add_option("--role", o->role, "robot or environment (default: robot when unrealizable, else environment)")
        ->check(CLI::IsMember({"robot", "environment"}));
    cmd->add_option("--max-turns", o->max_turns, "the game ends after this many moves")->capture_default_str();
    cmd->add_option("--repeats", o->repeats,
                    "robot: the game ends (livelock) when one situation comes back this many times (at least 2)")
        ->capture_default_str();
    cmd->add_flag("--quiet,-q", o->common.quiet, "no progress line and no introduction");
    add_limit_options(*cmd, o->common);
    return {cmd, [o] { return run(*o); }};
}

}  // namespace gr1x::cli
