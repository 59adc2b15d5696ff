#include "tests/support/paths.h"

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace gr1x::test {

std::string shared_dir() {
    const std::filesystem::path p(GR1X_SHARED_DIR);
    return std::filesystem::is_directory(p / "examples") ? p.string() : std::string();
}

std::string shared_path(const std::string& relative) {
    return (std::filesystem::path(shared_dir()) / relative).string();
}

std::string source_path(const std::string& relative) {
    return (std::filesystem::path(GR1X_SOURCE_DIR) / relative).string();
}

std::string gr1x_binary() { return GR1X_BINARY; }

std::string read_text(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

// popen, with the child's own rusage (wait4) instead of pclose's status only.
CommandResult run_command(const std::string& command, bool merge_stderr) {
    CommandResult r;
    const std::string full = merge_stderr ? command + " 2>&1" : command;
    std::fflush(nullptr);
    int fds[2];
    if (pipe(fds) != 0) return r;
    const pid_t pid = fork();
    if (pid < 0) {
        close(fds[0]);
        close(fds[1]);
        return r;
    }
    if (pid == 0) {
        close(fds[0]);
        dup2(fds[1], STDOUT_FILENO);
        close(fds[1]);
        execl("/bin/sh", "sh", "-c", full.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    close(fds[1]);
    std::array<char, 4096> buf{};
    ssize_t n = 0;
    while ((n = read(fds[0], buf.data(), buf.size())) != 0) {
        if (n > 0)
            r.output.append(buf.data(), static_cast<size_t>(n));
        else if (errno != EINTR)
            break;
    }
    close(fds[0]);
    int status = 0;
    rusage usage{};
    while (wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
    }
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    r.peak_rss_kb = static_cast<uint64_t>(usage.ru_maxrss);
    return r;
}

}  // namespace gr1x::test
