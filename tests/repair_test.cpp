// Repair suggestions (issue 16), checked independently of how they were found: every
// suggestion's edited file, read back by gr1x's own reader, is realizable for the
// brute-force reference solver (or, for the larger shared examples, for the solver) and not
// vacuously so (the robot cannot win by making the environment break its assumptions).
#include "explain/repair.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <regex>
#include <sstream>

#include "explain/explanation.h"
#include "explain/repair_candidates.h"
#include "explain/repair_report.h"
#include "explain/repair_text.h"
#include "explain/report.h"
#include "spec/load.h"
#include "spec/slugs/writer.h"
#include "tests/support/paths.h"
#include "tests/support/random_spec.h"
#include "tests/support/reference_solver.h"

namespace gr1x {
namespace {

// The robot's goals replaced by FALSE: realizable exactly when the robot can force the
// environment to break its assumptions.
Gr1Spec vacuity_game(Gr1Spec spec) {
    spec.part(Part::SysGoals) = {Conjunct{Formula::constant(false), {}}};
    return spec;
}

RepairSearch repairs_of(const std::string& path, const std::string& text, const Gr1Spec& spec, uint32_t max = 64) {
    const Explanation e = explain(spec, ExplainOptions{});
    EXPECT_FALSE(e.result.realizable) << path;
    RepairOptions o;
    o.max = max;
    return suggest_repairs(path, text, spec, e, o);
}

std::string trimmed(const std::string& s) {
    const size_t b = s.find_first_not_of(" \t"), e = s.find_last_not_of(" \t\r");
    return b == std::string::npos ? "" : s.substr(b, e - b + 1);
}

// `s` with each run of white space one space, and none at the ends.
std::string collapsed(const std::string& s) {
    std::string out;
    for (const char c : trimmed(s))
        if (!std::isspace(static_cast<unsigned char>(c)) || (!out.empty() && out.back() != ' '))
            out += std::isspace(static_cast<unsigned char>(c)) ? ' ' : c;
    return out;
}

// The conjuncts read from sentence `sentence` (user conjuncts of SysTrans, in order).
std::vector<Formula> conjuncts_of(const Gr1Spec& spec, const std::string& sentence) {
    std::vector<Formula> out;
    for (const Conjunct& c : spec.part(Part::SysTrans))
        if (c.provenance.origin == Origin::User && collapsed(c.provenance.sentence) == collapsed(sentence))
            out.push_back(c.formula);
    return out;
}

// Does `l` hold where current values are read from `now` and next ones from `next`?
bool holds(const std::vector<Literal>& ls, const std::map<std::pair<uint32_t, bool>, int32_t>& v, bool next) {
    return std::all_of(ls.begin(), ls.end(), [&](const Literal& l) {
        const auto it = v.find({l.var, next});
        return it != v.end() && it->second == l.value;
    });
}

// Every valuation of the variables `f` and `g` and the situations read agrees on
// g == (f or one of the situations holds): the weakened guarantee, read back by gr1x's own
// reader, is the old one kept outside the situations and nothing else.
void expect_weakened(const Gr1Spec& spec, const Formula& f, const Formula& g, const std::vector<Situation>& ss) {
    std::vector<VarRef> refs = f.support();
    for (const VarRef r : g.support()) refs.push_back(r);
    for (const Situation& s : ss) {
        for (const Literal& l : s.state) refs.push_back({l.var, false});
        for (const Literal& l : s.input) refs.push_back({l.var, true});
    }
    std::map<std::pair<uint32_t, bool>, int32_t> v;
    for (const VarRef r : refs) v[{r.var, r.next}] = spec.variables[r.var].lo;
    for (uint64_t n = 0; n < 200000; ++n) {
        const auto value = [&](VarRef r) { return v.at({r.var, r.next}); };
        const bool relaxed = std::any_of(ss.begin(), ss.end(), [&](const Situation& s) {
            return holds(s.state, v, false) && holds(s.input, v, true);
        });
        ASSERT_EQ(evaluate(g, value), relaxed || evaluate(f, value)) << to_string(g, spec.variables);
        auto it = v.begin();  // the next valuation, odometer-wise
        for (; it != v.end(); ++it) {
            if (++it->second <= spec.variables[it->first.first].hi) break;
            it->second = spec.variables[it->first.first].lo;
        }
        if (it == v.end()) return;
    }
}

// Each weakened guarantee among `s`'s repairs, compared with the original by expect_weakened.
uint32_t check_weakenings(const std::string& path, const Gr1Spec& spec, const RepairSearch& s) {
    uint32_t n = 0;
    for (const Repair& r : s.repairs) {
        if (r.kind != RepairKind::WeakenGuarantee) continue;
        ++n;
        const Gr1Spec fixed = parse_spec(r.edited_text, path);
        const FileEdit& ed = r.edits.at(0);
        const std::vector<Formula> before = conjuncts_of(spec, trimmed(ed.text));
        const std::vector<Formula> after = conjuncts_of(fixed, trimmed(ed.replacement));
        EXPECT_FALSE(before.empty()) << ed.text;
        EXPECT_EQ(before.size(), after.size()) << ed.replacement;
        for (size_t k = 0; k < before.size() && k < after.size(); ++k)
            expect_weakened(spec, before[k], after[k], r.situations);
    }
    return n;
}

struct ExampleRow {
    const char* file;
    bool unsatisfiable;  // EXPECTED.md: the robot fails whatever the environment does
};

void PrintTo(const ExampleRow& r, std::ostream* os) { *os << r.file; }

class RepairExamples : public ::testing::TestWithParam<ExampleRow> {};

// Each unrealizable shared example gets a verified repair; every suggestion, applied and read
// back, is realizable and not vacuous; an unsatisfiable one gets a repair on the robot's side.
TEST_P(RepairExamples, EverySuggestionRepairs) {
    GR1X_REQUIRE_SHARED();
    const std::string path = test::shared_path(std::string("examples/") + GetParam().file);
    const Gr1Spec spec = load_spec(path);
    const RepairSearch s = repairs_of(path, test::read_text(path), spec);
    ASSERT_FALSE(s.repairs.empty()) << path;
    bool guarantee_side = false;
    for (const Repair& r : s.repairs) {
        const Gr1Spec fixed = parse_spec(r.edited_text, path);
        SolveOptions o;
        o.diagnose = true;
        const SolveResult res = solve(fixed, o);
        EXPECT_TRUE(res.realizable) << r.summary;
        ASSERT_TRUE(res.diagnosis.has_value());
        EXPECT_FALSE(res.diagnosis->vacuous) << r.summary;
        EXPECT_FALSE(solve(vacuity_game(fixed)).realizable) << r.summary;
        guarantee_side = guarantee_side || r.kind == RepairKind::DropGuarantee || r.kind == RepairKind::WeakenGuarantee;
        for (const FileEdit& ed : r.edits) EXPECT_NE(r.edited_text.find(ed.text), std::string::npos) << ed.text;
    }
    if (GetParam().unsatisfiable) {
        EXPECT_TRUE(guarantee_side);
    }
    check_weakenings(path, spec, s);
    EXPECT_EQ(s.candidates, s.repairs.size() + s.rejected);
}

INSTANTIATE_TEST_SUITE_P(
    Shared, RepairExamples,
    ::testing::Values(ExampleRow{"paper/spec1_livelock.spec", false}, ExampleRow{"paper/spec2_deadlock.spec", false},
                      ExampleRow{"paper/fig3_deadlock.spec", false}, ExampleRow{"paper/fig4_livelock.spec", false},
                      ExampleRow{"ltlmop/unsynth/unsynth_counter.spec", false},
                      ExampleRow{"ltlmop/unsynth/unsynth_simple.spec", true},
                      ExampleRow{"ltlmop/unsynth/cases/01_sys_safety_unsat_single_step.spec", true},
                      ExampleRow{"ltlmop/unsynth/cases/03_multi_step_unsat.spec", true},
                      ExampleRow{"ltlmop/unsynth/cases/04_sys_liveness_safety_unsat.spec", true},
                      ExampleRow{"ltlmop/unsynth/cases/06_sys_safety_unrealizable_single_step.spec", false},
                      ExampleRow{"ltlmop/unsynth/cases/08_multi_step_unrealizable.spec", false},
                      ExampleRow{"ltlmop/unsynth/cases/09_sys_liveness_unrealizable.spec", false}),
    [](const auto& param_info) { return std::filesystem::path(param_info.param.file).stem().string(); });

// The paper's deadlock: the weakest assumption comes first and rules out the person only
// where it traps the robot.
TEST(Repair, DeadlockAssumptionIsLocalToTheTrap) {
    GR1X_REQUIRE_SHARED();
    const std::string path = test::shared_path("examples/paper/spec2_deadlock.spec");
    const RepairSearch s = repairs_of(path, test::read_text(path), load_spec(path));
    ASSERT_FALSE(s.repairs.empty());
    const Repair& top = s.repairs.front();
    EXPECT_EQ(top.kind, RepairKind::EnvSafety);
    ASSERT_EQ(top.edits.size(), 1u);
    EXPECT_EQ(top.edits[0].text, "If you were in r5 then always not person");
    for (const Repair& r : s.repairs) EXPECT_LE(top.restriction, r.kind == RepairKind::EnvSafety ? r.restriction : 1);
}

// The paper's Figure 4 (EXPECTED.md: core lines 8, 10, 11): "if you are sensing person then
// do not kitchen" is relaxed where the trap needs it, the rule kept everywhere else, written
// as a sentence gr1x reads back to exactly that; weakenings come before any removal.
TEST(Repair, Figure4GuaranteeIsWeakenedBeforeItIsDropped) {
    GR1X_REQUIRE_SHARED();
    const std::string path = test::shared_path("examples/paper/fig4_livelock.spec");
    const Gr1Spec spec = load_spec(path);
    const RepairSearch s = repairs_of(path, test::read_text(path), spec);
    bool kitchen = false, dropped = false;
    for (const Repair& r : s.repairs) {
        EXPECT_FALSE(dropped && r.kind == RepairKind::WeakenGuarantee) << "a weakening after a removal";
        dropped = dropped || r.kind == RepairKind::DropGuarantee;
        if (r.kind != RepairKind::WeakenGuarantee) continue;
        const FileEdit& ed = r.edits.at(0);
        EXPECT_TRUE(ed.remove);
        kitchen = kitchen || (trimmed(ed.text) == "if you are sensing person then do not kitchen" &&
                              ed.replacement.starts_with("If you are sensing person and "));
    }
    EXPECT_TRUE(kitchen);
    EXPECT_GT(check_weakenings(path, spec, s), 0u);
}

// Random small specs through structuredslugs: every suggestion is realizable for the
// reference solver, which shares no code with the solver that chose it, and not vacuous.
TEST(Repair, RandomSpecsAgreeWithTheReferenceSolver) {
    uint32_t unrealizable = 0, repaired = 0, suggestions = 0, weakened = 0;
    for (uint64_t seed = 1; seed <= 400; ++seed) {
        const std::string path = "random" + std::to_string(seed) + ".structuredslugs";
        const std::string text = slugs::write_structuredslugs(test::random_spec(seed));
        const Gr1Spec spec = parse_spec(text, path);
        if (test::reference_solve(spec).realizable(spec.init)) continue;
        ++unrealizable;
        const RepairSearch s = repairs_of(path, text, spec, 8);
        repaired += s.repairs.empty() ? 0 : 1;
        weakened += check_weakenings(path, spec, s);
        for (const Repair& r : s.repairs) {
            ++suggestions;
            const Gr1Spec fixed = parse_spec(r.edited_text, path);
            EXPECT_TRUE(test::reference_solve(fixed).realizable(fixed.init)) << "seed " << seed << ": " << r.summary;
            EXPECT_FALSE(test::reference_solve(vacuity_game(fixed)).realizable(fixed.init))
                << "seed " << seed << ": " << r.summary;
        }
    }
    std::cout << unrealizable << " unrealizable random specs, " << repaired << " repaired, " << suggestions
              << " suggestions checked (" << weakened << " weakened guarantees)\n";
    EXPECT_GT(weakened, 0u);
    EXPECT_GT(unrealizable, 20u);
    EXPECT_GT(repaired, unrealizable / 2);
}

// `gr1x repair --apply K -o OUT` writes repair K to OUT in another folder (the region file
// still found), leaves the input as it was, and OUT is realizable; K beyond the list is exit 2.
TEST(Repair, ApplyWritesARealizableCopyAndLeavesTheInput) {
    const std::string in = test::source_path("examples/hallway/hallway_deadlock.spec");
    const std::string before = test::read_text(in);
    const auto dir = std::filesystem::temp_directory_path() / ("gr1x_repair_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string out = (dir / "fixed.spec").string();
    const std::string g = test::gr1x_binary();
    const auto listed = test::run_command(g + " repair --json " + in, false);
    EXPECT_EQ(listed.exit_code, 20) << listed.output;
    const auto j = nlohmann::json::parse(listed.output);
    ASSERT_FALSE(j["repairs"].empty());
    const auto applied = test::run_command(g + " repair " + in + " --apply 1 -o " + out);
    EXPECT_EQ(applied.exit_code, 20) << applied.output;
    EXPECT_EQ(test::read_text(in), before);
    const std::string fixed = test::read_text(out);
    EXPECT_NE(fixed.find(j["repairs"][0]["edits"][0]["text"].get<std::string>()), std::string::npos);
    EXPECT_NE(fixed.find("# gr1x repair: "), std::string::npos);
    EXPECT_EQ(test::run_command(g + " check " + out).exit_code, 10);
    const auto beyond = test::run_command(g + " repair " + in + " --apply 99 -o " + out);
    EXPECT_EQ(beyond.exit_code, 2) << beyond.output;
    EXPECT_EQ(test::run_command(g + " repair " + in + " --apply 1").exit_code, 1);
    EXPECT_EQ(test::run_command(g + " repair " + in + " --apply 1 -o " + in).exit_code, 1);
    EXPECT_EQ(test::read_text(in), before);
    EXPECT_EQ(test::run_command(g + " repair " + test::source_path("examples/hallway/hallway_patrol.spec")).exit_code,
              10);
    std::filesystem::remove_all(dir);
}

// Every candidate, verified or not, is written so that gr1x's reader accepts it: on a
// decomposed map a location is said by the rooms it lies in ("you were in hall and you were in
// kitchen" for their overlap), never by a piece's label.
TEST(Repair, EveryCandidateIsReadBackOnADecomposedMap) {
    const auto dir = std::filesystem::temp_directory_path() / ("gr1x_repair_map_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string src = test::source_path("examples/apartment");
    std::filesystem::copy_file(src + "/apartment.regions", dir / "apartment.regions");
    std::string text = test::read_text(src + "/apartment_livelock.spec");
    const std::string rule = "If you are sensing cleaning then do not hall\n";
    ASSERT_NE(text.find(rule), std::string::npos);
    text.insert(text.find(rule) + rule.size(), "If you are sensing cleaning then stay there\n");
    const std::string path = (dir / "trapped.spec").string();
    const Gr1Spec spec = parse_spec(text, path);
    const Explanation e = explain(spec, ExplainOptions{});
    ASSERT_FALSE(e.result.realizable);
    const auto candidates = repair_candidates(spec, e);
    bool rooms = false;
    for (const RepairCandidate& c : candidates) {
        const auto edits = repair_edits(spec, text, c);
        ASSERT_FALSE(edits.empty());
        for (const FileEdit& ed : edits) {
            EXPECT_EQ(ed.text.find('+'), std::string::npos) << ed.text;
            rooms = rooms || ed.text.find("you were in hall and you were in kitchen") != std::string::npos;
        }
        EXPECT_NO_THROW((void)parse_spec(apply_edits(text, spec, edits, "test"), path)) << edits[0].text;
    }
    EXPECT_TRUE(rooms);
    std::filesystem::remove_all(dir);
}

// explain's "How to fix it" is repair's list, computed in one place: its JSON repairs are
// those of `gr1x repair --max 3`, its text names each summary, and --fixes 0 or a realizable
// spec give none.
TEST(Repair, ExplainShowsTheSameSuggestionsAsRepair) {
    GR1X_REQUIRE_SHARED();
    const std::string g = test::gr1x_binary() + " ";
    for (const char* name : {"paper/fig4_livelock.spec", "paper/spec2_deadlock.spec",
                             "ltlmop/unsynth/cases/01_sys_safety_unsat_single_step.spec"}) {
        const std::string path = test::shared_path(std::string("examples/") + name);
        const auto ex = test::run_command(g + "explain --quiet --json " + path, false);
        const auto rp = test::run_command(g + "repair --quiet --json --max 3 " + path, false);
        ASSERT_EQ(ex.exit_code, 20) << ex.output;
        ASSERT_EQ(rp.exit_code, 20) << rp.output;
        const auto fixes = nlohmann::json::parse(ex.output)["how_to_fix"];
        const auto repairs = nlohmann::json::parse(rp.output);
        ASSERT_TRUE(fixes.is_object()) << name;
        EXPECT_FALSE(fixes["repairs"].empty()) << name;
        EXPECT_EQ(fixes["repairs"], repairs["repairs"]) << name;
        const auto text = test::run_command(g + "explain --quiet " + path, false).output;
        const size_t how = text.find("How to fix it: ");
        ASSERT_NE(how, std::string::npos) << text;
        for (const auto& r : fixes["repairs"])
            EXPECT_NE(text.find(r["summary"].get<std::string>(), how), std::string::npos) << r["summary"];
        const auto none =
            nlohmann::json::parse(test::run_command(g + "explain --quiet --json --fixes 0 " + path, false).output);
        EXPECT_FALSE(none.contains("how_to_fix"));
    }
    const auto ok = test::run_command(
        g + "explain --quiet --json " + test::source_path("examples/hallway/hallway_patrol.spec"), false);
    EXPECT_EQ(ok.exit_code, 10);
    EXPECT_FALSE(nlohmann::json::parse(ok.output).contains("how_to_fix"));
}

// LTLMoP numbers the lines of its Spec block; the text report does so everywhere (the marked
// listing, the summaries) and says the file's line beside it where an edit removes one:
// "remove line 6 (line 43 of the file): <sentence>". Both are checked against the file.
TEST(Repair, LtlmopTextNumbersLinesAsTheSpecBlockAndNamesTheFileLine) {
    size_t edits = 0;
    for (const char* name :
         {"hallway/hallway_deadlock.spec", "hallway/hallway_livelock.spec", "apartment/apartment_livelock.spec"}) {
        const std::string path = test::source_path(std::string("examples/") + name);
        const std::string file = test::read_text(path);
        const Gr1Spec spec = load_spec(path);
        const Explanation e = explain(spec, ExplainOptions{});
        ASSERT_TRUE(e.explained) << name;
        RepairOptions o;
        o.max = 8;
        const RepairSearch fixes = suggest_repairs(path, file, spec, e, o);
        const std::string text = text_report(spec, e, false, &fixes);
        std::map<uint32_t, std::string> listed;  // the marked listing: "  6: sentence" or "* 6: ..."
        for (const auto& m : marked_lines(spec, e.core)) listed[m.line] = m.text;
        std::vector<std::string> file_lines;
        std::stringstream in(file);
        for (std::string l; std::getline(in, l);) file_lines.push_back(trimmed(l));
        const std::regex edit(R"((?:remove|replace) line (\d+) \(line (\d+) of the file\): (.*))");
        const std::regex bare(R"((?:remove|replace) lines? \d+[-:])");
        const std::regex summary(R"('([^']*)' \(line (\d+)\))");
        std::stringstream lines(text);
        for (std::string l; std::getline(lines, l);) {
            EXPECT_FALSE(std::regex_search(l, bare)) << "a file line without its Spec line: " << l;
            std::smatch m;
            if (std::regex_search(l, m, summary)) {
                EXPECT_EQ(collapsed(listed[static_cast<uint32_t>(std::stoul(m[2].str()))]), collapsed(m[1].str())) << l;
            }
            if (!std::regex_search(l, m, edit)) continue;
            ++edits;
            const auto spec_line = static_cast<uint32_t>(std::stoul(m[1].str()));
            const auto file_line = static_cast<uint32_t>(std::stoul(m[2].str()));
            EXPECT_EQ(collapsed(listed[spec_line]), collapsed(m[3].str())) << l;
            ASSERT_LE(file_line, file_lines.size()) << l;
            EXPECT_EQ(collapsed(file_lines[file_line - 1]), collapsed(m[3].str())) << l;
        }
        const nlohmann::json report = repair_json(fixes);  // held: the loop reads into it
        for (const auto& r : report["repairs"])
            for (const auto& ed : r["edits"])
                if (ed["action"] != "add") {
                    ASSERT_TRUE(ed.contains("spec_line")) << ed.dump();
                    EXPECT_EQ(collapsed(listed[ed["spec_line"].get<uint32_t>()]), collapsed(ed["text"])) << ed.dump();
                }
    }
    EXPECT_GT(edits, 0U);
}

// Spectra input: the project's unrealizable examples get suggestions in Spectra syntax, each
// read back by the Spectra reader and realizable for the reference solver, not vacuously, and
// weakened guarantees mean what they say. unrealizable.spectra's own comment gives the known
// answer: the robot cannot grant twice in a row, so an environment that does not request
// right after a grant saves it.
TEST(Repair, SpectraSuggestionsAreSpectraAndRepair) {
    uint32_t weakened = 0;
    for (const char* name : {"unrealizable.spectra", "state_invariant.spectra"}) {
        const std::string path = test::source_path(std::string("tests/data/spectra/") + name);
        const std::string text = test::read_text(path);
        const Gr1Spec spec = load_spec(path);
        const RepairSearch s = repairs_of(path, text, spec);
        ASSERT_FALSE(s.repairs.empty()) << name;
        for (const Repair& r : s.repairs) {
            const Gr1Spec fixed = parse_spec(r.edited_text, path);
            EXPECT_TRUE(test::reference_solve(fixed).realizable(fixed.init)) << r.summary;
            EXPECT_FALSE(test::reference_solve(vacuity_game(fixed)).realizable(fixed.init)) << r.summary;
            for (const FileEdit& ed : r.edits) {
                const std::string& added = ed.remove ? ed.replacement : ed.text;
                if (!added.empty()) {
                    EXPECT_TRUE(added.starts_with("asm ") || added.starts_with("gar ")) << added;
                }
            }
            EXPECT_EQ(r.edited_text.find("# gr1x"), std::string::npos);
        }
        weakened += check_weakenings(path, spec, s);
    }
    EXPECT_GT(weakened, 0u);
    const std::string path = test::source_path("tests/data/spectra/unrealizable.spectra");
    const RepairSearch s = repairs_of(path, test::read_text(path), load_spec(path));
    const Gr1Spec top = parse_spec(s.repairs.at(0).edited_text, path);
    ASSERT_EQ(top.part(Part::EnvTrans).size(), 1u);
    const Formula& f = top.part(Part::EnvTrans)[0].formula;
    const uint32_t grant = *top.find_variable("grant"), request = *top.find_variable("request");
    for (const int g : {0, 1})
        for (const int r : {0, 1})
            EXPECT_EQ(evaluate(f,
                               [&](VarRef v) {
                                   return v.var == grant && !v.next ? g : v.var == request && v.next ? r : 0;
                               }),
                      !(g && r));
}

// --apply on Spectra: the statement added at the end under a // comment, the result realizable;
// a file that imports others by relative path is written only beside them (exit 2 otherwise).
TEST(Repair, SpectraApplyRoundTripsAndRefusesToBreakImports) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / ("gr1x_repair_spectra_" + std::to_string(::getpid()));
    fs::create_directories(dir / "a" / "patterns");
    fs::create_directories(dir / "b");
    const std::string data = test::source_path("tests/data/spectra/");
    fs::copy_file(data + "patterns/Responds.spectra", dir / "a" / "patterns" / "Responds.spectra");
    const std::string in = (dir / "a" / "u.spectra").string();
    { std::ofstream(in) << "import \"patterns/Responds.spectra\"\n" << test::read_text(data + "unrealizable.spectra"); }
    const std::string g = test::gr1x_binary() + " ";
    const auto away =
        test::run_command(g + "repair --quiet " + in + " --apply 1 -o " + (dir / "b" / "o.spectra").string());
    EXPECT_EQ(away.exit_code, 2) << away.output;
    EXPECT_NE(away.output.find("imports"), std::string::npos) << away.output;
    const std::string out = (dir / "a" / "o.spectra").string();
    EXPECT_EQ(test::run_command(g + "repair --quiet " + in + " --apply 1 -o " + out).exit_code, 20);
    EXPECT_NE(test::read_text(out).find("// gr1x repair: "), std::string::npos);
    EXPECT_EQ(test::run_command(g + "check --quiet " + out).exit_code, 10);
    fs::remove_all(dir);
}

TEST(Repair, SlugsinIsRefusedWithAHint) {
    Gr1Spec spec;
    spec.format = InputFormat::Slugsin;
    spec.source = "a.slugsin";
    try {
        check_repairable(spec);
        FAIL();
    } catch (const SourceError& e) {
        EXPECT_NE(e.hint().find("export --to structuredslugs"), std::string::npos);
    }
}

}  // namespace
}  // namespace gr1x
