#include "spec/workspace.h"

#include <algorithm>

namespace gr1x {

bool Workspace::are_adjacent(uint32_t a, uint32_t b) const {
    const auto key = std::minmax(a, b);
    return std::binary_search(adjacent.begin(), adjacent.end(), std::pair<uint32_t, uint32_t>(key.first, key.second));
}

std::vector<uint32_t> Workspace::neighbours(uint32_t r) const {
    std::vector<uint32_t> out;
    for (const auto& [a, b] : adjacent) {
        if (a == r) out.push_back(b);
        if (b == r) out.push_back(a);
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<std::vector<uint32_t>> Workspace::neighbour_lists() const {
    std::vector<std::vector<uint32_t>> out(regions.size());
    for (const auto& [a, b] : adjacent) {
        out[a].push_back(b);
        out[b].push_back(a);
    }
    for (auto& list : out) std::sort(list.begin(), list.end());
    return out;
}

int32_t Workspace::find(const std::string& name) const {
    for (size_t i = 0; i < regions.size(); ++i)
        if (regions[i].name == name) return static_cast<int32_t>(i);
    return -1;
}

}  // namespace gr1x
