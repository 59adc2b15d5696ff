// Reports of an explanation: text for people (the specification with each line marked,
// as in the paper's figures 3(b) and 4(b), and the witness in words) and JSON for scripts.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "explain/explanation.h"
#include "explain/repair.h"

namespace gr1x {

enum class LineRole : uint8_t { Core, Goal, Context, Assumption, NotInvolved };
std::string_view line_role_name(LineRole r);  // "core", "goal", "context", "assumption", "not involved"

struct MarkedLine {
    uint32_t line = 0;
    std::string text;
    Part part = Part::SysTrans;
    LineRole role = LineRole::NotInvolved;
};

// Every user sentence once, in line order, with its role for `core`.
std::vector<MarkedLine> marked_lines(const Gr1Spec& spec, const CoreSet& core);

// The trap in words: where the robot is, what the environment senses, which adjacencies
// the explanation relies on.
std::vector<std::string> witness(const Gr1Spec& spec, const Explanation& e);

// A livelock trap's distinct situations in words: the robot's places (state, robot part)
// and the environment's inputs, sorted, and one valuation per distinct situation (in the
// order met). The witness lists up to eight of each and summarises more; JSON lists all
// (deadlocks likewise: deadlocks_json below).
struct TrapSituations {
    std::vector<std::string> places, inputs;
    std::vector<Valuation> robot, environment;
};
TrapSituations trap_situations(const Gr1Spec& spec, const Explanation& e);

// Every deadlock of an explanation, explained ones first: [{robot, environment (in words),
// state: {name: value} (the current state, both players), input: {env name: value} (the
// next input), lines: [the user lines that forbid every move] or null when not explained
// one by one (beyond ExplainOptions::max_deadlocks)}]. The witness lists up to eight and
// summarises more.
nlohmann::json deadlocks_json(const Gr1Spec& spec, const Explanation& e);

// The "kind" of a failure in JSON reports: "deadlock", "livelock", or null.
nlohmann::json failure_kind_json(Failure f);

// With `fixes`, the reports end with "How to fix it": the verified repair suggestions.
std::string text_report(const Gr1Spec& spec, const Explanation& e, bool colour, const RepairSearch* fixes = nullptr);
nlohmann::json json_report(const Gr1Spec& spec, const Explanation& e, const RepairSearch* fixes = nullptr);

}  // namespace gr1x
