// The move search, tested directly against brute force: MoveEnumerator (one part, cached
// by its projection) and MoveProduct (independent parts, free slots, the condition) give
// exactly the assignments that satisfy every conjunct, for every value of the other
// slots, on random specifications; cache ids name equal lists; domains that end at
// INT32_MAX are enumerated without overflow.
#include <gtest/gtest.h>

#include <map>
#include <set>
#include <vector>

#include "solver/move_enumerator.h"
#include "solver/move_product.h"
#include "spec/slugs/structured_reader.h"
#include "spec/source_error.h"
#include "tests/support/random_spec.h"

namespace gr1x {
namespace {

using Tuple = std::vector<int32_t>;

// The system's next slots (assigned by a reply) and the others (known: the state and the
// environment's next values).
std::pair<std::vector<uint32_t>, std::vector<uint32_t>> reply_slots(const Gr1Spec& spec) {
    const auto n = static_cast<uint32_t>(spec.variables.size());
    std::vector<uint32_t> assign, known;
    for (uint32_t v = 0; v < n; ++v) {
        known.push_back(v);
        (spec.variables[v].player == Player::Sys ? assign : known).push_back(n + v);
    }
    return {assign, known};
}

// Calls f() for every assignment of `slots` within their domains.
template <class F>
void for_all(const std::vector<uint32_t>& slots, const std::vector<SlotDomain>& d, std::vector<int32_t>& values,
             size_t k, F&& f) {
    if (k == slots.size()) {
        f();
        return;
    }
    for (int64_t v = d[slots[k]].lo; v <= d[slots[k]].hi; ++v) {
        values[slots[k]] = static_cast<int32_t>(v);
        for_all(slots, d, values, k + 1, f);
    }
}

std::set<Tuple> brute_force(const std::vector<uint32_t>& assign, const std::vector<CompiledFormula>& conjuncts,
                            const std::vector<SlotDomain>& d, std::vector<int32_t> values) {
    std::set<Tuple> out;
    for_all(assign, d, values, 0, [&] {
        for (const auto& c : conjuncts)
            if (!c.eval(values.data())) return;
        Tuple t;
        for (const uint32_t s : assign) t.push_back(values[s]);
        out.insert(t);
    });
    return out;
}

std::set<Tuple> listed(const MoveEnumerator::Solutions& sol) {
    std::set<Tuple> out;
    for (uint32_t k = 0; k < sol.count; ++k) out.insert(Tuple(sol[k], sol[k] + sol.width));
    EXPECT_EQ(out.size(), sol.count) << "a solution listed twice";
    return out;
}

std::set<Tuple> visited(MoveProduct& p, const std::vector<uint32_t>& assign, std::vector<int32_t> values) {
    std::set<Tuple> out;
    if (!p.solve(values.data())) return out;
    uint64_t visits = 0;
    p.for_each(values.data(), [&] {
        Tuple t;
        for (const uint32_t s : assign) t.push_back(values[s]);
        out.insert(t);
        ++visits;
    });
    EXPECT_EQ(visits, out.size()) << "a solution visited twice";
    EXPECT_EQ(p.count(), visits);
    return out;
}

// The first solution, searched alone, is the one that the whole list and the product's
// visit give first (or none when they give none).
void expect_first_is_listed_first(MoveEnumerator& one, MoveProduct& product, const std::vector<uint32_t>& assign,
                                  const std::vector<int32_t>& values, const MoveEnumerator::Solutions& sol) {
    const Tuple listed_first = sol.count == 0 ? Tuple{} : Tuple(sol[0], sol[0] + sol.width);
    std::vector<int32_t> scratch = values;
    const int32_t* row = one.first(scratch.data());
    EXPECT_EQ(row == nullptr ? Tuple{} : Tuple(row, row + assign.size()), listed_first);
    Tuple visited_first;
    std::vector<int32_t> v = values;
    if (product.solve(v.data())) {
        product.first(v.data());
        for (const uint32_t s : assign) visited_first.push_back(v[s]);
    }
    std::vector<int32_t> w = values;
    Tuple solved_first;
    const bool solved = product.solve_first(w.data());
    if (solved)
        for (const uint32_t s : assign) solved_first.push_back(w[s]);
    EXPECT_EQ(solved, sol.count != 0);
    EXPECT_EQ(solved_first, visited_first);
}

// The system's replies of random specs: every (state, input) of the domains.
TEST(MoveSearch, RepliesEqualBruteForceOnRandomSpecs) {
    uint64_t checked = 0;
    for (uint64_t seed = 1; seed <= 300; ++seed) {
        const Gr1Spec spec = test::random_spec(seed);
        const auto n = static_cast<uint32_t>(spec.variables.size());
        const auto d = slot_domains(spec);
        const auto [assign, known] = reply_slots(spec);
        const auto conjuncts = compile_part(spec, Part::SysTrans);
        MoveEnumerator one(assign, conjuncts, d);
        MoveProduct product(assign, conjuncts, d);
        std::map<uint32_t, std::set<Tuple>> by_id;
        std::vector<int32_t> values(2 * size_t{n}, 0);
        for_all(known, d, values, 0, [&] {
            const auto expected = brute_force(assign, conjuncts, d, values);
            std::vector<int32_t> scratch = values;
            const auto sol = one.solutions(scratch.data());
            const auto got = listed(sol);
            EXPECT_EQ(got, expected) << "seed " << seed;
            EXPECT_EQ(visited(product, assign, values), expected) << "seed " << seed;
            expect_first_is_listed_first(one, product, assign, values, sol);
            if (sol.id != 0) {  // a cached list: the same id always names the same list
                const auto [it, first] = by_id.try_emplace(sol.id, got);
                if (!first) {
                    EXPECT_EQ(it->second, got) << "seed " << seed << ": cache id " << sol.id;
                }
            }
            ++checked;
        });
    }
    EXPECT_GT(checked, 10000U);
}

// The keys of MoveProduct::for_each_key are, in for_each's order, the base plus each term of
// the solution's values: a mixed-radix number in one word, bit fields over two words, and a
// slot without a term.
std::vector<std::vector<uint64_t>> expected_keys(MoveProduct& p, const std::vector<MoveProduct::KeyTerm>& terms,
                                                 uint32_t words, const std::vector<uint64_t>& base,
                                                 std::vector<int32_t> values) {
    std::vector<std::vector<uint64_t>> out;
    p.for_each(values.data(), [&] {
        std::vector<uint64_t> key = base;
        for (const auto& t : terms) key[t.word] += static_cast<uint64_t>(int64_t{values[t.slot]} - t.lo) * t.mult;
        out.push_back(key);
    });
    (void)words;
    return out;
}

std::vector<std::vector<uint64_t>> keys_of(MoveProduct& p, uint32_t words, const std::vector<uint64_t>& base) {
    std::vector<std::vector<uint64_t>> out;
    p.for_each_key(base.data(), [&](const uint64_t* key) { out.emplace_back(key, key + words); });
    return out;
}

// Terms for the slots of `assign` but the first: radix (one word, strides) or fields
// (alternating words, 8-bit fields).
std::vector<MoveProduct::KeyTerm> key_terms(const std::vector<uint32_t>& assign, const std::vector<SlotDomain>& d,
                                            bool radix) {
    std::vector<MoveProduct::KeyTerm> terms;
    uint64_t stride = 7;
    for (size_t i = 1; i < assign.size(); ++i) {
        const uint32_t s = assign[i];
        if (radix) {
            terms.push_back({s, 0, stride, d[s].lo});
            stride *= static_cast<uint64_t>(int64_t{d[s].hi} - d[s].lo + 1);
        } else {
            terms.push_back({s, static_cast<uint32_t>(i % 2), uint64_t{1} << (8 * (i / 2) % 64), d[s].lo});
        }
    }
    return terms;
}

TEST(MoveSearch, KeysAreTheSolutionsTermsInVisitOrder) {
    uint64_t checked = 0;
    for (uint64_t seed = 1; seed <= 200; ++seed) {
        const Gr1Spec spec = test::random_spec(seed);
        const auto n = static_cast<uint32_t>(spec.variables.size());
        const auto d = slot_domains(spec);
        const auto [assign, known] = reply_slots(spec);
        for (const bool radix : {true, false}) {
            const uint32_t words = radix ? 1 : 2;
            const auto terms = key_terms(assign, d, radix);
            MoveProduct product(assign, compile_part(spec, Part::SysTrans), d);
            product.set_key(terms, words);
            const std::vector<uint64_t> base = radix ? std::vector<uint64_t>{3} : std::vector<uint64_t>{5, 1ULL << 63};
            std::vector<int32_t> values(2 * size_t{n}, 0);
            for_all(known, d, values, 0, [&] {
                std::vector<int32_t> scratch = values;
                if (!product.solve(scratch.data())) return;
                const auto got = keys_of(product, words, base);
                EXPECT_EQ(got, expected_keys(product, terms, words, base, scratch)) << "seed " << seed;
                EXPECT_EQ(got.size(), product.count());
                ++checked;
            });
        }
    }
    EXPECT_GT(checked, 5000U);
}

// Parts: conjuncts over disjoint slots are searched apart, unread slots are free.
TEST(MoveSearch, AProductSplitsIndependentPartsAndFreeSlots) {
    const Gr1Spec spec = slugs::parse_structuredslugs(
        "[INPUT]\ne\n[OUTPUT]\na\nb\nc:0...3\nd:0...2\nf\n"
        "[SYS_TRANS]\na' | b'\nc' > d' | e'\nf' -> e\n!e | e'\n",
        "parts.structuredslugs");
    const auto d = slot_domains(spec);
    const uint32_t n = 6;
    const std::vector<uint32_t> assign{n + 1, n + 2, n + 3, n + 4, n + 5};
    MoveProduct p(assign, compile_part(spec, Part::SysTrans), d);
    EXPECT_EQ(p.parts(), 3U);  // {a, b}, {c, d}, {f}; the condition !e | e' is not a part
    for (int e = 0; e <= 1; ++e)
        for (int e2 = 0; e2 <= 1; ++e2) {
            std::vector<int32_t> values(2 * n, 0);
            values[0] = e;
            values[n] = e2;
            const auto expected = brute_force(assign, compile_part(spec, Part::SysTrans), d, values);
            EXPECT_EQ(visited(p, assign, values), expected) << e << e2;
            EXPECT_EQ(expected.empty(), e == 1 && e2 == 0);
        }
}

TEST(MoveSearch, DomainsThatEndAtInt32MaxAreEnumeratedWithoutOverflow) {
    const Gr1Spec spec = slugs::parse_structuredslugs(
        "[INPUT]\ne\n[OUTPUT]\nx:2147483646...2147483647\ny:2147483646...2147483647\n"
        "[SYS_TRANS]\nx' + y' > 0\n",
        "wide.structuredslugs");
    const auto d = slot_domains(spec);
    const std::vector<uint32_t> assign{4, 5};
    std::vector<int32_t> values(6, 0);
    values[1] = values[2] = 2147483646;
    MoveEnumerator one(assign, compile_part(spec, Part::SysTrans), d);
    EXPECT_EQ(one.solutions(values.data()).count, 4U);
    MoveProduct free_slots(assign, {}, d);
    EXPECT_EQ(visited(free_slots, assign, values).size(), 4U);
    // Two values each: keys can be listed. A free slot of 2^31 values: no keys.
    EXPECT_TRUE(free_slots.set_key({{4, 0, 1, 2147483646}, {5, 0, 2, 2147483646}}, 1));
    const Gr1Spec wide = slugs::parse_structuredslugs("[INPUT]\ne\n[OUTPUT]\nx:0...2147483646\n", "w.structuredslugs");
    MoveProduct wide_free({3}, {}, slot_domains(wide));
    EXPECT_FALSE(wide_free.set_key({{3, 0, 1, 0}}, 1));
}

// Projections that never repeat: after 2^16 look-ups without hits the cache switches itself
// off (ids become 0), and every answer before and after is still the one solution y' = x'.
TEST(MoveSearch, ACacheThatNeverHitsSwitchesOffAndStaysCorrect) {
    const Gr1Spec spec = slugs::parse_structuredslugs(
        "[INPUT]\nx:0...99999\n[OUTPUT]\ny:0...99999\n[SYS_TRANS]\ny' = x'\n", "distinct.structuredslugs");
    MoveEnumerator one({3}, compile_part(spec, Part::SysTrans), slot_domains(spec));
    std::vector<int32_t> values(4, 0);
    uint32_t cached = 0;
    for (int32_t k = 0; k < 70'000; ++k) {
        values[2] = k;
        const auto s = one.solutions(values.data());
        ASSERT_EQ(s.count, 1U) << k;
        ASSERT_EQ(s[0][0], k);
        cached += s.id != 0 ? 1 : 0;
    }
    EXPECT_GE(cached, 65'000U);  // cached until judged
    EXPECT_LT(cached, 70'000U);  // and not after
    values[2] = 5;
    EXPECT_EQ(one.solutions(values.data()).id, 0U);
    // The same through a product's keys, whose rows' keys are cached by solution id.
    MoveProduct p({3}, compile_part(spec, Part::SysTrans), slot_domains(spec));
    p.set_key({{3, 0, 10, 0}}, 1);
    const uint64_t base = 1;
    for (int32_t k = 0; k < 70'000; ++k) {
        values[2] = k;
        ASSERT_TRUE(p.solve(values.data()));
        std::vector<uint64_t> keys;
        p.for_each_key(&base, [&](const uint64_t* key) { keys.push_back(*key); });
        ASSERT_EQ(keys, std::vector<uint64_t>{1 + 10 * static_cast<uint64_t>(k)}) << k;
    }
}

// On a projection wider than 16 bits, first() keeps first solutions by key while they
// repeat and searches each anew once they do not: either way it gives the list's first.
TEST(MoveSearch, TheFirstSolutionAloneIsTheListsFirstCachedOrNot) {
    const Gr1Spec spec = slugs::parse_structuredslugs(
        "[INPUT]\nx:0...99999\n[OUTPUT]\ny:0...40\nz:0...40\n[SYS_TRANS]\ny' + z' = x'\n", "sum.structuredslugs");
    const auto conjuncts = compile_part(spec, Part::SysTrans);
    const auto d = slot_domains(spec);
    MoveEnumerator lists({4, 5}, conjuncts, d);
    MoveEnumerator distinct({4, 5}, conjuncts, d);
    MoveEnumerator repeated({4, 5}, conjuncts, d);
    std::vector<int32_t> values(6, 0);
    uint32_t with_solution = 0;
    auto expect_first = [&](MoveEnumerator& e, int32_t x) {
        values[3] = x;
        const auto s = lists.solutions(values.data());
        const int32_t* row = e.first(values.data());
        ASSERT_EQ(row == nullptr, s.count == 0) << x;
        if (row == nullptr) return;
        ASSERT_EQ(row[0], s[0][0]) << x;
        ASSERT_EQ(row[1], s[0][1]) << x;
        ASSERT_EQ(row[0] + row[1], x);
        ++with_solution;
    };
    for (int32_t x = 0; x < 70'000; ++x) expect_first(distinct, x);
    for (int round = 0; round < 400; ++round)
        for (int32_t x = 0; x < 200; ++x) expect_first(repeated, x);
    EXPECT_EQ(with_solution, 81U + 400U * 81U);
}

// A projection of at most 16 bits is cached in a hash map first and moved to a table by key
// once that holds a 64th of the keys: the lists and their ids stay what they were, and the
// cache is never switched off however rarely it hits.
TEST(MoveSearch, ASmallProjectionKeepsItsListsAndIdsWhenItsTableIsMade) {
    const Gr1Spec spec = slugs::parse_structuredslugs(
        "[INPUT]\nx:0...9999\n[OUTPUT]\ny:0...9999\n[SYS_TRANS]\ny' = x' | y' = 0\n", "small.structuredslugs");
    MoveEnumerator one({3}, compile_part(spec, Part::SysTrans), slot_domains(spec));
    std::vector<int32_t> values(4, 0);
    std::map<int32_t, uint32_t> id_of;
    for (int round = 0; round < 2; ++round)
        for (int32_t k = 0; k < 9000; k += 3) {
            values[2] = k;
            const auto s = one.solutions(values.data());
            ASSERT_EQ(s.count, k == 0 ? 1U : 2U) << k;
            std::set<int32_t> got;
            for (uint32_t j = 0; j < s.count; ++j) got.insert(s[j][0]);
            ASSERT_EQ(got, (k == 0 ? std::set<int32_t>{0} : std::set<int32_t>{0, k})) << k;
            ASSERT_NE(s.id, 0U) << k;
            const auto [it, first] = id_of.try_emplace(k, s.id);
            ASSERT_EQ(it->second, s.id) << "round " << round << ", x' = " << k;
            ASSERT_EQ(first, round == 0);
        }
}

// A search stops when its poll throws: a long enumeration can be interrupted inside.
TEST(MoveSearch, APollThatThrowsStopsTheSearch) {
    const Gr1Spec spec = slugs::parse_structuredslugs(
        "[INPUT]\ne\n[OUTPUT]\nx:0...1000000\ny:0...10\n[SYS_TRANS]\nx' + y' >= 0\n", "big.structuredslugs");
    MoveEnumerator one({3, 4}, compile_part(spec, Part::SysTrans), slot_domains(spec));
    uint32_t polls = 0;
    one.set_poll([&] {
        if (++polls == 3) throw ResourceLimit("stop");
    });
    std::vector<int32_t> values(6, 0);
    EXPECT_THROW(one.solutions(values.data()), ResourceLimit);
    EXPECT_EQ(polls, 3U);
}

}  // namespace
}  // namespace gr1x
