#include "osr/geometry/transform.hpp"

#include <gtest/gtest.h>

#include "osr/geometry/geometry_test_util.hpp"

namespace osr::geometry {
namespace {

constexpr double kRoundTrip = 1e-12;

TEST(TransformTest, InverseRoundTripsOverRandomPoses) {
  std::mt19937_64 rng(20261211);
  for (int i = 0; i < 1000; ++i) {
    const Transform h = testing::random_transform(rng);
    EXPECT_TRUE((h * inverse(h)).matrix().isApprox(Eigen::Matrix4d::Identity(), kRoundTrip));
    EXPECT_TRUE((inverse(h) * h).matrix().isApprox(Eigen::Matrix4d::Identity(), kRoundTrip));
    // Eq. 5 agrees with a general 4×4 inverse.
    EXPECT_TRUE(inverse(h).matrix().isApprox(h.matrix().inverse(), 1e-10));
    const Eigen::Vector3d p = testing::random_point(rng);
    EXPECT_TRUE(transform_point(inverse(h), transform_point(h, p)).isApprox(p, 1e-10));
  }
}

TEST(TransformTest, HomogeneousMatrixHasEq1Layout) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  const Transform h = make_transform(r, Eigen::Vector3d(1, 2, 3));
  Eigen::Matrix4d expected = Eigen::Matrix4d::Identity();
  expected.block<3, 1>(0, 3) << 1, 2, 3;
  EXPECT_TRUE(h.matrix().isApprox(expected));
}

TEST(TransformTest, CompositionAppliesRightmostFirst) {
  std::mt19937_64 rng(7);
  for (int i = 0; i < 100; ++i) {
    const Transform a_from_b = testing::random_transform(rng);
    const Transform b_from_c = testing::random_transform(rng);
    const Eigen::Vector3d p_c = testing::random_point(rng);
    const Eigen::Vector3d via_b = transform_point(a_from_b, transform_point(b_from_c, p_c));
    EXPECT_TRUE(transform_point(a_from_b * b_from_c, p_c).isApprox(via_b, 1e-10));
  }
  // A translation then a rotation differs from the rotation then the translation.
  const Transform rotate = make_transform(rotation_z(1.0), Eigen::Vector3d::Zero());
  const Transform shift = make_transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d(1, 0, 0));
  EXPECT_FALSE((rotate * shift).isApprox(shift * rotate, 1e-3));
}

TEST(TransformTest, IsRigidRejectsScalingAndReflection) {
  EXPECT_TRUE(is_rigid(rotation_zyx(0.1, 0.2, 0.3)));
  EXPECT_FALSE(is_rigid(2.0 * Eigen::Matrix3d::Identity()));
  EXPECT_FALSE(is_rigid(Eigen::Vector3d(1, 1, -1).asDiagonal()));
}

}  // namespace
}  // namespace osr::geometry
