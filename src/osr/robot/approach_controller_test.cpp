#include "osr/robot/approach_controller.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "osr/core/units.hpp"
#include "osr/robot/pose2d.hpp"

namespace osr::robot {
namespace {

struct ApproachRun {
  bool arrived = false;
  int sign_changes = 0;  // of the heading error
  double final_error_m = 0.0, final_heading_rad = 0.0, seconds = 0.0;
};

// A unicycle with the base's speed and acceleration limits, driven by the controller toward a
// fixed target in the odometry frame.
ApproachRun simulate(const RobotConfig& config, const ApproachController& c,
                     const Eigen::Vector2d& goal) {
  constexpr double dt = 0.02;
  Pose2d pose;
  double v = 0, w = 0;
  ApproachRun run;
  int last_sign = 0;
  for (int k = 0; k < 3000; ++k) {
    const ApproachCommand cmd = c.command(to_robot(pose, goal));
    const int sign = cmd.heading_error_rad > 1e-4 ? 1 : cmd.heading_error_rad < -1e-4 ? -1 : 0;
    if (sign != 0 && last_sign != 0 && sign != last_sign) ++run.sign_changes;
    if (sign != 0) last_sign = sign;
    run.final_error_m = cmd.position_error_m;
    run.final_heading_rad = cmd.heading_error_rad;
    if (cmd.arrived) {
      run.arrived = true;
      run.seconds = k * dt;
      return run;
    }
    const double a = config.base.max_accel_m_s2 * dt, b = config.base.max_turn_accel_rad_s2 * dt;
    v += std::clamp(cmd.v_m_s - v, -a, a);
    w += std::clamp(cmd.omega_rad_s - w, -b, b);
    pose = compose(pose, {v * dt * std::cos(w * dt / 2), v * dt * std::sin(w * dt / 2), w * dt});
  }
  return run;
}

TEST(ApproachControllerTest, ConvergesFromRandomStartsWithoutOscillation) {
  const RobotConfig config;
  const ApproachController controller(config);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> range(0.8, 3.0), bearing(-60 * kDeg, 60 * kDeg);
  double worst = 0, slowest = 0;
  for (int trial = 0; trial < 40; ++trial) {
    const double r = range(rng), b = bearing(rng);
    const Eigen::Vector2d target(r * std::cos(b), r * std::sin(b));
    const ApproachRun run = simulate(config, controller, target);
    ASSERT_TRUE(run.arrived) << "trial " << trial << " r=" << r << " b=" << b;
    EXPECT_LE(run.sign_changes, 2) << "trial " << trial;
    EXPECT_LT(run.final_error_m, controller.options().tolerance_m);
    EXPECT_LT(std::abs(run.final_heading_rad), controller.options().heading_tolerance_rad);
    worst = std::max(worst, run.final_error_m);
    slowest = std::max(slowest, run.seconds);
  }
  EXPECT_LT(slowest, 30.0);
  RecordProperty("worst_final_error_mm", std::to_string(worst * 1000));
}

TEST(ApproachControllerTest, AtTheGraspPositionItStops) {
  const RobotConfig config;
  const ApproachController controller(config);
  const ApproachCommand cmd = controller.command(config.grasp_position + Eigen::Vector2d(0.01, 0));
  EXPECT_TRUE(cmd.arrived);
  EXPECT_EQ(cmd.v_m_s, 0.0);
  EXPECT_EQ(cmd.omega_rad_s, 0.0);
  // A target to the left turns left and drives forward, within the limits.
  const ApproachCommand left = controller.command({2.0, 1.0});
  EXPECT_GT(left.omega_rad_s, 0.0);
  EXPECT_GT(left.v_m_s, 0.0);
  EXPECT_LE(left.v_m_s, config.base.max_speed_m_s);
  EXPECT_LE(left.omega_rad_s, config.base.max_turn_rad_s);
  // Behind the grasp position: reverses.
  EXPECT_LT(controller.command({0.2, -0.2}).v_m_s, 0.0);
}

}  // namespace
}  // namespace osr::robot
