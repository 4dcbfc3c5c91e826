#include "osr/synthetic/synthetic_scene.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "osr/cloud/cloud_test_util.hpp"

namespace osr::synthetic {
namespace {

SyntheticScanOptions noise_free() {
  SyntheticScanOptions o;
  o.sigma_per_accuracy = 0;
  o.edge_dropout = 0;
  o.random_dropout = 0;
  return o;
}

TEST(SyntheticSceneTest, NoiseFreeRaysLandOnTheSurfacesTheyAreLabelledWith) {
  SyntheticScene scene;
  scene.planes.push_back(cloud::testing::tilted_floor(4 * cloud::testing::kDeg, {0, 1, 0}));
  scene.cylinders.push_back(lying_bottle(scene.planes[0], {0.9, 0.1, 0}, 0.3, 0.04, 0.25));
  scene.spheres.push_back({{1.3, -0.4, 0.15}, 0.15});
  const SyntheticScanOptions o = noise_free();
  const PointGrid grid = cloud::testing::render(scene, 1, o);
  ASSERT_TRUE(grid.consistent());
  EXPECT_EQ(grid.width, 485);
  EXPECT_EQ(grid.height, 91);
  const SyntheticCylinder& c = scene.cylinders[0];
  std::size_t floor = 0, bottle = 0, ball = 0;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    if (!grid.points[k].allFinite()) continue;
    const Eigen::Vector3d p = grid.points[k].cast<double>();
    // Quantised to 1 mm along the ray: within 1 mm of the surface.
    if (grid.labels[k] == kLabelFloor) {
      ++floor;
      EXPECT_LT(std::abs(scene.planes[0].normal.dot(p) - scene.planes[0].offset), 1e-3);
    } else if (grid.labels[k] == kLabelObjectBase) {
      ++bottle;
      const Eigen::Vector3d d = p - c.center;
      const double along = d.dot(c.axis), radial = (d - along * c.axis).norm();
      EXPECT_LT(std::min(std::abs(radial - c.radius), std::abs(std::abs(along) - c.length / 2)),
                1.1e-3);
      EXPECT_LE(std::abs(along), c.length / 2 + 1.1e-3);
    } else if (grid.labels[k] == kLabelClutter) {
      ++ball;
      EXPECT_NEAR((p - scene.spheres[0].center).norm(), 0.15, 1.1e-3);
    }
  }
  EXPECT_GT(floor, 10000u);
  EXPECT_GT(bottle, 100u);
  EXPECT_GT(ball, 100u);
}

TEST(SyntheticSceneTest, NoiseFollowsTheUrgModelAndTheSeed) {
  SyntheticScene scene;
  scene.planes.push_back(cloud::testing::tilted_floor(0.0));
  SyntheticScanOptions o;
  o.edge_dropout = 0;
  o.random_dropout = 0;
  const PointGrid a = cloud::testing::render(scene, 3, o), b = cloud::testing::render(scene, 3, o);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.points.data(), b.points.data(), a.size() * sizeof(Eigen::Vector3f)), 0);
  // Heights of floor points are the range noise times the sine of the depression angle;
  // compare the along-ray residuals instead: σ = 5 mm below 1 m.
  const Eigen::Vector3d origin = o.kinematics.pivot_in_robot;
  double ss = 0;
  int n = 0;
  for (const auto& p : a.points) {
    if (!p.allFinite()) continue;
    const Eigen::Vector3d d = p.cast<double>() - origin;
    const double range = d.norm();
    if (range > 0.9) continue;
    const double true_range = range * origin.z() / -d.z();  // the floor z = 0
    ss += (range - true_range) * (range - true_range);
    ++n;
  }
  ASSERT_GT(n, 1000);
  EXPECT_NEAR(std::sqrt(ss / n), 0.005, 0.0007);
}

TEST(SyntheticSceneTest, RandomScenesHaveAFloorAndApartBottles) {
  std::mt19937_64 rng(9);
  for (int s = 0; s < 20; ++s) {
    const SyntheticScene scene = random_scene({}, rng);
    ASSERT_GE(scene.planes.size(), 1u);
    EXPECT_EQ(scene.planes[0].label, kLabelFloor);
    ASSERT_GE(scene.cylinders.size(), 1u);
    EXPECT_LE(scene.cylinders.size(), 3u);
    for (const auto& c : scene.cylinders) {
      EXPECT_GE(c.radius, 0.03);
      EXPECT_LE(c.radius, 0.045);
      EXPECT_GE(c.length, 0.15);
      EXPECT_LE(c.length, 0.3);
      const double h = scene.planes[0].normal.dot(c.center) - scene.planes[0].offset;
      EXPECT_TRUE(std::abs(h - c.radius) < 1e-9 || std::abs(h - c.length / 2) < 1e-9);
    }
  }
  EXPECT_EQ(SyntheticScanOptions{}.validate(), "");
}

}  // namespace
}  // namespace osr::synthetic
