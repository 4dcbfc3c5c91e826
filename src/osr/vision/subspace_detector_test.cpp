#include "osr/vision/subspace_detector.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "osr/synthetic/synthetic_bottles.hpp"
#include "osr/vision/vision_test_util.hpp"

namespace osr::vision {
namespace {

// The R map comes from single-precision FFTs; Eq. 18 in double agrees to this (the bar).
constexpr double kFftTolerance = 1e-4;

DetectorOptions single_scale() {
  DetectorOptions o;
  o.scales = {1.0};
  return o;
}

// A frame with texture, pasted bottles and a flat block (constant patches must score 0).
cv::Mat test_frame(cv::Size size, const std::vector<cv::Mat>& templates, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  cv::Mat frame = synthetic::synthetic_ground(size, rng);
  synthetic::paste_template(frame, templates[0], {40, 30}, 1.0, true);
  synthetic::paste_template(frame, templates[5], {size.width - 200, size.height - 150}, 1.0, false);
  frame(cv::Rect(size.width / 2 - 100, 0, 200, 130)).setTo(77);
  return frame;
}

void expect_map_matches_direct(const SubspaceDetector& det, int level, const EigenModel& model,
                               std::uint64_t seed) {
  const cv::Mat& map = det.score_map(level);
  const cv::Mat& image = det.level_image(level);
  ASSERT_EQ(map.cols, image.cols - model.width + 1);
  ASSERT_EQ(map.rows, image.rows - model.height + 1);
  std::vector<cv::Point> where = {{0, 0},
                                  {map.cols - 1, 0},
                                  {0, map.rows - 1},
                                  {map.cols - 1, map.rows - 1},
                                  {map.cols / 2, 0},
                                  {0, map.rows / 2}};
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<int> xs(0, map.cols - 1), ys(0, map.rows - 1);
  for (int i = 0; i < 150; ++i) where.emplace_back(xs(rng), ys(rng));
  for (const cv::Point& p : where) {
    const double fft = map.at<float>(p.y, p.x);
    ASSERT_TRUE(std::isfinite(fft)) << p;
    EXPECT_NEAR(fft, direct_score(model, image, p.x, p.y), kFftTolerance) << "at " << p;
  }
}

TEST(SubspaceDetectorTest, FftScoreEqualsEq18EvaluatedDirectly) {
  const auto set = testing::trained_set(3, 12, 20);
  const cv::Mat frame = test_frame({640, 480}, set.templates, 1);
  SubspaceDetector det(set.model, frame.size(), single_scale());
  det.detect(frame);
  ASSERT_EQ(det.levels(), 1);
  expect_map_matches_direct(det, 0, set.model, 2);
  // A window wholly inside the flat block scores exactly 0, not NaN.
  EXPECT_EQ(det.score_map(0).at<float>(5, 640 / 2 - 90), 0.0f);
  // The opaque pasted template is a training template: R ≈ its self-score, high.
  EXPECT_GT(det.score_map(0).at<float>(30, 40), 0.9f);
}

TEST(SubspaceDetectorTest, FftScoreEqualsEq18AtPaddedPyramidLevelsAndWithOneThread) {
  const auto set = testing::trained_set(2, 12, 20);
  const cv::Mat frame = test_frame({500, 397}, set.templates, 3);  // sizes that need padding
  DetectorOptions o;
  o.scales = {1.0, 0.71};
  o.threads = 1;
  SubspaceDetector det(set.model, frame.size(), o);
  det.detect(frame);
  ASSERT_EQ(det.levels(), 2);
  for (int level = 0; level < 2; ++level)
    expect_map_matches_direct(det, level, set.model, 4 + level);
}

TEST(SubspaceDetectorTest, FindsPastedTemplateAtKnownPlaceAndScale) {
  const auto set = testing::trained_set(3, 12, 20);
  std::mt19937_64 rng(11);
  for (const double scale : {1.0, 1.0 / 0.63, 2.0}) {
    cv::Mat frame = synthetic::synthetic_ground({640, 480}, rng);
    const cv::Point at(181, 97);
    const cv::Rect truth = synthetic::paste_template(frame, set.templates[17], at, scale, true);
    SubspaceDetector det(set.model, frame.size());
    const auto found = det.detect(frame);
    ASSERT_FALSE(found.empty()) << "scale " << scale;
    const Detection& best = found.front();
    EXPECT_GE(best.score, 0.9) << "scale " << scale;
    EXPECT_GT(intersection_over_union(best.window, truth), 0.8) << "scale " << scale;
    if (scale == 1.0) {
      EXPECT_NEAR(best.window.x, at.x, 2.0);
      EXPECT_NEAR(best.window.y, at.y, 2.0);
      EXPECT_DOUBLE_EQ(best.scale, 1.0);
      // The nearest template in the eigenspace is the pasted one; the box is its object.
      EXPECT_EQ(best.template_index, 17);
      const float* b = set.model.template_boxes.data() + 4 * 17;
      const cv::Rect2d object(at.x + b[0], at.y + b[1], b[2], b[3]);
      EXPECT_GT(intersection_over_union(best.box, object), 0.9);
      EXPECT_LT(object.area(), 0.6 * truth.area());  // the bottle, not the whole window
    }
  }
}

// A training template pasted as it is (background 0 included) on plain noise: the patch's
// projection is the template's own coefficients, so the nearest template must be itself, and
// the detection's box its object box. Ranked by the raw aᵀc_l, a template well inside the
// subspace (large ‖c_m‖) wins instead and reports its own, different object box.
cv::Mat noise_frame(cv::Size size, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> noise(110, 25);
  cv::Mat frame(size, CV_8UC1);
  for (int r = 0; r < frame.rows; ++r)
    for (int c = 0; c < frame.cols; ++c)
      frame.at<unsigned char>(r, c) = cv::saturate_cast<unsigned char>(noise(rng));
  return frame;
}

TEST(SubspaceDetectorTest, PastedTemplateOnNoiseReturnsItsOwnIndexAndBox) {
  const cv::Point at(61, 47);
  for (int k : {3, 12}) {
    const auto set = testing::trained_set(3, 12, k);
    const cv::Mat frame = noise_frame({320, 240}, 23);
    for (int l = 0; l < set.model.templates; ++l) {
      cv::Mat pasted = frame.clone();
      synthetic::paste_template(pasted, set.templates[l], at, 1.0, true);
      EXPECT_EQ(nearest_template(set.model, pasted, at.x, at.y).index, l)
          << "K " << k << ", template " << l;
    }
  }
  // Through the detector, boxes included.
  const auto set = testing::trained_set(3, 12, 5);
  const int l = 7;
  cv::Mat frame = noise_frame({320, 240}, 29);
  synthetic::paste_template(frame, set.templates[l], at, 1.0, true);
  SubspaceDetector det(set.model, frame.size(), single_scale());
  const auto found = det.detect(frame);
  ASSERT_FALSE(found.empty());
  EXPECT_EQ(found.front().template_index, l);
  const float* b = set.model.template_boxes.data() + 4 * l;
  const cv::Rect2d object(at.x + b[0], at.y + b[1], b[2], b[3]);
  EXPECT_GT(intersection_over_union(found.front().box, object), 0.95);
}

TEST(SubspaceDetectorTest, SecondTestKeepsTheTemplateAndDropsWeakerMatches) {
  const auto set = testing::trained_set(3, 12, 20);
  std::mt19937_64 rng(17);
  cv::Mat frame = synthetic::synthetic_ground({320, 240}, rng);
  synthetic::paste_template(frame, set.templates[5], {90, 60}, 1.0, true);
  SubspaceDetector plain(set.model, frame.size(), single_scale());
  const auto all = plain.detect(frame);
  ASSERT_FALSE(all.empty());
  EXPECT_EQ(all.front().template_index, 5);
  // For a training template a = c_l, so its approximate NCC is its self-score Σc_i² = R.
  EXPECT_NEAR(all.front().ncc, all.front().score, 1e-3);
  DetectorOptions strict = single_scale();
  strict.min_ncc = all.front().ncc - 1e-3;
  SubspaceDetector verified(set.model, frame.size(), strict);
  const auto kept = verified.detect(frame);
  ASSERT_FALSE(kept.empty());
  EXPECT_EQ(kept.front().window, all.front().window);
  for (const auto& d : kept) EXPECT_GE(d.ncc, strict.min_ncc);
  strict.min_ncc = std::min(1.0, all.front().ncc + 1e-3);
  SubspaceDetector stricter(set.model, frame.size(), strict);
  for (const auto& d : stricter.detect(frame)) EXPECT_NE(d.window, all.front().window);
}

TEST(SubspaceDetectorTest, FindsBottleBetweenPyramidScales) {
  // 1.12× lies midway (in log scale) between the default levels 1 and 0.794: the worst case of
  // the 2^(1/3) step. The bottle must still pass R_th with a box that overlaps the truth.
  const auto set = testing::trained_set(3, 12, 20);
  std::mt19937_64 rng(13);
  cv::Mat frame = synthetic::synthetic_ground({640, 480}, rng);
  const cv::Rect truth = synthetic::paste_template(frame, set.templates[8], {211, 143}, 1.12, true);
  SubspaceDetector det(set.model, frame.size());
  const auto found = det.detect(frame);
  ASSERT_FALSE(found.empty());
  EXPECT_GE(found.front().score, 0.7);
  EXPECT_GT(intersection_over_union(found.front().window, truth), 0.6);
}

TEST(SubspaceDetectorTest, ModelRecallsItsOwnTemplates) {
  const auto set = testing::trained_set(4, 12, 20);
  SubspaceDetector det(set.model, {320, 240}, single_scale());
  std::mt19937_64 rng(5);
  int found = 0;
  for (size_t l = 0; l < set.templates.size(); ++l) {
    cv::Mat frame = synthetic::synthetic_ground({320, 240}, rng);
    const cv::Point at(20 + static_cast<int>(l * 7 % 140), 10 + static_cast<int>(l * 13 % 110));
    const cv::Rect truth = synthetic::paste_template(frame, set.templates[l], at, 1.0, true);
    const auto dets = det.detect(frame);
    for (const Detection& d : dets)
      if (intersection_over_union(d.window, truth) >= 0.5) {
        ++found;
        break;
      }
  }
  // Every template's own score is far above R_th (see osr train's check), so all are found.
  EXPECT_EQ(found, static_cast<int>(set.templates.size()));
}

TEST(SubspaceDetectorTest, TransposedSearchFindsBottleAlongTheOtherAxis) {
  const auto set = testing::trained_set(2, 12, 20);
  std::mt19937_64 rng(9);
  cv::Mat frame = synthetic::synthetic_ground({480, 480}, rng);
  cv::Mat upright;
  cv::transpose(set.templates[4], upright);  // 110 wide × 150 high
  const cv::Rect truth = synthetic::paste_template(frame, upright, {300, 200}, 1.0, true);
  DetectorOptions o = single_scale();
  o.transposed_too = true;
  SubspaceDetector det(set.model, frame.size(), o);
  EXPECT_EQ(det.levels(), 2);
  const auto found = det.detect(frame);
  ASSERT_FALSE(found.empty());
  EXPECT_TRUE(found.front().transposed);
  EXPECT_GT(intersection_over_union(found.front().window, truth), 0.9);
  EXPECT_GE(found.front().score, 0.9);
}

TEST(SubspaceDetectorTest, MovedDetectorStillWorks) {
  const auto set = testing::trained_set(1, 12, 20);
  std::mt19937_64 rng(2);
  cv::Mat frame = synthetic::synthetic_ground({320, 240}, rng);
  synthetic::paste_template(frame, set.templates[3], {100, 50}, 1.0, true);
  SubspaceDetector a(set.model, frame.size(), single_scale());
  SubspaceDetector b = std::move(a);
  const auto found = b.detect(frame);
  ASSERT_FALSE(found.empty());
  EXPECT_NEAR(found.front().window.x, 100, 1.0);
}

TEST(SubspaceDetectorTest, SkipsLevelsSmallerThanTheTemplate) {
  const auto set = testing::trained_set(1, 12, 5);
  SubspaceDetector det(set.model, {320, 240});  // default scales 1 … 0.25
  // 320·s ≥ 150 and 240·s ≥ 110 hold for s ∈ {1, 0.79, 0.63, 0.5}.
  EXPECT_EQ(det.levels(), 4);
  EXPECT_NEAR(det.level_scale(3), 0.5, 1e-9);
}

TEST(SubspaceDetectorTest, MemoryEstimateCountsTheSpectra) {
  const auto set = testing::trained_set(1, 12, 5);
  DetectorOptions o = single_scale();
  // One level of 640×480: K+2 = 7 spectra of 480 × 321 complex floats dominate.
  const size_t bytes = detector_memory_bytes(set.model, {640, 480}, o);
  EXPECT_GT(bytes, 7u * 480 * 321 * 8);
  EXPECT_LT(bytes, 2 * 7u * 480 * 321 * 8 + 20'000'000u);
  o.scales = {1.0, 0.5};
  EXPECT_GT(detector_memory_bytes(set.model, {640, 480}, o), bytes);
  EXPECT_EQ(detector_memory_bytes(set.model, {100, 100}, o), 0u);  // no level fits
}

TEST(NonMaximumSuppressionTest, KeepsStrongestOfOverlappingBoxes) {
  std::vector<Detection> d(4);
  d[0].box = {0, 0, 100, 100};
  d[0].score = 0.8;
  d[1].box = {10, 10, 100, 100};  // IoU with d[0] = 8100/11900 ≈ 0.68
  d[1].score = 0.9;
  d[2].box = {300, 300, 100, 100};
  d[2].score = 0.75;
  d[3].box = {60, 0, 100, 100};  // IoU with d[1] = 3600/16400 ≈ 0.22 — kept
  d[3].score = 0.71;
  const auto kept = non_maximum_suppression(d, 0.3, 10);
  ASSERT_EQ(kept.size(), 3u);
  EXPECT_DOUBLE_EQ(kept[0].score, 0.9);
  EXPECT_DOUBLE_EQ(kept[1].score, 0.75);
  EXPECT_DOUBLE_EQ(kept[2].score, 0.71);
  EXPECT_EQ(non_maximum_suppression(d, 0.3, 1).size(), 1u);
  EXPECT_NEAR(intersection_over_union(d[0].box, d[1].box), 8100.0 / 11900.0, 1e-12);
}

TEST(SelectTargetTest, NearestToBottomCentreThenStrongest) {
  EXPECT_FALSE(select_target({}, {640, 480}).has_value());
  std::vector<Detection> d(3);
  d[0].box = {0, 370, 150, 110};    // centre (75, 425): far left, low
  d[1].box = {245, 250, 150, 110};  // centre (320, 305): straight up, 174 px away
  d[2].box = {400, 300, 150, 110};  // centre (475, 355): 186 px away
  EXPECT_EQ(select_target(d, {640, 480}), 1u);
  d.push_back(d[1]);
  d[3].score = 0.9;  // same place, stronger
  EXPECT_EQ(select_target(d, {640, 480}), 3u);
}

TEST(NextFftSizeTest, SmoothLengths) {
  EXPECT_EQ(next_fft_size(640), 640);
  EXPECT_EQ(next_fft_size(480), 480);
  EXPECT_EQ(next_fft_size(397), 400);
  EXPECT_EQ(next_fft_size(121), 125);
  EXPECT_EQ(next_fft_size(1), 1);
}

TEST(DetectorOptionsTest, ValidateSaysWhatIsWrong) {
  EXPECT_TRUE(DetectorOptions{}.validate().empty());
  DetectorOptions o;
  o.threshold = 1.5;
  EXPECT_FALSE(o.validate().empty());
  o = {};
  o.scales = {};
  EXPECT_FALSE(o.validate().empty());
  o = {};
  o.threads = 0;
  EXPECT_FALSE(o.validate().empty());
}

}  // namespace
}  // namespace osr::vision
