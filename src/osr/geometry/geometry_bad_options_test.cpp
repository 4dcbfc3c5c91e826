// The public entry points of `geometry` that take a validated struct: bad intrinsics or a bad
// head are an osr::InvalidOptions, a non-rigid rotation an osr::ContractViolation
// (docs/errors.md).

#include <gtest/gtest.h>

#include <limits>

#include "osr/core/error.hpp"
#include "osr/geometry/head_geometry.hpp"
#include "osr/geometry/pinhole_camera.hpp"
#include "osr/geometry/stereo_rig.hpp"
#include "osr/geometry/transform.hpp"

namespace osr::geometry {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(GeometryBadOptionsTest, PinholeCameraWithBadIntrinsicsIsInvalidOptions) {
  CameraIntrinsics in;
  in.width = 0;
  EXPECT_THROW(PinholeCamera{in}, InvalidOptions);
  in = {};
  in.focal_length = kNaN;
  EXPECT_THROW(PinholeCamera{in}, InvalidOptions);
  in = {};
  in.scale_y = -1;
  EXPECT_THROW(PinholeCamera{in}, InvalidOptions);
  EXPECT_NO_THROW(PinholeCamera{CameraIntrinsics{}});
}

TEST(GeometryBadOptionsTest, StereoRigWithBadIntrinsicsIsInvalidOptions) {
  CameraIntrinsics bad;
  bad.cx = kNaN;
  const HeadGeometry head;
  EXPECT_THROW(
      StereoRig(head.left_intrinsics, bad, head.lrf_from_left_camera, head.lrf_from_right_camera),
      InvalidOptions);
}

TEST(GeometryBadOptionsTest, LocatingAPointWithABadHeadIsInvalidOptions) {
  HeadGeometry head;
  head.kinematics.tilt.gear_ratio = 0;
  EXPECT_THROW(locate_lrf_point(head, {}, Eigen::Vector3d(1, 0, 0)), InvalidOptions);
  EXPECT_THROW(locate_robot_point(head, {}, Eigen::Vector3d(1, 0, 0)), InvalidOptions);
  head = {};
  head.right_intrinsics.height = -1;
  EXPECT_THROW(locate_lrf_point(head, {}, Eigen::Vector3d(1, 0, 0)), InvalidOptions);
  head = {};
  head.kinematics.pivot_in_robot.x() = kNaN;
  EXPECT_THROW(locate_lrf_point(head, {}, Eigen::Vector3d(1, 0, 0)), InvalidOptions);
}

TEST(GeometryBadOptionsTest, ANonRigidRotationIsAContractViolation) {
  EXPECT_THROW(make_transform(2.0 * Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()),
               ContractViolation);
  EXPECT_NO_THROW(make_transform(Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()));
}

}  // namespace
}  // namespace osr::geometry
