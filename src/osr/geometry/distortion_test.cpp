#include "osr/geometry/distortion.hpp"

#include <gtest/gtest.h>

#include <random>

namespace osr::geometry {
namespace {

// A strong but realistic wide-angle lens (values of a typical 640×480 calibration).
RadialTangential wide_lens() { return {-0.28, 0.09, 0.0012, -0.0007, -0.012}; }

TEST(DistortionTest, DistortThenUndistortIsIdentity) {
  const RadialTangential lens = wide_lens();
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> d(-0.6, 0.6);  // ±31° off-axis: the whole image
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector2d ideal(d(rng), d(rng));
    const auto back = lens.undistort(lens.distort(ideal));
    ASSERT_TRUE(back) << ideal.transpose();
    EXPECT_LT((*back - ideal).norm(), 1e-10);
  }
}

TEST(DistortionTest, UndistortThenDistortIsIdentity) {
  const RadialTangential lens = wide_lens();
  for (double x = -0.5; x <= 0.5; x += 0.05) {
    for (double y = -0.4; y <= 0.4; y += 0.05) {
      const Eigen::Vector2d distorted(x, y);
      const auto ideal = lens.undistort(distorted);
      ASSERT_TRUE(ideal);
      EXPECT_LT((lens.distort(*ideal) - distorted).norm(), 1e-10);
    }
  }
}

TEST(DistortionTest, MatchesOpenCvFormulaAtAKnownPoint) {
  // Worked by hand from the plumb_bob equations: x = 0.2, y = 0.1, r² = 0.05.
  const RadialTangential lens{0.1, 0.01, 0.001, 0.002, 0.0};
  const Eigen::Vector2d d = lens.distort({0.2, 0.1});
  const double radial = 1.0 + 0.1 * 0.05 + 0.01 * 0.0025;  // 1.005025
  EXPECT_NEAR(d.x(), 0.2 * radial + 2 * 0.001 * 0.02 + 0.002 * (0.05 + 0.08), 1e-15);
  EXPECT_NEAR(d.y(), 0.1 * radial + 0.001 * (0.05 + 0.02) + 2 * 0.002 * 0.02, 1e-15);
}

TEST(DistortionTest, FoldRadiusIsFoundForBarrelLensAndInfiniteForNone) {
  EXPECT_TRUE(std::isinf(RadialTangential{}.max_monotonic_radius()));
  const RadialTangential barrel{-0.3, 0.0, 0.0, 0.0, 0.0};
  // 1 − 0.9 r² = 0 at r = 1.054.
  EXPECT_NEAR(barrel.max_monotonic_radius(), 1.0541, 2e-3);
}

}  // namespace
}  // namespace osr::geometry
