#include "solver/arena.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <limits>
#include <string>
#include <unordered_map>

#include "solver/move_enumerator.h"
#include "solver/packed_table.h"

namespace gr1x {

Valuation Arena::state(uint32_t s) const {
    Valuation v(num_vars);
    codec.unpack(packed.data() + size_t{s} * codec.words(), v.data());
    return v;
}

Valuation Arena::input(uint32_t id) const {
    Valuation v(num_vars, 0);
    for (size_t k = 0; k < env_vars.size(); ++k) v[env_vars[k]] = inputs[size_t{id} * env_vars.size() + k];
    return v;
}

bool initial_condition_holds(const Arena& a, const Bitset& w, InitSemantics init) {
    for (uint32_t g = 0; g < a.num_init_groups(); ++g) {
        bool some = false;
        bool all = true;
        for (uint32_t k = a.init_group_begin[g]; k < a.init_group_begin[g + 1]; ++k) {
            const bool in = w.test(a.init_group_states[k]);
            some = some || in;
            all = all && in;
        }
        if (init == InitSemantics::All ? !all : !some) return false;
    }
    return true;
}

uint64_t Arena::bytes() const {
    uint64_t b = packed.capacity() * 8 + inputs.capacity() * 4;
    for (const auto* v : {&move_begin, &move_state, &move_input, &edge_begin, &edge_target, &edge_move, &rev_begin,
                          &rev_edge, &init_group_begin, &init_group_states})
        b += v->capacity() * 4;
    for (const auto& g : env_goals) b += g.bytes();
    for (const auto& g : sys_goals) b += g.bytes();
    return b;
}

namespace {

// Splits `a & b` into a and b, `a -> b & c` into a -> b and a -> c, and `!(a | b)` into
// !a and !b, so that each piece prunes the move search as soon as its own slots are set.
void split_conjuncts(const Formula& f, std::vector<Formula>& out) {
    const auto kids = f.children();
    if (f.kind() == Kind::And) {
        for (const auto& k : kids) split_conjuncts(k, out);
    } else if (f.kind() == Kind::Implies && kids[1].kind() == Kind::And) {
        for (const auto& k : kids[1].children()) split_conjuncts(Formula::implies(kids[0], k), out);
    } else if (f.kind() == Kind::Not && kids[0].kind() == Kind::Or) {
        for (const auto& k : kids[0].children()) split_conjuncts(Formula::negate(k), out);
    } else {
        out.push_back(f);
    }
}

std::vector<CompiledFormula> compile(const Gr1Spec& spec, Part p) {
    std::vector<Formula> pieces;
    for (const auto& c : spec.part(p)) split_conjuncts(c.formula, pieces);
    std::vector<CompiledFormula> out;
    const auto n = static_cast<uint32_t>(spec.variables.size());
    for (const auto& f : pieces) out.emplace_back(f, n);
    return out;
}

std::vector<SlotDomain> slot_domains(const Gr1Spec& spec) {
    std::vector<SlotDomain> d;
    for (int copy = 0; copy < 2; ++copy)
        for (const auto& v : spec.variables) d.push_back({v.lo, v.hi});
    return d;
}

std::vector<uint32_t> shifted(const std::vector<uint32_t>& vars, uint32_t by) {
    std::vector<uint32_t> out;
    for (const uint32_t v : vars) out.push_back(v + by);
    return out;
}

// Breadth-first construction; one object so that the scratch arrays live once.
class ArenaBuilder {
public:
    ArenaBuilder(const Gr1Spec& spec, const ArenaLimits& limits)
        : spec_(spec),
          limits_(limits),
          n_(static_cast<uint32_t>(spec.variables.size())),
          domains_(slot_domains(spec)),
          states_(1),
          input_table_(1),
          env_moves_({}, {}, domains_),
          sys_moves_({}, {}, domains_) {
        a_.num_vars = n_;
        a_.codec = StateCodec(spec.variables);
        for (uint32_t v = 0; v < n_; ++v)
            (spec.variables[v].player == Player::Env ? a_.env_vars : a_.sys_vars).push_back(v);
        states_ = PackedTable(a_.codec.words());
        input_codec_ = StateCodec(env_variables());
        input_table_ = PackedTable(input_codec_.words());
        env_moves_ = MoveEnumerator(shifted(a_.env_vars, n_), compile(spec, Part::EnvTrans), domains_);
        sys_moves_ = MoveEnumerator(shifted(a_.sys_vars, n_), compile(spec, Part::SysTrans), domains_);
        // One state's list of moves is built whole before the limits are checked: bound it too.
        const std::string one_state = "the moves of one state need more than --max-memory " +
                                      std::to_string(limits_.max_memory_bytes >> 20) + " MiB";
        env_moves_.limit_solutions(limits_.max_memory_bytes / (4 * std::max<size_t>(1, a_.env_vars.size())), one_state);
        sys_moves_.limit_solutions(limits_.max_memory_bytes / (4 * std::max<size_t>(1, a_.sys_vars.size())), one_state);
        env_init_ = compile(spec, Part::EnvInit);
        sys_init_ = compile(spec, Part::SysInit);
        for (const auto& c : spec.part(Part::EnvGoals)) env_goal_f_.emplace_back(c.formula, n_);
        for (const auto& c : spec.part(Part::SysGoals)) sys_goal_f_.emplace_back(c.formula, n_);
        collect_edge_goals(env_goal_f_, a_.env_goals);
        collect_edge_goals(sys_goal_f_, a_.sys_goals);
        memo_.on = edge_goals_.empty();
        slots_.assign(2 * size_t{n_}, 0);
        key_.assign(a_.codec.words(), 0);
        input_key_.assign(input_codec_.words(), 0);
        start_ = std::chrono::steady_clock::now();
    }

