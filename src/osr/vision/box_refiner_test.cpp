#include "osr/vision/box_refiner.hpp"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>
#include <random>

#include "osr/core/error.hpp"
#include "osr/vision/litter_cascade.hpp"
#include "osr/vision/subspace_detector.hpp"

namespace osr::vision {
namespace {

TEST(BoxRefinerTest, OffsetsMoveABoxOntoItsTruthAndBack) {
  const cv::Rect2d p(10, 20, 40, 30), g(18, 14, 52, 21);
  const cv::Rect2d back = apply_offsets(p, box_offsets(p, g));
  EXPECT_NEAR(back.x, g.x, 1e-9);
  EXPECT_NEAR(back.y, g.y, 1e-9);
  EXPECT_NEAR(back.width, g.width, 1e-9);
  EXPECT_NEAR(back.height, g.height, 1e-9);
}

// Offsets that are an exact linear function of the features are learned (up to the ridge's
// small shrinkage), and clipped at max_offset.
TEST(BoxRefinerTest, LearnsALinearMapFromFeaturesToOffsets) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  const int n = 400, f = 6;
  cv::Mat rows(n, f, CV_32F);
  std::vector<cv::Rect2d> boxes, truths;
  auto offsets_of = [](const float* v) {
    return std::array<double, 4>{0.2 * v[0] - 0.1 * v[3], 0.15 * v[1], 0.1 * v[2] + 0.05,
                                 -0.2 * v[4] + 0.1 * v[5]};
  };
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < f; ++k) rows.at<float>(i, k) = static_cast<float>(u(rng));
    const cv::Rect2d b(100 + 50 * u(rng), 80 + 40 * u(rng), 40 + 10 * u(rng), 30 + 5 * u(rng));
    boxes.push_back(b);
    truths.push_back(apply_offsets(b, offsets_of(rows.ptr<float>(i))));
  }
  BoxRefinerOptions o;
  o.ridge = 1e-6;
  const BoxRefiner r = BoxRefiner::train(rows, boxes, truths, o);
  ASSERT_TRUE(r.trained());
  cv::Mat row(1, f, CV_32F);
  for (int k = 0; k < f; ++k) row.at<float>(0, k) = static_cast<float>(u(rng));
  const auto want = offsets_of(row.ptr<float>());
  const auto got = r.offsets(row);
  for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[k], want[k], 1e-3) << k;
  // Far outside the training data the offsets are clipped.
  row.setTo(1e4);
  for (double t : r.offsets(row)) EXPECT_LE(std::abs(t), o.max_offset + 1e-12);
  // Bad input.
  EXPECT_THROW(r.offsets(cv::Mat(1, f + 1, CV_32F, cv::Scalar(0))), ContractViolation);
  EXPECT_THROW(BoxRefiner::train(rows, boxes, {}, o), ContractViolation);
  std::vector<cv::Rect2d> flat = truths;
  flat[3].height = 0;
  EXPECT_THROW(BoxRefiner::train(rows, boxes, flat, o), ContractViolation);
  o.ridge = 0;
  EXPECT_THROW(BoxRefiner::train(rows, boxes, truths, o), InvalidOptions);
}

// A bright bottle on grainy grey ground, at a place fixed by the seed.
cv::Mat bottle_scene(std::uint64_t seed, cv::Rect& bottle) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> grain(0, 6);
  std::uniform_int_distribution<int> at(20, 150);
  cv::Mat bgr(240, 320, CV_8UC3);
  for (int r = 0; r < bgr.rows; ++r)
    for (int c = 0; c < bgr.cols; ++c)
      bgr.at<cv::Vec3b>(r, c) = cv::Vec3b::all(cv::saturate_cast<uchar>(100 + grain(rng)));
  bottle = cv::Rect(at(rng) + 60, at(rng) / 2 + 40, 64, 24);
  cv::ellipse(bgr,
              cv::RotatedRect(cv::Point2f(bottle.x + 32.f, bottle.y + 12.f), cv::Size2f(63, 23), 0),
              cv::Scalar(225, 230, 235), cv::FILLED);
  return bgr;
}

// Loose boxes around a bottle (shifted, too wide, too narrow) are moved onto it by a refiner
// trained on the verifier's features of other scenes' loose boxes.
TEST(BoxRefinerTest, MovesLooseBoxesOfUnseenScenesOntoTheBottle) {
  VerifierOptions vo;
  std::mt19937_64 rng(3);
  auto loose = [&](const cv::Rect& b) { return cv::Rect(randomly_moved(cv::Rect2d(b), rng)); };
  cv::Mat rows;
  std::vector<cv::Rect2d> boxes, truths;
  for (int s = 0; s < 30; ++s) {
    cv::Rect bottle;
    const cv::Mat bgr = bottle_scene(100 + s, bottle);
    for (int j = 0; j < 12; ++j) {
      const cv::Rect b = loose(bottle);
      rows.push_back(LitterVerifier::features(bgr, b, vo));
      boxes.emplace_back(b);
      truths.emplace_back(bottle);
    }
  }
  const BoxRefiner r = BoxRefiner::train(rows, boxes, truths, {});
  double before = 0, after = 0;
  int tests = 0;
  for (int s = 0; s < 5; ++s) {
    cv::Rect bottle;
    const cv::Mat bgr = bottle_scene(900 + s, bottle);
    for (int j = 0; j < 8; ++j, ++tests) {
      const cv::Rect b = loose(bottle);
      before += intersection_over_union(b, bottle);
      after += intersection_over_union(r.refine(b, LitterVerifier::features(bgr, b, vo)), bottle);
    }
  }
  before /= tests;
  after /= tests;
  EXPECT_GT(after, before + 0.15) << "mean IoU " << before << " -> " << after;
  EXPECT_GT(after, 0.7);
  std::printf("mean IoU of the loose boxes %.3f, refined %.3f\n", before, after);

  // In the cascade: a box the verifier likes enough is moved and the moved box scored too.
  cv::Mat vrows;
  std::vector<int> labels;
  for (int s = 0; s < 10; ++s) {
    cv::Rect bottle;
    const cv::Mat bgr = bottle_scene(100 + s, bottle);
    vrows.push_back(LitterVerifier::features(bgr, bottle, vo));
    labels.push_back(static_cast<int>(LitterKind::kBottleLying));
    vrows.push_back(LitterVerifier::features(bgr, cv::Rect(5, 5, 40, 20), vo));
    labels.push_back(0);
  }
  vo.trees = 10;
  const LitterVerifier v = LitterVerifier::train(vrows, labels, vo);
  cv::Rect bottle;
  const cv::Mat bgr = bottle_scene(950, bottle);
  const cv::Rect off(bottle.x + 12, bottle.y - 5, bottle.width, bottle.height + 8);
  const auto plain = score_boxes(bgr, {off}, v);
  ASSERT_EQ(plain.size(), 1u);
  const auto moved = score_boxes(bgr, {off}, v, &r, 0);
  ASSERT_EQ(moved.size(), 2u);
  EXPECT_EQ(moved[0].box, off);
  EXPECT_GT(intersection_over_union(moved[1].box, bottle), intersection_over_union(off, bottle));
}

}  // namespace
}  // namespace osr::vision
