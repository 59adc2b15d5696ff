#include "solver/arena.h"

#include <algorithm>
#include <bit>
#include <chrono>
#include <initializer_list>
#include <limits>
#include <string>

#include "solver/forced_deadlock.h"
#include "solver/lost_states.h"
#include "solver/move_product.h"
#include "solver/state_table.h"
#include "spec/invariant.h"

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
    uint64_t b = packed.bytes() + inputs.bytes();
    for (const auto* v : {&move_begin, &move_state, &move_input, &edge_begin, &edge_target, &edge_move, &rev_begin,
                          &rev_edge, &init_group_begin, &init_group_states})
        b += v->bytes();
    for (const auto& g : env_goals) b += g.bytes();
    for (const auto& g : sys_goals) b += g.bytes();
    return b + initial.bytes() + env_init.bytes() + sys_init.bytes();
}

namespace {

// Which references of each variable some formula of `parts` reads: [v] current, [n + v] next.
std::vector<bool> references(const Gr1Spec& spec, std::initializer_list<Part> parts) {
    const size_t n = spec.variables.size();
    std::vector<bool> read(2 * n, false);
    for (const Part p : parts)
        for (const auto& c : spec.part(p))
            for (const VarRef r : c.formula.support()) read[r.var + (r.next ? n : 0)] = true;
    return read;
}

}  // namespace

std::vector<uint32_t> unread_variables(const Gr1Spec& spec) {
    const std::vector<bool> read = references(spec, {Part::EnvTrans, Part::SysTrans, Part::EnvGoals, Part::SysGoals});
    std::vector<uint32_t> out;
    for (uint32_t v = 0; v < spec.variables.size(); ++v)  // [v]: the current value
        if (!read[v] && spec.variables[v].lo != spec.variables[v].hi) out.push_back(v);
    return out;
}

std::vector<uint32_t> unread_but_initial_inputs(const Gr1Spec& spec) {
    std::vector<uint32_t> out = unread_variables(spec);
    const std::vector<bool> read = references(spec, {Part::SysInit});  // [v]: current; no SysInit reads next
    std::erase_if(out, [&](uint32_t v) { return spec.variables[v].player == Player::Env && read[v]; });
    return out;
}