    Arena build() {
        add_initial_states();
        for (uint32_t s = 0; s < states_.size(); ++s) expand(s);
        finish();
        return std::move(a_);
    }

private:
    std::vector<Variable> env_variables() const {
        std::vector<Variable> vs;
        for (const uint32_t v : a_.env_vars) vs.push_back(spec_.variables[v]);
        return vs;
    }

    uint32_t intern_state(const int32_t* values) {
        a_.codec.pack(values, key_.data());
        const auto [id, inserted] = states_.insert(key_.data());
        if (inserted && states_.size() > limits_.max_states)
            throw ResourceLimit("the arena exceeds --max-states " + std::to_string(limits_.max_states) + " after " +
                                std::to_string(explored_) + " states were expanded (" +
                                std::to_string(a_.edge_target.size()) + " edges)");
        return id;
    }

    void add_initial_states() {
        MoveEnumerator env_init(a_.env_vars, env_init_, domains_);
        MoveEnumerator sys_init(a_.sys_vars, sys_init_, domains_);
        const std::string beyond = "the initial states exceed --max-states " + std::to_string(limits_.max_states) +
                                   " before any state was expanded";
        env_init.limit_solutions(limits_.max_states, beyond);
        sys_init.limit_solutions(limits_.max_states, beyond);
        std::vector<int32_t> values(2 * size_t{n_}, 0);
        const auto xs = env_init.solutions(values.data());
        a_.init_group_begin.push_back(0);
        for (uint32_t x = 0; x < xs.count; ++x) {
            for (size_t k = 0; k < a_.env_vars.size(); ++k) values[a_.env_vars[k]] = xs[x][k];
            const auto ys = sys_init.solutions(values.data());
            for (uint32_t y = 0; y < ys.count; ++y) {
                for (size_t k = 0; k < a_.sys_vars.size(); ++k) values[a_.sys_vars[k]] = ys[y][k];
                a_.init_group_states.push_back(intern_state(values.data()));
            }
            a_.init_group_begin.push_back(static_cast<uint32_t>(a_.init_group_states.size()));
        }
    }

    uint32_t intern_input(const int32_t* next_values) {
        std::vector<int32_t>& v = input_scratch_;
        v.clear();
        for (const uint32_t e : a_.env_vars) v.push_back(next_values[e]);
        input_codec_.pack(v.data(), input_key_.data());
        const auto [id, inserted] = input_table_.insert(input_key_.data());
        if (inserted) a_.inputs.insert(a_.inputs.end(), v.begin(), v.end());
        return id;
    }

    void expand(uint32_t s) {
        a_.codec.unpack(states_.key(s), slots_.data());
        a_.move_begin.push_back(static_cast<uint32_t>(a_.move_state.size()));
        const auto xs = env_moves_.solutions(slots_.data());
        for (uint32_t x = 0; x < xs.count; ++x) {
            for (size_t k = 0; k < a_.env_vars.size(); ++k) slots_[n_ + a_.env_vars[k]] = xs[x][k];
            a_.move_state.push_back(s);
            a_.move_input.push_back(intern_input(slots_.data() + n_));
            a_.edge_begin.push_back(static_cast<uint32_t>(a_.edge_target.size()));
            const auto ys = sys_moves_.solutions(slots_.data());
            if (!add_memoized_edges(a_.move_input.back(), ys.id)) add_edges(ys);
        }
        ++explored_;
        check_limits();
    }

