#include "osr/draw/eigen_montage.hpp"

#include <gtest/gtest.h>

#include "osr/vision/vision_test_util.hpp"

namespace osr::draw {
namespace {

TEST(EigenMontageTest, ShowsEigenImagesThenTemplatesAndTheirReconstructions) {
  const auto set = vision::testing::trained_set(2, 12, 20);
  const cv::Mat m = eigen_montage(set.model, set.templates, 8);
  EXPECT_EQ(m.type(), CV_8UC1);
  EXPECT_EQ(m.cols, 8 * 154 + 4);  // 8 tiles of 150 + 4 px gaps
  EXPECT_EQ(m.rows, 3 * 114 + 4);  // eigen-images, templates, reconstructions
  // Tiles are stretched to 0…255: the first eigen-image spans the full range.
  double lo = 0, hi = 0;
  cv::minMaxLoc(m(cv::Rect(4, 4, 150, 110)), &lo, &hi);
  EXPECT_EQ(lo, 0.0);
  EXPECT_EQ(hi, 255.0);
}

}  // namespace
}  // namespace osr::draw
