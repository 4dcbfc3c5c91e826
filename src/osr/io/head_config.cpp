#include "osr/io/head_config.hpp"

#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>

#include "osr/core/units.hpp"
#include "osr/geometry/transform.hpp"
#include "osr/io/config_error.hpp"
#include "osr/io/detail/yaml_reader.hpp"
#include "osr/io/read_file.hpp"

namespace osr::io {
namespace {

using detail::YamlNode;

std::string read_text_file(const std::string& path) {
  return read_regular_file(path, kMaxConfigBytes, "YAML");
}

// An image side: far beyond any camera, small enough that width × height fits an int.
constexpr long long kMaxImageSide = 100000;

geometry::MotorAxis read_motor(const YamlNode& m) {
  geometry::MotorAxis axis;
  axis.steps_per_revolution = m.positive("steps_per_revolution");
  axis.microsteps = m.positive("microsteps");
  axis.gear_ratio = m.positive("gear_ratio");
  axis.zero_pulses = m.integer("zero_pulses");
  const long long direction = m.integer("direction");
  if (direction != 1 && direction != -1) m.fail("direction", "expected 1 or -1");
  axis.direction = static_cast<int>(direction);
  axis.min_angle = m.number("min_angle_deg") * kDeg;
  axis.max_angle = m.number("max_angle_deg") * kDeg;
  if (!(axis.min_angle < axis.max_angle)) m.fail("max_angle_deg", "expected > min_angle_deg");
  return axis;
}

// camera_info fields: image_width, image_height, camera_matrix, distortion_model,
// distortion_coefficients; plus focal_length (metres), which ROS does not carry and which
// splits f_x into the chapter's f and s_x (Eq. 10).
geometry::CameraIntrinsics read_intrinsics(const YamlNode& c, double focal_length) {
  geometry::CameraIntrinsics in;
  for (const char* key : {"image_width", "image_height"}) {
    const long long side = c.integer(key);
    if (side < 1 || side > kMaxImageSide)
      c.fail(key, "expected an integer in 1 … 100000, got " + std::to_string(side));
  }
  in.width = static_cast<int>(c.integer("image_width"));
  in.height = static_cast<int>(c.integer("image_height"));
  const auto k = c.matrix("camera_matrix", 3, 3);
  if (!(k[0] > 0)) c.fail("camera_matrix.data", "expected fx = data[0] > 0");
  if (!(k[4] > 0)) c.fail("camera_matrix.data", "expected fy = data[4] > 0");
  if (k[1] != 0 || k[3] != 0 || k[6] != 0 || k[7] != 0 || k[8] != 1)
    c.fail("camera_matrix.data", "expected [fx 0 cx 0 fy cy 0 0 1] (no skew)");
  in.focal_length = focal_length;
  in.scale_x = k[0] / focal_length;
  in.scale_y = k[4] / focal_length;
  in.cx = k[2];
  in.cy = k[5];
  const std::string model = c.text("distortion_model");
  if (model != "plumb_bob" && model != "radial_tangential")
    c.fail("distortion_model", "expected plumb_bob, got " + model);
  const YamlNode d = c.child("distortion_coefficients");
  if (d.integer("rows") != 1) d.fail("rows", "expected 1");
  const auto coefficients = d.numbers_any("data");
  if (coefficients.size() != 4 && coefficients.size() != 5)
    d.fail("data", "expected 4 or 5 coefficients (k1 k2 p1 p2 [k3])");
  if (d.integer("cols") != static_cast<long long>(coefficients.size()))
    d.fail("cols", "expected the length of data");
  in.distortion = {coefficients[0], coefficients[1], coefficients[2], coefficients[3],
                   coefficients.size() == 5 ? coefficients[4] : 0.0};
  return in;
}

struct CameraConfig {
  geometry::Transform lrf_from_camera;
  geometry::CameraIntrinsics intrinsics;
};

CameraConfig read_camera(const YamlNode& c, const std::string& file) {
  CameraConfig out;
  const auto r = c.matrix("rotation", 3, 3);
  Eigen::Matrix3d rotation;
  rotation << r[0], r[1], r[2], r[3], r[4], r[5], r[6], r[7], r[8];
  if (!geometry::is_rigid(rotation, 1e-6))
    c.fail("rotation", "expected a rotation matrix (orthonormal, det +1)");
  out.lrf_from_camera = geometry::make_transform(rotation, c.vector3("translation"));
  const double focal_length = c.positive("focal_length");
  if (c.has("intrinsics_file")) {
    // A camera_info YAML as written by the ROS/OpenCV calibration tools, relative to this file.
    std::filesystem::path path = c.text("intrinsics_file");
    if (path.is_relative()) path = std::filesystem::path(file).parent_path() / path;
    const YamlNode info = YamlNode::parse(read_text_file(path.string()), path.string());
    out.intrinsics = read_intrinsics(info, focal_length);
  } else {
    out.intrinsics = read_intrinsics(c, focal_length);
  }
  return out;
}

}  // namespace

geometry::HeadGeometry parse_head_config(const std::string& yaml_text, const std::string& file) {
  const YamlNode root = YamlNode::parse(yaml_text, file);
  geometry::HeadGeometry head;
  const YamlNode mount = root.child("head");
  head.kinematics.pivot_in_robot = mount.vector3("pivot_in_robot");
  head.kinematics.lrf_from_pivot_offset = mount.vector3("lrf_offset_from_pivot");
  const YamlNode motors = root.child("motors");
  head.kinematics.pan = read_motor(motors.child("pan"));
  head.kinematics.tilt = read_motor(motors.child("tilt"));
  head.kinematics.roll = read_motor(motors.child("roll"));
  const YamlNode cameras = root.child("cameras");
  const CameraConfig left = read_camera(cameras.child("left"), file);
  const CameraConfig right = read_camera(cameras.child("right"), file);
  head.lrf_from_left_camera = left.lrf_from_camera;
  head.lrf_from_right_camera = right.lrf_from_camera;
  head.left_intrinsics = left.intrinsics;
  head.right_intrinsics = right.intrinsics;
  if (head.lrf_from_left_camera.translation().isApprox(head.lrf_from_right_camera.translation()))
    root.fail("cameras", "expected two distinct camera positions (zero stereo baseline)");
  if (const std::string why = head.validate(); !why.empty()) root.fail("", why);
  return head;
}

geometry::HeadGeometry load_head_config(const std::string& path) {
  return parse_head_config(read_text_file(path), path);
}

geometry::HeadGeometry default_head_geometry() {
  return parse_head_config(default_head_config_yaml(), kEmbeddedHeadConfigName);
}

}  // namespace osr::io
