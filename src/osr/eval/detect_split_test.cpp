#include <gtest/gtest.h>

#include "osr/eval/detect_cascade.hpp"

namespace osr::eval {
namespace {

using vision::LitterKind;

LitterTruth truth_at(const cv::Rect2d& box, LitterKind kind) {
  LitterTruth t;
  t.box = box;
  t.kind = kind;
  t.distance_m = 1.0;
  t.visible_pixels = 500;
  t.inside = true;
  return t;
}

vision::LitterDetection detection_at(const cv::Rect2d& box, LitterKind kind) {
  return {box, kind, 0.9};
}

// One object of each class; the lying bottle and the can found with their kinds, the standing
// bottle missed, and a standing-bottle detection on nothing.
struct SplitScene {
  LabelledScene scene;
  std::vector<vision::LitterDetection> found;
  std::vector<vision::ScoredBox> scored;
  SplitScene() {
    scene.litter = {truth_at({10, 10, 40, 20}, LitterKind::kBottleLying),
                    truth_at({100, 10, 20, 40}, LitterKind::kBottleStanding),
                    truth_at({200, 10, 20, 25}, LitterKind::kCan)};
    found = {detection_at({10, 10, 40, 20}, LitterKind::kBottleLying),
             detection_at({200, 10, 20, 25}, LitterKind::kCan),
             detection_at({300, 300, 20, 40}, LitterKind::kBottleStanding)};
    for (const auto& d : found) scored.push_back({cv::Rect(d.box), {d.kind, d.confidence}});
  }
};

void expect_split_sums(const CascadeSlice& total,
                       const std::map<std::string, CascadeSlice>& by_class) {
  ASSERT_EQ(by_class.size(), 3u);
  CascadeSlice sum;
  for (const auto& [name, c] : by_class) {
    sum.counts += c.counts;
    sum.to_find += c.to_find;
    int fates = 0;
    for (const auto& [what, n] : c.fate) fates += n;
    EXPECT_EQ(fates, c.to_find) << name;
  }
  EXPECT_EQ(sum.to_find, total.to_find);
  EXPECT_EQ(sum.counts.true_positives, total.counts.true_positives);
  EXPECT_EQ(sum.counts.false_positives, total.counts.false_positives);
  EXPECT_EQ(sum.counts.false_negatives, total.counts.false_negatives);
}

TEST(DetectSplitTest, TheClassesSumToTheTotal) {
  const SplitScene s;
  CascadeSlice total;
  std::map<std::string, CascadeSlice> by_class;
  auto all = [](const LitterTruth&) { return true; };
  score_split_by_class(total, by_class, s.scene, s.found, s.scored, 0.6, {}, all);
  EXPECT_EQ(total.to_find, 3);
  EXPECT_EQ(total.counts.true_positives, 2);
  EXPECT_EQ(total.counts.false_positives, 1);
  EXPECT_EQ(total.counts.false_negatives, 1);
  EXPECT_EQ(by_class.at("bottle_lying").counts.true_positives, 1);
  EXPECT_EQ(by_class.at("can").counts.true_positives, 1);
  EXPECT_EQ(by_class.at("bottle_standing").counts.false_positives, 1);
  EXPECT_EQ(by_class.at("bottle_standing").counts.false_negatives, 1);
  EXPECT_EQ(by_class.at("bottle_standing").fate.at("no_proposal"), 1);
  expect_split_sums(total, by_class);
}

// An object `wanted` rejects is don't care in the total and in its class alike.
TEST(DetectSplitTest, AnUnwantedObjectIsLeftOutOfEverySlice) {
  const SplitScene s;
  CascadeSlice total;
  std::map<std::string, CascadeSlice> by_class;
  auto not_cans = [](const LitterTruth& t) { return t.kind != LitterKind::kCan; };
  score_split_by_class(total, by_class, s.scene, s.found, s.scored, 0.6, {}, not_cans);
  EXPECT_EQ(total.to_find, 2);
  EXPECT_EQ(by_class.at("can").to_find, 0);
  EXPECT_EQ(by_class.at("can").counts.ignored, 1);
  expect_split_sums(total, by_class);
}

// A detection of the wrong kind finds its object in the total only; to_find still sums.
TEST(DetectSplitTest, AWrongKindFindsItsObjectInTheTotalOnly) {
  SplitScene s;
  s.found[1].kind = s.scored[1].verdict.kind = LitterKind::kBottleLying;  // the can, as lying
  CascadeSlice total;
  std::map<std::string, CascadeSlice> by_class;
  score_split_by_class(total, by_class, s.scene, s.found, s.scored, 0.6, {},
                       [](const LitterTruth&) { return true; });
  EXPECT_EQ(total.counts.true_positives, 2);
  EXPECT_EQ(by_class.at("can").counts.true_positives, 0);
  EXPECT_EQ(by_class.at("can").fate.at("wrong_kind"), 1);
  EXPECT_EQ(by_class.at("bottle_lying").counts.ignored, 1);
  int to_find = 0;
  for (const auto& [name, c] : by_class) to_find += c.to_find;
  EXPECT_EQ(to_find, total.to_find);
}

}  // namespace
}  // namespace osr::eval
