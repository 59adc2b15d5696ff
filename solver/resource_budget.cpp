#include "solver/resource_budget.h"

#include <cmath>
#include <cstdio>

namespace gr1x {

Deadline Deadline::after(double seconds) {
    const auto span =
        std::chrono::duration_cast<std::chrono::steady_clock::duration>(std::chrono::duration<double>(seconds));
    return Deadline{std::chrono::steady_clock::now() + span, seconds};
}

std::string byte_size(uint64_t bytes) {
    const char* units[] = {"bytes", "KiB", "MiB", "GiB", "TiB"};
    double v = static_cast<double>(bytes);
    size_t u = 0;
    while (v >= 1024 && u + 1 < std::size(units)) {
        v /= 1024;
        ++u;
    }
    char text[32];
    if (u == 0)
        std::snprintf(text, sizeof text, "%llu bytes", static_cast<unsigned long long>(bytes));
    else  // a whole number as it is, else three significant digits (64 MiB, 64.2 MiB, 1.50 GiB)
        std::snprintf(text, sizeof text,
                      v == std::floor(v) || v >= 100 ? "%.0f %s"
                      : v < 10                       ? "%.2f %s"
                                                     : "%.1f %s",
                      v, units[u]);
    return text;
}

void ResourceBudget::memory_exceeded(uint64_t bytes, const std::string& where) const {
    const std::string rest = byte_size(limits_.max_memory_bytes) + " (" + byte_size(bytes) + " needed) " + where;
    if (capped_memory_) throw OwnCapReached("beyond a cap of " + rest);
    throw ResourceLimit("beyond --max-memory " + rest);
}

void ResourceBudget::timed_out(const std::string& where) const {
    char seconds[32];
    std::snprintf(seconds, sizeof seconds, "%g", limits_.deadline ? limits_.deadline->seconds : 0.0);
    throw ResourceLimit(std::string("--timeout ") + seconds + " s reached " + where);
}

void ResourceBudget::states_exceeded(const std::string& where) const {
    if (capped_states_)
        throw OwnCapReached("beyond a cap of " + std::to_string(limits_.max_states) + " states " + where);
    throw ResourceLimit("beyond --max-states " + std::to_string(limits_.max_states) + " " + where);
}

}  // namespace gr1x
