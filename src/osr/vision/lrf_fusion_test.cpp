#include "osr/vision/lrf_fusion.hpp"

#include <gtest/gtest.h>

namespace osr::vision {
namespace {

ScoredBox scored(cv::Rect box, double confidence) { return {box, {LitterKind::kCan, confidence}}; }

// Inside the reach a detection needs a body or a high vote share; outside it the camera
// alone decides. A confirmed detection takes its body's centre.
TEST(LrfFusionConfirmTest, BodiesConfirmAndRefuteDetectionsInsideTheReach) {
  LrfBody body;
  body.centre = Eigen::Vector3d(1.0, 0.2, 0.05);
  FusionScores s;
  s.reach = {{0, 200}, {640, 200}, {640, 480}, {0, 480}};  // the lower part of the frame
  s.body_boxes = {cv::Rect2d(100, 300, 40, 60)};
  s.scored = {scored({102, 302, 40, 58}, 0.7),  // the body's object
              scored({400, 300, 40, 60}, 0.7),  // inside, no body, not sure enough: refuted
              scored({500, 300, 40, 60}, 0.9),  // inside, no body, sure: kept
              scored({300, 50, 40, 60}, 0.7)};  // outside the reach: the camera's
  CascadeOptions cascade;
  cascade.min_confidence = 0.6;
  FusionOptions o;
  o.keep_unconfirmed = 0.85;
  const auto out = confirm_with_bodies(s, {body}, cascade, o);
  ASSERT_EQ(out.size(), 3u);
  // Most confident first.
  EXPECT_EQ(out[0].detection.box, cv::Rect2d(500, 300, 40, 60));
  EXPECT_TRUE(out[0].inside_reach);
  EXPECT_FALSE(out[0].centre_robot);
  bool confirmed = false, outside = false;
  for (const FusedDetection& f : out) {
    if (f.detection.box == cv::Rect2d(102, 302, 40, 58)) {
      confirmed = true;
      ASSERT_TRUE(f.centre_robot);
      EXPECT_EQ(*f.centre_robot, body.centre);
    }
    if (f.detection.box == cv::Rect2d(300, 50, 40, 60)) outside = !f.inside_reach;
    EXPECT_NE(f.detection.box, cv::Rect2d(400, 300, 40, 60));
  }
  EXPECT_TRUE(confirmed);
  EXPECT_TRUE(outside);
  FusionScores other = s;
  other.body_boxes.clear();
  EXPECT_ANY_THROW(confirm_with_bodies(other, {body}, cascade, o));
}

TEST(LrfFusionConfirmTest, BadOptionsAreRejected) {
  FusionOptions o;
  EXPECT_TRUE(o.validate().empty());
  o.match_iou = 0;
  EXPECT_FALSE(o.validate().empty());
  o = {};
  o.keep_unconfirmed = 1.5;
  EXPECT_FALSE(o.validate().empty());
}

}  // namespace
}  // namespace osr::vision
