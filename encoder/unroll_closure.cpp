#include "encoder/unroll_closure.h"

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "solver/compiled_formula.h"

namespace gr1x::encoder {
namespace {

class ClosureBuilder {
public:
    ClosureBuilder(const Gr1Spec& spec, const Counterstrategy& cs, const ClosureQuery& query,
                   const UnrollOptions& options)
        : spec_(spec),
          cs_(cs),
          query_(query),
          options_(options),
          env_(variables_of(spec.variables, Player::Env)),
          sys_(variables_of(spec.variables, Player::Sys)),
          compared_(carried(sys_)),
          out_{Unrolling{Encoding(spec.variables), {}, 1}, {}, {}, 0} {
        check();
    }

    void charge_to(ResourceBudget* budget) {
        cnf().charge_to(budget, "the closure query over " + std::to_string(query_.nodes.size()) + " nodes");
        charge_ = MemoryCharge(budget);
    }

    ClosureUnrolling build() {
        if (query_.initial_input) {
            out_.init_world = cnf().new_var();
            cnf().set_name(out_.init_world, "initial world");
        }
        add_safeties();
        add_nodes();
        add_initial_world();
        return std::move(out_);
    }

private:
    Encoding& enc() { return out_.unrolling.encoding; }
    Cnf& cnf() { return enc().cnf(); }

    void check() const {
        if (query_.nodes.empty() && !query_.initial_input) throw std::invalid_argument("unroll_closure: no node");
        if (query_.initial_input && query_.initial_input->size() != spec_.variables.size())
            throw std::invalid_argument("unroll_closure: the initial input does not match the spec's variables");
        std::set<uint32_t> in(query_.nodes.begin(), query_.nodes.end());
        for (const uint32_t q : query_.nodes) {
            if (q >= cs_.nodes.size()) throw std::invalid_argument("unroll_closure: unknown counterstrategy node");
            for (const uint32_t s : cs_.nodes[q].successors)
                if (in.count(s) == 0) throw std::invalid_argument("unroll_closure: the nodes are not closed");
        }
        for (const uint32_t q : query_.initial) {
            if (q >= cs_.nodes.size()) throw std::invalid_argument("unroll_closure: unknown initial node");
            for (const uint32_t x : env_)
                if (!query_.initial_input ||
                    (cs_.nodes[q].state.at(x) != query_.initial_input->at(x) && carries(cs_, x)))
                    throw std::invalid_argument("unroll_closure: an initial node's input is not the initial input");
        }
    }

    // Those of `vars` that the counterstrategy's states carry (the ones that tell them apart).
    [[nodiscard]] std::vector<uint32_t> carried(std::vector<uint32_t> vars) const {
        std::erase_if(vars, [&](uint32_t v) { return !carries(cs_, v); });
        return vars;
    }

    // The system part of a valuation, on the compared variables.
    [[nodiscard]] Valuation reply_of(const Valuation& v) const {
        Valuation r;
        for (const uint32_t y : compared_) r.push_back(v.at(y));
        return r;
    }

    // A clause "the system part at `step` is not `reply`" (on the compared variables), with
    // extra literals in front.
    std::vector<Lit> differs(std::vector<Lit> head, const Valuation& reply, uint32_t step) {
        for (size_t k = 0; k < compared_.size(); ++k)
            head.push_back(-enc().value_literal(compared_[k], reply[k], step));
        return head;
    }

    // Nodes with the same state and input have the same successors' states (every legal
    // reply): one selector each.
    void add_nodes() {
        std::map<std::pair<Valuation, Valuation>, Lit> seen;
        std::vector<Lit> some = out_.init_world != 0 ? std::vector<Lit>{out_.init_world} : std::vector<Lit>{};
        for (const uint32_t q : query_.nodes) {
            const CounterNode& node = cs_.nodes[q];
            Valuation input;
            for (const uint32_t x : env_) input.push_back(node.input.at(x));
            const auto [it, inserted] = seen.try_emplace({node.state, input}, 0);
            if (inserted) {
                const Var n = cnf().new_var();
                cnf().set_name(n, "node " + std::to_string(q));
                cnf().prefer(n);  // a proof visits the nodes one by one instead of ruling out all but one
                it->second = n;
                some.push_back(n);
                add_node(n, node);
                if ((seen.size() & 0xff) == 0) charge_tables(seen.size());
            }
            out_.node_lit.push_back(it->second);
        }
        cnf().add_clause(std::move(some), kHard, 0);
    }

