#include "osr/core/urg_parameters.hpp"

#include <gtest/gtest.h>

#include "osr/core/units.hpp"

namespace osr {
namespace {

TEST(UrgParametersTest, StepAnglesMatchTheUrg04lx) {
  const UrgParameters urg;
  EXPECT_DOUBLE_EQ(urg.step_angle(384), 0.0);
  EXPECT_NEAR(urg.step_angle(44) / kDeg, -119.53125, 1e-9);
  EXPECT_NEAR(urg.step_angle(725) / kDeg, 119.8828125, 1e-9);
  EXPECT_NEAR(urg.step_angle(385) / kDeg, 0.3515625, 1e-12);
  EXPECT_DOUBLE_EQ(urg.scan_period_s(), 0.1);
  EXPECT_EQ(urg.forward_half_width(170.0), 242);
  EXPECT_EQ(urg.validate(), "");
}

TEST(UrgParametersTest, PointsLieInTheScanPlaneCounterClockwise) {
  const UrgParameters urg;
  const Eigen::Vector3d left = urg.point(384 + 256, 2.0);  // +90°: along +y
  EXPECT_NEAR(left.x(), 0.0, 1e-12);
  EXPECT_NEAR(left.y(), 2.0, 1e-12);
  EXPECT_EQ(left.z(), 0.0);
}

}  // namespace
}  // namespace osr
