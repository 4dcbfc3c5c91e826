#include "osr/vision/detection_metrics.hpp"

#include <gtest/gtest.h>

namespace osr::vision {
namespace {

Detection det(double x, double y, double score) {
  Detection d;
  d.box = {x, y, 100, 100};
  d.score = score;
  return d;
}

TEST(DetectionMetricsTest, CountsMatchesAtIou) {
  const std::vector<cv::Rect2d> truth = {{0, 0, 100, 100}, {500, 500, 100, 100}};
  // Two detections on the first box (the weaker is a false positive), one far away.
  const auto c = match_detections({det(5, 5, 0.9), det(0, 0, 0.8), det(300, 0, 0.95)}, truth);
  EXPECT_EQ(c.true_positives, 1);
  EXPECT_EQ(c.false_positives, 2);
  EXPECT_EQ(c.false_negatives, 1);
  EXPECT_DOUBLE_EQ(c.precision(), 1.0 / 3.0);
  EXPECT_DOUBLE_EQ(c.recall(), 0.5);
  // IoU of a 40 px shift is 60·100/(2·10⁴ − 6000) ≈ 0.43 < 0.5: no match.
  EXPECT_EQ(match_detections({det(40, 0, 0.9)}, truth).true_positives, 0);
  MatchCounts none;
  EXPECT_DOUBLE_EQ(none.precision(), 1.0);
  EXPECT_DOUBLE_EQ(none.recall(), 1.0);
}

TEST(DetectionMetricsTest, DetectionsOnDontCareBoxesAreNeitherTrueNorFalse) {
  const std::vector<cv::Rect2d> truth = {{0, 0, 100, 100}};
  const std::vector<cv::Rect2d> ignore = {{300, 0, 100, 100}};
  // One on the truth, one on the don't-care box, one on neither.
  const auto c =
      match_detections({det(2, 2, 0.9), det(305, 0, 0.8), det(600, 0, 0.7)}, truth, 0.5, ignore);
  EXPECT_EQ(c.true_positives, 1);
  EXPECT_EQ(c.ignored, 1);
  EXPECT_EQ(c.false_positives, 1);
  EXPECT_EQ(c.false_negatives, 0);
  // A true box is matched before a don't-care box is considered.
  const auto d = match_detections({det(0, 0, 0.9)}, truth, 0.5, {{0, 0, 100, 100}});
  EXPECT_EQ(d.true_positives, 1);
  EXPECT_EQ(d.ignored, 0);
}

}  // namespace
}  // namespace osr::vision
