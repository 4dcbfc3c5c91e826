#pragma once
// Pinhole camera of the chapter (Eq. 8–10), with optional lens distortion.
//   camera frame (optical: z forward, x right, y down), metres
//   → screen Σs: f·(x/z, y/z), metres on the image plane (Eq. 9)
//   → pixel: (s_x·x_s + c_x, s_y·y_s + c_y) (Eq. 10); f·s_x is the usual f_x in pixels.
// Distortion acts on the normalised coordinates x_s/f between screen and pixel.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "osr/geometry/distortion.hpp"

namespace osr::geometry {

struct CameraIntrinsics {
  int width = 640;              // M, pixels
  int height = 480;             // N, pixels
  double focal_length = 0.004;  // f, metres
  double scale_x = 135000.0;    // s_x, pixels per metre on the sensor (7.4 µm pitch)
  double scale_y = 135000.0;    // s_y, pixels per metre on the sensor
  double cx = 319.5;            // principal point, pixels
  double cy = 239.5;            // principal point, pixels
  RadialTangential distortion;  // zero: the chapter's ideal pinhole

  double fx() const { return focal_length * scale_x; }  // pixels
  double fy() const { return focal_length * scale_y; }  // pixels
  std::string validate() const;
};

enum class ProjectionStatus {
  kOk,
  kBehindCamera,  // z ≤ 0 in the camera frame: no image at all
  kOutsideImage,  // in front, but its pixel falls outside the M×N image (or beyond the lens
                  // model's fold, where the pixel would be wrong)
};

struct Projection {
  ProjectionStatus status = ProjectionStatus::kBehindCamera;
  Eigen::Vector2d screen{0.0, 0.0};  // Σs, metres (Eq. 9); set unless kBehindCamera
  Eigen::Vector2d pixel{0.0, 0.0};   // (u, v) pixels (Eq. 10); meaningful only when kOk

  bool ok() const { return status == ProjectionStatus::kOk; }
  std::optional<Eigen::Vector2d> pixel_if_ok() const;
};

// The same camera with its image resampled to `width` pixels across (the aspect kept): the
// focal lengths in pixels scale, and the principal point with the pixel centres.
CameraIntrinsics scaled_to_width(const CameraIntrinsics& in, int width);

// "ok", "behind_camera", "outside_image".
const char* to_string(ProjectionStatus status);

class PinholeCamera {
 public:
  // Throws osr::InvalidOptions when intrinsics.validate() names a problem.
  explicit PinholeCamera(const CameraIntrinsics& intrinsics);

  const CameraIntrinsics& intrinsics() const { return intrinsics_; }

  // A point in the camera frame → its pixel, or why it has none. Pixel centres are at
  // integer coordinates; the image covers [−0.5, M−0.5) × [−0.5, N−0.5).
  Projection project(const Eigen::Vector3d& p_camera) const;
  // The same without the image-bounds check (status kOk or kBehindCamera only).
  Projection project_unbounded(const Eigen::Vector3d& p_camera) const;
  // A pixel → the unit ray through it in the camera frame (z > 0); nullopt when the lens
  // model cannot be inverted there.
  std::optional<Eigen::Vector3d> back_project(const Eigen::Vector2d& pixel) const;
  bool inside_image(const Eigen::Vector2d& pixel) const;

 private:
  CameraIntrinsics intrinsics_;
  double max_ideal_radius_;  // normalised radius beyond which distortion folds
};

}  // namespace osr::geometry
