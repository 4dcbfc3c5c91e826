#include "osr/robot/arm_kinematics.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "osr/core/units.hpp"

namespace osr::robot {
namespace {

const ArmConfig kArm = RobotConfig::default_right_arm();

TEST(ArmKinematicsTest, ZeroJointsStretchTheArmForward) {
  const HandPose p = forward_kinematics(kArm, {0, 0, 0, 0, 0});
  const double reach = 0.10 + 0.40 + 0.35 + 0.12;
  EXPECT_TRUE(p.position.isApprox(kArm.shoulder_in_robot + Eigen::Vector3d(reach, 0, 0), 1e-12));
  EXPECT_TRUE(p.rotation.col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-12));  // approach forward
  EXPECT_TRUE(p.rotation.col(0).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));  // grip axis up
}

TEST(ArmKinematicsTest, PointingDownTheGripYawIsYawMinusRoll) {
  const ArmSolution s = inverse_kinematics(kArm, {{0.6, -0.3, 0.05}, M_PI / 2, 0.4});
  ASSERT_TRUE(s.ok());
  const HandPose p = forward_kinematics(kArm, s.q);
  EXPECT_TRUE(p.rotation.col(2).isApprox(-Eigen::Vector3d::UnitZ(), 1e-9));
  EXPECT_NEAR(grip_yaw(kArm, s.q), s.q[0] - 0.4, 1e-9);
}

// FK(IK(p)) = p over a grid of poses; every unreachable one is reported with a reason.
TEST(ArmKinematicsTest, ForwardOfInverseIsTheTargetOverAGrid) {
  int reached = 0, refused = 0;
  for (double x = -0.2; x <= 1.3; x += 0.1)
    for (double y = -0.9; y <= 0.6; y += 0.1)
      for (double z = -0.1; z <= 1.0; z += 0.1)
        for (double pitch : {0.0, 45 * kDeg, 90 * kDeg})
          for (double roll : {-2.0, 0.0, 1.3}) {
            const HandTarget t{{x, y, z}, pitch, roll};
            const ArmSolution s = inverse_kinematics(kArm, t);
            EXPECT_EQ(s.ok(), reachable(kArm, t));
            if (!s.ok()) {
              EXPECT_NE(s.status, ReachStatus::kOk);
              ++refused;
              continue;
            }
            ++reached;
            EXPECT_TRUE(within_limits(kArm, s.q));
            const HandPose p = forward_kinematics(kArm, s.q);
            EXPECT_LT((p.position - t.position).norm(), 1e-6) << x << " " << y << " " << z;
            EXPECT_NEAR(p.pitch_rad, pitch, 1e-9);
            EXPECT_NEAR(s.q[4], roll, 1e-12);
          }
  EXPECT_GT(reached, 1000);
  EXPECT_GT(refused, 1000);
}

TEST(ArmKinematicsTest, UnreachablePointsAreReportedNotClamped) {
  EXPECT_EQ(inverse_kinematics(kArm, {{2.0, -0.2, 0.6}}).status, ReachStatus::kOutOfReach);
  // On the yaw axis the yaw is undetermined.
  EXPECT_EQ(inverse_kinematics(kArm, {kArm.shoulder_in_robot - Eigen::Vector3d(0, 0, 0.3)}).status,
            ReachStatus::kSingular);
  // Within the links' reach but only past a joint limit: a shoulder yaw of ±0.5 rad cannot
  // turn the arm to a point behind the shoulder.
  ArmConfig tight = kArm;
  tight.joints[0] = {-0.5, 0.5, 1.0};
  EXPECT_EQ(inverse_kinematics(tight, {{-0.1, -0.2, 0.6}}).status, ReachStatus::kJointLimits);
  EXPECT_FALSE(reachable(kArm, {{NAN, 0, 0}}));
}

TEST(ArmKinematicsTest, MoveTimeIsTheSlowestJoint) {
  const ArmJoints a{0, 0, 0, 0, 0};
  ArmJoints b = a;
  b[0] = 60 * kDeg;  // 1 s at 60°/s
  b[4] = 60 * kDeg;  // 0.5 s at 120°/s
  EXPECT_NEAR(move_seconds(kArm, a, b), 1.0, 1e-12);
  EXPECT_FALSE(within_limits(kArm, {0, 0, 0, 0, 4.0}));
}

TEST(ArmKinematicsTest, RollForObjectYawUsesTheHalfTurnSymmetry) {
  // Object yaw 10°, shoulder yaw 0: roll ≡ −10° (mod 180°); nearest 170° from 150°.
  EXPECT_NEAR(*roll_for_object_yaw(kArm, 0.0, 10 * kDeg, 150 * kDeg), 170 * kDeg, 1e-12);
  EXPECT_NEAR(*roll_for_object_yaw(kArm, 0.0, 10 * kDeg, 0.0), -10 * kDeg, 1e-12);
  const ArmSolution s = inverse_kinematics(kArm, {{0.5, -0.2, 0.03}, M_PI / 2, 0.0});
  ASSERT_TRUE(s.ok());
  ArmJoints q = s.q;
  q[4] = *roll_for_object_yaw(kArm, q[0], 0.7, 0.0);
  EXPECT_NEAR(std::remainder(grip_yaw(kArm, q) - 0.7, M_PI), 0.0, 1e-9);
}

}  // namespace
}  // namespace osr::robot
