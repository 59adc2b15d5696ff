// The .slugsin reader: prefix notation, $/? buffers, integer bits read back as one variable,
// range-limit lines, and errors worded as slugs words them.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "solver/solve.h"
#include "spec/slugs/integer_bits.h"
#include "spec/slugs/integer_recovery.h"
#include "spec/slugs/slugsin_reader.h"
#include "spec/slugs/structured_reader.h"
#include "spec/slugs/writer.h"
#include "tests/support/paths.h"

namespace gr1x::slugs {
namespace {

constexpr const char* kUnrealizable1 = R"([INPUT]
a
b
[OUTPUT]
x
y
[ENV_INIT]
! a
! b
[SYS_INIT]
! x
! y
[ENV_LIVENESS]
& a ! b
& b ! a
[SYS_LIVENESS]
& a b
[SYS_TRANS]
| ! x ! y
)";

std::string print(const Gr1Spec& s, Part p, size_t i = 0) { return to_string(s.part(p).at(i).formula, s.variables); }

SourceError error_of(const std::string& text) {
    try {
        (void)parse_slugsin(text, "bad.slugsin");
    } catch (const SourceError& e) {
        return e;
    }
    ADD_FAILURE() << "no error for:\n" << text;
    return SourceError(SourcePos{}, "none");
}

// Checks that `f` (over one integer variable) holds exactly for the values where `expected` does.
template <class P>
void expect_values(const Formula& f, int lo, int hi, P expected) {
    for (int v = lo; v <= hi; ++v) EXPECT_EQ(evaluate(f, [v](VarRef) { return v; }), expected(v)) << "value " << v;
}

TEST(SlugsSlugsin, ReadsUnrealizable1) {
    const Gr1Spec s = parse_slugsin(kUnrealizable1, "unrealizable1.slugsin");
    ASSERT_EQ(s.variables.size(), 4u);
    EXPECT_EQ(s.variables[0].name, "a");
    EXPECT_EQ(s.variables[0].player, Player::Env);
    EXPECT_EQ(s.variables[2].name, "x");
    EXPECT_EQ(s.variables[2].player, Player::Sys);
    EXPECT_EQ(s.format, InputFormat::Slugsin);
    EXPECT_EQ(s.init, InitSemantics::EnvAllSysExists);
    ASSERT_EQ(s.part(Part::EnvInit).size(), 2u);
    EXPECT_EQ(print(s, Part::EnvInit), "!a");
    EXPECT_EQ(print(s, Part::EnvInit, 1), "!b");
    EXPECT_EQ(print(s, Part::SysInit, 1), "!y");
    ASSERT_EQ(s.part(Part::EnvGoals).size(), 2u);
    EXPECT_EQ(print(s, Part::EnvGoals), "a & !b");
    EXPECT_EQ(print(s, Part::EnvGoals, 1), "b & !a");
    EXPECT_EQ(print(s, Part::SysGoals), "a & b");
    EXPECT_EQ(print(s, Part::SysTrans), "!x | !y");
    EXPECT_TRUE(s.part(Part::EnvTrans).empty());
    const Provenance& p = s.part(Part::SysTrans)[0].provenance;
    EXPECT_EQ(p.pos.line, 19u);
    EXPECT_EQ(p.pos.column, 1u);
    EXPECT_EQ(p.sentence, "| ! x ! y");
    EXPECT_EQ(p.part, Part::SysTrans);
    EXPECT_NO_THROW(validate(s, true));
}

TEST(SlugsSlugsin, OperatorsAndPrimes) {
    const Gr1Spec s =
        parse_slugsin("[INPUT]\na\n[OUTPUT]\nb\n[SYS_TRANS]\n^ a b'\n| 0 & 1 a\n! ! a\n&   a\t b\n", "o.slugsin");
    EXPECT_EQ(print(s, Part::SysTrans), "a ^ b'");
    EXPECT_EQ(print(s, Part::SysTrans, 1), "a");
    EXPECT_EQ(print(s, Part::SysTrans, 2), "a");
    EXPECT_EQ(print(s, Part::SysTrans, 3), "a & b");
}

TEST(SlugsSlugsin, MemoryBuffers) {
    const Gr1Spec s = parse_slugsin(
        "[INPUT]\na\nb\nc\n[SYS_TRANS]\n$ 3 a & ? 0 b | ? 1 c\n$ 2 a $ 2 b ? 0\n$ 2 a & ? 0 $ 2 b | ? 0 c\n$ 1 ! c\n",
        "m.slugsin");
    EXPECT_EQ(print(s, Part::SysTrans), "a & b | c");
    EXPECT_EQ(print(s, Part::SysTrans, 1), "b");            // ? refers to the innermost buffer
    EXPECT_EQ(print(s, Part::SysTrans, 2), "a & (b | c)");  // the first ? 0 is outside the inner buffer
    EXPECT_EQ(print(s, Part::SysTrans, 3), "!c");
}

TEST(SlugsSlugsin, IntegerBitsReadBackAsOneVariable) {
    const Gr1Spec s = parse_slugsin(R"([INPUT]
a
b@0.0.10
b@1
b@2
b@3
[OUTPUT]
c@0.2.8
c@1
c@2
d
[ENV_INIT]
! a
$ 1 & ! b@3 & ! b@2 & ! b@1 & ! ^ b@0.0.10 1 1
## Variable limits: 0<=b<=10
| ! b@3 & ! b@2 | ! b@1 | ! b@0.0.10 0
[ENV_TRANS]
## Variable limits: 0<=b'<=10
| ! b@3' & ! b@2' | ! b@1' | ! b@0.0.10' 0
[SYS_INIT]
& c@0.2.8 & c@1 ! c@2
## Variable limits: 2<=c<=8
| ! c@2 | ! c@1 ! c@0.2.8
[SYS_TRANS]
## Variable limits: 2<=c'<=8
| ! c@2' | ! c@1' ! c@0.2.8'
c@2'
)",
                                    "bits.slugsin");
    ASSERT_EQ(s.variables.size(), 4u);
    EXPECT_EQ(s.variables[1].name, "b");
    EXPECT_EQ(s.variables[1].type, VarType::Integer);
    EXPECT_EQ(s.variables[1].lo, 0);
    EXPECT_EQ(s.variables[1].hi, 10);
    EXPECT_EQ(s.variables[1].player, Player::Env);
    EXPECT_EQ(s.variables[1].declared_at.line, 3u);
    EXPECT_EQ(s.variables[2].name, "c");
    EXPECT_EQ(s.variables[2].lo, 2);
    EXPECT_EQ(s.variables[2].hi, 8);
    EXPECT_EQ(s.variables[2].player, Player::Sys);
    EXPECT_EQ(s.variables[3].name, "d");
    // The limit lines are redundant with gr1x's domains and are dropped.
    EXPECT_EQ(s.part(Part::EnvInit).size(), 2u);
    EXPECT_TRUE(s.part(Part::EnvTrans).empty());
    EXPECT_EQ(s.part(Part::SysInit).size(), 1u);
    EXPECT_EQ(s.part(Part::SysTrans).size(), 1u);
    EXPECT_TRUE(s.warnings.empty());
    expect_values(s.part(Part::EnvInit)[1].formula, 0, 10, [](int v) { return v == 1; });  // b = 1
    expect_values(s.part(Part::SysInit)[0].formula, 2, 8, [](int v) { return v == 5; });   // bits (1,1,0): 2 + 3
    const Formula& high = s.part(Part::SysTrans)[0].formula;                               // bit 2 of c' - 2
    EXPECT_EQ(high.support(), (std::vector<VarRef>{{2, true}}));
    expect_values(high, 2, 8, [](int v) { return ((v - 2) & 4) != 0; });
}

