// The limits of one solve (--max-states, --max-memory, --timeout) and the memory that its
// finished structures hold, checked by every phase while it works: a limit reached is a
// ResourceLimit (exit 3) that says where and how far the work got.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "spec/source_error.h"

namespace gr1x {

// A point in time after which a solve stops, with the --timeout it came from (for messages).
struct Deadline {
    std::chrono::steady_clock::time_point at;
    double seconds = 0;
    // `seconds` from now.
    static Deadline after(double seconds);
};

struct ResourceLimits {
    uint64_t max_states = 20'000'000;
    uint64_t max_memory_bytes = 16ULL << 30;
    std::optional<Deadline> deadline;
};

class ResourceBudget {
public:
    explicit ResourceBudget(ResourceLimits limits) : limits_(limits) {}

    [[nodiscard]] const ResourceLimits& limits() const { return limits_; }
    // Bytes held by structures that outlive the current phase (the arena while the
    // fixpoints run, the ranks while the strategy is built); counted in every check.
    void hold(uint64_t bytes) { held_ += bytes; }
    void release(uint64_t bytes) { held_ -= bytes < held_ ? bytes : held_; }
    [[nodiscard]] uint64_t held() const { return held_; }
    // The bytes that may still be allocated beside the held ones and `working`.
    [[nodiscard]] uint64_t room(uint64_t working) const {
        const uint64_t used = held_ + working;
        return used < limits_.max_memory_bytes ? limits_.max_memory_bytes - used : 0;
    }

    // Throws ResourceLimit when the held bytes and `working` (the current phase's own)
    // exceed --max-memory, or the deadline has passed. `how_far()` is called only then:
    // "in <phase>, after <progress>".
    template <class HowFar>
    void check(uint64_t working, HowFar&& how_far) const {
        if (held_ + working > limits_.max_memory_bytes) memory_exceeded(held_ + working, how_far());
        if (limits_.deadline && std::chrono::steady_clock::now() > limits_.deadline->at) timed_out(how_far());
    }
    // The same for a structure of `bytes` about to be allocated by the current phase.
    template <class HowFar>
    void need(uint64_t working, uint64_t bytes, HowFar&& how_far) const {
        check(working + bytes, how_far);
    }
    template <class HowFar>
    void check_states(uint64_t states, HowFar&& how_far) const {
        if (states > limits_.max_states) states_exceeded(how_far());
    }

private:
    [[noreturn]] void memory_exceeded(uint64_t bytes, const std::string& where) const;
    [[noreturn]] void timed_out(const std::string& where) const;
    [[noreturn]] void states_exceeded(const std::string& where) const;

    ResourceLimits limits_;
    uint64_t held_ = 0;
};

// "1.50 MiB", "64.2 MiB", "320 KiB", "12 GiB" (for the messages of the limits).
std::string byte_size(uint64_t bytes);

}  // namespace gr1x
