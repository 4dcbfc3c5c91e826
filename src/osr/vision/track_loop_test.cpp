#include "osr/vision/track_loop.hpp"

#include <gtest/gtest.h>

#include "tracking_test_util.hpp"

namespace osr::vision {
namespace {

using namespace testing;  // the blob frames of tracking_test_util.hpp

// Frame boxes as a detector handed `image` (the frame or, while tracking, a region of it)
// reports them: in the image's own pixels, only those wholly inside it.
std::vector<cv::Rect2d> as_seen_in(const cv::Mat& image, const std::vector<cv::Rect2d>& boxes) {
  cv::Size whole;
  cv::Point offset;
  image.locateROI(whole, offset);
  const cv::Rect2d inside(offset.x, offset.y, image.cols, image.rows);
  std::vector<cv::Rect2d> seen;
  for (const cv::Rect2d& b : boxes)
    if ((b & inside) == b) seen.push_back(b - cv::Point2d(offset));
  return seen;
}

// A detector that sees what the test placed: every blob less than half hidden.
struct FakeDetector {
  std::vector<Blob> blobs;
  std::vector<cv::Rect> occluders;
  std::vector<cv::Rect2d> operator()(const cv::Mat& image) const {
    std::vector<cv::Rect2d> seen;
    for (const Blob& b : blobs) {
      double hidden = 0;
      for (const cv::Rect& o : occluders) hidden += (b.box & cv::Rect2d(o)).area();
      if (hidden < 0.5 * b.box.area()) seen.push_back(b.box);
    }
    return as_seen_in(image, seen);
  }
};

TEST(TrackLoopTest, ConfirmsOverNFramesThenTracksTheCandidateNearestTheLowerEdge) {
  // The orange blob lies lower in the image (nearer the robot) than the green one.
  const std::vector<Blob> blobs = {{{60, 40, 30, 40}, kGreen}, {{200, 160, 30, 40}, kOrange}};
  FakeDetector scene{blobs, {}};
  TrackLoopOptions o;
  o.confirm_frames = 3;
  TrackLoop loop([&](const cv::Mat& f) { return scene(f); }, o);
  const cv::Mat frame = blob_frame(blobs, {}, 0);
  EXPECT_EQ(loop.step(frame).state, LoopState::kConfirm);
  EXPECT_EQ(loop.step(frame).state, LoopState::kConfirm);
  const LoopFrame f = loop.step(frame);
  ASSERT_EQ(f.state, LoopState::kTrack);
  ASSERT_TRUE(f.box);
  EXPECT_LT(cv::norm(centre_of(*f.box) - centre_of(blobs[1].box)), 2.0);
}

TEST(TrackLoopTest, NoDetectionsMeansSearch) {
  TrackLoop loop([](const cv::Mat&) { return std::vector<cv::Rect2d>{}; });
  const LoopFrame f = loop.step(blob_frame({}, {}, 0));
  EXPECT_EQ(f.state, LoopState::kSearch);
  EXPECT_FALSE(f.box);
  EXPECT_EQ(f.id, -1);
}

TEST(TrackLoopTest, AnOccluderPassingCausesLossAndReacquisitionWithTheSameIdentity) {
  // The target drifts right 2 px/frame; a grey bar sweeps across it from frame 10 to 24; a
  // green bottle further up keeps still beside it.
  FakeDetector scene;
  TrackLoopOptions o;
  o.detect_every = 3;
  TrackLoop loop([&](const cv::Mat& f) { return scene(f); }, o);
  auto target_at = [](int t) { return cv::Rect2d(100 + 2.0 * t, 120, 30, 40); };
  const Blob other{{240, 30, 24, 36}, kGreen};
  auto occluder_at = [](int t) {
    return t >= 10 && t <= 24 ? std::vector<cv::Rect>{{60 + 8 * (t - 10), 100, 50, 90}}
                              : std::vector<cv::Rect>{};
  };
  int target_id = -1, lost_frames = 0, reacquired_at = -1;
  for (int t = 0; t < 45; ++t) {
    scene.blobs = {{target_at(t), kOrange}, other};
    scene.occluders = occluder_at(t);
    const cv::Mat frame = blob_frame(scene.blobs, scene.occluders, t);
    const LoopFrame f = t == 0 ? loop.start(frame, target_at(0)) : loop.step(frame);
    if (t == 0) target_id = f.id;
    if (f.state == LoopState::kLost) ++lost_frames;
    if (f.state == LoopState::kTrack) {
      ASSERT_TRUE(f.box);
      // Half hidden or more, the colour centroid slides to the part still seen (the detector
      // would not see it either): only the less hidden frames are held to the truth.
      const cv::Rect2d truth = target_at(t);
      double hidden = 0;
      for (const cv::Rect& r : scene.occluders) hidden += (truth & cv::Rect2d(r)).area();
      if (hidden < 0.5 * truth.area()) {
        EXPECT_GT((*f.box & truth).area() / (*f.box | truth).area(), 0.5) << "frame " << t;
      }
      EXPECT_EQ(f.id, target_id) << "frame " << t;
      if (lost_frames > 0 && reacquired_at < 0) reacquired_at = t;
    }
  }
  EXPECT_GT(lost_frames, 0);
  ASSERT_GE(reacquired_at, 0);
  EXPECT_LE(reacquired_at, 24 + 1 + o.confirm_frames);
  // The green bottle has an identity of its own.
  int other_id = -1;
  for (const KnownObject& k : loop.identities().objects())
    if (cv::norm(centre_of(k.box) - centre_of(other.box)) < 2) other_id = k.id;
  EXPECT_GT(other_id, 0);
  EXPECT_NE(other_id, target_id);
  EXPECT_EQ(loop.state(), LoopState::kTrack);
}

TEST(TrackLoopTest, ATargetLeavingTheImageIsLostNotTrackedOnTheBackground) {
  TrackLoop loop(nullptr);
  const cv::Rect2d first(230, 100, 30, 40);
  loop.start(blob_frame({{first, kOrange}}, {}, 0), first);
  int lost_at = -1;
  for (int t = 1; t < 30; ++t) {
    const cv::Rect2d b = first + cv::Point2d(6.0 * t, 0);
    const LoopFrame f = loop.step(blob_frame({{b, kOrange}}, {}, t));
    if (f.state == LoopState::kLost && lost_at < 0) lost_at = t;
    if (lost_at >= 0) {
      EXPECT_NE(f.state, LoopState::kTrack) << "frame " << t;
    }
  }
  ASSERT_GE(lost_at, 0);
  EXPECT_LE(lost_at, 17);  // wholly out at x = 320: frame 15, within 2 frames of that
}

TEST(TrackLoopTest, DetectorDisagreementEndsATrackThatDriftedAway) {
  // CAMSHIFT holds an orange blob but the detector keeps seeing the object beside it.
  const cv::Rect2d blob(100, 100, 30, 40);
  TrackLoopOptions o;
  o.detect_every = 1;
  o.max_disagreements = 2;
  TrackLoop loop([](const cv::Mat& image) { return as_seen_in(image, {{128, 100, 30, 40}}); }, o);
  const cv::Mat frame = blob_frame({{blob, kOrange}}, {}, 0);
  loop.start(frame, blob);
  EXPECT_EQ(loop.step(frame).state, LoopState::kTrack);
  const LoopFrame f = loop.step(frame);
  EXPECT_EQ(f.state, LoopState::kLost);
  EXPECT_EQ(f.loss, LossReason::kDetectorDisagrees);
}

TEST(TrackLoopTest, DetectionRegionIsTheSmallestQuarterOrHalfFrameHoldingTheGrownBox) {
  const cv::Size frame(640, 480);
  // 40×30 grown by half its size on each side: 80×60, held by 160×120, centred on the box.
  EXPECT_EQ(detection_region({300, 200, 40, 30}, frame, 0.5), cv::Rect(240, 155, 160, 120));
  // 120×90 grown: 240×180, a half frame, shifted inside at the corner.
  EXPECT_EQ(detection_region({0, 0, 120, 90}, frame, 0.5), cv::Rect(0, 0, 320, 240));
  // Too large for a half frame: the whole frame.
  EXPECT_EQ(detection_region({100, 100, 300, 100}, frame, 0.5), cv::Rect(0, 0, 640, 480));
}

}  // namespace
}  // namespace osr::vision