namespace {

std::vector<Formula> pieces(const Gr1Spec& spec, Part p) {
    std::vector<Formula> out;
    for (const auto& c : spec.part(p)) split_conjuncts(c.formula, out);
    return out;
}

std::vector<CompiledFormula> compile(const std::vector<Formula>& fs, uint32_t num_vars) {
    std::vector<CompiledFormula> out;
    for (const auto& f : fs) out.emplace_back(f, num_vars);
    return out;
}

std::vector<CompiledFormula> compile(const Gr1Spec& spec, Part p) {
    return compile(pieces(spec, p), static_cast<uint32_t>(spec.variables.size()));
}

std::vector<Formula> primed(const std::vector<Formula>& fs) {
    std::vector<Formula> out;
    for (const auto& f : fs) out.push_back(f.primed());
    return out;
}

template <class T>
std::vector<T> concat(std::vector<T> a, const std::vector<T>& b) {
    a.insert(a.end(), b.begin(), b.end());
    return a;
}

std::vector<bool> as_mask(const std::vector<uint32_t>& vars, size_t n) {
    std::vector<bool> mask(n, false);
    for (const uint32_t v : vars) mask[v] = true;
    return mask;
}

std::vector<Variable> variables_at(const Gr1Spec& spec, const std::vector<uint32_t>& vars) {
    std::vector<Variable> out;
    for (const uint32_t v : vars) out.push_back(spec.variables[v]);
    return out;
}

// The state table uses an array when it takes at most an eighth of --max-memory (and at
// most 2^27 entries, 512 MiB).
uint64_t dense_entries(const ResourceLimits& limits) {
    return std::min<uint64_t>(uint64_t{1} << 27, limits.max_memory_bytes / 8 / sizeof(uint32_t));
}

// Breadth-first construction; one object so that the scratch arrays live once.
class ArenaBuilder {
public:
    ArenaBuilder(const Gr1Spec& spec, const ArenaOptions& options, ResourceBudget& budget)
        : options_(options),
          budget_(budget),
          n_(static_cast<uint32_t>(spec.variables.size())),
          domains_(slot_domains(spec)),
          states_(StateCodec(), 0),
          inputs_(StateCodec(), 0) {
        a_.num_vars = n_;
        if (options.drop_unread_variables)
            a_.dropped_vars = options.keep_initial_inputs ? unread_but_initial_inputs(spec) : unread_variables(spec);
        a_.codec = StateCodec(spec.variables, as_mask(a_.dropped_vars, n_));
        a_.env_vars = variables_of(spec.variables, Player::Env);
        a_.sys_vars = variables_of(spec.variables, Player::Sys);
        states_ = StateTable(a_.codec, dense_entries(budget.limits()));
        inputs_ = StateTable(StateCodec(variables_at(spec, a_.env_vars)), dense_entries(budget.limits()));
        for (const uint32_t v : states_.numbered())
            (spec.variables[v].player == Player::Env ? env_numbered_ : sys_numbered_).push_back(v);
        env_fields_ = a_.codec.fields(a_.env_vars);
        move_key_.assign(a_.codec.words(), 0);
        collapse_unread(spec);
        if (options.stop_at_forced_deadlock) watch_.emplace(*options.stop_at_forced_deadlock);
        const auto env_trans = pieces(spec, Part::EnvTrans);
        const auto sys_trans = pieces(spec, Part::SysTrans);
        if (options.prune_lost_states) lost_ = lost_states(env_trans, sys_trans, a_.env_vars, domains_, kMaxChecks);
        a_.pruned = lost_.applies;
        a_.one_reply = options.one_reply;
        env_moves_ = MoveProduct(next_slots(a_.env_vars, n_), compile(env_trans, n_), move_domains_);
        const auto sys_next = next_slots(a_.sys_vars, n_);
        sys_moves_ = MoveProduct(sys_next, compile(concat(sys_trans, primed(lost_.kept)), n_), move_domains_);
        if (!lost_.won.empty())
            won_moves_ = MoveProduct(sys_next, compile(concat(sys_trans, primed(lost_.won)), n_), move_domains_);
        env_init_ = compile(spec, Part::EnvInit);
        sys_init_ = compile(spec, Part::SysInit);
        for (const auto& c : spec.part(Part::EnvGoals)) env_goal_f_.emplace_back(c.formula, n_);
        for (const auto& c : spec.part(Part::SysGoals)) sys_goal_f_.emplace_back(c.formula, n_);
        collect_edge_goals(env_goal_f_, a_.env_goals);
        collect_edge_goals(sys_goal_f_, a_.sys_goals);
        slots_.assign(2 * size_t{n_}, 0);
        input_scratch_.assign(a_.env_vars.size(), 0);
        set_keys();
        const auto poll = [this] { check_limits(); };
        env_moves_.set_poll(poll);
        sys_moves_.set_poll(poll);
        won_moves_.set_poll(poll);
    }

    Arena build() {
        add_initial_states();
        capping_ = options_.stop_at_states > 0;
        for (uint32_t s = 0; s < states_.size(); ++s) {
            const uint32_t first = a_.num_moves();
            if (capping_ && states_.size() > options_.stop_at_states) {
                a_.capped = true;
                break;
            }
            try {
                expand(s);
            } catch (const CapReached&) {
                undo_expansion(first);
                a_.capped = true;
                a_.capped_by_memory = memory_cap_reached_;
                break;
            }
            if (!watch_) continue;
            if (watch_->watching()) {
                watch_->expanded(a_, s, first, a_.num_moves());
            } else if (some_move_without_reply_) {
                watch_->start(a_, s + 1);
                if (!watch_->watching()) watch_.reset();
            }
            if (watch_ && watch_->initial_condition_lost()) break;
        }
        watch_.reset();
        a_.expanded = static_cast<uint32_t>(explored_);
        while (a_.move_begin.size() < states_.size()) a_.move_begin.push_back(a_.num_moves());  // not expanded
        finish();
        budget_.hold(a_.bytes());
        return std::move(a_);
    }

private:
    // A dropped variable that nothing else reads either is enumerated on its lowest value
    // only: its values give equivalent moves (no constraint, goal or successor tells them
    // apart), or equivalent initial states when no initial condition reads it.
    void collapse_unread(const Gr1Spec& spec) {
        move_domains_ = init_domains_ = domains_;
        const auto moves = references(spec, {Part::EnvTrans, Part::SysTrans, Part::EnvGoals, Part::SysGoals});
        const auto init = references(spec, {Part::EnvInit, Part::SysInit});
        for (const uint32_t v : a_.dropped_vars) {
            if (!moves[n_ + v]) move_domains_[n_ + v].hi = move_domains_[n_ + v].lo;
            if (!init[v]) init_domains_[v].hi = init_domains_[v].lo;
        }
    }

