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
  // The confirmed first, with the body's box; then the unconfirmed, most confident first.
  EXPECT_EQ(out[0].detection.box, s.body_boxes[0]);
  EXPECT_EQ(out[1].detection.box, cv::Rect2d(500, 300, 40, 60));
  EXPECT_TRUE(out[1].inside_reach);
  EXPECT_FALSE(out[1].centre_robot);
  bool confirmed = false, outside = false;
  for (const FusedDetection& f : out) {
    if (f.detection.box == *s.body_boxes[0]) {
      confirmed = true;
      ASSERT_TRUE(f.centre_robot);
      EXPECT_EQ(*f.centre_robot, body.centre);
      EXPECT_DOUBLE_EQ(f.detection.confidence, 0.7);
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

// A body confirming a piece of its object (a cap, a label) reports the whole object with the
// body's box, and a loose box around it that no body confirms, though more confident, does not
// suppress it; with box_from_body off the confirmed detection keeps the camera's box.
TEST(LrfFusionConfirmTest, AConfirmedDetectionTakesTheBodysBoxAndOutranksTheUnconfirmed) {
  LrfBody body;
  body.centre = Eigen::Vector3d(1.0, 0.0, 0.03);
  body.axis = Eigen::Vector3d::UnitX();
  body.length = 0.21;
  body.radius = 0.033;
  FusionScores s;
  s.reach = {{0, 200}, {640, 200}, {640, 480}, {0, 480}};
  s.body_boxes = {cv::Rect2d(100, 300, 80, 40)};
  s.scored = {{{100, 300, 44, 38}, {LitterKind::kBottleStanding, 0.8}},  // a piece: IoU 0.52
              {{60, 260, 200, 120}, {LitterKind::kBottleLying, 0.95}}};  // loose, IoU 0.13
  CascadeOptions cascade;
  cascade.min_confidence = 0.6;
  const auto out = confirm_with_bodies(s, {body}, cascade);
  ASSERT_EQ(out.size(), 1u);  // the loose box is the piece rule's now
  EXPECT_EQ(out[0].detection.box, s.body_boxes[0]);
  EXPECT_DOUBLE_EQ(out[0].detection.confidence, 0.8);
  // The body lies and is a bottle's length: a lying bottle whatever the verifier said.
  EXPECT_EQ(out[0].detection.kind, LitterKind::kBottleLying);
  ASSERT_TRUE(out[0].centre_robot);
  FusionOptions camera_box;
  camera_box.box_from_body = false;
  const auto kept = confirm_with_bodies(s, {body}, cascade, camera_box);
  ASSERT_EQ(kept.size(), 1u);
  EXPECT_EQ(kept[0].detection.box, cv::Rect2d(100, 300, 44, 38));
}

// A body fitted to part of its object projects to a box off the object: the camera's box
// is kept where the verifier is camera_box_margin surer of it than of the body's box.
TEST(LrfFusionConfirmTest, TheCamerasBoxIsKeptWhereTheVerifierIsSurerOfIt) {
  LrfBody body;
  body.centre = Eigen::Vector3d(1.6, -0.8, 0.03);
  FusionScores s;
  s.reach = {{0, 0}, {640, 0}, {640, 480}, {0, 480}};
  s.body_boxes = {cv::Rect2d(577, 109, 44, 25)};
  s.scored = {{{580, 104, 36, 28}, {LitterKind::kBottleLying, 0.95}}};  // IoU 0.65
  CascadeOptions cascade;
  cascade.min_confidence = 0.6;
  FusionOptions o;
  o.camera_box_margin = 0.1;
  s.body_confidence = {0.5};  // the verifier is 0.45 surer of the camera's box
  auto out = confirm_with_bodies(s, {body}, cascade, o);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].detection.box, cv::Rect2d(580, 104, 36, 28));
  ASSERT_TRUE(out[0].centre_robot);  // still the body's centre
  s.body_confidence = {0.9};
  out = confirm_with_bodies(s, {body}, cascade, o);
  ASSERT_EQ(out.size(), 1u);
  EXPECT_EQ(out[0].detection.box, s.body_boxes[0]);
}

