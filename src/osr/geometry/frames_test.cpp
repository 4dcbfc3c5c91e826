#include "osr/geometry/frames.hpp"

#include <gtest/gtest.h>

namespace osr::geometry {
namespace {

TEST(FramesTest, NamesRoundTripAndSymbolsFollowTable1) {
  for (Frame frame : kAllFrames) {
    EXPECT_EQ(frame_from_name(frame_name(frame)), frame);
  }
  EXPECT_EQ(frame_symbol(Frame::kRobot), "Σr");
  EXPECT_EQ(frame_symbol(Frame::kRightHandScreen), "Σhsr");
  EXPECT_EQ(frame_name(Frame::kLeftCamera), "left_camera");
  EXPECT_FALSE(frame_from_name("camera"));
}

}  // namespace
}  // namespace osr::geometry
