#include "osr/eval/scan_bench.hpp"

#include <gtest/gtest.h>

namespace osr::eval {
namespace {

TEST(ScanBenchTest, FloorF1CountsTheFloorLabelledValidPoints) {
  PointGrid grid(4, 1);
  grid.labels = {kLabelFloor, kLabelFloor, kLabelWall, kLabelFloor};
  for (int i = 0; i < 3; ++i) grid.at(i, 0) = {1.0f * i, 0, 0};  // point 3 is a hole
  // Truth: points 0 and 1. Inliers {0, 2}: precision 1/2, recall 1/2.
  EXPECT_DOUBLE_EQ(floor_f1(grid, {0, 2}), 0.5);
  EXPECT_DOUBLE_EQ(floor_f1(grid, {0, 1}), 1.0);
  EXPECT_DOUBLE_EQ(floor_f1(grid, {}), 0.0);
}

TEST(ScanBenchTest, FloorInliersAreThoseOfTheFirstNearlyHorizontalPlane) {
  cloud::PlaneSet planes;
  cloud::Plane wall, floor;
  wall.normal = {1, 0, 0};
  wall.inliers = {7};
  floor.normal = Eigen::Vector3d(0.1, 0, 1).normalized();  // 5.7° from z
  floor.inliers = {1, 2};
  planes.planes = {wall, floor};
  EXPECT_EQ(floor_inliers(planes), (std::vector<std::size_t>{1, 2}));
  planes.planes = {wall};
  EXPECT_TRUE(floor_inliers(planes).empty());
}

TEST(ScanBenchTest, BenchCloudHoldsAboutTheAskedPointsWithTruthLabels) {
  const PointGrid grid = scan_bench_cloud(20000);
  EXPECT_EQ(grid.width, 485);  // the chapter's 170°
  EXPECT_NEAR(static_cast<double>(grid.size()), 20000.0, 485.0);
  ASSERT_TRUE(grid.has_labels());
  std::size_t floor = 0;
  for (std::uint32_t l : grid.labels) floor += l == kLabelFloor;
  EXPECT_GT(floor, grid.size() / 4);  // the floor fills most of a downward sweep
}

}  // namespace
}  // namespace osr::eval
