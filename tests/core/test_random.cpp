// core/random.hpp: the published SplitMix64 sequence, Xoshiro256** repeatable from its seed, its
// uniform and normal draws in range with the right moments, SplitMix64's bounded draws.
#include <gtest/gtest.h>

#include <set>

#include "core/random.hpp"

namespace inbetween {
namespace {

TEST(Random, KnownValuesAndRanges) {
  uint64_t state = 0;
  EXPECT_EQ(splitmix64(state), 0xE220A8397B1DCDAFull);  // the published SplitMix64 sequence
  Xoshiro256ss a(42), b(42);
  double sum = 0, sum_sq_normal = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) {
    const double u = a.uniform01();
    EXPECT_EQ(u, b.uniform01());
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
    sum += u;
    const double z = a.normal();
    b.normal();
    sum_sq_normal += z * z;
  }
  EXPECT_NEAR(sum / n, 0.5, 0.01);
  EXPECT_NEAR(sum_sq_normal / n, 1.0, 0.02);
}

TEST(Random, SplitMix64BelowStaysInRangeAndCoversIt) {
  SplitMix64 a(7), b(7);
  std::set<std::uint64_t> seen;
  for (int i = 0; i < 1000; ++i) {
    const std::uint64_t x = a.below(10);
    EXPECT_EQ(x, b.below(10));
    ASSERT_LT(x, 10u);
    seen.insert(x);
  }
  EXPECT_EQ(seen.size(), 10u);
  SplitMix64 c(0);
  EXPECT_EQ(c.next(), 0xE220A8397B1DCDAFull);  // the same first word as splitmix64(0)
}

}  // namespace
}  // namespace inbetween
