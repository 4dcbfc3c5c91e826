// The vectorised scanline DP against the first, scalar one (scanline_reference.cpp): the same
// disparities and matches on every row, so the speed-up does not change the method.

#include "osr/stereo/scanline_dp.hpp"

#include <gtest/gtest.h>

#include <random>
#include <vector>

#include "osr/stereo/bt_cost.hpp"
#include "scanline_reference.hpp"
#include "stereo_test_util.hpp"

namespace osr::stereo {
namespace {

void expect_rows_equal(const cv::Mat& left, const cv::Mat& right, int max_disparity, int radius,
                       const ScanlineOptions& so) {
  CostRowStream stream(left, right, {.max_disparity = max_disparity, .radius = radius});
  ScanlineWorkspace ws;
  const int w = left.cols;
  std::vector<std::int16_t> d(w), d_ref(w);
  std::vector<std::uint8_t> m(w), m_ref(w);
  for (int y = 0; y < left.rows; ++y) {
    const std::uint16_t* row = stream.row(y);
    match_scanline(row, w, stream.disparities(), stream.window_area(), left.ptr<std::uint8_t>(y),
                   right.ptr<std::uint8_t>(y), so, ws, d.data(), m.data());
    testing::reference_match_scanline(row, w, stream.disparities(), stream.window_area(),
                                      left.ptr<std::uint8_t>(y), right.ptr<std::uint8_t>(y), so,
                                      d_ref.data(), m_ref.data());
    ASSERT_EQ(d, d_ref) << "row " << y << ", D " << max_disparity << ", r " << radius;
    ASSERT_EQ(m, m_ref) << "row " << y;
  }
}

TEST(ScanlineDpTest, OccludedPixelsTakeTheSmallerNeighbouringDisparity) {
  std::vector<std::int16_t> d = {0, 7, 0, 0, 3, 0, 9, 0, 0};
  const std::vector<std::uint8_t> m = {0, 1, 0, 0, 1, 0, 1, 0, 0};
  fill_occlusions(9, d.data(), m.data());
  EXPECT_EQ(d, (std::vector<std::int16_t>{7, 7, 3, 3, 3, 3, 9, 9, 9}));
  std::vector<std::int16_t> none = {5, 5};
  fill_occlusions(2, none.data(), std::vector<std::uint8_t>{0, 0}.data());
  EXPECT_EQ(none, (std::vector<std::int16_t>{0, 0}));
}

TEST(ScanlineDpTest, VectorisedPassEqualsTheScalarReferenceOnTheLayeredPair) {
  const testing::LayeredPair p = testing::layered_pair(160, 40, 5);
  expect_rows_equal(p.left, p.right, 40, 1, {});
  expect_rows_equal(p.left, p.right, 31, 0, {});
  expect_rows_equal(p.left, p.right, 63, 2, {.occlusion_penalty = 10, .match_reward = 2});
  // A penalty too large for 16-bit γ: the 32-bit pass.
  expect_rows_equal(p.left, p.right, 40, 1, {.occlusion_penalty = 2000});
}

TEST(ScanlineDpTest, VectorisedPassEqualsTheScalarReferenceOnNoiseAndFlatRows) {
  // Noise, flat runs (many ties) and a narrow image where D is close to the width.
  std::mt19937 rng(3);
  cv::Mat left(24, 70, CV_8UC1), right(24, 70, CV_8UC1);
  for (int y = 0; y < left.rows; ++y)
    for (int x = 0; x < left.cols; ++x) {
      const bool flat = (y % 3 == 0) || (x / 9) % 2 == 0;
      left.at<std::uint8_t>(y, x) = flat ? 100 : static_cast<std::uint8_t>(rng() % 256);
      right.at<std::uint8_t>(y, x) = flat ? 100 : static_cast<std::uint8_t>(rng() % 256);
    }
  expect_rows_equal(left, right, 64, 0, {});
  expect_rows_equal(left, right, 69, 1, {.occlusion_penalty = 0, .match_reward = 0});
  expect_rows_equal(left, right, 7, 1, {.intensity_variation = 0});
}

TEST(ScanlineDpTest, VectorisedPassEqualsTheScalarReferenceOnRandomCostsWithManyTies) {
  // Costs of 0–3 (ties everywhere) and rows whose variations come and go.
  std::mt19937 rng(11);
  const int w = 90;
  ScanlineWorkspace ws;
  for (int trial = 0; trial < 40; ++trial) {
    const int d1 = 2 + static_cast<int>(rng() % 60);
    std::vector<std::uint16_t> cost(static_cast<std::size_t>(w) * d1);
    for (auto& c : cost) c = static_cast<std::uint16_t>(rng() % 4);
    std::vector<std::uint8_t> left(w), right(w);
    for (int x = 0; x < w; ++x) {
      left[x] = static_cast<std::uint8_t>(rng() % 3 == 0 ? rng() % 256 : 100);
      right[x] = static_cast<std::uint8_t>(rng() % 3 == 0 ? rng() % 256 : 100);
    }
    // Every fourth trial with a penalty too large for 16-bit γ (the 32-bit pass).
    const double big = trial % 4 == 3 ? 12000 : 0;
    const ScanlineOptions so{.occlusion_penalty = big + static_cast<double>(rng() % 6),
                             .match_reward = static_cast<double>(rng() % 3)};
    std::vector<std::int16_t> d(w), d_ref(w);
    std::vector<std::uint8_t> m(w), m_ref(w);
    match_scanline(cost.data(), w, d1, 1, left.data(), right.data(), so, ws, d.data(), m.data());
    testing::reference_match_scanline(cost.data(), w, d1, 1, left.data(), right.data(), so,
                                      d_ref.data(), m_ref.data());
    ASSERT_EQ(d, d_ref) << "trial " << trial << ", D+1 " << d1;
    ASSERT_EQ(m, m_ref) << "trial " << trial;
  }
}

}  // namespace
}  // namespace osr::stereo
