#include "osr/robot/arm_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "osr/robot/hand_eye_servo.hpp"

namespace osr::robot {
namespace {

// Hand frame at zero pitch: approach (z) forward along the yawed x, grip axis (x) up.
Eigen::Matrix3d hand_zero() {
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d::UnitZ();
  r.col(1) = -Eigen::Vector3d::UnitY();
  r.col(2) = Eigen::Vector3d::UnitX();
  return r;
}

constexpr double kSingularRadius = 1e-9;  // m: a target on the yaw axis

}  // namespace

const char* to_string(ReachStatus status) {
  switch (status) {
    case ReachStatus::kOk:
      return "ok";
    case ReachStatus::kOutOfReach:
      return "out_of_reach";
    case ReachStatus::kJointLimits:
      return "joint_limits";
    case ReachStatus::kSingular:
      return "singular";
  }
  return "?";
}

Eigen::Isometry3d HandPose::robot_from_hand() const {
  Eigen::Isometry3d h = Eigen::Isometry3d::Identity();
  h.linear() = rotation;
  h.translation() = position;
  return h;
}

HandPose forward_kinematics(const ArmConfig& arm, const ArmJoints& q) {
  const auto& l = arm.link_lengths;
  const double a1 = q[1], a2 = q[1] + q[2], phi = q[1] + q[2] + q[3];
  // In the yawed vertical plane: r forward, z up (a positive pitch points down).
  const double r = l[0] + l[1] * std::cos(a1) + l[2] * std::cos(a2) + l[3] * std::cos(phi);
  const double z = -(l[1] * std::sin(a1) + l[2] * std::sin(a2) + l[3] * std::sin(phi));
  const Eigen::Matrix3d yaw = Eigen::AngleAxisd(q[0], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  HandPose pose;
  pose.position = arm.shoulder_in_robot + yaw * Eigen::Vector3d(r, 0.0, z);
  pose.rotation = yaw * Eigen::AngleAxisd(phi, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                  hand_zero() *
                  Eigen::AngleAxisd(q[4], Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.pitch_rad = phi;
  return pose;
}

bool within_limits(const ArmConfig& arm, const ArmJoints& q) {
  for (std::size_t j = 0; j < q.size(); ++j)
    if (!arm.joints[j].contains(q[j])) return false;
  return true;
}

ArmSolution inverse_kinematics(const ArmConfig& arm, const HandTarget& target) {
  const auto& l = arm.link_lengths;
  const Eigen::Vector3d d = target.position - arm.shoulder_in_robot;
  ArmSolution out;
  if (!d.allFinite() || !std::isfinite(target.pitch_rad) || !std::isfinite(target.roll_rad))
    return out;  // out of reach
  const double horizontal = std::hypot(d.x(), d.y());
  if (horizontal < kSingularRadius) {
    out.status = ReachStatus::kSingular;
    return out;
  }
  const double q0 = std::atan2(d.y(), d.x());
  const double phi = target.pitch_rad;
  // The wrist point in the yawed plane, with "down" positive.
  const double rw = horizontal - l[0] - l[3] * std::cos(phi);
  const double dw = -d.z() - l[3] * std::sin(phi);
  const double c2 = (rw * rw + dw * dw - l[1] * l[1] - l[2] * l[2]) / (2.0 * l[1] * l[2]);
  if (!(c2 >= -1.0 - 1e-12 && c2 <= 1.0 + 1e-12)) return out;  // out of reach
  const double base2 = std::acos(std::clamp(c2, -1.0, 1.0));
  out.status = ReachStatus::kJointLimits;
  for (double q2 : {base2, -base2}) {  // elbow up first
    const double q1 =
        std::atan2(dw, rw) - std::atan2(l[2] * std::sin(q2), l[1] + l[2] * std::cos(q2));
    const ArmJoints q{q0, q1, q2, phi - q1 - q2, target.roll_rad};
    if (within_limits(arm, q)) {
      out.status = ReachStatus::kOk;
      out.q = q;
      return out;
    }
  }
  return out;
}

bool reachable(const ArmConfig& arm, const HandTarget& target) {
  return inverse_kinematics(arm, target).ok();
}

double move_seconds(const ArmConfig& arm, const ArmJoints& from, const ArmJoints& to) {
  double t = 0.0;
  for (std::size_t j = 0; j < from.size(); ++j)
    t = std::max(t, std::abs(to[j] - from[j]) / arm.joints[j].max_speed_rad_s);
  return t;
}

double grip_yaw(const ArmConfig& arm, const ArmJoints& q) {
  const Eigen::Vector3d x = forward_kinematics(arm, q).rotation.col(0);
  return std::atan2(x.y(), x.x());
}

std::optional<double> roll_for_object_yaw(const ArmConfig& arm, double q0, double object_yaw,
                                          double current_roll) {
  const JointLimits& roll = arm.joints[4];
  return nearest_equivalent_angle(q0 - object_yaw, current_roll, M_PI, roll.min_rad, roll.max_rad);
}

}  // namespace osr::robot
