#include "osr/core/point_grid.hpp"

#include <gtest/gtest.h>

namespace osr {
namespace {

TEST(PointGridTest, NewGridIsAllHolesAndRowMajor) {
  PointGrid grid(4, 3);
  EXPECT_EQ(grid.size(), 12u);
  EXPECT_EQ(grid.count_valid(), 0u);
  EXPECT_TRUE(grid.consistent());
  grid.at(3, 1) = {1, 2, 3};
  EXPECT_EQ(grid.index(3, 1), 7u);
  EXPECT_TRUE(grid.valid(3, 1));
  EXPECT_FALSE(grid.valid(2, 1));
  EXPECT_EQ(grid.count_valid(), 1u);
  grid.labels.resize(5);
  EXPECT_FALSE(grid.consistent());
}

}  // namespace
}  // namespace osr
