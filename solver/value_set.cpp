#include "solver/value_set.h"

#include <algorithm>
#include <iterator>

namespace gr1x {

namespace {
using Values = std::vector<int32_t>;

Values meet(const Values& a, const Values& b) {
    Values out;
    out.reserve(std::min(a.size(), b.size()));
    std::set_intersection(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
    return out;
}
Values join(const Values& a, const Values& b) {
    Values out;
    out.reserve(a.size() + b.size());
    std::set_union(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
    return out;
}
Values minus(const Values& a, const Values& b) {
    Values out;
    out.reserve(a.size());
    std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
    return out;
}
}  // namespace

bool ValueSet::contains(int32_t v) const { return std::binary_search(values.begin(), values.end(), v) != complement; }

ValueSet operator&(const ValueSet& a, const ValueSet& b) {
    if (!a.complement && !b.complement) return {false, meet(a.values, b.values)};
    if (a.complement && b.complement) return {true, join(a.values, b.values)};
    return a.complement ? ValueSet{false, minus(b.values, a.values)} : ValueSet{false, minus(a.values, b.values)};
}

// De Morgan on the complemented forms, without building the negations.
ValueSet operator|(const ValueSet& a, const ValueSet& b) {
    if (!a.complement && !b.complement) return {false, join(a.values, b.values)};
    if (a.complement && b.complement) return {true, meet(a.values, b.values)};
    return a.complement ? ValueSet{true, minus(a.values, b.values)} : ValueSet{true, minus(b.values, a.values)};
}

}  // namespace gr1x
