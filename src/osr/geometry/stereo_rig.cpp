#include "osr/geometry/stereo_rig.hpp"

#include <cmath>

namespace osr::geometry {

StereoRig::StereoRig(const CameraIntrinsics& left, const CameraIntrinsics& right,
                     const Transform& lrf_from_left, const Transform& lrf_from_right)
    : left_(left), right_(right), lrf_from_left_(lrf_from_left), lrf_from_right_(lrf_from_right) {}

double StereoRig::baseline() const {
  return (lrf_from_left_.translation() - lrf_from_right_.translation()).norm();
}

std::optional<Triangulation> StereoRig::triangulate(const Eigen::Vector2d& pixel_left,
                                                    const Eigen::Vector2d& pixel_right) const {
  const auto ray_left = left_.back_project(pixel_left);
  const auto ray_right = right_.back_project(pixel_right);
  if (!ray_left || !ray_right) return std::nullopt;
  // Rays o + t·d in Σl; closest points by the normal equations of min |o1 + s d1 − o2 − t d2|.
  const Eigen::Vector3d o1 = lrf_from_left_.translation();
  const Eigen::Vector3d o2 = lrf_from_right_.translation();
  const Eigen::Vector3d d1 = lrf_from_left_.linear() * *ray_left;
  const Eigen::Vector3d d2 = lrf_from_right_.linear() * *ray_right;
  const Eigen::Vector3d w = o1 - o2;
  const double b = d1.dot(d2);
  const double denominator = 1.0 - b * b;  // d1, d2 are unit vectors
  constexpr double kParallel = 1e-12;
  if (denominator < kParallel) return std::nullopt;
  const double s = (b * d2.dot(w) - d1.dot(w)) / denominator;
  const double t = (d2.dot(w) - b * d1.dot(w)) / denominator;
  if (s <= 0.0 || t <= 0.0) return std::nullopt;
  const Eigen::Vector3d q1 = o1 + s * d1;
  const Eigen::Vector3d q2 = o2 + t * d2;
  return Triangulation{0.5 * (q1 + q2), (q1 - q2).norm()};
}

}  // namespace osr::geometry
