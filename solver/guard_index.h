// Conjuncts indexed by a guard `slot = value -> ...` over a slot whose value is known: at
// given slot values only the unguarded ones and those whose guard holds can be false.
#pragma once

#include <algorithm>
#include <cstdint>
#include <unordered_map>
#include <utility>
#include <vector>

#include "solver/compiled_formula.h"

namespace gr1x {

class GuardIndex {
public:
    // Adds conjunct `id`, indexed by its guard when it has one over a slot with known(slot).
    template <class Known>
    void add(uint32_t id, const CompiledFormula& f, Known&& known) {
        uint32_t slot = 0;
        int64_t value = 0;
        if (!f.guard(slot, value) || !known(slot)) {
            unguarded_.push_back(id);
            return;
        }
        auto it = std::find_if(by_slot_.begin(), by_slot_.end(), [&](const auto& b) { return b.first == slot; });
        if (it == by_slot_.end()) it = by_slot_.insert(by_slot_.end(), {slot, {}});
        it->second[value].push_back(id);
    }

    // Calls visit(id) for the unguarded conjuncts, then for those whose guard holds at
    // `slots`, while visit returns true; returns whether every call did.
    template <class Visit>
    bool for_each(const int32_t* slots, Visit&& visit) const {
        for (const uint32_t id : unguarded_)
            if (!visit(id)) return false;
        for (const auto& [slot, by_value] : by_slot_) {
            const auto it = by_value.find(slots[slot]);
            if (it == by_value.end()) continue;  // every guard on this slot false: all true
            for (const uint32_t id : it->second)
                if (!visit(id)) return false;
        }
        return true;
    }

private:
    std::vector<uint32_t> unguarded_;
    std::vector<std::pair<uint32_t, std::unordered_map<int64_t, std::vector<uint32_t>>>> by_slot_;
};

}  // namespace gr1x
