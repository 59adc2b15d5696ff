// The iteration order of a Python 2.7 dict with str keys (64-bit CPython, no hash
// randomization). LTLMoP's decomposition keeps its pieces in such a dict, so the order in
// which it writes the decomposed map, and thus the number of each piece in its region bits,
// is this order.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace gr1x::ltlmop {

class PythonDictOrder {
public:
    PythonDictOrder();
    // `d[key] = ...`: a new key takes a slot; an existing one keeps its place.
    void insert(std::string_view key);
    // `del d[key]` (no effect when absent).
    void erase(std::string_view key);
    // The keys as `d.keys()` lists them.
    [[nodiscard]] std::vector<std::string> keys() const;

private:
    struct Slot {
        std::string key;
        uint64_t hash = 0;
        enum class State : uint8_t { Empty, Used, Dummy } state = State::Empty;
    };
    [[nodiscard]] size_t lookup(std::string_view key, uint64_t hash) const;
    void resize(size_t min_used);

    std::vector<Slot> table_;
    size_t fill_ = 0;  // used and dummy slots
    size_t used_ = 0;
};

// CPython 2.7's hash of a str (as an unsigned 64-bit pattern).
[[nodiscard]] uint64_t python2_str_hash(std::string_view s);

}  // namespace gr1x::ltlmop
