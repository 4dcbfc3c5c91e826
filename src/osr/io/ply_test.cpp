#include "osr/io/ply.hpp"

#include <gtest/gtest.h>

#include <cstring>

#include "osr/io/config_error.hpp"

namespace osr::io {
namespace {

TEST(PlyTest, WritesValidPointsWithTheirLabelColours) {
  PointGrid grid(3, 1);
  grid.points[0] = {1, 2, 3};
  grid.points[2] = {-1, 0.5f, 0};
  const std::string ply = format_ply(grid, {1, 0, 101});
  const std::size_t end = ply.find("end_header\n");
  ASSERT_NE(end, std::string::npos);
  EXPECT_NE(ply.find("element vertex 2\n"), std::string::npos);
  const std::string body = ply.substr(end + 11);
  ASSERT_EQ(body.size(), 2u * 15);
  float xyz[3];
  std::memcpy(xyz, body.data() + 15, 12);
  EXPECT_EQ(xyz[0], -1.f);
  EXPECT_EQ(xyz[1], 0.5f);
  const auto floor = label_rgb(1), object = label_rgb(101);
  EXPECT_EQ(static_cast<std::uint8_t>(body[12]), floor[0]);
  EXPECT_EQ(static_cast<std::uint8_t>(body[15 + 13]), object[1]);
  EXPECT_NE(label_rgb(100), label_rgb(101));
  EXPECT_THROW(format_ply(grid, {1, 2}), InputError);
}

}  // namespace
}  // namespace osr::io
