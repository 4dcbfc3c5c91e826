#include "osr/geometry/stereo_rig.hpp"

#include <gtest/gtest.h>

#include <random>

#include "osr/geometry/head_geometry.hpp"
#include "osr/geometry/rotation.hpp"

namespace osr::geometry {
namespace {

TEST(StereoRigTest, DisparityOfIdealRigIsFocalTimesBaselineOverDepth) {
  const HeadGeometry head;  // the chapter's rig: parallel axes, b = 0.12 m
  const StereoRig rig = head.stereo_rig();
  EXPECT_NEAR(rig.baseline(), 0.12, 1e-12);
  const double fb = head.left_intrinsics.fx() * rig.baseline();
  for (double depth : {0.5, 1.0, 2.0, 4.0}) {
    for (double lateral : {-0.15 * depth, 0.0, 0.1 * depth}) {
      const HeadPoint p = locate_lrf_point(head, {}, Eigen::Vector3d(depth, lateral, 0.05));
      ASSERT_TRUE(p.left.ok() && p.right.ok());
      EXPECT_NEAR(p.left.pixel.x() - p.right.pixel.x(), fb / depth, 1e-9);
      EXPECT_NEAR(p.left.pixel.y(), p.right.pixel.y(), 1e-9);  // rectified by design
    }
  }
}

TEST(StereoRigTest, TriangulationRecoversProjectedPoints) {
  HeadGeometry head;
  // A verged, slightly rolled, distorted rig: any pose is allowed.
  head.lrf_from_left_camera =
      make_transform(rotation_z(-0.05) * body_from_optical(), Eigen::Vector3d(0.01, 0.1, 0.03));
  head.lrf_from_right_camera = make_transform(rotation_zyx(0.04, 0.0, 0.02) * body_from_optical(),
                                              Eigen::Vector3d(0.0, -0.09, 0.03));
  head.left_intrinsics.distortion = {-0.2, 0.05, 0.0, 0.0, 0.0};
  const StereoRig rig = head.stereo_rig();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> depth(0.5, 3.0), lateral(-0.4, 0.4);
  int checked = 0;
  for (int i = 0; i < 300; ++i) {
    const Eigen::Vector3d p_lrf(depth(rng), lateral(rng), lateral(rng) / 2.0);
    const HeadPoint p = locate_lrf_point(head, {}, p_lrf);
    if (!p.left.ok() || !p.right.ok()) continue;
    const auto t = rig.triangulate(p.left.pixel, p.right.pixel);
    ASSERT_TRUE(t);
    EXPECT_LT((t->p_lrf - p_lrf).norm(), 1e-8);
    EXPECT_LT(t->ray_gap, 1e-8);
    ++checked;
  }
  EXPECT_GT(checked, 100);
}

TEST(StereoRigTest, ParallelRaysGiveNoPoint) {
  const StereoRig rig = HeadGeometry{}.stereo_rig();
  // Zero disparity: the point is at infinity.
  EXPECT_FALSE(rig.triangulate({300, 200}, {300, 200}));
  // Negative disparity: behind the cameras.
  EXPECT_FALSE(rig.triangulate({300, 200}, {310, 200}));
}

}  // namespace
}  // namespace osr::geometry
