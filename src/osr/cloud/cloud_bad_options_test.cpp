// Every public entry point of `cloud` that takes options: bad options are an osr::InvalidOptions
// naming the function, and inputs of disagreeing sizes an osr::ContractViolation, never a crash
// or a silent "nothing found" (docs/errors.md).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "osr/cloud/bottle_posture.hpp"
#include "osr/cloud/knn_normals.hpp"
#include "osr/cloud/normals.hpp"
#include "osr/cloud/psf.hpp"
#include "osr/cloud/rht.hpp"
#include "osr/cloud/scan_measurement.hpp"
#include "osr/cloud/segmentation.hpp"
#include "osr/core/error.hpp"
#include "osr/core/error_test_util.hpp"
#include "osr/synthetic/synthetic_scene.hpp"

namespace osr::cloud {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// A small flat patch of floor: 40 × 30 points 1 cm apart at z = 0.
PointGrid floor_patch() {
  PointGrid grid(40, 30);
  for (int j = 0; j < grid.height; ++j)
    for (int i = 0; i < grid.width; ++i)
      grid.at(i, j) = Eigen::Vector3f(0.5f + 0.01f * j, 0.01f * i - 0.2f, 0.0f);
  return grid;
}

TEST(CloudBadOptionsTest, PsfWithZeroRhoBinIsInvalidOptionsNotADivisionByZero) {
  const PointGrid grid = floor_patch();
  PsfOptions o;
  o.rho_bin = 0;
  const std::string why = invalid_options_message([&] { find_planes_psf(grid, o); });
  EXPECT_NE(why.find("find_planes_psf"), std::string::npos) << why;
  EXPECT_NE(why.find("rho_bin"), std::string::npos) << why;
  const std::vector<Eigen::Vector3f> normals = compute_normals(grid, o.normals);
  EXPECT_THROW(find_planes_psf(grid, normals, o), InvalidOptions);
}

TEST(CloudBadOptionsTest, PsfRejectsNaNAndNestedOptions) {
  const PointGrid grid = floor_patch();
  PsfOptions o;
  o.tolerance = kNaN;
  EXPECT_THROW(find_planes_psf(grid, o), InvalidOptions);
  o = {};
  o.normals.stride = 0;
  EXPECT_THROW(find_planes_psf(grid, o), InvalidOptions);
  o = {};
  o.support.min_points = 0;
  EXPECT_THROW(find_planes_psf(grid, o), InvalidOptions);
  o = {};
  o.angle_bin_deg = 0;
  EXPECT_THROW(find_planes_psf(grid, o), InvalidOptions);
}

TEST(CloudBadOptionsTest, NormalsOfTheWrongSizeAreAContractViolation) {
  const PointGrid grid = floor_patch();
  std::vector<Eigen::Vector3f> normals = compute_normals(grid, plane_finding_normals());
  normals.pop_back();
  EXPECT_THROW(find_planes_psf(grid, normals, PsfOptions{}), ContractViolation);
  std::mt19937_64 rng(1);
  EXPECT_THROW(find_planes_rht(grid, normals, RhtOptions{}, rng), ContractViolation);
  EXPECT_THROW(sample_normals(grid, normals, 1), ContractViolation);
}

TEST(CloudBadOptionsTest, RhtWithBadOptionsIsInvalidOptions) {
  const PointGrid grid = floor_patch();
  std::mt19937_64 rng(1);
  RhtOptions o;
  o.rho_bin = 0;
  EXPECT_THROW(find_planes_rht(grid, o, rng), InvalidOptions);
  o = {};
  o.min_distance = 2.0;  // > max_distance
  EXPECT_THROW(find_planes_rht(grid, o, rng), InvalidOptions);
  o = {};
  o.sample_window = 0;
  const std::vector<Eigen::Vector3f> normals = compute_normals(grid, o.normals);
  EXPECT_THROW(find_planes_rht(grid, normals, o, rng), InvalidOptions);
  o = {};
  o.threshold = 0;
  EXPECT_THROW(find_planes_rht(grid, o, rng), InvalidOptions);
}

TEST(CloudBadOptionsTest, NormalsWithBadOptionsAreInvalidOptions) {
  const PointGrid grid = floor_patch();
  NormalOptions o;
  o.stride = 0;
  EXPECT_THROW(compute_normals(grid, o), InvalidOptions);
  EXPECT_THROW(compute_normals_sampled(grid, o, 2), InvalidOptions);
  o = {};
  o.max_span = kNaN;
  EXPECT_THROW(compute_normals(grid, o), InvalidOptions);
}

TEST(CloudBadOptionsTest, SegmentationWithBadOptionsOrFlagsIsAnError) {
  const PointGrid grid = floor_patch();
  const std::vector<char> use(grid.size(), 1);
  SegmentOptions o;
  o.window = 0;
  EXPECT_THROW(segment_objects(grid, use, Eigen::Vector3d::Zero(), o), InvalidOptions);
  o = {};
  o.max_gap = kNaN;
  EXPECT_THROW(segment_objects(grid, use, Eigen::Vector3d::Zero(), o), InvalidOptions);
  const std::vector<char> short_use(grid.size() - 1, 1);
  EXPECT_THROW(segment_objects(grid, short_use, Eigen::Vector3d::Zero(), SegmentOptions{}),
               ContractViolation);
}

TEST(CloudBadOptionsTest, BottlePostureWithBadOptionsIsInvalidOptions) {
  const PointGrid grid = floor_patch();
  const std::vector<std::size_t> indices = {0, 1, 2, 40, 41, 42, 80, 81};
  BottlePostureOptions o;
  o.iterations = 0;
  EXPECT_THROW(estimate_bottle_posture(grid, indices, nullptr, Eigen::Vector3d::Zero(), o),
               InvalidOptions);
  o = {};
  o.min_radius = 0;
  EXPECT_THROW(estimate_bottle_posture(grid, indices, nullptr, Eigen::Vector3d::Zero(), o),
               InvalidOptions);
  o = {};
  o.range_sigma_near = kNaN;
  EXPECT_THROW(estimate_bottle_posture(grid, indices, nullptr, Eigen::Vector3d::Zero(), o),
               InvalidOptions);
}

TEST(CloudBadOptionsTest, MeasureScanWithBadNestedOptionsIsInvalidOptions) {
  const PointGrid grid = floor_patch();
  ScanMeasurementOptions o;
  o.psf.rho_bin = 0;
  const std::string why = invalid_options_message([&] { measure_scan(grid, o); });
  EXPECT_NE(why.find("measure_scan: psf: rho_bin"), std::string::npos) << why;
  o = {};
  o.method = PlaneMethod::kRht;
  o.segment.min_points = 0;
  EXPECT_THROW(measure_scan(grid, o), InvalidOptions);
  o = {};
  o.max_rms = 0;
  EXPECT_THROW(measure_scan(grid, o), InvalidOptions);
}

TEST(CloudBadOptionsTest, SyntheticScanWithBadOptionsIsInvalidOptions) {
  std::mt19937_64 rng(1);
  synthetic::SyntheticScene scene;
  scene.planes.push_back({});
  synthetic::SyntheticScanOptions o;
  o.tilt_step = 0;
  EXPECT_THROW(synthetic::render_synthetic_scan(scene, o, rng), InvalidOptions);
  o = {};
  o.tilt_max = kNaN;
  EXPECT_THROW(synthetic::render_synthetic_scan(scene, o, rng), InvalidOptions);
  o = {};
  o.half_width_steps = -1;
  EXPECT_THROW(synthetic::render_synthetic_scan(scene, o, rng), InvalidOptions);
}

TEST(CloudBadOptionsTest, UnorganisedCloudOptionsAreChecked) {
  PointGrid row(100, 1);
  for (int i = 0; i < 100; ++i)
    row.points[i] = Eigen::Vector3f(0.01f * (i % 10), 0.01f * (i / 10), 0);
  const PointNeighbours neighbours(row);
  KnnNormalOptions knn;
  knn.max_span = 0.01;  // below min_span
  const std::string why =
      invalid_options_message([&] { compute_knn_normals(row, neighbours, knn); });
  EXPECT_NE(why.find("compute_knn_normals"), std::string::npos) << why;
  EXPECT_NE(why.find("max_span"), std::string::npos) << why;
  knn = {};
  knn.min_spread = kNaN;
  EXPECT_THROW(compute_knn_normals_sampled(row, neighbours, knn, 2), InvalidOptions);
  RhtOptions rht;
  rht.sample_cell = 0;
  std::mt19937_64 rng(1);
  EXPECT_THROW(find_planes_rht(row, rht, rng), InvalidOptions);
  ScanMeasurementOptions o;
  o.min_grid_normal_fraction = 2;
  EXPECT_THROW(measure_scan(row, o), InvalidOptions);
  o = {};
  o.knn.min_neighbours = 2;
  EXPECT_THROW(find_scan_planes(row, nullptr, o), InvalidOptions);
  // Normals of another size than the cloud are a contract violation, not a silent answer.
  SampledNormals off;
  off.index = {1000};
  off.normal = {Eigen::Vector3f::UnitZ()};
  EXPECT_THROW(find_planes_psf(row, off, PsfOptions{}), ContractViolation);
}

}  // namespace
}  // namespace osr::cloud
