#include "osr/vision/litter_cascade.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "osr/vision/subspace_detector.hpp"

namespace osr::vision {
namespace {

// A grey, grainy ground with one bright elongated "bottle", one red "can" and a dark
// "shadow" band beside the bottle; fixed by the seed.
struct ToyScene {
  cv::Mat bgr;
  cv::Rect bottle, can, shadow;
};

// The bottle, its shadow and the can, drawn onto s.bgr.
void draw_objects(ToyScene& s) {
  cv::ellipse(
      s.bgr,
      cv::RotatedRect(cv::Point2f(s.bottle.x + 35.f, s.bottle.y + 11.f), cv::Size2f(69, 21), 0),
      cv::Scalar(225, 230, 235), cv::FILLED);
  cv::rectangle(s.bgr, s.shadow, cv::Scalar(55, 55, 55), cv::FILLED);
  cv::rectangle(s.bgr, s.can, cv::Scalar(40, 40, 200), cv::FILLED);
}

ToyScene toy_scene(std::uint64_t seed, cv::Point shift = {0, 0}) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> grain(0, 6);
  ToyScene s;
  s.bgr.create(240, 320, CV_8UC3);
  for (int r = 0; r < s.bgr.rows; ++r)
    for (int c = 0; c < s.bgr.cols; ++c) {
      const double g = 100 + 0.1 * r + grain(rng);
      s.bgr.at<cv::Vec3b>(r, c) =
          cv::Vec3b(cv::saturate_cast<uchar>(g + 5), cv::saturate_cast<uchar>(g),
                    cv::saturate_cast<uchar>(g - 5));
    }
  s.bottle = cv::Rect(40 + shift.x, 60 + shift.y, 70, 22);
  s.shadow = cv::Rect(40 + shift.x, 84 + shift.y, 70, 14);
  s.can = cv::Rect(200 - shift.x, 150 - shift.y, 20, 30);
  draw_objects(s);
  return s;
}

double best_iou(const std::vector<cv::Rect>& boxes, const cv::Rect& truth) {
  double best = 0;
  for (const cv::Rect& b : boxes) best = std::max(best, intersection_over_union(b, truth));
  return best;
}

TEST(LitterProposalsTest, EveryObjectOfAFixedSceneGetsATightBox) {
  const ToyScene s = toy_scene(1);
  const auto boxes = litter_proposals(s.bgr);
  EXPECT_GT(best_iou(boxes, s.bottle), 0.7);  // the bright bottle without its dark shadow
  EXPECT_GT(best_iou(boxes, s.can), 0.7);     // the colourful can
  EXPECT_LT(boxes.size(), 60u);               // proposals, not a sliding window
}

// A red cap and a clear body that is only a little brighter than the ground, with a gap of
// ground-coloured neck between them (two blobs of two masks): the best proposal's IoU with
// the whole bottle.
double whole_bottle_iou(cv::Rect cap, cv::Rect body, const ProposalOptions& o) {
  ToyScene s = toy_scene(4);
  cv::rectangle(s.bgr, cap, cv::Scalar(30, 30, 210), cv::FILLED);
  cv::rectangle(s.bgr, body, cv::Scalar(150, 155, 160), cv::FILLED);
  return best_iou(litter_proposals(s.bgr, o), cap | body);
}

TEST(LitterProposalsTest, AStandingBottleSplitIntoCapAndBodyGetsItsWholeBox) {
  const cv::Rect cap(150, 40, 12, 8), body(146, 54, 20, 50);
  ProposalOptions without;
  without.stack_overlap = 0;
  EXPECT_LT(whole_bottle_iou(cap, body, without), 0.8);
  EXPECT_GT(whole_bottle_iou(cap, body, {}), 0.85);
}

TEST(LitterProposalsTest, ALyingBottleSplitIntoCapAndBodyGetsItsWholeBoxSideways) {
  const cv::Rect cap(150, 205, 8, 12), body(164, 201, 50, 20);
  ProposalOptions with;
  with.join_sideways = true;
  EXPECT_LT(whole_bottle_iou(cap, body, {}), 0.8);
  EXPECT_GT(whole_bottle_iou(cap, body, with), 0.85);
}

TEST(LitterProposalsTest, PlainGroundGivesNoProposal) {
  ToyScene s = toy_scene(2);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> grain(0, 6);
  for (int r = 0; r < s.bgr.rows; ++r)
    for (int c = 0; c < s.bgr.cols; ++c)
      s.bgr.at<cv::Vec3b>(r, c) =
          cv::Vec3b::all(cv::saturate_cast<uchar>(100 + 0.1 * r + grain(rng)));
  EXPECT_LE(litter_proposals(s.bgr).size(), 1u);
}

// Gravel: stones of 4–9 px, light and dark, over the whole toy ground, and the toy bottle and
// can on it. Fixed thresholds mark the stones as objects; the texture gain keeps the litter.
TEST(LitterProposalsTest, TextureGainSilencesGravelAndKeepsTheLitter) {
  ToyScene s = toy_scene(5);
  std::mt19937_64 rng(6);
  std::uniform_int_distribution<int> x(0, 319), y(0, 239), r(2, 4), v(60, 150);
  for (int i = 0; i < 2500; ++i)
    cv::circle(s.bgr, {x(rng), y(rng)}, r(rng), cv::Scalar::all(v(rng)), cv::FILLED);
  draw_objects(s);  // on top of the gravel
  ProposalOptions fixed_thresholds, textured;
  fixed_thresholds.texture_gain = 0;
  textured.texture_gain = 3;
  const auto fixed = litter_proposals(s.bgr, fixed_thresholds),
             gained = litter_proposals(s.bgr, textured);
  EXPECT_GT(fixed.size(), 4 * gained.size());  // 630 against 128 as written
  EXPECT_GT(best_iou(gained, s.bottle), 0.7);
  EXPECT_GT(best_iou(gained, s.can), 0.7);
}

// Features of the toy objects (labelled) and of ground and shadow boxes (background).
void add_samples(const ToyScene& s, const VerifierOptions& o, cv::Mat& rows,
                 std::vector<int>& labels) {
  rows.push_back(LitterVerifier::features(s.bgr, s.bottle, o));
  labels.push_back(static_cast<int>(LitterKind::kBottleLying));
  rows.push_back(LitterVerifier::features(s.bgr, s.can, o));
  labels.push_back(static_cast<int>(LitterKind::kCan));
  rows.push_back(LitterVerifier::features(s.bgr, s.shadow, o));
  labels.push_back(0);
  for (const cv::Rect& g :
       {cv::Rect(150, 20, 50, 20), cv::Rect(250, 60, 30, 40), cv::Rect(20, 180, 60, 30)}) {
    rows.push_back(LitterVerifier::features(s.bgr, g, o));
    labels.push_back(0);
  }
}

TEST(LitterVerifierTest, RejectsTheHardNegativesOfAFixedSceneAndKeepsTheLitter) {
  VerifierOptions o;
  o.trees = 30;
  cv::Mat rows;
  std::vector<int> labels;
  for (int i = 0; i < 8; ++i) add_samples(toy_scene(10 + i, {3 * i, 2 * i}), o, rows, labels);
  const LitterVerifier v = LitterVerifier::train(rows, labels, o);
  const ToyScene test = toy_scene(99, {5, 3});
  const Verdict bottle = v.classify(test.bgr, test.bottle);
  EXPECT_EQ(bottle.kind, LitterKind::kBottleLying);
  EXPECT_GT(bottle.confidence, 0.5);
  EXPECT_EQ(v.classify(test.bgr, test.can).kind, LitterKind::kCan);
  EXPECT_LT(v.classify(test.bgr, test.shadow).confidence, 0.5);  // the shadow is not litter
  EXPECT_LT(v.classify(test.bgr, cv::Rect(150, 20, 50, 20)).confidence, 0.5);
  // The serialised forest gives the same verdicts.
  const LitterVerifier back = LitterVerifier::deserialise(v.serialise(), o);
  EXPECT_DOUBLE_EQ(back.classify(test.bgr, test.bottle).confidence, bottle.confidence);
  // The cascade finds the two objects, with their kinds, and nothing on the shadow.
  CascadeOptions co;
  co.min_confidence = 0.5;
  const auto found = detect_litter(test.bgr, v, co);
  int bottles = 0, cans = 0;
  for (const LitterDetection& d : found) {
    EXPECT_LT(intersection_over_union(d.box, test.shadow), 0.5);
    if (intersection_over_union(d.box, test.bottle) > 0.5 && d.kind == LitterKind::kBottleLying)
      ++bottles;
    if (intersection_over_union(d.box, test.can) > 0.5 && d.kind == LitterKind::kCan) ++cans;
  }
  EXPECT_EQ(bottles, 1);
  EXPECT_EQ(cans, 1);
  // score_boxes scores on all cores: the same verdicts, in the boxes' order, as one by one.
  std::mt19937_64 rng(5);
  std::uniform_int_distribution<int> x(0, 300), y(0, 220), side(4, 80);
  std::vector<cv::Rect> boxes;
  for (int i = 0; i < 300; ++i) boxes.emplace_back(x(rng), y(rng), side(rng), side(rng));
  const auto scored = score_boxes(test.bgr, boxes, v);
  ASSERT_EQ(scored.size(), boxes.size());
  for (size_t i = 0; i < boxes.size(); ++i) {
    EXPECT_EQ(scored[i].box, boxes[i]);
    EXPECT_EQ(scored[i].verdict.confidence, v.classify(test.bgr, boxes[i]).confidence) << i;
    EXPECT_EQ(scored[i].refined_from, -1);
  }
}

// A cap or a label scored on its own lies inside the whole bottle's box: one detection, the
// more confident; a neighbour that only touches it stays.
TEST(LitterCascadeTest, APieceInsideAMoreConfidentBoxIsDropped) {
  const Verdict v{LitterKind::kBottleStanding, 0.9};
  const std::vector<ScoredBox> scored = {{{100, 100, 40, 120}, v},
                                         {{105, 100, 30, 30}, {v.kind, 0.8}},   // its cap
                                         {{138, 180, 40, 40}, {v.kind, 0.7}}};  // a can beside
  CascadeOptions o;
  const auto kept = select_detections(scored, o);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[0].box, cv::Rect2d(100, 100, 40, 120));
  EXPECT_EQ(kept[1].box, cv::Rect2d(138, 180, 40, 40));
  o.nms_cover = 1;  // off: the cap (IoU 0.19 with the bottle) stays
  EXPECT_EQ(select_detections(scored, o).size(), 3u);
}

