// LTLMoP's own example corpus (shared corpora/ltlmop-examples, EXPECTED.csv): every
// `structured` and `ltl` spec gets the verdict of its label, or the verdict recorded for it
// in the table of investigated divergences of docs/LTLMOP_DIVERGENCES.md; every `slurp` spec
// is refused with exit 2 naming its `parser:` line. Each spec runs through the gr1x program
// with its own limits (states, memory, time). The explanations of the unrealizable ones
// speak of the user's regions only: no piece name (p7) anywhere in text, JSON or HTML.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include "spec/ltlmop/ltlmop_reader.h"
#include "tests/support/paths.h"

namespace gr1x {
namespace {

struct Row {
    std::string file;
    std::string expected;  // realizable, unrealizable, input-error
    std::string parser;
};

void PrintTo(const Row& r, std::ostream* os) { *os << r.file; }

std::string corpus() { return test::shared_path("corpora/ltlmop-examples"); }

std::vector<Row> rows() {
    std::vector<Row> out;
    std::ifstream in(corpus() + "/EXPECTED.csv");
    std::string line;
    std::getline(in, line);  // header
    while (std::getline(in, line)) {
        std::stringstream ss(line);
        Row r;
        std::getline(ss, r.file, ',');
        std::getline(ss, r.expected, ',');
        std::getline(ss, r.parser, ',');
        if (!r.file.empty()) out.push_back(r);
    }
    return out;
}

// The verdicts recorded in docs/LTLMOP_DIVERGENCES.md, "LTLMoP's example corpus" table:
// `| file | label | gr1x | why |`.
std::map<std::string, std::string> divergences() {
    std::map<std::string, std::string> out;
    std::ifstream in(test::source_path("docs/LTLMOP_DIVERGENCES.md"));
    const std::regex row(R"(^\| `([^`]+\.spec)` \| (realizable|unrealizable) \| (realizable|unrealizable) \|)");
    std::string line;
    std::smatch m;
    while (std::getline(in, line))
        if (std::regex_search(line, m, row)) out[m[1]] = m[3];
    return out;
}

int exit_code_of(const std::string& verdict) {
    return verdict == "realizable" ? 10 : verdict == "unrealizable" ? 20 : 2;
}

// Limits per spec: the corpus specs are small (at most a few hundred thousand states).
const char* kLimits = "--max-states 3000000 --max-memory 1G";

test::CommandResult gr1x(const std::string& args) {
    return test::run_command("timeout 300 " + test::gr1x_binary() + " " + args, true);
}

class LtlmopCorpus : public ::testing::TestWithParam<Row> {};

TEST_P(LtlmopCorpus, GetsItsVerdict) {
    GR1X_REQUIRE_SHARED();
    const Row& r = GetParam();
    const std::string path = corpus() + "/" + r.file;
    const auto result = gr1x("check -q " + std::string(kLimits) + " '" + path + "'");
    if (r.parser == "slurp") {
        EXPECT_EQ(result.exit_code, 2) << result.output;
        EXPECT_TRUE(std::regex_search(result.output, std::regex(r.file + ":[0-9]+:1: error: parser 'slurp'")))
            << result.output;
        return;
    }
    const auto div = divergences();
    const auto it = div.find(r.file);
    const std::string want = it == div.end() ? r.expected : it->second;
    EXPECT_EQ(result.exit_code, exit_code_of(want))
        << r.file << ": want " << want << (it == div.end() ? " (the label)" : " (an investigated divergence)") << "\n"
        << result.output;
}

INSTANTIATE_TEST_SUITE_P(Examples, LtlmopCorpus, ::testing::ValuesIn(rows().empty() ? std::vector<Row>{Row{}} : rows()),
                         [](const auto& param_info) {
                             std::string name = param_info.param.file.empty() ? "missing" : param_info.param.file;
                             for (char& c : name)
                                 if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                             return name;
                         });

// `p` followed by digits as a word: a piece name of LTLMoP's decomposed map.
const std::regex kPieceName(R"(\bp[0-9]+\b)");

TEST(LtlmopCorpusExplanations, NameOnlyTheUsersRegions) {
    GR1X_REQUIRE_SHARED();
    size_t explained = 0;
    const std::string html = (std::filesystem::temp_directory_path() / "gr1x_corpus_explain.html").string();
    for (const Row& r : rows()) {
        if (r.parser != "structured") continue;
        const std::string path = corpus() + "/" + r.file;
        const auto check = gr1x("check -q " + std::string(kLimits) + " '" + path + "'");
        if (check.exit_code != 20) continue;
        SCOPED_TRACE(r.file);
        const Gr1Spec spec = ltlmop::read_ltlmop(path);
        ASSERT_TRUE(spec.workspace);
        for (const auto& args : {std::string("explain -q "), std::string("explain -q --json ")}) {
            const auto out = gr1x(args + kLimits + " '" + path + "'");
            EXPECT_EQ(out.exit_code, 20) << out.output;
            EXPECT_FALSE(std::regex_search(out.output, kPieceName)) << out.output;
        }
        const auto out = gr1x("explain -q " + std::string(kLimits) + " --html '" + html + "' '" + path + "'");
        EXPECT_EQ(out.exit_code, 20) << out.output;
        EXPECT_FALSE(std::regex_search(test::read_text(html), kPieceName));
        ++explained;
    }
    std::filesystem::remove(html);
    EXPECT_GE(explained, 2u) << "the corpus has two unrealizable structured specs";
}

TEST(LtlmopCorpusMaps, IdentityDecompositionsKeepTheRecordedTransitions) {
    // Where LTLMoP's decomposition leaves every region whole (one piece each, no free
    // space), the adjacency of the pieces must be the adjacency that LTLMoP's region editor
    // recorded in the map's Transitions.
    GR1X_REQUIRE_SHARED();
    const std::pair<const char*, const char*> kMaps[] = {
        {"firefighting/firefighting.spec", "firefighting/floorplan.regions"},
        {"lineFollower/linefollower.spec", "lineFollower/linefollower.regions"}};
    for (const auto& [file, regions] : kMaps) {
        SCOPED_TRACE(file);
        const Gr1Spec spec = ltlmop::read_ltlmop(corpus() + "/" + file);
        const Workspace& ws = *spec.workspace;
        ASSERT_TRUE(ws.decomposed);
        size_t rooms = 0;
        for (const Region& r : ws.regions) rooms += r.kind == RegionKind::Room;
        ASSERT_EQ(ws.pieces.size(), rooms);
        const std::string map = test::read_text(corpus() + "/" + regions);
        const std::string transitions = map.substr(map.find("Transitions:"));
        std::set<std::pair<std::string, std::string>> recorded;
        std::stringstream ss(transitions);
        std::string line;
        std::getline(ss, line);
        while (std::getline(ss, line)) {
            std::stringstream ls(line);
            std::string a;
            std::string b;
            if (!(ls >> a >> b)) continue;
            if (ws.find(a) < 0 || ws.find(b) < 0) continue;  // the boundary, obstacles
            recorded.insert(std::minmax(a, b));
        }
        std::set<std::pair<std::string, std::string>> computed;
        for (const auto& [a, b] : ws.adjacent) computed.insert(std::minmax(ws.pieces[a].label, ws.pieces[b].label));
        EXPECT_EQ(computed, recorded);
    }
}

}  // namespace
}  // namespace gr1x