TEST(SlugsSlugsin, EveryBitOfAnIntegerDecodes) {
    std::string text = "[INPUT]\nn@0.-3.17\nn@1\nn@2\nn@3\nn@4\n[ENV_TRANS]\n";
    for (int k = 0; k < 5; ++k) text += "n@" + std::string(k == 0 ? "0.-3.17" : std::to_string(k)) + "'\n";
    const Gr1Spec s = parse_slugsin(text, "n.slugsin");
    ASSERT_EQ(s.variables.size(), 1u);
    EXPECT_EQ(s.variables[0].lo, -3);
    EXPECT_EQ(s.variables[0].hi, 17);
    ASSERT_EQ(s.part(Part::EnvTrans).size(), 5u);
    for (uint32_t k = 0; k < 5; ++k)
        expect_values(s.part(Part::EnvTrans)[k].formula, -3, 17, [k](int v) { return (((v + 3) >> k) & 1) != 0; });
    ASSERT_EQ(s.warnings.size(), 1u);  // no limit lines: slugs would allow 18..28
    EXPECT_NE(s.warnings[0].find("Variable limits"), std::string::npos);
}

TEST(SlugsSlugsin, ReadsIntegersWithoutBitsFromGr1xComment) {
    const Gr1Spec s = parse_slugsin("[INPUT]\n## Integer without bits: k:4...4\na\n[ENV_INIT]\na\n", "k.slugsin");
    ASSERT_EQ(s.variables.size(), 2u);
    EXPECT_EQ(s.variables[0].name, "k");
    EXPECT_EQ(s.variables[0].lo, 4);
    EXPECT_EQ(s.variables[0].hi, 4);
}

