// The limits of one solve (--max-states, --max-memory, --timeout) and the memory that its
// finished structures hold, checked by every phase while it works: a limit reached is a
// ResourceLimit (exit 3) that says where and how far the work got.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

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

// A cap of a nested phase (ResourceBudget::within) was reached, not a limit of the run: the
// caller may give up that phase and go on.
class OwnCapReached : public ResourceLimit {
public:
    using ResourceLimit::ResourceLimit;
};

class ResourceBudget {
public:
    explicit ResourceBudget(ResourceLimits limits) : limits_(limits) {}

    [[nodiscard]] const ResourceLimits& limits() const { return limits_; }
    // Bytes held by structures that outlive the current phase (the arena while the
    // fixpoints run, the ranks while the strategy is built); counted in every check.
    void hold(uint64_t bytes) {
        held_ += bytes;
        note(held_);
    }
    void release(uint64_t bytes) { held_ -= bytes < held_ ? bytes : held_; }
    [[nodiscard]] uint64_t held() const { return held_; }
    // The most bytes (held, and a phase's working ones) that this budget and the copies taken
    // from it counted at a hold or a check: the account's peak, which --stats reports.
    [[nodiscard]] uint64_t peak() const { return *peak_; }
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
        note(held_ + working);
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
    // The same budget with at most `states` states per arena and at most `bytes` held or
    // allocated beyond what it holds now (a nested phase's own caps). Where a cap is below
    // the limit of the run, reaching it throws OwnCapReached. With `run_limits_too`, the
    // run's limits of states and memory are such caps as well (for a phase that can give
    // up): only the deadline still stops the run.
    [[nodiscard]] ResourceBudget within(uint64_t states, uint64_t bytes, bool run_limits_too = false) const {
        ResourceBudget b = *this;
        if (states < b.limits_.max_states || run_limits_too) {
            b.limits_.max_states = std::min(states, b.limits_.max_states);
            b.capped_states_ = true;
        }
        const uint64_t room = b.limits_.max_memory_bytes - std::min(held_, b.limits_.max_memory_bytes);
        if (bytes < room || run_limits_too) {
            b.limits_.max_memory_bytes = held_ + std::min(bytes, room);
            b.capped_memory_ = true;
        }
        return b;
    }

private:
    void note(uint64_t bytes) const {
        if (bytes > *peak_) *peak_ = bytes;
    }
    [[noreturn]] void memory_exceeded(uint64_t bytes, const std::string& where) const;
    [[noreturn]] void timed_out(const std::string& where) const;
    [[noreturn]] void states_exceeded(const std::string& where) const;

    ResourceLimits limits_;
    uint64_t held_ = 0;
    bool capped_states_ = false;                                      // within() lowered max_states
    bool capped_memory_ = false;                                      // within() lowered max_memory_bytes
    std::shared_ptr<uint64_t> peak_ = std::make_shared<uint64_t>(0);  // shared with the copies
};

// The bytes one structure of the current phase holds, counted in a budget while the charge
// lives and released when it ends: the one way the phases after the arena (the explanation,
// repair, play) charge what they build. A nested solve takes a copy of the budget (it counts
// what its caller holds; what the solve itself holds goes with the copy). Without a budget a
// charge counts nothing.
class MemoryCharge {
public:
    explicit MemoryCharge(ResourceBudget* budget = nullptr) : budget_(budget) {}
    MemoryCharge(MemoryCharge&& o) noexcept : budget_(o.budget_), bytes_(o.bytes_) { o.bytes_ = 0; }
    MemoryCharge& operator=(MemoryCharge&& o) noexcept {
        if (this != &o) {
            drop();
            budget_ = o.budget_;
            bytes_ = o.bytes_;
            o.bytes_ = 0;
        }
        return *this;
    }
    MemoryCharge(const MemoryCharge&) = delete;
    MemoryCharge& operator=(const MemoryCharge&) = delete;
    ~MemoryCharge() { drop(); }

    // Counts `bytes` (instead of what it counted), then checks the limits (memory and
    // time): ResourceLimit "... <how_far()>" beyond.
    template <class HowFar>
    void set(uint64_t bytes, HowFar&& how_far) {
        if (budget_ == nullptr) return;
        budget_->release(bytes_);
        budget_->hold(bytes);
        bytes_ = bytes;
        budget_->check(0, how_far);
    }
    [[nodiscard]] uint64_t bytes() const { return bytes_; }
    [[nodiscard]] ResourceBudget* budget() const { return budget_; }

private:
    void drop() {
        if (budget_ != nullptr) budget_->release(bytes_);
        bytes_ = 0;
    }

    ResourceBudget* budget_;
    uint64_t bytes_ = 0;
};

// The heap bytes a vector of values (not what they own) holds: its capacity and the allocator's header
// (16 bytes, glibc's malloc).
template <class T>
[[nodiscard]] uint64_t heap_bytes(const std::vector<T>& v) {
    return v.capacity() == 0 ? 0 : v.capacity() * sizeof(T) + 16;
}

// Runs f(); a ResourceLimit it throws says also in which phase: "<its message> (in <phase()>)".
template <class Phase, class F>
decltype(auto) in_phase(Phase&& phase, F&& f) {
    try {
        return f();
    } catch (const OwnCapReached& e) {
        throw OwnCapReached(std::string(e.what()) + " (in " + phase() + ")");
    } catch (const ResourceLimit& e) {
        throw ResourceLimit(std::string(e.what()) + " (in " + phase() + ")");
    }
}

// "1.50 MiB", "64.2 MiB", "320 KiB", "12 GiB" (for the messages of the limits).
std::string byte_size(uint64_t bytes);

}  // namespace gr1x