    void add_initial_states() {
        MoveProduct env_init(a_.env_vars, env_init_, init_domains_);
        MoveProduct sys_init(a_.sys_vars, concat(sys_init_, compile(lost_.kept, n_)), init_domains_);
        // The initial states left out (LostStates): the won ones, then the lost ones by conjunct.
        std::vector<MoveProduct> won;
        std::vector<MoveProduct> lost;
        for (const auto& f : lost_.won)
            won.emplace_back(a_.sys_vars, concat(sys_init_, compile({f}, n_)), init_domains_);
        for (const auto& f : lost_.lost)
            lost.emplace_back(a_.sys_vars, concat(sys_init_, compile({f}, n_)), init_domains_);
        const auto poll = [this] { check_limits(); };
        env_init.set_poll(poll);
        sys_init.set_poll(poll);
        for (auto& p : won) p.set_poll(poll);
        for (auto& p : lost) p.set_poll(poll);
        int32_t* values = slots_.data();
        a_.init_group_begin.push_back(0);
        if (!env_init.solve(values)) return;
        // A state once per group: dropped variables can make (x, y) and (x, y2) one state.
        PodVector<uint32_t>& group_of = group_of_;  // by state: the last group that listed it, + 1
        env_init.for_each(values, [&] {
            const auto group = static_cast<uint32_t>(a_.init_group_begin.size());
            if (sys_init.solve(values)) {
                sys_init.for_each(values, [&] {
                    const uint32_t s = intern_state(values);
                    if (s >= group_of.size()) group_of.resize(size_t{s} + 1, 0);
                    if (group_of[s] != group) {
                        group_of[s] = group;
                        a_.init_group_states.push_back(s);
                    }
                    tick();
                });
            }
            add_one_initial_state(won, values);
            add_one_initial_state(lost, values);
            a_.init_group_begin.push_back(static_cast<uint32_t>(a_.init_group_states.size()));
            tick();
        });
        group_of_ = {};
    }

    // One initial state of the current input among those of `products` (all won, or all
    // lost: LostStates), if any: it stands for the others in the initial condition.
    void add_one_initial_state(std::vector<MoveProduct>& products, int32_t* values) {
        for (auto& p : products) {
            if (!p.solve_first(values)) continue;
            a_.init_group_states.push_back(intern_state(values));
            return;
        }
    }

    uint32_t intern_state(const int32_t* values) {
        const auto [id, inserted] = states_.insert(values);
        if (inserted) check_states();
        return id;
    }

    void check_states() {
        if (capping_ && states_.size() > options_.stop_at_states) throw CapReached{};
        budget_.check_states(states_.size(), [this] { return how_far(); });
    }

    // Thrown through the move enumeration when the cap is passed while a state is expanded.
    struct CapReached {};

    // Forgets the moves and edges of the state whose expansion began at move `first` (the
    // states it found stay, unexpanded and without incoming edge).
    void undo_expansion(uint32_t first) {
        const uint32_t edges = first < a_.edge_begin.size() ? a_.edge_begin[first] : a_.num_edges();
        a_.move_begin.resize(explored_);
        a_.move_state.resize(first);
        a_.move_input.resize(first);
        a_.edge_begin.resize(first);
        a_.edge_target.resize(edges);
        for (auto& g : edge_goals_) {
            g.words.resize((size_t{edges} + 63) / 64);
            if (edges % 64 != 0 && !g.words.empty()) g.words.back() &= (uint64_t{1} << (edges % 64)) - 1;
        }
    }

