#include "osr/robot/robot_config.hpp"

#include <gtest/gtest.h>

#include "osr/robot/arm_kinematics.hpp"

namespace osr::robot {
namespace {

TEST(RobotConfigTest, DefaultIsValidAndPlausible) {
  const RobotConfig config;
  EXPECT_EQ(config.validate(), "");
  EXPECT_LE(config.base.max_speed_m_s, 1.0);
  EXPECT_NEAR(config.body.height_m, 1.2, 0.2);
  EXPECT_NEAR(config.left_arm.shoulder_in_robot.y(), -config.right_arm.shoulder_in_robot.y(), 0);
  // The bins on the deck are reachable by both arms; the right hand reaches its grasp zone.
  for (Side side : {Side::kLeft, Side::kRight})
    for (Bin bin : {Bin::kSteelCans, Bin::kOther})
      EXPECT_TRUE(reachable(config.arm(side), HandTarget{config.bin_position(bin)}));
}

TEST(RobotConfigTest, HandEyeCameraLooksAlongTheApproachAxis) {
  const HandEyeCameraConfig cam;
  const Eigen::Matrix3d r = cam.hand_from_camera.linear();
  EXPECT_TRUE(r.col(2).isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE(r.col(0).isApprox(Eigen::Vector3d::UnitY()));  // image x across the claws
  EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
}

}  // namespace
}  // namespace osr::robot
