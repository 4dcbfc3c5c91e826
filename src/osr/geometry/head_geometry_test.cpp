#include "osr/geometry/head_geometry.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "osr/core/units.hpp"

namespace osr::geometry {
namespace {

TEST(HeadGeometryTest, ChapterDesignHasSymmetricCamerasParallelToScanPlane) {
  const HeadGeometry head;
  EXPECT_TRUE(head.lrf_from_left_camera.translation().isApprox(
      -head.lrf_from_right_camera.translation()));              // p^l_cl = −p^l_cr
  EXPECT_GT(head.lrf_from_left_camera.translation().y(), 0.0);  // left at +y
  // Both optical axes are the LRF's forward axis: parallel to the scan plane z = 0.
  const Eigen::Vector3d axis = head.lrf_from_left_camera.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_TRUE(axis.isApprox(Eigen::Vector3d::UnitX()));
}

TEST(HeadGeometryTest, LrfPointMapsToHandComputedPixels) {
  // Default head: pivot 0.40 m above Σr's origin, zero angles, f_x = 540, c = (319.5, 239.5),
  // cameras at y = ±0.06. LRF point (1, 0, 0): Σr (1, 0, 0.4); Σcl (0.06, 0, 1) → u = 319.5 +
  // 540·0.06 = 351.9; Σcr (−0.06, 0, 1) → u = 287.1; v = 239.5 (the scan plane holds both
  // optical centres, so every LRF point lands on the principal row).
  const HeadGeometry head;
  const HeadPoint p = locate_lrf_point(head, {}, {1.0, 0.0, 0.0});
  EXPECT_TRUE(p.robot.isApprox(Eigen::Vector3d(1.0, 0.0, 0.4)));
  EXPECT_TRUE(p.left_camera.isApprox(Eigen::Vector3d(0.06, 0.0, 1.0)));
  ASSERT_TRUE(p.left.ok() && p.right.ok());
  EXPECT_NEAR(p.left.pixel.x(), 351.9, 1e-9);
  EXPECT_NEAR(p.right.pixel.x(), 287.1, 1e-9);
  EXPECT_NEAR(p.left.pixel.y(), 239.5, 1e-9);
  // A point 0.1 m above the scan plane at 2 m: v = 239.5 − 540·0.05 = 212.5.
  const HeadPoint above = locate_lrf_point(head, {}, {2.0, 0.0, 0.1});
  EXPECT_NEAR(above.left.pixel.y(), 212.5, 1e-9);
}

TEST(HeadGeometryTest, TiltMovesCamerasWithTheLrf) {
  const HeadGeometry head;
  const MotorAngles tilted{0.0, 30 * kDeg, 0.0};
  // A floor point straight ahead of the tilted head, on its optical axis, is the centre pixel.
  const double h = head.kinematics.pivot_in_robot.z();
  const Eigen::Vector3d floor_point(h / std::tan(30 * kDeg), 0.06, 0.0);
  const HeadPoint p = locate_robot_point(head, tilted, floor_point);
  ASSERT_TRUE(p.left.ok());
  EXPECT_NEAR(p.left.pixel.x(), 319.5, 1e-9);
  EXPECT_NEAR(p.left.pixel.y(), 239.5, 1e-9);
  // Round trip Σr → Σl → Σr.
  EXPECT_TRUE((head.kinematics.robot_from_lrf(tilted) * p.lrf).isApprox(floor_point, 1e-12));
  // H^r_cl = H^r_l H^l_cl (Eq. 7).
  EXPECT_TRUE((head.robot_from_left_camera(tilted) * p.left_camera).isApprox(floor_point, 1e-12));
}

TEST(HeadGeometryTest, PointBehindTheHeadHasNoPixel) {
  const HeadPoint p = locate_lrf_point(HeadGeometry{}, {}, {-1.0, 0.0, 0.0});
  EXPECT_EQ(p.left.status, ProjectionStatus::kBehindCamera);
  EXPECT_EQ(p.right.status, ProjectionStatus::kBehindCamera);
}

}  // namespace
}  // namespace osr::geometry
