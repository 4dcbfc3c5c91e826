#include "osr/robot/pose2d.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace osr::robot {
namespace {

TEST(Pose2dTest, TargetCarriedAcrossAMotion) {
  const Pose2d from{1.0, 2.0, 0.5};
  const Eigen::Vector2d p(2.0, 0.0);
  // Drive 1 m forward: the target comes 1 m closer.
  const Pose2d to = compose(from, {1.0, 0.0, 0.0});
  EXPECT_TRUE(carry_target(from, to, p).isApprox(Eigen::Vector2d(1.0, 0.0), 1e-12));
  // Turn 90° left: the target ahead is now to the right.
  const Pose2d turned = compose(from, {0.0, 0.0, M_PI / 2});
  EXPECT_TRUE(carry_target(from, turned, p).isApprox(Eigen::Vector2d(0.0, -2.0), 1e-12));
  EXPECT_TRUE(to_robot(from, to_outer(from, p)).isApprox(p, 1e-12));
}

TEST(Pose2dTest, WrapAngle) {
  EXPECT_NEAR(wrap_angle(3 * M_PI / 2), -M_PI / 2, 1e-12);
  EXPECT_NEAR(wrap_angle(-M_PI), M_PI, 1e-12);
  EXPECT_NEAR(wrap_angle(7.0), 7.0 - 2 * M_PI, 1e-12);
}

}  // namespace
}  // namespace osr::robot
