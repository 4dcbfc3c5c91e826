// The whole matcher on pairs with exact truth (ALGORITHMS.md §8.8 item 2).

#include "osr/stereo/bt_matcher.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "osr/stereo/disparity_metrics.hpp"
#include "stereo_test_util.hpp"

namespace osr::stereo {
namespace {

TEST(BtMatcherTest, RecoversPiecewisePlanarDisparityAwayFromOcclusions) {
  const testing::LayeredPair p = testing::layered_pair(320, 240, 7);
  MatcherOptions o;
  o.max_disparity = 40;
  const cv::Mat d = match_stereo(p.left, p.right, o);
  const DisparityScore s = score_disparity(d, p.truth, p.evaluate);
  std::printf("layered pair: bad1 %.4f bad2 %.4f coverage %.4f over %d px\n", s.bad1, s.bad2,
              s.coverage, s.evaluated);
  EXPECT_GT(s.evaluated, 320 * 240 / 2);
  EXPECT_LT(s.bad1, 0.02);
}

TEST(BtMatcherTest, PaperPixelToPixelCostAlsoRecoversThePlanes) {
  const testing::LayeredPair p = testing::layered_pair(320, 240, 11);
  MatcherOptions o;
  o.max_disparity = 40;
  o.cost_radius = 0;
  const DisparityScore s = score_disparity(match_stereo(p.left, p.right, o), p.truth, p.evaluate);
  std::printf("layered pair, pixel-to-pixel: bad1 %.4f coverage %.4f\n", s.bad1, s.coverage);
  EXPECT_LT(s.bad1, 0.05);
}

TEST(BtMatcherTest, FillsTheCheckHolesWithTheBackground) {
  const testing::LayeredPair p = testing::layered_pair(160, 120, 7);
  MatcherOptions o;
  o.max_disparity = 40;
  o.subpixel = false;
  o.fill_holes = false;
  const cv::Mat holes = match_stereo(p.left, p.right, o);
  o.fill_holes = true;
  const cv::Mat filled = match_stereo(p.left, p.right, o);
  ASSERT_GT(cv::countNonZero(holes == 0), 0);
  EXPECT_EQ(cv::countNonZero(filled == 0), 0);
  // Known pixels are kept; a hole takes the smaller of its row's nearest known disparities.
  for (int y = 0; y < holes.rows; ++y)
    for (int x = 0; x < holes.cols; ++x) {
      const float h = holes.at<float>(y, x), f = filled.at<float>(y, x);
      if (h != 0) {
        ASSERT_EQ(f, h);
        continue;
      }
      float left = 0, right = 0;
      for (int q = x - 1; q >= 0 && left == 0; --q) left = holes.at<float>(y, q);
      for (int q = x + 1; q < holes.cols && right == 0; ++q) right = holes.at<float>(y, q);
      const float expected = left == 0 ? right : (right == 0 ? left : std::min(left, right));
      ASSERT_EQ(f, expected) << x << ", " << y;
    }
}

}  // namespace
}  // namespace osr::stereo
