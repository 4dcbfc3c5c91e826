#include "osr/cloud/bottle_posture.hpp"

#include <gtest/gtest.h>

#include "osr/cloud/cloud_test_util.hpp"

namespace osr::cloud {
namespace {

using testing::angle_deg;
using testing::kDeg;

// ALGORITHMS.md §7.6.4 targets.
constexpr double kYawTolDeg = 3.0;
using testing::kCentreTol;
constexpr double kFloorStrip = 0.02;  // m: points this close to the floor go with it

double yaw_difference_deg(double a, double b) {
  double d = std::fmod(std::abs(a - b), M_PI);
  return std::min(d, M_PI - d) / kDeg;
}

struct Fit {
  std::optional<BottlePosture> posture;
  synthetic::SyntheticCylinder truth;
};

Fit fit_one(const synthetic::SyntheticCylinder& bottle,
            const synthetic::SyntheticPlane& floor_truth, std::uint64_t seed,
            const synthetic::SyntheticScanOptions& scan = {}) {
  synthetic::SyntheticScene scene;
  scene.planes.push_back(floor_truth);
  scene.cylinders.push_back(bottle);
  const PointGrid grid = testing::render(scene, seed, scan);
  Plane floor;
  floor.normal = floor_truth.normal;
  floor.offset = floor_truth.offset;
  std::vector<std::size_t> indices;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (grid.labels[k] == kLabelObjectBase &&
        floor.distance(grid.points[k].cast<double>()) > kFloorStrip) {
      indices.push_back(k);
    }
  }
  return {estimate_bottle_posture(grid, indices, &floor, scan.kinematics.pivot_in_robot,
                                  BottlePostureOptions{}),
          bottle};
}

// §7.6.4: yaw 0°–180° in 15° steps at 0.6–1.5 m. Every case within 3° and 10 mm up to 1 m;
// at 1.5 m the 0.5° tilt rows land ≈ 50 mm apart on the floor, so where the bottle's far end
// falls between two rows is known only to that interval: there the median must hold and no
// case may be off by more than 20 mm.
TEST(BottlePostureTest, LyingBottleYawAndCentreOverYawAndDistance) {
  const synthetic::SyntheticPlane floor = testing::tilted_floor(0.0);
  constexpr double kFarMaxCentreError = 0.020;  // m
  for (double dist : {0.6, 1.0, 1.5}) {
    std::vector<double> centre_errors;
    for (int yaw_deg = 0; yaw_deg < 180; yaw_deg += 15) {
      const double yaw = yaw_deg * kDeg;
      const Fit f = fit_one(synthetic::lying_bottle(floor, {dist, 0.05, 0}, yaw, 0.033, 0.2), floor,
                            100 + yaw_deg);
      ASSERT_TRUE(f.posture) << dist << " " << yaw_deg;
      const BottlePosture& b = *f.posture;
      EXPECT_FALSE(b.standing) << dist << " " << yaw_deg;
      EXPECT_LT(yaw_difference_deg(b.yaw, yaw), kYawTolDeg) << dist << " " << yaw_deg;
      EXPECT_GT(b.yaw, -M_PI / 2);
      EXPECT_LE(b.yaw, M_PI / 2);
      const double e = (b.center - f.truth.center).norm();
      centre_errors.push_back(e);
      EXPECT_LT(e, dist <= 1.0 ? kCentreTol : kFarMaxCentreError) << dist << " " << yaw_deg;
    }
    ASSERT_EQ(centre_errors.size(), 12u);
    std::sort(centre_errors.begin(), centre_errors.end());
    EXPECT_LT(0.5 * (centre_errors[5] + centre_errors[6]), kCentreTol) << dist;
  }
}

TEST(BottlePostureTest, StandingBottlesAreStandingWithTheirAxisOnTheFloorNormal) {
  const synthetic::SyntheticPlane floor = testing::tilted_floor(5 * kDeg, {1, 0, 0});
  for (double dist : {0.6, 1.0, 1.5}) {
    const Fit f = fit_one(synthetic::standing_bottle(floor, {dist, -0.1, 0}, 0.04, 0.28), floor, 7);
    ASSERT_TRUE(f.posture);
    EXPECT_TRUE(f.posture->standing) << dist;
    EXPECT_TRUE(std::isnan(f.posture->yaw));
    EXPECT_LT(angle_deg(f.posture->axis, floor.normal), 1e-6);
    EXPECT_LT((f.posture->center - f.truth.center).norm(), kCentreTol) << dist;
    EXPECT_NEAR(f.posture->radius, 0.04, 0.008) << dist;
  }
}

TEST(BottlePostureTest, CentreIsBehindTheVisibleSurfaceNotAtItsCentroid) {
  const synthetic::SyntheticPlane floor = testing::tilted_floor(0.0);
  const synthetic::SyntheticCylinder bottle =
      synthetic::lying_bottle(floor, {0.8, 0.0, 0}, 90 * kDeg, 0.045, 0.25);
  const Fit f = fit_one(bottle, floor, 3);
  ASSERT_TRUE(f.posture);
  EXPECT_LT((f.posture->center - bottle.center).norm(), kCentreTol);
  EXPECT_NEAR(f.posture->radius, 0.045, 0.008);
  EXPECT_NEAR(f.posture->length, 0.25, 0.03);
}

TEST(BottlePostureTest, TooFewPointsGiveNothing) {
  PointGrid grid(3, 1);
  grid.points = {{1, 0, 0.03f}, {1, 0.01f, 0.04f}, {1, 0.02f, 0.03f}};
  EXPECT_FALSE(estimate_bottle_posture(grid, {0, 1, 2}, nullptr, {0, 0, 0.4}, {}));
}

TEST(BottlePostureTest, YawIsMeasuredAboutTheFloorNormalFromX) {
  EXPECT_NEAR(yaw_in_floor({1, 0, 0}, {0, 0, 1}), 0.0, 1e-12);
  EXPECT_NEAR(yaw_in_floor({0, 1, 0}, {0, 0, 1}), M_PI / 2, 1e-12);
  EXPECT_NEAR(yaw_in_floor({0, -1, 0}, {0, 0, 1}), M_PI / 2, 1e-12);  // mod π
  EXPECT_NEAR(yaw_in_floor({1, 1, 0}, {0, 0, 1}), M_PI / 4, 1e-12);
  EXPECT_NEAR(yaw_in_floor({-1, 1, 0}, {0, 0, 1}), -M_PI / 4, 1e-12);
}

}  // namespace
}  // namespace osr::cloud
