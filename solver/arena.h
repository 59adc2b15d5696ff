// The explicit game graph: the states reachable from the initial states, each state's
// legal environment moves (s, x'), and each move's successors (s, x', y') -> state.
// CSR arrays with 32-bit ids; goals are bitsets over edges.
#pragma once

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "solver/bitset.h"
#include "solver/pod_vector.h"
#include "solver/progress.h"
#include "solver/resource_budget.h"
#include "solver/state_codec.h"
#include "solver/strategy.h"
#include "spec/gr1_spec.h"

namespace gr1x {

struct Arena {
    StateCodec codec;
    uint32_t num_vars = 0;
    std::vector<uint32_t> env_vars;  // variable indices of each player, in spec order
    std::vector<uint32_t> sys_vars;
    // Variables left out of the state because no transition or goal reads their current
    // value (ArenaOptions::drop_unread_variables): state() gives them their lowest value.
    std::vector<uint32_t> dropped_vars;
    // Replies into lost states were left out (ArenaOptions::prune_lost_states applied).
    bool pruned = false;
    // The states [0, expanded) have all their moves; when expanded < num_states() the build
    // stopped at a deadlock the environment forces (ArenaOptions::stop_at_forced_deadlock)
    // and the other states have no move (won by the system: the game is lost all the same).
    uint32_t expanded = 0;
    [[nodiscard]] bool complete() const { return expanded == num_states(); }
    // The build stopped at ArenaOptions::stop_at_states (the states not expanded have no move),
    // or at stop_at_bytes (capped_by_memory too).
    bool capped = false;
    bool capped_by_memory = false;
    // Built with ArenaOptions::one_reply: the system's replies are a choice of one per move.
    bool one_reply = false;

    PodVector<uint64_t> packed;       // codec.words() words per state
    PodVector<uint32_t> move_begin;   // state -> its moves [move_begin[s], move_begin[s+1])
    PodVector<uint32_t> move_state;   // move -> source state
    PodVector<uint32_t> move_input;   // move -> input id (values in `inputs`)
    PodVector<uint32_t> edge_begin;   // move -> its edges [edge_begin[m], edge_begin[m+1])
    PodVector<uint32_t> edge_target;  // edge -> successor state
    PodVector<uint32_t> edge_move;    // edge -> move
    PodVector<uint32_t> rev_begin;    // state -> incoming edges [rev_begin[t], rev_begin[t+1])
    PodVector<uint32_t> rev_edge;
    PodVector<int32_t> inputs;  // env_vars.size() values per input id

    // One bitset over edges per goal; an empty goal list of the spec is one TRUE goal.
    std::vector<Bitset> env_goals;
    std::vector<Bitset> sys_goals;

    Bitset initial;   // theta_e & theta_s
    Bitset env_init;  // theta_e (over reachable states; only when no variable is dropped)
    Bitset sys_init;  // theta_s (likewise)
    // Each input x with theta_e(x), with the initial states (x, y), theta_s(x, y): CSR.
    PodVector<uint32_t> init_group_begin;
    PodVector<uint32_t> init_group_states;

    [[nodiscard]] uint32_t num_states() const { return static_cast<uint32_t>(move_begin.size() - 1); }
    [[nodiscard]] uint32_t num_moves() const { return static_cast<uint32_t>(move_state.size()); }
    [[nodiscard]] uint32_t num_edges() const { return static_cast<uint32_t>(edge_target.size()); }
    [[nodiscard]] uint32_t num_init_groups() const { return static_cast<uint32_t>(init_group_begin.size() - 1); }
    [[nodiscard]] Valuation state(uint32_t s) const;
    // The full-length valuation of an input id (system variables 0).
    [[nodiscard]] Valuation input(uint32_t id) const;
    [[nodiscard]] uint64_t bytes() const;
};

// Does `w` (the winning region, or a superset of it) satisfy the initial condition under
// `init`? `all`: every initial state is in w; otherwise every initial input has one.
bool initial_condition_holds(const Arena& a, const Bitset& w, InitSemantics init);

struct ArenaOptions {
    ResourceLimits limits;
    std::function<void(const Progress&)> progress;
    // Leave out of the state every variable whose current value no transition or goal
    // reads (its value is only ever read primed): states that differ only there have the
    // same moves, successors and goals, so the game keeps its winner; the counts and
    // Arena::state() then see the reduced state.
    bool drop_unread_variables = false;
    // With drop_unread_variables: keep the environment variables that a system initial
    // condition reads (the starts allowed for an input can then be read off its states; an
    // input's placeholder may still fail the environment's initial condition).
    bool keep_initial_inputs = false;
    // Leave out the system's replies into states it has lost for sure, and all but one such
    // initial state per input (lost_states.h): the winner of every game on the arena stays,
    // but the arena is no longer the whole game graph of the formulas.
    bool prune_lost_states = false;
    // Stop expanding once the environment can force a deadlock from the initial condition
    // (under this semantics) on the states expanded so far, counting the others as won by the
    // system: beyond them the system can only do worse. Watched from the first move without
    // reply on, state by state (forced_deadlock.h). The arena is then partial
    // (Arena::complete()).
    std::optional<InitSemantics> stop_at_forced_deadlock;
    // Stop expanding, instead of failing, once more than this many states are known (0: no
    // such cap; the initial states are always all enumerated, within limits.max_states): the
    // state being expanded loses its moves again and the arena is partial, with
    // Arena::capped set. partial_game.h decides the game on such a part when it can.
    uint64_t stop_at_states = 0;
    // With stop_at_states: stop the same way once the build's own bytes pass this many (0: no
    // such cap), so that a part can be decided before --max-memory is reached.
    uint64_t stop_at_bytes = 0;
    // Keep one reply per move (into a won state when there is one, else the first the
    // enumeration gives): the game where the system's choices are so restricted, in which
    // only a win of the system is one of the whole game (Arena::one_reply).
    bool one_reply = false;
};

// The variables whose current value no transition or goal of `spec` reads.
std::vector<uint32_t> unread_variables(const Gr1Spec& spec);
// Those that an arena with ArenaOptions::keep_initial_inputs leaves out: all but the
// environment's that a system initial condition reads.
std::vector<uint32_t> unread_but_initial_inputs(const Gr1Spec& spec);

// Builds the arena breadth-first; throws ResourceLimit when a limit of `budget` (or of
// options.limits) is reached, also in the middle of one state's moves. The arena's bytes
// stay counted in `budget` (held) when it returns.
Arena build_arena(const Gr1Spec& spec, const ArenaOptions& options, ResourceBudget& budget);
Arena build_arena(const Gr1Spec& spec, const ArenaOptions& options = {});

}  // namespace gr1x
