#include "osr/pipeline/target_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "osr/geometry/pinhole_camera.hpp"

namespace osr::pipeline {

std::optional<Eigen::Vector3d> ground_point(const geometry::HeadGeometry& head,
                                            const geometry::MotorAngles& angles,
                                            const Eigen::Vector2d& pixel, double height_m) {
  const geometry::PinholeCamera camera(head.left_intrinsics);
  const std::optional<Eigen::Vector3d> ray_camera = camera.back_project(pixel);
  if (!ray_camera) return std::nullopt;
  const geometry::Transform robot_from_camera = head.robot_from_left_camera(angles);
  const Eigen::Vector3d origin = robot_from_camera.translation();
  const Eigen::Vector3d ray = robot_from_camera.rotation() * *ray_camera;
  if (ray.z() >= -1e-6 || origin.z() <= height_m) return std::nullopt;
  const double t = (height_m - origin.z()) / ray.z();
  return origin + t * ray;
}

geometry::MotorAngles look_at(const geometry::HeadGeometry& head, const geometry::MotorAngles& from,
                              const Eigen::Vector3d& p_robot) {
  const geometry::CameraIntrinsics& k = head.left_intrinsics;
  geometry::MotorAngles a = from;
  a.alpha = std::atan2(p_robot.y(), p_robot.x());
  const auto clamp = [](double v, const geometry::MotorAxis& m) {
    return std::clamp(v, m.min_angle, m.max_angle);
  };
  // The cameras sit beside and on the LRF: correct by the pixel error a few times.
  for (int i = 0; i < 4; ++i) {
    const geometry::HeadPoint hp = geometry::locate_robot_point(head, a, p_robot);
    if (hp.left.status == geometry::ProjectionStatus::kBehindCamera) break;
    const Eigen::Vector2d pixel =
        geometry::PinholeCamera(k).project_unbounded(hp.left_camera).pixel;
    a.alpha -= std::atan((pixel.x() - k.cx) / k.fx());
    a.beta += std::atan((pixel.y() - k.cy) / k.fy());
    a.alpha = clamp(a.alpha, head.kinematics.pan);
    a.beta = clamp(a.beta, head.kinematics.tilt);
  }
  return a;
}

geometry::MotorAngles lrf_aim(const geometry::HeadGeometry& head, const Eigen::Vector3d& p_robot) {
  const Eigen::Vector3d pivot = head.kinematics.pivot_in_robot;
  const Eigen::Vector3d d = p_robot - pivot;
  geometry::MotorAngles a;
  a.alpha = std::atan2(d.y(), d.x());
  a.beta = std::atan2(-d.z(), std::hypot(d.x(), d.y()));
  a.gamma = 0.0;
  return a;
}

Eigen::Vector2d odom_from_robot(const robot::Pose2d& pose, const Eigen::Vector2d& p) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  return {pose.x + c * p.x() - s * p.y(), pose.y + s * p.x() + c * p.y()};
}

Eigen::Vector2d robot_from_odom(const robot::Pose2d& pose, const Eigen::Vector2d& p) {
  const double c = std::cos(pose.theta), s = std::sin(pose.theta);
  const Eigen::Vector2d d(p.x() - pose.x, p.y() - pose.y);
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y()};
}

}  // namespace osr::pipeline
