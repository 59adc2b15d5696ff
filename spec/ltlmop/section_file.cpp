#include "spec/ltlmop/section_file.h"

#include <optional>

#include "spec/ltlmop/text_util.h"
#include "spec/text_file.h"

namespace gr1x::ltlmop {

const Header* Section::find(std::string_view name) const {
    for (const auto& h : headers)
        if (h.name == name) return &h;
    return nullptr;
}

const Section* SectionFile::find(std::string_view title) const {
    for (const auto& s : sections)
        if (iequals(s.title, title)) return &s;
    return nullptr;
}

const Header* SectionFile::find_header(std::string_view name) const {
    for (const auto& s : sections)
        if (const Header* h = s.find(name)) return h;
    return nullptr;
}

namespace {

// `=+ title =+` with a title that has no '='; returns the trimmed title.
std::optional<std::string> section_title(std::string_view line) {
    if (line.empty() || line.front() != '=' || line.back() != '=') return std::nullopt;
    const size_t open = line.find_first_not_of('=');
    if (open == std::string_view::npos) return std::nullopt;
    const size_t close = line.find_last_not_of('=');
    const std::string_view title = trim(line.substr(open, close - open + 1));
    if (title.empty() || title.find('=') != std::string_view::npos) return std::nullopt;
    return std::string(title);
}

// `^(\w+):\s*(#.*)?$`; returns the header name.
std::optional<std::string> header_name(std::string_view line) {
    size_t i = 0;
    while (i < line.size() && is_word_char(line[i])) ++i;
    if (i == 0 || i >= line.size() || line[i] != ':') return std::nullopt;
    const std::string_view rest = trim(line.substr(i + 1));
    if (!rest.empty() && rest.front() != '#') return std::nullopt;
    return std::string(line.substr(0, i));
}

void drop_trailing_blanks(Header& h) {
    while (!h.data.empty() && h.data.back().text.empty()) h.data.pop_back();
}

class Reader {
public:
    explicit Reader(const std::string& path) { file_.path = path; }

    void line(std::string_view text, uint32_t number) {
        const std::string_view data = trim(text);
        if (auto title = section_title(data)) return start_section(*title, number);
        if (auto name = header_name(text)) return start_header(*name, number);
        const bool in_spec = header_ != nullptr && header_->name == "Spec";
        if (!in_spec && (data.empty() || data.front() == '#')) return;
        if (header_ == nullptr)
            throw SourceError(SourcePos{file_.path, number, 1},
                              "text before the first header: '" + printable(data) + "'",
                              "LTLMoP files consist of header lines such as 'Sensors:' followed by their data lines");
        // The leading whitespace trim removed (a line holds no '\n' or '\r').
        const auto indent = static_cast<uint32_t>(data.empty() ? 0 : data.data() - text.data());
        header_->data.push_back({std::string(data), number, indent});
    }

    SectionFile finish() {
        for (auto& s : file_.sections)
            for (auto& h : s.headers) drop_trailing_blanks(h);
        return std::move(file_);
    }

private:
    void start_section(const std::string& title, uint32_t number) {
        file_.sections.push_back(Section{title, number, {}});
        header_ = nullptr;
    }

    void start_header(const std::string& name, uint32_t number) {
        if (file_.sections.empty()) file_.sections.push_back(Section{"", 0, {}});
        Section& s = file_.sections.back();
        if (const Header* old = s.find(name))
            throw SourceError(SourcePos{file_.path, number, 1}, "header '" + name + ":' appears twice",
                              "it was already given on line " + std::to_string(old->line));
        s.headers.push_back(Header{name, number, {}});
        header_ = &s.headers.back();
    }

    SectionFile file_;
    Header* header_ = nullptr;
};

}  // namespace

SectionFile parse_section_file(std::string_view text, const std::string& path) {
    if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);  // UTF-8 byte order mark
    const std::vector<std::string_view> lines = split_lines(text);
    for (size_t i = 0; i < lines.size(); ++i)
        if (const size_t nul = lines[i].find('\0'); nul != std::string_view::npos)
            throw SourceError(SourcePos{path, static_cast<uint32_t>(i + 1), static_cast<uint32_t>(nul + 1)},
                              "this is not a text file (it contains a NUL byte)");
    Reader reader(path);
    for (size_t i = 0; i < lines.size(); ++i) reader.line(lines[i], static_cast<uint32_t>(i + 1));
    return reader.finish();
}

}  // namespace gr1x::ltlmop
