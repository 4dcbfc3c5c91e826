#include "osr/eval/track_scoring.hpp"

#include <gtest/gtest.h>

namespace osr::eval {
namespace {

TEST(TrackScorerTest, CountsSuccessLossesReacquisitionAndIdentitySwitches) {
  TrackScorer s("loop", "test");
  s.begin_sequence();
  const cv::Rect2d truth(100, 100, 40, 40);
  auto frame = [&](std::optional<cv::Rect2d> box, int id, bool lost, bool visible = true) {
    ScoredFrame f;
    f.truth = truth;
    f.visible = visible;
    f.box = box;
    f.id = id;
    f.lost = lost;
    f.ms = 2;
    return f;
  };
  s.add(frame(truth, 1, false));                       // hit
  s.add(frame(truth + cv::Point2d(4, 0), 1, false));   // hit, 4 px off
  s.add(frame(std::nullopt, -1, true));                // lost
  s.add(frame(std::nullopt, -1, false, false));        // hidden: not counted
  s.add(frame(truth + cv::Point2d(30, 0), 2, false));  // IoU 0.14: miss
  s.add(frame(truth, 2, false));                       // back: 3 frames after the loss, new id
  const TrackFigures f = s.figures();
  EXPECT_EQ(f.visible_frames, 5);
  EXPECT_DOUBLE_EQ(f.success_rate, 3.0 / 5.0);
  EXPECT_EQ(f.losses, 1);
  ASSERT_TRUE(f.reacquire_frames);
  EXPECT_DOUBLE_EQ(*f.reacquire_frames, 3.0);
  EXPECT_EQ(f.never_reacquired, 0);
  EXPECT_EQ(f.identity_switches, 1);
  EXPECT_DOUBLE_EQ(f.center_error_px, 2.0);  // median of 0, 4, 30, 0
  EXPECT_DOUBLE_EQ(f.ms_per_frame, 2.0);
}

TEST(TrackScorerTest, ALossNotRecoveredBeforeTheEndIsNeverReacquired) {
  TrackScorer s("peer", "test");
  s.begin_sequence();
  ScoredFrame f;
  f.truth = cv::Rect2d(0, 0, 10, 10);
  f.visible = true;
  f.lost = true;
  s.add(f);
  s.begin_sequence();
  EXPECT_EQ(s.figures().never_reacquired, 1);
  EXPECT_FALSE(s.figures().reacquire_frames);
}

}  // namespace
}  // namespace osr::eval
