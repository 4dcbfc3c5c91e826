#include "osr/vision/camshift_tracker.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tracking_test_util.hpp"

namespace osr::vision {
namespace {

using namespace testing;  // the blob frames of tracking_test_util.hpp

// The blob's box on frame t of a known path: 4 px/frame right, a sine up and down.
cv::Rect2d path_box(int t) { return {40 + 4.0 * t, 100 + 25 * std::sin(t / 6.0), 30, 44}; }

TEST(CamShiftTrackerTest, FollowsABlobAlongAKnownPathWithinAFewPixels) {
  constexpr double kTolerancePx = 3.0;  // the ellipse's rasterisation and the grey noise
  CamShiftTracker tracker;
  TrackStep s = tracker.init(blob_frame({{path_box(0), kOrange}}, {}, 0), path_box(0));
  ASSERT_FALSE(s.lost());
  for (int t = 1; t < 40; ++t) {
    s = tracker.update(blob_frame({{path_box(t), kOrange}}, {}, t));
    ASSERT_FALSE(s.lost()) << "frame " << t << ": " << to_string(s.loss);
    EXPECT_LT(cv::norm(centre_of(s.box) - centre_of(path_box(t))), kTolerancePx) << "frame " << t;
    EXPECT_NEAR(s.box.width, 30, 3) << "frame " << t;
  }
}

TEST(CamShiftTrackerTest, ScalesTheBoxWithTheBlob) {
  CamShiftTracker tracker;
  const cv::Rect2d first(100, 80, 30, 40);
  tracker.init(blob_frame({{first, kOrange}}, {}, 0), first);
  TrackStep s;
  // Grows by 2 % a frame (the robot driving toward it) to 1.5× its size.
  cv::Rect2d b = first;
  for (int t = 1; t <= 21; ++t) {
    const double g = std::pow(1.02, t);
    b = cv::Rect2d(115 - 15 * g, 100 - 20 * g, 30 * g, 40 * g);
    s = tracker.update(blob_frame({{b, kOrange}}, {}, t));
    ASSERT_FALSE(s.lost());
  }
  EXPECT_NEAR(s.box.width / b.width, 1.0, 0.1);
  EXPECT_NEAR(s.box.height / b.height, 1.0, 0.1);
}

TEST(CamShiftTrackerTest, ATargetLeavingTheImageIsReportedLost) {
  CamShiftTracker tracker;
  const cv::Rect2d first(200, 100, 30, 40);
  tracker.init(blob_frame({{first, kOrange}}, {}, 0), first);
  int lost_at = -1;
  for (int t = 1; t < 40 && lost_at < 0; ++t) {
    const cv::Rect2d b = first + cv::Point2d(6.0 * t, 0);
    const TrackStep s = tracker.update(blob_frame({{b, kOrange}}, {}, t));
    if (s.lost()) {
      lost_at = t;
      break;
    }
    // Never on the background: while tracked, the box overlaps what is left of the blob.
    EXPECT_GT((s.box & b).area(), 0) << "frame " << t;
  }
  // The blob is wholly out from x = 320, frame 20; §4.3's rule: lost within 2 frames of that.
  ASSERT_GE(lost_at, 0);
  EXPECT_LE(lost_at, 22);
  EXPECT_FALSE(tracker.tracking());
  EXPECT_TRUE(tracker.update(blob_frame({}, {}, 50)).lost());
}

TEST(CamShiftTrackerTest, AnOccluderCoveringTheTargetMakesItLost) {
  CamShiftTracker tracker;
  const cv::Rect2d b(100, 100, 30, 40);
  tracker.init(blob_frame({{b, kOrange}}, {}, 0), b);
  EXPECT_FALSE(tracker.update(blob_frame({{b, kOrange}}, {}, 1)).lost());
  const TrackStep s = tracker.update(blob_frame({{b, kOrange}}, {cv::Rect(90, 90, 60, 60)}, 2));
  EXPECT_TRUE(s.lost());
  EXPECT_EQ(s.loss, LossReason::kLowMass);
}

TEST(CamShiftTrackerTest, ABoxWithoutHueCannotBeTracked) {
  CamShiftTracker tracker;
  const TrackStep s = tracker.init(blob_frame({}, {}, 0), {100, 100, 30, 40});
  EXPECT_TRUE(s.lost());
  EXPECT_FALSE(tracker.tracking());
}

TEST(CamShiftTrackerTest, LossRulesFireInTheirOrder) {
  TrackEvidence e;
  e.mass_px = 500;
  e.mean_probability = 0.5;
  e.window = {10, 10, 30, 30};
  e.initial_mass_px = 600;
  e.initial_area_px = 900;
  const LossOptions o;
  EXPECT_EQ(check_loss(e, o), LossReason::kNone);
  TrackEvidence x = e;
  x.mass_px = 100;  // below 25 % of 600
  EXPECT_EQ(check_loss(x, o), LossReason::kLowMass);
  x = e;
  x.mean_probability = 0.02;
  EXPECT_EQ(check_loss(x, o), LossReason::kLowProbability);
  x = e;
  x.window = {10, 10, 6, 150};
  EXPECT_EQ(check_loss(x, o), LossReason::kCollapsed);
  x = e;
  x.window = {0, 0, 100, 100};  // 10000 > 6 × 900
  EXPECT_EQ(check_loss(x, o), LossReason::kExploded);
  x = e;
  x.shift = {50, 0};  // > 20 + 0.75 × 30
  EXPECT_EQ(check_loss(x, o), LossReason::kJumped);
  x = e;
  x.border_frames = 2;
  EXPECT_EQ(check_loss(x, o), LossReason::kAtBorder);
}

}  // namespace
}  // namespace osr::vision