TEST(SlugsSlugsin, ErrorsAsSlugsWordsThem) {
    auto e = error_of("[INPUT]\na\nb\n[OUTPUT]\nx\n[SYS_TRANS]\n& a\n");
    EXPECT_EQ(e.message(), "Error reading line 7. Premature end of line.");
    EXPECT_EQ(e.pos().line, 7u);
    e = error_of("[INPUT]\na\n[SYS_TRANS]\n& a a x\n");
    EXPECT_EQ(e.message(), "Error reading line 4. There are stray characters: 'x'");
    EXPECT_EQ(e.pos().column, 7u);
    e = error_of("[INPUT]\na\n[SYS_TRANS]\n| a q\n");
    EXPECT_EQ(e.message(), "Error reading line 4. The variable q has not been found.");
    EXPECT_EQ(e.pos().column, 5u);
    e = error_of("[INPUT]\na\n[OUTPUT_A]\nb\n");
    EXPECT_EQ(e.message(), "Sorry. Didn't recognize category [OUTPUT_A]");
    EXPECT_EQ(e.pos().line, 3u);
    EXPECT_NE(error_of("[INPUT]\na\n[SYS_TRANS]\n? 0\n").message().find("not inside a '$' buffer"), std::string::npos);
    EXPECT_NE(error_of("[INPUT]\na\n[SYS_TRANS]\n$ 2 a ? 1\n").message().find("points past"), std::string::npos);
    EXPECT_NE(error_of("[INPUT]\na\n[SYS_TRANS]\n$ 0\n").message().find("no value"), std::string::npos);
    EXPECT_NE(error_of("[INPUT]\na\n[SYS_TRANS]\n$ x a\n").message().find("Expected a number"), std::string::npos);
    EXPECT_NE(error_of("[INPUT]\na\n[SYS_TRANS]\n$ 1 a & ? 0 a\n").message().find("stray characters: '& ? 0 a'"),
              std::string::npos);
    // Inside a nested buffer, ? refers to the innermost one, which has no value yet.
    EXPECT_NE(error_of("[INPUT]\na\n[SYS_TRANS]\n$ 2 a $ 1 ? 0\n").message().find("points past the 0"),
              std::string::npos);
    e = error_of("[INPUT]\na\n[OUTPUT]\ny\n[ENV_INIT]\ny\n");
    EXPECT_NE(e.message().find("The variable 'y' is not allowed for this type of expression"), std::string::npos);
    EXPECT_EQ(e.pos().line, 6u);
    EXPECT_NE(error_of("[INPUT]\na\n[OUTPUT]\ny\n[ENV_TRANS]\ny'\n").message().find("not allowed"), std::string::npos);
    EXPECT_NE(error_of("[INPUT]\na\n[ENV_INIT]\na'\n").message().find("not allowed"), std::string::npos);
    EXPECT_NE(error_of("[INPUT]\na\n[INPUT]\na\n").message().find("declared twice"), std::string::npos);
    EXPECT_NE(error_of("[INPUT]\na b\n").message().find("one variable name per line"), std::string::npos);
    EXPECT_NE(error_of("[INPUT]\n&\n").message().find("operator"), std::string::npos);
    EXPECT_NE(error_of("a\n").message().find("not inside any section"), std::string::npos);
    EXPECT_NE(error_of("# only a comment\n\n").message().find("no sections"), std::string::npos);
}

