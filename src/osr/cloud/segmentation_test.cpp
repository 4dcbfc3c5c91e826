#include "osr/cloud/segmentation.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "osr/cloud/plane.hpp"

namespace osr::cloud {
namespace {

constexpr double kSpacing = 0.01;  // m between grid neighbours (the URG's beams at ~3 m)
const Eigen::Vector3d kViewpoint(0.0, 0.0, 0.0);

// A grid whose cell (i, j) lies at x = 1 + j·kSpacing, y = i·kSpacing on the floor z = 0, with
// boxes of cells lifted to a height: a tilt scan of a floor with flat-topped objects on it.
struct Scene {
  PointGrid grid;
  Scene(int width, int height) : grid(width, height) {
    for (int j = 0; j < height; ++j)
      for (int i = 0; i < width; ++i) grid.at(i, j) = floor_point(i, j);
  }
  static Eigen::Vector3f floor_point(int i, int j) {
    return Eigen::Vector3f(static_cast<float>(1.0 + j * kSpacing), static_cast<float>(i * kSpacing),
                           0.0f);
  }
  // Lifts cells [i0, i1) × [j0, j1) to `height`; returns their grid indices, ascending.
  std::vector<std::size_t> lift(int i0, int i1, int j0, int j1, float height) {
    std::vector<std::size_t> cells;
    for (int j = j0; j < j1; ++j)
      for (int i = i0; i < i1; ++i) {
        grid.at(i, j).z() = height;
        cells.push_back(grid.index(i, j));
      }
    std::sort(cells.begin(), cells.end());
    return cells;
  }
  // Floor removal: the points off the plane z = 0 by more than 2 cm.
  std::vector<char> off_floor() const {
    Plane floor;
    std::vector<char> use(grid.size(), 0);
    for (std::size_t k = 0; k < grid.size(); ++k)
      use[k] = std::abs(floor.distance(grid.points[k].cast<double>())) > 0.02;
    return use;
  }
};

TEST(SegmentationTest, TwoSeparatedBoxesAreTwoObjectsWithTheirPoints) {
  Scene s(80, 60);
  const std::vector<std::size_t> a = s.lift(10, 20, 10, 20, 0.10f);  // 100 points
  const std::vector<std::size_t> b = s.lift(50, 58, 30, 40, 0.15f);  // 80 points
  const auto objects = segment_objects(s.grid, s.off_floor(), kViewpoint, {});
  ASSERT_EQ(objects.size(), 2u);
  EXPECT_EQ(objects[0], a);  // largest first, each sorted
  EXPECT_EQ(objects[1], b);
}

TEST(SegmentationTest, PointsOnTheFloorPlaneAreLeftOut) {
  // A floor patch of 0.2 × 0.2 m would itself pass the size filters as an object.
  Scene s(20, 20);
  const std::vector<std::size_t> box = s.lift(5, 10, 5, 10, 0.1f);
  const auto objects = segment_objects(s.grid, s.off_floor(), kViewpoint, {});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0], box);
  // Without the floor removed, the patch is an object of its own.
  const auto with_floor =
      segment_objects(s.grid, std::vector<char>(s.grid.size(), 1), kViewpoint, {});
  ASSERT_EQ(with_floor.size(), 2u);
  EXPECT_EQ(with_floor[0].size(), 400u - 25u);
  EXPECT_EQ(with_floor[1], box);
}

TEST(SegmentationTest, ObjectsBelowMinPointsAreDropped) {
  Scene s(60, 40);
  const std::vector<std::size_t> fifteen = s.lift(5, 8, 5, 10, 0.1f);      // 3 × 5
  const std::vector<std::size_t> fourteen = s.lift(30, 32, 20, 27, 0.1f);  // 2 × 7
  SegmentOptions o;
  ASSERT_EQ(o.min_points, 15);
  const auto objects = segment_objects(s.grid, s.off_floor(), kViewpoint, o);
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0], fifteen);
  o.min_points = 14;
  const auto both = segment_objects(s.grid, s.off_floor(), kViewpoint, o);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[1], fourteen);
}

