#include "osr/cloud/scan_measurement.hpp"

#include <gtest/gtest.h>

#include "osr/cloud/cloud_test_util.hpp"

namespace osr::cloud {
namespace {

using testing::angle_deg;
using testing::kDeg;

using testing::kAxisTolDeg;
using testing::kCentreTol;
using testing::kPlaneAngleTolDeg;
using testing::kPlaneOffsetTol;

struct Case {
  const char* name;
  PlaneMethod method;
  double tilt_deg;
  Eigen::Vector3d about;
  bool standing;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class ScanMeasurementTest : public ::testing::TestWithParam<Case> {};

TEST_P(ScanMeasurementTest, FindsPlaneAndCylinderPosture) {
  const Case c = GetParam();
  synthetic::SyntheticScene scene;
  scene.planes.push_back(testing::tilted_floor(c.tilt_deg * kDeg, c.about));
  scene.cylinders.push_back(
      c.standing ? synthetic::standing_bottle(scene.planes[0], {0.9, -0.15, 0}, 0.04, 0.25)
                 : synthetic::lying_bottle(scene.planes[0], {1.0, 0.1, 0}, 0.6, 0.035, 0.22));
  const PointGrid grid = testing::render(scene, 21);
  ScanMeasurementOptions o;
  o.method = c.method;
  const ScanMeasurement m = measure_scan(grid, o);
  ASSERT_GE(m.planes.planes.size(), 1u) << c.name;
  ASSERT_EQ(m.floor, 0) << c.name;
  const Plane& floor = m.planes.planes[0];
  EXPECT_LT(angle_deg(floor.normal, scene.planes[0].normal), kPlaneAngleTolDeg) << c.name;
  EXPECT_LT(testing::offset_error(floor, scene.planes[0]), kPlaneOffsetTol) << c.name;
  ASSERT_EQ(m.objects.size(), 1u) << c.name;
  const BottlePosture& b = m.objects[0].posture;
  const synthetic::SyntheticCylinder& truth = scene.cylinders[0];
  EXPECT_EQ(b.standing, c.standing) << c.name;
  EXPECT_LT((b.center - truth.center).norm(), kCentreTol) << c.name;
  EXPECT_LT(angle_deg(b.axis, truth.axis), kAxisTolDeg) << c.name;
  EXPECT_NEAR(b.radius, truth.radius, 0.01) << c.name;
  EXPECT_NEAR(b.length, truth.length, 0.04) << c.name;
}

INSTANTIATE_TEST_SUITE_P(
    PsfAndRht, ScanMeasurementTest,
    ::testing::Values(Case{"psf_level", PlaneMethod::kPsf, 0.0, Eigen::Vector3d::UnitY(), false},
                      Case{"psf_tilt5", PlaneMethod::kPsf, 5.0, Eigen::Vector3d(1, 1, 0), false},
                      Case{"psf_tilt15", PlaneMethod::kPsf, 15.0, Eigen::Vector3d::UnitY(), false},
                      Case{"psf_standing", PlaneMethod::kPsf, 5.0, Eigen::Vector3d::UnitX(), true},
                      Case{"rht_level", PlaneMethod::kRht, 0.0, Eigen::Vector3d::UnitY(), false},
                      Case{"rht_tilt5", PlaneMethod::kRht, 5.0, Eigen::Vector3d(1, 1, 0), false},
                      Case{"rht_tilt15", PlaneMethod::kRht, 15.0, Eigen::Vector3d::UnitY(), false},
                      Case{"rht_standing", PlaneMethod::kRht, 5.0, Eigen::Vector3d::UnitX(), true}),
    [](const auto& info) { return std::string(info.param.name); });

TEST(ScanMeasurementTest, EmptyAndAllHoleGridsGiveEmptyResults) {
  for (const PointGrid& grid : {PointGrid{}, PointGrid(50, 40), PointGrid(1, 1)}) {
    for (PlaneMethod method : {PlaneMethod::kPsf, PlaneMethod::kRht}) {
      ScanMeasurementOptions o;
      o.method = method;
      const ScanMeasurement m = measure_scan(grid, o);
      EXPECT_TRUE(m.planes.planes.empty());
      EXPECT_TRUE(m.objects.empty());
      EXPECT_FALSE(m.floor.has_value());
      EXPECT_EQ(m.labels.size(), grid.size());
    }
  }
  PointGrid tiny(3, 2);
  for (std::size_t k = 0; k < tiny.size(); ++k) tiny.points[k] = Eigen::Vector3f(1, k * 0.01f, 0);
  EXPECT_TRUE(measure_scan(tiny, {}).planes.planes.empty());
}

}  // namespace
}  // namespace osr::cloud
