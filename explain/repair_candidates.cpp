#include "explain/repair_candidates.h"

#include <algorithm>
#include <map>
#include <set>
#include <tuple>

namespace gr1x {

namespace {

// Internal memory (made by LTLMoP's macros) cannot be named in a sentence.
bool nameable(const Variable& v) { return v.role != VarRole::Memory; }

// Share of all valuations of the literals' variables (current and next apart) that give each
// its value.
double share(const Gr1Spec& spec, const Situation& s) {
    double p = 1;
    for (const auto* lits : {&s.state, &s.input})
        for (const Literal& l : *lits) p /= spec.variables[l.var].domain_size();
    return p;
}

// An added assumption ruling out `situations`, with the share of situations it rules out.
RepairCandidate assumption(const Gr1Spec& spec, RepairKind kind, std::vector<Situation> situations) {
    RepairCandidate c{kind, std::move(situations)};
    for (const Situation& s : c.situations) c.restriction += share(spec, s);
    return c;
}

// What a deadlock depends on: the current values and the environment's next inputs that the
// safety conjuncts forbidding every reply read.
Situation deadlock_situation(const Gr1Spec& spec, const DeadlockCase& d) {
    std::set<uint32_t> now, next;
    for (const uint32_t k : d.safety)
        for (const VarRef r : spec.part(Part::SysTrans)[k].formula.support()) {
            const Variable& v = spec.variables[r.var];
            if (!nameable(v)) continue;
            if (!r.next)
                now.insert(r.var);
            else if (v.player == Player::Env)
                next.insert(r.var);
        }
    Situation s;
    for (const uint32_t v : now)
        if (v < d.state.size()) s.state.push_back({v, d.state[v]});
    for (const uint32_t v : next)
        if (v < d.input.size()) s.input.push_back({v, d.input[v]});
    return s;
}

// The environment variables that the core's safeties and goals read (all of them when the
// core is empty).
std::set<uint32_t> env_vars_of_core(const Gr1Spec& spec, const Explanation& e) {
    std::set<uint32_t> out;
    const auto add = [&](Part p, const std::vector<uint32_t>& idx) {
        for (const uint32_t k : idx)
            for (const VarRef r : spec.part(p)[k].formula.support())
                if (spec.variables[r.var].player == Player::Env) out.insert(r.var);
    };
    add(Part::SysTrans, e.core.safety);
    add(Part::SysGoals, e.core.goals);
    if (out.empty())
        for (uint32_t v = 0; v < spec.variables.size(); ++v)
            if (spec.variables[v].player == Player::Env) out.insert(v);
    return out;
}

// The trap's nodes: the explained ones, else the whole counterstrategy.
std::vector<const CounterNode*> trap(const Explanation& e) {
    std::vector<const CounterNode*> out;
    if (!e.result.counterstrategy) return out;
    const auto& nodes = e.result.counterstrategy->nodes;
    if (e.trap_nodes.empty())
        for (const auto& n : nodes) out.push_back(&n);
    for (const uint32_t k : e.trap_nodes)
        if (k < nodes.size()) out.push_back(&nodes[k]);
    return out;
}

// Environment goals "not always `input`": one per input value the trap gives (those it gives
// in every node first), and one for all the values it always gives together.
void goal_candidates(const Gr1Spec& spec, const Explanation& e, std::vector<RepairCandidate>& out) {
    const std::vector<const CounterNode*> nodes = trap(e);
    if (nodes.empty()) return;
    std::map<Literal, uint32_t> seen;  // literal -> trap nodes giving it
    for (const uint32_t v : env_vars_of_core(spec, e)) {
        if (!nameable(spec.variables[v])) continue;
        for (const CounterNode* n : nodes)
            if (v < n->input.size()) ++seen[Literal{v, n->input[v]}];
    }
    std::vector<Literal> always;
    for (const auto& [lit, count] : seen)
        if (count == nodes.size()) always.push_back(lit);
    const auto add = [&](std::vector<Literal> input) {
        out.push_back(assumption(spec, RepairKind::EnvGoal, {Situation{{}, std::move(input)}}));
    };
    for (const Literal& l : always) add({l});
    if (always.size() > 1) add(always);
    for (const auto& [lit, count] : seen)
        if (count < nodes.size()) add({lit});
}

// Environment safeties ruling out the situations of the deadlocks: each alone, all together,
// and the same for the inputs alone (ruled out in every state).
void safety_candidates(const Gr1Spec& spec, const Explanation& e, std::vector<RepairCandidate>& out) {
    std::set<Situation> with_state, inputs;
    for (const DeadlockCase& d : e.deadlocks) {
        Situation s = deadlock_situation(spec, d);
        if (s.input.empty()) continue;  // no input forces it: no assumption can help
        with_state.insert(s);
        inputs.insert(Situation{{}, s.input});
    }
    const auto add = [&](std::vector<Situation> ss) {
        out.push_back(assumption(spec, RepairKind::EnvSafety, std::move(ss)));
    };
    for (const auto* set : {&with_state, &inputs}) {
        for (const Situation& s : *set) add({s});
        if (set->size() > 1) add({set->begin(), set->end()});
    }
}

// Environment initial conditions ruling out the counterstrategy's starts: each alone, and all
// together.
void init_candidates(const Gr1Spec& spec, const Explanation& e, std::vector<RepairCandidate>& out) {
    if (!e.result.counterstrategy) return;
    const Counterstrategy& cs = *e.result.counterstrategy;
    std::set<Situation> starts;
    for (const uint32_t k : cs.initial) {
        if (k >= cs.nodes.size()) continue;
        Situation s;
        for (uint32_t v = 0; v < spec.variables.size() && v < cs.nodes[k].state.size(); ++v)
            if (spec.variables[v].player == Player::Env && nameable(spec.variables[v]) && carries(cs, v))
                s.input.push_back({v, cs.nodes[k].state[v]});
        if (!s.input.empty()) starts.insert(std::move(s));
    }
    const auto add = [&](std::vector<Situation> ss) {
        out.push_back(assumption(spec, RepairKind::EnvInit, std::move(ss)));
    };
    for (const Situation& s : starts) add({s});
    if (starts.size() > 1 && starts.size() <= 8) add({starts.begin(), starts.end()});
}

// The situations of the trap in which core safety `k` must give way: the deadlocks it takes
// part in (what the colliding safeties read), or the livelock trap's states (the robot's
// place and the current values `k` reads).
std::set<Situation> weakening_situations(const Gr1Spec& spec, const Explanation& e, uint32_t k) {
    std::set<Situation> out;
    for (const DeadlockCase& d : e.deadlocks)
        if (std::find(d.safety.begin(), d.safety.end(), k) != d.safety.end()) out.insert(deadlock_situation(spec, d));
    if (!e.deadlocks.empty()) return out;
    std::set<uint32_t> now;
    if (spec.workspace) now.insert(spec.workspace->location_var);
    for (const VarRef r : spec.part(Part::SysTrans)[k].formula.support())
        if (!r.next && nameable(spec.variables[r.var])) now.insert(r.var);
    for (const CounterNode* n : trap(e)) {
        Situation s;
        for (const uint32_t v : now)
            if (v < n->state.size()) s.state.push_back({v, n->state[v]});
        if (!s.state.empty()) out.insert(std::move(s));
    }
    return out;
}

// Each user safety of the core kept outside the trap's situations: outside each alone, and
// outside all of them.
void weaken_candidates(const Gr1Spec& spec, const Explanation& e, std::vector<RepairCandidate>& out) {
    for (const uint32_t k : e.core.safety) {
        const Provenance& pv = spec.part(Part::SysTrans)[k].provenance;
        if (pv.origin != Origin::User || pv.pos.line == 0) continue;
        const std::set<Situation> ss = weakening_situations(spec, e, k);
        const auto add = [&](std::vector<Situation> v) {
            RepairCandidate c = assumption(spec, RepairKind::WeakenGuarantee, std::move(v));
            c.part = Part::SysTrans;
            c.index = k;
            out.push_back(std::move(c));
        };
        for (const Situation& s : ss) add({s});
        if (ss.size() > 1 && ss.size() <= 8) add({ss.begin(), ss.end()});
    }
}

// The removal of each sentence of the core, then of each robot start, once per sentence.
void drop_candidates(const Gr1Spec& spec, const Explanation& e, std::vector<RepairCandidate>& out) {
    std::set<std::tuple<std::string, uint32_t>> lines;
    const auto add = [&](Part p, const std::vector<uint32_t>& idx) {
        for (const uint32_t k : idx) {
            const Provenance& pv = spec.part(p)[k].provenance;
            if (pv.origin != Origin::User || pv.pos.line == 0) continue;
            if (!lines.insert({pv.pos.file, pv.pos.line}).second) continue;
            RepairCandidate c{RepairKind::DropGuarantee, {}, p, k};
            out.push_back(std::move(c));
        }
    };
    add(Part::SysGoals, e.core.goals);
    add(Part::SysTrans, e.core.safety);
    std::vector<uint32_t> starts(spec.part(Part::SysInit).size());
    for (uint32_t k = 0; k < starts.size(); ++k) starts[k] = k;
    add(Part::SysInit, starts);
}

}  // namespace

std::vector<RepairCandidate> repair_candidates(const Gr1Spec& spec, const Explanation& e) {
    std::vector<RepairCandidate> out;
    goal_candidates(spec, e, out);
    safety_candidates(spec, e, out);
    init_candidates(spec, e, out);
    weaken_candidates(spec, e, out);
    drop_candidates(spec, e, out);
    std::stable_sort(out.begin(), out.end(), [](const RepairCandidate& a, const RepairCandidate& b) {
        return std::tuple(a.kind, a.situations.size(), a.restriction) <
               std::tuple(b.kind, b.situations.size(), b.restriction);
    });
    std::set<std::pair<RepairKind, std::vector<Situation>>> distinct;
    std::set<std::tuple<uint32_t, std::vector<Situation>>> weakened;
    std::erase_if(out, [&](const RepairCandidate& c) {
        if (c.kind == RepairKind::WeakenGuarantee) return !weakened.insert({c.index, c.situations}).second;
        return c.kind != RepairKind::DropGuarantee && !distinct.insert({c.kind, c.situations}).second;
    });
    return out;
}

}  // namespace gr1x
