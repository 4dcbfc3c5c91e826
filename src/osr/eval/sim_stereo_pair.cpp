#include "osr/eval/sim_stereo_pair.hpp"

#include "osr/sim/camera_renderer.hpp"
#include "osr/sim/ray_cast.hpp"

namespace osr::eval {

SimStereoPair simulate_stereo_pair(const sim::Scene& scene, const geometry::HeadGeometry& head,
                                   const geometry::MotorAngles& angles, std::uint64_t seed) {
  const geometry::Transform world_from_left = head.robot_from_left_camera(angles);
  const geometry::Transform world_from_right = head.robot_from_right_camera(angles);
  const sim::StereoImages images = sim::render_stereo(scene, head, geometry::Transform::Identity(),
                                                      angles, sim::CameraOptions{}, seed);
  SimStereoPair p;
  p.left = images.left.bgr;
  p.right = images.right.bgr;
  p.scene_truth = sim::compute_truth(scene, head, angles, geometry::Transform::Identity(), images);
  const auto& k = head.left_intrinsics;
  const double fb = k.fx() * head.stereo_rig().baseline();
  const geometry::PinholeCamera left_camera(k), right_camera(head.right_intrinsics);
  p.truth = cv::Mat(k.height, k.width, CV_32F, cv::Scalar(0));
  p.nonoccluded = cv::Mat(k.height, k.width, CV_8UC1, cv::Scalar(0));
  const Eigen::Vector3d right_centre = world_from_right.translation();
  for (int v = 0; v < k.height; ++v)
    for (int u = 0; u < k.width; ++u) {
      const auto ray = left_camera.back_project(Eigen::Vector2d(u, v));
      if (!ray) continue;
      const sim::Ray r{world_from_left.translation(), world_from_left.linear() * *ray};
      const sim::Hit hit = sim::cast_ray(scene, r, 1e3);
      if (!hit.hit()) continue;
      p.truth.at<float>(v, u) = static_cast<float>(fb / (hit.t * ray->z()));
      const Eigen::Vector3d x = r.origin + hit.t * r.direction;
      if (!right_camera.project(world_from_right.inverse() * x).ok()) continue;
      const Eigen::Vector3d to_x = x - right_centre;
      const double distance = to_x.norm();
      const sim::Ray back{right_centre, to_x / distance};
      p.nonoccluded.at<std::uint8_t>(v, u) = sim::any_hit(scene, back, distance - 0.005) ? 0 : 1;
    }
  return p;
}

}  // namespace osr::eval
