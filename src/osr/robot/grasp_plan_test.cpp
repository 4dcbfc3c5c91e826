#include "osr/robot/grasp_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "osr/core/error.hpp"
#include "osr/core/units.hpp"

namespace osr::robot {
namespace {

TEST(GraspPlanTest, HoverAboveAndGraspAtTheAxisWithTheGripAlongTheObject) {
  const RobotConfig config;
  const ArmConfig& arm = config.right_arm;
  const Eigen::Vector3d centre(config.grasp_position.x(), config.grasp_position.y(), 0.035);
  for (double yaw : {-80 * kDeg, 0.0, 35 * kDeg, 170 * kDeg}) {
    const GraspPlan plan = plan_grasp(arm, centre, yaw, 0.07, 0.0);
    ASSERT_TRUE(plan.ok()) << to_string(plan.status);
    const HandPose hover = forward_kinematics(arm, plan.hover);
    const HandPose grasp = forward_kinematics(arm, plan.grasp);
    EXPECT_LT((hover.position - centre - Eigen::Vector3d(0, 0, 0.25)).norm(), 1e-9);
    EXPECT_LT((grasp.position - centre).norm(), 1e-9);
    EXPECT_NEAR(std::remainder(grip_yaw(arm, plan.grasp) - yaw, M_PI), 0.0, 1e-9);
    EXPECT_NEAR(std::remainder(grip_yaw(arm, plan.hover) - yaw, M_PI), 0.0, 1e-9);
    EXPECT_LE(std::abs(plan.roll_rad), M_PI / 2 + 1e-9);  // the nearest to 0 of the two
    EXPECT_NEAR(plan.opening_m, 0.09, 1e-12);
    // Descending from the hover posture reaches the grasp posture.
    const auto down = descend_to(arm, plan.hover, centre.z());
    ASSERT_TRUE(down);
    EXPECT_LT((forward_kinematics(arm, *down).position - centre).norm(), 1e-9);
  }
}

TEST(GraspPlanTest, OutOfReachAndTooWideAreReported) {
  const ArmConfig arm = RobotConfig::default_right_arm();
  EXPECT_EQ(plan_grasp(arm, {1.6, -0.2, 0.03}, 0.0, 0.07, 0.0).status, ReachStatus::kOutOfReach);
  EXPECT_FALSE(plan_grasp(arm, {0.45, -0.2, 0.03}, 0.0, 0.15, 0.0).ok());  // wider than the hand
  EXPECT_FALSE(descend_to(arm, plan_grasp(arm, {0.45, -0.2, 0.03}, 0.0, 0.07, 0.0).hover, -2.0));
  GraspPlanOptions bad;
  bad.hover_m = -1;
  EXPECT_THROW(plan_grasp(arm, {0.45, -0.2, 0.03}, 0.0, 0.07, 0.0, bad), InvalidOptions);
}

}  // namespace
}  // namespace osr::robot
