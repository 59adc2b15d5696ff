#include "explain/idle_guarantees.h"

#include <algorithm>
#include <set>

#include "solver/compiled_formula.h"

namespace gr1x {

namespace {

constexpr uint64_t kMaxEvaluations = uint64_t{1} << 18;

// The variables a formula reads (current or next), each once.
std::set<uint32_t> variables_read(const Formula& f) {
    std::set<uint32_t> out;
    for (const VarRef r : f.support()) out.insert(r.var);
    return out;
}

// Per variable: how many conjuncts read it, of every part but the initial conditions.
std::vector<uint32_t> readers(const Gr1Spec& spec) {
    std::vector<uint32_t> out(spec.variables.size(), 0);
    for (const Part p : {Part::EnvTrans, Part::SysTrans, Part::EnvGoals, Part::SysGoals})
        for (const auto& c : spec.part(p))
            for (const uint32_t v : variables_read(c.formula)) ++out[v];
    return out;
}

// Odometer over the values of `slots` (domains from `vars`), written into `values`.
class Odometer {
public:
    Odometer(std::vector<uint32_t> slots, const std::vector<Variable>& vars, std::vector<int32_t>& values)
        : slots_(std::move(slots)), vars_(vars), values_(values) {
        reset();
    }
    void reset() {
        for (const uint32_t s : slots_) values_[s] = var(s).lo;
    }
    [[nodiscard]] uint64_t count() const {
        uint64_t n = 1;
        for (const uint32_t s : slots_) n = std::min<uint64_t>(n * var(s).domain_size(), kMaxEvaluations + 1);
        return n;
    }
    bool next() {
        for (const uint32_t s : slots_) {
            if (values_[s] < var(s).hi) {
                ++values_[s];
                return true;
            }
            values_[s] = var(s).lo;
        }
        return false;
    }

private:
    [[nodiscard]] const Variable& var(uint32_t slot) const { return vars_[slot % vars_.size()]; }
    std::vector<uint32_t> slots_;
    const std::vector<Variable>& vars_;
    std::vector<int32_t>& values_;
};

// `readers`: readers(spec); SysTrans[k] is one of them for each variable it reads.
bool idle(const Gr1Spec& spec, uint32_t k, const std::vector<uint32_t>& readers) {
    const auto n = static_cast<uint32_t>(spec.variables.size());
    const Formula& f = spec.part(Part::SysTrans)[k].formula;
    std::vector<uint32_t> chosen, given;  // slots: the private next values, the rest
    for (const VarRef r : f.support()) {
        const bool mine = spec.variables[r.var].player == Player::Sys && readers[r.var] == 1;
        (r.next && mine ? chosen : given).push_back(r.next ? n + r.var : r.var);
    }
    if (chosen.empty()) return false;
    std::vector<int32_t> values(2 * size_t{n}, 0);
    Odometer outer(given, spec.variables, values);
    Odometer inner(chosen, spec.variables, values);
    if (outer.count() * inner.count() > kMaxEvaluations) return false;
    const CompiledFormula c(f, n);
    do {
        bool met = false;
        inner.reset();
        do {
            met = c.eval(values.data());
        } while (!met && inner.next());
        if (!met) return false;
    } while (outer.next());
    return true;
}

}  // namespace

std::vector<uint32_t> idle_safeties(const Gr1Spec& spec) {
    std::vector<uint32_t> out;
    const std::vector<uint32_t> count = readers(spec);
    for (uint32_t k = 0; k < spec.part(Part::SysTrans).size(); ++k)
        if (spec.part(Part::SysTrans)[k].provenance.origin == Origin::User && idle(spec, k, count)) out.push_back(k);
    return out;
}

}  // namespace gr1x
