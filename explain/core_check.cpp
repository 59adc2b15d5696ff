// Verifying a core by realizability, and converting between cores and guarantee groups.
#include "explain/core_check.h"

#include <algorithm>
#include <set>

namespace gr1x {

std::vector<bool> keep_vector(const std::vector<GuaranteeRef>& groups, const CoreSet& core) {
    std::vector<bool> keep(groups.size(), false);
    for (size_t g = 0; g < groups.size(); ++g) {
        const Part p = groups[g].part;
        const auto& list = p == Part::SysGoals ? core.goals : p == Part::SysInit ? core.init : core.safety;
        keep[g] = std::find(list.begin(), list.end(), groups[g].index) != list.end();
    }
    return keep;
}

CoreSet core_of(const std::vector<GuaranteeRef>& groups) {
    CoreSet c;
    for (const auto& g : groups) {
        if (g.part == Part::SysTrans) c.safety.push_back(g.index);
        if (g.part == Part::SysGoals) c.goals.push_back(g.index);
        if (g.part == Part::SysInit) c.init.push_back(g.index);
    }
    return c;
}

CoreSet core_of(const std::vector<GuaranteeRef>& groups, const std::vector<bool>& keep) {
    std::vector<GuaranteeRef> kept;
    for (size_t g = 0; g < groups.size(); ++g)
        if (keep[g]) kept.push_back(groups[g]);
    return core_of(kept);
}

std::vector<uint32_t> user_initial_conditions(const Gr1Spec& spec) {
    std::vector<uint32_t> out;
    for (uint32_t k = 0; k < spec.part(Part::SysInit).size(); ++k)
        if (spec.part(Part::SysInit)[k].provenance.origin == Origin::User) out.push_back(k);
    return out;
}

namespace {
constexpr uint64_t kStatesFactor = 16;
constexpr uint64_t kLeastBytes = uint64_t{64} << 20;
uint64_t states_cap(const Explanation& e) {
    return kStatesFactor * std::max<uint64_t>(e.result.stats.states, 1U << 12);
}
}  // namespace

FocusLimits focus_limits(const Explanation& e, size_t groups) {
    const uint64_t checks = std::max<uint64_t>(groups, kStatesFactor);
    return {states_cap(e), std::max(kLeastBytes, checks * e.result.stats.arena_bytes)};
}

FocusLimits check_cap(const Explanation& e, size_t groups) {
    const uint64_t factor = std::max<uint64_t>(groups, 64);
    return {states_cap(e), std::max(kLeastBytes, factor * e.result.stats.arena_bytes)};
}

size_t core_size(const CoreSet& core) { return core.safety.size() + core.init.size() + core.goals.size(); }

std::vector<std::string> generated_sources(const Gr1Spec& spec, const std::vector<uint32_t>& safety) {
    std::set<std::string> out;
    for (const uint32_t k : safety) {
        const Provenance& p = spec.part(Part::SysTrans).at(k).provenance;
        if (p.origin == Origin::Generated && !p.via.empty()) out.insert(p.via);
    }
    return {out.begin(), out.end()};
}

}  // namespace gr1x
