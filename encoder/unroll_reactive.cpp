#include "encoder/unroll_reactive.h"

#include <map>
#include <stdexcept>
#include <string>

namespace gr1x::encoder {
namespace {

class ReactiveBuilder {
public:
    ReactiveBuilder(const Gr1Spec& spec, const Counterstrategy& cs, const ReactiveQuery& query,
                    const UnrollOptions& options)
        : spec_(spec),
          cs_(cs),
          query_(query),
          options_(options),
          d_(query.depth),
          column_(cs.nodes.size(), -1),
          out_{Unrolling{Encoding(spec.variables), {}, query.depth}, query.trap, {}, {}, {}, {}} {
        check();
    }

    void charge_to(ResourceBudget* budget) {
        cnf().charge_to(budget, "the reactive unrolling at depth " + std::to_string(d_));
    }

    ReactiveUnrolling build() {
        enc().ensure_step(d_);
        make_variables();
        add_start();
        add_one_node_per_state();
        add_states();
        for (uint32_t t = 0; t < d_; ++t) add_move(t);
        add_safeties();
        add_goal();
        add_win();
        return std::move(out_);
    }

private:
    Encoding& enc() { return out_.unrolling.encoding; }
    Cnf& cnf() { return enc().cnf(); }
    [[nodiscard]] size_t width() const { return out_.trap.size(); }

    void check() {
        for (size_t i = 0; i < query_.trap.size(); ++i) {
            const uint32_t q = query_.trap[i];
            if (q >= cs_.nodes.size()) throw std::invalid_argument("unroll_reactive: unknown counterstrategy node");
            column_[q] = static_cast<int64_t>(i);
        }
        for (const uint32_t q : query_.start)
            if (q >= cs_.nodes.size() || column_[q] < 0)
                throw std::invalid_argument("unroll_reactive: a start node is not in the trap");
        if (query_.trap.empty()) throw std::invalid_argument("unroll_reactive: empty trap");
        if (query_.goal) goal_ = system_goal(spec_, *query_.goal);
    }

    Lit named_var(const std::string& name, uint32_t t) {
        const Var v = cnf().new_var();
        cnf().set_name(v, name + "@" + std::to_string(t));
        return v;
    }

    void make_variables() {
        std::vector<char> may_start(width(), query_.start.empty() ? 1 : 0);
        for (const uint32_t q : query_.start) may_start[static_cast<size_t>(column_[q])] = 1;
        out_.node_lit.assign(d_ + 1, std::vector<Lit>(width(), 0));
        for (uint32_t t = 0; t <= d_; ++t)
            for (size_t i = 0; i < width(); ++i)
                if (t > 0 || may_start[i]) out_.node_lit[t][i] = named_var("node " + std::to_string(out_.trap[i]), t);
        for (uint32_t t = 0; t < d_; ++t) out_.run.push_back(named_var("run", t));
        out_.escape.assign(d_ + 1, 0);
        for (uint32_t t = 1; t <= d_; ++t) out_.escape[t] = named_var("escape", t);
    }

    void add_start() {
        std::vector<Lit> c;
        for (const Lit n : out_.node_lit[0])
            if (n != 0) c.push_back(n);
        cnf().add_clause(std::move(c), kHard, 0);
    }

    void add_one_node_per_state() {
        std::map<Valuation, std::vector<size_t>> same;
        for (size_t i = 0; i < width(); ++i) same[cs_.nodes[out_.trap[i]].state].push_back(i);
        for (uint32_t t = 0; t <= d_; ++t)
            for (const auto& [state, columns] : same)
                for (size_t a = 0; a < columns.size(); ++a)
                    for (size_t b = a + 1; b < columns.size(); ++b) {
                        const Lit x = out_.node_lit[t][columns[a]];
                        const Lit y = out_.node_lit[t][columns[b]];
                        if (x != 0 && y != 0) cnf().add_clause({-x, -y}, kHard, t);
                    }
    }

    void add_states() {
        const auto vars = all_variables(spec_.variables);
        for (uint32_t t = 0; t <= d_; ++t)
            for (size_t i = 0; i < width(); ++i) {
                const Lit n = out_.node_lit[t][i];
                if (n == 0) continue;
                const Valuation& s = cs_.nodes[out_.trap[i]].state;
                for (const uint32_t v : vars) cnf().add_clause({-n, enc().value_literal(v, s.at(v), t)}, kHard, t);
            }
    }

