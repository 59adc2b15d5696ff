// A specification with every user guarantee droppable, as the labelled-arena tests use it:
// subsets of its guarantee groups named by bit masks (bit g: group g kept).
#pragma once

#include <cstdint>
#include <vector>

#include "explain/minimize.h"
#include "solver/labelled_arena.h"

namespace gr1x::test {

struct GuaranteeFamily {
    Gr1Spec spec;
    std::vector<GuaranteeRef> groups;  // every guarantee conjunct of origin User, SysInit included
    DroppableConjuncts droppable;      // the same, by part
};

GuaranteeFamily guarantee_family(Gr1Spec spec);
// The flags of subset `bits`, in the droppable lists' order.
KeptConjuncts kept_of(const GuaranteeFamily& f, uint32_t bits);
// The same subset as one flag per group.
std::vector<bool> flags_of(const GuaranteeFamily& f, uint32_t bits);

}  // namespace gr1x::test
