#pragma once
// The OSR-02's dimensions, limits and speeds (ALGORITHMS.md §10.1). The chapter's table lost its
// values; ours are in config/osr02.yaml (io/robot_config.hpp reads it) and say so; the defaults
// below are the same values. Validated like the head's configuration.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <optional>
#include <string>

#include "osr/geometry/pinhole_camera.hpp"
#include "osr/robot/robot_types.hpp"

namespace osr::robot {

struct JointLimits {
  double min_rad = -3.14159, max_rad = 3.14159;
  double max_speed_rad_s = 1.0;
  bool contains(double q) const { return q >= min_rad && q <= max_rad; }
};

// The camera in the hand, looking along the approach axis (hand z); its image x runs along the
// claws' closing direction (hand y), so x_t → 0 centres the object between the claws.
struct HandEyeCameraConfig {
  geometry::CameraIntrinsics intrinsics = default_intrinsics();
  // The camera's optical frame in the hand frame (arm_kinematics.hpp): behind the claw tips
  // by 0.10 m and beside the claws along the grip axis by 0.03 m so they do not block it.
  Eigen::Isometry3d hand_from_camera = default_mount();

  static geometry::CameraIntrinsics default_intrinsics();
  static Eigen::Isometry3d default_mount();
};

// One 5-DOF arm: a shoulder yaw, three pitch joints in the vertical plane of that yaw, and the
// wrist roll θ_hr5 (arm_kinematics.hpp). link_lengths: shoulder offset a0 (yaw axis → pitch
// axis, horizontal), upper arm l1, forearm l2, wrist → grasp point between the claw tips l3.
struct ArmConfig {
  Eigen::Vector3d shoulder_in_robot{0.30, -0.20, 0.60};        // m, Σr (right arm; left mirrors y)
  std::array<double, 4> link_lengths{0.10, 0.40, 0.35, 0.12};  // m
  std::array<JointLimits, 5> joints = default_joints();
  double hand_min_opening_m = 0.0, hand_max_opening_m = 0.12;
  double hand_speed_m_s = 0.10;
  HandEyeCameraConfig hand_eye;

  static std::array<JointLimits, 5> default_joints();
  std::string validate() const;
};

struct BaseConfig {
  double wheel_separation_m = 0.50;
  double wheel_radius_m = 0.10;
  double max_speed_m_s = 0.8;  // walking speed or less
  double max_turn_rad_s = 1.0;
  double max_accel_m_s2 = 0.5;
  double max_turn_accel_rad_s2 = 2.0;
  double footprint_radius_m = 0.45;  // a circle about Σr's origin that holds the whole body
  std::string validate() const;
};

// The low laser scanners that watch for people (URG-class sensors): one at the front and,
// when set, one at the back facing −x with the same field, so that together they see all
// round the body.
struct SafetyScannerConfig {
  Eigen::Vector2d position_in_robot{0.30, 0.0};  // m, Σr, on the plane safety_scanner_height_m
  double fov_rad = 270.0 * 3.14159265358979323846 / 180.0;  // centred on +x
  int beams = 541;                                          // 0.5° apart
  double max_range_m = 4.0;
  std::optional<Eigen::Vector2d> rear_position_in_robot = Eigen::Vector2d(-0.35, 0.0);  // Σr
  std::string validate() const;
};

struct BodyDimensions {  // the chapter's table rows, our values
  double height_m = 1.20, width_m = 0.70, depth_m = 0.75, weight_kg = 60.0;
};

struct RobotConfig {
  BodyDimensions body;
  BaseConfig base;
  ArmConfig right_arm = default_right_arm(), left_arm = default_left_arm();
  // Where the running control brings the target: the right hand's grasp zone, Σr.
  Eigen::Vector2d grasp_position{0.45, -0.20};
  // Release points over the two bins hung on the robot's sides behind the shoulders, Σr (the hand
  // opens here).
  Eigen::Vector3d steel_can_bin_in_robot{-0.05, -0.30, 0.45};
  Eigen::Vector3d other_bin_in_robot{-0.05, 0.30, 0.45};
  double safety_distance_m = 0.8;  // people closer than this (to the scanner) stop drive and arms
  // Above the tallest litter standing up (0.31 m), below the knees: legs, not litter.
  double safety_scanner_height_m = 0.40;
  SafetyScannerConfig safety_scanner;
  // The safety controller: while a scanner sees anything within safety_distance_m, every
  // motion of base, arms and hands halts within this response time (checked this often) and
  // goes on when clear; 0: only the pipeline's own stops (pipeline_options.hpp).
  double safety_stop_response_s = 0.05;
  double grip_force_threshold_n = 2.0;  // strain gauge above this: something is held

  const ArmConfig& arm(Side side) const { return side == Side::kRight ? right_arm : left_arm; }
  const Eigen::Vector3d& bin_position(Bin bin) const {
    return bin == Bin::kSteelCans ? steel_can_bin_in_robot : other_bin_in_robot;
  }
  static ArmConfig default_right_arm();
  static ArmConfig default_left_arm();  // the right arm mirrored in y
  // Empty when valid. Besides the ranges: the right arm reaches the grasp position on the
  // ground pointing down, and both arms reach both bins.
  std::string validate() const;
};

}  // namespace osr::robot
