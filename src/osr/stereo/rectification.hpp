#pragma once
// Rectification of the head's camera pair from its calibration (OpenCV stereoRectify,
// initUndistortRectifyMap once, remap per frame), and the rectified pinhole geometry that
// turns a disparity into depth: Z = f·B/d, x_right = x_left − d.

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "osr/geometry/stereo_rig.hpp"

namespace osr::stereo {

// The rectified left camera: pixel (u, v) with disparity d is the point
// Z = f·B/d, X = (u − cx)·Z/f, Y = (v − cy)·Z/f in the rectified frame, and
// left_camera_from_rectified·(X, Y, Z) in Σcl.
struct RectifiedGeometry {
  int width = 0, height = 0;
  double focal_px = 0;    // f, pixels
  double cx = 0, cy = 0;  // principal point of both rectified images, pixels
  double baseline_m = 0;  // B, metres
  Eigen::Matrix3d left_camera_from_rectified = Eigen::Matrix3d::Identity();

  // The ideal pinhole pair already rectified: the left camera's intrinsics and the baseline.
  static RectifiedGeometry ideal(const geometry::CameraIntrinsics& left, double baseline_m);
  // The point in Σcl of rectified pixel (u, v) at disparity d > 0.
  Eigen::Vector3d left_camera_point(double u, double v, double d) const;
};

struct RectifiedPair {
  cv::Mat left, right;  // the inputs' type, the calibration's size
};

class Rectifier {
 public:
  // Builds the maps from the rig's intrinsics (with lens distortion) and the cameras' relative
  // pose. Throws osr::ContractViolation when the cameras differ in size or the right camera
  // does not sit to the right of the left one (a horizontal pair is needed).
  explicit Rectifier(const geometry::StereoRig& rig);

  const RectifiedGeometry& geometry() const { return geometry_; }
  // Remaps a pair of the calibration's size. Throws osr::ContractViolation otherwise.
  RectifiedPair rectify(const cv::Mat& left, const cv::Mat& right) const;
  // Where an original left-image pixel lands in the rectified left image.
  Eigen::Vector2d to_rectified_left(const Eigen::Vector2d& pixel) const;

 private:
  RectifiedGeometry geometry_;
  cv::Mat left_map_x_, left_map_y_, right_map_x_, right_map_y_;
  cv::Mat k_left_, dist_left_, r_left_, p_left_;
};

}  // namespace osr::stereo
