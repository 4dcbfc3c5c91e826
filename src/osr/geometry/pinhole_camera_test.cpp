#include "osr/geometry/pinhole_camera.hpp"

#include <gtest/gtest.h>

namespace osr::geometry {
namespace {

CameraIntrinsics default_intrinsics() { return CameraIntrinsics{}; }  // f_x = 540 px

TEST(PinholeCameraTest, PointOnOpticalAxisLandsOnPrincipalPoint) {
  const PinholeCamera camera(default_intrinsics());
  for (double z : {0.1, 1.0, 37.0}) {
    const Projection p = camera.project({0, 0, z});
    ASSERT_TRUE(p.ok());
    EXPECT_DOUBLE_EQ(p.pixel.x(), 319.5);
    EXPECT_DOUBLE_EQ(p.pixel.y(), 239.5);
  }
}

TEST(PinholeCameraTest, ProjectionMatchesHandComputedPixels) {
  // f = 4 mm, s = 135 000 px/m → f_x = 540 px. Point (0.2, −0.1, 2.0) m:
  // screen = f·(0.1, −0.05) = (0.4 mm, −0.2 mm); pixel = (540·0.1 + 319.5, 540·(−0.05) + 239.5).
  const PinholeCamera camera(default_intrinsics());
  const Projection p = camera.project({0.2, -0.1, 2.0});
  ASSERT_TRUE(p.ok());
  EXPECT_NEAR(p.screen.x(), 0.0004, 1e-15);
  EXPECT_NEAR(p.screen.y(), -0.0002, 1e-15);
  EXPECT_NEAR(p.pixel.x(), 373.5, 1e-9);
  EXPECT_NEAR(p.pixel.y(), 212.5, 1e-9);
}

TEST(PinholeCameraTest, ScaledCameraSeesTheSamePointAtTheScaledPixel) {
  // Half the width: pixel edges map to pixel edges, so a pixel (u, v) becomes
  // ((u + 0.5)/2 − 0.5, (v + 0.5)/2 − 0.5), and the frame's corners stay its corners.
  const PinholeCamera full(default_intrinsics());
  const CameraIntrinsics half_intrinsics = scaled_to_width(default_intrinsics(), 320);
  EXPECT_EQ(half_intrinsics.height, 240);
  EXPECT_DOUBLE_EQ(half_intrinsics.cx, 159.5);
  EXPECT_DOUBLE_EQ(half_intrinsics.cy, 119.5);
  const PinholeCamera half(half_intrinsics);
  for (const Eigen::Vector3d& p :
       {Eigen::Vector3d(0.2, -0.1, 2.0), Eigen::Vector3d(-0.3, 0.2, 1.1)}) {
    const Projection a = full.project(p), b = half.project(p);
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_NEAR(b.pixel.x(), (a.pixel.x() + 0.5) / 2 - 0.5, 1e-9);
    EXPECT_NEAR(b.pixel.y(), (a.pixel.y() + 0.5) / 2 - 0.5, 1e-9);
  }
}

TEST(PinholeCameraTest, BehindAndOutsideAreReportedNotGuessed) {
  const PinholeCamera camera(default_intrinsics());
  EXPECT_EQ(camera.project({0, 0, -1}).status, ProjectionStatus::kBehindCamera);
  EXPECT_EQ(camera.project({0, 0, 0}).status, ProjectionStatus::kBehindCamera);
  EXPECT_EQ(camera.project({0, 0, std::nan("")}).status, ProjectionStatus::kBehindCamera);
  EXPECT_EQ(camera.project({2, 0, 1}).status, ProjectionStatus::kOutsideImage);
  EXPECT_FALSE(camera.project({2, 0, 1}).pixel_if_ok());
  // The last pixel column is inside; half a pixel further is not.
  EXPECT_TRUE(camera.inside_image({639.49, 479.49}));
  EXPECT_FALSE(camera.inside_image({639.5, 0}));
}

TEST(PinholeCameraTest, BackProjectionInvertsProjection) {
  CameraIntrinsics intrinsics = default_intrinsics();
  intrinsics.distortion = {-0.25, 0.07, 0.001, -0.001, 0.0};
  const PinholeCamera camera(intrinsics);
  for (double x = -0.5; x <= 0.5; x += 0.1) {
    for (double y = -0.3; y <= 0.3; y += 0.1) {
      const Eigen::Vector3d p(x, y, 1.5);
      const Projection proj = camera.project(p);
      ASSERT_TRUE(proj.ok());
      const auto ray = camera.back_project(proj.pixel);
      ASSERT_TRUE(ray);
      EXPECT_LT((*ray - p.normalized()).norm(), 1e-10);
    }
  }
}

TEST(PinholeCameraTest, PointsBeyondTheLensFoldHaveNoPixel) {
  CameraIntrinsics intrinsics = default_intrinsics();
  intrinsics.distortion = {-0.4, 0.0, 0.0, 0.0, 0.0};  // folds at r = 0.913
  const PinholeCamera camera(intrinsics);
  // At r = 3 the polynomial maps the point back near the image centre: a wrong pixel.
  const Projection p = camera.project({3.0, 0.0, 1.0});
  EXPECT_EQ(p.status, ProjectionStatus::kOutsideImage);
}

TEST(PinholeCameraTest, ValidateRejectsNonPositiveFocalLength) {
  CameraIntrinsics intrinsics = default_intrinsics();
  intrinsics.focal_length = -0.004;
  EXPECT_NE(intrinsics.validate(), "");
  EXPECT_EQ(default_intrinsics().validate(), "");
}

}  // namespace
}  // namespace osr::geometry