    // The successors of one move: (input, reply) for each reply in ys.
    void add_edges(const MoveEnumerator::Solutions& ys) {
        const auto first = static_cast<uint32_t>(a_.edge_target.size());
        for (uint32_t y = 0; y < ys.count; ++y) {
            for (size_t k = 0; k < a_.sys_vars.size(); ++k) slots_[n_ + a_.sys_vars[k]] = ys[y][k];
            add_edge(intern_state(slots_.data() + n_));
        }
        if (ys.id != 0 && memo_.on) remember(a_.move_input.back(), ys.id, first);
    }

    // The successor states of a move are a function of its input and its reply list: once
    // interned, a repeated (input, reply list) pair is copied, not hashed again. Off when
    // goals read next values (they are labelled edge by edge) or fewer than 4 in 5 look-ups find their pair
    // (measured: at 60 % the copying does not pay for the look-ups).
    bool add_memoized_edges(uint32_t input, uint32_t replies) {
        if (replies == 0 || !memo_.on) return false;
        ++memo_.lookups;
        const auto it = memo_.index.find(memo_key(input, replies));
        if (it == memo_.index.end()) {
            if (memo_.lookups >= kMemoProbe && memo_.hits * 5 < memo_.lookups * 4) memo_ = Memo{};
            return false;
        }
        ++memo_.hits;
        const auto [offset, count] = it->second;
        a_.edge_target.insert(a_.edge_target.end(), memo_.targets.begin() + offset,
                              memo_.targets.begin() + offset + count);
        return true;
    }

    void remember(uint32_t input, uint32_t replies, uint32_t first_edge) {
        const auto offset = static_cast<uint32_t>(memo_.targets.size());
        const auto count = static_cast<uint32_t>(a_.edge_target.size() - first_edge);
        memo_.targets.insert(memo_.targets.end(), a_.edge_target.begin() + first_edge, a_.edge_target.end());
        memo_.index.emplace(memo_key(input, replies), std::pair{offset, count});
    }

    static uint64_t memo_key(uint32_t input, uint32_t replies) { return (uint64_t{input} << 32) | replies; }

    void add_edge(uint32_t target) {
        const auto e = static_cast<uint32_t>(a_.edge_target.size());
        a_.edge_target.push_back(target);
        for (auto& g : edge_goals_) {
            if (e / 64 >= g.words.size()) g.words.push_back(0);
            if (g.formula->eval(slots_.data())) g.words[e / 64] |= uint64_t{1} << (e % 64);
        }
    }

    void check_limits() {
        if ((explored_ & 0xfff) != 0) return;
        // edge_move is filled at the end: count it now.
        const uint64_t bytes = a_.bytes() + a_.edge_target.size() * 4 + states_.bytes() + env_moves_.cache_bytes() +
                               sys_moves_.cache_bytes() + memo_.bytes();
        if (bytes > limits_.max_memory_bytes)
            throw ResourceLimit("the arena needs " + std::to_string(bytes >> 20) + " MiB, beyond --max-memory " +
                                std::to_string(limits_.max_memory_bytes >> 20) + " MiB, after " +
                                std::to_string(explored_) + " of " + std::to_string(states_.size()) +
                                " states were expanded");
        if (a_.edge_target.size() > std::numeric_limits<uint32_t>::max() / 2)
            throw ResourceLimit("the arena exceeds 2^31 edges after " + std::to_string(explored_) + " states");
        const auto now = std::chrono::steady_clock::now();
        if (limits_.progress && now - last_progress_ > std::chrono::seconds(1)) {
            last_progress_ = now;
            limits_.progress(Progress{"arena", states_.size(), a_.edge_target.size(), 0});
        }
    }