    uint32_t intern_input(const int32_t* next_values) {
        for (size_t k = 0; k < a_.env_vars.size(); ++k) input_scratch_[k] = next_values[a_.env_vars[k]];
        const auto [id, inserted] = inputs_.insert(input_scratch_.data());
        if (inserted) a_.inputs.insert(a_.inputs.end(), input_scratch_.begin(), input_scratch_.end());
        return id;
    }

    void expand(uint32_t s) {
        a_.codec.unpack(states_.key(s), slots_.data());
        a_.move_begin.push_back(static_cast<uint32_t>(a_.move_state.size()));
        int32_t* slots = slots_.data();
        int32_t* next = slots + n_;
        if (env_moves_.solve(slots)) {
            env_moves_.for_each(slots, [&] {
                a_.move_state.push_back(s);
                if (watch_ && watch_->watching()) watch_->add_move();
                a_.move_input.push_back(intern_input(next));
                a_.edge_begin.push_back(static_cast<uint32_t>(a_.edge_target.size()));
                // One reply into a won state stands for the others; the replies into kept
                // states stay, for the paths both players take together (diagnosis.h).
                const bool won = !lost_.won.empty() && won_moves_.solve_first(slots);
                if (won) add_edge(intern_state(next));
                const bool replied = (won && a_.one_reply) || add_replies(slots, next);
                if (!won && !replied) some_move_without_reply_ = true;
                tick();
            });
        }
        ++explored_;
        tick();
    }

    // The replies of one move that the arena keeps (ArenaOptions::one_reply); false when
    // it has none.
    bool add_replies(int32_t* slots, const int32_t* next) {
        if (a_.one_reply) {
            if (!sys_moves_.solve_first(slots)) return false;
            add_edge(intern_state(next));
            return true;
        }
        if (!sys_moves_.solve(slots)) return false;
        add_edges(slots, next);
        return true;
    }

    // The successors of one move: (x', y') for each reply y'.
    void add_edges(int32_t* slots, const int32_t* next) {
        if (keyed_) {
            // The successors' keys from the move's part and each reply's (MoveProduct::set_key).
            std::fill(move_key_.begin(), move_key_.end(), 0);
            if (states_.dense()) {
                move_key_[0] = states_.number(next, env_numbered_);
                sys_moves_.for_each_key(move_key_.data(), [&](const uint64_t* key) {
                    const auto [id, inserted] = states_.insert_number(key[0]);
                    if (inserted) check_states();
                    add_edge(id);
                });
            } else {
                StateCodec::pack_fields(env_fields_, next, move_key_.data());
                sys_moves_.for_each_key(move_key_.data(), [&](const uint64_t* key) {
                    const auto [id, inserted] = states_.insert_packed(key);
                    if (inserted) check_states();
                    add_edge(id);
                });
            }
            return;
        }
        if (states_.dense()) {
            const uint64_t base = states_.number(next, env_numbered_);
            sys_moves_.for_each(slots, [&] {
                const auto [id, inserted] = states_.insert_numbered(base + states_.number(next, sys_numbered_), next);
                if (inserted) check_states();
                add_edge(id);
            });
        } else {
            sys_moves_.for_each(slots, [&] { add_edge(intern_state(next)); });
        }
    }

    // add_edges() may compute the successors' keys without writing the slots when nothing
    // reads them per edge (no goal on edges, no forced-deadlock watch) and no free reply
    // slot is too wide for its keys to be listed.
    void set_keys() {
        keyed_ = !watch_ && edge_goals_.empty();
        if (!keyed_) return;
        std::vector<MoveProduct::KeyTerm> terms;
        if (states_.dense()) {
            for (const uint32_t v : sys_numbered_)
                terms.push_back(MoveProduct::KeyTerm{n_ + v, 0, states_.stride(v), a_.codec.lo(v)});
        } else {
            for (const auto& f : a_.codec.fields(a_.sys_vars))
                terms.push_back(MoveProduct::KeyTerm{n_ + f.var, f.word, uint64_t{1} << f.shift, f.lo});
        }
        keyed_ = sys_moves_.set_key(terms, states_.dense() ? 1 : a_.codec.words());
    }

