#include "osr/cloud/psf.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>

#include "osr/cloud/cloud_test_util.hpp"

namespace osr::cloud {
namespace {

using testing::angle_deg;
using testing::kDeg;

// Issue 6 tolerances: the plane to 0.5° and 5 mm.
using testing::kPlaneAngleTolDeg;
using testing::kPlaneOffsetTol;

struct Attitude {
  const char* name;
  double tilt_deg;
  Eigen::Vector3d about;
};

class PsfAttitudeTest : public ::testing::TestWithParam<Attitude> {};

TEST_P(PsfAttitudeTest, FindsTiltedFloorUnderUrgNoise) {
  const Attitude a = GetParam();
  synthetic::SyntheticScene scene;
  scene.planes.push_back(testing::tilted_floor(a.tilt_deg * kDeg, a.about));
  scene.cylinders.push_back(
      synthetic::lying_bottle(scene.planes[0], {1.0, 0.1, 0}, 0.4, 0.035, 0.22));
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

namespace osr::cloud {
namespace {

// A floor and a wall 2.2 m ahead facing the robot at `heading` (deg) about z.
synthetic::SyntheticScene floor_and_wall(double heading_deg) {
  synthetic::SyntheticScene scene;
  scene.planes.push_back(testing::tilted_floor(0.0));
  synthetic::SyntheticPlane wall;
  const double h = heading_deg * kDeg;
  wall.normal = -Eigen::Vector3d(std::cos(h), std::sin(h), 0);
  wall.offset = -2.2;
  wall.label = kLabelWall;
  scene.planes.push_back(wall);
  scene.cylinders.push_back(
      synthetic::lying_bottle(scene.planes[0], {1.0, -0.2, 0}, 1.0, 0.04, 0.25));
  return scene;
}

// The found plane nearest in angle to `truth`.
const Plane* match(const PlaneSet& found, const synthetic::SyntheticPlane& truth) {
  const Plane* best = nullptr;
  for (const Plane& p : found.planes) {
    if (!best || angle_deg(p.normal, truth.normal) < angle_deg(best->normal, truth.normal)) {
      best = &p;
    }
  }
  return best;
}

// Walls at several headings put their normals on working frame A's seam (n^x = 0) and, for
// heading 90°, near its pole; PSF must find floor and wall in every case (§6.3).
TEST(PsfTest, FindsFloorAndWallAtEveryHeading) {
  for (double heading : {0.0, 30.0, 60.0}) {
    const synthetic::SyntheticScene scene = floor_and_wall(heading);
    synthetic::SyntheticScanOptions scan;
    scan.pan = heading * kDeg;  // look at the wall
    const PointGrid grid = testing::render(scene, 5, scan);
    const PlaneSet found = find_planes_psf(grid, PsfOptions{});
    ASSERT_GE(found.planes.size(), 2u) << heading;
    for (const synthetic::SyntheticPlane& truth : scene.planes) {
      const Plane* p = match(found, truth);
      ASSERT_NE(p, nullptr);
      EXPECT_LT(angle_deg(p->normal, truth.normal), kPlaneAngleTolDeg) << heading;
      EXPECT_LT(testing::offset_error(*p, truth), kPlaneOffsetTol) << heading;
      EXPECT_GT(testing::precision_recall(grid, *p, truth.label).precision, 0.98) << heading;
    }
  }
}

// Normals exactly on the poles and seams of the working frames: the floor with the expected
// normal set along x puts it on frame A's pole, so frame B must find it.
TEST(PsfTest, FindsAPlaneWhoseNormalIsOnAWorkingFramePole) {
  synthetic::SyntheticScene scene;
  scene.planes.push_back(testing::tilted_floor(0.0));
  const PointGrid grid = testing::render(scene, 9);
  for (const Eigen::Vector3d& expected :
       {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(0, 0, 1)}) {
    PsfOptions o;
    o.expected_floor_normal = expected;
    const PlaneSet found = find_planes_psf(grid, o);
    ASSERT_GE(found.planes.size(), 1u) << expected.transpose();
    EXPECT_LT(angle_deg(found.planes[0].normal, scene.planes[0].normal), kPlaneAngleTolDeg);
    EXPECT_GT(found.planes[0].normal.z(), 0);  // faces the sensor above it
  }
}

// Bottles and balls in the air, no plane anywhere: PSF reports none.
TEST(PsfTest, SceneWithoutPlanesReportsNone) {
  const synthetic::SyntheticScene scene = testing::planeless_scene(4);
  const PointGrid grid = testing::render(scene, 2);
  ASSERT_GT(grid.count_valid(), 2000u);
  EXPECT_TRUE(find_planes_psf(grid, PsfOptions{}).planes.empty());
}

TEST(PsfTest, AllHoleAndTinyGridsGiveNoPlanes) {
  EXPECT_TRUE(find_planes_psf(PointGrid{}, PsfOptions{}).planes.empty());
  EXPECT_TRUE(find_planes_psf(PointGrid(80, 60), PsfOptions{}).planes.empty());
  PointGrid tiny(4, 3);
  for (std::size_t k = 0; k < tiny.size(); ++k)
    tiny.points[k] = Eigen::Vector3f(k % 4 * 0.1f, k / 4 * 0.1f, 0);
  const PlaneSet found = find_planes_psf(tiny, PsfOptions{});
  EXPECT_TRUE(found.planes.empty());
  EXPECT_EQ(found.plane_of_point.size(), tiny.size());
}

// The voting lattice only thins the votes: every point votes (vote_stride 1), one in 9, one in
// 25 or the automatic step find the same floor within the tolerance, and so does PSF
// with the normals handed in.
TEST(PsfTest, VoteStrideFindsTheSamePlane) {
  synthetic::SyntheticScene scene;
  scene.planes.push_back(testing::tilted_floor(5 * kDeg, {1, 1, 0}));
  scene.cylinders.push_back(
      synthetic::lying_bottle(scene.planes[0], {1.0, 0.1, 0}, 0.4, 0.035, 0.22));
  const PointGrid grid = testing::render(scene, 17);
  PsfOptions o;
  o.vote_stride = 1;
  const PlaneSet every = find_planes_psf(grid, o);
  ASSERT_GE(every.planes.size(), 1u);
  const Plane& ref = every.planes[0];
  EXPECT_LT(angle_deg(ref.normal, scene.planes[0].normal), kPlaneAngleTolDeg);
  for (int stride : {0, 3, 5}) {
    o.vote_stride = stride;
    const PlaneSet found = find_planes_psf(grid, o);
    ASSERT_GE(found.planes.size(), 1u) << stride;
    const Plane& p = found.planes[0];
    EXPECT_LT(angle_deg(p.normal, scene.planes[0].normal), kPlaneAngleTolDeg) << stride;
    EXPECT_LT(testing::offset_error(p, scene.planes[0]), kPlaneOffsetTol) << stride;
    EXPECT_LT(angle_deg(p.normal, ref.normal), 0.1) << stride;
    EXPECT_LT(std::abs(p.offset - ref.offset), 0.001) << stride;
    const auto pr = testing::precision_recall(grid, p, kLabelFloor);
    EXPECT_GT(pr.precision, 0.99) << stride;
    EXPECT_GT(pr.recall, 0.95) << stride;
  }
  o.vote_stride = 0;
  const PlaneSet given = find_planes_psf(grid, compute_normals(grid, o.normals), o);
  ASSERT_GE(given.planes.size(), 1u);
  EXPECT_LT(angle_deg(given.planes[0].normal, ref.normal), 0.1);
  EXPECT_LT(std::abs(given.planes[0].offset - ref.offset), 0.001);
}

// The refits on a sample of the inliers (refit_max_points) give the plane of the refits on
// all of them, and a single refit round stays within the tolerance too.
TEST(PsfTest, SampledRefitsGiveThePlaneOfFullRefits) {
  synthetic::SyntheticScene scene;
  scene.planes.push_back(testing::tilted_floor(15 * kDeg, Eigen::Vector3d::UnitX()));
  const PointGrid grid = testing::render(scene, 23);
  PsfOptions all;
  all.support.refit_max_points = 0;
  const PlaneSet full = find_planes_psf(grid, all);
  ASSERT_GE(full.planes.size(), 1u);
  for (int points : {4096, 500}) {
    PsfOptions o;
    o.support.refit_max_points = points;
    const PlaneSet sampled = find_planes_psf(grid, o);
    ASSERT_GE(sampled.planes.size(), 1u);
    EXPECT_LT(angle_deg(sampled.planes[0].normal, full.planes[0].normal), 0.1) << points;
    EXPECT_LT(std::abs(sampled.planes[0].offset - full.planes[0].offset), 0.001) << points;
    EXPECT_LT(angle_deg(sampled.planes[0].normal, scene.planes[0].normal), kPlaneAngleTolDeg);
  }
  // Every inlier is in the final set, whatever the sample: the points within the tolerance.
  const Plane& p = full.planes[0];
  std::size_t within = 0;
  for (std::size_t k = 0; k < grid.size(); ++k) {
    within += std::abs(p.distance(grid.points[k].cast<double>())) < PsfOptions{}.tolerance - 1e-6;
  }
  EXPECT_GE(p.inliers.size(), within);
}

// The vectorised binning of Eq. 20 puts every normal in the bin of its exact angles (those
// within 1e-4 rad of a bin edge may fall either side) and marks the polar caps.
TEST(PsfTest, AngleBinsAreTheBinsOfTheExactAngles) {
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g;
  const int bins = 90;
  const double cap = 55 * kDeg, width = M_PI / bins;
  std::vector<float> xs, ys, zs, hs;
  std::vector<NormalAngles> exact;
  for (int k = 0; k < 5000; ++k) {
    Eigen::Vector3d n(g(rng), g(rng), g(rng));
    if (k < 4) n = Eigen::Vector3d::Unit(k % 3);  // the poles and seams themselves
    n.normalize();
    if (n.x() < 0) n = -n;
    xs.push_back(static_cast<float>(n.x()));
    ys.push_back(static_cast<float>(n.y()));
    zs.push_back(static_cast<float>(n.z()));
    hs.push_back(static_cast<float>(std::hypot(n.x(), n.y())));
    exact.push_back(normal_angles(n));
  }
  std::vector<std::int32_t> out(xs.size());
  detail::angle_bins(xs.data(), ys.data(), zs.data(), hs.data(), xs.size(), bins,
                     static_cast<float>(cap), out.data());
  int checked = 0, capped = 0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const NormalAngles a = exact[k];
    if (std::abs(std::abs(a.phi) - cap) < 1e-4) continue;
    if (std::abs(a.phi) > cap) {
      EXPECT_EQ(out[k], -1) << k;
      ++capped;
      continue;
    }
    const double ft = (a.theta + M_PI / 2) / width, fp = (a.phi + M_PI / 2) / width;
    const auto near_edge = [&](double f) {
      return std::abs(f - std::round(f)) * width < 1e-4 && f > 0.5 && f < bins - 0.5;
    };
    if (near_edge(ft) || near_edge(fp)) continue;
    const int bt = std::clamp(static_cast<int>(std::floor(ft)), 0, bins - 1);
    const int bp = std::clamp(static_cast<int>(std::floor(fp)), 0, bins - 1);
    EXPECT_EQ(out[k], bt * bins + bp) << k;
    ++checked;
  }
  EXPECT_GT(checked, 2500);
  EXPECT_GT(capped, 500);
}

TEST(PsfTest, OptionsValidate) {
  EXPECT_EQ(PsfOptions{}.validate(), "");
  PsfOptions o;
  o.tolerance = 0;
  EXPECT_NE(o.validate(), "");
  o = {};
  o.normals.stride = 0;
  EXPECT_NE(o.validate().find("normals"), std::string::npos);
  o = {};
  o.vote_stride = -1;
  EXPECT_NE(o.validate(), "");
  o = {};
  o.max_voters = 0;
  EXPECT_NE(o.validate(), "");
  o = {};
  o.support.refit_max_points = -1;
  EXPECT_NE(o.validate().find("support"), std::string::npos);
  o = {};
  o.support.refit_converged = -1;
  EXPECT_NE(o.validate(), "");
}

}  // namespace
}  // namespace osr::cloud