TEST(SlugsSlugsin, BitGroupErrors) {
    auto e = error_of("[INPUT]\nb@0.0.10\nb@1\n");
    EXPECT_NE(e.message().find("needs 4 bits, but 'b@2' is not declared"), std::string::npos);
    EXPECT_EQ(e.pos().line, 2u);
    e = error_of("[INPUT]\nb@0.0.2\nb@1\nb@2\n");
    EXPECT_NE(e.message().find("beyond the 2 bit(s)"), std::string::npos);
    EXPECT_EQ(e.pos().line, 4u);
    EXPECT_NE(error_of("[INPUT]\nb@0.0.3\n[OUTPUT]\nb@1\n").message().find("another section"), std::string::npos);
    EXPECT_NE(error_of("[INPUT]\nb@0.0.3\nb@1\nb@1\n").message().find("declared twice"), std::string::npos);
    EXPECT_NE(error_of("[INPUT]\nb\nb@0.0.1\n").message().find("declared twice"), std::string::npos);
    EXPECT_NE(error_of("[INPUT]\nb@0.0.99999999\n").message().find("more than 65536 values"), std::string::npos);
    // A bit name without its bit 0 is an ordinary Boolean.
    const Gr1Spec s = parse_slugsin("[INPUT]\nq@1\n[ENV_INIT]\nq@1\n", "q.slugsin");
    EXPECT_EQ(s.variables[0].type, VarType::Boolean);
}

TEST(SlugsSlugsin, LongAndDeepLinesDoNotCrash) {
    std::string wide = "[INPUT]\na\n[SYS_TRANS]\n";
    for (int i = 0; i < 250000; ++i) wide += "& a ";
    wide += "a\n";  // a 1 MB line: a conjunction of 250001 literals
    const Gr1Spec s = parse_slugsin(wide, "w.slugsin");
    EXPECT_EQ(s.part(Part::SysTrans)[0].formula.children().size(), 250001u);
    std::string left = "[INPUT]\na\n[SYS_TRANS]\n";
    for (int i = 0; i < 100000; ++i) left += "| ";
    left += "a";
    for (int i = 0; i < 100000; ++i) left += " a";
    EXPECT_EQ(parse_slugsin(left + "\n", "l.slugsin").part(Part::SysTrans)[0].formula.children().size(), 100001u);
    std::string xors = "[INPUT]\na\n[SYS_TRANS]\n";
    for (int i = 0; i < 200000; ++i) xors += "^ a ";
    EXPECT_NE(error_of(xors + "a\n").message().find("nested too deeply"), std::string::npos);
    std::string nots = "[INPUT]\na\n[SYS_TRANS]\n";
    for (int i = 0; i < 200000; ++i) nots += "! ";
    EXPECT_NE(error_of(nots + "a\n").message().find("nested too deeply"), std::string::npos);
    // Each entry doubles the previous one: the tree would have 2^60 nodes.
    std::string doubling = "[INPUT]\na\n[SYS_TRANS]\n$ 60 a";
    for (int i = 0; i < 59; ++i) doubling += " | ? " + std::to_string(i) + " ? " + std::to_string(i);
    EXPECT_NE(error_of(doubling + "\n").message().find("too large"), std::string::npos);
}

