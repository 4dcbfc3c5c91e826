#include "osr/cloud/plane.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <vector>

#include "osr/cloud/cloud_test_util.hpp"

namespace osr::cloud {
namespace {

using testing::angle_deg;

// Points are stored as float: a fit of exact points is exact to float rounding of ~1 m
// coordinates (6e-8 relative), summed over many points.
constexpr double kExactNormalTolDeg = 1e-3;
constexpr double kExactOffsetTol = 1e-5;  // m

// A W×H grid of points on the plane normal·x = offset, spaced `spacing` along two in-plane
// axes, each moved along the normal by Gaussian noise of σ = `sigma` (seeded).
PointGrid plane_grid(const Eigen::Vector3d& normal, double offset, int width, int height,
                     double spacing, double sigma = 0.0, std::uint64_t seed = 1) {
  const Eigen::Vector3d n = normal.normalized();
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(0.0, sigma > 0 ? sigma : 1.0);
  PointGrid grid(width, height);
  for (int j = 0; j < height; ++j)
    for (int i = 0; i < width; ++i) {
      const double e = sigma > 0 ? noise(rng) : 0.0;
      const Eigen::Vector3d p =
          n * (offset + e) + u * ((i - width / 2) * spacing) + v * ((j - height / 2) * spacing);
      grid.at(i, j) = p.cast<float>();
    }
  return grid;
}

std::vector<std::size_t> all_indices(const PointGrid& grid) {
  std::vector<std::size_t> out(grid.size());
  for (std::size_t k = 0; k < out.size(); ++k) out[k] = k;
  return out;
}

const Eigen::Vector3d kAbove(0.0, 0.0, 5.0);  // a viewpoint above every test plane

TEST(PlaneTest, DistanceIsSignedAlongTheNormal) {
  Plane p;
  p.normal = Eigen::Vector3d(0, 0, 1);
  p.offset = 0.5;
  EXPECT_DOUBLE_EQ(p.distance({1.0, 2.0, 0.7}), 0.2);
  EXPECT_DOUBLE_EQ(p.distance({-3.0, 0.0, 0.1}), -0.4);
  EXPECT_DOUBLE_EQ(p.distance({9.0, 9.0, 0.5}), 0.0);
}

TEST(PlaneTest, FitOfExactPointsIsTheirPlane) {
  const Eigen::Vector3d n = Eigen::Vector3d(0.1, -0.2, 1.0).normalized();
  const PointGrid grid = plane_grid(n, 0.3, 30, 20, 0.05);
  const auto fit = detail::fit_plane(grid, all_indices(grid), kAbove);
  ASSERT_TRUE(fit.has_value());
  EXPECT_LT(angle_deg(fit->plane.normal, n), kExactNormalTolDeg);
  EXPECT_NEAR(fit->plane.offset, 0.3, kExactOffsetTol);
  EXPECT_NEAR(fit->plane.rms, 0.0, kExactOffsetTol);
  EXPECT_NEAR(fit->plane.normal.norm(), 1.0, 1e-12);
  // In-plane spreads: a uniform lattice of 30 (20) points 5 cm apart has variance
  // (30² − 1)/12 · 0.05² = 0.1869 (0.0831) m².
  EXPECT_NEAR(fit->eigenvalues(2), (30.0 * 30 - 1) / 12 * 0.05 * 0.05, 1e-4);
  EXPECT_NEAR(fit->eigenvalues(1), (20.0 * 20 - 1) / 12 * 0.05 * 0.05, 1e-4);
  EXPECT_LE(fit->eigenvalues(0), fit->eigenvalues(1));
}

TEST(PlaneTest, FitUnderNoiseIsWithinItsStandardError) {
  // 40 × 50 points over 2 × 2.5 m, σ = 10 mm (the URG's noise at 1 m).
  constexpr double kSigma = 0.01;
  const Eigen::Vector3d n =
      Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitZ();
  const PointGrid grid = plane_grid(n, -0.25, 40, 50, 0.05, kSigma, 7);
  const auto fit = detail::fit_plane(grid, all_indices(grid), kAbove);
  ASSERT_TRUE(fit.has_value());
  // Standard errors with N = 2000: offset σ/√N = 0.22 mm; tilt σ/(√N·0.58 m) = 0.02°; the
  // RMS estimates σ to σ/√(2N) = 1.6 %. The tolerances are about 5 standard errors.
  EXPECT_LT(angle_deg(fit->plane.normal, n), 0.1);
  EXPECT_NEAR(fit->plane.offset, -0.25, 0.001);
  EXPECT_NEAR(fit->plane.rms, kSigma, 0.08 * kSigma);
}

TEST(PlaneTest, NormalIsOrientedTowardsTheViewpoint) {
  const PointGrid grid = plane_grid(Eigen::Vector3d::UnitZ(), 0.2, 10, 10, 0.1);
  const auto up = detail::fit_plane(grid, all_indices(grid), {0, 0, 3});
  const auto down = detail::fit_plane(grid, all_indices(grid), {0, 0, -3});
  ASSERT_TRUE(up && down);
  EXPECT_GT(up->plane.normal.z(), 0.999);
  EXPECT_NEAR(up->plane.offset, 0.2, kExactOffsetTol);
  EXPECT_LT(down->plane.normal.z(), -0.999);
  EXPECT_NEAR(down->plane.offset, -0.2, kExactOffsetTol);
  EXPECT_GT(up->plane.distance({0, 0, 3}), 0);
  EXPECT_GT(down->plane.distance({0, 0, -3}), 0);
}

TEST(PlaneTest, DegenerateSetsGiveNoPlane) {
  PointGrid grid(50, 1);
  for (int i = 0; i < 50; ++i) grid.at(i, 0) = Eigen::Vector3f(0.1f * i, 0.05f * i, 1.0f);
  // Fewer than three points.
  EXPECT_FALSE(detail::fit_plane(grid, {}, kAbove));
  EXPECT_FALSE(detail::fit_plane(grid, {0, 1}, kAbove));
  // Collinear points.
  EXPECT_FALSE(detail::fit_plane(grid, all_indices(grid), kAbove));
  // One point, many times.
  EXPECT_FALSE(detail::fit_plane(grid, std::vector<std::size_t>(10, 3), kAbove));
  // A blob: points filling a cube have no flat direction.
  PointGrid cube(10, 100);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<float> u(-0.1f, 0.1f);
  for (auto& p : cube.points) p = Eigen::Vector3f(u(rng), u(rng), 1.0f + u(rng));
  EXPECT_FALSE(detail::fit_plane(cube, all_indices(cube), kAbove));
  // The smallest non-degenerate case: three points of a triangle.
  PointGrid tri(3, 1);
  tri.at(0, 0) = {0, 0, 0};
  tri.at(1, 0) = {1, 0, 0};
  tri.at(2, 0) = {0, 1, 0};
  const auto fit = detail::fit_plane(tri, all_indices(tri), kAbove);
  ASSERT_TRUE(fit.has_value());
  EXPECT_LT(angle_deg(fit->plane.normal, Eigen::Vector3d::UnitZ()), kExactNormalTolDeg);
}

TEST(PlaneTest, CollectInliersTakesFreePointsWithinTheToleranceSkippingHoles) {
  // 60 × 40 = 2400 points (more than one block of the collector), σ = 20 mm about z = 0.
  PointGrid grid = plane_grid(Eigen::Vector3d::UnitZ(), 0.0, 60, 40, 0.02, 0.02, 11);
  std::vector<int> plane_of_point(grid.size(), -1);
  for (std::size_t k = 0; k < grid.size(); k += 7) grid.points[k] = PointGrid::hole();
  for (std::size_t k = 3; k < grid.size(); k += 5) plane_of_point[k] = 0;  // taken already
  constexpr double kTol = 0.015;
  const std::vector<std::size_t> got =
      detail::collect_inliers(grid, plane_of_point, Eigen::Vector3d::UnitZ(), 0.0, kTol);
  std::vector<std::size_t> expected;
  for (std::size_t k = 0; k < grid.size(); ++k)
    if (grid.points[k].allFinite() && plane_of_point[k] < 0 && std::abs(grid.points[k].z()) < kTol)
      expected.push_back(k);
  EXPECT_EQ(got, expected);
  // A band of ±0.75 σ holds 55 % of the free points: the test is not trivially all or none.
  EXPECT_GT(expected.size(), grid.size() / 4);
  EXPECT_LT(expected.size(), grid.size() / 2);
}

TEST(PlaneTest, RefineFromATiltedGuessConvergesOnTheFloorAndLeavesTheBoxOut) {
  // A floor z = 0 (σ = 5 mm) with a box top 0.15 m above it on a quarter of the grid.
  constexpr double kSigma = 0.005;
  PointGrid grid = plane_grid(Eigen::Vector3d::UnitZ(), 0.0, 100, 100, 0.02, kSigma, 5);
  std::vector<std::size_t> box;
  for (int j = 0; j < 50; ++j)
    for (int i = 0; i < 50; ++i) {
      grid.at(i, j).z() += 0.15f;
      box.push_back(grid.index(i, j));
    }
  const std::vector<int> plane_of_point(grid.size(), -1);
  const Eigen::Vector3d guess =
      Eigen::AngleAxisd(2.0 * testing::kDeg, Eigen::Vector3d::UnitX()) * Eigen::Vector3d::UnitZ();
  constexpr double kTol = 0.04;  // m, 8 σ: every floor point once the fit is right
  PlaneSupportOptions o;
  const auto fit =
      detail::refine_plane(grid, plane_of_point, guess, 0.01, kTol, o, Eigen::Vector3d(0, 0, 2));
  ASSERT_TRUE(fit.has_value());
  // 7500 floor points: the fit errs by σ/√N·(few) — well inside 0.1° and 1 mm.
  EXPECT_LT(angle_deg(fit->plane.normal, Eigen::Vector3d::UnitZ()), 0.1);
  EXPECT_NEAR(fit->plane.offset, 0.0, 0.001);
  EXPECT_EQ(fit->plane.inliers.size(), grid.size() - box.size());
  for (std::size_t k : box)
    EXPECT_FALSE(std::binary_search(fit->plane.inliers.begin(), fit->plane.inliers.end(), k));
}

TEST(PlaneTest, RefineIgnoresPointsOfEarlierPlanesAndFailsWhereNothingIsNear) {
  const PointGrid grid = plane_grid(Eigen::Vector3d::UnitZ(), 0.0, 40, 40, 0.02);
  std::vector<int> plane_of_point(grid.size(), -1);
  for (std::size_t k = 0; k < grid.size() / 2; ++k) plane_of_point[k] = 0;
  PlaneSupportOptions o;
  const auto fit = detail::refine_plane(grid, plane_of_point, Eigen::Vector3d::UnitZ(), 0.0, 0.01,
                                        o, Eigen::Vector3d(0, 0, 2));
  ASSERT_TRUE(fit.has_value());
  EXPECT_EQ(fit->plane.inliers.size(), grid.size() / 2);
  EXPECT_EQ(fit->plane.inliers.front(), grid.size() / 2);
  // A guess 1 m away from every point has no inliers to fit.
  EXPECT_FALSE(detail::refine_plane(grid, plane_of_point, Eigen::Vector3d::UnitZ(), 1.0, 0.01, o,
                                    Eigen::Vector3d(0, 0, 2)));
}

// The support test of a fitted plane with sampled normals at the given grid indices.
struct SupportCase {
  PointGrid grid;
  detail::PlaneFit fit;
  std::vector<int> plane_of_point;
};

SupportCase floor_case(int width, int height, double spacing) {
  SupportCase c;
  c.grid = plane_grid(Eigen::Vector3d::UnitZ(), 0.0, width, height, spacing);
  std::vector<std::size_t> all = all_indices(c.grid);
  c.fit = *detail::fit_plane(c.grid, all, kAbove);
  c.fit.plane.inliers = all;
  c.plane_of_point.assign(c.grid.size(), -1);
  return c;
}

// Normals at every 4th point: the first `agreeing` of them along z, the rest 60° off.
SampledNormals normals_for(const PointGrid& grid, std::size_t agreeing) {
  SampledNormals s;
  s.step = 2;
  const Eigen::Vector3f off(std::sin(1.047f), 0.0f, std::cos(1.047f));
  for (std::size_t k = 0; k < grid.size(); k += 4) {
    s.index.push_back(static_cast<std::uint32_t>(k));
    s.normal.push_back(s.size() <= agreeing ? Eigen::Vector3f::UnitZ() : off);
  }
  return s;
}

TEST(PlaneTest, SupportNeedsEnoughPointsExtentAndAgreeingNormals) {
  PlaneSupportOptions o;  // 300 points, 0.12 m extent, half the normals within 25°
  constexpr double kTol = 0.02;
  const SupportCase floor = floor_case(40, 40, 0.01);  // 1600 points, 0.4 × 0.4 m
  const std::size_t samples = normals_for(floor.grid, 0).size();
  EXPECT_TRUE(detail::plane_supported(floor.grid, floor.fit, normals_for(floor.grid, samples),
                                      floor.plane_of_point, kTol, o));
  // Half agreeing is enough; fewer is not.
  EXPECT_TRUE(detail::plane_supported(floor.grid, floor.fit, normals_for(floor.grid, samples / 2),
                                      floor.plane_of_point, kTol, o));
  EXPECT_FALSE(detail::plane_supported(floor.grid, floor.fit,
                                       normals_for(floor.grid, samples / 2 - 1),
                                       floor.plane_of_point, kTol, o));
  // No normal at any inlier: no support.
  EXPECT_FALSE(detail::plane_supported(floor.grid, floor.fit, SampledNormals{},
                                       floor.plane_of_point, kTol, o));
  // Too few inliers.
  PlaneSupportOptions many = o;
  many.min_points = 1601;
  EXPECT_FALSE(detail::plane_supported(floor.grid, floor.fit, normals_for(floor.grid, samples),
                                       floor.plane_of_point, kTol, many));
  // A strip 6 cm wide (a bottle's flat side): its narrower extent √12·σ = 0.06 m < 0.12 m.
  const SupportCase strip = floor_case(300, 6, 0.01);
  EXPECT_FALSE(detail::plane_supported(strip.grid, strip.fit,
                                       normals_for(strip.grid, strip.grid.size()),
                                       strip.plane_of_point, kTol, o));
}

TEST(PlaneTest, SupportOptionsValidateNamesTheBadField) {
  EXPECT_EQ(PlaneSupportOptions{}.validate(), "");
  PlaneSupportOptions o;
  o.min_points = 2;
  EXPECT_NE(o.validate().find("min_points"), std::string::npos);
  o = {};
  o.normal_agreement_deg = 90;
  EXPECT_NE(o.validate().find("normal_agreement_deg"), std::string::npos);
  o = {};
  o.min_agreeing = 1.5;
  EXPECT_NE(o.validate().find("min_agreeing"), std::string::npos);
}

}  // namespace
}  // namespace osr::cloud
