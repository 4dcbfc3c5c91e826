#include "osr/cloud/psf.hpp"

#include <gtest/gtest.h>

#include "osr/cloud/cloud_test_util.hpp"

namespace osr::cloud {
namespace {

using testing::angle_deg;
using testing::kDeg;

// Issue 6 tolerances: the plane to 0.5° and 5 mm.
constexpr double kPlaneAngleTolDeg = 0.5;
constexpr double kPlaneOffsetTol = 0.005;

struct Attitude {
  const char* name;
  double tilt_deg;
  Eigen::Vector3d about;
};

class PsfAttitudeTest : public ::testing::TestWithParam<Attitude> {};

TEST_P(PsfAttitudeTest, FindsTiltedFloorUnderUrgNoise) {
  const Attitude a = GetParam();
  SyntheticScene scene;
  scene.planes.push_back(testing::tilted_floor(a.tilt_deg * kDeg, a.about));
  scene.cylinders.push_back(lying_bottle(scene.planes[0], {1.0, 0.1, 0}, 0.4, 0.035, 0.22));
  const PointGrid grid = testing::render(scene, 11);
  PsfOptions o;
  const PlaneSet found = find_planes_psf(grid, o);
  ASSERT_GE(found.planes.size(), 1u);
  const Plane& floor = found.planes[0];
  EXPECT_LT(angle_deg(floor.normal, scene.planes[0].normal), kPlaneAngleTolDeg) << a.name;
  EXPECT_LT(testing::offset_error(floor, scene.planes[0]), kPlaneOffsetTol) << a.name;
  const auto pr = testing::precision_recall(grid, floor, kLabelFloor);
  EXPECT_GT(pr.precision, 0.99) << a.name;
  EXPECT_GT(pr.recall, 0.95) << a.name;
}

INSTANTIATE_TEST_SUITE_P(Attitudes, PsfAttitudeTest,
                         ::testing::Values(Attitude{"level", 0.0, Eigen::Vector3d::UnitY()},
                                           Attitude{"tilted5", 5.0, Eigen::Vector3d(1, 1, 0)},
                                           Attitude{"tilted15", 15.0, Eigen::Vector3d::UnitY()},
                                           Attitude{"tilted15_roll", 15.0,
                                                    Eigen::Vector3d::UnitX()}));

}  // namespace
}  // namespace osr::cloud
