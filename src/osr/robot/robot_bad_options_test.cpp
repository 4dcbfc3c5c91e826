// The robot module's validated structs: every bad value is named by validate(), and the entry
// points throw osr::InvalidOptions (docs/errors.md).

#include <gtest/gtest.h>

#include <cmath>

#include "osr/core/error.hpp"
#include "osr/core/error_test_util.hpp"
#include "osr/robot/approach_controller.hpp"
#include "osr/robot/hand_eye_servo.hpp"

namespace osr::robot {
namespace {

TEST(RobotBadOptionsTest, ConfigNamesWhatIsWrong) {
  RobotConfig c;
  c.base.max_speed_m_s = 1.5;
  EXPECT_EQ(c.validate(), "base: max_speed_m_s must be <= 1.0 (walking speed)");
  c = {};
  c.right_arm.joints[2].min_rad = 3.0;
  EXPECT_EQ(c.validate(), "right_arm: joint 2: expected min < max");
  c = {};
  c.left_arm.joints[4] = {-1.0, 1.0, 1.0};
  EXPECT_NE(c.validate().find("left_arm: the wrist roll must span"), std::string::npos);
  c = {};
  c.grasp_position = {3.0, -0.2};
  EXPECT_EQ(c.validate(),
            "grasp_position: the right arm cannot reach it pointing down (out_of_reach)");
  c = {};
  c.other_bin_in_robot = {-0.05, 1.2, 0.45};
  EXPECT_NE(c.validate().find("other bin: the right arm cannot reach it"), std::string::npos);
  c = {};
  c.safety_distance_m = 0.1;
  EXPECT_EQ(c.validate(), "safety_distance_m must be >= base.footprint_radius_m");
  c = {};
  c.grip_force_threshold_n = NAN;
  EXPECT_EQ(c.validate(), "grip_force_threshold_n must be > 0");
  c = {};
  c.right_arm.hand_eye.intrinsics.width = 0;
  EXPECT_NE(c.validate().find("right_arm: hand_eye:"), std::string::npos);
  c = {};
  c.right_arm.hand_eye.hand_from_camera.linear() *= 2.0;
  EXPECT_EQ(c.validate(), "right_arm: hand_eye: hand_from_camera must be a rigid transform");
  c = {};
  c.safety_scanner.beams = 1;
  EXPECT_EQ(c.validate(), "safety_scanner: beams must be in 2 … 100000");
}

TEST(RobotBadOptionsTest, EntryPointsThrowInvalidOptions) {
  RobotConfig bad;
  bad.base.wheel_radius_m = -1;
  EXPECT_EQ(invalid_options_message([&] { ApproachController c(bad); }),
            "ApproachController: config: base: every value must be > 0");
  ApproachOptions a;
  a.tolerance_m = 0;
  EXPECT_EQ(invalid_options_message([&] { ApproachController c(RobotConfig{}, a); }),
            "ApproachController: every gain and tolerance must be > 0");
  HandEyeServoOptions s;
  s.gain_per_s = NAN;
  const ArmConfig arm;
  EXPECT_EQ(invalid_options_message([&] { hand_eye_servo_step(arm, {}, {}, s); }),
            "hand_eye_servo_step: every gain, tolerance and step_s must be > 0");
  EXPECT_THROW(hand_eye_servo_step(arm, {}, {1.0, -1.0, 0.0}), ContractViolation);
}

}  // namespace
}  // namespace osr::robot
