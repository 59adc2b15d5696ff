// Reading a whole input file, with the errors a user can act on; splitting and joining lines of text.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "spec/source_error.h"

namespace gr1x {

// The whole file; throws SourceError at `pos` ("cannot read 'path': no such file", "...: it
// is a directory", "...: it is not a regular file") when it cannot be read: only regular
// files (or links to them) are read, so a device such as /dev/zero is refused, not read forever.
[[nodiscard]] std::string read_text_file(const std::string& path, const SourcePos& pos);

// Writes `text` to `path`, replacing it; throws SourceError naming the path and the reason
// ("cannot write 'out/x.json': No such file or directory") when it cannot: the user's mistake.
void write_text_file(const std::string& path, std::string_view text);

// Creates the folder `path` (and its parents) unless it exists; SourceError with the reason
// when it cannot.
void create_folder(const std::string& path);

// `items` with `sep` between each two: join({"a", "b"}, ", ") is "a, b".
[[nodiscard]] std::string join(const std::vector<std::string>& items, std::string_view sep);

// The lines of `text` without their ends, which are "\n", "\r\n" or "\r" (as Python reads
// them); a last line without an end counts, an empty text has no line.
[[nodiscard]] std::vector<std::string_view> split_lines(std::string_view text);

}  // namespace gr1x