    // The clauses of move t -> t + 1: prefix, delta_e, delta_s and escape.
    void add_move(uint32_t t) {
        const Lit run = out_.run[t];
        const Lit esc = out_.escape[t + 1];
        if (t > 0) cnf().add_clause({-run, out_.run[t - 1]}, kHard, t);
        cnf().add_clause({-esc, run}, kHard, t + 1);
        std::vector<Lit> inside{-run};
        for (size_t i = 0; i < width(); ++i) {
            const Lit n = out_.node_lit[t][i];
            if (n == 0) continue;
            inside.push_back(n);
            add_node_move(t, i);
        }
        cnf().add_clause(std::move(inside), kHard, t);
    }

    void add_node_move(uint32_t t, size_t i) {
        const Lit run = out_.run[t];
        const Lit esc = out_.escape[t + 1];
        const Lit n = out_.node_lit[t][i];
        const CounterNode& node = cs_.nodes[out_.trap[i]];
        for (const uint32_t x : variables_of(spec_.variables, Player::Env))
            cnf().add_clause({-run, -n, enc().value_literal(x, node.input.at(x), t + 1)}, kHard, t + 1);
        std::vector<Lit> next{-run, -n, esc};
        for (const uint32_t q : node.successors) {
            if (q >= cs_.nodes.size() || column_[q] < 0) continue;  // outside S: an escape
            next.push_back(out_.node_lit[t + 1][static_cast<size_t>(column_[q])]);
            std::vector<Lit> differs{-esc, -n};
            const Valuation& s = cs_.nodes[q].state;
            for (uint32_t v = 0; v < s.size(); ++v) differs.push_back(-enc().value_literal(v, s[v], t + 1));
            cnf().add_clause(std::move(differs), kHard, t + 1);
        }
        cnf().add_clause(std::move(next), kHard, t + 1);
    }

    void add_safeties() {
        out_.unrolling.group_of_conjunct = add_safety_groups(cnf(), spec_, options_);
        const auto& conjuncts = spec_.part(Part::SysTrans);
        for (uint32_t t = 0; t < d_; ++t)
            for (uint32_t c = 0; c < conjuncts.size(); ++c)
                enc().add(conjuncts[c].formula, t, out_.unrolling.group_of_conjunct[c], out_.run[t]);
    }

    void add_goal() {
        const bool transition = goal_.has_next();
        out_.win.assign(d_ + 1, 0);
        if (!query_.goal) return;
        for (uint32_t t = 0; t <= d_; ++t) {
            if (transition && t == d_) break;
            const Lit w = named_var("win", t);
            out_.win[t] = w;
            if (transition)
                cnf().add_clause({-w, out_.run[t]}, kHard, t);
            else if (t > 0)
                cnf().add_clause({-w, out_.run[t - 1]}, kHard, t);
            enc().add(goal_, t, kHard, w);
            for (size_t i = 0; i < width(); ++i)  // a deadlocked robot loses whatever the goal says
                if (cs_.nodes[out_.trap[i]].deadlock && out_.node_lit[t][i] != 0)
                    cnf().add_clause({-w, -out_.node_lit[t][i]}, kHard, t);
        }
    }

    void add_win() {
        std::vector<Lit> c;
        for (const Lit w : out_.win)
            if (w != 0) c.push_back(w);
        for (const Lit e : out_.escape)
            if (e != 0) c.push_back(e);
        cnf().add_clause(std::move(c), kHard, d_);
    }

    const Gr1Spec& spec_;
    const Counterstrategy& cs_;
    const ReactiveQuery& query_;
    const UnrollOptions& options_;
    uint32_t d_;
    std::vector<int64_t> column_;  // node id -> column in the trap, -1 outside
    Formula goal_;
    ReactiveUnrolling out_;
};

}  // namespace

ReactiveUnrolling unroll_reactive(const Gr1Spec& spec, const Counterstrategy& cs, const ReactiveQuery& query,
                                  const UnrollOptions& options, ResourceBudget* budget) {
    ReactiveBuilder b(spec, cs, query, options);
    b.charge_to(budget);
    return b.build();
}

ReactivePlay decode_play(const ReactiveUnrolling& u, const SatSolver& solver) {
    ReactivePlay play;
    const Encoding& enc = u.unrolling.encoding;
    auto holds = [&](Lit l) { return l != 0 && solver.model_value_of(l); };
    for (uint32_t t = 0; t < u.node_lit.size(); ++t) {
        std::optional<uint32_t> node;
        for (size_t i = 0; i < u.trap.size(); ++i)
            if (holds(u.node_lit[t][i])) node = u.trap[i];
        const bool escaped = holds(u.escape[t]);
        play.nodes.push_back(escaped ? std::nullopt : node);
        play.states.push_back(enc.decode(solver, t));
        play.end = t;
        play.escaped = escaped;
        if (escaped || holds(u.win[t])) break;
    }
    return play;
}

}  // namespace gr1x::encoder
