#include "osr/io/robot_config.hpp"

#include "osr/core/units.hpp"
#include "osr/geometry/transform.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/detail/yaml_reader.hpp"
#include "osr/io/read_file.hpp"

namespace osr::io {
namespace {

using detail::YamlNode;

constexpr long long kMaxImageSide = 100000;
constexpr long long kMaxBeams = 100000;

Eigen::Vector2d vector2(const YamlNode& n, const std::string& key) {
  const auto v = n.numbers(key, 2);
  return {v[0], v[1]};
}

robot::JointLimits read_joint(const YamlNode& j) {
  j.only_keys({"min_deg", "max_deg", "max_speed_deg_s"});
  robot::JointLimits l;
  l.min_rad = j.number("min_deg") * kDeg;
  l.max_rad = j.number("max_deg") * kDeg;
  if (!(l.min_rad < l.max_rad)) j.fail("max_deg", "expected > min_deg");
  l.max_speed_rad_s = j.positive("max_speed_deg_s") * kDeg;
  return l;
}

robot::HandEyeCameraConfig read_hand_eye(const YamlNode& c) {
  c.only_keys({"image_width", "image_height", "focal_length", "fx", "fy", "cx", "cy", "rotation",
               "translation"});
  robot::HandEyeCameraConfig cam;
  geometry::CameraIntrinsics& in = cam.intrinsics;
  in.width = static_cast<int>(c.integer_in("image_width", 1, kMaxImageSide));
  in.height = static_cast<int>(c.integer_in("image_height", 1, kMaxImageSide));
  in.focal_length = c.positive("focal_length");
  in.scale_x = c.positive("fx") / in.focal_length;
  in.scale_y = c.positive("fy") / in.focal_length;
  in.cx = c.number("cx");
  in.cy = c.number("cy");
  const auto r = c.numbers("rotation", 9);
  Eigen::Matrix3d rotation;
  rotation << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  if (!geometry::is_rigid(rotation, 1e-6))
    c.fail("rotation", "expected a rotation matrix (orthonormal, det +1), row-major");
  cam.hand_from_camera = geometry::make_transform(rotation, c.vector3("translation"));
  return cam;
}

robot::ArmConfig read_arm(const YamlNode& a) {
  a.only_keys({"shoulder_in_robot", "link_lengths_m", "joints", "hand", "hand_eye_camera"});
  robot::ArmConfig arm;
  arm.shoulder_in_robot = a.vector3("shoulder_in_robot");
  const auto l = a.numbers("link_lengths_m", 4);
  if (!(l[0] >= 0)) a.fail("link_lengths_m", "expected the shoulder offset (first) >= 0");
  for (std::size_t i = 1; i < 4; ++i)
    if (!(l[i] > 0)) a.fail("link_lengths_m", "expected upper arm, forearm and hand > 0");
  arm.link_lengths = {l[0], l[1], l[2], l[3]};
  const YamlNode joints = a.child("joints");
  static constexpr const char* kJoints[5] = {"shoulder_yaw", "shoulder_pitch", "elbow",
                                             "wrist_pitch", "wrist_roll"};
  joints.only_keys({kJoints[0], kJoints[1], kJoints[2], kJoints[3], kJoints[4]});
  for (std::size_t j = 0; j < 5; ++j) arm.joints[j] = read_joint(joints.child(kJoints[j]));
  const YamlNode hand = a.child("hand");
  hand.only_keys({"min_opening_m", "max_opening_m", "speed_m_s"});
  arm.hand_min_opening_m = hand.number("min_opening_m");
  arm.hand_max_opening_m = hand.positive("max_opening_m");
  arm.hand_speed_m_s = hand.positive("speed_m_s");
  arm.hand_eye = read_hand_eye(a.child("hand_eye_camera"));
  return arm;
}

}  // namespace

robot::RobotConfig parse_robot_config(const std::string& yaml_text, const std::string& file) {
  const YamlNode root = YamlNode::parse(yaml_text, file);
  root.only_keys(
      {"body", "base", "arms", "grasp_position", "bins", "safety", "grip_force_threshold_n"});
  robot::RobotConfig c;
  const YamlNode body = root.child("body");
  body.only_keys({"height_m", "width_m", "depth_m", "weight_kg"});
  c.body = {body.positive("height_m"), body.positive("width_m"), body.positive("depth_m"),
            body.positive("weight_kg")};
  const YamlNode base = root.child("base");
  base.only_keys({"wheel_separation_m", "wheel_radius_m", "max_speed_m_s", "max_turn_rad_s",
                  "max_accel_m_s2", "max_turn_accel_rad_s2", "footprint_radius_m"});
  c.base.wheel_separation_m = base.positive("wheel_separation_m");
  c.base.wheel_radius_m = base.positive("wheel_radius_m");
  c.base.max_speed_m_s = base.positive("max_speed_m_s");
  c.base.max_turn_rad_s = base.positive("max_turn_rad_s");
  c.base.max_accel_m_s2 = base.positive("max_accel_m_s2");
  c.base.max_turn_accel_rad_s2 = base.positive("max_turn_accel_rad_s2");
  c.base.footprint_radius_m = base.positive("footprint_radius_m");
  const YamlNode arms = root.child("arms");
  arms.only_keys({"right", "left"});
  c.right_arm = read_arm(arms.child("right"));
  c.left_arm = read_arm(arms.child("left"));
  c.grasp_position = vector2(root, "grasp_position");
  const YamlNode bins = root.child("bins");
  bins.only_keys({"steel_cans", "other"});
  c.steel_can_bin_in_robot = bins.vector3("steel_cans");
  c.other_bin_in_robot = bins.vector3("other");
  const YamlNode safety = root.child("safety");
  safety.only_keys({"distance_m", "scanner_height_m", "scanner_position", "scanner_fov_deg",
                    "scanner_beams", "scanner_max_range_m", "rear_scanner_position",
                    "stop_response_s"});
  c.safety_distance_m = safety.positive("distance_m");
  c.safety_scanner_height_m = safety.positive("scanner_height_m");
  c.safety_scanner.position_in_robot = vector2(safety, "scanner_position");
  c.safety_scanner.fov_rad = safety.positive("scanner_fov_deg") * kDeg;
  c.safety_scanner.beams = static_cast<int>(safety.integer_in("scanner_beams", 2, kMaxBeams));
  c.safety_scanner.max_range_m = safety.positive("scanner_max_range_m");
  c.safety_scanner.rear_position_in_robot.reset();
  if (safety.has("rear_scanner_position"))
    c.safety_scanner.rear_position_in_robot = vector2(safety, "rear_scanner_position");
  c.safety_stop_response_s = safety.number_or("stop_response_s", 0.0);
  c.grip_force_threshold_n = root.positive("grip_force_threshold_n");
  if (const std::string why = c.validate(); !why.empty()) root.fail("", why);
  return c;
}

robot::RobotConfig load_robot_config(const std::string& path) {
  return parse_robot_config(read_regular_file(path, kMaxConfigBytes, "YAML"), path);
}

robot::RobotConfig default_robot_config() {
  return parse_robot_config(default_robot_config_yaml(), kEmbeddedRobotConfigName);
}

}  // namespace osr::io