TEST(SegmentationTest, SpecksAndWallRemnantsAreDroppedByExtent) {
  Scene s(100, 80);
  // A speck: 25 points within 1 cm (min_extent is 4 cm).
  for (std::size_t k : s.lift(5, 10, 5, 10, 0.1f)) {
    const int i = static_cast<int>(k % s.grid.width), j = static_cast<int>(k / s.grid.width);
    s.grid.points[k] = Eigen::Vector3f(1.05f + 0.002f * (j - 5), 0.05f + 0.002f * (i - 5), 0.1f);
  }
  // A wall remnant 0.7 m long (max_extent is 0.6 m), and a box that passes.
  s.lift(40, 43, 0, 70, 0.3f);
  const std::vector<std::size_t> box = s.lift(70, 80, 30, 40, 0.1f);
  const auto objects = segment_objects(s.grid, s.off_floor(), kViewpoint, {});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0], box);
}

TEST(SegmentationTest, HolesAreNeverPartOfAnObject) {
  Scene s(40, 40);
  std::vector<std::size_t> box = s.lift(10, 20, 10, 20, 0.1f);
  const std::size_t hole = s.grid.index(15, 15);
  s.grid.points[hole] = PointGrid::hole();
  box.erase(std::find(box.begin(), box.end(), hole));
  std::vector<char> use = s.off_floor();
  use[hole] = 1;  // even when the mask would take it
  const auto objects = segment_objects(s.grid, use, kViewpoint, {});
  ASSERT_EQ(objects.size(), 1u);
  EXPECT_EQ(objects[0], box);
}

TEST(SegmentationTest, NeighboursJoinOnlyWithinTheGap) {
  // Two 10 × 10 patches in neighbouring columns; the second is shifted across by `shift`, so
  // their nearest points lie kSpacing + shift apart. At x ≈ 1.1 m the join gap is
  // max_gap + gap_per_metre · 1.1 = 33 mm.
  SegmentOptions o;
  o.merge_gap = 0.0;  // the join rule alone
  for (const auto& [shift, pieces] : {std::pair{0.005, 1u}, std::pair{0.030, 2u}}) {
    Scene s(40, 30);
    s.lift(10, 20, 5, 15, 0.1f);
    for (std::size_t k : s.lift(20, 30, 5, 15, 0.1f)) s.grid.points[k].y() += shift;
    const auto objects = segment_objects(s.grid, s.off_floor(), kViewpoint, o);
    EXPECT_EQ(objects.size(), pieces) << "shift " << shift;
  }
}

TEST(SegmentationTest, CapBeyondItsBodyJoinsButAPieceBesideItDoesNot) {
  // A body 0.2 m long along x (5 × 20 points) and a piece of 5 × 4 points 45 mm away: beyond
  // the join gap, within merge_gap (60 mm). On the body's axis it is its cap; beside the body
  // (85 mm off its axis, merge_off_axis is 50 mm) it is something else.
  const auto body_and = [](bool on_axis) {
    PointGrid g(12, 26);
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 5; ++i)
        g.at(i, j) = Eigen::Vector3f(static_cast<float>(1.0 + kSpacing * j),
                                     static_cast<float>(kSpacing * i), 0.1f);
    for (int j = 0; j < 4; ++j)
      for (int i = 0; i < 5; ++i) {
        if (on_axis)  // grid rows 22..25: beyond the body's end at x = 1.19
          g.at(i, 22 + j) = Eigen::Vector3f(static_cast<float>(1.235 + kSpacing * j),
                                            static_cast<float>(kSpacing * i), 0.1f);
        else  // grid columns 7..11: beside the body's edge at y = 0.04
          g.at(7 + i, 8 + j) = Eigen::Vector3f(static_cast<float>(1.08 + kSpacing * j),
                                               static_cast<float>(0.085 + kSpacing * i), 0.1f);
      }
    return segment_objects(g, std::vector<char>(g.size(), 1), kViewpoint, {});
  };
  const auto cap = body_and(true);
  ASSERT_EQ(cap.size(), 1u);
  EXPECT_EQ(cap[0].size(), 120u);
  const auto beside = body_and(false);
  ASSERT_EQ(beside.size(), 2u);
  EXPECT_EQ(beside[0].size(), 100u);
  EXPECT_EQ(beside[1].size(), 20u);
}

TEST(SegmentationTest, OptionsValidateNamesTheBadField) {
  EXPECT_EQ(SegmentOptions{}.validate(), "");
  SegmentOptions o;
  o.window = 0;
  EXPECT_NE(o.validate().find("window"), std::string::npos);
  o = {};
  o.max_extent = o.min_extent;
  EXPECT_NE(o.validate().find("min_extent < max_extent"), std::string::npos);
  o = {};
  o.min_points = 0;
  EXPECT_NE(o.validate().find("min_points"), std::string::npos);
}

}  // namespace
}  // namespace osr::cloud