    void add_edge(uint32_t target) {
        const auto e = static_cast<uint32_t>(a_.edge_target.size());
        a_.edge_target.push_back(target);
        if (watch_ && watch_->watching()) watch_->add_edge(a_.num_moves() - 1, target);
        for (auto& g : edge_goals_) {
            if (e / 64 >= g.words.size()) g.words.push_back(0);
            if (g.formula->eval(slots_.data())) g.words[e / 64] |= uint64_t{1} << (e % 64);
        }
        tick();
    }

    // Counts work; every 4096 steps checks the limits (memory, time) and reports progress.
    void tick() {
        if ((++ticks_ & 0xfff) == 0) check_limits();
    }

    [[nodiscard]] uint64_t working_bytes() const {
        // edge_move is filled at the end: count it now. The tables count their next growth.
        uint64_t b = a_.bytes() + a_.edge_target.size() * 4 + states_.bytes_after(4096) + inputs_.bytes_after(4096) +
                     env_moves_.cache_bytes() + sys_moves_.cache_bytes() + won_moves_.cache_bytes() + group_of_.bytes();
        for (const auto& g : edge_goals_) b += g.words.capacity() * 8;
        return b + (watch_ ? watch_->bytes() : 0);
    }

    [[nodiscard]] std::string how_far() const {
        return "while building the arena, after " + std::to_string(explored_) + " of " +
               std::to_string(states_.size()) + " states were expanded (" + std::to_string(a_.edge_target.size()) +
               " edges)";
    }

    void check_limits() {
        const uint64_t working = working_bytes();
        if (capping_ && options_.stop_at_bytes > 0 && working > options_.stop_at_bytes) {
            memory_cap_reached_ = true;
            throw CapReached{};
        }
        budget_.check(working, [this] { return how_far(); });
        if (a_.edge_target.size() > std::numeric_limits<uint32_t>::max() / 2 ||
            a_.move_state.size() > std::numeric_limits<uint32_t>::max() / 2)
            throw ResourceLimit("the arena exceeds 2^31 edges or moves " + how_far());
        const auto now = std::chrono::steady_clock::now();
        if (options_.progress && now - last_progress_ > std::chrono::seconds(1)) {
            last_progress_ = now;
            options_.progress(Progress{"arena", states_.size(), a_.edge_target.size(), 0});
        }
    }

