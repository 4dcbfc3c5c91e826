#include "osr/sim/sequence.hpp"

#include <gtest/gtest.h>

#include "osr/io/head_config.hpp"

namespace osr::sim {
namespace {

TEST(SequenceTest, RobotDrivesTowardTheTargetWhichGrowsInTheImage) {
  SequenceOptions o;
  o.frames = 6;
  o.frame_period_s = 0.5;
  o.stop_distance_m = 0.0;  // drive through the whole sequence
  std::vector<SequenceFrame> frames;
  SceneOptions so;
  so.litter_near_m = 1.6;  // the target stays in view while the robot nears it
  run_sequence(make_street_scene(61, so), io::default_head_geometry(), o, 61,
               [&](const SequenceFrame& f) { frames.push_back(f); });
  ASSERT_EQ(frames.size(), 6u);
  const int target = frames.front().target;
  ASSERT_GE(target, 0);
  double last_x = -1;
  double first_area = 0, last_area = 0;
  for (const auto& f : frames) {
    const double x = f.truth.world_from_robot.translation().x();
    EXPECT_GT(x, last_x - 1e-12);
    last_x = x;
    const auto& box = f.truth.objects[static_cast<std::size_t>(target)].box_left;
    if (box) (f.index == 0 ? first_area : last_area) = (*box)[2] * (*box)[3];
    // The target's Σr centre gets nearer as the robot drives.
  }
  EXPECT_GT(last_x, 0.3);
  EXPECT_GT(last_area, first_area);
  EXPECT_GT(frames.back().frame.time, frames.front().frame.time);
}

}  // namespace
}  // namespace osr::sim
