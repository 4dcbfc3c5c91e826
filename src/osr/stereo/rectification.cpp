#include "osr/stereo/rectification.hpp"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "osr/core/error.hpp"

namespace osr::stereo {
namespace {

cv::Mat camera_matrix(const geometry::CameraIntrinsics& k) {
  return (cv::Mat_<double>(3, 3) << k.fx(), 0, k.cx, 0, k.fy(), k.cy, 0, 0, 1);
}

cv::Mat distortion(const geometry::CameraIntrinsics& k) {
  const auto& d = k.distortion;
  return (cv::Mat_<double>(1, 5) << d.k1, d.k2, d.p1, d.p2, d.k3);
}

}  // namespace

RectifiedGeometry RectifiedGeometry::ideal(const geometry::CameraIntrinsics& left,
                                           double baseline_m) {
  RectifiedGeometry g;
  g.width = left.width;
  g.height = left.height;
  g.focal_px = left.fx();
  g.cx = left.cx;
  g.cy = left.cy;
  g.baseline_m = baseline_m;
  return g;
}

Eigen::Vector3d RectifiedGeometry::left_camera_point(double u, double v, double d) const {
  const double z = focal_px * baseline_m / d;
  return left_camera_from_rectified *
         Eigen::Vector3d((u - cx) * z / focal_px, (v - cy) * z / focal_px, z);
}

Rectifier::Rectifier(const geometry::StereoRig& rig) {
  const auto& kl = rig.left().intrinsics();
  const auto& kr = rig.right().intrinsics();
  OSR_CHECK(kl.width == kr.width && kl.height == kr.height,
            "Rectifier: the two cameras must have one image size");
  // X_right = R·X_left + T, from the cameras' poses in Σl.
  const geometry::Transform right_from_left = rig.lrf_from_right().inverse() * rig.lrf_from_left();
  cv::Mat r(3, 3, CV_64F), t(3, 1, CV_64F);
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) r.at<double>(i, j) = right_from_left.linear()(i, j);
    t.at<double>(i) = right_from_left.translation()(i);
  }
  const cv::Size size(kl.width, kl.height);
  k_left_ = camera_matrix(kl);
  dist_left_ = distortion(kl);
  const cv::Mat k_right = camera_matrix(kr), dist_right = distortion(kr);
  cv::Mat r_right, p_right, q;
  cv::stereoRectify(k_left_, dist_left_, k_right, dist_right, size, r, t, r_left_, r_right, p_left_,
                    p_right, q, cv::CALIB_ZERO_DISPARITY, 0.0, size);
  // A horizontal pair with the right camera at +x: P2(0, 3) = −f·B < 0.
  const double fb = -p_right.at<double>(0, 3);
  OSR_CHECK(fb > 0 && std::abs(p_right.at<double>(1, 3)) < 1e-6 * fb,
            "Rectifier: the right camera must sit to the right of the left one");
  geometry_.width = kl.width;
  geometry_.height = kl.height;
  geometry_.focal_px = p_left_.at<double>(0, 0);
  geometry_.cx = p_left_.at<double>(0, 2);
  geometry_.cy = p_left_.at<double>(1, 2);
  geometry_.baseline_m = fb / geometry_.focal_px;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)  // R1 maps Σcl to the rectified frame; its transpose back
      geometry_.left_camera_from_rectified(i, j) = r_left_.at<double>(j, i);
  cv::initUndistortRectifyMap(k_left_, dist_left_, r_left_, p_left_, size, CV_32FC1, left_map_x_,
                              left_map_y_);
  cv::initUndistortRectifyMap(k_right, dist_right, r_right, p_right, size, CV_32FC1, right_map_x_,
                              right_map_y_);
}

RectifiedPair Rectifier::rectify(const cv::Mat& left, const cv::Mat& right) const {
  const cv::Size size(geometry_.width, geometry_.height);
  OSR_CHECK(left.size() == size && right.size() == size,
            "Rectifier::rectify: the images must have the calibration's size");
  RectifiedPair out;
  cv::remap(left, out.left, left_map_x_, left_map_y_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  cv::remap(right, out.right, right_map_x_, right_map_y_, cv::INTER_LINEAR, cv::BORDER_CONSTANT);
  return out;
}

Eigen::Vector2d Rectifier::to_rectified_left(const Eigen::Vector2d& pixel) const {
  std::vector<cv::Point2d> in{{pixel.x(), pixel.y()}}, out;
  cv::undistortPoints(in, out, k_left_, dist_left_, r_left_, p_left_);
  return {out[0].x, out[0].y};
}

}  // namespace osr::stereo
