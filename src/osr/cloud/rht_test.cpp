#include "osr/cloud/rht.hpp"

#include <gtest/gtest.h>

#include "osr/cloud/cloud_test_util.hpp"
#include "osr/cloud/psf.hpp"

namespace osr::cloud {
namespace {

using testing::angle_deg;
using testing::kDeg;

using testing::kPlaneAngleTolDeg;
using testing::kPlaneOffsetTol;

PlaneSet run_rht(const PointGrid& grid, const RhtOptions& o = {}, std::uint64_t seed = 1) {
  std::mt19937_64 rng(seed);
  return find_planes_rht(grid, o, rng);
}

TEST(RhtTest, FindsTiltedFloorsAndAgreesWithPsf) {
  for (double tilt : {0.0, 5.0, 15.0}) {
    synthetic::SyntheticScene scene;
    scene.planes.push_back(testing::tilted_floor(tilt * kDeg, {1, 1, 0}));
    scene.cylinders.push_back(
        synthetic::lying_bottle(scene.planes[0], {0.9, 0.0, 0}, -0.5, 0.03, 0.2));
    const PointGrid grid = testing::render(scene, 31);
    const PlaneSet rht = run_rht(grid);
    ASSERT_GE(rht.planes.size(), 1u) << tilt;
    const Plane& floor = rht.planes[0];
    EXPECT_LT(angle_deg(floor.normal, scene.planes[0].normal), kPlaneAngleTolDeg) << tilt;
    EXPECT_LT(testing::offset_error(floor, scene.planes[0]), kPlaneOffsetTol) << tilt;
    const auto pr = testing::precision_recall(grid, floor, kLabelFloor);
    EXPECT_GT(pr.precision, 0.99) << tilt;
    EXPECT_GT(pr.recall, 0.95) << tilt;
    EXPECT_GT(rht.draws, 0);
    // §7.5.3: agrees with PSF within 1° and 5 mm.
    const PlaneSet psf = find_planes_psf(grid, PsfOptions{});
    ASSERT_GE(psf.planes.size(), 1u);
    EXPECT_LT(angle_deg(psf.planes[0].normal, floor.normal), 1.0);
    EXPECT_LT(std::abs(psf.planes[0].offset - floor.offset), 0.005);
  }
}

TEST(RhtTest, FindsFloorAndWall) {
  synthetic::SyntheticScene scene;
  scene.planes.push_back(testing::tilted_floor(0.0));
  synthetic::SyntheticPlane wall;
  wall.normal = -Eigen::Vector3d(std::cos(0.3), std::sin(0.3), 0);
  wall.offset = -2.0;
  wall.label = kLabelWall;
  scene.planes.push_back(wall);
  const PointGrid grid = testing::render(scene, 8);
  const PlaneSet found = run_rht(grid);
  ASSERT_GE(found.planes.size(), 2u);
  for (const synthetic::SyntheticPlane& truth : scene.planes) {
    bool seen = false;
    for (const Plane& p : found.planes) {
      seen = seen || (angle_deg(p.normal, truth.normal) < kPlaneAngleTolDeg &&
                      testing::offset_error(p, truth) < kPlaneOffsetTol);
    }
    EXPECT_TRUE(seen) << truth.normal.transpose();
  }
}

TEST(RhtTest, SameSeedSameResultAndFloorOnlyStopsAtTheFloor) {
  synthetic::SyntheticScene scene;
  scene.planes.push_back(testing::tilted_floor(3 * kDeg));
  synthetic::SyntheticPlane wall;
  wall.normal = {-1, 0, 0};
  wall.offset = -1.8;
  wall.label = kLabelWall;
  scene.planes.push_back(wall);
  const PointGrid grid = testing::render(scene, 12);
  const PlaneSet a = run_rht(grid, {}, 77), b = run_rht(grid, {}, 77);
  ASSERT_EQ(a.planes.size(), b.planes.size());
  EXPECT_EQ(a.draws, b.draws);
  for (std::size_t p = 0; p < a.planes.size(); ++p) {
    EXPECT_EQ(a.planes[p].normal, b.planes[p].normal);
    EXPECT_EQ(a.planes[p].inliers, b.planes[p].inliers);
  }
  RhtOptions floor_only;
  floor_only.floor_only = true;
  const PlaneSet f = run_rht(grid, floor_only, 77);
  ASSERT_GE(f.planes.size(), 1u);
  EXPECT_LT(angle_deg(f.planes.back().normal, Eigen::Vector3d::UnitZ()), 20.0);
  EXPECT_LE(f.planes.size(), a.planes.size());
}

TEST(RhtTest, SceneWithoutPlanesReportsNoneAndEmptyGridsNothing) {
  const synthetic::SyntheticScene scene = testing::planeless_scene(4);
  const PointGrid grid = testing::render(scene, 2);
  const PlaneSet found = run_rht(grid);
  EXPECT_TRUE(found.planes.empty());
  EXPECT_LE(found.draws, RhtOptions{}.max_draws);
  EXPECT_TRUE(run_rht(PointGrid{}).planes.empty());
  EXPECT_TRUE(run_rht(PointGrid(60, 40)).planes.empty());
  EXPECT_EQ(run_rht(PointGrid(60, 40)).draws, 0);
}

// The ball accumulator's cells have about equal area: the θ count of a ring follows sin φ,
// so the polar caps hold a few cells where a plain (θ, φ) array has 180.
TEST(RhtTest, BallAccumulatorCellsHaveAboutEqualArea) {
  const detail::BallAccumulatorLayout layout(2 * kDeg, 0.01);
  EXPECT_EQ(layout.rings, 90);
  const double ring = M_PI / layout.rings;
  double min_area = 1e9, max_area = 0;
  for (int r = 0; r < layout.rings; ++r) {
    const double band = 2 * M_PI * (std::cos(r * ring) - std::cos((r + 1) * ring));
    const double area = band / layout.cells_in_ring[r];
    min_area = std::min(min_area, area);
    max_area = std::max(max_area, area);
  }
  EXPECT_LT(max_area / min_area, 1.15);
  EXPECT_LE(layout.cells_in_ring.front(), 3);
  EXPECT_LE(layout.cells_in_ring.back(), 3);
  EXPECT_EQ(layout.cells_in_ring[45], 180);
  // Keys: a tilt of a few tenths of a degree off the pole stays in the cap's cells; ρ and φ
  // separate cells.
  const long long pole = layout.key({0, 0, 1}, 0.5);
  EXPECT_EQ(layout.key(Eigen::Vector3d(0.001, 0.0001, 1).normalized(), 0.5), pole);
  EXPECT_NE(layout.key({0, 0, 1}, 0.52), pole);
  EXPECT_NE(layout.key(Eigen::Vector3d(0.1, 0, 1).normalized(), 0.5), pole);
}

// The support test's normals from a lattice (support_normal_stride) or from every point:
// the same floor within the tolerance.
TEST(RhtTest, SupportNormalStrideFindsTheSameFloor) {
  synthetic::SyntheticScene scene;
  scene.planes.push_back(testing::tilted_floor(5 * kDeg, {1, 1, 0}));
  scene.cylinders.push_back(
      synthetic::lying_bottle(scene.planes[0], {0.9, 0.0, 0}, -0.5, 0.03, 0.2));
  const PointGrid grid = testing::render(scene, 31);
  for (int stride : {1, 0, 4}) {
    RhtOptions o;
    o.support_normal_stride = stride;
    const PlaneSet found = run_rht(grid, o);
    ASSERT_GE(found.planes.size(), 1u) << stride;
    EXPECT_LT(angle_deg(found.planes[0].normal, scene.planes[0].normal), kPlaneAngleTolDeg);
    EXPECT_LT(testing::offset_error(found.planes[0], scene.planes[0]), kPlaneOffsetTol);
  }
  // The normals handed in count the same way.
  std::mt19937_64 rng(1);
  const PlaneSet given =
      find_planes_rht(grid, compute_normals(grid, RhtOptions{}.normals), RhtOptions{}, rng);
  ASSERT_GE(given.planes.size(), 1u);
  EXPECT_LT(angle_deg(given.planes[0].normal, scene.planes[0].normal), kPlaneAngleTolDeg);
}

TEST(RhtTest, OptionsValidate) {
  EXPECT_EQ(RhtOptions{}.validate(), "");
  RhtOptions o;
  o.max_distance = o.min_distance;
  EXPECT_NE(o.validate(), "");
  o = {};
  o.support_normal_stride = -1;
  EXPECT_NE(o.validate(), "");
  o = {};
  o.max_support_normals = 0;
  EXPECT_NE(o.validate(), "");
}

}  // namespace
}  // namespace osr::cloud
