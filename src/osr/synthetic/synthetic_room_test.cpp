#include "osr/synthetic/synthetic_room.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "osr/core/error.hpp"

namespace osr::synthetic {
namespace {

constexpr double kHalfPi = std::numbers::pi / 2;

TEST(SyntheticRoomTest, DefaultRoomDistancesWorkedByHand) {
  const SyntheticRoom room;
  double cos_in = 0;
  EXPECT_NEAR(room.true_range(0.0, &cos_in), 5.5, 1e-12);  // front wall x = 5.5
  EXPECT_NEAR(cos_in, 1.0, 1e-12);
  EXPECT_NEAR(room.true_range(kHalfPi), 2.5, 1e-12);   // left wall y = 2.5
  EXPECT_NEAR(room.true_range(-kHalfPi), 2.5, 1e-12);  // right wall
  // Straight at the cylinder at (2.0, 0.3), r = 0.15: |c| − r.
  EXPECT_NEAR(room.true_range(std::atan2(0.3, 2.0)), std::hypot(2.0, 0.3) - 0.15, 1e-12);
  // The near face x = 1.2 of the box [1.2, 1.8] × [−1.4, −0.8], at y = −1.1.
  EXPECT_NEAR(room.true_range(std::atan2(-1.1, 1.2)), std::hypot(1.2, 1.1), 1e-12);
}

TEST(SyntheticRoomTest, ScansAreNoisyDeterministicAndCarryErrorCodes) {
  SyntheticRoom room;
  const UrgParameters urg;
  std::vector<std::uint16_t> a, b, c;
  room.measure(urg, 5, 0.5, a);
  room.measure(urg, 5, 0.5, b);
  room.measure(urg, 6, 0.6, c);
  ASSERT_EQ(a.size(), static_cast<std::size_t>(urg_emulator::kLastStep + 1));
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  EXPECT_EQ(a[0], 19);  // behind the housing
  EXPECT_EQ(a[768], 19);
  int codes = 0, compared = 0;
  double sum_sq = 0;
  for (int s = urg.first_step; s <= urg.last_step; ++s) {
    const int v = a[static_cast<std::size_t>(s)];
    if (v < urg.min_range_mm) {
      ++codes;
      continue;
    }
    const double r = room.true_range(urg.step_angle(s));
    if (r < 1.0) continue;
    sum_sq += std::pow((v * 1e-3 - r) / r, 2);
    ++compared;
  }
  EXPECT_GT(codes, 2);  // dropouts, grazing walls
  EXPECT_LT(codes, 100);
  ASSERT_GT(compared, 400);
  // The relative noise is about 1 % (σ of the default options); 0.5–2 % allows the sample.
  const double rel_sigma = std::sqrt(sum_sq / compared);
  EXPECT_GT(rel_sigma, 0.005);
  EXPECT_LT(rel_sigma, 0.02);
}

TEST(SyntheticRoomTest, OtherSeedsGiveOtherRoomsAndBadOptionsAreRefused) {
  const SyntheticRoom one, two(SyntheticRoomOptions{2});
  EXPECT_NE(one.true_range(0.3), two.true_range(0.3));
  SyntheticRoomOptions bad;
  bad.dropout_rate = 2;
  EXPECT_THROW(SyntheticRoom{bad}, osr::InvalidOptions);
}

}  // namespace
}  // namespace osr::synthetic
