#include "tests/support/guarantee_family.h"

namespace gr1x::test {

namespace {
template <class Lists>
auto& list_of(Lists& lists, Part part) {
    return part == Part::SysTrans ? lists.sys_trans : part == Part::SysInit ? lists.sys_init : lists.sys_goals;
}
}  // namespace

GuaranteeFamily guarantee_family(Gr1Spec spec) {
    GuaranteeFamily f{std::move(spec), {}, {}};
    f.groups = guarantee_groups(f.spec, InitSemantics::EnvAllSysExists);
    for (const GuaranteeRef& g : f.groups) list_of(f.droppable, g.part).push_back(g.index);
    return f;
}

KeptConjuncts kept_of(const GuaranteeFamily& f, uint32_t bits) {
    KeptConjuncts k;
    for (size_t g = 0; g < f.groups.size(); ++g) list_of(k, f.groups[g].part).push_back(((bits >> g) & 1U) != 0);
    return k;
}

std::vector<bool> flags_of(const GuaranteeFamily& f, uint32_t bits) {
    std::vector<bool> keep(f.groups.size());
    for (size_t g = 0; g < keep.size(); ++g) keep[g] = ((bits >> g) & 1U) != 0;
    return keep;
}

}  // namespace gr1x::test