// -- Integers recovered from bit circuits (integer_recovery.h) ----------------------------------

// "" when f and g agree on every valuation of the variables they read (within their domains),
// else a counterexample.
std::string disagreement(const Formula& f, const Formula& g, const std::vector<Variable>& vars) {
    std::vector<VarRef> refs = f.support();
    for (const VarRef r : g.support()) refs.push_back(r);
    std::sort(refs.begin(), refs.end());
    refs.erase(std::unique(refs.begin(), refs.end()), refs.end());
    std::vector<int32_t> v(vars.size() * 2, 0);
    const auto value = [&](VarRef r) { return v[r.var * 2 + (r.next ? 1 : 0)]; };
    for (const VarRef r : refs) v[r.var * 2 + (r.next ? 1 : 0)] = vars[r.var].lo;
    while (true) {
        if (evaluate(f, value) != evaluate(g, value)) {
            std::string out;
            for (const VarRef r : refs)
                out += vars[r.var].name + (r.next ? "'" : "") + "=" + std::to_string(value(r)) + " ";
            return out;
        }
        size_t i = 0;
        for (; i < refs.size() && value(refs[i]) == vars[refs[i].var].hi; ++i)
            v[refs[i].var * 2 + (refs[i].next ? 1 : 0)] = vars[refs[i].var].lo;
        if (i == refs.size()) return "";
        ++v[refs[i].var * 2 + (refs[i].next ? 1 : 0)];
    }
}

std::vector<Variable> recovery_variables() {
    return {Variable::integer("a", Player::Env, 0, 5), Variable::integer("b", Player::Env, -2, 4),
            Variable::integer("c", Player::Sys, 1, 3), Variable::boolean("d", Player::Sys)};
}

// Random formulas built the way slugsin reads them: bits of integers (value intervals),
// comparisons and a Boolean, under every connective.
Formula random_formula(std::mt19937& rng, const std::vector<Variable>& vars, int depth) {
    const auto pick = [&](int n) { return static_cast<int>(rng() % static_cast<unsigned>(n)); };
    const VarRef ref{static_cast<uint32_t>(pick(3)), pick(3) == 0};
    if (depth == 0 || pick(4) == 0) {
        switch (pick(3)) {
            case 0: return bit_formula(ref, vars[ref.var], static_cast<uint32_t>(pick(3)));
            case 1: {
                const VarRef other{static_cast<uint32_t>(pick(3)), pick(3) == 0};
                LinearSum sum = LinearSum::of(ref) + LinearSum::of(other);
                if (pick(2) == 0) sum = LinearSum::of(ref) - LinearSum::of(other);
                return Formula::compare(sum, static_cast<CmpOp>(pick(6)), LinearSum::of(pick(7) - 2));
            }
            default: return Formula::atom(VarRef{3, pick(2) == 1});
        }
    }
    Formula x = random_formula(rng, vars, depth - 1);
    Formula y = random_formula(rng, vars, depth - 1);
    switch (pick(6)) {
        case 0: return Formula::negate(x);
        case 1: return Formula::conj({x, y, random_formula(rng, vars, depth - 1)});
        case 2: return Formula::disj({x, y});
        case 3: return Formula::exclusive_or(x, y);
        case 4: return Formula::iff(x, y);
        default: return Formula::implies(x, y);
    }
}

