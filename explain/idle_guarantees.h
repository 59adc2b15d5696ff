// Guarantees that never matter for realizability. A system safety conjunct is idle when
// the system variables it reads that nothing else reads (no other safety of either side,
// no goal; initial conditions may) can always be chosen to satisfy it, whatever the other
// variables it reads hold: `Do beep if and only if you are sensing door0` when no other
// sentence mentions beep. The robot then meets it without giving anything up and nobody
// observes how, so keeping or dropping it changes no verdict, and no minimal core contains
// it. The realizability checks keep idle conjuncts (their arenas stay small) and cores
// drop them without a check.
#pragma once

#include <cstdint>
#include <vector>

#include "spec/gr1_spec.h"

namespace gr1x {

// The idle conjuncts among the SysTrans conjuncts of origin User, ascending. Conjuncts
// whose check would take more than about 2^18 evaluations are not called idle.
std::vector<uint32_t> idle_safeties(const Gr1Spec& spec);

}  // namespace gr1x
