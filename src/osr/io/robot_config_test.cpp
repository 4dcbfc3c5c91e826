#include "osr/io/robot_config.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "osr/io/config_error.hpp"
#include "osr/io/config_test_util.hpp"

namespace osr::io {
namespace {

const std::string kShipped = std::string(OSR_SOURCE_DIR) + "/config/osr02.yaml";

// The message parse_robot_config gives for the default text with its first `from` replaced.
std::string error_after(const std::string& from, const std::string& to) {
  return testing::error_after_edit(default_robot_config_yaml(), from, to, [](const std::string& t) {
    parse_robot_config(t, "osr02.yaml");
  });
}

TEST(RobotConfigFileTest, ShippedFileIsTheInCodeDefault) {
  const robot::RobotConfig file = load_robot_config(kShipped);
  const robot::RobotConfig code;
  for (const auto* pair : {&file.right_arm, &file.left_arm}) {
    const robot::ArmConfig& want = pair == &file.right_arm ? code.right_arm : code.left_arm;
    EXPECT_TRUE(pair->shoulder_in_robot.isApprox(want.shoulder_in_robot));
    for (std::size_t j = 0; j < 5; ++j) {
      EXPECT_NEAR(pair->joints[j].min_rad, want.joints[j].min_rad, 1e-12);
      EXPECT_NEAR(pair->joints[j].max_rad, want.joints[j].max_rad, 1e-12);
      EXPECT_NEAR(pair->joints[j].max_speed_rad_s, want.joints[j].max_speed_rad_s, 1e-12);
    }
    for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(pair->link_lengths[i], want.link_lengths[i]);
    EXPECT_NEAR(pair->hand_eye.intrinsics.fx(), want.hand_eye.intrinsics.fx(), 1e-9);
    EXPECT_EQ(pair->hand_eye.intrinsics.width, want.hand_eye.intrinsics.width);
    EXPECT_TRUE(pair->hand_eye.hand_from_camera.isApprox(want.hand_eye.hand_from_camera));
    EXPECT_EQ(pair->hand_max_opening_m, want.hand_max_opening_m);
  }
  EXPECT_EQ(file.base.max_speed_m_s, code.base.max_speed_m_s);
  EXPECT_EQ(file.base.footprint_radius_m, code.base.footprint_radius_m);
  EXPECT_TRUE(file.grasp_position.isApprox(code.grasp_position));
  EXPECT_TRUE(file.steel_can_bin_in_robot.isApprox(code.steel_can_bin_in_robot));
  EXPECT_TRUE(file.other_bin_in_robot.isApprox(code.other_bin_in_robot));
  EXPECT_EQ(file.safety_distance_m, code.safety_distance_m);
  EXPECT_NEAR(file.safety_scanner.fov_rad, code.safety_scanner.fov_rad, 1e-12);
  EXPECT_EQ(file.safety_scanner.beams, code.safety_scanner.beams);
  ASSERT_TRUE(file.safety_scanner.rear_position_in_robot &&
              code.safety_scanner.rear_position_in_robot);
  EXPECT_TRUE(file.safety_scanner.rear_position_in_robot->isApprox(
      *code.safety_scanner.rear_position_in_robot));
  EXPECT_EQ(file.safety_stop_response_s, code.safety_stop_response_s);
  EXPECT_EQ(file.grip_force_threshold_n, code.grip_force_threshold_n);
  EXPECT_EQ(file.body.height_m, 1.20);
}

TEST(RobotConfigFileTest, EmbeddedDefaultIsTheShippedFile) {
  std::ifstream in(kShipped);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, default_robot_config_yaml());
  EXPECT_EQ(default_robot_config().validate(), "");
}

TEST(RobotConfigFileTest, BadKeysAreNamed) {
  EXPECT_EQ(error_after("max_speed_m_s: 0.8", "max_sped_m_s: 0.8"),
            "osr02.yaml: key 'base.max_sped_m_s': unknown key (expected one of: "
            "wheel_separation_m, wheel_radius_m, max_speed_m_s, max_turn_rad_s, max_accel_m_s2, "
            "max_turn_accel_rad_s2, footprint_radius_m)");
  EXPECT_EQ(error_after("grip_force_threshold_n: 2.0", ""),
            "osr02.yaml: key 'grip_force_threshold_n': missing (expected a number)");
  EXPECT_EQ(
      error_after("      elbow:          {min_deg: -150", "      elbow:          {min_deg: 160"),
      "osr02.yaml: key 'arms.right.joints.elbow.max_deg': expected > min_deg");
  EXPECT_EQ(error_after("max_speed_m_s: 0.8", "max_speed_m_s: 1.5"),
            "osr02.yaml: base: max_speed_m_s must be <= 1.0 (walking speed)");
  EXPECT_EQ(error_after("grasp_position: [0.45, -0.20]", "grasp_position: [0.45]"),
            "osr02.yaml: key 'grasp_position': expected 2 numbers, got 1");
  EXPECT_EQ(error_after("rotation: [0, -1, 0,", "rotation: [0, -2, 0,"),
            "osr02.yaml: key 'arms.right.hand_eye_camera.rotation': expected a rotation matrix "
            "(orthonormal, det +1), row-major");
  EXPECT_EQ(error_after("scanner_beams: 541", "scanner_beams: 1"),
            "osr02.yaml: key 'safety.scanner_beams': expected an integer in 2 … 100000, got 1");
  EXPECT_EQ(error_after("steel_cans: [-0.05, -0.30, 0.45]", "steel_cans: [-0.05, -1.30, 0.45]"),
            "osr02.yaml: steel_cans bin: the right arm cannot reach it pointing down "
            "(out_of_reach)");
  EXPECT_THROW(load_robot_config("/nonexistent/osr02.yaml"), InputError);
}

}  // namespace
}  // namespace osr::io
