// The sampling-insensitive dissimilarity (ALGORITHMS.md §8.8 item 1) and its cost volume.

#include "osr/stereo/bt_cost.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <cstdlib>
#include <random>
#include <vector>

namespace osr::stereo {
namespace {

TEST(BtDissimilarityTest, ARampShiftedByHalfAPixelCostsNothing) {
  // I_R is I_L sampled half a pixel to the right: plain |I_L − I_R| is 5, BT's d is 0.
  std::vector<std::uint8_t> left(32), right(32);
  for (int x = 0; x < 32; ++x) {
    left[x] = static_cast<std::uint8_t>(10 * x);
    right[x] = static_cast<std::uint8_t>(10 * x + 5);
  }
  for (int x = 1; x < 31; ++x) {
    EXPECT_EQ(bt_dissimilarity(left.data(), right.data(), 32, x, x), 0) << x;
    EXPECT_NE(std::abs(left[x] - right[x]), 0);
  }
}

TEST(BtDissimilarityTest, IsSymmetricAndNonNegative) {
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> u(0, 255);
  std::vector<std::uint8_t> a(64), b(64);
  for (int x = 0; x < 64; ++x) {
    a[x] = static_cast<std::uint8_t>(u(rng));
    b[x] = static_cast<std::uint8_t>(u(rng));
  }
  for (int i = 0; i < 64; ++i)
    for (int j = 0; j < 64; ++j) {
      const int d = bt_dissimilarity(a.data(), b.data(), 64, i, j);
      EXPECT_GE(d, 0);
      EXPECT_EQ(d, bt_dissimilarity(b.data(), a.data(), 64, j, i));
      EXPECT_LE(d, std::abs(a[i] - b[j]));
    }
}

TEST(BtCostVolumeTest, EntriesAreTheDissimilarityOfLeftXAndRightXMinusD) {
  std::mt19937 rng(5);
  cv::Mat l(6, 40, CV_8UC1), r(6, 40, CV_8UC1);
  cv::randu(l, 0, 256);
  cv::randu(r, 0, 256);
  const CostVolume v = bt_cost_volume(l, r, {.max_disparity = 9, .radius = 0, .threads = 2});
  ASSERT_EQ(v.disparities, 10);
  for (int y = 0; y < 6; ++y)
    for (int x = 9; x < 40; ++x)
      for (int d = 0; d <= 9; ++d)
        EXPECT_EQ(v.at(x, y, d), bt_dissimilarity(l.ptr(y), r.ptr(y), 40, x, x - d));
  // The mirrored pair (flip(right), flip(left)) sees the same costs from the right image:
  // (x', d) is right pixel W−1−x' against left pixel W−1−x'+d (the left–right check's view).
  cv::Mat lf, rf;
  cv::flip(r, lf, 1);
  cv::flip(l, rf, 1);
  const CostVolume m = bt_cost_volume(lf, rf, {.max_disparity = 9, .radius = 0, .threads = 1});
  for (int y = 0; y < 6; ++y)
    for (int xm = 9; xm < 40; ++xm)
      for (int d = 0; d <= 9; ++d) EXPECT_EQ(m.at(xm, y, d), v.at(39 - xm + d, y, d));
  // A window sums its pixels.
  const CostVolume s = bt_cost_volume(l, r, {.max_disparity = 9, .radius = 1, .threads = 1});
  int sum = 0;
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx) sum += v.at(20 + dx, 3 + dy, 5);
  EXPECT_EQ(s.at(20, 3, 5), sum);
}

}  // namespace
}  // namespace osr::stereo
