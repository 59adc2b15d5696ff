// gr1x play: the engine (explain/play_engine.h) and the program, on the bundled hallway examples
// and the shared ones. Every claim is checked independently: legal moves against the
// specification's own safety formulas evaluated here by brute force, sentence lines against
// the text of the .spec file, the deadlock's colliding sentences by brute force over replies.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "explain/play_engine.h"
#include "explain/play_text.h"
#include "spec/load.h"
#include "tests/support/paths.h"

namespace gr1x {
namespace {

// The line (counted inside the Spec: block from 1, as LTLMoP and EXPECTED.md do) of the
// sentence `text` in the file, read directly from the file; 0 when absent.
uint32_t spec_line_of(const std::string& path, const std::string& text) {
    std::istringstream in(test::read_text(path));
    std::string line;
    uint32_t n = 0;
    bool inside = false;
    while (std::getline(in, line)) {
        if (!inside) {
            inside = line.rfind("Spec:", 0) == 0;
            continue;
        }
        ++n;
        while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
        if (line == text) return n;
    }
    return 0;
}

bool step_holds(const Formula& f, const Valuation& cur, const Valuation& nxt) {
    return evaluate(f, [&](VarRef r) { return r.next ? nxt[r.var] : cur[r.var]; });
}

// Every valuation of `player`'s variables on top of `base`.
std::vector<Valuation> all_choices(const Gr1Spec& spec, Player player, const Valuation& base) {
    std::vector<Valuation> out{base};
    for (uint32_t k = 0; k < spec.variables.size(); ++k) {
        const Variable& v = spec.variables[k];
        if (v.player != player) continue;
        std::vector<Valuation> grown;
        for (const Valuation& b : out)
            for (int32_t x = v.lo; x <= v.hi; ++x) {
                grown.push_back(b);
                grown.back()[k] = x;
            }
        out = std::move(grown);
    }
    return out;
}

Valuation with_env_of(const Gr1Spec& spec, Valuation v, const Valuation& input) {
    for (uint32_t k = 0; k < spec.variables.size(); ++k)
        if (spec.variables[k].player == Player::Env) v[k] = input[k];
    return v;
}

// The robot's replies to `input` allowed by the given system safety conjuncts.
std::vector<Valuation> legal_replies(const Gr1Spec& spec, const Valuation& state, const Valuation& input,
                                     const std::vector<uint32_t>& conjuncts) {
    std::vector<Valuation> out;
    for (const Valuation& next : all_choices(spec, Player::Sys, with_env_of(spec, state, input))) {
        const bool ok = std::all_of(conjuncts.begin(), conjuncts.end(), [&](uint32_t k) {
            return step_holds(spec.part(Part::SysTrans)[k].formula, state, next);
        });
        if (ok) out.push_back(next);
    }
    return out;
}

std::vector<uint32_t> all_of_part(const Gr1Spec& spec, Part p) {
    std::vector<uint32_t> out(spec.part(p).size());
    for (uint32_t k = 0; k < out.size(); ++k) out[k] = k;
    return out;
}

std::set<uint32_t> lines_of(const Gr1Spec& spec, Part p, const std::vector<uint32_t>& conjuncts) {
    std::set<uint32_t> out;
    for (const uint32_t k : conjuncts)
        if (spec.part(p)[k].provenance.origin == Origin::User) out.insert(spec.part(p)[k].provenance.pos.line);
    return out;
}

PlayEngine start(const std::string& path, std::optional<PlayRole> role = std::nullopt) {
    PlayOptions o;
    o.role = role;
    return PlayEngine(load_spec(path), o);
}

// --- the robot against the counterstrategy ---------------------------------------------

// At every turn the legal moves are exactly the replies to the environment's input that the
// system safety allows (brute force here), whatever the robot chooses.
void expect_moves_are_safe_replies(const std::string& path) {
    PlayEngine game = start(path);
    ASSERT_EQ(game.role(), PlayRole::Robot);
    const Gr1Spec& spec = game.spec();
    for (uint32_t turn = 0; turn < 30 && !game.ending(); ++turn) {
        const Valuation input = *game.pending_input();
        std::set<Valuation> expected;
        for (const Valuation& v : legal_replies(spec, game.state(), input, all_of_part(spec, Part::SysTrans)))
            expected.insert(v);
        std::set<Valuation> offered;
        for (const PlayMove& m : game.legal_moves()) offered.insert(m.next);
        ASSERT_EQ(offered, expected) << path << " turn " << turn;
        // Cycle through the choices so that the play wanders.
        const size_t pick = (turn * 7 + 3) % game.legal_moves().size();
        const Valuation before = game.state();
        const MoveVerdict v = game.apply(std::to_string(pick + 1));
        ASSERT_TRUE(v.accepted) << verdict_text(game, v);
        EXPECT_TRUE(step_holds(spec.conjunction(Part::SysTrans), before, game.state()));
        EXPECT_TRUE(step_holds(spec.conjunction(Part::EnvTrans), before, game.state()));
    }
    ASSERT_TRUE(game.ending().has_value());
    EXPECT_NE(game.ending()->kind, EndKind::GoalsReached);
}

TEST(PlayRobot, LegalMovesAreTheSafeRepliesHallway) {
    expect_moves_are_safe_replies(test::source_path("examples/hallway/hallway_livelock.spec"));
}

TEST(PlayRobot, LegalMovesAreTheSafeRepliesPaper) {
    GR1X_REQUIRE_SHARED();
    expect_moves_are_safe_replies(test::shared_path("examples/paper/spec1_livelock.spec"));
    expect_moves_are_safe_replies(test::shared_path("examples/paper/fig4_livelock.spec"));
}

// Walking to the door: the counterstrategy must put a crowd there at some point while the
// robot stands beside it (otherwise the robot would reach the lab), and then `door` is refused
// naming the sentence of line 6 (found in the file's text).
TEST(PlayRobot, DoorRefusedWithTheCrowdSentence) {
    const std::string path = test::source_path("examples/hallway/hallway_livelock.spec");
    const uint32_t line = spec_line_of(path, "If you are sensing crowd then do not door");
    ASSERT_GT(line, 0U);
    PlayEngine game = start(path);
    const Gr1Spec& spec = game.spec();
    const uint32_t region = *spec.find_variable("region");
    const uint32_t crowd = *spec.find_variable("crowd");
    const Variable& rv = spec.variables[region];
    bool refused = false;
    for (uint32_t turn = 0; turn < 20 && !game.ending() && !refused; ++turn) {
        const std::string here = rv.value_name(game.state()[region]);
        const bool beside = here == "hall_west" || here == "hall_east";
        if (beside && (*game.pending_input())[crowd] == 1) {
            const MoveVerdict v = game.apply("door");
            ASSERT_FALSE(v.accepted);
            EXPECT_EQ(lines_of(spec, Part::SysTrans, v.violated), std::set<uint32_t>{line});
            const std::string text = verdict_text(game, v);
            EXPECT_NE(text.find("hallway_livelock.spec:" + std::to_string(line) + ":"), std::string::npos) << text;
            EXPECT_NE(text.find("If you are sensing crowd then do not door"), std::string::npos) << text;
            refused = true;
        } else {
            const MoveVerdict v = game.apply(here == "dock" ? "hall_west" : here == "hall_west" ? "door" : "lab");
            if (!v.accepted) {
                ASSERT_TRUE(game.apply("region=" + here).accepted) << verdict_text(game, v);
            }
        }
    }
    EXPECT_TRUE(refused) << "the robot was never held at the door";
}

TEST(PlayRobot, RefusedMoveNamesAlwaysCamera) {
    GR1X_REQUIRE_SHARED();
    const std::string path = test::shared_path("examples/paper/spec1_livelock.spec");
    const uint32_t line = spec_line_of(path, "Always camera");
    ASSERT_EQ(line, 5U);  // EXPECTED.md
    PlayEngine game = start(path);
    for (const std::string move : {"camera=0", "not camera", "!camera"}) {
        const MoveVerdict v = game.apply(move);
        ASSERT_FALSE(v.accepted) << move;
        EXPECT_EQ(lines_of(game.spec(), Part::SysTrans, v.violated), std::set<uint32_t>{line}) << move;
        // Each named conjunct is really false on the move (checked here on the formulas).
        for (const uint32_t k : v.violated) {
            Valuation next = with_env_of(game.spec(), game.state(), *game.pending_input());
            next[*game.spec().find_variable("camera")] = 0;
            EXPECT_FALSE(step_holds(game.spec().part(Part::SysTrans)[k].formula, game.state(), next));
        }
        EXPECT_EQ(game.turn(), 0U);
    }
    const MoveVerdict unknown = game.apply("camra=1");
    EXPECT_FALSE(unknown.accepted);
    ASSERT_FALSE(unknown.problems.empty());
    EXPECT_NE(unknown.problems[0].find("camera"), std::string::npos) << unknown.problems[0];
    const MoveVerdict theirs = game.apply("person=1");
    EXPECT_FALSE(theirs.accepted);
    EXPECT_FALSE(game.apply("7").accepted);  // start has two moves: stay or r2
    EXPECT_TRUE(game.apply("region = r2").accepted);
    EXPECT_EQ(game.turn(), 1U);
}

// A robot that only waits comes back to the same situation: the game ends as a livelock that
// names the goal prevented (line found in the file).
TEST(PlayRobot, WaitingEndsInALivelockNamingTheGoal) {
    const std::string path = test::source_path("examples/hallway/hallway_livelock.spec");
    const uint32_t goal_line = spec_line_of(path, "Visit lab");
    ASSERT_GT(goal_line, 0U);
    PlayEngine game = start(path);
    const uint32_t region = *game.spec().find_variable("region");
    for (uint32_t turn = 0; turn < 10 && !game.ending(); ++turn)
        ASSERT_TRUE(game.apply("region=" + game.spec().variables[region].value_name(game.state()[region])).accepted);
    ASSERT_TRUE(game.ending().has_value());
    EXPECT_EQ(game.ending()->kind, EndKind::Livelock);
    const std::string text = ending_text(*game.ending());
    EXPECT_NE(text.find("line " + std::to_string(goal_line)), std::string::npos) << text;
    EXPECT_FALSE(game.apply("1").accepted);  // over
}

// --- deadlocks -----------------------------------------------------------------------------

struct DeadlockRow {
    const char* file;
    std::vector<std::string> colliding;  // the sentences that collide (EXPECTED.md)
    std::vector<std::string> never;      // sentences that must not be named
};
void PrintTo(const DeadlockRow& r, std::ostream* os) { *os << r.file; }

class PlayDeadlock : public ::testing::TestWithParam<DeadlockRow> {};

// A scripted run (always the first move) reaches the deadlock; the ending names exactly the
// colliding sentences, and brute force confirms: no reply satisfies them together, and
// without any one of them some reply does.
TEST_P(PlayDeadlock, ReachesTheDeadlockAndNamesTheCollidingSentences) {
    const DeadlockRow& row = GetParam();
    std::string path = row.file;
    if (path.rfind("examples/hallway", 0) == 0) {
        path = test::source_path(path);
    } else {
        GR1X_REQUIRE_SHARED();
        path = test::shared_path(path);
    }
    PlayEngine game = start(path);
    ASSERT_TRUE(game.steering_to_deadlock());
    for (uint32_t turn = 0; turn < 50 && !game.ending(); ++turn) ASSERT_TRUE(game.apply("1").accepted);
    ASSERT_TRUE(game.ending().has_value());
    const Ending& end = *game.ending();
    ASSERT_EQ(end.kind, EndKind::Deadlock);
    const Gr1Spec& spec = game.spec();
    std::set<uint32_t> expected;
    for (const auto& s : row.colliding) expected.insert(spec_line_of(path, s));
    ASSERT_FALSE(expected.count(0)) << "a sentence of the table is not in the file";
    EXPECT_EQ(lines_of(spec, Part::SysTrans, end.colliding), expected);
    const std::string text = ending_text(end);
    for (const auto& s : row.colliding) EXPECT_NE(text.find(s), std::string::npos) << text;
    for (const auto& s : row.never) EXPECT_EQ(text.find(s), std::string::npos) << text;
    EXPECT_TRUE(game.legal_moves().empty());
    const Valuation input = *game.pending_input();
    EXPECT_TRUE(legal_replies(spec, game.state(), input, all_of_part(spec, Part::SysTrans)).empty());
    EXPECT_TRUE(legal_replies(spec, game.state(), input, end.colliding).empty());
    for (size_t k = 0; k < end.colliding.size(); ++k) {
        std::vector<uint32_t> fewer = end.colliding;
        fewer.erase(fewer.begin() + static_cast<long>(k));
        EXPECT_FALSE(legal_replies(spec, game.state(), input, fewer).empty()) << "conjunct " << end.colliding[k];
    }
}

INSTANTIATE_TEST_SUITE_P(
    Examples, PlayDeadlock,
    ::testing::Values(
        DeadlockRow{"examples/hallway/hallway_deadlock.spec",
                    {"Do horn if and only if you are sensing crowd", "If you are activating horn then stay there",
                     "If you are sensing crowd then do not hall_west"},
                    {"Visit lab"}},
        DeadlockRow{"examples/paper/spec2_deadlock.spec",
                    {"If you are sensing person then do not r5", "If you are sensing person then stay there"},
                    {"Always camera"}},
        DeadlockRow{"examples/paper/fig3_deadlock.spec",
                    {"If you did not activate carrying_item then always not porch",
                     "Do radio if and only if you are sensing person",
                     "If you are activating radio or you were activating radio then stay there"},
                    {"Always extinguish", "Group rooms is living, bedroom, deck, kitchen, dining"}},
        DeadlockRow{"examples/ltlmop/unsynth/cases/03_multi_step_unsat.spec",
                    {"If you activated drop then do not drop", "If you activated drop then do drop"},
                    {}}));

// In case 03 the deadlock comes after one move; refusing not to drop names line 6.
TEST(PlayDeadlockSteps, MultiStepRefusalThenDeadlock) {
    GR1X_REQUIRE_SHARED();
    const std::string path = test::shared_path("examples/ltlmop/unsynth/cases/03_multi_step_unsat.spec");
    const uint32_t line = spec_line_of(path, "If you did not activate drop then do drop");
    ASSERT_GT(line, 0U);
    PlayEngine game = start(path);
    ASSERT_FALSE(game.ending().has_value());
    const MoveVerdict v = game.apply("not drop");
    ASSERT_FALSE(v.accepted);
    EXPECT_EQ(lines_of(game.spec(), Part::SysTrans, v.violated), std::set<uint32_t>{line});
    ASSERT_TRUE(game.apply("drop").accepted);
    ASSERT_TRUE(game.ending().has_value());
    EXPECT_EQ(game.ending()->kind, EndKind::Deadlock);
}

// --- the environment against the controller -------------------------------------------------

// Whatever the user does, the controller's answer is a legal move (the spec's own safety
// evaluated here), the offered inputs are exactly those the assumptions allow, and an input
// the assumptions forbid is refused with exactly the assumptions it breaks.
void expect_controller_answers_legally(const std::string& path, bool expect_refusal) {
    PlayEngine game = start(path);
    ASSERT_EQ(game.role(), PlayRole::Environment);
    const Gr1Spec& spec = game.spec();
    bool refused = false;
    for (uint32_t turn = 0; turn < 60 && !game.ending(); ++turn) {
        const Valuation before = game.state();
        std::set<Valuation> allowed, offered;
        std::vector<Valuation> forbidden;
        for (const Valuation& x : all_choices(spec, Player::Env, before)) {
            Valuation key = before;
            for (uint32_t k = 0; k < spec.variables.size(); ++k)
                if (spec.variables[k].player == Player::Env) key[k] = x[k];
            if (step_holds(spec.conjunction(Part::EnvTrans), before, x))
                allowed.insert(key);
            else
                forbidden.push_back(x);
        }
        for (const PlayMove& m : game.legal_moves()) offered.insert(with_env_of(spec, before, m.next));
        ASSERT_EQ(offered, allowed) << "turn " << turn;
        for (const Valuation& x : forbidden) {
            std::string text;
            std::vector<uint32_t> breaks;
            for (uint32_t k = 0; k < spec.variables.size(); ++k)
                if (spec.variables[k].player == Player::Env)
                    text += spec.variables[k].name + "=" + std::to_string(x[k]) + " ";
            for (uint32_t k = 0; k < spec.part(Part::EnvTrans).size(); ++k)
                if (!step_holds(spec.part(Part::EnvTrans)[k].formula, before, x)) breaks.push_back(k);
            const MoveVerdict v = game.apply(text);
            ASSERT_FALSE(v.accepted) << text;
            EXPECT_EQ(v.violated, breaks) << text;
            refused = true;
        }
        const size_t pick = (turn * 5 + 1) % game.legal_moves().size();
        const Valuation chosen = game.legal_moves()[pick].next;
        ASSERT_TRUE(game.apply(std::to_string(pick + 1)).accepted);
        const Valuation after = game.state();
        EXPECT_EQ(with_env_of(spec, before, after), with_env_of(spec, before, chosen));
        EXPECT_TRUE(step_holds(spec.conjunction(Part::SysTrans), before, after)) << "turn " << turn;
    }
    ASSERT_TRUE(game.ending().has_value());
    EXPECT_TRUE(game.ending()->kind == EndKind::GoalsReached || game.ending()->kind == EndKind::TurnLimit);
    EXPECT_EQ(refused, expect_refusal);
}

TEST(PlayEnvironment, ControllerAnswersLegallyHallwayPatrol) {
    expect_controller_answers_legally(test::source_path("examples/hallway/hallway_patrol.spec"), false);
}

TEST(PlayEnvironment, ControllerAnswersLegallyFirefighting) {
    GR1X_REQUIRE_SHARED();
    expect_controller_answers_legally(test::shared_path("examples/ltlmop/firefighting/firefighting.spec"), true);
}

TEST(PlayEnvironment, PatrolEndsWhenEveryGoalIsReached) {
    PlayEngine game = start(test::source_path("examples/hallway/hallway_patrol.spec"));
    for (uint32_t turn = 0; turn < 40 && !game.ending(); ++turn) ASSERT_TRUE(game.apply("not crowd").accepted);
    ASSERT_TRUE(game.ending().has_value());
    EXPECT_EQ(game.ending()->kind, EndKind::GoalsReached);
    const uint32_t region = *game.spec().find_variable("region");
    EXPECT_EQ(game.spec().variables[region].value_name(game.state()[region]), "dock");
}

TEST(PlayRoles, UnplayableRoleIsRejected) {
    EXPECT_THROW(start(test::source_path("examples/hallway/hallway_patrol.spec"), PlayRole::Robot),
                 std::invalid_argument);
    EXPECT_THROW(start(test::source_path("examples/hallway/hallway_livelock.spec"), PlayRole::Environment),
                 std::invalid_argument);
}

// --- the program -------------------------------------------------------------------------------

std::string quoted(const std::string& s) { return "'" + s + "'"; }

std::string temp_file(const std::string& name, const std::string& text) {
    const auto path = std::filesystem::temp_directory_path() / ("gr1x_play_" + std::to_string(getpid()) + "_" + name);
    std::ofstream(path) << text;
    return path.string();
}

TEST(PlayCli, ScriptEchoesRefusesAndEnds) {
    GR1X_REQUIRE_SHARED();
    const std::string spec = test::shared_path("examples/paper/spec1_livelock.spec");
    const std::string script = temp_file("spec1.moves", "# comment\ncamera=0\n\nr2\nr2\nr2\n");
    const auto r = test::run_command(test::gr1x_binary() + " play -q " + quoted(spec) + " --script " + quoted(script));
    EXPECT_EQ(r.exit_code, 20) << r.output;
    EXPECT_NE(r.output.find("move> camera=0\n"), std::string::npos) << r.output;  // echoed
    EXPECT_EQ(r.output.find("# comment"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("refused"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("spec1_livelock.spec:5: Always camera"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("game over (livelock)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("Why (gr1x explain)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("4: If you are sensing person then do not r5  <- core"), std::string::npos) << r.output;
    std::filesystem::remove(script);
}

TEST(PlayCli, BundledScriptsPlayToTheEnd) {
    const auto live = test::run_command(
        test::gr1x_binary() + " play " + quoted(test::source_path("examples/hallway/hallway_livelock.spec")) +
        " --script " + quoted(test::source_path("examples/hallway/hallway_livelock.moves")));
    EXPECT_EQ(live.exit_code, 20) << live.output;
    EXPECT_NE(live.output.find("If you are sensing crowd then do not door"), std::string::npos) << live.output;
    EXPECT_NE(live.output.find("game over (livelock)"), std::string::npos) << live.output;
    const auto patrol = test::run_command(
        test::gr1x_binary() + " play " + quoted(test::source_path("examples/hallway/hallway_patrol.spec")) +
        " --script " + quoted(test::source_path("examples/hallway/hallway_patrol.moves")));
    EXPECT_EQ(patrol.exit_code, 10) << patrol.output;
    EXPECT_NE(patrol.output.find("the robot answers"), std::string::npos) << patrol.output;
    EXPECT_NE(patrol.output.find("game over (goals reached)"), std::string::npos) << patrol.output;
}

TEST(PlayCli, HelpHasAnExampleAndBadRoleIsAUsageError) {
    const auto help = test::run_command(test::gr1x_binary() + " play --help");
    EXPECT_EQ(help.exit_code, 0);
    EXPECT_NE(help.output.find("Example: gr1x play"), std::string::npos) << help.output;
    const auto bad = test::run_command(test::gr1x_binary() + " play --role robot " +
                                       quoted(test::source_path("examples/hallway/hallway_patrol.spec")));
    EXPECT_EQ(bad.exit_code, 1) << bad.output;
    EXPECT_NE(bad.output.find("realizable"), std::string::npos) << bad.output;
}

// The game through a pseudo terminal: python3's pty module runs gr1x, waits for each prompt
// and types the next move, as a person would.
constexpr const char* kPtyDriver = R"PY(
import os, pty, select, sys
argv = sys.argv[1].split()
moves = sys.argv[2:]
pid, fd = pty.fork()
if pid == 0:
    os.execv(argv[0], argv)
out = b""
sent = 0
while True:
    ready, _, _ = select.select([fd], [], [], 30)
    if not ready:
        break
    try:
        data = os.read(fd, 4096)
    except OSError:
        break
    if not data:
        break
    out += data
    if out.count(b"move> ") > sent and sent < len(moves):
        os.write(fd, (moves[sent] + "\n").encode())
        sent += 1
_, status = os.waitpid(pid, 0)
sys.stdout.write(out.decode(errors="replace").replace("\r\n", "\n"))
sys.stdout.write("\n[exit %d]\n" % os.waitstatus_to_exitcode(status))
)PY";

TEST(PlayCli, PseudoTerminalTranscript) {
    if (test::run_command("python3 -c 'import pty'").exit_code != 0)
        GTEST_SKIP() << "SKIPPED: python3 with the pty module is not installed";
    const std::string driver = temp_file("pty.py", kPtyDriver);
    const std::string spec = test::source_path("examples/hallway/hallway_livelock.spec");
    const std::string cmd = test::gr1x_binary() + " play -q " + spec;
    const auto r = test::run_command("python3 " + quoted(driver) + " " + quoted(cmd) +
                                     " hall_west door region=hall_west hall_west hall_west hall_west");
    EXPECT_NE(r.output.find("move> "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("legal moves:"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("refused"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("If you are sensing crowd then do not door"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("game over (livelock)"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("[exit 20]"), std::string::npos) << r.output;
    std::filesystem::remove(driver);
}

}  // namespace
}  // namespace gr1x
