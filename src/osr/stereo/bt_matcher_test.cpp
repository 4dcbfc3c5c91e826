// The whole matcher on pairs with exact truth (ALGORITHMS.md §8.8 item 2).

#include "osr/stereo/bt_matcher.hpp"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace osr::stereo
