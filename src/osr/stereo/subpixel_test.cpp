// Sub-pixel refinement (subpixel.hpp): recovers a fractional shift, and leaves the whole pixel
// where its window crosses a depth edge.

#include "osr/stereo/subpixel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <opencv2/imgproc.hpp>

namespace osr::stereo {
namespace {

// A smooth texture and the same texture shifted left by `shift` px (x_right = x_left − shift).
void shifted_pair(double shift, cv::Mat& left, cv::Mat& right) {
  left.create(40, 80, CV_8UC1);
  right.create(40, 80, CV_8UC1);
  auto texture = [](double x, int y) {
    return 128 + 60 * std::sin(0.45 * x + 0.3 * y) + 40 * std::cos(0.23 * x - 0.17 * y);
  };
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 80; ++x) {
      left.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(texture(x, y));
      right.at<std::uint8_t>(y, x) = cv::saturate_cast<std::uint8_t>(texture(x + shift, y));
    }
}

TEST(SubpixelTest, RecoversAFractionalShiftFromTheWholePixel) {
  cv::Mat left, right;
  shifted_pair(6.3, left, right);
  const cv::Mat whole(40, 80, CV_16SC1, cv::Scalar(6));
  const cv::Mat refined = refine_subpixel(whole, left, right, {});
  EXPECT_NEAR(refined.at<float>(20, 40), 6.3f, 0.05f);
}

TEST(SubpixelTest, KeepsTheWholePixelWhereTheWindowCrossesADepthEdge) {
  cv::Mat left, right;
  shifted_pair(6.3, left, right);
  cv::Mat whole(40, 80, CV_16SC1, cv::Scalar(6));
  whole.colRange(40, 80).setTo(9);  // an edge at x = 40: windows of x = 38 … 41 cross it
  const cv::Mat refined = refine_subpixel(whole, left, right, {.radius = 2});
  EXPECT_EQ(refined.at<float>(20, 38), 6.0f);
  EXPECT_EQ(refined.at<float>(20, 41), 9.0f);
  EXPECT_NEAR(refined.at<float>(20, 30), 6.3f, 0.05f);
  // A window spanning one pixel (a slanted surface) is refined.
  whole.colRange(40, 80).setTo(7);
  EXPECT_NE(refine_subpixel(whole, left, right, {.radius = 2}).at<float>(20, 39), 6.0f);
}

}  // namespace
}  // namespace osr::stereo