// A lying bottle behind a standing one: its box lies inside the standing bottle's, but their
// bodies are 1.2 m apart, so the piece rule keeps both; bodies closer than same_object_m are
// one object and it drops the larger box as before.
TEST(LrfFusionConfirmTest, DetectionsOfBodiesFarApartDontSuppressEachOther) {
  LrfBody near, far;
  near.centre = Eigen::Vector3d(0.63, 0.31, 0.16);
  far.centre = Eigen::Vector3d(1.82, 0.62, 0.04);
  FusionScores s;
  s.reach = {{0, 0}, {640, 0}, {640, 480}, {0, 480}};
  s.body_boxes = {cv::Rect2d(41, 67, 135, 265), cv::Rect2d(136, 91, 28, 28)};
  s.scored = {{{41, 68, 135, 266}, {LitterKind::kBottleStanding, 0.78}},
              {{136, 91, 28, 28}, {LitterKind::kBottleLying, 0.81}}};
  CascadeOptions cascade;
  cascade.min_confidence = 0.6;
  FusionOptions o;
  o.same_object_m = 0.2;
  EXPECT_EQ(confirm_with_bodies(s, {near, far}, cascade, o).size(), 2u);
  o.same_object_m = 2.0;
  const auto one = confirm_with_bodies(s, {near, far}, cascade, o);
  ASSERT_EQ(one.size(), 1u);
  EXPECT_EQ(one[0].detection.box, s.body_boxes[1]);
}

LrfBody body_of(Eigen::Vector3d axis, double length, double radius) {
  LrfBody b;
  b.centre = Eigen::Vector3d(1.2, 0, axis.z() > 0.5 ? length / 2 : radius);
  b.axis = axis.normalized();
  b.length = length;
  b.radius = radius;
  return b;
}

// The catalogue's sizes (sim/litter_catalog): cans 122 and 168 × r 33 mm, a 500 ml bottle
// 205 × r 32.5 mm, a 350 ml bottle 160 × r 29 mm.
TEST(LrfFusionKindTest, TheBodysShapeGivesTheKindWhereItTells) {
  const Eigen::Vector3d up = Eigen::Vector3d::UnitZ(), along = Eigen::Vector3d(1, 1, 0);
  const Eigen::Vector3d tilted(0.3, 0, 1);  // 17° from the floor normal: standing
  // Standing: the height and radius tell a can from a bottle, whatever the verifier said.
  EXPECT_EQ(fused_kind(body_of(up, 0.122, 0.033), LitterKind::kBottleLying), LitterKind::kCan);
  EXPECT_EQ(fused_kind(body_of(tilted, 0.168, 0.034), LitterKind::kBottleStanding),
            LitterKind::kCan);
  EXPECT_EQ(fused_kind(body_of(up, 0.205, 0.0325), LitterKind::kCan), LitterKind::kBottleStanding);
  EXPECT_EQ(fused_kind(body_of(up, 0.160, 0.026), LitterKind::kCan), LitterKind::kBottleStanding);
  EXPECT_TRUE(body_shape_kind(body_of(tilted, 0.2, 0.03)).standing);
  // Lying: the verifier says can or bottle (lying cans and bottles overlap in length and
  // radius), the axis says lying.
  EXPECT_FALSE(body_shape_kind(body_of(along, 0.118, 0.032)).can.has_value());
  EXPECT_EQ(fused_kind(body_of(along, 0.118, 0.032), LitterKind::kCan), LitterKind::kCan);
  EXPECT_EQ(fused_kind(body_of(along, 0.118, 0.032), LitterKind::kBottleLying),
            LitterKind::kBottleLying);
  EXPECT_EQ(fused_kind(body_of(along, 0.205, 0.0325), LitterKind::kBottleLying),
            LitterKind::kBottleLying);
  // The verifier's "standing" on a lying body: the axis says lying.
  EXPECT_EQ(fused_kind(body_of(along, 0.160, 0.031), LitterKind::kBottleStanding),
            LitterKind::kBottleLying);
  EXPECT_FALSE(body_shape_kind(body_of(along, 0.160, 0.031)).standing);
}

TEST(LrfFusionConfirmTest, BadOptionsAreRejected) {
  FusionOptions o;
  EXPECT_TRUE(o.validate().empty());
  o.match_iou = 0;
  EXPECT_FALSE(o.validate().empty());
  o = {};
  o.keep_unconfirmed = 1.5;
  EXPECT_FALSE(o.validate().empty());
  o = {};
  o.standing_angle_deg = 90;
  EXPECT_FALSE(o.validate().empty());
  o = {};
  o.can_max_radius = 0.02;  // below can_min_radius
  EXPECT_FALSE(o.validate().empty());
  o = {};
  o.can_max_height = 0;
  EXPECT_FALSE(o.validate().empty());
  o = {};
  o.same_object_m = -1;
  EXPECT_FALSE(o.validate().empty());
  o = {};
  o.camera_box_margin = -0.1;
  EXPECT_FALSE(o.validate().empty());
}

}  // namespace
}  // namespace osr::vision
