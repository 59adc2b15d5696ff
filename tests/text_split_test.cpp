// The text helpers the readers split every input with, against straightforward models:
// ltlmop::trim removes exactly what std::isspace (in the "C" locale gr1x runs in) calls
// space, and split_lines ends lines at "\n", "\r\n" and "\r" as Python does.
#include <gtest/gtest.h>

#include <cctype>
#include <random>
#include <string>
#include <vector>

#include "spec/ltlmop/text_util.h"
#include "spec/text_file.h"

namespace gr1x {
namespace {

TEST(TextSplit, TrimRemovesExactlyTheBytesIsspaceCallsSpace) {
    for (int b = 0; b < 256; ++b) {
        const char c = static_cast<char>(b);
        const std::string text = std::string(2, c) + "a" + c + "b" + std::string(3, c);
        const bool space = std::isspace(b) != 0;
        const std::string want = space ? std::string("a") + c + "b" : text;
        EXPECT_EQ(std::string(ltlmop::trim(text)), want) << "byte " << b;
    }
    EXPECT_EQ(ltlmop::trim(" \t\n\v\f\r"), "");
    EXPECT_EQ(ltlmop::trim(""), "");
}

// The lines as Python's str.splitlines() gives them for these three line ends.
std::vector<std::string> model_lines(const std::string& text) {
    std::vector<std::string> out;
    std::string line;
    bool open = false;
    for (size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (c == '\n' || c == '\r') {
            out.push_back(line);
            line.clear();
            open = false;
            if (c == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
        } else {
            line += c;
            open = true;
        }
    }
    if (open) out.push_back(line);
    return out;
}

TEST(TextSplit, SplitLinesEndsLinesAtNewlineCarriageReturnAndBoth) {
    std::mt19937 rng(13);
    const std::string alphabet = "ab \t\n\r";
    for (int n = 0; n < 2000; ++n) {
        std::string text;
        for (size_t k = rng() % 12; k > 0; --k) text += alphabet[rng() % alphabet.size()];
        std::vector<std::string> got;
        for (const std::string_view line : split_lines(text)) got.emplace_back(line);
        ASSERT_EQ(got, model_lines(text)) << "text of " << text.size() << " bytes: " << ::testing::PrintToString(text);
    }
    EXPECT_TRUE(split_lines("").empty());
    EXPECT_EQ(split_lines("x\r\n\r\ny").size(), 3U);
}

}  // namespace
}  // namespace gr1x
