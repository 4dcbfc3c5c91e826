#include "osr/geometry/rotation.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <cmath>
#include <numbers>

#include "osr/core/units.hpp"

namespace osr::geometry {
namespace {

constexpr double kExact = 1e-12;

TEST(RotationTest, ElementaryRotationsTurnAxesTheRightWay) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY(),
                        z = Eigen::Vector3d::UnitZ();
  EXPECT_TRUE((rotation_z(90 * kDeg) * x).isApprox(y, kExact));   // pan left
  EXPECT_TRUE((rotation_x(90 * kDeg) * y).isApprox(z, kExact));   // roll
  EXPECT_TRUE((rotation_y(90 * kDeg) * x).isApprox(-z, kExact));  // tilt: nose down
}

TEST(RotationTest, ZyxMatchesHandComputedMatrices) {
  // α = 30°, β = 0, γ = 0: plain pan.
  Eigen::Matrix3d pan;
  const double c = std::sqrt(3.0) / 2.0, s = 0.5;
  pan << c, -s, 0, s, c, 0, 0, 0, 1;
  EXPECT_TRUE(rotation_zyx(30 * kDeg, 0, 0).isApprox(pan, kExact));

  // α = 90°, β = 90°, γ = 0, multiplied out by hand: R_Z(90)·R_Y(90).
  Eigen::Matrix3d pan_tilt;
  pan_tilt << 0, -1, 0,  //
      0, 0, 1,           //
      -1, 0, 0;
  EXPECT_TRUE(rotation_zyx(90 * kDeg, 90 * kDeg, 0).isApprox(pan_tilt, kExact));

  // α = 0, β = 90°, γ = 90°: R_Y(90)·R_X(90).
  Eigen::Matrix3d tilt_roll;
  tilt_roll << 0, 1, 0,  //
      0, 0, -1,          //
      -1, 0, 0;
  EXPECT_TRUE(rotation_zyx(0, 90 * kDeg, 90 * kDeg).isApprox(tilt_roll, kExact));
}

TEST(RotationTest, OrderIsZThenYThenX) {
  const double a = 0.3, b = -0.4, g = 0.7;
  EXPECT_TRUE(
      rotation_zyx(a, b, g).isApprox(rotation_z(a) * rotation_y(b) * rotation_x(g), kExact));
  EXPECT_FALSE(rotation_zyx(a, b, g).isApprox(rotation_x(g) * rotation_y(b) * rotation_z(a), 1e-3));
}

TEST(RotationTest, BodyFromOpticalMapsOpticalAxisToForward) {
  const Eigen::Matrix3d r = body_from_optical();
  EXPECT_TRUE((r * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX(), kExact));
  EXPECT_TRUE((r * Eigen::Vector3d::UnitX()).isApprox(-Eigen::Vector3d::UnitY(), kExact));
  EXPECT_TRUE((r * Eigen::Vector3d::UnitY()).isApprox(-Eigen::Vector3d::UnitZ(), kExact));
  EXPECT_NEAR(r.determinant(), 1.0, kExact);
}

}  // namespace
}  // namespace osr::geometry
