#include "osr/robot/robot_config.hpp"

#include <cmath>

#include "osr/core/units.hpp"
#include "osr/robot/arm_kinematics.hpp"

namespace osr::robot {
namespace {

bool positive(double v) { return std::isfinite(v) && v > 0; }
bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

JointLimits joint(double min_deg, double max_deg, double speed_deg_s) {
  return {min_deg * kDeg, max_deg * kDeg, speed_deg_s * kDeg};
}

}  // namespace

const char* to_string(Side side) { return side == Side::kLeft ? "left" : "right"; }
const char* to_string(Bin bin) { return bin == Bin::kSteelCans ? "steel_cans" : "other"; }

geometry::CameraIntrinsics HandEyeCameraConfig::default_intrinsics() {
  geometry::CameraIntrinsics in;  // a small board camera: 320×240, f_x = 270 px (~61° across)
  in.width = 320;
  in.height = 240;
  in.focal_length = 0.002;
  in.scale_x = in.scale_y = 135000.0;
  in.cx = 159.5;
  in.cy = 119.5;
  return in;
}

Eigen::Isometry3d HandEyeCameraConfig::default_mount() {
  // Optical x = hand y (closing direction), optical z = hand z (approach), optical y = −hand x.
  Eigen::Matrix3d r;
  r.col(0) = Eigen::Vector3d::UnitY();
  r.col(1) = -Eigen::Vector3d::UnitX();
  r.col(2) = Eigen::Vector3d::UnitZ();
  Eigen::Isometry3d h = Eigen::Isometry3d::Identity();
  h.linear() = r;
  h.translation() = Eigen::Vector3d(0.03, 0.0, -0.10);
  return h;
}

std::array<JointLimits, 5> ArmConfig::default_joints() {
  return {joint(-170, 170, 60),    // q0 shoulder yaw
          joint(-90, 120, 60),     // q1 shoulder pitch
          joint(-150, 150, 75),    // q2 elbow
          joint(-120, 120, 90),    // q3 wrist pitch
          joint(-180, 180, 120)};  // q4 wrist roll θ_hr5
}

ArmConfig RobotConfig::default_right_arm() { return ArmConfig{}; }

ArmConfig RobotConfig::default_left_arm() {
  ArmConfig arm;
  arm.shoulder_in_robot.y() = -arm.shoulder_in_robot.y();
  return arm;
}

std::string ArmConfig::validate() const {
  if (!finite(shoulder_in_robot)) return "shoulder_in_robot must be finite";
  if (!(link_lengths[0] >= 0) || !std::isfinite(link_lengths[0]))
    return "link_lengths[0] (shoulder offset) must be >= 0";
  for (std::size_t i = 1; i < link_lengths.size(); ++i)
    if (!positive(link_lengths[i])) return "link_lengths[1..3] must be > 0";
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const JointLimits& l = joints[j];
    if (!std::isfinite(l.min_rad) || !std::isfinite(l.max_rad) || !(l.min_rad < l.max_rad))
      return "joint " + std::to_string(j) + ": expected min < max";
    if (!positive(l.max_speed_rad_s)) return "joint " + std::to_string(j) + ": speed must be > 0";
  }
  if (joints[4].max_rad - joints[4].min_rad < M_PI)
    return "the wrist roll must span at least 180 deg (a bottle is symmetric mod 180 deg)";
  if (!(hand_min_opening_m >= 0) || !(hand_min_opening_m < hand_max_opening_m) ||
      !std::isfinite(hand_max_opening_m))
    return "expected 0 <= hand_min_opening_m < hand_max_opening_m";
  if (!positive(hand_speed_m_s)) return "hand_speed_m_s must be > 0";
  if (auto why = hand_eye.intrinsics.validate(); !why.empty()) return "hand_eye: " + why;
  const Eigen::Matrix3d r = hand_eye.hand_from_camera.linear();
  if (!((r.transpose() * r - Eigen::Matrix3d::Identity()).norm() < 1e-6 && r.determinant() > 0) ||
      !hand_eye.hand_from_camera.translation().allFinite())
    return "hand_eye: hand_from_camera must be a rigid transform";
  return {};
}

std::string BaseConfig::validate() const {
  for (double v : {wheel_separation_m, wheel_radius_m, max_speed_m_s, max_turn_rad_s,
                   max_accel_m_s2, max_turn_accel_rad_s2, footprint_radius_m})
    if (!positive(v)) return "base: every value must be > 0";
  if (max_speed_m_s > 1.0) return "base: max_speed_m_s must be <= 1.0 (walking speed)";
  return {};
}

std::string SafetyScannerConfig::validate() const {
  if (!position_in_robot.allFinite()) return "safety_scanner: position must be finite";
  if (!positive(fov_rad) || fov_rad > 2 * M_PI)
    return "safety_scanner: fov must be in (0, 360] deg";
  if (beams < 2 || beams > 100000) return "safety_scanner: beams must be in 2 … 100000";
  if (!positive(max_range_m)) return "safety_scanner: max_range_m must be > 0";
  if (rear_position_in_robot && !rear_position_in_robot->allFinite())
    return "safety_scanner: rear position must be finite";
  return {};
}

std::string RobotConfig::validate() const {
  if (auto why = base.validate(); !why.empty()) return why;
  if (auto why = right_arm.validate(); !why.empty()) return "right_arm: " + why;
  if (auto why = left_arm.validate(); !why.empty()) return "left_arm: " + why;
  if (auto why = safety_scanner.validate(); !why.empty()) return why;
  if (!grasp_position.allFinite() || !finite(steel_can_bin_in_robot) || !finite(other_bin_in_robot))
    return "grasp_position and bin positions must be finite";
  if (!positive(safety_distance_m) || safety_distance_m < base.footprint_radius_m)
    return "safety_distance_m must be >= base.footprint_radius_m";
  if (!positive(safety_scanner_height_m)) return "safety_scanner_height_m must be > 0";
  if (!(safety_stop_response_s >= 0 && safety_stop_response_s <= 0.5))
    return "safety_stop_response_s must be in [0, 0.5] s";
  if (!positive(grip_force_threshold_n)) return "grip_force_threshold_n must be > 0";
  for (double v : {body.height_m, body.width_m, body.depth_m, body.weight_kg})
    if (!positive(v)) return "body: every dimension must be > 0";
  // The grasp position must be reachable on the ground (a 3 cm object's centre) pointing down.
  const HandTarget grasp{Eigen::Vector3d(grasp_position.x(), grasp_position.y(), 0.03)};
  if (const ArmSolution s = inverse_kinematics(right_arm, grasp); !s.ok())
    return std::string("grasp_position: the right arm cannot reach it pointing down (") +
           to_string(s.status) + ")";
  for (Side side : {Side::kRight, Side::kLeft})
    for (Bin bin : {Bin::kSteelCans, Bin::kOther})
      if (const ArmSolution s = inverse_kinematics(arm(side), HandTarget{bin_position(bin)});
          !s.ok())
        return std::string(to_string(bin)) + " bin: the " + to_string(side) +
               " arm cannot reach it pointing down (" + to_string(s.status) + ")";
  return {};
}

}  // namespace osr::robot
