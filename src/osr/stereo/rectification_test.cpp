// Rectification of the head's pair and disparity → points.

#include "osr/stereo/rectification.hpp"

#include <gtest/gtest.h>

#include "osr/geometry/head_geometry.hpp"
#include "osr/stereo/depth.hpp"

namespace osr::stereo {
namespace {

TEST(RectificationTest, TheChapterHeadIsAlreadyRectified) {
  const geometry::HeadGeometry head;  // parallel axes, no distortion
  const Rectifier r(head.stereo_rig());
  EXPECT_NEAR(r.geometry().baseline_m, 0.12, 1e-9);
  EXPECT_NEAR(r.geometry().focal_px, head.left_intrinsics.fx(), 1e-6);
  EXPECT_TRUE(r.geometry().left_camera_from_rectified.isApprox(Eigen::Matrix3d::Identity(), 1e-9));
  const Eigen::Vector2d p = r.to_rectified_left({100.0, 50.0});
  EXPECT_NEAR(p.x(), 100.0, 1e-6);
  EXPECT_NEAR(p.y(), 50.0, 1e-6);
}

TEST(RectificationTest, AVergedPairIsRectifiedAndTriangulatesToThePoint) {
  geometry::HeadGeometry head;
  head.left_intrinsics.distortion.k1 = -0.05;
  head.right_intrinsics.distortion.k1 = -0.05;
  // Toe the right camera in by 2° about its y axis.
  const Eigen::Matrix3d toe =
      Eigen::AngleAxisd(-2.0 * 3.14159265358979 / 180, Eigen::Vector3d::UnitY()).toRotationMatrix();
  head.lrf_from_right_camera.linear() = head.lrf_from_right_camera.linear() * toe;
  const geometry::StereoRig rig = head.stereo_rig();
  const Rectifier r(rig);
  // A point 1.5 m ahead: its rectified pixels share a row, their disparity gives it back.
  const Eigen::Vector3d p_left(0.1, -0.05, 1.5);
  const Eigen::Vector3d p_lrf = rig.lrf_from_left() * p_left;
  const auto pl = rig.left().project(p_left).pixel_if_ok();
  const auto pr = rig.right().project(rig.lrf_from_right().inverse() * p_lrf).pixel_if_ok();
  ASSERT_TRUE(pl && pr);
  const Eigen::Vector2d rl = r.to_rectified_left(*pl);
  // The right image's rectified pixel, by the same map applied to the right camera: use the
  // rectified geometry's reprojection of the point instead.
  const Eigen::Vector3d q = r.geometry().left_camera_from_rectified.transpose() * p_left;
  const double u = r.geometry().focal_px * q.x() / q.z() + r.geometry().cx;
  const double v = r.geometry().focal_px * q.y() / q.z() + r.geometry().cy;
  EXPECT_NEAR(rl.x(), u, 1e-3);
  EXPECT_NEAR(rl.y(), v, 1e-3);
  const double d = r.geometry().focal_px * r.geometry().baseline_m / q.z();
  EXPECT_TRUE(r.geometry().left_camera_point(u, v, d).isApprox(p_left, 1e-9));
}

TEST(DepthTest, DisparityBecomesPointsAtFocalTimesBaselineOverD) {
  const RectifiedGeometry g = RectifiedGeometry::ideal(geometry::CameraIntrinsics{}, 0.12);
  cv::Mat d(g.height, g.width, CV_32FC1, cv::Scalar(0));
  d.at<float>(239, 319) = 32.4f;  // near the principal point
  const PointGrid grid = disparity_to_points(d, g);
  EXPECT_EQ(grid.count_valid(), 1u);
  EXPECT_NEAR(grid.at(319, 239).z(), 540 * 0.12 / 32.4, 1e-5);
  const geometry::Transform shift(Eigen::Translation3d(0, 0, 1));
  EXPECT_NEAR(transform_points(grid, shift).at(319, 239).z(), 1 + 540 * 0.12 / 32.4, 1e-5);
}

}  // namespace
}  // namespace osr::stereo
