// Bitset against a std::vector<bool> model: set_range on every range of small sizes
// around word boundaries, and the set operations on random contents.
#include "solver/bitset.h"

#include <gtest/gtest.h>

#include <random>
#include <vector>

namespace gr1x {
namespace {

std::vector<bool> members(const Bitset& b) {
    std::vector<bool> out(b.size(), false);
    b.for_each([&](uint32_t i) { out[i] = true; });
    return out;
}

TEST(Bitset, SetRangeEqualsSettingEachBit) {
    for (const uint32_t size : {1U, 63U, 64U, 65U, 130U, 200U}) {
        for (uint32_t begin = 0; begin <= size; ++begin) {
            for (uint32_t end = begin; end <= size; ++end) {
                Bitset b(size);
                b.set_range(begin, end);
                std::vector<bool> want(size, false);
                for (uint32_t i = begin; i < end; ++i) want[i] = true;
                ASSERT_EQ(members(b), want) << "size " << size << " [" << begin << ", " << end << ")";
                ASSERT_EQ(b.count(), end - begin);
            }
        }
    }
}

TEST(Bitset, SetRangeKeepsOtherMembers) {
    Bitset b(150);
    b.set(3);
    b.set(149);
    b.set_range(60, 70);
    EXPECT_TRUE(b.test(3));
    EXPECT_TRUE(b.test(149));
    EXPECT_EQ(b.count(), 12U);
    EXPECT_FALSE(b.test(59));
    EXPECT_FALSE(b.test(70));
}

TEST(Bitset, OperationsAgreeWithModel) {
    std::mt19937 rng(7);
    for (int round = 0; round < 200; ++round) {
        const auto size = static_cast<uint32_t>(1 + rng() % 300);
        Bitset a(size);
        Bitset b(size);
        std::vector<bool> ma(size, false);
        std::vector<bool> mb(size, false);
        for (uint32_t i = 0; i < size; ++i) {
            if (rng() % 3 == 0) {
                a.set(i);
                ma[i] = true;
            }
            if (rng() % 2 == 0) {
                b.set(i);
                mb[i] = true;
            }
        }
        Bitset both = a;
        both &= b;
        Bitset either = a;
        either |= b;
        bool subset = true;
        for (uint32_t i = 0; i < size; ++i) {
            ASSERT_EQ(both.test(i), ma[i] && mb[i]);
            ASSERT_EQ(either.test(i), ma[i] || mb[i]);
            subset = subset && (!ma[i] || mb[i]);
        }
        EXPECT_EQ(a.subset_of(b), subset);
        EXPECT_EQ(both.subset_of(a), true);
        EXPECT_EQ(Bitset(size, true).count(), size);
    }
}

}  // namespace
}  // namespace gr1x