TEST(SlugsSlugsin, RecoveredFormulasAgreeOnEveryValuationOfTheDomains) {
    const std::vector<Variable> vars = recovery_variables();
    std::mt19937 rng(13);
    uint64_t before = 0;
    uint64_t after = 0;
    for (int i = 0; i < 300; ++i) {
        const Formula f = random_formula(rng, vars, 4);
        const Formula g = recover_integers(f, vars);
        before += tree_size(f);
        after += tree_size(g);
        ASSERT_EQ(disagreement(f, g, vars), "") << to_string(f, vars) << "\nrecovered as " << to_string(g, vars);
    }
    EXPECT_LT(after, before);  // the recovery does replace subformulas by smaller ones
}

TEST(SlugsSlugsin, CompilerCircuitsBecomeComparisonsAgain) {
    // Through gr1x's slugsin writer: sums and comparisons as adders and comparators over the
    // bits, on domains that fill their bits and domains that do not (p: 0...10, q: -3...4).
    const char* text =
        "[INPUT]\np:0...10\nq:-3...4\n[OUTPUT]\nr:0...3\nt:1...6\nz\n[SYS_TRANS]\n"
        "p' <= p + 1\nq = r'\np + q + r <= 4\nt' = t + 1\np = 2 & r <= 2\nq' != q\nz' -> p' + 2 > t\n"
        "r = 1 | r = 3\nr + r + 1 >= t'\n";
    const Gr1Spec spec = parse_structuredslugs(text, "c.structuredslugs");
    const Gr1Spec back = parse_slugsin(write_slugsin(spec), "c.slugsin");
    ASSERT_EQ(back.part(Part::SysTrans).size(), spec.part(Part::SysTrans).size());
    for (size_t i = 0; i < spec.part(Part::SysTrans).size(); ++i) {
        const Formula& f = spec.part(Part::SysTrans)[i].formula;
        const Formula& g = back.part(Part::SysTrans)[i].formula;
        SCOPED_TRACE(to_string(f, spec.variables) + " read back as " + to_string(g, back.variables));
        EXPECT_EQ(disagreement(f, g, spec.variables), "");
        EXPECT_LE(tree_size(g), tree_size(f) + 1);  // the circuit is gone (it has hundreds of gates)
    }
    EXPECT_EQ(back.part(Part::SysTrans)[0].formula.kind(), Kind::Cmp);
    EXPECT_EQ(back.part(Part::SysTrans)[2].formula.kind(), Kind::Cmp);
}

// An invariant: the slugsin form that gr1x writes, read back, is the same game (the same
// verdict, states and edges), on every random spec of the shared oracle folder.
TEST(SlugsSlugsin, ExportedRandomSpecsAreTheSameGame) {
    GR1X_REQUIRE_SHARED();
    size_t files = 0;
    for (const auto& e : std::filesystem::directory_iterator(test::shared_path("oracle/random"))) {
        if (e.path().extension() != ".structuredslugs") continue;
        SCOPED_TRACE(e.path().string());
        ++files;
        const Gr1Spec spec = read_structuredslugs(e.path().string());
        const Gr1Spec back = parse_slugsin(write_slugsin(spec), "back.slugsin");
        // Every variable kept in the state: a variable read only in a tautology (`s | !s`) is
        // left out of the state in one form and not in the other.
        SolveOptions o;
        o.drop_unread_variables = false;
        const SolveResult a = solve(spec, o);
        const SolveResult b = solve(back, o);
        EXPECT_EQ(a.realizable, b.realizable);
        EXPECT_EQ(a.stats.states, b.stats.states);
        EXPECT_EQ(a.stats.env_moves, b.stats.env_moves);
        EXPECT_EQ(a.stats.edges, b.stats.edges);
    }
    EXPECT_EQ(files, 300U);
}

}  // namespace
}  // namespace gr1x::slugs
