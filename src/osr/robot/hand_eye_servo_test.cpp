#include "osr/robot/hand_eye_servo.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "osr/core/units.hpp"
#include "osr/geometry/pinhole_camera.hpp"

namespace osr::robot {
namespace {

TEST(AngleWrappingTest, NearestEquivalentModHalfTurn) {
  const double lo = -M_PI, hi = M_PI;
  EXPECT_NEAR(*nearest_equivalent_angle(0.1, 0.0, M_PI, lo, hi), 0.1, 1e-12);
  EXPECT_NEAR(*nearest_equivalent_angle(0.1 + M_PI, 0.0, M_PI, lo, hi), 0.1, 1e-12);
  EXPECT_NEAR(*nearest_equivalent_angle(0.1 - 3 * M_PI, 0.0, M_PI, lo, hi), 0.1, 1e-12);
  EXPECT_NEAR(*nearest_equivalent_angle(80 * kDeg, -80 * kDeg, M_PI, lo, hi), -100 * kDeg, 1e-12);
  // The nearest equivalent (190°) is beyond the limit: the one inside the range (10°).
  EXPECT_NEAR(*nearest_equivalent_angle(10 * kDeg, 175 * kDeg, M_PI, -M_PI, M_PI), 10 * kDeg,
              1e-12);
  // A narrow range: an equivalent inside it or none.
  EXPECT_NEAR(*nearest_equivalent_angle(170 * kDeg, 0.0, M_PI, -20 * kDeg, 20 * kDeg), -10 * kDeg,
              1e-12);
  EXPECT_FALSE(nearest_equivalent_angle(45 * kDeg, 0.0, M_PI, -20 * kDeg, 20 * kDeg));
  // `current` far outside the range still gets the equivalent nearest the range.
  EXPECT_NEAR(*nearest_equivalent_angle(0.0, 10.0, M_PI, -1.0, 2.0), 0.0, 1e-12);
  EXPECT_FALSE(nearest_equivalent_angle(NAN, 0.0, M_PI, lo, hi));
}

// The servo on a simulated projection: a point on the ground below the hand, projected by the
// hand-eye camera's pinhole model each step; x_t decays as exp(−λ t) and the roll converges.
TEST(HandEyeServoTest, TargetOffsetDecaysExponentiallyAndRollConverges) {
  const ArmConfig arm = RobotConfig::default_right_arm();
  const geometry::PinholeCamera camera(arm.hand_eye.intrinsics);
  const Eigen::Vector3d object(0.55, -0.25, 0.03);
  ArmSolution s = inverse_kinematics(arm, {{0.52, -0.20, 0.25}, M_PI / 2, 0.0});
  ASSERT_TRUE(s.ok());
  const HandEyeServoOptions options;
  const double theta_h = *roll_for_object_yaw(arm, s.q[0], 1.2, s.q[4]);
  auto x_t_of = [&](const ArmJoints& q, double* depth) {
    const Eigen::Isometry3d robot_from_camera =
        forward_kinematics(arm, q).robot_from_hand() * arm.hand_eye.hand_from_camera;
    const Eigen::Vector3d pc = robot_from_camera.inverse() * object;
    *depth = pc.z();
    return camera.project_unbounded(pc).pixel.x() - arm.hand_eye.intrinsics.cx;
  };
  double depth = 0;
  double x_prev = x_t_of(s.q, &depth);
  ASSERT_GT(std::abs(x_prev), 20.0);
  const double expected_ratio = std::exp(-options.gain_per_s * options.step_s);
  bool centred = false;
  int steps = 0;
  for (; steps < 200 && !centred; ++steps) {
    const ServoStep step = hand_eye_servo_step(arm, s.q, {x_prev, depth, theta_h}, options);
    centred = step.centred;
    if (centred) break;
    s = inverse_kinematics(arm, step.target);
    ASSERT_TRUE(s.ok());
    const double x = x_t_of(s.q, &depth);
    if (std::abs(x_prev) > 1.0) {  // the ratio of one step, while the roll still turns
      EXPECT_GT(x / x_prev, 0.0) << "no overshoot";
      EXPECT_LT(x / x_prev, expected_ratio + 0.15);
    }
    x_prev = x;
  }
  EXPECT_TRUE(centred);
  EXPECT_LT(steps, 60);
  EXPECT_LT(std::abs(x_prev), options.tolerance_px);
  EXPECT_NEAR(s.q[4], theta_h, options.roll_tolerance_rad);
}

TEST(HandEyeServoTest, PureTranslationDecaysAtExactlyTheGain) {
  const ArmConfig arm = RobotConfig::default_right_arm();
  const ArmSolution s = inverse_kinematics(arm, {{0.52, -0.20, 0.25}, M_PI / 2, 0.3});
  ASSERT_TRUE(s.ok());
  const HandEyeServoOptions options;
  const ServoStep step = hand_eye_servo_step(arm, s.q, {30.0, 0.3, 0.3}, options);
  const HandPose hand = forward_kinematics(arm, s.q);
  const double moved = (step.target.position - hand.position).norm();
  EXPECT_NEAR(moved,
              (1 - std::exp(-options.gain_per_s * options.step_s)) * 30.0 * 0.3 /
                  arm.hand_eye.intrinsics.fx(),
              1e-12);
  EXPECT_NEAR(step.target.roll_rad, 0.3, 1e-12);
  EXPECT_FALSE(step.centred);
}

}  // namespace
}  // namespace osr::robot
