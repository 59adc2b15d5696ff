// The solver's storage, tested directly: PodVector (growth in place across the mapped
// size), PackedTable and StateTable (dense ids in insertion order, the array and the hash
// table agreeing), StateCodec (round trips, dropped variables, word boundaries) and
// ResourceBudget (what each limit says).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <set>
#include <vector>

#include "solver/packed_table.h"
#include "solver/pod_vector.h"
#include "solver/resource_budget.h"
#include "solver/state_codec.h"
#include "solver/state_table.h"
#include "solver/strategy.h"

namespace gr1x {
namespace {

TEST(PodVector, GrowsPastTheMappedSizeKeepingEveryValue) {
    PodVector<uint32_t> v;
    std::vector<uint32_t> reference;
    std::mt19937 rng(7);
    for (uint32_t i = 0; i < 3'000'000; ++i) {  // 12 MB: malloc'd, then mapped, then remapped
        const auto x = static_cast<uint32_t>(rng());
        v.push_back(x);
        reference.push_back(x);
    }
    ASSERT_EQ(v.size(), reference.size());
    EXPECT_TRUE(std::equal(v.begin(), v.end(), reference.begin()));
    EXPECT_GE(v.capacity(), v.size());
    // Only the written pages count, and the rest of the last huge page they reach.
    EXPECT_GE(v.bytes(), v.size() * 4);
    EXPECT_LE(v.bytes(), v.size() * 4 + 4096 + (size_t{2} << 20));
    EXPECT_LE(v.bytes(), (v.capacity() * 4 + 4095) / 4096 * 4096);
    const PodVector<uint32_t> copy = v;
    EXPECT_TRUE(copy == v);
    v.shrink_to_fit();
    EXPECT_EQ(v.capacity() * 4 / 4096, (v.size() * 4 + 4095) / 4096);
    EXPECT_TRUE(copy == v);
}

TEST(PodVector, AppendsRangesAndCopiesAndShrinksBelowTheMappedSize) {
    PodVector<int32_t> v{1, 2, 3};
    const std::vector<int32_t> more{4, 5};
    v.insert(v.end(), more.begin(), more.end());
    v.insert(v.end(), 3, 9);
    EXPECT_EQ(std::vector<int32_t>(v.begin(), v.end()), (std::vector<int32_t>{1, 2, 3, 4, 5, 9, 9, 9}));
    v.resize(600'000, 7);  // mapped
    v.resize(10);
    v.shrink_to_fit();  // back to malloc
    EXPECT_EQ(v.size(), 10U);
    EXPECT_EQ(v[9], 7);
    EXPECT_EQ(v[4], 5);
    PodVector<int32_t> w(std::move(v));
    EXPECT_EQ(w.size(), 10U);
    EXPECT_TRUE(v.empty());  // NOLINT: moved-from is empty by contract
    w.assign(4, -1);
    EXPECT_EQ(std::vector<int32_t>(w.begin(), w.end()), (std::vector<int32_t>{-1, -1, -1, -1}));
    w.clear();
    EXPECT_TRUE(w.empty());
}

TEST(PackedTable, GivesDenseIdsInInsertionOrderThroughGrowth) {
    PackedTable t(2);
    std::vector<std::pair<uint64_t, uint64_t>> keys;
    for (uint64_t i = 0; i < 5000; ++i) keys.push_back({i * 7919 % 10007, i >> 3});
    for (uint32_t i = 0; i < keys.size(); ++i) {
        const uint64_t k[2] = {keys[i].first, keys[i].second};
        const auto [id, inserted] = t.insert(k);
        EXPECT_TRUE(inserted);
        EXPECT_EQ(id, i);
    }
    for (uint32_t i = 0; i < keys.size(); ++i) {
        const uint64_t k[2] = {keys[i].first, keys[i].second};
        EXPECT_EQ(t.insert(k), std::make_pair(i, false));
        EXPECT_EQ(t.find(k), i);
        EXPECT_EQ(t.key(i)[0], k[0]);
        EXPECT_EQ(t.key(i)[1], k[1]);
    }
    const uint64_t absent[2] = {20000, 0};
    EXPECT_EQ(t.find(absent), PackedTable::kEmpty);
    EXPECT_GE(t.bytes_after(100000), t.bytes());
}

std::vector<Variable> mixed_variables() {
    std::vector<Variable> vs;
    vs.push_back(Variable::boolean("a", Player::Env));
    vs.push_back(Variable::integer("n", Player::Env, -5, 9));
    vs.push_back(Variable::integer("one", Player::Sys, 4, 4));  // no bits
    vs.push_back(Variable::integer("wide", Player::Sys, -2147483647, 2147483647));
    vs.push_back(Variable::integer("top", Player::Sys, 2147483600, 2147483647));
    vs.push_back(Variable::boolean("b", Player::Sys));
    vs.push_back(Variable::integer("wide2", Player::Sys, 0, 2147483647));
    return vs;
}

Valuation random_valuation(const std::vector<Variable>& vs, std::mt19937& rng) {
    Valuation v;
    for (const auto& var : vs) {
        const auto span = static_cast<uint64_t>(int64_t{var.hi} - var.lo) + 1;
        v.push_back(static_cast<int32_t>(var.lo + static_cast<int64_t>(rng() % span)));
    }
    return v;
}

TEST(StateCodec, RoundTripsEveryDomainWithinWords) {
    const auto vs = mixed_variables();
    const StateCodec c(vs);
    EXPECT_EQ(c.width(2), 0U);
    EXPECT_EQ(c.width(3), 32U);
    // 1 + 4 + 32 + 6 + 1 = 44 bits; 'wide2' (31 bits) would cross the word: it starts the second.
    EXPECT_EQ(c.total_bits(), 64U + 31U);
    EXPECT_EQ(c.words(), 2U);
    std::mt19937 rng(3);
    std::set<std::vector<uint64_t>> codes;
    std::set<Valuation> values;
    for (int k = 0; k < 2000; ++k) {
        const Valuation v = random_valuation(vs, rng);
        std::vector<uint64_t> code(c.words());
        c.pack(v.data(), code.data());
        Valuation back(vs.size());
        c.unpack(code.data(), back.data());
        EXPECT_EQ(back, v);
        codes.insert(code);
        values.insert(v);
    }
    EXPECT_EQ(codes.size(), values.size());  // injective
}

TEST(StateCodec, ADroppedVariableTakesNoBitsAndUnpacksToItsLowestValue) {
    const auto vs = mixed_variables();
    const StateCodec c(vs, {false, true, false, false, false, false, false});
    EXPECT_EQ(c.width(1), 0U);
    EXPECT_EQ(c.hi(1), -5);
    Valuation v{1, 7, 4, -3, 2147483647, 1, 12};
    std::vector<uint64_t> code(c.words());
    c.pack(v.data(), code.data());
    Valuation back(vs.size());
    c.unpack(code.data(), back.data());
    v[1] = -5;
    EXPECT_EQ(back, v);
}

// The array and the hash table give the same ids to the same tuples.
TEST(StateTable, DenseAndHashedAgree) {
    std::vector<Variable> vs{Variable::integer("x", Player::Env, -3, 5), Variable::boolean("p", Player::Sys),
                             Variable::integer("y", Player::Sys, 10, 12)};
    const StateCodec c(vs);
    StateTable dense(c, 1000);
    StateTable hashed(c, 0);
    ASSERT_TRUE(dense.dense());
    ASSERT_FALSE(hashed.dense());
    EXPECT_EQ(dense.numbered(), (std::vector<uint32_t>{0, 1, 2}));
    std::mt19937 rng(11);
    for (int k = 0; k < 500; ++k) {
        const Valuation v = random_valuation(vs, rng);
        const auto a = dense.insert(v.data());
        const auto b = hashed.insert(v.data());
        EXPECT_EQ(a, b);
        const uint64_t number = dense.number(v.data(), {0}) + dense.number(v.data(), {1, 2});
        EXPECT_EQ(number, dense.number(v.data(), dense.numbered()));
        EXPECT_LT(number, 9U * 2 * 3);
        EXPECT_EQ(dense.insert_numbered(number, v.data()), std::make_pair(a.first, false));
    }
    EXPECT_EQ(dense.size(), hashed.size());
    EXPECT_LE(dense.size(), 54U);
    EXPECT_TRUE(dense.keys() == hashed.keys());
    // Every mixed-radix number of the domain is distinct.
    StateTable all(c, 1000);
    for (int x = -3; x <= 5; ++x)
        for (int p = 0; p <= 1; ++p)
            for (int y = 10; y <= 12; ++y) {
                const Valuation v{x, p, y};
                EXPECT_TRUE(all.insert(v.data()).second);
            }
    EXPECT_EQ(all.size(), 54U);
}

TEST(StateTable, ALargeProductIsHashed) {
    std::vector<Variable> vs{Variable::integer("x", Player::Env, 0, 1'000'000),
                             Variable::integer("y", Player::Sys, 0, 1'000'000)};
    EXPECT_FALSE(StateTable(StateCodec(vs), uint64_t{1} << 27).dense());
    EXPECT_TRUE(StateTable(StateCodec(vs, {false, true}), uint64_t{1} << 27).dense());
}

TEST(ResourceBudget, EachLimitSaysWhereAndHowFar) {
    ResourceLimits limits;
    limits.max_states = 10;
    limits.max_memory_bytes = 1000;
    ResourceBudget b(limits);
    b.hold(600);
    EXPECT_EQ(b.room(300), 100U);
    EXPECT_NO_THROW(b.check(400, [] { return std::string("here"); }));
    try {
        b.check(401, [] { return std::string("in the test, after 3 steps"); });
        FAIL() << "no limit";
    } catch (const ResourceLimit& e) {
        EXPECT_EQ(std::string(e.what()),
                  "beyond --max-memory 1000 bytes (1001 bytes needed) in the test, after 3 steps");
    }
    b.release(600);
    EXPECT_NO_THROW(b.need(500, 500, [] { return std::string(); }));
    EXPECT_THROW(b.check_states(11, [] { return std::string("x"); }), ResourceLimit);
    EXPECT_NO_THROW(b.check_states(10, [] { return std::string("x"); }));
    limits.deadline = Deadline::after(-1);
    limits.deadline->seconds = 2.5;
    try {
        ResourceBudget(limits).check(0, [] { return std::string("in the arena"); });
        FAIL() << "no timeout";
    } catch (const ResourceLimit& e) {
        EXPECT_EQ(std::string(e.what()), "--timeout 2.5 s reached in the arena");
    }
    EXPECT_EQ(byte_size(1536), "1.50 KiB");
    EXPECT_EQ(byte_size(uint64_t{8} << 30), "8 GiB");
    EXPECT_EQ(byte_size((uint64_t{64} << 20) + (uint64_t{200} << 10)), "64.2 MiB");  // not "64", as the limit
    EXPECT_EQ(byte_size(uint64_t{100} << 20), "100 MiB");
}

}  // namespace
}  // namespace gr1x
