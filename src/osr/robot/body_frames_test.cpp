// The arm frames published on tf: each hand where forward kinematics puts it, the hand-eye
// camera on its mount, so the camera looks down on what the hand will grip.

#include "osr/robot/body_frames.hpp"

#include <gtest/gtest.h>

#include "osr/robot/arm_kinematics.hpp"

namespace osr::robot {
namespace {

TEST(BodyFramesTest, HandsFollowTheJointsAndTheHandEyeCameraLooksAlongTheApproach) {
  const RobotConfig config;
  // The right hand pointing straight down over a point in front of the robot.
  HandTarget target;
  target.position = {0.55, -0.25, 0.25};
  const ArmSolution right = inverse_kinematics(config.right_arm, target);
  ASSERT_TRUE(right.ok());
  const ArmJoints left{};
  const auto frames = body_frames(config, right.q, left);
  ASSERT_EQ(frames.size(), 4u);
  EXPECT_EQ(frames[0].parent, "robot");
  EXPECT_EQ(frames[0].child, "right_hand");
  EXPECT_EQ(frames[1].parent, "right_hand");
  EXPECT_EQ(frames[1].child, "right_hand_eye");
  EXPECT_EQ(frames[2].child, "left_hand");
  EXPECT_EQ(frames[3].child, "left_hand_eye");
  EXPECT_LT((frames[0].parent_from_child.translation() - target.position).norm(), 1e-9);
  // Pointing down: the hand's approach axis (z) is Σr's −z, and so is the camera's view.
  const Eigen::Isometry3d robot_from_camera =
      frames[0].parent_from_child * frames[1].parent_from_child;
  EXPECT_LT((frames[0].parent_from_child.linear().col(2) - Eigen::Vector3d(0, 0, -1)).norm(), 1e-9);
  EXPECT_GT(-robot_from_camera.linear().col(2).z(), 0.99);
  // The camera sits above the grasp point (behind the claw tips).
  EXPECT_GT(robot_from_camera.translation().z(), target.position.z());
  // The left arm at zero joints: where forward kinematics says, on the left side.
  EXPECT_TRUE(frames[2].parent_from_child.isApprox(
      forward_kinematics(config.left_arm, left).robot_from_hand(), 1e-12));
  EXPECT_GT(frames[2].parent_from_child.translation().y(), 0.0);
}

}  // namespace
}  // namespace osr::robot
