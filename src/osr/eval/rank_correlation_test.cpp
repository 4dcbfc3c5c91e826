#include "osr/eval/rank_correlation.hpp"

#include <gtest/gtest.h>

#include "osr/core/error.hpp"

namespace osr::eval {
namespace {

TEST(RankCorrelationTest, MonotoneIsOneReversedIsMinusOne) {
  const std::vector<float> a = {1, 2, 3, 4, 5};
  EXPECT_DOUBLE_EQ(rank_correlation(a, {10, 20, 30, 40, 50}), 1.0);
  EXPECT_DOUBLE_EQ(rank_correlation(a, {1, 4, 9, 16, 25}), 1.0);  // ranks, not values
  EXPECT_DOUBLE_EQ(rank_correlation(a, {5, 4, 3, 2, 1}), -1.0);
}

TEST(RankCorrelationTest, TiesGetAverageRanks) {
  // Ranks of b: 0.5, 0.5, 2, 3 — Pearson of (0,1,2,3) with those is 0.9487 (by hand).
  EXPECT_NEAR(rank_correlation({1, 2, 3, 4}, {7, 7, 8, 9}), 0.9486833, 1e-6);
}

TEST(RankCorrelationTest, ConstantOrEmptyIsZeroAndUnequalLengthsAreAnError) {
  EXPECT_EQ(rank_correlation({1, 2, 3}, {4, 4, 4}), 0.0);
  EXPECT_EQ(rank_correlation({}, {}), 0.0);
  EXPECT_THROW(rank_correlation({1, 2}, {1, 2, 3}), ContractViolation);
}

}  // namespace
}  // namespace osr::eval
