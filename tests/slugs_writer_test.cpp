// The structuredslugs and slugsin writers: exact output on small specs, and round trips
// (reader -> writer -> reader) on every shared file, checked structurally where the printer is
// faithful and otherwise by evaluating both formulas (exhaustively on small domains, and on 200
// random valuations per conjunct).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <set>

#include "spec/load.h"
#include "spec/ltlmop/ltlmop_reader.h"
#include "spec/slugs/slugsin_reader.h"
#include "spec/slugs/structured_reader.h"
#include "spec/slugs/writer.h"
#include "tests/support/paths.h"

namespace gr1x::slugs {
namespace {

// -- Semantic comparison ------------------------------------------------------------------------

struct Valuation {
    std::vector<int32_t> values;  // var * 2 + next
    int32_t operator()(VarRef r) const { return values[r.var * 2 + (r.next ? 1 : 0)]; }
};

std::vector<VarRef> joint_support(const Formula& f, const Formula& g) {
    std::vector<VarRef> s = f.support();
    for (const VarRef r : g.support()) s.push_back(r);
    std::sort(s.begin(), s.end());
    s.erase(std::unique(s.begin(), s.end()), s.end());
    return s;
}

// "" when f and g agree on every valuation tried, else a counterexample.
std::string disagreement(const Formula& f, const Formula& g, const std::vector<Variable>& vars, std::mt19937& rng) {
    const std::vector<VarRef> support = joint_support(f, g);
    Valuation val{std::vector<int32_t>(vars.size() * 2, 0)};
    for (const VarRef r : support) val.values[r.var * 2 + (r.next ? 1 : 0)] = vars[r.var].lo;
    const auto differs = [&]() { return evaluate(f, val) != evaluate(g, val); };
    const auto describe = [&]() {
        std::string s;
        for (const VarRef r : support) s += vars[r.var].name + (r.next ? "'" : "") + "=" + std::to_string(val(r)) + " ";
        return s;
    };
    double product = 1;
    for (const VarRef r : support) product *= vars[r.var].domain_size();
    if (product <= 65536) {  // every valuation, odometer order
        while (true) {
            if (differs()) return describe();
            size_t i = 0;
            for (; i < support.size(); ++i) {
                int32_t& v = val.values[support[i].var * 2 + (support[i].next ? 1 : 0)];
                if (v < vars[support[i].var].hi) {
                    ++v;
                    break;
                }
                v = vars[support[i].var].lo;
            }
            if (i == support.size()) break;
        }
    }
    for (int sample = 0; sample < 200; ++sample) {
        for (const VarRef r : support) {
            std::uniform_int_distribution<int32_t> d(vars[r.var].lo, vars[r.var].hi);
            val.values[r.var * 2 + (r.next ? 1 : 0)] = d(rng);
        }
        if (differs()) return describe();
    }
    return {};
}

void expect_same_variables(const Gr1Spec& a, const Gr1Spec& b) {
    ASSERT_EQ(a.variables.size(), b.variables.size());
    for (size_t i = 0; i < a.variables.size(); ++i) {
        const Variable& x = a.variables[i];
        const Variable& y = b.variables[i];
        EXPECT_EQ(x.name, y.name);
        EXPECT_EQ(x.player, y.player) << x.name;
        EXPECT_EQ(x.lo, y.lo) << x.name;
        EXPECT_EQ(x.hi, y.hi) << x.name;
        EXPECT_EQ(x.type == VarType::Boolean, y.type == VarType::Boolean) << x.name;
    }
}

enum class Check : uint8_t { Structural, Semantic };

void expect_same_parts(const Gr1Spec& a, const Gr1Spec& b, Check check) {
    std::mt19937 rng(12345);
    for (const Part p : kAllParts) {
        ASSERT_EQ(a.part(p).size(), b.part(p).size()) << part_name(p);
        for (size_t i = 0; i < a.part(p).size(); ++i) {
            const Formula& f = a.part(p)[i].formula;
            const Formula& g = b.part(p)[i].formula;
            if (check == Check::Structural) {
                EXPECT_EQ(f, g) << part_name(p) << " " << i << ": " << to_string(f, a.variables) << "  vs  "
                                << to_string(g, b.variables);
            }
            const std::string diff = disagreement(f, g, a.variables, rng);
            EXPECT_EQ(diff, "") << part_name(p) << " " << i << ": " << to_string(f, a.variables);
        }
    }
}

// -- Exact output -------------------------------------------------------------------------------

constexpr const char* kWorked = R"([INPUT]
a
x:0...10
[OUTPUT]
c:2...8
d
[ENV_INIT]
! a
x = 1
[SYS_INIT]
d
c = 4
[ENV_TRANS]
a -> (a' <-> ! a)
x' = x + 1
[SYS_TRANS]
d -> (c' = 3)
[ENV_LIVENESS]
! a | (x = 3)
[SYS_LIVENESS]
d
c = 2
)";

TEST(SlugsWriter, SlugsinOfTheWorkedExample) {
    const Gr1Spec spec = parse_structuredslugs(kWorked, "worked.structuredslugs");
    const std::string out = write_slugsin(spec);
    EXPECT_NE(out.find("[INPUT]\na\nx@0.0.10\nx@1\nx@2\nx@3\n[OUTPUT]\nc@0.2.8\nc@1\nc@2\nd\n"), std::string::npos)
        << out;
    EXPECT_NE(out.find("[ENV_INIT]\n! a\n& & & x@0.0.10 ! x@1 ! x@2 ! x@3\n## Variable limits: 0<=x<=10\n"
                       "| ! x@3 & ! x@2 | ! x@1 ! x@0.0.10\n"),
              std::string::npos)
        << out;
    EXPECT_NE(out.find("## Variable limits: 0<=x'<=10\n| ! x@3' & ! x@2' | ! x@1' ! x@0.0.10'\n"), std::string::npos);
    EXPECT_NE(out.find("## Variable limits: 2<=c<=8\n| ! c@2 | ! c@1 ! c@0.2.8\n"), std::string::npos);
    EXPECT_NE(out.find("## Variable limits: 2<=c'<=8\n| ! c@2' | ! c@1' ! c@0.2.8'\n"), std::string::npos);
    EXPECT_NE(out.find("[SYS_LIVENESS]\nd\n"), std::string::npos);
    EXPECT_EQ(out.find("--sysInitRoboticsSemantics"), std::string::npos);  // slugs' default semantics
    EXPECT_NE(out.find("\n$ "), std::string::npos);                        // x' = x + 1 needs a shared carry chain

    const Gr1Spec back = parse_slugsin(out, "worked.slugsin");
    expect_same_variables(spec, back);
    expect_same_parts(spec, back, Check::Semantic);
    EXPECT_TRUE(back.warnings.empty());
}

TEST(SlugsWriter, StructuredOfTheWorkedExample) {
    const Gr1Spec spec = parse_structuredslugs(kWorked, "worked.structuredslugs");
    const std::string out = write_structuredslugs(spec);
    EXPECT_NE(out.find("[INPUT]\na\nx:0...10\n[OUTPUT]\nc:2...8\nd\n"), std::string::npos) << out;
    EXPECT_NE(out.find("[ENV_TRANS]\na -> (a' <-> !a)\nx' = x + 1\n"), std::string::npos) << out;
    EXPECT_NE(out.find("[ENV_LIVENESS]\n!a | (x = 3)\n"), std::string::npos) << out;
    const Gr1Spec back = parse_structuredslugs(out, "back.structuredslugs");
    expect_same_variables(spec, back);
    expect_same_parts(spec, back, Check::Structural);
}

Gr1Spec hand_made() {
    Gr1Spec s;
    s.format = InputFormat::Ltlmop;
    s.init = InitSemantics::All;
    s.source = "hand.spec";
    s.add_variable(Variable::boolean("a", Player::Env));
    s.add_variable(Variable::enumeration("region", Player::Sys, {"porch", "deck", "kitchen"}, VarRole::Location));
    s.add_variable(Variable::boolean("b", Player::Sys));
    s.add_variable(Variable::integer("n", Player::Env, -2, 3));
    const Formula a = Formula::atom({0});
    const Formula b = Formula::atom({2});
    const auto add = [&](Part p, Formula f, std::string sentence) {
        Provenance prov{p, Origin::User, SourcePos{"hand.spec", 7, 0}, std::move(sentence), 0, {}, {}, {}};
        s.part(p).push_back(Conjunct{std::move(f), std::move(prov)});
    };
    add(Part::SysTrans, Formula::equals({1, true}, 1), "go to deck");
    add(Part::SysTrans, Formula::exclusive_or(a, Formula::equals({1, false}, 2)), "a or kitchen but not both");
    add(Part::SysTrans, Formula::implies(Formula::implies(a, b), Formula::atom({2, true})), "nested");
    add(Part::SysTrans, Formula::implies(a, Formula::implies(b, Formula::atom({0, true}))), "right nested");
    add(Part::EnvTrans,
        Formula::compare(LinearSum::of(VarRef{3, true}), CmpOp::Le, LinearSum::of(VarRef{3}) + LinearSum::of(1)),
        "n grows slowly");
    add(Part::EnvInit, Formula::equals({3, false}, -2), "n starts low");
    add(Part::SysGoals, Formula::disj({!b, Formula::atom({3})}), "an integer read as a truth value");
    add(Part::SysGoals, Formula::constant(true), "TRUE");
    return s;
}

TEST(SlugsWriter, StructuredWritesEnumsAsNumbersAndParenthesises) {
    const Gr1Spec spec = hand_made();
    const std::string out = write_structuredslugs(spec);
    EXPECT_EQ(out.rfind("# Run slugs with --sysInitRoboticsSemantics", 0), 0u) << out;  // the first line
    EXPECT_NE(out.find("[INPUT]\na\n[OUTPUT]\n# region: 0 = porch, 1 = deck, 2 = kitchen\nregion:0...2\nb\n[INPUT]\n"),
              std::string::npos)
        << out;
    EXPECT_NE(out.find("n:-2...3\n"), std::string::npos);
    EXPECT_NE(out.find("region' = 1\n"), std::string::npos) << out;
    EXPECT_EQ(out.find("region' = deck"), std::string::npos);
    EXPECT_EQ(out.find("region = kitchen"), std::string::npos);
    EXPECT_NE(out.find("!(a <-> (region = 2))\n"), std::string::npos) << out;
    EXPECT_NE(out.find("(a -> b) -> b'\n"), std::string::npos) << out;
    EXPECT_NE(out.find("a -> (b -> a')\n"), std::string::npos) << out;
    EXPECT_NE(out.find("n' <= n + 1\n"), std::string::npos) << out;
    EXPECT_NE(out.find("n + 2 = 0\n"), std::string::npos) << out;
    EXPECT_NE(out.find("!b | (n != 0)\n"), std::string::npos) << out;
    EXPECT_NE(out.find("# hand.spec:7: go to deck\n"), std::string::npos) << out;
    EXPECT_NE(out.find("[SYS_LIVENESS]\n# hand.spec:7: an integer read as a truth value\n!b | (n != 0)\n# hand.spec:7: "
                       "TRUE\nTRUE\n"),
              std::string::npos)
        << out;

    const Gr1Spec back = parse_structuredslugs(out, "back.structuredslugs");
    expect_same_variables(spec, back);
    EXPECT_EQ(back.variables[1].type, VarType::Integer);
    expect_same_parts(spec, back, Check::Semantic);
}

TEST(SlugsWriter, SlugsinOfEnumsNegativeBoundsAndRoboticsSemantics) {
    const Gr1Spec spec = hand_made();
    const std::string out = write_slugsin(spec);
    EXPECT_EQ(out.rfind("# Run slugs with --sysInitRoboticsSemantics", 0), 0u) << out;
    EXPECT_NE(out.find("# region: 0 = porch, 1 = deck, 2 = kitchen\nregion@0.0.2\nregion@1\n"), std::string::npos);
    EXPECT_NE(out.find("n@0.-2.3\nn@1\nn@2\n"), std::string::npos) << out;
    EXPECT_NE(out.find("## Variable limits: -2<=n<=3\n"), std::string::npos);
    EXPECT_NE(out.find("## Variable limits: 0<=region'<=2\n"), std::string::npos);
    const Gr1Spec back = parse_slugsin(out, "back.slugsin");
    expect_same_variables(spec, back);
    expect_same_parts(spec, back, Check::Semantic);
    EXPECT_TRUE(back.warnings.empty());
}

TEST(SlugsWriter, SlugsinRoundTripIsStructuralForBooleanSpecs) {
    const char* text =
        "[INPUT]\na\nb\n[OUTPUT]\nx\ny\n[ENV_INIT]\n! a\n[SYS_LIVENESS]\n& a b\n[SYS_TRANS]\n| ! x ! y\n"
        "^ x' a\n";
    const Gr1Spec spec = parse_slugsin(text, "u.slugsin");
    const Gr1Spec back = parse_slugsin(write_slugsin(spec), "back.slugsin");
    expect_same_variables(spec, back);
    expect_same_parts(spec, back, Check::Structural);
}

TEST(SlugsWriter, SingleValueIntegersSurviveSlugsin) {
    const Gr1Spec spec =
        parse_structuredslugs("[INPUT]\nk:3...3\na\n[ENV_TRANS]\nk' = 3 -> a'\nk = 4\n", "k.structuredslugs");
    const std::string out = write_slugsin(spec);
    EXPECT_NE(out.find("[INPUT]\n## Integer without bits: k:3...3\na\n"), std::string::npos) << out;
    EXPECT_NE(out.find("[ENV_TRANS]\na'\n0\n"), std::string::npos) << out;
    const Gr1Spec back = parse_slugsin(out, "k.slugsin");
    expect_same_variables(spec, back);
    expect_same_parts(spec, back, Check::Semantic);
}

TEST(SlugsWriter, ArithmeticIsExact) {
    // Sums, coefficients, constants on both sides, every comparison: each line against its slugsin
    // encoding, over every valuation.
    const char* text =
        "[INPUT]\np:0...5\nq:1...6\n[OUTPUT]\nr:0...3\nt:-3...4\n[SYS_TRANS]\n"
        "p + q = r + 4\np + p + 3 > q + t\nt + 3 >= p\nq' + r' <= 7\nt != 0\nt < q + r'\np + q + r + t = 9\n"
        "t + t + t = r + 1\np = 7\nq + 1 > 12\n";
    const Gr1Spec spec = parse_structuredslugs(text, "arith.structuredslugs");
    const Gr1Spec back = parse_slugsin(write_slugsin(spec), "arith.slugsin");
    expect_same_parts(spec, back, Check::Semantic);
}

// Names that the readers accept but a writer cannot express are renamed, never refused.
Gr1Spec awkward_names() {
    Gr1Spec s;
    s.source = "awkward.slugsin";
    for (const char* name : {"a-b", "1x", "X", "next", "TRUE", "a_b", "a-b_"})
        s.add_variable(Variable::boolean(name, s.variables.size() % 2 == 0 ? Player::Env : Player::Sys));
    s.add_variable(Variable::integer("n@", Player::Sys, 0, 5));
    const auto add = [&](Part p, Formula f) {
        s.part(p).push_back(Conjunct{std::move(f), Provenance{p, Origin::User, {}, "", 0, {}, {}, {}}});
    };
    add(Part::SysTrans, Formula::iff(Formula::atom({1, true}), Formula::atom({0, true})));
    add(Part::SysTrans, Formula::implies(Formula::atom({3}), Formula::equals({7, true}, 4)));
    add(Part::SysGoals, Formula::disj({Formula::atom({5}), Formula::atom({6})}));
    add(Part::EnvGoals, Formula::conj({Formula::atom({2}), !Formula::atom({4})}));
    return s;
}

TEST(SlugsWriter, NamesTheFormatCannotExpressAreRenamedUniquely) {
    const Gr1Spec spec = awkward_names();
    const std::string structured = write_structuredslugs(spec);
    const std::string prefix = write_slugsin(spec);
    EXPECT_NE(structured.find("# renamed: 'a-b' is written as a_b_2"), std::string::npos) << structured;
    EXPECT_NE(structured.find("# renamed: '1x' is written as v_1x"), std::string::npos) << structured;
    EXPECT_NE(structured.find("# renamed: 'X' is written as X_"), std::string::npos) << structured;
    EXPECT_NE(prefix.find("# renamed: 'n@' is written as n_"), std::string::npos) << prefix;
    EXPECT_EQ(prefix.find("'a-b' is written"), std::string::npos) << prefix;  // slugsin takes '-'
    for (const Gr1Spec& back :
         {parse_structuredslugs(structured, "back.structuredslugs"), parse_slugsin(prefix, "back.slugsin")}) {
        ASSERT_EQ(back.variables.size(), spec.variables.size());
        std::set<std::string> names;
        for (const auto& v : back.variables) names.insert(v.name);
        EXPECT_EQ(names.size(), spec.variables.size());  // no two variables merged
        expect_same_parts(spec, back, Check::Semantic);
    }
}

// -- Every shared file --------------------------------------------------------------------------

std::vector<std::string> shared_files() {
    std::vector<std::string> out;
    for (const std::string folder : {"benchmarks/slugs", "oracle/random"})
        for (const auto& e : std::filesystem::directory_iterator(test::shared_path(folder)))
            if (e.path().extension() == ".structuredslugs") out.push_back(e.path().string());
    std::sort(out.begin(), out.end());
    return out;
}

TEST(SlugsWriter, StructuredRoundTripOfEverySharedFile) {
    GR1X_REQUIRE_SHARED();
    for (const auto& path : shared_files()) {
        SCOPED_TRACE(path);
        const Gr1Spec spec = read_structuredslugs(path);
        const Gr1Spec back = parse_structuredslugs(write_structuredslugs(spec), "back.structuredslugs");
        expect_same_variables(spec, back);
        expect_same_parts(spec, back, Check::Structural);
    }
}

TEST(SlugsWriter, SlugsinRoundTripOfEverySharedFile) {
    GR1X_REQUIRE_SHARED();
    for (const auto& path : shared_files()) {
        SCOPED_TRACE(path);
        const Gr1Spec spec = read_structuredslugs(path);
        const std::string out = write_slugsin(spec);
        EXPECT_LT(out.size(), 100'000u);  // adders and comparators stay linear in the bits
        const Gr1Spec back = parse_slugsin(out, "back.slugsin");
        expect_same_variables(spec, back);
        expect_same_parts(spec, back, Check::Semantic);
        EXPECT_TRUE(back.warnings.empty());
    }
}

}  // namespace
}  // namespace gr1x::slugs

namespace gr1x::slugs {
namespace {

TEST(SlugsWriter, HugeConjunctionsStayFlatAndExact) {
    // 100000 conjuncts on one line: the prefix text must not nest without bound (slugs and gr1x
    // read it back), and the structured text is one long line.
    std::string line = "a";
    for (int i = 0; i < 100000; ++i) line += i % 2 == 0 ? " & b" : " & !a'";
    const Gr1Spec spec =
        parse_structuredslugs("[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n" + line + "\n", "huge.structuredslugs");
    const Gr1Spec back = parse_slugsin(write_slugsin(spec), "huge.slugsin");
    const Formula& f = spec.part(Part::SysTrans)[0].formula;
    const Formula& g = back.part(Part::SysTrans)[0].formula;
    for (int v = 0; v < 8; ++v) {
        const auto val = [v](VarRef r) { return (v >> (r.var + (r.next ? 2 : 0))) & 1; };
        EXPECT_EQ(evaluate(f, val), evaluate(g, val)) << v;
    }
    const Gr1Spec again = parse_structuredslugs(write_structuredslugs(spec), "again.structuredslugs");
    EXPECT_EQ(again.part(Part::SysTrans)[0].formula, f);
}

}  // namespace
}  // namespace gr1x::slugs

namespace gr1x::slugs {
namespace {

TEST(SlugsWriter, ExportedFilesLoadByExtension) {
    const Gr1Spec spec = parse_structuredslugs(kWorked, "worked.structuredslugs");
    const auto dir = std::filesystem::temp_directory_path() / ("gr1x_slugs_writer_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const std::string in = (dir / "worked.slugsin").string();
    const std::string st = (dir / "worked.structuredslugs").string();
    std::ofstream(in) << write_slugsin(spec);
    std::ofstream(st) << write_structuredslugs(spec);
    const Gr1Spec a = load_spec(in);
    const Gr1Spec b = load_spec(st);
    EXPECT_EQ(a.format, InputFormat::Slugsin);
    EXPECT_EQ(b.format, InputFormat::StructuredSlugs);
    expect_same_variables(spec, a);
    expect_same_parts(spec, a, Check::Semantic);
    expect_same_parts(spec, b, Check::Structural);
    std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gr1x::slugs

namespace gr1x::slugs {
namespace {

// LTLMoP input exported and read back: the same variables (the location becomes an integer over
// its regions), the same conjuncts part by part (the topology included), and the `all` initial
// semantics, which the exported file's first line carries.
void expect_ltlmop_round_trip(const std::string& path) {
    SCOPED_TRACE(path);
    const Gr1Spec spec = ltlmop::read_ltlmop(path);
    ASSERT_EQ(spec.init, InitSemantics::All);
    const Gr1Spec structured = parse_structuredslugs(write_structuredslugs(spec), "back.structuredslugs");
    EXPECT_EQ(structured.init, InitSemantics::All);
    expect_same_variables(spec, structured);
    expect_same_parts(spec, structured, Check::Structural);
    const Gr1Spec prefix = parse_slugsin(write_slugsin(spec), "back.slugsin");
    EXPECT_EQ(prefix.init, InitSemantics::All);
    expect_same_variables(spec, prefix);
    expect_same_parts(spec, prefix, Check::Semantic);
}

// Round-trips every .spec below `dir`; returns how many there were.
size_t round_trip_specs_below(const std::string& dir) {
    size_t seen = 0;
    for (const auto& e : std::filesystem::recursive_directory_iterator(dir))
        if (e.path().extension() == ".spec") {
            expect_ltlmop_round_trip(e.path().string());
            ++seen;
        }
    return seen;
}

TEST(SlugsWriter, BundledLtlmopExamplesRoundTrip) {
    EXPECT_GE(round_trip_specs_below(test::source_path("examples/hallway")), 3u);
}

TEST(SlugsWriter, SharedLtlmopExamplesRoundTrip) {
    GR1X_REQUIRE_SHARED();
    EXPECT_GE(round_trip_specs_below(test::shared_path("examples")), 17u);
}

TEST(SlugsWriter, OnlyTheFirstLineCarriesTheRoboticsSemantics) {
    const std::string body = "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\nb' -> a\n";
    const std::string marker = "# Run slugs with --sysInitRoboticsSemantics\n";
    EXPECT_EQ(parse_structuredslugs(marker + body, "m.structuredslugs").init, InitSemantics::All);
    EXPECT_EQ(parse_structuredslugs("# x\n" + marker + body, "m.structuredslugs").init, InitSemantics::EnvAllSysExists);
    EXPECT_EQ(parse_structuredslugs(body, "m.structuredslugs").init, InitSemantics::EnvAllSysExists);
    const std::string prefix = "[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n| ! b' a\n";
    EXPECT_EQ(parse_slugsin(marker + prefix, "m.slugsin").init, InitSemantics::All);
    EXPECT_EQ(parse_slugsin(prefix, "m.slugsin").init, InitSemantics::EnvAllSysExists);
}

}  // namespace
}  // namespace gr1x::slugs
