#pragma once
// The OSR-02's dimensions, limits and speeds (ALGORITHMS.md §10.1). The chapter's table lost its
// values; ours are in config/osr02.yaml and say so. Validated like the head's configuration.
//
// SKETCH: the robot issue's first commit extends these fields; the names below are the ones
// the pipeline relies on.

#include <Eigen/Core>
#include <array>
#include <string>

namespace osr::robot {

struct JointLimits {
  double min_rad = -3.14159, max_rad = 3.14159;
  double max_speed_rad_s = 1.0;
};

struct ArmConfig {
  Eigen::Vector3d shoulder_in_robot{0.30, -0.20, 0.60};  // m, Σr (right arm; left mirrors y)
  std::array<double, 4> link_lengths{0.10, 0.40, 0.35, 0.12};  // m
  std::array<JointLimits, 5> joints{};
  double hand_min_opening_m = 0.0, hand_max_opening_m = 0.12;
  double hand_speed_m_s = 0.10;
};

struct BaseConfig {
  double wheel_separation_m = 0.50;
  double max_speed_m_s = 0.8;    // walking speed or less
  double max_turn_rad_s = 1.0;
  double max_accel_m_s2 = 0.5;
};

struct RobotConfig {
  BaseConfig base;
  ArmConfig right_arm, left_arm;
  // Where the running control brings the target: the right hand's grasp zone, Σr.
  Eigen::Vector2d grasp_position{0.45, -0.20};
  double safety_distance_m = 0.8;      // people closer than this stop drive and arms
  double safety_scanner_height_m = 0.30;
  double grip_force_threshold_n = 2.0;  // strain gauge above this: something is held
  std::string validate() const;         // empty when valid
};

}  // namespace osr::robot
