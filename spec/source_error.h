// Positions in input files and the error type that carries one.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace gr1x {

// A place in a source file. Lines and columns count from 1; 0 means "unknown".
struct SourcePos {
    std::string file;
    uint32_t line = 0;
    uint32_t column = 0;

    // "file:line:column", leaving out the parts that are unknown.
    [[nodiscard]] std::string to_string() const;
};

// An input error: bad syntax, an unknown name, a malformed file. what() reads
// "file:line:column: error: message" followed by "\n  hint: ..." when a fix is known.
class SourceError : public std::runtime_error {
public:
    SourceError(SourcePos pos, std::string message, std::string hint = {});

    [[nodiscard]] const SourcePos& pos() const { return pos_; }
    [[nodiscard]] const std::string& message() const { return message_; }
    [[nodiscard]] const std::string& hint() const { return hint_; }

private:
    SourcePos pos_;
    std::string message_;
    std::string hint_;
};

// A resource limit (--max-states, --max-memory, --timeout) was reached. Exit code 3.
class ResourceLimit : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// The name among `candidates` closest to `word` by edit distance, or "" when none is close.
[[nodiscard]] std::string nearest_name(const std::string& word, const std::vector<std::string>& candidates);

}  // namespace gr1x
