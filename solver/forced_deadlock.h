// The environment's attractor to the moves without reply, kept while the arena is built
// breadth-first (internal to the arena; ArenaOptions::stop_at_forced_deadlock).
//
// A state is lost for the system once some environment move of it has every reply in a
// lost state (none at all: a deadlock). States not yet expanded count as won, so a state
// found lost stays lost in the whole arena, and so does the initial condition once it
// fails. Each edge is counted once when added and once when its target is lost: linear in
// the arena, 8 bytes per edge while watching.
#pragma once

#include <cstdint>
#include <utility>
#include <vector>

#include "solver/arena.h"
#include "solver/pod_vector.h"

namespace gr1x {

class ForcedDeadlock {
public:
    explicit ForcedDeadlock(InitSemantics init) : init_(init) {}

    [[nodiscard]] bool watching() const { return watching_; }
    // The initial condition (under `init`) fails on the part built: the game is lost.
    [[nodiscard]] bool initial_condition_lost() const { return initial_lost_; }

    // Starts watching the partial arena `a`: the states [0, done) have all their moves, no
    // other state has any. Does nothing when the initial condition fails already without
    // any state lost (the fixpoint tells that at once).
    void start(const Arena& a, uint32_t done);
    // While watching, in the order the builder adds them: a move, then its edges.
    void add_move();
    void add_edge(uint32_t move, uint32_t target);
    // After the state s was expanded with the moves [first, last) of `a`.
    void expanded(const Arena& a, uint32_t s, uint32_t first, uint32_t last);

    [[nodiscard]] uint64_t bytes() const;

private:
    void lose(const Arena& a, uint32_t s);
    void lose_initial(uint32_t t);
    void grow(uint32_t state);

    static constexpr uint32_t kNone = UINT32_MAX;
    static constexpr uint8_t kLost = 1;     // lost_ bits
    static constexpr uint8_t kInitial = 2;  // an initial state
    InitSemantics init_;
    bool watching_ = false;
    bool initial_lost_ = false;
    struct Link {
        uint32_t next;  // the previous counted edge into the same target, kNone
        uint32_t move;  // the edge's move
    };
    PodVector<uint32_t> head_;                            // state -> its last counted incoming edge (in links_), kNone
    PodVector<Link> links_;                               // the counted edges
    PodVector<uint32_t> open_;                            // move -> its edges into states not lost
    PodVector<uint8_t> lost_;                             // state -> kLost (lost for the system), kInitial
    std::vector<std::pair<uint32_t, uint32_t>> initial_;  // (initial state, its group), sorted
    std::vector<uint32_t> alive_;                         // group -> its initial states not lost
    std::vector<uint32_t> queue_;
};

}  // namespace gr1x