    void finish() {
        memo_ = Memo{};  // before the reverse edges: it is not needed any more
        const uint32_t n = states_.size();
        a_.move_begin.push_back(static_cast<uint32_t>(a_.move_state.size()));
        a_.edge_begin.push_back(static_cast<uint32_t>(a_.edge_target.size()));
        a_.packed = states_.keys();
        const uint32_t m = a_.num_edges();
        // Reverse edges by counting sort on the target.
        a_.rev_begin.assign(size_t{n} + 1, 0);
        for (const uint32_t t : a_.edge_target) ++a_.rev_begin[t + 1];
        for (uint32_t t = 0; t < n; ++t) a_.rev_begin[t + 1] += a_.rev_begin[t];
        a_.rev_edge.resize(m);
        std::vector<uint32_t> fill(a_.rev_begin.begin(), a_.rev_begin.end() - 1);
        for (uint32_t e = 0; e < m; ++e) a_.rev_edge[fill[a_.edge_target[e]]++] = e;
        a_.edge_move.reserve(m);
        for (uint32_t mv = 0; mv < a_.num_moves(); ++mv)
            a_.edge_move.insert(a_.edge_move.end(), a_.edge_begin[mv + 1] - a_.edge_begin[mv], mv);
        // An empty goal list is one TRUE goal.
        a_.env_goals.assign(std::max<size_t>(env_goal_f_.size(), 1), Bitset(m, env_goal_f_.empty()));
        a_.sys_goals.assign(std::max<size_t>(sys_goal_f_.size(), 1), Bitset(m, sys_goal_f_.empty()));
        for (const auto& g : edge_goals_)
            for (size_t w = 0; w < g.words.size(); ++w)
                for (uint64_t bits = g.words[w]; bits != 0; bits &= bits - 1)
                    (*g.bits)[g.index].set(static_cast<uint32_t>(w * 64 + static_cast<size_t>(std::countr_zero(bits))));
        // Initial conditions over the reachable states.
        a_.initial = Bitset(n);
        for (const uint32_t s : a_.init_group_states) a_.initial.set(s);
        a_.env_init = Bitset(n);
        a_.sys_init = Bitset(n);
        std::vector<int32_t> values(2 * size_t{n_}, 0);
        for (uint32_t s = 0; s < n; ++s) {
            a_.codec.unpack(states_.key(s), values.data());
            a_.env_init.assign(s, all_hold(env_init_, values.data()));
            a_.sys_init.assign(s, all_hold(sys_init_, values.data()));
            label(env_goal_f_, a_.env_goals, s, values.data());
            label(sys_goal_f_, a_.sys_goals, s, values.data());
        }
    }

    // A goal that reads only the current state labels all of that state's edges alike
    // (evaluated once per state, here); one that reads next values was labelled per edge.
    void label(const std::vector<CompiledFormula>& goals, std::vector<Bitset>& bits, uint32_t s,
               const int32_t* values) const {
        const uint32_t from = a_.edge_begin[a_.move_begin[s]];
        const uint32_t to = a_.edge_begin[a_.move_begin[s + 1]];
        for (size_t g = 0; g < goals.size(); ++g)
            if (!reads_next(goals[g]) && goals[g].eval(values)) bits[g].set_range(from, to);
    }

    [[nodiscard]] bool reads_next(const CompiledFormula& f) const {
        return !f.slots().empty() && f.slots().back() >= n_;  // slots() is sorted
    }

    // Goals that read next values, labelled edge by edge during the build.
    struct EdgeGoal {
        const CompiledFormula* formula;
        std::vector<Bitset>* bits;
        size_t index;
        std::vector<uint64_t> words;  // bit e: it holds on edge e
    };
    void collect_edge_goals(const std::vector<CompiledFormula>& goals, std::vector<Bitset>& bits) {
        for (size_t g = 0; g < goals.size(); ++g)
            if (reads_next(goals[g])) edge_goals_.push_back({&goals[g], &bits, g, {}});
    }

    static bool all_hold(const std::vector<CompiledFormula>& fs, const int32_t* values) {
        for (const auto& f : fs)
            if (!f.eval(values)) return false;
        return true;
    }

    const Gr1Spec& spec_;
    const ArenaLimits& limits_;
    uint32_t n_;
    std::vector<SlotDomain> domains_;
    Arena a_;
    PackedTable states_;
    StateCodec input_codec_;
    PackedTable input_table_;
    MoveEnumerator env_moves_;
    MoveEnumerator sys_moves_;
    std::vector<CompiledFormula> env_init_, sys_init_, env_goal_f_, sys_goal_f_;
    std::vector<EdgeGoal> edge_goals_;
    struct Memo {
        bool on = false;
        uint64_t lookups = 0;
        uint64_t hits = 0;
        std::unordered_map<uint64_t, std::pair<uint32_t, uint32_t>> index;  // -> (offset, count) in targets
        std::vector<uint32_t> targets;
        [[nodiscard]] uint64_t bytes() const { return targets.capacity() * 4 + index.size() * 32; }
    };
    static constexpr uint64_t kMemoProbe = 1U << 16;  // lookups before the hit rate is judged
    Memo memo_;
    std::vector<int32_t> slots_, input_scratch_;
    std::vector<uint64_t> key_, input_key_;
    uint64_t explored_ = 0;
    std::chrono::steady_clock::time_point start_, last_progress_;
};

}  // namespace

Arena build_arena(const Gr1Spec& spec, const ArenaLimits& limits) { return ArenaBuilder(spec, limits).build(); }

}  // namespace gr1x
