#include "spec/text_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace gr1x {

std::string read_text_file(const std::string& path, const SourcePos& pos) {
    std::error_code ec;
    if (!std::filesystem::exists(path, ec)) throw SourceError(pos, "cannot read '" + path + "': no such file");
    const auto type = std::filesystem::status(path, ec).type();  // follows symbolic links
    if (type == std::filesystem::file_type::directory)
        throw SourceError(pos, "cannot read '" + path + "': it is a directory");
    if (type != std::filesystem::file_type::regular)
        throw SourceError(pos, "cannot read '" + path + "': it is not a regular file (a device, pipe or socket)",
                          "save the input to a file first");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SourceError(pos, "cannot read '" + path + "'", "check the file's permissions");
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void write_text_file(const std::string& path, std::string_view text) {
    errno = 0;
    std::ofstream out(path, std::ios::binary);
    if (out) out.write(text.data(), static_cast<std::streamsize>(text.size()));
    if (out) out.close();
    if (!out) {
        const std::string reason = errno != 0 ? std::strerror(errno) : "the write failed";
        throw SourceError(SourcePos{path, 0, 0}, "cannot write '" + path + "': " + reason,
                          "check that the folder exists and is writable");
    }
}

void create_folder(const std::string& path) {
    std::error_code ec;
    std::filesystem::create_directories(path, ec);
    if (ec || !std::filesystem::is_directory(path))
        throw SourceError(SourcePos{path, 0, 0},
                          "cannot create the folder '" + path + "': " + (ec ? ec.message() : "a file has that name"));
}

std::string join(const std::vector<std::string>& items, std::string_view sep) {
    std::string out;
    for (size_t k = 0; k < items.size(); ++k) {
        if (k > 0) out += sep;
        out += items[k];
    }
    return out;
}

std::vector<std::string_view> split_lines(std::string_view text) {
    std::vector<std::string_view> lines;
    size_t start = 0;
    while (start < text.size()) {
        size_t end = start;  // a loop, not find_first_of("\r\n"), which searches the set for each byte
        while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
        lines.push_back(text.substr(start, end - start));
        start = end + (text.substr(end).starts_with("\r\n") ? 2 : 1);
    }
    return lines;
}

}  // namespace gr1x