    // The builder's own maps: per distinct node its (state, input) key, per residue its key
    // (std::map nodes of about 48 bytes, vectors with their headers).
    void charge_tables(size_t nodes) {
        const uint64_t valuation = 4 * uint64_t{num_vars()} + 16;
        const uint64_t b = nodes * (48 + 2 * 24 + 2 * valuation + 8) + residues_.size() * (48 + 24 + 16 + 4 * 8 + 4) +
                           out_.node_lit.capacity() * 4;
        charge_.set(b, [&] {
            return "while encoding the closure query, after " + std::to_string(nodes) + " of " +
                   std::to_string(query_.nodes.size()) + " nodes";
        });
    }

    // The node's safeties, each read with the node's state and input known (only the
    // system's next variables stay free), and its successors excluded.
    void add_node(Lit n, const CounterNode& node) {
        const uint32_t vars = num_vars();
        for (uint32_t v = 0; v < vars; ++v) slots_[v] = node.state.at(v);
        for (const uint32_t x : env_) slots_[vars + x] = node.input.at(x);
        for (const uint32_t c : candidates()) {
            const GroupId group = out_.unrolling.group_of_conjunct[c];
            const uint8_t value = compiled_[c].eval3(slots_.data(), known_);
            if (value == 1) continue;
            if (value == 0) {
                cnf().add_clause({-n}, group, 0);  // the conjunct forbids every reply here
                continue;
            }
            cnf().add_clause({-n, residue(c)}, group, 0);
        }
        for (uint32_t c = 0; c < closures_.size(); ++c)
            if (closures_[c])
                if (const Lit l = lost_reply_literal(c, node.input); l != 0)
                    cnf().add_clause({-n, l}, out_.unrolling.group_of_conjunct[c], 0);
        std::set<Valuation> replies;
        for (const uint32_t s : node.successors) replies.insert(reply_of(cs_.nodes[s].state));
        for (const auto& r : replies) cnf().add_clause(differs({-n}, r, 0), kHard, 0);
    }

    // The conjuncts that may constrain the node in slots_: those without a guard on a
    // known slot, and those whose guard the node meets.
    std::vector<uint32_t> candidates() const {
        std::vector<uint32_t> out = unguarded_;
        for (const auto& [slot, by_value] : guarded_)
            if (const auto it = by_value.find(slots_[slot]); it != by_value.end())
                out.insert(out.end(), it->second.begin(), it->second.end());
        return out;
    }

    // A literal equivalent to conjunct c with the known slots of slots_ in place, shared by
    // the nodes that agree on the known slots c reads.
    Lit residue(uint32_t c) {
        std::vector<int32_t> key{static_cast<int32_t>(c)};
        for (const uint32_t slot : compiled_[c].slots())
            if (known_[slot]) key.push_back(slots_[slot]);
        const auto [it, inserted] = residues_.try_emplace(std::move(key), 0);
        if (!inserted) return it->second;
        const uint32_t vars = num_vars();
        const Formula f = partially_evaluate(spec_.part(Part::SysTrans)[c].formula, [&](VarRef r) {
            const uint32_t slot = r.next ? vars + r.var : r.var;
            return known_[slot] ? std::optional<int32_t>(slots_[slot]) : std::nullopt;
        });
        // Only the system's next variables remain: the reply, encoded at step 0.
        const Formula reply = f.map_vars([](VarRef r) { return VarRef{r.var, false}; });
        it->second = enc().literal(reply, 0, out_.unrolling.group_of_conjunct[c]);
        return it->second;
    }

    // Conjunct c's lost-reply closure at the state a reply leads to from a node with `input`
    // (the environment's values known, the reply's free at step 0), shared by the nodes that
    // agree on what it reads; 0 when it holds whatever the reply.
    Lit lost_reply_literal(uint32_t c, const Valuation& input) {
        const Formula& closure = *closures_[c];
        std::vector<int32_t> key{static_cast<int32_t>(c)};
        for (const VarRef r : closure.support())
            if (spec_.variables[r.var].player == Player::Env) key.push_back(input.at(r.var));
        const auto [it, inserted] = lost_reply_lits_.try_emplace(std::move(key), 0);
        if (!inserted) return it->second;
        const Formula f = partially_evaluate(closure, [&](VarRef r) {
            return spec_.variables[r.var].player == Player::Env ? std::optional<int32_t>(input.at(r.var))
                                                                : std::nullopt;
        });
        if (!f.is_true()) it->second = enc().literal(f, 0, out_.unrolling.group_of_conjunct[c]);
        return it->second;
    }

