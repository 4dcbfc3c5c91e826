#include "osr/geometry/pinhole_camera.hpp"

#include <algorithm>
#include <cmath>

#include "osr/core/error.hpp"

namespace osr::geometry {

CameraIntrinsics scaled_to_width(const CameraIntrinsics& in, int width) {
  const double s = static_cast<double>(width) / in.width;
  CameraIntrinsics out = in;
  out.width = width;
  out.height = std::max(1, static_cast<int>(std::lround(in.height * s)));
  out.scale_x *= s;
  out.scale_y *= s;
  out.cx = (in.cx + 0.5) * s - 0.5;
  out.cy = (in.cy + 0.5) * s - 0.5;
  return out;
}

std::string CameraIntrinsics::validate() const {
  if (width <= 0 || height <= 0) return "image size must be positive";
  if (!(focal_length > 0) || !std::isfinite(focal_length)) return "focal length must be > 0";
  if (!(scale_x > 0) || !(scale_y > 0) || !std::isfinite(scale_x) || !std::isfinite(scale_y))
    return "focal lengths in pixels (fx, fy) must be > 0";
  if (!std::isfinite(cx) || !std::isfinite(cy)) return "principal point must be finite";
  return {};
}

std::optional<Eigen::Vector2d> Projection::pixel_if_ok() const {
  if (!ok()) return std::nullopt;
  return pixel;
}

const char* to_string(ProjectionStatus status) {
  switch (status) {
    case ProjectionStatus::kOk:
      return "ok";
    case ProjectionStatus::kBehindCamera:
      return "behind_camera";
    case ProjectionStatus::kOutsideImage:
      return "outside_image";
  }
  return "unknown";
}

PinholeCamera::PinholeCamera(const CameraIntrinsics& intrinsics)
    : intrinsics_(intrinsics), max_ideal_radius_(intrinsics.distortion.max_monotonic_radius()) {
  require_valid(intrinsics_, "PinholeCamera");
}

Projection PinholeCamera::project_unbounded(const Eigen::Vector3d& p_camera) const {
  Projection out;
  if (!(p_camera.z() > 0.0)) return out;  // also rejects NaN
  const Eigen::Vector2d normalised = p_camera.head<2>() / p_camera.z();
  out.screen = intrinsics_.focal_length * normalised;  // Eq. 9
  const Eigen::Vector2d distorted = intrinsics_.distortion.distort(normalised);
  out.pixel = {intrinsics_.fx() * distorted.x() + intrinsics_.cx,  // Eq. 10
               intrinsics_.fy() * distorted.y() + intrinsics_.cy};
  out.status = ProjectionStatus::kOk;
  if (normalised.norm() > max_ideal_radius_) out.status = ProjectionStatus::kOutsideImage;
  return out;
}

Projection PinholeCamera::project(const Eigen::Vector3d& p_camera) const {
  Projection out = project_unbounded(p_camera);
  if (out.status == ProjectionStatus::kOk && !inside_image(out.pixel))
    out.status = ProjectionStatus::kOutsideImage;
  return out;
}

std::optional<Eigen::Vector3d> PinholeCamera::back_project(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector2d distorted{(pixel.x() - intrinsics_.cx) / intrinsics_.fx(),
                                  (pixel.y() - intrinsics_.cy) / intrinsics_.fy()};
  const auto ideal = intrinsics_.distortion.undistort(distorted);
  if (!ideal || ideal->norm() > max_ideal_radius_) return std::nullopt;
  return Eigen::Vector3d(ideal->x(), ideal->y(), 1.0).normalized();
}

bool PinholeCamera::inside_image(const Eigen::Vector2d& pixel) const {
  return pixel.x() >= -0.5 && pixel.x() < intrinsics_.width - 0.5 && pixel.y() >= -0.5 &&
         pixel.y() < intrinsics_.height - 0.5;
}

}  // namespace osr::geometry
