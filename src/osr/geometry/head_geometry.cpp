#include "osr/geometry/head_geometry.hpp"

#include "osr/core/error.hpp"
#include "osr/geometry/rotation.hpp"

namespace osr::geometry {

Transform chapter_lrf_from_left_camera(double baseline) {
  return make_transform(body_from_optical(), Eigen::Vector3d(0.0, baseline / 2.0, 0.0));
}

Transform chapter_lrf_from_right_camera(double baseline) {
  return make_transform(body_from_optical(), Eigen::Vector3d(0.0, -baseline / 2.0, 0.0));
}

Transform HeadGeometry::robot_from_left_camera(const MotorAngles& angles) const {
  return kinematics.robot_from_lrf(angles) * lrf_from_left_camera;
}

Transform HeadGeometry::robot_from_right_camera(const MotorAngles& angles) const {
  return kinematics.robot_from_lrf(angles) * lrf_from_right_camera;
}

StereoRig HeadGeometry::stereo_rig() const {
  return StereoRig(left_intrinsics, right_intrinsics, lrf_from_left_camera, lrf_from_right_camera);
}

std::string HeadGeometry::validate() const {
  if (auto why = kinematics.validate(); !why.empty()) return "motors: " + why;
  if (!is_rigid(lrf_from_left_camera.linear(), 1e-6)) return "left camera rotation is not rigid";
  if (!is_rigid(lrf_from_right_camera.linear(), 1e-6)) return "right camera rotation is not rigid";
  if (auto why = left_intrinsics.validate(); !why.empty()) return "left camera: " + why;
  if (auto why = right_intrinsics.validate(); !why.empty()) return "right camera: " + why;
  return {};
}

HeadPoint locate_lrf_point(const HeadGeometry& head, const MotorAngles& angles,
                           const Eigen::Vector3d& p_lrf) {
  require_valid(head, "locate_lrf_point");
  HeadPoint out;
  out.lrf = p_lrf;
  out.robot = transform_point(head.kinematics.robot_from_lrf(angles), p_lrf);    // Eq. 4
  out.left_camera = transform_point(inverse(head.lrf_from_left_camera), p_lrf);  // Eq. 8
  out.right_camera = transform_point(inverse(head.lrf_from_right_camera), p_lrf);
  out.left = PinholeCamera(head.left_intrinsics).project(out.left_camera);  // Eq. 9–10
  out.right = PinholeCamera(head.right_intrinsics).project(out.right_camera);
  return out;
}

HeadPoint locate_robot_point(const HeadGeometry& head, const MotorAngles& angles,
                             const Eigen::Vector3d& p_robot) {
  const Eigen::Vector3d p_lrf =
      transform_point(inverse(head.kinematics.robot_from_lrf(angles)), p_robot);
  return locate_lrf_point(head, angles, p_lrf);
}

}  // namespace osr::geometry