    void finish() {
        const uint32_t n = states_.size();
        const uint64_t m = a_.edge_target.size();
        // rev_begin, rev_edge, edge_move, the fill pointers, the goal and initial bitsets.
        const uint64_t goals = std::max<size_t>(env_goal_f_.size(), 1) + std::max<size_t>(sys_goal_f_.size(), 1);
        budget_.need(working_bytes(), (uint64_t{n} + 1) * 8 + m * 8 + goals * (m / 8 + 8) + uint64_t{n} * 3 / 8, [&] {
            return "while finishing the arena (" + std::to_string(n) + " states, " + std::to_string(m) + " edges)";
        });
        a_.move_begin.push_back(static_cast<uint32_t>(a_.move_state.size()));
        a_.edge_begin.push_back(static_cast<uint32_t>(a_.edge_target.size()));
        a_.packed = states_.take_keys();
        states_ = StateTable(StateCodec(), 0);
        inputs_ = StateTable(StateCodec(), 0);
        // Reverse edges by counting sort on the target.
        a_.rev_begin.assign(size_t{n} + 1, 0);
        for (const uint32_t t : a_.edge_target) ++a_.rev_begin[t + 1];
        for (uint32_t t = 0; t < n; ++t) a_.rev_begin[t + 1] += a_.rev_begin[t];
        a_.rev_edge.resize(m);
        PodVector<uint32_t> fill(a_.rev_begin.begin(), a_.rev_begin.end() - 1);
        for (uint32_t e = 0; e < m; ++e) a_.rev_edge[fill[a_.edge_target[e]]++] = e;
        fill = {};
        a_.edge_move.reserve_exactly(m);
        for (uint32_t mv = 0; mv < a_.num_moves(); ++mv)
            a_.edge_move.insert(a_.edge_move.end(), a_.edge_begin[mv + 1] - a_.edge_begin[mv], mv);
        // An empty goal list is one TRUE goal.
        const auto edges = static_cast<uint32_t>(m);
        a_.env_goals.assign(std::max<size_t>(env_goal_f_.size(), 1), Bitset(edges, env_goal_f_.empty()));
        a_.sys_goals.assign(std::max<size_t>(sys_goal_f_.size(), 1), Bitset(edges, sys_goal_f_.empty()));
        for (const auto& g : edge_goals_)
            for (size_t w = 0; w < g.words.size(); ++w)
                for (uint64_t bits = g.words[w]; bits != 0; bits &= bits - 1)
                    (*g.bits)[g.index].set(static_cast<uint32_t>(w * 64 + static_cast<size_t>(std::countr_zero(bits))));
        edge_goals_.clear();
        // Initial conditions over the reachable states.
        a_.initial = Bitset(n);
        for (const uint32_t s : a_.init_group_states) a_.initial.set(s);
        a_.env_init = Bitset(n);
        a_.sys_init = Bitset(n);
        std::vector<int32_t> values(2 * size_t{n_}, 0);
        for (uint32_t s = 0; s < n; ++s) {
            a_.codec.unpack(a_.packed.data() + size_t{s} * a_.codec.words(), values.data());
            a_.env_init.assign(s, all_hold(env_init_, values.data()));
            a_.sys_init.assign(s, all_hold(sys_init_, values.data()));
            label(env_goal_f_, a_.env_goals, s, values.data());
            label(sys_goal_f_, a_.sys_goals, s, values.data());
        }
        GR1X_ASSERT(a_.num_states() == n && a_.rev_begin[n] == m && a_.edge_move.size() == m);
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

    const ArenaOptions& options_;
    ResourceBudget& budget_;
    uint32_t n_;
    std::vector<SlotDomain> domains_;
    std::vector<SlotDomain> move_domains_, init_domains_;  // with the collapsed variables
    Arena a_;
    StateTable states_;
    StateTable inputs_;
    std::vector<uint32_t> env_numbered_, sys_numbered_;        // states_.numbered() by player
    std::vector<StateCodec::Field> env_fields_;                // the codec's fields of the environment's variables
    std::vector<uint64_t> move_key_;                           // add_edges: a move's part of the successors' keys
    bool keyed_ = false;                                       // set_keys()
    static constexpr uint64_t kMaxChecks = uint64_t{1} << 18;  // lost_states()
    LostStates lost_;
    MoveProduct env_moves_;
    MoveProduct sys_moves_;
    MoveProduct won_moves_;  // replies into won states (LostStates::won)
    std::vector<CompiledFormula> env_init_, sys_init_, env_goal_f_, sys_goal_f_;
    std::vector<EdgeGoal> edge_goals_;
    std::vector<int32_t> slots_, input_scratch_;
    PodVector<uint32_t> group_of_;  // while the initial states are enumerated
    uint64_t explored_ = 0;
    bool some_move_without_reply_ = false;  // a deadlock to force is known
    bool capping_ = false;                  // ArenaOptions::stop_at_states, while states are expanded
    bool memory_cap_reached_ = false;       // ArenaOptions::stop_at_bytes
    std::optional<ForcedDeadlock> watch_;   // ArenaOptions::stop_at_forced_deadlock, once there is one
    uint64_t ticks_ = 0;
    std::chrono::steady_clock::time_point last_progress_;
};

}  // namespace

Arena build_arena(const Gr1Spec& spec, const ArenaOptions& options, ResourceBudget& budget) {
    return ArenaBuilder(spec, options, budget).build();
}

Arena build_arena(const Gr1Spec& spec, const ArenaOptions& options) {
    ResourceBudget budget(options.limits);
    return build_arena(spec, options, budget);
}

}  // namespace gr1x
