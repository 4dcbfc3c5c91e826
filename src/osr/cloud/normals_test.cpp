#include "osr/cloud/normals.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "osr/cloud/cloud_test_util.hpp"

namespace osr::cloud {
namespace {

using testing::kDeg;

// A noise-free organised grid on the plane through `origin` spanned by a (along i), b (along j).
PointGrid plane_grid(const Eigen::Vector3d& origin, const Eigen::Vector3d& a,
                     const Eigen::Vector3d& b, int width, int height) {
  PointGrid grid(width, height);
  for (int j = 0; j < height; ++j) {
    for (int i = 0; i < width; ++i) grid.at(i, j) = (origin + i * a + j * b).cast<float>();
  }
  return grid;
}

TEST(NormalsTest, NormalsOfAPlaneAreItsCanonicalNormal) {
  const Eigen::Vector3d a(0.01, 0.002, 0.004), b(-0.001, 0.012, 0.006);
  Eigen::Vector3d truth = a.cross(b).normalized();
  if (truth.x() < 0) truth = -truth;
  const PointGrid grid = plane_grid({0.5, -0.3, 0.2}, a, b, 40, 30);
  const auto normals = compute_normals(grid, NormalOptions{});
  int with = 0;
  for (const auto& n : normals) {
    if (!n.allFinite()) continue;
    ++with;
    EXPECT_NEAR((n.cast<double>() - truth).norm(), 0.0, 1e-4);
  }
  EXPECT_GT(with, 20 * 20);
}

TEST(NormalsTest, PointsWithMissingNeighboursGetNoNormal) {
  const PointGrid base = plane_grid({1, 0, 0}, {0, 0.01, 0}, {0, 0, 0.01}, 20, 20);
  NormalOptions o;
  o.stride = 3;
  o.max_stride = 3;
  o.min_span = 0;  // the chapter's fixed stride
  PointGrid grid = base;
  grid.at(8, 5) = PointGrid::hole();
  const auto normals = compute_normals(grid, o);
  EXPECT_FALSE(normals[grid.index(5, 5)].allFinite());  // i + s is the hole
  EXPECT_FALSE(normals[grid.index(8, 2)].allFinite());  // j + s is the hole
  EXPECT_FALSE(normals[grid.index(8, 5)].allFinite());  // the hole itself
  EXPECT_TRUE(normals[grid.index(6, 5)].allFinite());
  EXPECT_FALSE(normals[grid.index(17, 4)].allFinite());  // off the grid
  EXPECT_FALSE(normals[grid.index(4, 17)].allFinite());
  // A depth jump longer than max_span, and collinear neighbours, give none either.
  grid = base;
  grid.at(13, 5) = Eigen::Vector3f(3, 0.13f, 0.05f);
  EXPECT_FALSE(compute_normals(grid, o)[grid.index(10, 5)].allFinite());
  const PointGrid line = plane_grid({1, 0, 0}, {0, 0.01, 0}, {0, 0.01, 0}, 20, 20);
  for (const auto& n : compute_normals(line, o)) EXPECT_FALSE(n.allFinite());
}

TEST(NormalsTest, StrideGrowsUntilTheSpanIsReached) {
  const PointGrid grid = plane_grid({1, 0, 0}, {0, 0.005, 0}, {0, 0, 0.005}, 30, 30);
  NormalOptions o;
  o.stride = 2;
  o.min_span = 0.038;  // needs s = 8
  o.max_stride = 10;
  const auto normals = compute_normals(grid, o);
  EXPECT_TRUE(normals[grid.index(21, 21)].allFinite());
  EXPECT_FALSE(normals[grid.index(22, 5)].allFinite());  // s = 8 runs off the grid
  o.max_stride = 7;
  EXPECT_FALSE(compute_normals(grid, o)[grid.index(5, 5)].allFinite());
  // With room to grow, the stride steps over a hole to the next valid neighbour.
  PointGrid holed = grid;
  o.max_stride = 12;
  holed.at(5 + 8, 5) = PointGrid::hole();
  const auto n = compute_normals(holed, o)[holed.index(5, 5)];
  ASSERT_TRUE(n.allFinite());
  EXPECT_NEAR(std::abs(n.x()), 1.0, 1e-5);
}

TEST(NormalsTest, AnglesInvertExactlyAndGiveTheTrueOffset) {
  std::mt19937_64 rng(5);
  std::normal_distribution<double> g;
  for (int t = 0; t < 200; ++t) {
    Eigen::Vector3d n(g(rng), g(rng), g(rng));
    n.normalize();
    const NormalAngles a = normal_angles(n);
    EXPECT_LE(std::abs(a.theta), M_PI / 2 + 1e-12);
    EXPECT_LE(std::abs(a.phi), M_PI / 2 + 1e-12);
    const Eigen::Vector3d back = normal_from_angles(a.theta, a.phi);
    EXPECT_NEAR((back - (n.x() < 0 ? -n : n)).norm(), 0.0, 1e-12);
    const Eigen::Vector3d x(g(rng), g(rng), g(rng));
    EXPECT_NEAR(plane_offset(x, a.theta, a.phi), back.dot(x), 1e-12);
  }
}

TEST(NormalsTest, ConsistentOffsetHasNoSpreadOnAnObliquePlane) {
  // ALGORITHMS.md §6.3: the transcribed "+ z sin φ" spreads an oblique plane's ρ' by
  // ~2 sin ε × extent; the consistent one keeps it at the noise (here: none).
  const Eigen::Vector3d n = Eigen::Vector3d(0.3, -0.4, 0.87).normalized();
  const Eigen::Vector3d u = n.unitOrthogonal(), v = n.cross(u);
  const NormalAngles a = normal_angles(n);
  double lo = 1e9, hi = -1e9, lo_t = 1e9, hi_t = -1e9;
  for (int k = 0; k < 100; ++k) {
    const Eigen::Vector3d x = 0.7 * n + (k % 10 - 5) * 0.2 * u + (k / 10 - 5) * 0.2 * v;
    const double rho = plane_offset(x, a.theta, a.phi);
    const double transcribed =
        (x.x() * std::cos(a.theta) - x.y() * std::sin(a.theta)) * std::cos(a.phi) +
        x.z() * std::sin(a.phi);
    lo = std::min(lo, rho), hi = std::max(hi, rho);
    lo_t = std::min(lo_t, transcribed), hi_t = std::max(hi_t, transcribed);
  }
  EXPECT_LT(hi - lo, 1e-9);
  EXPECT_GT(hi_t - lo_t, 0.1);
}

// The voting lattice: every step-th point of every step-th row, by the same rules; on a
// noise-free plane every sampled normal is the plane's, and taking the lattice from the full
// normals keeps exactly the lattice points that have one.
TEST(NormalsTest, SampledNormalsAreTheLatticesNormals) {
  const Eigen::Vector3d a(0.01, 0.002, 0.004), b(-0.001, 0.012, 0.006);
  Eigen::Vector3d truth = a.cross(b).normalized();
  if (truth.x() < 0) truth = -truth;
  PointGrid grid = plane_grid({0.5, -0.3, 0.2}, a, b, 41, 33);
  grid.at(9, 6) = PointGrid::hole();
  const auto full = compute_normals(grid, NormalOptions{});
  for (int step : {1, 3, 4}) {
    const SampledNormals sampled = compute_normals_sampled(grid, NormalOptions{}, step);
    const SampledNormals taken = sample_normals(grid, full, step);
    EXPECT_EQ(sampled.step, step);
    ASSERT_EQ(sampled.index.size(), sampled.normal.size());
    ASSERT_GT(sampled.size(), 0u);
    EXPECT_EQ(sampled.index, taken.index) << step;
    for (std::size_t s = 0; s < sampled.size(); ++s) {
      const std::uint32_t k = sampled.index[s];
      EXPECT_EQ(static_cast<int>(k % grid.width) % step, 0);
      EXPECT_EQ(static_cast<int>(k / grid.width) % step, 0);
      EXPECT_NEAR((sampled.normal[s].cast<double>() - truth).norm(), 0.0, 1e-4);
    }
    std::size_t lattice_with_normal = 0;
    for (int j = 0; j < grid.height; j += step) {
      for (int i = 0; i < grid.width; i += step) {
        lattice_with_normal += full[grid.index(i, j)].allFinite();
      }
    }
    EXPECT_EQ(taken.size(), lattice_with_normal);
  }
  EXPECT_EQ(compute_normals_sampled(grid, NormalOptions{}, 1).size(),
            static_cast<std::size_t>(
                std::count_if(full.begin(), full.end(), [](auto& n) { return n.allFinite(); })));
  EXPECT_EQ(compute_normals_sampled(PointGrid{}, NormalOptions{}, 2).size(), 0u);
}

TEST(NormalsTest, LatticeStepIsTheSmallestThatFits) {
  const PointGrid grid(485, 206);
  EXPECT_EQ(lattice_step(grid, 5, 100), 5);  // a stride given is kept
  EXPECT_EQ(lattice_step(grid, 0, 485 * 206), 1);
  EXPECT_EQ(lattice_step(grid, 0, 8192), 4);  // 122 × 52 = 6344; step 3: 162 × 69 = 11178
  EXPECT_EQ(lattice_step(PointGrid{}, 0, 8192), 1);
}

TEST(NormalsTest, FastAtan2MatchesStdAtan2) {
  double worst = 0;
  for (int a = 0; a < 3600; ++a) {
    for (double r : {1e-6, 0.3, 1.0, 250.0}) {
      const double t = a * M_PI / 1800 - M_PI;
      const float y = static_cast<float>(r * std::sin(t)), x = static_cast<float>(r * std::cos(t));
      const double exact = std::atan2(static_cast<double>(y), static_cast<double>(x));
      worst = std::max(worst, std::abs(detail::fast_atan2(y, x) - exact));
    }
  }
  EXPECT_LT(worst, 2e-5);
  for (float x : {-1.0f, 0.0f, 1.0f}) {
    for (float y : {-1.0f, 0.0f, 1.0f}) {
      if (x == 0 && y == 0) continue;
      EXPECT_NEAR(detail::fast_atan2(y, x), std::atan2(y, x), 2e-6) << x << " " << y;
    }
  }
  EXPECT_EQ(detail::fast_atan2(0.0f, 0.0f), 0.0f);
  const Eigen::Vector3f n = Eigen::Vector3f(-0.3f, 0.5f, 0.81f).normalized();
  const NormalAngles exact = normal_angles(n.cast<double>()), fast = detail::normal_angles_fast(n);
  EXPECT_NEAR(fast.theta, exact.theta, 2e-5);
  EXPECT_NEAR(fast.phi, exact.phi, 2e-5);
}

TEST(NormalsTest, EmptyAndTinyGridsGiveNoNormals) {
  EXPECT_TRUE(compute_normals(PointGrid{}, NormalOptions{}).empty());
  const PointGrid tiny = plane_grid({1, 0, 0}, {0, 0.05, 0}, {0, 0, 0.05}, 2, 2);
  for (const auto& n : compute_normals(tiny, NormalOptions{})) EXPECT_FALSE(n.allFinite());
  EXPECT_FALSE(NormalOptions{}.validate().size());
  NormalOptions bad;
  bad.stride = 0;
  EXPECT_FALSE(bad.validate().empty());
  (void)kDeg;
}

}  // namespace
}  // namespace osr::cloud
