// Clouds without a grid (issue 15): the same plane finders, segmentation and posture on a
// synthetic tilt scan whose points are shuffled into one row, as on the organised scan.

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "osr/cloud/cloud_test_util.hpp"
#include "osr/cloud/knn_normals.hpp"
#include "osr/cloud/scan_measurement.hpp"
#include "osr/core/error.hpp"
#include "osr/synthetic/synthetic_scene.hpp"

namespace osr::cloud {
namespace {

using testing::angle_deg;
using testing::kDeg;

constexpr double kUnorganisedCentreTol = 0.015;  // m (issue 15)

// A floor tilted 5°, a lying and a standing bottle.
synthetic::SyntheticScene plane_and_cylinders() {
  synthetic::SyntheticScene scene;
  scene.planes.push_back(testing::tilted_floor(5 * kDeg, Eigen::Vector3d(1, 1, 0)));
  scene.cylinders.push_back(
      synthetic::lying_bottle(scene.planes[0], {1.0, 0.25, 0}, 0.6, 0.035, 0.22));
  scene.cylinders.push_back(
      synthetic::standing_bottle(scene.planes[0], {0.9, -0.3, 0}, 0.04, 0.25));
  return scene;
}

// The floor within 0.5° / 5 mm and each cylinder's centre within 15 mm (closest match).
void expect_scene_found(const ScanMeasurement& m, const synthetic::SyntheticScene& scene,
                        const std::string& what) {
  ASSERT_TRUE(m.floor.has_value()) << what;
  const Plane& floor = m.planes.planes[static_cast<std::size_t>(*m.floor)];
  EXPECT_LT(angle_deg(floor.normal, scene.planes[0].normal), testing::kPlaneAngleTolDeg) << what;
  EXPECT_LT(testing::offset_error(floor, scene.planes[0]), testing::kPlaneOffsetTol) << what;
  ASSERT_EQ(m.objects.size(), scene.cylinders.size()) << what;
  for (const auto& truth : scene.cylinders) {
    double best = 1e9;
    for (const auto& o : m.objects) best = std::min(best, (o.posture.center - truth.center).norm());
    EXPECT_LT(best, kUnorganisedCentreTol) << what;
  }
}

class UnorganisedCloudTest : public ::testing::TestWithParam<PlaneMethod> {};

TEST_P(UnorganisedCloudTest, ShuffledRowGivesThePlaneAndCylindersAsTheGridDoes) {
  const synthetic::SyntheticScene scene = plane_and_cylinders();
  const PointGrid grid = testing::render(scene, 31);
  ScanMeasurementOptions o;
  o.method = GetParam();
  const ScanMeasurement organised = measure_scan(grid, o);
  EXPECT_EQ(organised.normals, NormalSource::kGrid);
  expect_scene_found(organised, scene, "organised");

  const PointGrid row = synthetic::shuffled_row(grid, 5);
  const ScanMeasurement unorganised = measure_scan(row, o);
  EXPECT_EQ(unorganised.normals, NormalSource::kNearestNeighbours);
  expect_scene_found(unorganised, scene, "unorganised");
}

TEST_P(UnorganisedCloudTest, MostlyHolesGridIsMeasuredWithoutItsGrid) {
  // Every other point of every other row a hole, and the rest thinned at random: the grid's
  // neighbours are mostly missing, the points still describe the scene.
  const synthetic::SyntheticScene scene = plane_and_cylinders();
  PointGrid grid = testing::render(scene, 32);
  std::mt19937_64 rng(3);
  for (int j = 0; j < grid.height; ++j)
    for (int i = 0; i < grid.width; ++i)
      if ((i + j) % 2 == 1 || rng() % 3 == 0) grid.at(i, j) = PointGrid::hole();
  ScanMeasurementOptions o;
  o.method = GetParam();
  const ScanMeasurement m = measure_scan(grid, o);
  EXPECT_EQ(m.normals, NormalSource::kNearestNeighbours);
  ASSERT_TRUE(m.floor.has_value());
  EXPECT_LT(
      angle_deg(m.planes.planes[static_cast<std::size_t>(*m.floor)].normal, scene.planes[0].normal),
      testing::kPlaneAngleTolDeg);
  EXPECT_EQ(m.labels.size(), grid.size());
}

TEST_P(UnorganisedCloudTest, FileNormalsAreUsedWhenPresent) {
  const synthetic::SyntheticScene scene = plane_and_cylinders();
  const PointGrid row = synthetic::shuffled_row(testing::render(scene, 33), 6);
  std::vector<Eigen::Vector3f> normals(row.size());
  const PointNeighbours neighbours(row);
  normals = compute_knn_normals(row, neighbours, KnnNormalOptions{});
  ScanMeasurementOptions o;
  o.method = GetParam();
  const ScanMeasurement m = measure_scan(row, &normals, o);
  EXPECT_EQ(m.normals, NormalSource::kFile);
  expect_scene_found(m, scene, "file normals");
}

INSTANTIATE_TEST_SUITE_P(PsfAndRht, UnorganisedCloudTest,
                         ::testing::Values(PlaneMethod::kPsf, PlaneMethod::kRht),
                         [](const auto& info) {
                           return std::string(info.param == PlaneMethod::kPsf ? "psf" : "rht");
                         });

TEST(UnorganisedCloudTest, PointsOnALineCannotBeMeasured) {
  // 1000 points along one line: no surface, no normal; an error, not an empty answer.
  PointGrid line(1000, 1);
  for (int i = 0; i < 1000; ++i) line.points[i] = Eigen::Vector3f(1.0f + 0.002f * i, 0.1f, 0.0f);
  EXPECT_THROW(measure_scan(line, ScanMeasurementOptions{}), osr::Error);
}

TEST(UnorganisedCloudTest, KnnNormalsOfAPlaneAreItsNormal) {
  PointGrid row(2000, 1);
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<float> u(0, 1);
  const Eigen::Vector3f n = Eigen::Vector3f(0.2f, -0.1f, 1).normalized();
  const Eigen::Vector3f a = n.unitOrthogonal(), b = n.cross(a);
  for (auto& p : row.points) p = Eigen::Vector3f(1, 0, 0) + a * u(rng) + b * u(rng);
  const PointNeighbours neighbours(row);
  const auto normals = compute_knn_normals(row, neighbours, KnnNormalOptions{});
  for (const auto& v : normals) {
    ASSERT_TRUE(v.allFinite());
    EXPECT_GT(std::abs(v.dot(n)), 0.9999f);
    EXPECT_GE(v.x(), 0.0f);
  }
}

}  // namespace
}  // namespace osr::cloud
