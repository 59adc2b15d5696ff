// Between cores (explanation.h) and the guarantee groups of minimization (minimize.h).
#pragma once

#include <string>
#include <vector>

#include "explain/explanation.h"
#include "explain/minimize.h"

namespace gr1x {

// Which of `groups` a core keeps: its safety conjuncts, initial conditions and goals.
std::vector<bool> keep_vector(const std::vector<GuaranteeRef>& groups, const CoreSet& core);
// The core made of `groups`.
CoreSet core_of(const std::vector<GuaranteeRef>& groups);
// The core made of the groups that `keep` keeps (keep_vector's inverse).
CoreSet core_of(const std::vector<GuaranteeRef>& groups, const std::vector<bool>& keep);
// Every SysInit conjunct of origin User, by index: under env-all-sys-exists the starting
// core of a method that does not look at the initial conditions (the unrollings).
std::vector<uint32_t> user_initial_conditions(const Gr1Spec& spec);
// The most a labelled arena of the explanation's checks over `groups` guarantee groups may
// hold (RealizabilityOracle::focus): a multiple of the whole spec's arena, in states, and in
// bytes one that grows with the checks expected (one per group); beyond, checks rebuild
// their arenas (each as small as the verdict-only solve makes it).
FocusLimits focus_limits(const Explanation& e, size_t groups);
// The most a check's own arena may hold (RealizabilityOracle::set_check_cap), with `groups`
// guarantee groups: 16 times the whole spec's states, and in bytes its arena's times the
// groups, at least 64 (a subset of the guarantees leaves the robot more replies per state).
FocusLimits check_cap(const Explanation& e, size_t groups);
// The number of conjuncts a core names.
size_t core_size(const CoreSet& core);
// What produced the generated ones among `safety` (SysTrans indices): their provenance's
// `via` ("monitor m", "counter c", ...), sorted, each once. The user lines are not counted.
std::vector<std::string> generated_sources(const Gr1Spec& spec, const std::vector<uint32_t>& safety);

}  // namespace gr1x
