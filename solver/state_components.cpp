#include "solver/state_components.h"

#include <algorithm>

namespace gr1x {

StateComponents state_components(const Arena& a) {
    const uint32_t n = a.num_states();
    std::vector<uint32_t> index(n, UINT32_MAX), low(n, 0), comp(n, UINT32_MAX), stack;
    std::vector<std::pair<uint32_t, uint32_t>> call;  // (state, next edge position)
    std::vector<bool> on_stack(n, false);
    uint32_t counter = 0, comps = 0;
    auto edges_begin = [&](uint32_t s) { return a.edge_begin[a.move_begin[s]]; };
    auto edges_end = [&](uint32_t s) { return a.edge_begin[a.move_begin[s + 1]]; };
    for (uint32_t root = 0; root < n; ++root) {
        if (index[root] != UINT32_MAX) continue;
        call.push_back({root, edges_begin(root)});
        index[root] = low[root] = counter++;
        stack.push_back(root);
        on_stack[root] = true;
        while (!call.empty()) {
            auto& [s, e] = call.back();
            if (e < edges_end(s)) {
                const uint32_t t = a.edge_target[e++];
                if (index[t] == UINT32_MAX) {
                    index[t] = low[t] = counter++;
                    stack.push_back(t);
                    on_stack[t] = true;
                    call.push_back({t, edges_begin(t)});
                } else if (on_stack[t]) {
                    low[s] = std::min(low[s], index[t]);
                }
                continue;
            }
            const uint32_t done = s;
            call.pop_back();
            if (!call.empty()) low[call.back().first] = std::min(low[call.back().first], low[done]);
            if (low[done] != index[done]) continue;
            uint32_t t = 0;
            do {
                t = stack.back();
                stack.pop_back();
                on_stack[t] = false;
                comp[t] = comps;
            } while (t != done);
            ++comps;
        }
    }
    return StateComponents{std::move(comp), comps};
}

}  // namespace gr1x
