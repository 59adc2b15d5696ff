// GR1X_ASSERT(condition): an internal invariant. Checked in sanitizer builds (and when
// GR1X_ASSERTIONS is defined), where a violation throws std::logic_error naming the
// condition and its place (a bug: exit 4); compiled out otherwise, without evaluating
// the condition.
#pragma once

#include <stdexcept>
#include <string>

namespace gr1x {

[[noreturn]] inline void assertion_failed(const char* condition, const char* file, int line) {
    throw std::logic_error(std::string("assertion failed: ") + condition + " (" + file + ":" + std::to_string(line) +
                           ")");
}

}  // namespace gr1x

#ifdef GR1X_ASSERTIONS
#define GR1X_ASSERT(condition) \
    ((condition) ? static_cast<void>(0) : ::gr1x::assertion_failed(#condition, __FILE__, __LINE__))
#else
#define GR1X_ASSERT(condition) static_cast<void>(sizeof(!(condition)))
#endif
