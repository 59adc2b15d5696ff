#include "solver/state_components.h"

#include <algorithm>

namespace gr1x {

namespace {

constexpr uint32_t kUnvisited = UINT32_MAX;

// Tarjan's search over the state graph, with an explicit call stack.
class TarjanSearch {
public:
    explicit TarjanSearch(const Arena& a)
        : a_(a),
          index_(a.num_states(), kUnvisited),
          low_(a.num_states(), 0),
          comp_(a.num_states(), kUnvisited),
          on_stack_(a.num_states(), false) {}

    StateComponents run() && {
        for (uint32_t root = 0; root < a_.num_states(); ++root)
            if (index_[root] == kUnvisited) search_from(root);
        return StateComponents{std::move(comp_), comps_};
    }

private:
    [[nodiscard]] uint32_t edges_begin(uint32_t s) const { return a_.edge_begin[a_.move_begin[s]]; }
    [[nodiscard]] uint32_t edges_end(uint32_t s) const { return a_.edge_begin[a_.move_begin[s + 1]]; }

    // Every state reachable from `root` that no earlier search visited gets its component.
    void search_from(uint32_t root) {
        visit(root);
        while (!call_.empty()) {
            auto& [s, e] = call_.back();
            if (e < edges_end(s))
                follow(s, a_.edge_target[e++]);
            else
                finish();
        }
    }

    // Numbers `s`, puts it on the component stack and calls the search on it.
    void visit(uint32_t s) {
        index_[s] = low_[s] = counter_++;
        stack_.push_back(s);
        on_stack_[s] = true;
        call_.push_back({s, edges_begin(s)});
    }

    // The edge s -> t: a call on a new state, or a lower link to one on the stack.
    void follow(uint32_t s, uint32_t t) {
        if (index_[t] == kUnvisited)
            visit(t);
        else if (on_stack_[t])
            low_[s] = std::min(low_[s], index_[t]);
    }

    // Returns from the call on the top state: passes its link to the caller, and closes
    // its component when it is the component's root.
    void finish() {
        const uint32_t done = call_.back().first;
        call_.pop_back();
        if (!call_.empty()) low_[call_.back().first] = std::min(low_[call_.back().first], low_[done]);
        if (low_[done] == index_[done]) pop_component(done);
    }

    // The states above and including `root` on the stack form one component.
    void pop_component(uint32_t root) {
        uint32_t t = 0;
        do {
            t = stack_.back();
            stack_.pop_back();
            on_stack_[t] = false;
            comp_[t] = comps_;
        } while (t != root);
        ++comps_;
    }

    const Arena& a_;
    std::vector<uint32_t> index_, low_, comp_, stack_;
    std::vector<std::pair<uint32_t, uint32_t>> call_;  // (state, next edge position)
    std::vector<bool> on_stack_;
    uint32_t counter_ = 0, comps_ = 0;
};

}  // namespace

StateComponents state_components(const Arena& a) { return TarjanSearch(a).run(); }

}  // namespace gr1x