// A refined box and the proposal it was moved from are one object, even when they overlap too
// little for NMS (here IoU 0.25): only the more confident is a detection.
TEST(LitterCascadeTest, ARefinedBoxAndItsSourceGiveOneDetection) {
  const Verdict v{LitterKind::kBottleLying, 0.7};
  std::vector<ScoredBox> scored = {{{100, 100, 60, 20}, v},               // the proposal
                                   {{300, 300, 30, 30}, {v.kind, 0.9}}};  // another object
  ScoredBox moved{{130, 96, 60, 28}, {v.kind, 0.8}};
  moved.refined_from = 0;
  scored.push_back(moved);
  ASSERT_LT(intersection_over_union(scored[0].box, moved.box), 0.3);
  CascadeOptions o;
  auto kept = select_detections(scored, o);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[1].box, cv::Rect2d(moved.box));  // the refined box, more confident
  scored[2].verdict.confidence = 0.65;            // now the proposal is
  kept = select_detections(scored, o);
  ASSERT_EQ(kept.size(), 2u);
  EXPECT_EQ(kept[1].box, cv::Rect2d(scored[0].box));
  scored[2].refined_from = -1;  // two unrelated boxes: both stay
  EXPECT_EQ(select_detections(scored, o).size(), 3u);
}

// An orange patch of the ground's own grey level (0.299 R + 0.587 G + 0.114 B = 128: a faded
// label, a cap in the shade) has no edge in the grey image: only the chroma HOG describes it.
TEST(LitterVerifierTest, ChromaHogSeesAColourEdgeThatLightnessLacks) {
  cv::Mat bgr(64, 64, CV_8UC3, cv::Scalar(128, 128, 128));
  cv::rectangle(bgr, cv::Rect(24, 16, 16, 32), cv::Scalar(83, 100, 200), cv::FILLED);
  VerifierOptions o;
  o.chroma_hog = true;
  const cv::Mat row = LitterVerifier::features(bgr, cv::Rect(20, 12, 24, 40), o);
  ASSERT_EQ(row.cols, LitterVerifier::feature_length(o));
  const int hog = (row.cols - 9) / 2;  // lightness HOG, chroma HOG, 9 cues
  const double lightness = cv::norm(row.colRange(0, hog));
  const double chroma = cv::norm(row.colRange(hog, 2 * hog));
  EXPECT_LT(lightness, 1e-3);
  EXPECT_GT(chroma, 0.5);
  o.chroma_hog = false;
  EXPECT_EQ(LitterVerifier::feature_length(o), hog + 9);
}

TEST(LitterVerifierTest, BadTextAndBadOptionsAreRefused) {
  EXPECT_THROW(LitterVerifier::deserialise("%YAML:1.0\nnothing: 1\n", {}), std::runtime_error);
  VerifierOptions bad;
  bad.crop_size = 30;
  EXPECT_FALSE(bad.validate().empty());
  CascadeOptions c;
  c.min_confidence = 2;
  EXPECT_FALSE(c.validate().empty());
  c = {};
  c.nms_cover = 0;
  EXPECT_FALSE(c.validate().empty());
  ProposalOptions p;
  p.ground_windows.clear();
  EXPECT_FALSE(p.validate().empty());
}

}  // namespace
}  // namespace osr::vision
