// Where tests find the shared folder, this source tree and the gr1x binary.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace gr1x::test {

// The shared folder (CMake option GR1X_SHARED_DIR), or "" when it is absent.
std::string shared_dir();
// shared_dir()/relative; call only after GR1X_REQUIRE_SHARED().
std::string shared_path(const std::string& relative);
// A file of this source tree.
std::string source_path(const std::string& relative);
// The gr1x executable built beside the tests.
std::string gr1x_binary();
// Reads a whole file.
std::string read_text(const std::string& path);

// Runs a shell command; returns its exit code, what it printed on stdout (and stderr
// when merge_stderr) and its peak memory.
struct CommandResult {
    int exit_code = -1;
    std::string output;
    uint64_t peak_rss_kb = 0;  // the largest resident set of the command's processes (wait4's ru_maxrss)
};
CommandResult run_command(const std::string& command, bool merge_stderr = true);

}  // namespace gr1x::test

// Skips the current test, saying why, when the shared folder is not there.
#define GR1X_REQUIRE_SHARED()                                                      \
    do {                                                                           \
        if (::gr1x::test::shared_dir().empty())                                    \
            GTEST_SKIP() << "SKIPPED: shared folder not found at " GR1X_SHARED_DIR \
                            " (configure with -DGR1X_SHARED_DIR=...)";             \
    } while (0)
