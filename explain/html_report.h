// A self-contained HTML report for teaching: the workspace map, the specification with its
// core highlighted (the paper's figures 3(b) and 4(b)), the trap played step by step on the
// map, and the counterstrategy or controller as a graph. One file: inline SVG, CSS and a
// little JavaScript, nothing fetched. Every piece of user text is escaped.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "explain/explanation.h"
#include "explain/repair.h"
#include "solver/strategy.h"
#include "spec/gr1_spec.h"

namespace gr1x {

struct HtmlOptions {
    uint32_t max_drawn_nodes = 200;  // larger graphs are shown as grouped counts
    uint32_t max_steps = 400;        // trap steps shown at most
};

// One step of the trap as the report plays it.
struct TrapStep {
    std::optional<uint32_t> node;          // the counterstrategy node (Explanation::result's), when known
    Valuation state;                       // where the robot is and what it does
    Valuation input;                       // what the environment senses next
    std::string region;                    // the robot's piece of the map (its label, the map key); empty without a map
    std::string where;                     // the same in the user's words ("kitchen and hall", "free space")
    std::vector<std::string> sensors;      // environment variables of `state` that are on (or name=value)
    std::vector<std::string> actions;      // system variables of `state` other than the region
    std::vector<std::string> next_inputs;  // environment variables of `input`
    std::vector<std::string> constraints;  // deadlock: the colliding sentences ("line 4: ...", map facts)
};

struct Trap {
    std::string kind;                      // "deadlock", "livelock", or empty (nothing to play)
    std::vector<TrapStep> steps;           // livelock: the covering walk of the trap, in order (cyclic)
    std::vector<std::string> inputs_used;  // the distinct inputs the environment plays in the trap
    bool truncated = false;                // more steps than HtmlOptions::max_steps
};

// The trap of an explanation: for a deadlock one step per deadlock explained; for a livelock
// the closed walk through the trap component of the counterstrategy that holds
// Explanation::trap_nodes (graph/preventing_cycles.h), from its smallest node.
[[nodiscard]] Trap trap_of(const Gr1Spec& spec, const Explanation& e, const HtmlOptions& options = {});

// The report of `gr1x explain --html` (realizable specs get the map and the text only); with
// `fixes`, a "How to fix it" section whose chosen suggestion is outlined on the map where it acts.
[[nodiscard]] std::string html_report(const Gr1Spec& spec, const Explanation& e, const HtmlOptions& options = {},
                                      const RepairSearch* fixes = nullptr);
// The report of `gr1x synth --html`: the map, the specification and the controller.
[[nodiscard]] std::string html_controller_report(const Gr1Spec& spec, const Strategy& s,
                                                 const HtmlOptions& options = {});
// The heap bytes html_controller_report takes at its peak beside `s`: its view of every node
// (a copy of the node and its tooltip). An estimate, for the memory account.
[[nodiscard]] uint64_t html_controller_report_bytes(const Gr1Spec& spec, const Strategy& s);

}  // namespace gr1x