    // Compiles every system safety conjunct and indexes those guarded by a known slot
    // (`region = r -> ...`, `door' -> ...`): a node meets few of them.
    void add_safeties() {
        out_.unrolling.group_of_conjunct = add_safety_groups(cnf(), spec_, options_);
        if (options_.lost_replies_closed) closures_ = lost_reply_closures(spec_);
        const uint32_t vars = num_vars();
        known_.assign(2 * size_t{vars}, true);
        for (const uint32_t y : sys_) known_[vars + y] = false;
        slots_.assign(2 * size_t{vars}, 0);
        const auto& conjuncts = spec_.part(Part::SysTrans);
        for (uint32_t c = 0; c < conjuncts.size(); ++c) {
            compiled_.emplace_back(conjuncts[c].formula, vars);
            uint32_t slot = 0;
            int64_t value = 0;
            if (compiled_.back().guard(slot, value) && known_[slot])
                guarded_[slot][value].push_back(c);
            else
                unguarded_.push_back(c);
        }
    }

    [[nodiscard]] uint32_t num_vars() const { return static_cast<uint32_t>(spec_.variables.size()); }

    void add_initial_world() {
        const auto& inits = spec_.part(Part::SysInit);
        out_.init_group.assign(inits.size(), kHard);
        const Lit w = out_.init_world;
        if (w == 0) return;
        const Valuation& x0 = *query_.initial_input;
        for (const uint32_t x : env_) cnf().add_clause({-w, enc().value_literal(x, x0.at(x), 0)}, kHard, 0);
        std::set<Valuation> starts;
        for (const uint32_t q : query_.initial) starts.insert(reply_of(cs_.nodes[q].state));
        for (const auto& r : starts) cnf().add_clause(differs({-w}, r, 0), kHard, 0);
        for (uint32_t c = 0; c < inits.size(); ++c) {
            const Provenance& p = inits[c].provenance;
            if (p.origin == Origin::User) out_.init_group[c] = cnf().add_group(p, c);
            enc().add(inits[c].formula, 0, out_.init_group[c], w);
        }
        for (uint32_t c = 0; c < closures_.size(); ++c)  // a start the system has lost at once
            if (closures_[c]) enc().add(*closures_[c], 0, out_.unrolling.group_of_conjunct[c], w);
    }

    const Gr1Spec& spec_;
    const Counterstrategy& cs_;
    const ClosureQuery& query_;
    const UnrollOptions& options_;
    std::vector<uint32_t> env_, sys_;
    std::vector<uint32_t> compared_;  // sys_ less the counterstrategy's dropped variables
    ClosureUnrolling out_;
    std::vector<CompiledFormula> compiled_;                                 // per SysTrans conjunct
    std::map<uint32_t, std::map<int64_t, std::vector<uint32_t>>> guarded_;  // guard slot -> value -> conjuncts
    std::vector<uint32_t> unguarded_;
    std::vector<bool> known_;     // per slot: known at a node (current values, the environment's next)
    std::vector<int32_t> slots_;  // the node being encoded
    std::map<std::vector<int32_t>, Lit> residues_;         // (conjunct, known slots it reads) -> literal
    std::vector<std::optional<Formula>> closures_;         // per SysTrans conjunct (lost_replies_closed only)
    std::map<std::vector<int32_t>, Lit> lost_reply_lits_;  // (conjunct, input values its closure reads) -> literal
    MemoryCharge charge_;                                  // the maps above, while building
};

}  // namespace

std::vector<Lit> case_literals(const ClosureUnrolling& u) {
    std::vector<Lit> out = u.node_lit;
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    if (u.init_world != 0) out.push_back(u.init_world);
    return out;
}

ClosureUnrolling unroll_closure(const Gr1Spec& spec, const Counterstrategy& cs, const ClosureQuery& query,
                                const UnrollOptions& options, ResourceBudget* budget) {
    ClosureBuilder b(spec, cs, query, options);
    b.charge_to(budget);
    return b.build();
}

}  // namespace gr1x::encoder
