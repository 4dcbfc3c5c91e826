#pragma once
// Forward and inverse kinematics of one OSR-02 arm (5 DOF; ALGORITHMS.md §10.3 step 1).
//
// Conventions (ours). Joint q0 turns about Σr's z at the shoulder (yaw, counter-clockwise seen
// from above). After the horizontal offset a0, q1, q2, q3 are pitch joints about the yawed y
// axis; a positive pitch turns the link downward, and φ = q1 + q2 + q3 is the hand's pitch
// below the horizontal (π/2: pointing straight down). q4 = θ_hr5 rolls the hand about its
// approach axis.
//
// The hand frame sits at the grasp point between the claw tips: z is the approach axis (from
// the wrist to the tips), y the direction the claws close along, x the grip axis (the line a
// gripped bottle's axis lies along). R_r_hand = Rz(q0)·Ry(φ)·R0·Rz(q4), with R0 taking the
// hand to "z forward, x up". Pointing down, the grip axis has yaw q0 − q4 in Σr (grip_yaw).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <numbers>
#include <optional>

#include "osr/robot/robot_config.hpp"

namespace osr::robot {

// The hand's pose in Σr.
struct HandPose {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // the grasp point, m
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  double pitch_rad = 0.0;  // φ, below the horizontal
  Eigen::Isometry3d robot_from_hand() const;
};

HandPose forward_kinematics(const ArmConfig& arm, const ArmJoints& q);

// What inverse kinematics is asked for: a grasp point, the hand's pitch and its roll.
struct HandTarget {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // Σr, m
  double pitch_rad = std::numbers::pi / 2;             // straight down by default
  double roll_rad = 0.0;                               // q4 = θ_hr5
};

enum class ReachStatus {
  kOk,
  kOutOfReach,   // the wrist point is farther (or nearer) than the links can fold to
  kJointLimits,  // reachable in space, but every solution leaves a joint's limits
  kSingular,     // on the yaw axis: the yaw is undetermined
};
const char* to_string(ReachStatus status);  // "ok", "out_of_reach", "joint_limits", "singular"

struct ArmSolution {
  ReachStatus status = ReachStatus::kOutOfReach;
  ArmJoints q{};  // valid only when ok()
  bool ok() const { return status == ReachStatus::kOk; }
};

// Closed-form IK: elbow up first, elbow down when that leaves the limits. Nothing is clamped:
// an unreachable target comes back with its status.
ArmSolution inverse_kinematics(const ArmConfig& arm, const HandTarget& target);
bool reachable(const ArmConfig& arm, const HandTarget& target);

bool within_limits(const ArmConfig& arm, const ArmJoints& q);
// Seconds a move from `from` to `to` takes with every joint at most at its speed (all joints
// start and stop together).
double move_seconds(const ArmConfig& arm, const ArmJoints& from, const ArmJoints& to);

// Yaw in Σr of the grip axis (hand x projected on the ground) for joints q.
double grip_yaw(const ArmConfig& arm, const ArmJoints& q);
// The wrist roll that turns the grip axis to `object_yaw` (a bottle's axis yaw in Σr) with
// the hand pointing down at shoulder yaw q0: q4 ≡ q0 − object_yaw (mod π), the equivalent one
// nearest `current_roll` within the roll joint's limits (hand_eye_servo.hpp's rule).
std::optional<double> roll_for_object_yaw(const ArmConfig& arm, double q0, double object_yaw,
                                          double current_roll);

}  // namespace osr::robot
